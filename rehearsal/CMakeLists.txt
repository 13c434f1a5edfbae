# Corpus files are read apart from the rest, with the site only: the fuzzer links this.
tandem_library(rehearsal_corpus_file SOURCES corpus_file.cpp DEPS tandem_site)

tandem_library(rehearsal
  SOURCES sensing_loop.cpp recording_machine.cpp replay.cpp rehearsal.cpp safety_monitor.cpp sweep.cpp
          scenario.cpp scenario_judge.cpp scenario_run.cpp bench_table.cpp mutant_campaign.cpp
          corpus.cpp
  DEPS tandem_rehearsal_corpus_file tandem_twin tandem_sensing tandem_executor tandem_planner tandem_site nlohmann_json::nlohmann_json)
