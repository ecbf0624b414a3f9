find_package(Catch2 2.13 REQUIRED)
include(Catch)

# Catch2's main compiled once, shared by every test executable.
add_library(hilde_catch_main STATIC main.cpp)
target_link_libraries(hilde_catch_main PUBLIC Catch2::Catch2)
hilde_target_options(hilde_catch_main)

# hilde_add_test_executable(name label sources...)
# The tests run one thread each (OMP_NUM_THREADS=1: ctest runs them side by side, and spinning
# OpenMP threads of oversubscribed tests are slow); a test that wants threads sets them itself.
function(hilde_add_test_executable name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hilde::hilde hilde_catch_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  hilde_target_options(${name})
  catch_discover_tests(${name} TEST_PREFIX "${label}:" PROPERTIES LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

file(GLOB_RECURSE HILDE_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
hilde_add_test_executable(hilde_unit unit ${HILDE_UNIT_SOURCES})

# Case files need toml11: their test is an executable of its own, so hilde_unit stays toml11-free.
if(TARGET hilde::toml)
  hilde_add_test_executable(hilde_toml_unit unit toml/test_case_file.cpp)
  target_link_libraries(hilde_toml_unit PRIVATE hilde::toml)
endif()

# Python tools: examples/steady_airfoil/grid_convergence.py on synthetic grid families of known
# order (tests/scripts/). Debian's /usr/bin/python3 by default: it has matplotlib for the --plot check.
if(EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the script tests")
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME unit:grid_convergence_script
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_grid_convergence.py
                   ${PROJECT_SOURCE_DIR}/examples/steady_airfoil/grid_convergence.py)
  set_tests_properties(unit:grid_convergence_script PROPERTIES LABELS unit TIMEOUT 60)
  # examples/lco2d/amplitude_map.py with a stand-in for lco2d of known growth law (tests/scripts/)
  add_test(NAME unit:amplitude_map_script
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_amplitude_map.py
                   ${PROJECT_SOURCE_DIR}/examples/lco2d/amplitude_map.py)
  set_tests_properties(unit:amplitude_map_script PROPERTIES LABELS unit TIMEOUT 120)
endif()

file(GLOB HILDE_CONVERGENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/convergence/*.cpp)
if(HILDE_CONVERGENCE_SOURCES)
  hilde_add_test_executable(hilde_convergence convergence ${HILDE_CONVERGENCE_SOURCES})
  target_link_libraries(hilde_convergence PRIVATE hilde_examples_lib)
endif()

file(GLOB HILDE_REGRESSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regression/*.cpp)
if(HILDE_REGRESSION_SOURCES)
  hilde_add_test_executable(hilde_regression regression ${HILDE_REGRESSION_SOURCES})
  target_link_libraries(hilde_regression PRIVATE hilde_examples_lib)
endif()

# Every public header compiles on its own: one generated TU per header.
file(GLOB_RECURSE HILDE_PUBLIC_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/include CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/include/hilde/*.hpp)
if(NOT TARGET hilde::toml)  # these three include <toml.hpp>
  list(FILTER HILDE_PUBLIC_HEADERS EXCLUDE REGEX "^hilde/io/(case_file|case_keys|detail/case_file_text)\\.hpp$")
endif()
set(_surrogates "")
foreach(h ${HILDE_PUBLIC_HEADERS})
  string(REPLACE "/" "_" _n ${h})
  string(REPLACE ".hpp" ".cpp" _n ${_n})
  set(_f ${CMAKE_CURRENT_BINARY_DIR}/surrogates/${_n})
  file(CONFIGURE OUTPUT ${_f} CONTENT "#include <${h}>\n")
  list(APPEND _surrogates ${_f})
endforeach()
add_library(hilde_header_check OBJECT ${_surrogates})
target_link_libraries(hilde_header_check PRIVATE hilde::hilde)
if(TARGET hilde::toml)
  target_link_libraries(hilde_header_check PRIVATE hilde::toml)
endif()
hilde_target_options(hilde_header_check)
# Every public header in one TU: the second compiler's warning check (.ci/sanitizers) needs each
# header compiled once, not once per header (self-containment is the per-header check's job).
set(_all_includes "")
foreach(h ${HILDE_PUBLIC_HEADERS})
  if(NOT MPI_CXX_FOUND AND h STREQUAL "hilde/parallel/mpi_communicator.hpp")
    continue()
  endif()
  string(APPEND _all_includes "#include <${h}>\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/surrogates_all/all_headers.cpp CONTENT "${_all_includes}")
add_library(hilde_header_check_all OBJECT ${CMAKE_CURRENT_BINARY_DIR}/surrogates_all/all_headers.cpp)
target_link_libraries(hilde_header_check_all PRIVATE hilde::hilde)
if(TARGET hilde::toml)
  target_link_libraries(hilde_header_check_all PRIVATE hilde::toml)
endif()
hilde_target_options(hilde_header_check_all)

# find_package(hilde) from an installed prefix: install this tree, build a consumer against it.
if(HILDE_INSTALL)
  add_test(NAME packaging:find_package_consumer
           COMMAND ${CMAKE_COMMAND}
             -DHILDE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
             -DHILDE_BINARY_DIR=${PROJECT_BINARY_DIR}
             -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_check
             -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_consumer.cmake)
  set_tests_properties(packaging:find_package_consumer PROPERTIES LABELS packaging)
endif()

# The repository stands alone: a copy of it in an empty temporary folder (no design folder beside
# it) builds lco2d and runs its built-in default case from another directory (docs/contributing.md).
find_program(HILDE_BASH bash)
if(HILDE_BASH)
  add_test(NAME packaging:standalone_clone
           COMMAND ${HILDE_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_standalone.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CXX_COMPILER})
  # the longest test (an -O0 build of lco2d): started first, so the others fill the second core
  # beside it instead of leaving it to run alone at the end
  set_tests_properties(packaging:standalone_clone PROPERTIES LABELS packaging TIMEOUT 1800 COST 10000)
endif()

# MPI: the distributed multi-block solver on 1, 2 and 4 ranks (oversubscribed where the machine
# has fewer cores) and with 2 OpenMP threads per rank; each run compares itself with serial runs
# inside the program (tests/mpi/test_mpi_multiblock.cpp has its own main, which starts MPI).
# mpi_communicator.hpp is the only header needing MPI's include path in the header check.
if(MPI_CXX_FOUND)
  target_link_libraries(hilde_header_check PRIVATE MPI::MPI_CXX)
  target_link_libraries(hilde_header_check_all PRIVATE MPI::MPI_CXX)
  add_executable(hilde_mpi_multiblock mpi/test_mpi_multiblock.cpp)
  target_link_libraries(hilde_mpi_multiblock PRIVATE hilde::mpi hilde::openmp Catch2::Catch2)
  target_include_directories(hilde_mpi_multiblock PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  hilde_target_options(hilde_mpi_multiblock)
  foreach(n 1 2 4)
    add_test(NAME mpi:multiblock_np${n}
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${n}
                     $<TARGET_FILE:hilde_mpi_multiblock>)
    set_tests_properties(mpi:multiblock_np${n} PROPERTIES LABELS mpi PROCESSORS ${n} TIMEOUT 600
                         ENVIRONMENT OMP_NUM_THREADS=1)
  endforeach()
  foreach(n 1 2)
    add_test(NAME mpi:multiblock_np${n}_omp2
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe --bind-to none ${MPIEXEC_NUMPROC_FLAG}
                     ${n} $<TARGET_FILE:hilde_mpi_multiblock>)
    # passive waiting: spinning threads of oversubscribed ranks made this run 10x slower on a
    # loaded machine; results do not depend on the wait policy
    set_tests_properties(mpi:multiblock_np${n}_omp2 PROPERTIES LABELS mpi PROCESSORS 2 TIMEOUT 600
                         ENVIRONMENT "OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive")
  endforeach()
else()
  # without MPI the one MPI header cannot compile: leave its generated TU out of the check
  set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/surrogates/hilde_parallel_mpi_communicator.cpp
                              PROPERTIES HEADER_FILE_ONLY ON)
endif()
