# What several test folders share: a real PostgreSQL server started for a test.
find_package(PostgreSQL REQUIRED)
file(GLOB TANDEM_PG_BINDIRS LIST_DIRECTORIES true /usr/lib/postgresql/*/bin)
find_program(TANDEM_PG_CTL pg_ctl HINTS ${TANDEM_PG_BINDIRS})
if(NOT TANDEM_PG_CTL)
  message(FATAL_ERROR "PostgreSQL's server (pg_ctl, initdb) is not installed: the tests start a "
                      "real server. Run scripts/install-deps.sh.")
endif()
get_filename_component(TANDEM_PG_BINDIR ${TANDEM_PG_CTL} DIRECTORY)
add_library(tandem_test_postgres STATIC postgres_server.cpp)
tandem_target_options(tandem_test_postgres)
target_compile_definitions(tandem_test_postgres PRIVATE TANDEM_PG_BINDIR="${TANDEM_PG_BINDIR}")
target_link_libraries(tandem_test_postgres PUBLIC PostgreSQL::PostgreSQL)
