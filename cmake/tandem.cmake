# Helpers shared by every folder's CMakeLists.txt.

# Flags for our own targets only: third-party headers come in as SYSTEM includes
# through their imported targets, so -Werror never fires on them.
function(tandem_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wnon-virtual-dtor -Wpedantic)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 reports false -Wrestrict on std::string concatenation at -O2/-O3
    # (GCC bug 105329); keep the rest of -Werror.
    target_compile_options(${target} PRIVATE -Wshadow=local -Wno-restrict)
    if(TANDEM_SANITIZE)
      # With ASan instrumentation GCC 12 reports std::variant<..., std::string> members
      # as maybe-uninitialized (false positives); the Release build keeps the warning.
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
  else()
    target_compile_options(${target} PRIVATE -Wshadow-uncaptured-local)
  endif()
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

if(TANDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

if(TANDEM_FUZZ)
  # Coverage instrumentation for every library the fuzzers reach, not only the targets.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# tandem_library(NAME folder SOURCES ... DEPS ...): the library of one folder,
# named tandem_<folder>, with the repo root as include path.
function(tandem_library folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(tandem_${folder} STATIC ${ARG_SOURCES})
  tandem_target_options(tandem_${folder})
  target_link_libraries(tandem_${folder} PUBLIC ${ARG_DEPS})
endfunction()

# tandem_test(NAME sources... DEPS ... [SERIAL]): one GoogleTest executable, tests
# discovered into CTest, run from the repo root so fixtures resolve by path. SERIAL:
# its tests run alone (several processes on the wall clock, which a test running
# beside them would starve).
function(tandem_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  tandem_target_options(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  if(ARG_SERIAL)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                         DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
