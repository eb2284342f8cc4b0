# The package as a user sees it: install, then build and run tests/install/consumer against it
# with find_package(seaforce) (with the mujoco component when this build has it) and compile and
# link a program through seaforce.pc.
set(with_mujoco OFF)
if(TARGET seaforce_mujoco)
  set(with_mujoco ON)
endif()
add_test(NAME install.find_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.sh ${PROJECT_BINARY_DIR}
                 ${with_mujoco} ${CMAKE_CXX_COMPILER})
set_tests_properties(install.find_package PROPERTIES LABELS install TIMEOUT 900)
