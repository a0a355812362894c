# tests for the coarsegrain stage are added with oxfric_add_gtest()
