# PCL's io component needs the C language (the top-level project enables it).
find_package(PCL 1.10 REQUIRED COMPONENTS common io)
find_package(octomap REQUIRED)
tandem_library(sensing
  SOURCES pcd_io.cpp plane_fit.cpp height_grid.cpp clusters.cpp bed_pose.cpp volume.cpp flag_rules.cpp occupancy.cpp
  DEPS tandem_site)
# PCL and OctoMap stay private: nothing outside sensing/ sees their headers.
target_include_directories(tandem_sensing SYSTEM PRIVATE ${PCL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(tandem_sensing PRIVATE ${PCL_LIBRARIES} octomap octomath)
