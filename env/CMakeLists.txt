file(GLOB WALKOPT_ENV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/bullet/*.cc)
add_library(walkopt_env STATIC ${WALKOPT_ENV_SOURCES})
target_include_directories(walkopt_env PUBLIC $<BUILD_INTERFACE:${WALKOPT_SOURCE_DIR}>)
target_link_libraries(walkopt_env PUBLIC Eigen3::Eigen yaml-cpp tinyxml2::tinyxml2
                                         nlohmann_json::nlohmann_json)
# Private: no installed header includes Simbody's or MuJoCo's. The tests include env internals,
# so the tree's own targets see Simbody's headers.
target_link_libraries(walkopt_env PRIVATE ${Simbody_LIBRARIES} ${WALKOPT_MUJOCO_LIBRARY})
target_include_directories(walkopt_env SYSTEM PUBLIC $<BUILD_INTERFACE:${Simbody_INCLUDE_DIR}>)
target_compile_definitions(walkopt_env PRIVATE ${WALKOPT_SIMBODY_DEFINITIONS})
target_include_directories(walkopt_env SYSTEM PRIVATE ${WALKOPT_MUJOCO_INCLUDE_DIR})
# Simbody 3.7's headers do not compile as C++20 (C++20's reversed operator== makes its index
# comparisons ambiguous), so env/ is C++17 and keeps Simbody out of its public headers (pimpl):
# the C++20 layers above never see a Simbody header.
set_target_properties(walkopt_env PROPERTIES CXX_STANDARD 17)
# Bullet (Debian's libbullet-dev 3.24, single precision like V-REP's 2.83): env/bullet only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(WALKOPT_BULLET REQUIRED IMPORTED_TARGET bullet)
target_link_libraries(walkopt_env PRIVATE PkgConfig::WALKOPT_BULLET)
