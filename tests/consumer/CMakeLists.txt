# A tiny downstream project: uses one installed hilde header through find_package(hilde).
cmake_minimum_required(VERSION 3.23)
project(hilde_consumer LANGUAGES CXX)
find_package(hilde 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hilde::hilde)
