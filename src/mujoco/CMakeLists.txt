# The MuJoCo plant backend (docs/mujoco.md): a PlantEngine on libmujoco for sim.engine = mujoco.
#
# An OBJECT library, so that every program linking it gets all of its objects, including the
# static registration of the engine's factory (plant_engine.hpp): SimulatedSea(scenario) then
# honours sim.engine = mujoco without the program calling anything. Usage requirements (the
# core library, libmujoco, the include paths) propagate as for any library.
file(GLOB SEAFORCE_MUJOCO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(seaforce_mujoco OBJECT ${SEAFORCE_MUJOCO_SOURCES})
add_library(seaforce::mujoco ALIAS seaforce_mujoco)
target_include_directories(seaforce_mujoco PUBLIC ${MUJOCO_INCLUDE_DIR})
target_link_libraries(seaforce_mujoco PUBLIC seaforce ${MUJOCO_LIBRARY}
                                      PRIVATE seaforce_warnings)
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
