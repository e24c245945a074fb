# A tiny project that uses roughcool as an installed package, exactly as a user would.
cmake_minimum_required(VERSION 3.25)
project(roughcool_consumer LANGUAGES C CXX)
find_package(roughcool 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE roughcool::theory)
