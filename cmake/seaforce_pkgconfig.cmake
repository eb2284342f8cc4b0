# seaforce.pc: the installed libraries for pkg-config users (`pkg-config --cflags --libs
# seaforce`). The libraries are static archives, so every library they use is listed under
# Requires (not Requires.private), and an archive comes before the ones it depends on. MuJoCo and
# the optimiser components (tune, identification, calibration) are left out: Debian's MuJoCo,
# pagmo and Ceres ship no .pc file to require, so these are found with find_package only.
set(SEAFORCE_PC_REQUIRES "eigen3 yaml-cpp hdf5 zlib")
set(SEAFORCE_PC_LIBS "-lseaforce_sweep -lseaforce_config -lseaforce_io -lseaforce -lseaforce_build_info -pthread")
if(TARGET seaforce_rt)
  string(APPEND SEAFORCE_PC_REQUIRES " libsodium")
  set(SEAFORCE_PC_LIBS "-lseaforce_rt ${SEAFORCE_PC_LIBS} -pthread")
endif()
# A sanitized build's archives call into the sanitizer runtime, which only the compiler driver
# links: a pkg-config user must link with the same -fsanitize flags (cmake users get them from
# the exported seaforce_sanitize target).
if(SEAFORCE_SANITIZE_LINK_FLAGS)
  string(APPEND SEAFORCE_PC_LIBS " ${SEAFORCE_SANITIZE_LINK_FLAGS}")
endif()
# The prefix is found from the .pc file's own place, so that an install with
# `cmake --install --prefix` elsewhere (tests/install) is found where it landed (with the
# relative CMAKE_INSTALL_LIBDIR that GNUInstallDirs gives).
file(RELATIVE_PATH SEAFORCE_PC_UP /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
set(SEAFORCE_PC_PREFIX "\${pcfiledir}/${SEAFORCE_PC_UP}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/seaforce.pc.in ${PROJECT_BINARY_DIR}/seaforce.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/seaforce.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
# seaforce_control.pc: the C ABI's shared library (`pkg-config --cflags --libs seaforce_control`).
# It links the control core and the YAML loader into itself, so a C program needs nothing else.
if(TARGET seaforce_control)
  # A sanitized build's library needs the sanitizer runtime in its user, as seaforce.pc says.
  set(SEAFORCE_CONTROL_PC_SANITIZE "${SEAFORCE_SANITIZE_LINK_FLAGS}")
  configure_file(${PROJECT_SOURCE_DIR}/cmake/seaforce_control.pc.in
                 ${PROJECT_BINARY_DIR}/seaforce_control.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/seaforce_control.pc
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
