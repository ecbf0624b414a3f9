# Google Benchmark micro-benchmarks (docs/contributing.md). Every target is built with -O3 -DNDEBUG
# through hilde_add_benchmark, whatever CMAKE_BUILD_TYPE says. See docs/performance.md.
find_package(benchmark REQUIRED)

hilde_add_benchmark(bench_weno5 reconstruction/bench_weno5.cpp)
hilde_add_benchmark(bench_flux flux/bench_flux.cpp)
hilde_add_benchmark(bench_residual solver/bench_residual.cpp)

# The same residual benchmark with the OpenMP back-end of parallel::for_each_index
# (1 and 2 threads); only when OpenMP was found, otherwise hilde::openmp is serial.
if(OpenMP_CXX_FOUND)
  hilde_add_benchmark(bench_residual_omp solver/bench_residual.cpp)
  target_link_libraries(bench_residual_omp PRIVATE hilde::openmp)
endif()

# The whole multi-block residual on the 193 x 97 ellipse O-grid (tests/support/ellipse_ogrid.hpp):
# serial, on OpenMP threads (1 and 2), and distributed over MPI ranks by a plain driver
# (mpirun -n 2 bench_multiblock_mpi). See docs/performance.md, "Multi-block residual (issue 3)".
hilde_add_benchmark(bench_multiblock solver/bench_multiblock.cpp)
target_include_directories(bench_multiblock PRIVATE ${PROJECT_SOURCE_DIR}/tests)
if(OpenMP_CXX_FOUND)
  hilde_add_benchmark(bench_multiblock_omp solver/bench_multiblock.cpp)
  target_include_directories(bench_multiblock_omp PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(bench_multiblock_omp PRIVATE hilde::openmp)
endif()
if(TARGET hilde::mpi)
  hilde_add_benchmark(bench_multiblock_mpi solver/mpi_multiblock_residual.cpp)
  target_include_directories(bench_multiblock_mpi PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(bench_multiblock_mpi PRIVATE hilde::mpi hilde::openmp)
endif()

# One implicit pseudo iteration (line Gauss-Seidel) against the residual alone, same grid and split
# (docs/performance.md, "Implicit pseudo iteration").
hilde_add_benchmark(bench_implicit solver/bench_implicit.cpp)
target_include_directories(bench_implicit PRIVATE ${PROJECT_SOURCE_DIR}/tests)
if(OpenMP_CXX_FOUND)
  hilde_add_benchmark(bench_implicit_omp solver/bench_implicit.cpp)
  target_include_directories(bench_implicit_omp PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(bench_implicit_omp PRIVATE hilde::openmp)
endif()

# The inner iteration and the physical step of the 2D RANS LCO case (lco2d's solver on Case E's
# 193 x 97 grid), with the left-hand side rebuilt every 1, 3, 10, 1000 iterations
# (docs/performance.md, "Frozen left-hand side"). Needs the drivers' libraries.
if(TARGET hilde_lco2d_lib)
  hilde_add_benchmark(bench_rans_inner solver/bench_rans_inner.cpp)
  target_link_libraries(bench_rans_inner PRIVATE hilde_lco2d_lib)
  target_include_directories(bench_rans_inner PRIVATE ${PROJECT_SOURCE_DIR}/examples)
endif()
# The same inner iteration in 3D against 2D, per cell, with the memory per cell (3D DES issue).
if(TARGET hilde_lco2d_lib AND TARGET hilde::mpi)
  hilde_add_benchmark(bench_rans_inner_mpi solver/mpi_rans_inner.cpp)
  target_link_libraries(bench_rans_inner_mpi PRIVATE hilde_lco2d_lib hilde::mpi hilde::openmp)
  target_include_directories(bench_rans_inner_mpi PRIVATE ${PROJECT_SOURCE_DIR}/examples)
endif()
if(TARGET hilde_lco3d_lib)
  hilde_add_benchmark(bench_rans_inner_3d solver/bench_rans_inner_3d.cpp)
  target_link_libraries(bench_rans_inner_3d PRIVATE hilde_lco3d_lib)
  target_include_directories(bench_rans_inner_3d PRIVATE ${PROJECT_SOURCE_DIR}/examples)
endif()
