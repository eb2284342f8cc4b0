# seaforce_identification: fitting plant and human fields to a logged run (docs/identification.md).
# Its own library because it needs Ceres (Debian's libceres-dev) and the field table of
# seaforce_config, while the core library depends on Eigen alone.
#
# Ceres' CMake package needs glog's, and Debian's glog package needs the libunwind-dev of
# nongnu.org, which cannot be installed beside the libunwind-14-dev that libc++-14-dev brings:
# glog-config then fails to find "Unwind". libceres.so links glog itself, so when the package
# cannot be loaded the library and its headers are found directly.
find_package(Ceres QUIET)
if(TARGET Ceres::ceres)
  set(SEAFORCE_CERES_TARGET Ceres::ceres)
else()
  find_path(SEAFORCE_CERES_INCLUDE_DIR ceres/ceres.h REQUIRED)
  find_library(SEAFORCE_CERES_LIBRARY ceres REQUIRED)
  find_library(SEAFORCE_GLOG_LIBRARY glog REQUIRED)
  add_library(seaforce_ceres INTERFACE)
  target_include_directories(seaforce_ceres INTERFACE ${SEAFORCE_CERES_INCLUDE_DIR})
  target_link_libraries(seaforce_ceres INTERFACE ${SEAFORCE_CERES_LIBRARY} ${SEAFORCE_GLOG_LIBRARY}
                                                 Eigen3::Eigen)
  set(SEAFORCE_CERES_TARGET seaforce_ceres)
endif()

file(GLOB SEAFORCE_IDENTIFICATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(seaforce_identification ${SEAFORCE_IDENTIFICATION_SOURCES})
add_library(seaforce::identification ALIAS seaforce_identification)
target_link_libraries(seaforce_identification PUBLIC seaforce seaforce_config
                                              PRIVATE ${SEAFORCE_CERES_TARGET} seaforce_warnings)

# The program that writes the simulated hardware log of docs/identification.md.
if(SEAFORCE_BUILD_EXAMPLES)
  add_executable(seaforce_identification_log ${PROJECT_SOURCE_DIR}/examples/identification_log.cpp)
  target_link_libraries(seaforce_identification_log PRIVATE seaforce_identification seaforce_warnings)
endif()
