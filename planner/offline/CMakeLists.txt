tandem_library(planner_offline
  SOURCES tokens.cpp lexicon.cpp reader.cpp reader_names.cpp reader_words.cpp reader_quantifiers.cpp reader_connectives.cpp reader_phrases.cpp clause_order.cpp events.cpp event_counts.cpp event_work.cpp negation.cpp verbless.cpp repetition.cpp trip_ordinals.cpp interpreter.cpp dumps.cpp hauls.cpp offline_planner.cpp
  DEPS tandem_planner_sequence tandem_planner_sync)
