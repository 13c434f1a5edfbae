tandem_library(planner_offline
  SOURCES tokens.cpp lexicon.cpp reader.cpp reader_words.cpp clause_order.cpp events.cpp negation.cpp repetition.cpp interpreter.cpp offline_planner.cpp
  DEPS tandem_planner_sequence tandem_planner_sync)
