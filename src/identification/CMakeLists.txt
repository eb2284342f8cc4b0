# seaforce_identification: fitting plant and human fields to a logged run (docs/identification.md).
# Its own library because it needs Ceres (Debian's libceres-dev) and the field table of
# seaforce_config, while the core library depends on Eigen alone.
# cmake/seaforceFindCeres.cmake finds it (Debian's Ceres package cannot always be loaded).
include(${PROJECT_SOURCE_DIR}/cmake/seaforceFindCeres.cmake)
if(NOT seaforce_ceres_FOUND)
  message(FATAL_ERROR "seaforce_identification needs Ceres (apt-get install libceres-dev)")
endif()

file(GLOB SEAFORCE_IDENTIFICATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(seaforce_identification ${SEAFORCE_IDENTIFICATION_SOURCES})
add_library(seaforce::identification ALIAS seaforce_identification)
set_target_properties(seaforce_identification PROPERTIES EXPORT_NAME identification)
target_link_libraries(seaforce_identification PUBLIC seaforce seaforce_config
                                              PRIVATE seaforce_ceres::ceres
                                                      $<BUILD_INTERFACE:seaforce_warnings>)

# The program that writes the simulated hardware log of docs/identification.md.
if(SEAFORCE_BUILD_EXAMPLES)
  add_executable(seaforce_identification_log ${PROJECT_SOURCE_DIR}/examples/identification_log.cpp)
  target_link_libraries(seaforce_identification_log PRIVATE seaforce_identification seaforce_warnings)
endif()
