tandem_library(hal SOURCES machine.cpp scripted_machine.cpp)
