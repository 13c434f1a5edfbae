tandem_library(planner_sync SOURCES coordinator.cpp restate.cpp DEPS tandem_planner_sequence)
