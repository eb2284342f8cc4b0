# libFuzzer targets: the drive-protocol parsers, the drive's session logic and the supervisor's
# input path (CTest rt.fuzz), the YAML scenario loader and `--set` parsing (CTest config.fuzz).
# Included from src/rt/CMakeLists.txt (when BUILD_TESTING). The project compiler may be GCC, so
# the targets are built by fuzz/run.sh with Debian's clang++ as a custom command of the `all`
# target, and each test runs its targets for a bounded number of inputs and seconds. Without
# clang++ and libFuzzer (libclang-rt-14-dev) nothing is added; in a SEAFORCE_SANITIZE build
# neither (the normal build runs them already).
if(SEAFORCE_SANITIZE_LIST)
  message(STATUS "SEAFORCE_SANITIZE is set: the libFuzzer targets are left to the normal build")
  return()
endif()
find_program(SEAFORCE_FUZZ_CXX NAMES clang++-14 clang++)
set(SEAFORCE_FUZZ_DIR ${CMAKE_BINARY_DIR}/fuzz)
set(SEAFORCE_FUZZ_AVAILABLE OFF)
if(SEAFORCE_FUZZ_CXX)
  file(MAKE_DIRECTORY ${SEAFORCE_FUZZ_DIR})
  file(WRITE ${SEAFORCE_FUZZ_DIR}/probe.cpp
       "extern \"C\" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n")
  execute_process(COMMAND ${SEAFORCE_FUZZ_CXX} -fsanitize=fuzzer,address
                          ${SEAFORCE_FUZZ_DIR}/probe.cpp -o ${SEAFORCE_FUZZ_DIR}/probe
                  RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
  if(probe_result EQUAL 0)
    set(SEAFORCE_FUZZ_AVAILABLE ON)
  endif()
endif()

if(SEAFORCE_FUZZ_AVAILABLE)
  file(GLOB fuzz_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*_fuzz.cpp)
  file(GLOB_RECURSE fuzz_inputs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp
       ${PROJECT_SOURCE_DIR}/src/*.hpp ${PROJECT_SOURCE_DIR}/include/*.hpp)
  set(fuzz_binaries)
  foreach(source ${fuzz_sources})
    get_filename_component(name ${source} NAME_WE)
    list(APPEND fuzz_binaries ${SEAFORCE_FUZZ_DIR}/${name})
  endforeach()
  add_custom_command(
    OUTPUT ${fuzz_binaries}
    COMMAND bash ${PROJECT_SOURCE_DIR}/fuzz/run.sh --build-dir ${SEAFORCE_FUZZ_DIR} --build-only
    DEPENDS ${fuzz_sources} ${fuzz_inputs} ${PROJECT_SOURCE_DIR}/fuzz/run.sh
    COMMENT "Building the libFuzzer targets with ${SEAFORCE_FUZZ_CXX}"
    VERBATIM)
  add_custom_target(seaforce_fuzzers ALL DEPENDS ${fuzz_binaries})
  add_test(NAME rt.fuzz
           COMMAND bash ${PROJECT_SOURCE_DIR}/fuzz/run.sh --build-dir ${SEAFORCE_FUZZ_DIR}
                   --targets drive_protocol_fuzz,drive_session_fuzz,supervisor_input_fuzz
                   --runs 200000 --max-time 3)
  set_tests_properties(rt.fuzz PROPERTIES LABELS rt SKIP_RETURN_CODE 77 TIMEOUT 600)
  add_test(NAME config.fuzz
           COMMAND bash ${PROJECT_SOURCE_DIR}/fuzz/run.sh --build-dir ${SEAFORCE_FUZZ_DIR}
                   --targets scenario_yaml_fuzz,scenario_override_fuzz --runs 20000 --max-time 5)
  set_tests_properties(config.fuzz PROPERTIES LABELS config SKIP_RETURN_CODE 77 TIMEOUT 600)
else()
  message(STATUS "clang++ with libFuzzer not found: the rt.fuzz and config.fuzz tests are not added")
endif()
