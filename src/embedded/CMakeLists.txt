# Exporting a configured controller to a drive's firmware (embedded/firmware_export.hpp): the
# generated C and C++ headers of `seaforce export-firmware`. Needs the YAML writer of
# seaforce_config for controller.yaml.
file(GLOB SEAFORCE_EMBEDDED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(seaforce_embedded ${SEAFORCE_EMBEDDED_SOURCES})
add_library(seaforce::embedded ALIAS seaforce_embedded)
set_target_properties(seaforce_embedded PROPERTIES EXPORT_NAME embedded)
target_link_libraries(seaforce_embedded PUBLIC seaforce_config
                                        PRIVATE $<BUILD_INTERFACE:seaforce_warnings>)
