tandem_library(rehearsal
  SOURCES sensing_loop.cpp recording_machine.cpp rehearsal.cpp
  DEPS tandem_twin tandem_sensing tandem_executor tandem_planner tandem_site nlohmann_json::nlohmann_json)
