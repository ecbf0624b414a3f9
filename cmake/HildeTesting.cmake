# Helpers for hilde's own targets: warnings, sanitizers, tests and benchmarks.

# Warning flags for every hilde-built target (g++ 12 and clang 14 must stay clean).
function(hilde_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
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
endfunction()
