# Defines the imported target mujoco::mujoco from Debian's libmujoco-dev, for seaforce_mujoco and
# for the users of the installed package (seaforceConfig.cmake includes this file for the mujoco
# component). Debian's own mujocoConfig.cmake cannot be used: it names /usr/include/libqhull_r,
# which libmujoco-dev does not install, and CMake rejects a target with a missing include path.
# Sets seaforce_libmujoco_FOUND.
set(seaforce_libmujoco_FOUND FALSE)
if(TARGET mujoco::mujoco)
  set(seaforce_libmujoco_FOUND TRUE)
  return()
endif()
find_library(MUJOCO_LIBRARY NAMES mujoco)
find_path(MUJOCO_INCLUDE_DIR NAMES mujoco/mujoco.h)
if(MUJOCO_LIBRARY AND MUJOCO_INCLUDE_DIR)
  add_library(mujoco::mujoco UNKNOWN IMPORTED)
  set_target_properties(mujoco::mujoco PROPERTIES IMPORTED_LOCATION "${MUJOCO_LIBRARY}"
                                                  INTERFACE_INCLUDE_DIRECTORIES "${MUJOCO_INCLUDE_DIR}")
  set(seaforce_libmujoco_FOUND TRUE)
endif()
