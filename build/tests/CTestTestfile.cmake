# CMake generated Testfile for 
# Source directory: /work/main/tests
# Build directory: /work/main/build/tests
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build/tests/hilde_unit_include-b12d07c.cmake")
add_test([=[packaging:find_package_consumer]=] "/usr/bin/cmake" "-DHILDE_SOURCE_DIR=/work/main" "-DHILDE_BINARY_DIR=/work/main/build" "-DWORK_DIR=/work/main/build/tests/consumer_check" "-DCXX_COMPILER=/usr/bin/c++" "-P" "/work/main/tests/packaging/check_consumer.cmake")
set_tests_properties([=[packaging:find_package_consumer]=] PROPERTIES  LABELS "packaging" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;50;add_test;/work/main/tests/CMakeLists.txt;0;")
