# seaforce_io: writing traces to files (CSV, HDF5). HDF5 is linked privately, so that the core
# library keeps depending on Eigen alone and users of the writer need no HDF5 headers. It is
# found through pkg-config (Debian's libhdf5-dev ships hdf5.pc), which, unlike FindHDF5, does not
# need the C language enabled.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET GLOBAL hdf5)  # GLOBAL: tests/io reads back
# zlib for the probe that decides which columns are worth compressing (trace_hdf5.cpp).
find_package(ZLIB REQUIRED)
add_library(seaforce_io trace_writer.cpp trace_csv.cpp trace_hdf5.cpp)
add_library(seaforce::io ALIAS seaforce_io)
target_link_libraries(seaforce_io PUBLIC seaforce PRIVATE PkgConfig::HDF5 ZLIB::ZLIB
                                                          $<BUILD_INTERFACE:seaforce_warnings>)
set_target_properties(seaforce_io PROPERTIES EXPORT_NAME io)
