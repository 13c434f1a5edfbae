tandem_library(hal SOURCES machine.cpp scripted_machine.cpp steady_clock.cpp tick_scheduler.cpp)
add_subdirectory(can)
