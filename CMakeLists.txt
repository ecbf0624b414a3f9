cmake_minimum_required(VERSION 3.23)
project(hilde VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "High-order low-diffusion compressible-flow and aeroelastic numerics (header-only)")

option(HILDE_BUILD_TESTS "Build the Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(HILDE_BUILD_EXAMPLES "Build the example drivers" ${PROJECT_IS_TOP_LEVEL})
option(HILDE_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" OFF)
option(HILDE_INSTALL "Generate install rules" ${PROJECT_IS_TOP_LEVEL})
option(HILDE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors in hilde's own targets" OFF)
set(HILDE_SANITIZE "" CACHE STRING "Sanitizers for tests and examples, e.g. address,undefined")
set(HILDE_ARCH "" CACHE STRING
    "-march of hilde's own targets (tests, drivers, benchmarks), e.g. x86-64-v3 or native; empty: the compiler's default")
option(HILDE_ARCH_FMA "With HILDE_ARCH: let the compiler contract a*b+c into FMA (faster; results then differ from the default build in the last bits)" OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(xtensor 0.24 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP COMPONENTS CXX)
find_package(MPI COMPONENTS CXX)  # optional until the multi-block issue

# --- the library -------------------------------------------------------------------------------
add_library(hilde INTERFACE)
add_library(hilde::hilde ALIAS hilde)
target_include_directories(hilde INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hilde INTERFACE cxx_std_20)
target_link_libraries(hilde INTERFACE Eigen3::Eigen xtensor fmt::fmt)

# OpenMP threads inside block loops: opt in with hilde::openmp.
add_library(hilde_openmp INTERFACE)
add_library(hilde::openmp ALIAS hilde_openmp)
set_target_properties(hilde_openmp PROPERTIES EXPORT_NAME openmp)
target_link_libraries(hilde_openmp INTERFACE hilde)
if(OpenMP_CXX_FOUND)
  target_link_libraries(hilde_openmp INTERFACE OpenMP::OpenMP_CXX)
  target_compile_definitions(hilde_openmp INTERFACE HILDE_USE_OPENMP)
endif()

# Blocks over MPI ranks: opt in with hilde::mpi (parallel/mpi_communicator.hpp, the only header
# that includes <mpi.h>). Defined only where MPI was found; hilde::hilde itself never needs MPI.
set(HILDE_EXPORT_TARGETS hilde hilde_openmp)
set(HILDE_WITH_MPI OFF)
if(MPI_CXX_FOUND)
  add_library(hilde_mpi INTERFACE)
  add_library(hilde::mpi ALIAS hilde_mpi)
  set_target_properties(hilde_mpi PROPERTIES EXPORT_NAME mpi)
  target_link_libraries(hilde_mpi INTERFACE hilde MPI::MPI_CXX)
  # OMPI_SKIP_MPICXX: leave out Open MPI's deprecated C++ bindings (hilde uses the C API)
  target_compile_definitions(hilde_mpi INTERFACE HILDE_USE_MPI OMPI_SKIP_MPICXX)
  list(APPEND HILDE_EXPORT_TARGETS hilde_mpi)
  set(HILDE_WITH_MPI ON)
endif()

# --- install / export ----------------------------------------------------------------------------
if(HILDE_INSTALL)
  install(DIRECTORY include/hilde DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS ${HILDE_EXPORT_TARGETS} EXPORT hildeTargets)
  install(EXPORT hildeTargets NAMESPACE hilde:: DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/hilde)
  configure_package_config_file(cmake/hildeConfig.cmake.in ${PROJECT_BINARY_DIR}/hildeConfig.cmake
                                INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/hilde)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/hildeConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/hildeConfig.cmake ${PROJECT_BINARY_DIR}/hildeConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/hilde)
  export(EXPORT hildeTargets NAMESPACE hilde:: FILE ${PROJECT_BINARY_DIR}/hildeTargets.cmake)
endif()

# TOML case files (io/case_file.hpp): the opt-in target hilde::toml and its install rules.
include(cmake/HildeToml.cmake)

# --- own targets -----------------------------------------------------------------------------------
include(cmake/HildeTesting.cmake)

if(HILDE_BUILD_EXAMPLES OR HILDE_BUILD_TESTS)
  add_subdirectory(examples)
endif()
if(HILDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HILDE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
