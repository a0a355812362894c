# gemmi-dev (Debian) ships headers only and no CMake config. Its CIF parser needs
# PEGTL (tao-pegtl-dev) and its image code stb (libstb-dev), both header-only.
find_path(GEMMI_INCLUDE_DIR gemmi/smcif.hpp)
find_path(PEGTL_INCLUDE_DIR tao/pegtl.hpp)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Gemmi REQUIRED_VARS GEMMI_INCLUDE_DIR PEGTL_INCLUDE_DIR)
if(Gemmi_FOUND AND NOT TARGET Gemmi::headers)
  add_library(Gemmi::headers INTERFACE IMPORTED)
  set_target_properties(Gemmi::headers PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${GEMMI_INCLUDE_DIR};${PEGTL_INCLUDE_DIR}")
endif()
