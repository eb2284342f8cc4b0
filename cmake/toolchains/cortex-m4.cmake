# Cortex-M4F with its single-precision FPU (STM32F4, QEMU's mps2-an386): the controllers'
# doubles are computed in software (libgcc's __aeabi_d*), which is what this target measures.
set(SEAFORCE_CPU m4)
set(SEAFORCE_CPU_FLAGS "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
