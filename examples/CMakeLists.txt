# Example drivers. Each configuration of the solver is instantiated once, in its own TU
# (docs/contributing.md, "One configuration per TU"), in the static library of its driver,
# hilde_<driver>_lib (the TUs under examples/<driver>/lib/); a driver builds only its own library and
# the ones it uses, so `--target lco2d` does not compile the other drivers' solvers.
# hilde_examples_lib links them all, for the regression and convergence tests.

# What every driver shares: the command line, the shipped data (examples/data/, whose folder is
# baked in so the drivers find their defaults from any working directory and never outside the
# repository), and the source folder (lco2d runs docs/plots/plot_lco.py from it).
add_library(hilde_examples_common STATIC common/cli.cpp common/data.cpp)
target_link_libraries(hilde_examples_common PUBLIC hilde::hilde)
target_include_directories(hilde_examples_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(hilde_examples_common PRIVATE HILDE_EXAMPLES_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
hilde_target_options(hilde_examples_common)

# hilde_add_driver_lib(name [uses...]): the static library of examples/<name>/lib/*.cpp.
# hilde::openmp: the blocks of a grid go to OpenMP threads (OMP_NUM_THREADS; serial without
# OpenMP); the results do not depend on the thread count (docs/parallel.md, tested in
# tests/regression/test_lco2d.cpp).
set(HILDE_DRIVER_LIBS "")
function(hilde_add_driver_lib name)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/lib/*.cpp)
  add_library(hilde_${name}_lib STATIC ${_src})
  target_link_libraries(hilde_${name}_lib PUBLIC hilde_examples_common hilde::openmp)
  foreach(dep ${ARGN})
    target_link_libraries(hilde_${name}_lib PUBLIC hilde_${dep}_lib)
  endforeach()
  if(TARGET hilde::toml)  # case files (io/case_file.hpp)
    target_link_libraries(hilde_${name}_lib PUBLIC hilde::toml)
  endif()
  target_compile_definitions(hilde_${name}_lib PRIVATE HILDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  hilde_target_options(hilde_${name}_lib)
  set(HILDE_DRIVER_LIBS ${HILDE_DRIVER_LIBS} hilde_${name}_lib PARENT_SCOPE)
endfunction()

hilde_add_driver_lib(shock_tube)
hilde_add_driver_lib(isentropic_vortex)
hilde_add_driver_lib(airfoil)  # the airfoil set-up and the viscous solver configurations (steady_airfoil, lco2d, lco3d)
hilde_add_driver_lib(steady_airfoil airfoil)  # plus the Euler configurations and the steady facade
hilde_add_driver_lib(flat_plate)
hilde_add_driver_lib(lco2d airfoil)  # lco2d's solvers and airfoil set-up, not steady_airfoil's Euler ones
hilde_add_driver_lib(lco3d lco2d)  # the 3D solver; lco2d's loop and case keys, steady_airfoil's section

add_library(hilde_examples_lib INTERFACE)
target_link_libraries(hilde_examples_lib INTERFACE ${HILDE_DRIVER_LIBS})

if(HILDE_BUILD_EXAMPLES)
  file(GLOB _drivers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/main.cpp)
  foreach(src ${_drivers})
    get_filename_component(_dir ${src} DIRECTORY)
    get_filename_component(_name ${_dir} NAME)
    add_executable(${_name} ${src})
    if(TARGET hilde_${_name}_lib)
      target_link_libraries(${_name} PRIVATE hilde_${_name}_lib)
    else()  # a driver without a lib/ folder (ogrid)
      target_link_libraries(${_name} PRIVATE hilde_examples_common hilde::openmp)
    endif()
    hilde_target_options(${_name})
  endforeach()
endif()
