# The MuJoCo engine: the only library that includes MuJoCo's headers; it needs no Simbody.
file(GLOB WALKOPT_ENV_MUJOCO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(walkopt_env_mujoco STATIC ${WALKOPT_ENV_MUJOCO_SOURCES})
target_link_libraries(walkopt_env_mujoco PUBLIC walkopt_env_core PRIVATE ${WALKOPT_MUJOCO_LIBRARY})
target_include_directories(walkopt_env_mujoco SYSTEM PRIVATE ${WALKOPT_MUJOCO_INCLUDE_DIR})
