# One suite per planner subfolder; scripted_site.hpp is shared by the suites that run
# compiled trees.
add_subdirectory(sequence)
add_subdirectory(sync)
add_subdirectory(offline)
add_subdirectory(compile)
add_subdirectory(verify)
add_subdirectory(llm)
