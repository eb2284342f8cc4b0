# Portable random numbers: the seeded checksums must be the same with GCC/libstdc++ (this build)
# and Clang/libc++ (check_libcxx.sh compiles the core library and the program with clang++
# -stdlib=libc++ in its own directory).
add_executable(seaforce_seeded_checksum seeded_checksum.cpp)
target_link_libraries(seaforce_seeded_checksum PRIVATE seaforce::seaforce seaforce_warnings)
target_compile_options(seaforce_seeded_checksum PRIVATE -ffp-contract=off)
add_test(NAME portable.checksum COMMAND seaforce_seeded_checksum)
set_tests_properties(portable.checksum PROPERTIES LABELS portable)
