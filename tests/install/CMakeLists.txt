add_test(NAME install.find_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install.find_package PROPERTIES LABELS install)
