cmake_minimum_required(VERSION 3.18)
project(oxfric VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)

option(OXFRIC_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(OXFRIC_NATIVE "Tune for the build machine (-march=native)" OFF)
if(OXFRIC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(OXFRIC_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra)

# Every dependency is a Debian package found by find_package.
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(LAMMPS REQUIRED)          # liblammps-dev (+ lammps, whose binary its CMake config checks for)
find_package(GSL REQUIRED)             # libgsl-dev
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # libeigen3-dev
find_package(yaml-cpp REQUIRED)        # libyaml-cpp-dev
find_package(HDF5 REQUIRED COMPONENTS C)     # libhdf5-dev
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(GTest REQUIRED)           # libgtest-dev
find_package(CLI11 REQUIRED)           # libcli11-dev
find_package(hwy REQUIRED)             # libhwy-dev (Google Highway: the SPH pair loop's SIMD)
find_package(Gemmi REQUIRED)           # gemmi-dev (+ tao-pegtl-dev, libstb-dev); cmake/FindGemmi.cmake

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(OXFRIC_DATA_DIR ${CMAKE_SOURCE_DIR}/data)

add_subdirectory(common)
add_subdirectory(probe)
add_subdirectory(coarsegrain)
add_subdirectory(sph)
add_subdirectory(study)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
