add_library(oxfric_probe STATIC
  src/crystal.cpp src/forcefield.cpp src/quadratic_fit.cpp src/scene.cpp src/slabs.cpp
  src/pair_energy.cpp src/lammps_engine.cpp src/probe.cpp src/output.cpp src/plan.cpp src/lammps_errors.cpp src/cli.cpp
  src/scan_state.cpp)
target_include_directories(oxfric_probe PUBLIC include)
target_compile_definitions(oxfric_probe PRIVATE LAMMPS_LIB_MPI)
target_link_libraries(oxfric_probe PUBLIC oxfric_common CLI11::CLI11 Eigen3::Eigen
  PRIVATE Gemmi::headers GSL::gsl LAMMPS::lammps MPI::MPI_CXX ${HDF5_C_LIBRARIES})
target_include_directories(oxfric_probe PRIVATE ${HDF5_C_INCLUDE_DIRS})
# gemmi warns (#warning) that Debian ships stb_sprintf.h separately; that is expected.
target_compile_options(oxfric_probe PRIVATE -Wno-cpp)
