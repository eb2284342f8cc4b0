# seaforce_rt: the real-time runner, the hardware interface and its backends (sim, udp), the
# drive protocol and the safety supervisor. Linux only (clock_nanosleep, SCHED_FIFO, sockets).
file(GLOB SEAFORCE_RT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(seaforce_rt ${SEAFORCE_RT_SOURCES})
add_library(seaforce::rt ALIAS seaforce_rt)
# libsodium (Debian's libsodium-dev): keyed BLAKE2b for the drive protocol's authentication and
# randombytes for nonces and keys. Public: rt/packet_authenticator.hpp holds a hash state.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
target_link_libraries(seaforce_rt PUBLIC seaforce::seaforce Threads::Threads PkgConfig::SODIUM
                                  PRIVATE $<BUILD_INTERFACE:seaforce_warnings>)
set_target_properties(seaforce_rt PROPERTIES EXPORT_NAME rt)

if(BUILD_TESTING)
  # libFuzzer targets and their CTest test (fuzz/CMakeLists.txt).
  include(${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  # `seaforce run` and `seaforce drive-sim` end to end (the GoogleTest suite of tests/rt is
  # registered by tests/CMakeLists.txt). The CLI target is defined later, in apps/; the generator
  # expression resolves at generate time.
  if(SEAFORCE_BUILD_APPS)
    add_test(NAME rt.cli_smoke COMMAND bash ${PROJECT_SOURCE_DIR}/tests/rt/cli_smoke.sh
                                       $<TARGET_FILE:seaforce_cli>)
    set_tests_properties(rt.cli_smoke PROPERTIES LABELS rt TIMEOUT 120)
  endif()
endif()
