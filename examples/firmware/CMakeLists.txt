# The processor-in-the-loop firmware for QEMU's MPS2 boards, and the freestanding control core
# it links (docs/embedded.md). A project of its own, configured with a toolchain file:
#
#   cmake -S examples/firmware -B build-m7 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/cortex-m7.cmake
#   cmake --build build-m7          # build-m7/seaforce_pil_firmware.elf
#
# The desktop build does this for both CPUs when arm-none-eabi-gcc is installed
# (SEAFORCE_BUILD_FIRMWARE).
cmake_minimum_required(VERSION 3.22)
project(seaforce_firmware LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O2, as the desktop's Release: the same expressions, and -ffp-contract=off (the toolchain
# file) keeps the compiler from fusing them differently.
set(CMAKE_C_FLAGS_RELEASE "-O2")
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

get_filename_component(SEAFORCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

# The freestanding control core: each law's real-time half and the C ABI's. Configuration,
# validation and everything that needs strings, exceptions or YAML stay on the host; the
# target restores a configured controller from its image (law_image.hpp).
file(GLOB SEAFORCE_COMMAND_SOURCES CONFIGURE_DEPENDS ${SEAFORCE_ROOT}/src/control/*_command.cpp)
add_library(seaforce_control_core STATIC ${SEAFORCE_COMMAND_SOURCES}
                                         ${SEAFORCE_ROOT}/src/c/seaforce_control.cpp)
target_include_directories(seaforce_control_core PUBLIC ${SEAFORCE_ROOT}/include)
target_compile_options(seaforce_control_core PRIVATE -Wall -Wextra -fstack-usage)

add_executable(seaforce_pil_firmware main.c startup.c cmsdk_uart.c)
set_target_properties(seaforce_pil_firmware PROPERTIES SUFFIX ".elf")
target_compile_options(seaforce_pil_firmware PRIVATE -Wall -Wextra)
target_link_libraries(seaforce_pil_firmware PRIVATE seaforce_control_core)
# Our own start-up code and linker script; picolibc for memcpy and memset; libgcc for the
# software doubles of the Cortex-M4. No heap: malloc and its kin are wrapped and never defined,
# so anything that pulls one in fails the link ("undefined reference to __wrap_malloc").
target_link_options(seaforce_pil_firmware PRIVATE
  -nostartfiles -T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld -Wl,-Map=seaforce_pil_firmware.map
  -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc -Wl,--wrap=free
  -Wl,--wrap=_Znwj -Wl,--wrap=_Znaj)
set_property(TARGET seaforce_pil_firmware APPEND PROPERTY LINK_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)
