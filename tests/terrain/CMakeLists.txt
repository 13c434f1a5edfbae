tandem_test(terrain_test SOURCES heightfield_test.cpp containers_test.cpp DEPS tandem_terrain)
