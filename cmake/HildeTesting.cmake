# Helpers for hilde's own targets: warnings, sanitizers, tests and benchmarks.

# -march of hilde's own targets (HILDE_ARCH); without HILDE_ARCH_FMA no contraction into FMA, so
# the results stay those of the default build (docs/performance.md, "Instruction set").
function(hilde_arch_options target)
  if(HILDE_ARCH)
    target_compile_options(${target} PRIVATE -march=${HILDE_ARCH})
    if(NOT HILDE_ARCH_FMA)
      target_compile_options(${target} PRIVATE -ffp-contract=off)
    endif()
  endif()
endfunction()

# Warning flags for every hilde-built target (g++ 12 and clang 14 must stay clean).
function(hilde_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  hilde_arch_options(${target})
  if(HILDE_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(HILDE_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${HILDE_SANITIZE} -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${HILDE_SANITIZE})
  endif()
endfunction()

# hilde_add_benchmark(name source...) -- always -O3 -DNDEBUG, whatever the build type.
function(hilde_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hilde::hilde benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  target_compile_options(${name} PRIVATE -O3 -DNDEBUG -Wall -Wextra -Wpedantic)
  hilde_arch_options(${name})
endfunction()
