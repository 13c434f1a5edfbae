tandem_test(twin_test SOURCES world_test.cpp DEPS tandem_twin)
