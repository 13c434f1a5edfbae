tandem_library(planner
  SOURCES action_sequence.cpp skills.cpp effect_inference.cpp plan_checker.cpp bt_compiler.cpp
          xml_writer.cpp offline_planner.cpp instruction_reader.cpp action_sequence_printer.cpp text_lines.cpp
          action_sequence_lexer.cpp step_parser.cpp action_sequence_parser.cpp
          plan_model.cpp model_checker.cpp tree_lifter.cpp normalize.cpp plan_pipeline.cpp
  DEPS tandem_site tandem_executor)
