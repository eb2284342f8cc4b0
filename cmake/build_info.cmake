# seaforce::build_info (include/seaforce/core/build_info.hpp): the version and the git revision
# in one generated translation unit. The revision is read at every build, not only at configure
# time, so a binary never reports the commit before the one it was built from; the file is
# rewritten only when the text changes (cmake/write_build_info.cmake), and Ninja/Make then
# recompile it alone. Only the programs that report the build (the CLI, the Python module, the
# tests of it) link it; the core library does not depend on it.
set(SEAFORCE_BUILD_INFO_SOURCE ${PROJECT_BINARY_DIR}/generated/seaforce_build_info.cpp)
set(SEAFORCE_BUILD_INFO_ARGUMENTS
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DTEMPLATE=${PROJECT_SOURCE_DIR}/cmake/build_info.cpp.in
    -DOUTPUT=${SEAFORCE_BUILD_INFO_SOURCE} -DSEAFORCE_VERSION=${PROJECT_VERSION}
    "-DSEAFORCE_COMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
# Once now, so that the source exists when the build system is generated.
execute_process(COMMAND ${CMAKE_COMMAND} ${SEAFORCE_BUILD_INFO_ARGUMENTS} -P
                        ${PROJECT_SOURCE_DIR}/cmake/write_build_info.cmake)
add_custom_target(
  seaforce_build_info_source
  COMMAND ${CMAKE_COMMAND} ${SEAFORCE_BUILD_INFO_ARGUMENTS} -P
          ${PROJECT_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${SEAFORCE_BUILD_INFO_SOURCE}
  COMMENT "Reading the git revision"
  VERBATIM)
add_library(seaforce_build_info STATIC ${SEAFORCE_BUILD_INFO_SOURCE})
add_library(seaforce::build_info ALIAS seaforce_build_info)
add_dependencies(seaforce_build_info seaforce_build_info_source)
set_target_properties(seaforce_build_info PROPERTIES EXPORT_NAME build_info)
target_include_directories(seaforce_build_info
                           PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(seaforce_build_info PUBLIC cxx_std_20)
