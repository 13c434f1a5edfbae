add_subdirectory(support)
add_subdirectory(common)
add_subdirectory(site)
add_subdirectory(hal)
add_subdirectory(terrain)
add_subdirectory(twin)
add_subdirectory(sensing)
add_subdirectory(rehearsal)
add_subdirectory(planner)
add_subdirectory(executor)
add_subdirectory(apps)
add_subdirectory(render)

# Style never drifts: every C++ file must be clang-format clean.
find_program(CLANG_FORMAT NAMES clang-format-14 clang-format)
if(CLANG_FORMAT)
  add_test(NAME format_check
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${CLANG_FORMAT}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# Folders include only what DESIGN.md's table lets them (shared tool, when present).
set(CHECK_LAYERS ${PROJECT_SOURCE_DIR}/../shared/tools/check-layers)
if(EXISTS ${CHECK_LAYERS})
  add_test(NAME layer_check COMMAND python3 ${CHECK_LAYERS} --strict
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()

# No C++ file over 500 lines (docs/layout.md).
add_test(NAME file_size_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-file-sizes.sh 500)

# The 30-scenario benchmark: every scenario must succeed on the twin in every run of its
# sweep and every broken plan fail for its reason. Optimised builds only: under the
# sanitizers it would take most of CI's hour, and the scenarios' code paths are covered
# by rehearsal_test there.
if(NOT TANDEM_SANITIZE)
  # Three rehearsals per scenario (the nominal one and two varied): the command's
  # default of five takes CI two minutes more.
  add_test(NAME scenario_bench
           COMMAND $<TARGET_FILE:tandem> bench scenarios -o ${CMAKE_BINARY_DIR}/bench --sweep 3
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario_bench PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
  # A fixed sample of the verifier's differential test (tandem bench --mutants): the
  # first 12 mutants of scenario 6's plan (its gate conjuncts and effects dropped),
  # verified and rehearsed twice (nominal and varied). A mutant verified but unsafe on
  # the twin fails it.
  add_test(NAME mutant_sample
           COMMAND $<TARGET_FILE:tandem> scenario scenarios/coordinated/06_load_and_transport.json
                   --mutants --limit 12 --sweep 2
                   -o ${CMAKE_BINARY_DIR}/mutants/06_load_and_transport
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(mutant_sample PROPERTIES TIMEOUT 900)
  # The instruction corpus rehearsed on the twin: a fixed sample of every category on
  # both sites (the first two entries of each paper-site file, the first of each
  # three-carrier file). In full it takes about eight minutes here: `tandem corpus
  # tests/planner/corpus` and `... /three_carriers`. The verifier's count of every entry
  # is rehearsal_test's Corpus test.
  add_test(NAME corpus_sample
           COMMAND $<TARGET_FILE:tandem> corpus tests/planner/corpus --sample 2
                   -o ${CMAKE_BINARY_DIR}/corpus_sample/paper
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME corpus_sample_three_carriers
           COMMAND $<TARGET_FILE:tandem> corpus tests/planner/corpus/three_carriers --sample 1
                   -o ${CMAKE_BINARY_DIR}/corpus_sample/three_carriers
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(corpus_sample corpus_sample_three_carriers PROPERTIES TIMEOUT 600)
  # The LLM path end to end with no network: scenario 6 planned from hand-written
  # cassettes (scripts/record-stand-in-cassettes.sh), the first reply refused by the
  # verifier and repaired in round 2, then rehearsed and judged on the twin.
  add_test(NAME llm_replay_scenario
           COMMAND $<TARGET_FILE:tandem> scenario scenarios/coordinated/06_load_and_transport.json
                   --planner openai --model stand-in --no-structured
                   --base-url http://127.0.0.1:18734/v1 --replay tests/fixtures/cassettes/stand-in
                   -o ${CMAKE_BINARY_DIR}/llm_replay/06_load_and_transport
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(llm_replay_scenario PROPERTIES TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "round 2: [^\n]*passed[^$]*: SUCCESS")
  # The same with the model writing the trees too (--bt-stage llm): its first trees
  # leave a machine out and are sent back; the second round's are rehearsed.
  add_test(NAME llm_replay_trees_scenario
           COMMAND $<TARGET_FILE:tandem> scenario scenarios/coordinated/06_load_and_transport.json
                   --planner openai --model stand-in --no-structured --bt-stage llm
                   --base-url http://127.0.0.1:18734/v1 --replay tests/fixtures/cassettes/stand-in
                   -o ${CMAKE_BINARY_DIR}/llm_replay/06_load_and_transport_trees
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(llm_replay_trees_scenario PROPERTIES TIMEOUT 300
                       PASS_REGULAR_EXPRESSION
                       "stage 2: the model writes the trees[^$]*no tree for[^$]*round 2: [^\n]*passed[^$]*: SUCCESS")
endif()
