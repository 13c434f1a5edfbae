tandem_test(tandem_cli_test SOURCES tandem_cli_test.cpp DEPS tandem_site tandem_executor)
target_compile_definitions(tandem_cli_test PRIVATE TANDEM_BINARY="$<TARGET_FILE:tandem>")
add_dependencies(tandem_cli_test tandem)

# `tandem plan --planner openai|anthropic` against the mock LLM server (cpp-httplib).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
tandem_test(plan_llm_cli_test SOURCES plan_llm_cli_test.cpp DEPS tandem_common PkgConfig::HTTPLIB)
target_compile_definitions(plan_llm_cli_test PRIVATE TANDEM_BINARY="$<TARGET_FILE:tandem>")
add_dependencies(plan_llm_cli_test tandem)

tandem_test(execute_cli_test SOURCES execute_cli_test.cpp DEPS tandem_common)
target_compile_definitions(execute_cli_test PRIVATE TANDEM_BINARY="$<TARGET_FILE:tandem>")
add_dependencies(execute_cli_test tandem)

tandem_test(render_cli_test SOURCES render_cli_test.cpp DEPS tandem_render)
target_compile_definitions(render_cli_test PRIVATE TANDEM_BINARY="$<TARGET_FILE:tandem>")
add_dependencies(render_cli_test tandem)

# `tandem blackboard setup` and `--blackboard` against a real PostgreSQL server.
tandem_test(blackboard_cli_test SOURCES blackboard_cli_test.cpp DEPS tandem_common tandem_test_postgres)
target_compile_definitions(blackboard_cli_test PRIVATE TANDEM_BINARY="$<TARGET_FILE:tandem>")
add_dependencies(blackboard_cli_test tandem)

# `tandem execute --only`: a controller process per machine, over UDP-CAN, on PostgreSQL.
tandem_test(execute_only_cli_test SOURCES execute_only_cli_test.cpp DEPS tandem_common tandem_test_postgres
            SERIAL)
target_compile_definitions(execute_only_cli_test PRIVATE TANDEM_BINARY="$<TARGET_FILE:tandem>")
add_dependencies(execute_only_cli_test tandem)
