# End-to-end tests of the `seaforce` executable: they run the built binary on short scenarios and
# check what it writes, its exit codes and its messages.
if(NOT TARGET seaforce_cli)
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)

file(GLOB SEAFORCE_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli_*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/tools_*_test.cpp)
# The processor-in-the-loop tests need the cross-compiled firmware.
if(NOT SEAFORCE_BUILD_FIRMWARE)
  list(FILTER SEAFORCE_CLI_TEST_SOURCES EXCLUDE REGEX "cli_pil_test.cpp$")
endif()
add_executable(seaforce_cli_tests ${SEAFORCE_CLI_TEST_SOURCES})
# seaforce::seaforce for the controller registry: the kinds the CLI must list.
target_link_libraries(seaforce_cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main
                                                 seaforce::seaforce seaforce_warnings)
target_compile_definitions(seaforce_cli_tests PRIVATE
                           SEAFORCE_CLI_PATH="$<TARGET_FILE:seaforce_cli>"
                           SEAFORCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SEAFORCE_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(seaforce_cli_tests seaforce_cli)
gtest_discover_tests(seaforce_cli_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS apps)
include(${CMAKE_CURRENT_SOURCE_DIR}/reproduce_tests.cmake)
