add_library(oxfric_coarsegrain STATIC src/cli.cpp)
target_include_directories(oxfric_coarsegrain PUBLIC include)
target_link_libraries(oxfric_coarsegrain PUBLIC oxfric_common CLI11::CLI11)
