# The C ABI from C and its agreement with the C++ law (include/seaforce/c/seaforce_control.h):
#   - `seaforce export-firmware` writes ILAR's headers for configs/sine_hold_release.yaml at
#     build time (a custom command), so that the C test includes a generated seaforce_params.h;
#   - seaforce_c_abi_reference (C++) writes the C++ IntegralSlidingModeController's tau_m bits
#     for the fixed input sequence (a CTest fixture) and checks seaforce_law.hpp against them;
#   - seaforce_c_abi_test (C99, -Wall -Werror -pedantic) compares the exported image, the image
#     sf_controller_configure() builds from the export's controller.yaml, and those bits.
if(NOT TARGET seaforce_control OR NOT TARGET seaforce_cli)
  return()
endif()
set(scenario ${PROJECT_SOURCE_DIR}/configs/sine_hold_release.yaml)
set(export_dir ${CMAKE_CURRENT_BINARY_DIR}/ilar_export)
set(exported ${export_dir}/seaforce_params.h ${export_dir}/seaforce_law.hpp
             ${export_dir}/controller.yaml)
add_custom_command(
  OUTPUT ${exported}
  COMMAND seaforce_cli export-firmware --config ${scenario} --controller ilar --out ${export_dir}
          --quiet
  DEPENDS seaforce_cli ${scenario}
  COMMENT "seaforce export-firmware: ILAR of sine_hold_release.yaml for the C ABI tests"
  VERBATIM)

add_executable(seaforce_c_abi_test c_abi_test.c ${export_dir}/seaforce_params.h)
set_target_properties(seaforce_c_abi_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                     C_EXTENSIONS OFF)
target_compile_options(seaforce_c_abi_test PRIVATE -Wall -Wextra -Werror -pedantic)
target_include_directories(seaforce_c_abi_test PRIVATE ${export_dir} ${CMAKE_CURRENT_SOURCE_DIR})
# seaforce_sanitize: a sanitized libseaforce_control needs the sanitizer runtime in the program.
target_link_libraries(seaforce_c_abi_test PRIVATE seaforce_control seaforce_sanitize)

add_executable(seaforce_c_abi_reference cpp_reference.cpp ${export_dir}/seaforce_law.hpp)
target_include_directories(seaforce_c_abi_reference PRIVATE ${export_dir}
                                                            ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seaforce_c_abi_reference PRIVATE seaforce_config seaforce_warnings)
# The same arithmetic as the library's (no contraction into fused multiply-adds).
target_compile_options(seaforce_c_abi_reference PRIVATE -ffp-contract=off)

set(reference_bits ${CMAKE_CURRENT_BINARY_DIR}/ilar_tau_m_bits.txt)
add_test(NAME c_abi.cpp_reference COMMAND seaforce_c_abi_reference ${scenario} ${reference_bits})
set_tests_properties(c_abi.cpp_reference PROPERTIES FIXTURES_SETUP c_abi_reference LABELS c)
add_test(NAME c_abi.c_test COMMAND seaforce_c_abi_test ${export_dir}/controller.yaml
                                   ${reference_bits})
set_tests_properties(c_abi.c_test PROPERTIES FIXTURES_REQUIRED c_abi_reference LABELS c)
