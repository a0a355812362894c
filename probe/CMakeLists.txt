add_library(oxfric_probe STATIC src/cli.cpp)
target_include_directories(oxfric_probe PUBLIC include)
target_link_libraries(oxfric_probe PUBLIC oxfric_common CLI11::CLI11)
