tandem_test(planner_test
  SOURCES action_sequence_parser_test.cpp action_sequence_printer_test.cpp
          plan_checker_test.cpp effect_inference_test.cpp text_lines_test.cpp bt_compiler_test.cpp
          offline_planner_test.cpp model_checker_test.cpp tree_lifter_test.cpp normalize_test.cpp
  DEPS tandem_planner)
