tandem_test(common_test SOURCES flag_value_test.cpp suggest_test.cpp DEPS tandem_common)
