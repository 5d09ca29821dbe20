# The installed CMake package (docs/cmake-package.md): `cmake --install build --prefix P`, then
# in any other project find_package(walkopt REQUIRED) and walkopt::env, walkopt::problems,
# walkopt::optimizers, walkopt::study_run, ... The same names work in-tree (ALIAS targets).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(WALKOPT_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/walkopt)
set(WALKOPT_INSTALL_INCLUDE_DIR ${CMAKE_INSTALL_INCLUDEDIR}/walkopt)
set(WALKOPT_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/walkopt)

# Each library exported as walkopt::<name without walkopt_>; walkopt::study is all of study/.
set(WALKOPT_PACKAGE_LIBRARIES walkopt_base walkopt_env_core walkopt_env_simbody walkopt_env_mujoco
    walkopt_env_bullet walkopt_env walkopt_problems walkopt_optimizers walkopt_tasks walkopt_study_run
    walkopt_study_walking walkopt_study_benchmark walkopt_study_viewer walkopt_study_cli walkopt_study)
foreach(target ${WALKOPT_PACKAGE_LIBRARIES})
  string(REPLACE "walkopt_" "" name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(walkopt::${name} ALIAS ${target})
  # The headers include each other as in the tree ("env/env_config.h"); a program may write
  # either "env/walking_env.h" or <walkopt/env/walking_env.h>.
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${WALKOPT_INSTALL_INCLUDE_DIR}>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(target MATCHES "^walkopt_(base|env)")
    target_compile_features(${target} INTERFACE cxx_std_17)  # itself C++17: Simbody
  else()
    target_compile_features(${target} INTERFACE cxx_std_20)
  endif()
endforeach()

# base/data_dir.cc's last resort: this build's configured install folder.
set_property(SOURCE ${WALKOPT_SOURCE_DIR}/base/data_dir.cc DIRECTORY ${WALKOPT_SOURCE_DIR}/base APPEND
             PROPERTY COMPILE_DEFINITIONS
             WALKOPT_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/walkopt")

install(TARGETS ${WALKOPT_PACKAGE_LIBRARIES} EXPORT walkopt-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS study RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Every header of these folders, under include/walkopt/<folder>/. The engines' folders
# (env/simbody/, env/mujoco/) are their libraries' implementation and the only headers that
# include Simbody's or MuJoCo's, so no installed header needs Simbody's (C++17-only,
# NDEBUG-sensitive) headers.
foreach(folder base env problems optimizers study/tasks study/run study/walking study/benchmark
               study/viewer study/cli)
  file(GLOB headers RELATIVE ${WALKOPT_SOURCE_DIR} CONFIGURE_DEPENDS
       ${WALKOPT_SOURCE_DIR}/${folder}/*.h)
  install(FILES ${headers} DESTINATION ${WALKOPT_INSTALL_INCLUDE_DIR}/${folder})
endforeach()

# Data under share/walkopt/, laid out as in the tree (base/data_dir.h finds it at run time):
# the URDFs, the gaits, the entry-point and benchmark configs (configs/experiments/ cite
# results/reference/ of a clone).
install(DIRECTORY env/models DESTINATION ${WALKOPT_INSTALL_DATA_DIR}/env)
install(DIRECTORY configs/gaits configs/bench DESTINATION ${WALKOPT_INSTALL_DATA_DIR}/configs)
file(GLOB WALKOPT_ENTRY_CONFIGS CONFIGURE_DEPENDS ${WALKOPT_SOURCE_DIR}/configs/*.yaml)
install(FILES ${WALKOPT_ENTRY_CONFIGS} DESTINATION ${WALKOPT_INSTALL_DATA_DIR}/configs)

# The same Simbody the libraries were built against: an NDEBUG build's class layouts differ.
if(WALKOPT_SIMBODY_PREFIX)
  set(WALKOPT_PACKAGE_FIND_SIMBODY
      "find_dependency(Simbody CONFIG PATHS \"${WALKOPT_SIMBODY_PREFIX}\" NO_DEFAULT_PATH)")
else()
  set(WALKOPT_PACKAGE_FIND_SIMBODY "find_dependency(Simbody)")
endif()

# Optional dependencies a build may link (the MPI evaluator): re-found by the config when used.
set(WALKOPT_PACKAGE_FIND_OPTIONAL "")
if(TARGET MPI::MPI_CXX)
  string(APPEND WALKOPT_PACKAGE_FIND_OPTIONAL "find_dependency(MPI COMPONENTS CXX)\n")
endif()
install(EXPORT walkopt-targets NAMESPACE walkopt:: DESTINATION ${WALKOPT_INSTALL_CMAKE_DIR})
configure_package_config_file(
  ${WALKOPT_SOURCE_DIR}/cmake/walkopt-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/walkopt-config.cmake INSTALL_DESTINATION ${WALKOPT_INSTALL_CMAKE_DIR}
  PATH_VARS WALKOPT_INSTALL_DATA_DIR)
# 0.x: a minor version may change the interfaces.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/walkopt-config-version.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/walkopt-config.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/walkopt-config-version.cmake
              ${WALKOPT_SOURCE_DIR}/cmake/walkopt_data_dir.cc
        DESTINATION ${WALKOPT_INSTALL_CMAKE_DIR})
