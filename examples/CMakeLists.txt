# The numbered example pairs examples/NN_name.{cpp,py}: small programs that print a result. Every
# one runs as a CTest test (label "examples"): the C++ ones built here against the library, the
# Python ones with the package of the build tree. Output with a NaN or an infinity fails a test.
set(SEAFORCE_EXAMPLE_FAIL_REGEX "[^A-Za-z_](nan|-?inf)[^A-Za-z_]")

if(TARGET seaforce_config)
  file(GLOB SEAFORCE_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*.cpp)
  foreach(source ${SEAFORCE_EXAMPLE_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    add_executable(seaforce_example_${name} ${source})
    set_target_properties(seaforce_example_${name} PROPERTIES OUTPUT_NAME ${name})
    target_link_libraries(seaforce_example_${name} PRIVATE seaforce::seaforce seaforce::config
                                                           seaforce_warnings)
    foreach(library seaforce_sweep seaforce_tune seaforce_identification)
      if(TARGET ${library})
        target_link_libraries(seaforce_example_${name} PRIVATE ${library})
      endif()
    endforeach()
    # The shipped scenarios, read from the source tree (an argument overrides it).
    target_compile_definitions(seaforce_example_${name}
                               PRIVATE SEAFORCE_EXAMPLES_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
    if(BUILD_TESTING)
      add_test(NAME example.${name}.cpp COMMAND seaforce_example_${name})
      set_tests_properties(example.${name}.cpp PROPERTIES LABELS examples
                           FAIL_REGULAR_EXPRESSION "${SEAFORCE_EXAMPLE_FAIL_REGEX}")
    endif()
  endforeach()
else()
  message(WARNING "seaforce_config (src/config) not built: C++ examples disabled")
endif()

if(BUILD_TESTING AND TARGET seaforce_python)
  file(GLOB SEAFORCE_PYTHON_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*.py)
  foreach(source ${SEAFORCE_PYTHON_EXAMPLES})
    get_filename_component(name ${source} NAME_WE)
    add_test(NAME example.${name}.py COMMAND ${SEAFORCE_PYTHON_EXECUTABLE} ${source})
    set_tests_properties(
      example.${name}.py
      PROPERTIES LABELS examples FAIL_REGULAR_EXPRESSION "${SEAFORCE_EXAMPLE_FAIL_REGEX}"
                 ENVIRONMENT "PYTHONPATH=${SEAFORCE_PYTHON_BUILD_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
