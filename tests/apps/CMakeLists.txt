tandem_test(tandem_cli_test SOURCES tandem_cli_test.cpp DEPS tandem_site tandem_executor)
target_compile_definitions(tandem_cli_test PRIVATE TANDEM_BINARY="$<TARGET_FILE:tandem>")
add_dependencies(tandem_cli_test tandem)
