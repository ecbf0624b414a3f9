# Opt-in case-file support: hilde::toml = hilde::hilde + toml11 (Debian 12: libtoml11-dev 3.7.1,
# header-only, CMake target toml11::toml11). Only what includes <hilde/io/case_file.hpp> links it,
# so users of the numerics alone never need toml11.
#
# Include from the top-level CMakeLists.txt after the hilde target and the install block:
#   include(cmake/HildeToml.cmake)
# Our own drivers and tests read case files, so toml11 is required when they are built; a parent
# project that only consumes hilde gets hilde::toml when toml11 happens to be installed.
if(HILDE_BUILD_TESTS OR HILDE_BUILD_EXAMPLES)
  find_package(toml11 3.7 REQUIRED)
else()
  find_package(toml11 3.7 QUIET)
endif()

if(toml11_FOUND)
  add_library(hilde_toml INTERFACE)
  add_library(hilde::toml ALIAS hilde_toml)
  set_target_properties(hilde_toml PROPERTIES EXPORT_NAME toml)
  target_link_libraries(hilde_toml INTERFACE hilde toml11::toml11)

  # Its own export set, so an installed hilde without toml11 still loads; hildeConfig.cmake
  # includes hildeTomlTargets.cmake only when toml11 is found (find_package(hilde COMPONENTS toml)).
  if(HILDE_INSTALL)
    install(TARGETS hilde_toml EXPORT hildeTomlTargets)
    install(EXPORT hildeTomlTargets NAMESPACE hilde:: DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/hilde)
    export(EXPORT hildeTomlTargets NAMESPACE hilde:: FILE ${PROJECT_BINARY_DIR}/hildeTomlTargets.cmake)
  endif()
else()
  message(STATUS "hilde: toml11 not found, hilde::toml (case files, io/case_file.hpp) not available")
endif()
