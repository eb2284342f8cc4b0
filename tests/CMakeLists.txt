find_package(GTest REQUIRED)
include(GoogleTest)

# Counts heap allocations so that tests can assert that update() never allocates.
add_library(seaforce_test_support STATIC support/allocation_counter.cpp)
target_include_directories(seaforce_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seaforce_test_support PUBLIC GTest::gtest)

# One test executable per library area: tests/<area>/*_test.cpp mirrors include/seaforce/<area>/.
function(seaforce_area_tests area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(seaforce_${area}_tests ${sources})
  target_link_libraries(seaforce_${area}_tests PRIVATE ${ARGN} seaforce_test_support
                        GTest::gtest_main seaforce_warnings)
  # Tests find the repository's files from this, not from __FILE__: a compiler launcher such as
  # ccache with base_dir may make __FILE__ relative.
  target_compile_definitions(seaforce_${area}_tests
                             PRIVATE SEAFORCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(seaforce_${area}_tests DISCOVERY_MODE PRE_TEST
                       PROPERTIES LABELS ${area})
endfunction()

seaforce_area_tests(core seaforce::seaforce seaforce::build_info)
target_compile_definitions(seaforce_core_tests PRIVATE SEAFORCE_PROJECT_VERSION="${PROJECT_VERSION}")
seaforce_area_tests(model seaforce::seaforce)
seaforce_area_tests(control seaforce::seaforce)
seaforce_area_tests(sim seaforce::seaforce)
seaforce_area_tests(analysis seaforce::seaforce)
if(TARGET seaforce_config)
  seaforce_area_tests(config seaforce::config)
endif()
if(TARGET seaforce_embedded)
  seaforce_area_tests(embedded seaforce::embedded)
endif()
if(TARGET seaforce_sweep)
  seaforce_area_tests(sweep seaforce::sweep)
endif()
if(TARGET seaforce_tune)
  seaforce_area_tests(tune seaforce::tune)
endif()
seaforce_area_tests(io seaforce_io PkgConfig::HDF5)
if(TARGET seaforce_identification)
  seaforce_area_tests(identification seaforce::identification)
endif()
if(TARGET seaforce_calibration)
  seaforce_area_tests(calibration seaforce::calibration)
endif()
if(TARGET seaforce_rt)
  if(TARGET seaforce_config)
    # The shipped scenarios run through the loop (tests/rt/oscillation_detector_test.cpp); the
    # kept trace is written and read back as HDF5 (tests/rt/recorded_trace_hdf5_test.cpp).
    seaforce_area_tests(rt seaforce_rt seaforce::config seaforce_io PkgConfig::HDF5)
    target_compile_definitions(seaforce_rt_tests PRIVATE
                               SEAFORCE_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
  else()
    seaforce_area_tests(rt seaforce_rt seaforce_io PkgConfig::HDF5)
  endif()
endif()
if(TARGET seaforce_monitor)
  seaforce_area_tests(monitor seaforce_monitor PkgConfig::HTTPLIB)
endif()
if(TARGET seaforce_mujoco)
  seaforce_area_tests(mujoco seaforce_mujoco)
endif()

# The lock-free hand-offs of the real-time loop (SPSC ring, triple buffer; header-only) under
# ThreadSanitizer: tests/rt/*_tsan.cpp, one executable built with -fsanitize=thread whatever
# SEAFORCE_SANITIZE says (it links no seaforce library, so no other sanitizer reaches it).
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS -fsanitize=thread)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=thread)
check_cxx_source_runs("#include <thread>\nint main() { std::thread([] {}).join(); }"
                      SEAFORCE_TSAN_RUNS)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
file(GLOB tsan_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rt/*_tsan.cpp)
if(SEAFORCE_TSAN_RUNS AND tsan_sources)
  add_executable(seaforce_rt_tsan_tests ${tsan_sources})
  target_include_directories(seaforce_rt_tsan_tests PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_options(seaforce_rt_tsan_tests PRIVATE -fsanitize=thread -g -O1)
  target_link_options(seaforce_rt_tsan_tests PRIVATE -fsanitize=thread)
  target_link_libraries(seaforce_rt_tsan_tests PRIVATE GTest::gtest_main Threads::Threads
                                                       seaforce_warnings)
  # halt_on_error: the first race ends the run with TSan's exit code, so the test fails.
  gtest_discover_tests(seaforce_rt_tsan_tests DISCOVERY_MODE PRE_TEST
                       PROPERTIES LABELS rt ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1" TIMEOUT 300)
elseif(tsan_sources)
  message(WARNING "${CMAKE_CXX_COMPILER} cannot build or run a -fsanitize=thread program: the "
                  "ThreadSanitizer tests of tests/rt/*_tsan.cpp are not added")
endif()
# The folders are layers (core <- model <- control <- sim, analysis): an include that points
# upwards fails this test, so that the layering cannot rot.
add_test(NAME layering.includes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering.includes PROPERTIES LABELS layering)
add_subdirectory(install)
add_subdirectory(c)
add_subdirectory(portable)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/CMakeLists.txt)
  add_subdirectory(apps)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
