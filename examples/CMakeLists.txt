# Example drivers. Each configuration of the solver is instantiated once, in its own TU, inside
# hilde_examples_lib (STYLE.md section 8); the drivers and the regression tests link that library.
file(GLOB HILDE_EXAMPLE_LIB_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*/lib/*.cpp)
add_library(hilde_examples_lib STATIC ${HILDE_EXAMPLE_LIB_SOURCES} common/cli.cpp)
# hilde::openmp: the blocks of a grid go to OpenMP threads (OMP_NUM_THREADS; serial without
# OpenMP); the results do not depend on the thread count (docs/parallel.md, tested in
# tests/regression/test_lco2d.cpp)
target_link_libraries(hilde_examples_lib PUBLIC hilde::openmp)
if(TARGET hilde::toml)  # steady_airfoil reads TOML case files (io/case_file.hpp)
  target_link_libraries(hilde_examples_lib PUBLIC hilde::toml)
endif()
target_include_directories(hilde_examples_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# lco2d runs docs/plots/plot_lco.py from the source tree
target_compile_definitions(hilde_examples_lib PRIVATE HILDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hilde_target_options(hilde_examples_lib)

if(HILDE_BUILD_EXAMPLES)
  file(GLOB _drivers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/main.cpp)
  foreach(src ${_drivers})
    get_filename_component(_dir ${src} DIRECTORY)
    get_filename_component(_name ${_dir} NAME)
    add_executable(${_name} ${src})
    target_link_libraries(${_name} PRIVATE hilde_examples_lib)
    hilde_target_options(${_name})
  endforeach()
endif()
