# Debian's BulletConfig.cmake has broken paths: CMake's own FindBullet works (DESIGN.md).
find_package(Bullet REQUIRED)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
tandem_library(twin
  SOURCES machine_spec.cpp axis.cpp excavator_kinematics.cpp track_drive.cpp ground_contact.cpp
          excavator_motion.cpp carrier_motion.cpp collision_scene.cpp world.cpp state_hash.cpp
          record_commands.cpp ray_caster.cpp scene_changes.cpp ray_noise.cpp lidar.cpp
  DEPS tandem_site tandem_terrain tandem_hal)
# Bullet and urdfdom stay private: nothing outside twin/ sees their headers.
target_include_directories(tandem_twin SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(tandem_twin PRIVATE ${BULLET_LIBRARIES} urdfdom::urdfdom_model tinyxml2::tinyxml2)
