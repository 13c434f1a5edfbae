add_executable(tandem main.cpp check_plan_command.cpp site_command.cpp bt_command.cpp
                      compile_command.cpp plan_command.cpp node_catalog.cpp
                      diagnostics_output.cpp verify_command.cpp verify_output.cpp
                      normalize_command.cpp sense_command.cpp fixture_maker.cpp
                      rehearse_command.cpp execute_command.cpp ecu_command.cpp can_setup.cpp can_execution.cpp scenario_command.cpp bench_command.cpp
                      corpus_command.cpp
                      process_pool.cpp sweep_command.cpp stage1.cpp
                      model_connection.cpp stage2.cpp report_output.cpp render_command.cpp
                      blackboard_command.cpp)
tandem_target_options(tandem)
target_compile_definitions(tandem PRIVATE TANDEM_VERSION="${PROJECT_VERSION}")
target_link_libraries(tandem PRIVATE tandem_render tandem_rehearsal tandem_planner tandem_executor tandem_twin tandem_sensing tandem_hal_can tandem_site
                                     CLI11::CLI11)
