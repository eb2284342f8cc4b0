# Cross-compiling seaforce's freestanding control core for a Cortex-M microcontroller with
# Debian's arm-none-eabi GCC and picolibc (gcc-arm-none-eabi, picolibc-arm-none-eabi,
# libstdc++-arm-none-eabi-picolibc). Included by cortex-m7.cmake and cortex-m4.cmake, which set
# SEAFORCE_CPU_FLAGS first. Used by examples/firmware (docs/embedded.md).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# A bare-metal compiler cannot link a test program without a linker script.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# No exceptions, no RTTI, no thread-safe statics (there are no threads), each function in its
# own section so that the linker drops what the firmware never calls, and no fused
# multiply-add, as on the desktop: the target must compute the host's numbers bit for bit.
set(_seaforce_common "${SEAFORCE_CPU_FLAGS} -mthumb --specs=picolibc.specs -ffunction-sections -fdata-sections -ffp-contract=off")
set(CMAKE_C_FLAGS_INIT "${_seaforce_common}")
set(CMAKE_CXX_FLAGS_INIT "${_seaforce_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${SEAFORCE_CPU_FLAGS} -mthumb")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
