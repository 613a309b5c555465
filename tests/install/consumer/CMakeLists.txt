# A project outside the tree that uses an installed meshspline as a user's would.
cmake_minimum_required(VERSION 3.25)
project(meshspline_consumer LANGUAGES CXX)
find_package(meshspline 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_compile_features(consumer PRIVATE cxx_std_20)
target_link_libraries(consumer PRIVATE meshspline::meshspline)
