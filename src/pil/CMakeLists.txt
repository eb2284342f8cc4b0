# seaforce_pil: processor-in-the-loop runs of the controllers on an emulated Cortex-M (QEMU), the
# firmware of examples/firmware (docs/embedded.md). POSIX only (a Unix socket and posix_spawn).
file(GLOB SEAFORCE_PIL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(seaforce_pil ${SEAFORCE_PIL_SOURCES})
add_library(seaforce::pil ALIAS seaforce_pil)
set_target_properties(seaforce_pil PROPERTIES EXPORT_NAME pil)
target_link_libraries(seaforce_pil PUBLIC seaforce PRIVATE $<BUILD_INTERFACE:seaforce_warnings>)
