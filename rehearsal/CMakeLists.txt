tandem_library(rehearsal
  SOURCES sensing_loop.cpp
  DEPS tandem_twin tandem_sensing tandem_executor tandem_planner tandem_site)
