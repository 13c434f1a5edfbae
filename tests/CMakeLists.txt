add_subdirectory(site)
add_subdirectory(terrain)
add_subdirectory(twin)
add_subdirectory(sensing)
add_subdirectory(rehearsal)
add_subdirectory(planner)
add_subdirectory(executor)
add_subdirectory(apps)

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
