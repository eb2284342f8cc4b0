# seaforce_monitor: the operator's live view of `seaforce run` (docs/monitor.md): the page over
# HTTP with Server-Sent Events (Debian's cpp-httplib), fed by the real-time library's telemetry,
# with Stop and gain changes. The page and its charting library (uPlot, from npm) live in web/.
file(GLOB SEAFORCE_MONITOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(seaforce_monitor ${SEAFORCE_MONITOR_SOURCES})
add_library(seaforce::monitor ALIAS seaforce_monitor)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(seaforce_monitor PUBLIC seaforce_rt seaforce_config
                                       PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json
                                               $<BUILD_INTERFACE:seaforce_warnings>)
set_target_properties(seaforce_monitor PROPERTIES EXPORT_NAME monitor)
