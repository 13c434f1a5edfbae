# OSMesa (off-screen GL, its own gl* functions: libGL is not linked), assimp for the
# machine meshes and libpng for frames; all private to render/.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(assimp REQUIRED)
find_package(PNG REQUIRED)
tandem_library(render
  SOURCES image.cpp offscreen.cpp camera.cpp link_poses.cpp meshes.cpp label_font.cpp site_renderer.cpp
          timeline.cpp report.cpp
  DEPS tandem_rehearsal tandem_twin tandem_site)
target_link_libraries(tandem_render PRIVATE PkgConfig::OSMESA assimp::assimp PNG::PNG)
