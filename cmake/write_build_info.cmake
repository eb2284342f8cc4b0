# Script mode (cmake -P), run at every build by the seaforce_build_info_source target:
# writes OUTPUT from TEMPLATE with the current git revision. configure_file leaves OUTPUT
# untouched when its text is unchanged, so only a new revision (or a change between clean and
# dirty) recompiles the one generated file.
#   -DSOURCE_DIR= -DTEMPLATE= -DOUTPUT= -DSEAFORCE_VERSION= -DSEAFORCE_COMPILER=
set(SEAFORCE_REVISION unknown)
find_package(Git QUIET)
if(GIT_FOUND)
  # Only when SOURCE_DIR is the top of a checkout: a source tarball unpacked inside some other
  # repository must not report that repository's revision.
  execute_process(
    COMMAND ${GIT_EXECUTABLE} rev-parse --show-toplevel
    WORKING_DIRECTORY ${SOURCE_DIR}
    OUTPUT_VARIABLE top OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE status ERROR_QUIET)
  if(status EQUAL 0)
    file(REAL_PATH "${top}" top)
    file(REAL_PATH "${SOURCE_DIR}" source)
  endif()
  if(status EQUAL 0 AND top STREQUAL source)
    execute_process(
      COMMAND ${GIT_EXECUTABLE} describe --always --dirty
      WORKING_DIRECTORY ${SOURCE_DIR}
      OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE
      RESULT_VARIABLE status ERROR_QUIET)
    if(status EQUAL 0 AND NOT revision STREQUAL "")
      set(SEAFORCE_REVISION ${revision})
    endif()
  endif()
endif()
configure_file(${TEMPLATE} ${OUTPUT} @ONLY)
