# The PIL firmware (examples/firmware) for the Cortex-M7 and the Cortex-M4, cross-compiled with
# Debian's arm-none-eabi GCC and picolibc as sub-builds of their own toolchain files, into
# <build>/firmware/{m7,m4}/seaforce_pil_firmware.elf, where `seaforce pil` finds them.
# SEAFORCE_BUILD_FIRMWARE defaults to ON when the cross compiler is installed.
find_program(SEAFORCE_ARM_GCC arm-none-eabi-gcc)
if(SEAFORCE_ARM_GCC)
  set(_seaforce_firmware_default ON)
else()
  set(_seaforce_firmware_default OFF)
endif()
option(SEAFORCE_BUILD_FIRMWARE "Cross-compile the PIL firmware (gcc-arm-none-eabi)"
       ${_seaforce_firmware_default})
set(SEAFORCE_FIRMWARE_DIR ${CMAKE_BINARY_DIR}/firmware)

if(SEAFORCE_BUILD_FIRMWARE)
  if(NOT SEAFORCE_ARM_GCC)
    message(FATAL_ERROR "SEAFORCE_BUILD_FIRMWARE needs arm-none-eabi-gcc (apt-get install "
                        "gcc-arm-none-eabi libstdc++-arm-none-eabi-picolibc picolibc-arm-none-eabi)")
  endif()
  include(ExternalProject)
  foreach(cpu m7 m4)
    # Always re-run the sub-build's own (incremental) build, so that a change to a law reaches
    # the firmware; configured once.
    ExternalProject_Add(
      seaforce_firmware_${cpu}
      SOURCE_DIR ${PROJECT_SOURCE_DIR}/examples/firmware
      BINARY_DIR ${SEAFORCE_FIRMWARE_DIR}/${cpu}
      CMAKE_GENERATOR ${CMAKE_GENERATOR}
      CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/toolchains/cortex-${cpu}.cmake
                 -DCMAKE_BUILD_TYPE=Release
      BUILD_ALWAYS ON
      INSTALL_COMMAND ""
      BUILD_BYPRODUCTS ${SEAFORCE_FIRMWARE_DIR}/${cpu}/seaforce_pil_firmware.elf)
  endforeach()
endif()
