# tests for the sph stage are added with oxfric_add_gtest()
