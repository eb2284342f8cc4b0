# The MuJoCo plant backend (docs/mujoco.md): a PlantEngine on libmujoco for sim.engine = mujoco.
#
# A library like the others, installed as the package's optional component `mujoco`. A program
# that wants SimulatedSea(scenario) to honour sim.engine = mujoco calls
# register_mujoco_plant_engine() once: a registration by a static initialiser would be dropped by
# the linker whenever nothing else of the archive's object is referenced.
file(GLOB SEAFORCE_MUJOCO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(seaforce_mujoco ${SEAFORCE_MUJOCO_SOURCES})
add_library(seaforce::mujoco ALIAS seaforce_mujoco)
set_target_properties(seaforce_mujoco PROPERTIES EXPORT_NAME mujoco)
target_link_libraries(seaforce_mujoco PUBLIC seaforce mujoco::mujoco
                                      PRIVATE $<BUILD_INTERFACE:seaforce_warnings>)
target_compile_definitions(
  seaforce_mujoco
  PUBLIC SEAFORCE_HAS_MUJOCO_ENGINE=1
  PRIVATE SEAFORCE_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
          SEAFORCE_INSTALL_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/seaforce/models")

install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/seaforce/models
        FILES_MATCHING PATTERN "*.xml")

# The program that prints the cross-validation numbers of docs/mujoco.md.
if(SEAFORCE_BUILD_EXAMPLES)
  add_executable(seaforce_mujoco_cross_validation
                 ${PROJECT_SOURCE_DIR}/examples/mujoco_cross_validation.cpp)
  target_link_libraries(seaforce_mujoco_cross_validation PRIVATE seaforce_mujoco seaforce_warnings)
endif()
