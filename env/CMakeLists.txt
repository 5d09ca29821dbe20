# env/ by engine. walkopt_env_core is what every engine shares and includes no engine: the robot
# model (env/robot_model.h), the configuration, the terrain, the servo solve. Each engine is a
# library of its own folder on top of the core (env/simbody/, env/mujoco/), and walkopt_env
# (WalkingEnv and the engine factory, MakePhysicsEngine) links them all: a new engine is a
# folder, its library, and one line in the factory.
file(GLOB WALKOPT_ENV_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
set(WALKOPT_ENV_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/walking_env.cc
                        ${CMAKE_CURRENT_SOURCE_DIR}/physics_engine.cc)
list(REMOVE_ITEM WALKOPT_ENV_CORE_SOURCES ${WALKOPT_ENV_SOURCES})
add_library(walkopt_env_core STATIC ${WALKOPT_ENV_CORE_SOURCES})
target_include_directories(walkopt_env_core PUBLIC $<BUILD_INTERFACE:${WALKOPT_SOURCE_DIR}>)
target_link_libraries(walkopt_env_core PUBLIC walkopt_base Eigen3::Eigen yaml-cpp tinyxml2::tinyxml2
                                              nlohmann_json::nlohmann_json)

add_subdirectory(simbody)
add_subdirectory(mujoco)

add_library(walkopt_env STATIC ${WALKOPT_ENV_SOURCES})
target_link_libraries(walkopt_env PUBLIC walkopt_env_core walkopt_env_simbody walkopt_env_mujoco)

# Simbody 3.7's headers do not compile as C++20 (C++20's reversed operator== makes its index
# comparisons ambiguous), so env/ is C++17 and keeps Simbody out of every header outside
# env/simbody/: the C++20 layers above never see a Simbody header.
set_target_properties(walkopt_env_core walkopt_env_simbody walkopt_env_mujoco walkopt_env
                      PROPERTIES CXX_STANDARD 17)

# The MuJoCo engine and the core stand without Simbody: neither links a Simbody library
# (tests/env/engine_boundaries.sh also checks their archives for Simbody symbols).
foreach(target walkopt_env_core walkopt_env_mujoco)
  get_target_property(_walkopt_links ${target} LINK_LIBRARIES)
  foreach(lib ${_walkopt_links})
    if(lib IN_LIST Simbody_LIBRARIES OR lib STREQUAL "walkopt_env_simbody")
      message(FATAL_ERROR "walkopt: ${target} links ${lib}: only env/simbody/ may use Simbody")
    endif()
  endforeach()
endforeach()
