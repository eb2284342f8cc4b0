# A project outside seaforce that uses the installed package, as a user would: every exported
# library, and the MuJoCo component when the package was built with it (CONSUMER_WITH_MUJOCO,
# set by run_install_test.sh), so that a package missing it fails here; and the optimiser
# components (tune, identification, calibration) with a header of each; and a C program on the
# C ABI's shared library (seaforce::control).
cmake_minimum_required(VERSION 3.22)
project(seaforce_consumer LANGUAGES CXX C)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
option(CONSUMER_WITH_MUJOCO "Require the package's mujoco component" OFF)
set(components tune identification calibration)
if(CONSUMER_WITH_MUJOCO)
  list(APPEND components mujoco)
endif()
find_package(seaforce 0.1 REQUIRED COMPONENTS ${components})

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE seaforce::seaforce seaforce::config seaforce::io
                                       seaforce::rt)
if(CONSUMER_WITH_MUJOCO)
  target_link_libraries(consumer PRIVATE seaforce::mujoco)
  target_compile_definitions(consumer PRIVATE CONSUMER_WITH_MUJOCO=1)
endif()

add_executable(optimisers optimisers.cpp)
target_link_libraries(optimisers PRIVATE seaforce::tune seaforce::identification
                                         seaforce::calibration seaforce::config)

# The C ABI from C: libseaforce_control.so through its exported target.
add_executable(c_consumer ../c_consumer.c)
set_target_properties(c_consumer PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_link_libraries(c_consumer PRIVATE seaforce::control m)
