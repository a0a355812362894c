configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/oxfric/common/version.hpp @ONLY)
# The git revision every output records, taken at build time (cmake/git_revision.cmake).
set(OXFRIC_GIT_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.cpp)
set(OXFRIC_GIT_ARGS -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${OXFRIC_GIT_CPP} -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${OXFRIC_GIT_ARGS})  # so that the file exists
add_custom_target(oxfric_git_revision COMMAND ${CMAKE_COMMAND} ${OXFRIC_GIT_ARGS}
  BYPRODUCTS ${OXFRIC_GIT_CPP} VERBATIM)
add_library(oxfric_common STATIC
  src/errors.cpp src/yaml_reader.cpp src/atomic_file.cpp src/log.cpp src/hash.cpp src/run_info.cpp
  src/signals.cpp src/run_folder.cpp ${OXFRIC_GIT_CPP})
add_dependencies(oxfric_common oxfric_git_revision)
target_include_directories(oxfric_common PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(oxfric_common PUBLIC yaml-cpp)
