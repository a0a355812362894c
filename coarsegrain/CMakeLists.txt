# Stage 2 (coarse-graining). The SPH stage links this library for read_params(), so it
# depends on yaml-cpp and oxfric_common only (CLI11 is header-only, for cli.cpp).
add_library(oxfric_coarsegrain STATIC
  src/cli.cpp src/compute.cpp src/inputs.cpp src/params_io.cpp src/quantity_io.cpp)
target_include_directories(oxfric_coarsegrain PUBLIC include)
target_link_libraries(oxfric_coarsegrain PUBLIC oxfric_common yaml-cpp CLI11::CLI11)
