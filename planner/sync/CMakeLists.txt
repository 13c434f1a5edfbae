tandem_library(planner_sync SOURCES coordinator.cpp flags.cpp restate.cpp DEPS tandem_planner_sequence)
