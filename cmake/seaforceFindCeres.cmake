# Defines the imported target seaforce_ceres::ceres for seaforce_identification and for the users
# of the installed package (seaforceConfig.cmake includes this file for the identification
# component). Sets seaforce_ceres_FOUND.
#
# Ceres' CMake package needs glog's, and Debian's glog package needs the libunwind-dev of
# nongnu.org, which cannot be installed beside the libunwind-14-dev that libc++-14-dev brings:
# glog-config then fails to find "Unwind". libceres.so links glog itself, so when the package
# cannot be loaded the library and its headers are found directly.
set(seaforce_ceres_FOUND FALSE)
if(TARGET seaforce_ceres::ceres)
  set(seaforce_ceres_FOUND TRUE)
  return()
endif()
find_package(Ceres QUIET)
if(TARGET Ceres::ceres)
  add_library(seaforce_ceres::ceres INTERFACE IMPORTED GLOBAL)
  set_target_properties(seaforce_ceres::ceres PROPERTIES INTERFACE_LINK_LIBRARIES Ceres::ceres)
  set(seaforce_ceres_FOUND TRUE)
  return()
endif()
find_path(SEAFORCE_CERES_INCLUDE_DIR ceres/ceres.h)
find_library(SEAFORCE_CERES_LIBRARY ceres)
find_library(SEAFORCE_GLOG_LIBRARY glog)
if(SEAFORCE_CERES_INCLUDE_DIR AND SEAFORCE_CERES_LIBRARY AND SEAFORCE_GLOG_LIBRARY)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  add_library(seaforce_ceres::ceres INTERFACE IMPORTED GLOBAL)
  set_target_properties(seaforce_ceres::ceres PROPERTIES
                        INTERFACE_INCLUDE_DIRECTORIES "${SEAFORCE_CERES_INCLUDE_DIR}"
                        INTERFACE_LINK_LIBRARIES
                        "${SEAFORCE_CERES_LIBRARY};${SEAFORCE_GLOG_LIBRARY};Eigen3::Eigen")
  set(seaforce_ceres_FOUND TRUE)
endif()
