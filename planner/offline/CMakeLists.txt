tandem_library(planner_offline
  SOURCES instruction_reader.cpp offline_planner.cpp
  DEPS tandem_planner_sequence tandem_planner_sync)
