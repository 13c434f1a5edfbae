tandem_library(planner_verify
  SOURCES plan_model.cpp abstract_site.cpp abstract_site_views.cpp model_checker.cpp gate_expression.cpp tree_lifter.cpp
          normalize.cpp
          mutants.cpp work_summary.cpp
  DEPS tandem_planner_sequence tandem_executor)
