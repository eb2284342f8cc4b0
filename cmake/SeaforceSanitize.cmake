# SEAFORCE_SANITIZE: build the library, the CLI, the Python module, the tests, the benchmarks and
# the examples with the compiler's sanitizers, e.g.
#
#   cmake -B build-asan -DSEAFORCE_SANITIZE=address,undefined      (or scripts/sanitize.sh)
#
# The flags sit on the interface target seaforce_sanitize, which the core library links PUBLIC, so
# that every target built on seaforce::seaforce is instrumented and links the runtime. Undefined
# behaviour aborts (-fno-sanitize-recover) so that a finding fails its test instead of scrolling
# by. An installed sanitized seaforce asks its users to link the same runtime.
#
# Sets SEAFORCE_SANITIZE_LIST (the chosen sanitizers, a CMake list) and, with address,
# SEAFORCE_ASAN_PRELOAD: the shared libraries (the ASan runtime first) that an uninstrumented host
# process (python3) must preload before it loads an instrumented module.
include(CheckCXXSourceCompiles)

set(SEAFORCE_SANITIZE "" CACHE STRING
    "Sanitizers to build with, comma-separated: address, undefined, leak, thread (empty: none)")
set(seaforce_known_sanitizers address undefined leak thread)

string(REPLACE "," ";" SEAFORCE_SANITIZE_LIST "${SEAFORCE_SANITIZE}")
list(TRANSFORM SEAFORCE_SANITIZE_LIST STRIP)
list(REMOVE_ITEM SEAFORCE_SANITIZE_LIST "")
list(REMOVE_DUPLICATES SEAFORCE_SANITIZE_LIST)
foreach(sanitizer IN LISTS SEAFORCE_SANITIZE_LIST)
  if(NOT sanitizer IN_LIST seaforce_known_sanitizers)
    list(JOIN seaforce_known_sanitizers ", " allowed)
    message(FATAL_ERROR "SEAFORCE_SANITIZE = '${SEAFORCE_SANITIZE}': '${sanitizer}' is not a "
                        "sanitizer; allowed: a comma-separated list of ${allowed}")
  endif()
endforeach()
if("thread" IN_LIST SEAFORCE_SANITIZE_LIST
   AND ("address" IN_LIST SEAFORCE_SANITIZE_LIST OR "leak" IN_LIST SEAFORCE_SANITIZE_LIST))
  message(FATAL_ERROR "SEAFORCE_SANITIZE = '${SEAFORCE_SANITIZE}': thread cannot be combined "
                      "with address or leak (the runtimes exclude each other); use two builds")
endif()

add_library(seaforce_sanitize INTERFACE)
if(SEAFORCE_SANITIZE_LIST)
  list(JOIN SEAFORCE_SANITIZE_LIST "," joined)
  set(SEAFORCE_SANITIZE_LINK_FLAGS -fsanitize=${joined})
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=${joined}")
  set(CMAKE_REQUIRED_LINK_OPTIONS ${SEAFORCE_SANITIZE_LINK_FLAGS})
  check_cxx_source_compiles("int main() { return 0; }" SEAFORCE_SANITIZE_WORKS_${joined})
  unset(CMAKE_REQUIRED_FLAGS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(NOT SEAFORCE_SANITIZE_WORKS_${joined})
    message(FATAL_ERROR "SEAFORCE_SANITIZE = '${SEAFORCE_SANITIZE}': ${CMAKE_CXX_COMPILER} cannot "
                        "build and link with -fsanitize=${joined} (GCC needs libasan, libubsan, "
                        "liblsan or libtsan, which come with the gcc package)")
  endif()
  target_compile_options(seaforce_sanitize INTERFACE -fsanitize=${joined}
                                                     -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(seaforce_sanitize INTERFACE ${SEAFORCE_SANITIZE_LINK_FLAGS})
  if("address" IN_LIST SEAFORCE_SANITIZE_LIST)
    # Under ASan, Eigen stops trusting malloc's 16-byte alignment and switches to its own
    # over-allocating aligned_malloc/free. Debian's pagmo (not instrumented) was built with
    # the plain malloc path, so an Eigen vector it allocates and our code frees would be freed
    # the other way: ASan reports it as a heap-buffer-overflow. glibc's and ASan's malloc both
    # align to 16, so keep Eigen on the path the rest of the system uses.
    target_compile_definitions(seaforce_sanitize INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
  message(STATUS "seaforce: sanitizers ${joined}")

  if("address" IN_LIST SEAFORCE_SANITIZE_LIST)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE SEAFORCE_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
    get_filename_component(SEAFORCE_ASAN_RUNTIME "${SEAFORCE_ASAN_RUNTIME}" REALPATH)
    # ASan finds the C++ runtime's __cxa_throw when it starts; python3 loads libstdc++ only with
    # the module, too late (every C++ exception then aborts), so the launcher preloads it too.
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                    OUTPUT_VARIABLE cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    get_filename_component(cxx_runtime "${cxx_runtime}" REALPATH)
    set(SEAFORCE_ASAN_PRELOAD "${SEAFORCE_ASAN_RUNTIME}:${cxx_runtime}")
  endif()
endif()

# seaforce_python_launcher(OUT python): the command that runs `python` on the build tree's module.
# With ASan that is a small script that preloads the runtimes (python3 itself is not instrumented)
# and leaves leak checking off (the interpreter keeps its objects until exit by design).
function(seaforce_python_launcher out python)
  if(NOT SEAFORCE_ASAN_RUNTIME)
    set(${out} ${python} PARENT_SCOPE)
    return()
  endif()
  set(launcher ${CMAKE_BINARY_DIR}/python-asan)
  file(WRITE ${launcher}
       "#!/bin/sh\n# Written by cmake/SeaforceSanitize.cmake: python3 with the ASan runtime.\n"
       "LD_PRELOAD=\"${SEAFORCE_ASAN_PRELOAD}\${LD_PRELOAD:+:\$LD_PRELOAD}\" "
       "ASAN_OPTIONS=\"detect_leaks=0\${ASAN_OPTIONS:+:\$ASAN_OPTIONS}\" "
       "exec \"${python}\" \"$@\"\n")
  file(CHMOD ${launcher} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
       GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(${out} ${launcher} PARENT_SCOPE)
endfunction()
