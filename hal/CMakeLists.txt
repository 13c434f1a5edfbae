tandem_library(hal SOURCES machine.cpp machine_mailbox.cpp scripted_machine.cpp steady_clock.cpp
                          tick_scheduler.cpp)
add_subdirectory(can)
