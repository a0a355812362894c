oxfric_add_gtest(test_common SOURCES test_common.cpp LIBS oxfric_common)
