# The mock LLM server is cpp-httplib (Debian builds it as a shared library).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
tandem_test(planner_llm_test
  SOURCES chat_api_test.cpp chat_client_test.cpp cassette_test.cpp structured_plan_test.cpp
          prompt_test.cpp llm_planner_test.cpp tree_stage_test.cpp
  DEPS tandem_planner_llm tandem_planner_offline tandem_planner_compile PkgConfig::HTTPLIB)
