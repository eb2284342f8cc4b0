cmake_minimum_required(VERSION 3.22)
# C: the C ABI's tests and users (include/seaforce/c/, tests/c/).
project(seaforce VERSION 0.1.0 DESCRIPTION "Robust force control of series elastic actuators"
        LANGUAGES CXX C)

option(SEAFORCE_BUILD_APPS "Build the seaforce command-line tool" ON)
option(SEAFORCE_BUILD_RT "Build the real-time runner and hardware backends" ON)
option(SEAFORCE_BUILD_PYTHON "Build the Python bindings" ON)
option(SEAFORCE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SEAFORCE_BUILD_EXAMPLES "Build the C++ examples" ON)
option(SEAFORCE_WITH_MUJOCO "Build the MuJoCo plant backend (libmujoco-dev)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CTest)
# SEAFORCE_SANITIZE=address,undefined (a list): the seaforce_sanitize target, linked below.
include(cmake/SeaforceSanitize.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Warnings live on a private interface target so that users of the installed package do not
# inherit them.
add_library(seaforce_warnings INTERFACE)
target_compile_options(seaforce_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                   -Wno-sign-conversion)

# The core library: model, control, sim, analysis. Depends on Eigen alone, so that the
# controllers can be dropped into firmware-like code.
file(GLOB_RECURSE SEAFORCE_CORE_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/src/core/*.cpp ${PROJECT_SOURCE_DIR}/src/model/*.cpp
     ${PROJECT_SOURCE_DIR}/src/control/*.cpp ${PROJECT_SOURCE_DIR}/src/sim/*.cpp
     ${PROJECT_SOURCE_DIR}/src/analysis/*.cpp)
add_library(seaforce ${SEAFORCE_CORE_SOURCES})
add_library(seaforce::seaforce ALIAS seaforce)
target_include_directories(seaforce PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(seaforce PUBLIC Eigen3::Eigen $<BUILD_INTERFACE:seaforce_sanitize>
                               PRIVATE $<BUILD_INTERFACE:seaforce_warnings>)
# A sanitized library is only usable with the sanitizer runtime linked in.
target_link_options(seaforce INTERFACE $<INSTALL_INTERFACE:${SEAFORCE_SANITIZE_LINK_FLAGS}>)
target_compile_features(seaforce PUBLIC cxx_std_20)
# No fused multiply-add contraction: GCC and Clang would fuse different a * b + c on targets
# with FMA, and seeded runs must give the same numbers with either (core/portable_random.hpp).
target_compile_options(seaforce PRIVATE -ffp-contract=off)

# The version and git revision, for --version and every output's metadata.
include(cmake/build_info.cmake)

# Configuration files (YAML) for scenarios: used by the CLI and the Python bindings.
find_package(yaml-cpp REQUIRED)
file(GLOB_RECURSE SEAFORCE_CONFIG_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/config/*.cpp)
if(SEAFORCE_CONFIG_SOURCES)
  add_library(seaforce_config ${SEAFORCE_CONFIG_SOURCES})
  add_library(seaforce::config ALIAS seaforce_config)
  target_link_libraries(seaforce_config PUBLIC seaforce PRIVATE yaml-cpp
                                                                $<BUILD_INTERFACE:seaforce_warnings>)
  set_target_properties(seaforce_config PROPERTIES EXPORT_NAME config)
endif()

# The sweep (grid, Monte Carlo draws, run plan, parallel runs, statistics, shards): for the CLI,
# the Python bindings and users' own programs.
file(GLOB SEAFORCE_SWEEP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/sweep/*.cpp)
if(SEAFORCE_SWEEP_SOURCES AND TARGET seaforce_config)
  add_library(seaforce_sweep ${SEAFORCE_SWEEP_SOURCES})
  add_library(seaforce::sweep ALIAS seaforce_sweep)
  set_target_properties(seaforce_sweep PROPERTIES EXPORT_NAME sweep)
  target_link_libraries(seaforce_sweep PUBLIC seaforce_config Threads::Threads
                                       PRIVATE $<BUILD_INTERFACE:seaforce_warnings>)
  # The perturbation draws are seeded numbers that must not depend on the compiler (as the core's).
  target_compile_options(seaforce_sweep PRIVATE -ffp-contract=off)
endif()

# Robust tuning over the sweep's Monte Carlo samples, with pagmo's CMA-ES (libpagmo-dev): for the
# CLI and users' own programs.
file(GLOB SEAFORCE_TUNE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/tune/*.cpp)
if(SEAFORCE_TUNE_SOURCES AND TARGET seaforce_sweep)
  find_package(pagmo CONFIG REQUIRED)
  add_library(seaforce_tune ${SEAFORCE_TUNE_SOURCES})
  add_library(seaforce::tune ALIAS seaforce_tune)
  set_target_properties(seaforce_tune PROPERTIES EXPORT_NAME tune)
  target_link_libraries(seaforce_tune PUBLIC seaforce_sweep
                                      PRIVATE Pagmo::pagmo $<BUILD_INTERFACE:seaforce_warnings>)
endif()

add_subdirectory(src/io)
if(TARGET seaforce_config)
  # The headers of `seaforce export-firmware`, and the C ABI's shared library.
  add_subdirectory(src/embedded)
  add_subdirectory(src/c)
endif()
# Identification from logged runs (Ceres): needs the field table of seaforce_config.
if(TARGET seaforce_config)
  add_subdirectory(src/identification)
  # Calibration to the paper's reported numbers (NLopt): needs the field table too.
  add_subdirectory(src/calibration)
endif()

if(SEAFORCE_WITH_MUJOCO)
  include(cmake/seaforceFindMujoco.cmake)
  if(seaforce_libmujoco_FOUND)
    add_subdirectory(src/mujoco)
  else()
    message(WARNING "MuJoCo not found (apt-get install libmujoco-dev): MuJoCo backend disabled")
    set(SEAFORCE_WITH_MUJOCO OFF)
  endif()
endif()

if(SEAFORCE_BUILD_RT)
  add_subdirectory(src/rt)
  # The live monitor of `seaforce run` (src/monitor), with Debian's cpp-httplib.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB IMPORTED_TARGET cpp-httplib)
  if(HTTPLIB_FOUND AND TARGET seaforce_config)
    add_subdirectory(src/monitor)
  else()
    message(WARNING "cpp-httplib not found (apt-get install libcpp-httplib-dev): `seaforce run "
                    "--monitor` disabled")
  endif()
endif()
# Processor-in-the-loop: the controllers on an emulated Cortex-M (docs/embedded.md).
include(cmake/seaforceFirmware.cmake)
add_subdirectory(src/pil)
if(SEAFORCE_BUILD_APPS)
  add_subdirectory(apps/seaforce)
endif()
if(SEAFORCE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(SEAFORCE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SEAFORCE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# Installation and package export (cmake/seaforceConfig.cmake.in): find_package(seaforce) gives
# seaforce::seaforce, seaforce::config, seaforce::io, seaforce::sweep, seaforce::build_info,
# seaforce::embedded, seaforce::control (the C ABI, libseaforce_control.so) and, when built,
# seaforce::rt; find_package(seaforce COMPONENTS mujoco) adds seaforce::mujoco. Every library
# whose headers are installed is exported. pkg-config users get the same libraries from seaforce.pc.
include(CMakePackageConfigHelpers)
set(seaforce_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/seaforce)
install(TARGETS seaforce seaforce_build_info seaforce_config seaforce_io seaforce_sweep
                seaforce_embedded seaforce_control EXPORT seaforceTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT seaforceTargets NAMESPACE seaforce:: DESTINATION ${seaforce_package_dir})
# The optional libraries have export sets of their own, which the package config loads when they
# were installed (rt) or asked for (mujoco).
set(SEAFORCE_PACKAGE_HAS_RT OFF)
if(TARGET seaforce_rt)
  set(SEAFORCE_PACKAGE_HAS_RT ON)
  install(TARGETS seaforce_rt EXPORT seaforceRtTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT seaforceRtTargets NAMESPACE seaforce:: DESTINATION ${seaforce_package_dir})
endif()
set(SEAFORCE_PACKAGE_HAS_MUJOCO OFF)
if(TARGET seaforce_mujoco)
  set(SEAFORCE_PACKAGE_HAS_MUJOCO ON)
  install(TARGETS seaforce_mujoco EXPORT seaforceMujocoTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT seaforceMujocoTargets NAMESPACE seaforce:: DESTINATION ${seaforce_package_dir})
  install(FILES cmake/seaforceFindMujoco.cmake DESTINATION ${seaforce_package_dir})
endif()
# tune (pagmo), identification (Ceres) and calibration (NLopt) are components of their own
# (find_package(seaforce COMPONENTS tune identification calibration)), each with its export set,
# so that a user of the core libraries needs none of these optimisers. The headers of a component
# whose library was not built could not be linked, and are left out.
set(seaforce_unbuilt_headers)
foreach(component tune identification calibration)
  string(TOUPPER ${component} upper)
  set(SEAFORCE_PACKAGE_HAS_${upper} OFF)
  if(TARGET seaforce_${component})
    set(SEAFORCE_PACKAGE_HAS_${upper} ON)
    install(TARGETS seaforce_${component} EXPORT seaforce_${component}Targets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(EXPORT seaforce_${component}Targets NAMESPACE seaforce::
            DESTINATION ${seaforce_package_dir})
  else()
    list(APPEND seaforce_unbuilt_headers PATTERN ${component} EXCLUDE)
  endif()
endforeach()
if(TARGET seaforce_identification)
  install(FILES cmake/seaforceFindCeres.cmake DESTINATION ${seaforce_package_dir})
endif()
install(DIRECTORY include/seaforce DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        ${seaforce_unbuilt_headers})
configure_package_config_file(cmake/seaforceConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/seaforceConfig.cmake
                              INSTALL_DESTINATION ${seaforce_package_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/seaforceConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/seaforceConfig.cmake
              ${PROJECT_BINARY_DIR}/seaforceConfigVersion.cmake
        DESTINATION ${seaforce_package_dir})
include(cmake/seaforce_pkgconfig.cmake)
