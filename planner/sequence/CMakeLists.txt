tandem_library(planner_sequence
  SOURCES action_sequence.cpp action_sequence_lexer.cpp action_sequence_parser.cpp
          action_sequence_printer.cpp step_parser.cpp text_lines.cpp skills.cpp
          effect_inference.cpp plan_checker.cpp
  DEPS tandem_common tandem_site)
