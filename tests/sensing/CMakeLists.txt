tandem_test(sensing_test SOURCES fixtures_test.cpp height_grid_test.cpp DEPS tandem_sensing)
