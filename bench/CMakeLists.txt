# Google Benchmark micro-benchmarks (STYLE.md section 6). Every target is built with -O3 -DNDEBUG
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
