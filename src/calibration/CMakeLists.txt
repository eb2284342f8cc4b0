# seaforce_calibration: fitting the model parameters the paper leaves open to the numbers it
# reports (docs/reproduction.md, "Calibrated model"). Its own library because it needs NLopt
# (Debian's libnlopt-cxx-dev) and, for the spec and calibrated.yaml, yaml-cpp and the field table
# of seaforce_config, while the core library depends on Eigen alone.
find_package(NLopt CONFIG REQUIRED)
file(GLOB SEAFORCE_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(seaforce_calibration ${SEAFORCE_CALIBRATION_SOURCES})
add_library(seaforce::calibration ALIAS seaforce_calibration)
set_target_properties(seaforce_calibration PROPERTIES EXPORT_NAME calibration)
target_link_libraries(seaforce_calibration PUBLIC seaforce seaforce_config Threads::Threads
                                           PRIVATE ${NLOPT_LIBRARIES} yaml-cpp
                                                   $<BUILD_INTERFACE:seaforce_warnings>)
