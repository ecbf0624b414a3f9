find_package(Catch2 2.13 REQUIRED)
include(Catch)

# Catch2's main compiled once, shared by every test executable.
add_library(hilde_catch_main STATIC main.cpp)
target_link_libraries(hilde_catch_main PUBLIC Catch2::Catch2)
hilde_target_options(hilde_catch_main)

# hilde_add_test_executable(name label sources...)
function(hilde_add_test_executable name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hilde::hilde hilde_catch_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  hilde_target_options(${name})
  catch_discover_tests(${name} TEST_PREFIX "${label}:" PROPERTIES LABELS ${label})
endfunction()

file(GLOB_RECURSE HILDE_UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
hilde_add_test_executable(hilde_unit unit ${HILDE_UNIT_SOURCES})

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
hilde_target_options(hilde_header_check)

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
