# Debian's OpenSubdivConfig.cmake names static libraries the package does not
# ship and stops configuration (../shared/DEPENDENCIES.md), so find it by hand.
find_path(OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h)
find_library(OSD_CPU_LIBRARY osdCPU)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenSubdiv REQUIRED_VARS OSD_INCLUDE_DIR OSD_CPU_LIBRARY)
if(OpenSubdiv_FOUND AND NOT TARGET OpenSubdiv::osdCPU)
  add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
  set_target_properties(OpenSubdiv::osdCPU PROPERTIES
    IMPORTED_LOCATION "${OSD_CPU_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${OSD_INCLUDE_DIR}")
endif()
