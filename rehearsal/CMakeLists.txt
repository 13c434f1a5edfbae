# Corpus files are read apart from the rest, with the site only: the fuzzer links this.
tandem_library(rehearsal_corpus_file SOURCES corpus_file.cpp DEPS tandem_site)
# The replay's data and file, apart from the recorder (which sees the twin): the fuzzer
# and the renderer's readers link this alone.
tandem_library(rehearsal_replay SOURCES replay.cpp DEPS nlohmann_json::nlohmann_json)

tandem_library(rehearsal
  SOURCES sensing_loop.cpp recording_machine.cpp replay_recorder.cpp rehearsal.cpp safety_monitor.cpp sweep.cpp
          loaded_trees.cpp tree_tape.cpp shared_prefix.cpp branched_runs.cpp
          scenario.cpp scenario_judge.cpp scenario_run.cpp bench_table.cpp mutant_campaign.cpp
          corpus.cpp
  DEPS tandem_rehearsal_corpus_file tandem_rehearsal_replay tandem_twin tandem_sensing tandem_executor tandem_planner tandem_site nlohmann_json::nlohmann_json)
