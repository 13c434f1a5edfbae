find_package(CURL REQUIRED)

# The prompts are files (prompts/*.txt) built into the program as raw strings, so the
# program needs no data directory at run time; `--prompts DIR` overrides any of them.
set(prompt_names site sequence task user repair reply_text reply_json reply_task trees
  trees_user reply_trees_json reply_trees_text repair_trees)
set(TANDEM_PROMPT_ENTRIES "")
foreach(name IN LISTS prompt_names)
  set(file ${CMAKE_CURRENT_SOURCE_DIR}/prompts/${name}.txt)
  file(READ ${file} text)
  string(APPEND TANDEM_PROMPT_ENTRIES "      {\"${name}\", R\"tandem_prompt(${text})tandem_prompt\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endforeach()
configure_file(prompts_embedded.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/prompts_embedded.cpp @ONLY)

tandem_library(planner_llm
  SOURCES http_transport.cpp chat_api.cpp chat_client.cpp cassette.cpp structured_plan.cpp
          repair_loop.cpp tree_stage.cpp
          prompt.cpp llm_planner.cpp ${CMAKE_CURRENT_BINARY_DIR}/prompts_embedded.cpp
  DEPS tandem_planner_sequence tandem_planner_sync tandem_planner_verify CURL::libcurl)
