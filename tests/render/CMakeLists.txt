tandem_test(render_test SOURCES image_test.cpp link_poses_test.cpp site_renderer_test.cpp
                             timeline_test.cpp
            DEPS tandem_render)

# The report of a real scenario run in headless Chromium: rendered, with its frames,
# and no console errors.
tandem_test(report_browser_test SOURCES report_browser_test.cpp DEPS tandem_render)
target_compile_definitions(report_browser_test PRIVATE TANDEM_BINARY="$<TARGET_FILE:tandem>")
add_dependencies(report_browser_test tandem)
