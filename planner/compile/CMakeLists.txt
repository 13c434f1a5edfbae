tandem_library(planner_compile
  SOURCES bt_compiler.cpp xml_writer.cpp
  DEPS tandem_planner_sequence tandem_executor)
