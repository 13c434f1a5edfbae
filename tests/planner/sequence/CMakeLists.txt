tandem_test(planner_sequence_test
  SOURCES action_sequence_parser_test.cpp action_sequence_printer_test.cpp plan_checker_test.cpp
          effect_inference_test.cpp text_lines_test.cpp
  DEPS tandem_planner_sequence)
