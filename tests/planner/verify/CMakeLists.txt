tandem_test(planner_verify_test
  SOURCES model_checker_test.cpp tree_lifter_test.cpp gate_expression_test.cpp normalize_test.cpp
          mutants_test.cpp work_check_test.cpp
  DEPS tandem_planner_verify tandem_planner_offline tandem_planner_compile)
