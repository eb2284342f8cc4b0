# A project outside seaforce that uses the installed package, as a user would.
cmake_minimum_required(VERSION 3.22)
project(seaforce_consumer LANGUAGES CXX)
find_package(seaforce 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE seaforce::seaforce)
