# One library per subfolder (DESIGN.md's table); tandem_planner joins them.
add_subdirectory(sequence)
add_subdirectory(sync)
add_subdirectory(offline)
add_subdirectory(compile)
add_subdirectory(verify)
add_subdirectory(llm)
tandem_library(planner
  SOURCES plan_pipeline.cpp
  DEPS tandem_planner_sequence tandem_planner_sync tandem_planner_offline tandem_planner_compile
       tandem_planner_verify tandem_planner_llm)
