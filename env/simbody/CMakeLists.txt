# The Simbody engine: the only library that includes Simbody's headers (env/simbody/simbody.cmake says
# which Simbody, and with which NDEBUG setting, it is compiled against).
file(GLOB WALKOPT_ENV_SIMBODY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(walkopt_env_simbody STATIC ${WALKOPT_ENV_SIMBODY_SOURCES})
target_link_libraries(walkopt_env_simbody PUBLIC walkopt_env_core PRIVATE ${Simbody_LIBRARIES})
# Private: no installed header includes Simbody's. The tests include the engine's internals,
# so the tree's own targets see Simbody's headers.
target_include_directories(walkopt_env_simbody SYSTEM PUBLIC
                           $<BUILD_INTERFACE:${Simbody_INCLUDE_DIR}>)
target_compile_definitions(walkopt_env_simbody PRIVATE ${WALKOPT_SIMBODY_DEFINITIONS})
