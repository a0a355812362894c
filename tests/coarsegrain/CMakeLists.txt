oxfric_add_gtest(test_coarsegrain
  SOURCES test_tables.cpp test_inputs.cpp test_params_io.cpp test_cli.cpp
  LIBS oxfric_coarsegrain oxfric_common
  LABEL fast)
oxfric_add_gtest(test_coarsegrain_counts SOURCES test_counts.cpp
  LIBS oxfric_coarsegrain oxfric_common LABEL fast)
# test_cli.cpp also runs build/bin/oxfric for the exit status; it skips that test when the
# binary has not been built (a full build, as 'make test' does, builds it first).
