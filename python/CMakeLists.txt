# The Python package `seaforce`: the pybind11 extension `seaforce._seaforce` plus the pure-Python
# modules of python/seaforce/. Both are placed in ${CMAKE_CURRENT_BINARY_DIR}/seaforce, so that
# `PYTHONPATH=<build>/python /usr/bin/python3 -c 'import seaforce'` works from the build tree, and
# installed by `cmake --install <build> --component python` into Debian's site directory.

# Debian's interpreter carries numpy and matplotlib; a pyenv python3 first on PATH does not.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the bindings")
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python_FOUND)
  message(WARNING "Python 3 with numpy not found (apt-get install python3-dev python3-numpy): "
                  "Python bindings disabled")
  return()
endif()
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND)
  message(WARNING "pybind11 not found (apt-get install pybind11-dev): Python bindings disabled")
  return()
endif()
if(NOT TARGET seaforce_config)
  message(WARNING "seaforce_config (src/config) not built yet: Python bindings disabled")
  return()
endif()

file(GLOB SEAFORCE_PYTHON_EXTENSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
foreach(library seaforce_tune seaforce_identification)
  if(NOT TARGET ${library})
    message(WARNING "${library} not built: Python bindings disabled")
    return()
  endif()
endforeach()
# NO_EXTRAS: no link-time optimisation, which would double the build time on a small machine for
# no gain (the hot loops run inside the static core library).
pybind11_add_module(seaforce_python MODULE NO_EXTRAS ${SEAFORCE_PYTHON_EXTENSION_SOURCES})
set_target_properties(seaforce_python PROPERTIES OUTPUT_NAME _seaforce
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/seaforce)
target_include_directories(seaforce_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(seaforce_python PRIVATE seaforce::seaforce seaforce::config seaforce::sweep Python::NumPy
                                              seaforce::build_info seaforce_warnings)
# seaforce.tune() and seaforce.identify(): both libraries are static and bring their own
# dependencies (seaforce_tune links Pagmo::pagmo, seaforce_identification the Ceres target that
# src/identification/CMakeLists.txt makes where Debian's Ceres package cannot be loaded).
target_link_libraries(seaforce_python PRIVATE seaforce_tune seaforce_identification)
# With the MuJoCo backend linked in (the module registers its engine factory at import),
# scenarios with sim.engine = mujoco run from Python as from the CLI.
if(TARGET seaforce_mujoco)
  target_link_libraries(seaforce_python PRIVATE seaforce_mujoco)
  target_compile_definitions(seaforce_python PRIVATE SEAFORCE_MUJOCO_AVAILABLE=1)
endif()

# The pure-Python modules are copied next to the extension at build time, so that an edit is
# picked up by the next build and the build tree is a complete package.
file(GLOB SEAFORCE_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seaforce/*.py)
set(copied)
foreach(source ${SEAFORCE_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  set(target_file ${CMAKE_CURRENT_BINARY_DIR}/seaforce/${name})
  add_custom_command(OUTPUT ${target_file}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${target_file}
                     DEPENDS ${source} COMMENT "Copying python/seaforce/${name}" VERBATIM)
  list(APPEND copied ${target_file})
endforeach()
add_custom_target(seaforce_python_sources ALL DEPENDS ${copied})
add_dependencies(seaforce_python seaforce_python_sources)

# Where the package goes under CMAKE_INSTALL_PREFIX. Debian's /usr/bin/python3 looks in
# <prefix>/lib/python3.X/dist-packages for prefix /usr/local (its "posix_local" scheme), so the
# default prefix /usr/local puts the package on the interpreter's path without any setup.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import sysconfig; print(sysconfig.get_path('platlib', vars={'base': '/P', 'platbase': '/P'}))"
  OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE platlib_status)
set(default_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
if(platlib_status EQUAL 0 AND platlib MATCHES "^/P/(local/)?(.+)$")
  set(default_dir ${CMAKE_MATCH_2})
endif()
set(SEAFORCE_PYTHON_INSTALL_DIR ${default_dir}
    CACHE STRING "Install directory of the Python package, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS seaforce_python LIBRARY DESTINATION ${SEAFORCE_PYTHON_INSTALL_DIR}/seaforce
        COMPONENT python)
install(FILES ${SEAFORCE_PYTHON_SOURCES} DESTINATION ${SEAFORCE_PYTHON_INSTALL_DIR}/seaforce
        COMPONENT python)

# Used by tests/python and examples/.
set(SEAFORCE_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "")
# (under SEAFORCE_SANITIZE=address, a launcher that preloads the ASan runtime: cmake/)
seaforce_python_launcher(python_launcher ${Python_EXECUTABLE})
set(SEAFORCE_PYTHON_EXECUTABLE ${python_launcher} CACHE INTERNAL "")
