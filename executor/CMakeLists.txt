find_package(tinyxml2 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(PostgreSQL REQUIRED)
tandem_library(executor
  SOURCES node_status.cpp blackboard.cpp script_parser.cpp script.cpp tree_node.cpp tree.cpp
          memory_global_blackboard.cpp sqlite_global_blackboard.cpp stored_value.cpp
          postgres_schema.cpp postgres_global_blackboard.cpp open_global_blackboard.cpp
          fresh_flags.cpp flag_writers.cpp
          builtin_nodes.cpp port_types.cpp xml_loader.cpp
          nodes/sequence_node.cpp nodes/switch_node.cpp nodes/try_catch_node.cpp
          nodes/entry_nodes.cpp nodes/queue_loop_node.cpp nodes/blackboard_check_node.cpp
          nodes/parallel_node.cpp nodes/if_then_else_node.cpp nodes/simple_decorators.cpp
          nodes/loop_decorators.cpp nodes/timed_decorators.cpp nodes/leaf_nodes.cpp
          ros2tms/flag_nodes.cpp ros2tms/local_blackboard_nodes.cpp ros2tms/wait_for_click_node.cpp
          ros2tms/conditional_expression.cpp ros2tms/conditional_expression_node.cpp ros2tms/ros2tms_catalog.cpp
          nodes/machine_action_node.cpp trace.cpp btlog.cpp multi_tree_runner.cpp terminal_gate.cpp
  DEPS tandem_common tandem_site tandem_hal tinyxml2::tinyxml2 SQLite::SQLite3 PostgreSQL::PostgreSQL)
