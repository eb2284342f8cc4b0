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
seaforce_area_tests(io seaforce_io PkgConfig::HDF5)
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
if(TARGET seaforce_mujoco)
  seaforce_area_tests(mujoco seaforce_mujoco)
endif()
add_subdirectory(install)
add_subdirectory(portable)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/apps/CMakeLists.txt)
  add_subdirectory(apps)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
