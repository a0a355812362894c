add_library(oxfric_sph STATIC src/cli.cpp)
target_include_directories(oxfric_sph PUBLIC include)
target_link_libraries(oxfric_sph PUBLIC oxfric_common CLI11::CLI11)
