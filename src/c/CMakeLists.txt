# The C ABI (include/seaforce/c/seaforce_control.h) as libseaforce_control.so, for C programs
# and Python's ctypes on the desktop: the real-time half (init from an image, reset, update) and
# the desktop half (an image from a controller section in YAML). The control core and the
# scenario loader are linked in statically; only the sf_* functions are exported
# (seaforce_control.map), so that the library's C++ symbols never meet those of another copy
# of seaforce in the same process (the pybind module, a user's C++ program).
file(STRINGS ${PROJECT_SOURCE_DIR}/include/seaforce/c/seaforce_control.h abi_line
     REGEX "^#define SF_ABI_VERSION [0-9]+")
string(REGEX REPLACE "^#define SF_ABI_VERSION ([0-9]+).*" "\\1" SEAFORCE_C_ABI_VERSION
                     "${abi_line}")
set(SEAFORCE_C_ABI_VERSION ${SEAFORCE_C_ABI_VERSION} PARENT_SCOPE)  # for seaforce_control.pc
add_library(seaforce_control SHARED seaforce_control.cpp seaforce_control_configure.cpp)
# A sanitized library is only usable with the sanitizer runtime linked into its user, as the core's.
target_link_options(seaforce_control INTERFACE $<INSTALL_INTERFACE:${SEAFORCE_SANITIZE_LINK_FLAGS}>)
add_library(seaforce::control ALIAS seaforce_control)
# The soname follows the ABI version: libseaforce_control.so.1 for SF_ABI_VERSION 1.
set_target_properties(seaforce_control PROPERTIES EXPORT_NAME control VERSION ${SEAFORCE_C_ABI_VERSION}
                                                  SOVERSION ${SEAFORCE_C_ABI_VERSION})
target_include_directories(seaforce_control
                           PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(seaforce_control PRIVATE seaforce seaforce_config
                                               $<BUILD_INTERFACE:seaforce_warnings>)
target_compile_options(seaforce_control PRIVATE -ffp-contract=off)
target_link_options(seaforce_control PRIVATE
                    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/seaforce_control.map
                    -Wl,--no-undefined)
set_property(TARGET seaforce_control APPEND PROPERTY LINK_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/seaforce_control.map)
