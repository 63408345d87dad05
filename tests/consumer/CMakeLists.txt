# A separate project that uses the installed bgonav package the way a downstream OMPL user would:
# find_package(bgonav CONFIG REQUIRED), link bgonav::ompl_plugins, nothing else.
cmake_minimum_required(VERSION 3.16)
project(bgonav_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(bgonav CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE bgonav::ompl_plugins)
