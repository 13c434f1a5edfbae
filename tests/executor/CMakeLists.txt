tandem_test(executor_test
  SOURCES control_nodes_test.cpp dialect_test.cpp ros2tms_fixture_test.cpp script_test.cpp
          xml_loader_test.cpp global_blackboard_test.cpp decorator_nodes_test.cpp
          multi_tree_runner_test.cpp flag_writers_test.cpp fresh_flags_test.cpp
          async_switch_try_catch_test.cpp entry_and_loop_nodes_test.cpp btcpp410_semantics_test.cpp
          conformance_test.cpp btcpp410_catalog_test.cpp btlog_test.cpp port_types_test.cpp
  DEPS tandem_executor)
# Against a real PostgreSQL server the test starts (tests/support/postgres_server.hpp).
tandem_test(postgres_blackboard_test
  SOURCES postgres_global_blackboard_test.cpp
  DEPS tandem_executor tandem_test_postgres)
