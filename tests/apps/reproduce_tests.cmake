# End-to-end test of `seaforce reproduce --quick` (owned by engineer "reproduce"). Include it from
# tests/apps/CMakeLists.txt with
#   include(${CMAKE_CURRENT_SOURCE_DIR}/reproduce_tests.cmake)
# It needs the CLI and Debian's /usr/bin/python3 with numpy and matplotlib (scripts/install-deps.sh).
if(TARGET seaforce_cli)
  add_test(NAME reproduce_quick_end_to_end
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/reproduce_quick_test.py
                   $<TARGET_FILE:seaforce_cli> ${CMAKE_CURRENT_BINARY_DIR}/reproduce_quick)
  set_tests_properties(reproduce_quick_end_to_end PROPERTIES LABELS "apps;reproduce" TIMEOUT 300)
endif()
if(TARGET seaforce_cli)
  add_test(NAME reproduce_undetermined_claim
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/reproduce_undetermined_claim_test.py
                   $<TARGET_FILE:seaforce_cli> ${PROJECT_SOURCE_DIR}/configs
                   ${CMAKE_CURRENT_BINARY_DIR}/reproduce_undetermined_claim)
  set_tests_properties(reproduce_undetermined_claim PROPERTIES LABELS "apps;reproduce" TIMEOUT 300)
endif()
