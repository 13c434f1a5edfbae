tandem_test(sensing_test SOURCES fixtures_test.cpp DEPS tandem_sensing)
