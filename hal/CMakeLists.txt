tandem_library(hal SOURCES machine.cpp scripted_machine.cpp)
add_subdirectory(can)
