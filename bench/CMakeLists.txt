find_package(benchmark REQUIRED)
add_executable(executor_bench executor_bench.cpp)
tandem_target_options(executor_bench)
target_link_libraries(executor_bench PRIVATE tandem_executor benchmark::benchmark)

add_executable(terrain_bench terrain_bench.cpp)
tandem_target_options(terrain_bench)
target_link_libraries(terrain_bench PRIVATE tandem_terrain benchmark::benchmark)

add_executable(planner_bench planner_bench.cpp)
tandem_target_options(planner_bench)
target_link_libraries(planner_bench PRIVATE tandem_planner tandem_rehearsal_corpus_file
                      benchmark::benchmark)

add_executable(twin_bench twin_bench.cpp)
tandem_target_options(twin_bench)
target_link_libraries(twin_bench PRIVATE tandem_twin benchmark::benchmark)

add_executable(sensing_bench sensing_bench.cpp)
tandem_target_options(sensing_bench)
target_link_libraries(sensing_bench PRIVATE tandem_rehearsal benchmark::benchmark)

add_executable(can_bench can_bench.cpp)
tandem_target_options(can_bench)
target_link_libraries(can_bench PRIVATE tandem_hal_can benchmark::benchmark)

add_executable(render_bench render_bench.cpp)
tandem_target_options(render_bench)
target_link_libraries(render_bench PRIVATE tandem_render benchmark::benchmark)
# The GL calls of the fixed-cost case: OSMesa exports them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA_BENCH REQUIRED IMPORTED_TARGET osmesa)
target_link_libraries(render_bench PRIVATE PkgConfig::OSMESA_BENCH)

# PostgreSQL against SQLite as the shared Global Blackboard (a real server it starts).
add_executable(blackboard_bench blackboard_bench.cpp)
tandem_target_options(blackboard_bench)
target_link_libraries(blackboard_bench PRIVATE tandem_executor tandem_test_postgres benchmark::benchmark)
