# The `seaforce` command-line tool: one executable whose verbs register themselves
# (command_registry.hpp). Every .cpp in this folder, in commands/ and in reproduce/ is compiled in,
# so a new verb is a new file and main.cpp never changes.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)

file(GLOB SEAFORCE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/reproduce/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/reproduce/experiments/*.cpp)

# The library target is already called `seaforce`, so the executable's target has another name
# and only its file is called seaforce.
add_executable(seaforce_cli ${SEAFORCE_CLI_SOURCES})
set_target_properties(seaforce_cli PROPERTIES OUTPUT_NAME seaforce)
target_include_directories(seaforce_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seaforce_cli PRIVATE seaforce::seaforce seaforce::build_info seaforce_config seaforce_sweep seaforce_tune seaforce_io
                                           seaforce_embedded
                                           nlohmann_json::nlohmann_json CLI11::CLI11 fmt::fmt
                                           Threads::Threads seaforce_warnings)
target_link_libraries(seaforce_cli PRIVATE seaforce_pil)
target_compile_definitions(seaforce_cli PRIVATE SEAFORCE_FIRMWARE_DIR="${SEAFORCE_FIRMWARE_DIR}")
if(SEAFORCE_BUILD_FIRMWARE)
  add_dependencies(seaforce_cli seaforce_firmware_m7 seaforce_firmware_m4)
endif()
foreach(optional_target seaforce_rt seaforce_monitor seaforce_mujoco seaforce_identification
                        seaforce_calibration)
  if(TARGET ${optional_target})
    target_link_libraries(seaforce_cli PRIVATE ${optional_target})
    string(TOUPPER ${optional_target} upper)
    target_compile_definitions(seaforce_cli PRIVATE ${upper}_AVAILABLE=1)
  endif()
endforeach()

# Where the verbs find configs/ and python/: the source tree when it is there (build tree), else
# the installed data directory (data_paths.hpp).
target_compile_definitions(
  seaforce_cli PRIVATE SEAFORCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                       SEAFORCE_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/seaforce")

install(TARGETS seaforce_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/seaforce/configs
        FILES_MATCHING PATTERN "*.yaml")

# `cmake --build <build> --target seaforce_config_doc` regenerates docs/configuration.md from the
# field table, and with the real-time backends docs/realtime_settings.md and docs/drive_protocol.md
# from their declarations (the tests check that the committed files are current).
set(SEAFORCE_DOC_COMMANDS COMMAND seaforce_cli config-doc > ${PROJECT_SOURCE_DIR}/docs/configuration.md)
if(TARGET seaforce_rt)
  list(APPEND SEAFORCE_DOC_COMMANDS
       COMMAND seaforce_cli config-doc --realtime > ${PROJECT_SOURCE_DIR}/docs/realtime_settings.md
       COMMAND seaforce_cli config-doc --protocol > ${PROJECT_SOURCE_DIR}/docs/drive_protocol.md)
endif()
add_custom_target(
  seaforce_config_doc
  ${SEAFORCE_DOC_COMMANDS}
  DEPENDS seaforce_cli
  COMMENT "Generating docs/configuration.md, docs/realtime_settings.md, docs/drive_protocol.md"
  VERBATIM)
