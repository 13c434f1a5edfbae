tandem_test(twin_test SOURCES world_test.cpp soil_mass_test.cpp kinematics_test.cpp site_reach_test.cpp twin_errors_test.cpp lidar_test.cpp ray_noise_test.cpp
                           dig_search_test.cpp ground_contact_test.cpp spill_test.cpp
           DEPS tandem_twin)
