# Cortex-M7 with the double-precision FPU (STM32F7/H7, i.MX RT of a Teensy 4.x; QEMU's
# mps2-an500): doubles in hardware.
set(SEAFORCE_CPU m7)
set(SEAFORCE_CPU_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
