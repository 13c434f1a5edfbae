# Fuzz targets. With TANDEM_FUZZ (clang) they link libFuzzer; otherwise they link a
# replay driver and their seed corpus runs as a test.
set(TANDEM_FUZZERS action_sequence:tandem_planner site_loader:tandem_site
    tree_xml:tandem_executor script:tandem_executor instruction:tandem_planner
    tree_lifter:tandem_planner pcd:tandem_sensing llm_reply:tandem_planner_llm
    instruction_corpus:tandem_rehearsal_corpus_file can_frames:tandem_hal_can
    replay:tandem_rehearsal_replay)
foreach(entry ${TANDEM_FUZZERS})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 lib)
  if(TANDEM_FUZZ)
    add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
    target_compile_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name}_fuzzer ${name}_fuzzer.cpp replay_main.cpp)
    add_test(NAME ${name}_fuzzer_corpus
             COMMAND ${name}_fuzzer ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  endif()
  tandem_target_options(${name}_fuzzer)
  target_link_libraries(${name}_fuzzer PRIVATE ${lib})
endforeach()
