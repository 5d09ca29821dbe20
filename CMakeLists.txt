cmake_minimum_required(VERSION 3.22)
project(walkopt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Debian's Simbody 3.7 was built without NDEBUG and some of its header classes change
# layout with it: code compiled with -DNDEBUG segfaults inside Simbody while realizing the
# topology. So the optimised build is plain -O2, never CMake's Release (-O3 -DNDEBUG).
# tests/env/simbody/ndebug_guard_test.cc fails if NDEBUG ever leaks back in. (Only env/simbody/
# sees Simbody's headers, and with Simbody built with NDEBUG it compiles with NDEBUG:
# env/simbody/simbody.cmake.)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Optimized CACHE STRING "Build type" FORCE)
endif()
# A normal variable: CMake pre-creates an empty cache entry for a custom build type.
set(CMAKE_CXX_FLAGS_OPTIMIZED "-O2 -g1")
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")

include(cmake/WalkoptWarnings.cmake)

option(WALKOPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(WALKOPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
option(WALKOPT_TSAN "Build with ThreadSanitizer" OFF)
if(WALKOPT_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# Each dependency with the Debian package that provides it.
macro(walkopt_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "walkopt: ${pkg} not found. Install it with: apt-get install ${debian} "
                        "(or run scripts/install-deps)")
  endif()
endmacro()

include(env/simbody/simbody.cmake)  # Debian's Simbody or the NDEBUG build of scripts/build-simbody
# Debian's mujocoConfig.cmake names a qhull include folder no package installs: find the library
# and header directly.
find_library(WALKOPT_MUJOCO_LIBRARY mujoco)
find_path(WALKOPT_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(NOT WALKOPT_MUJOCO_LIBRARY OR NOT WALKOPT_MUJOCO_INCLUDE_DIR)
  message(FATAL_ERROR "walkopt: MuJoCo not found. Install it with: apt-get install libmujoco-dev "
                      "(or run scripts/install-deps)")
endif()
walkopt_require(Eigen3 libeigen3-dev)
walkopt_require(NLopt libnlopt-cxx-dev)
walkopt_require(Ceres libceres-dev)
walkopt_require(Pagmo libpagmo-dev)
walkopt_require(yaml-cpp libyaml-cpp-dev)
walkopt_require(GTest libgtest-dev)
walkopt_require(CLI11 libcli11-dev)
walkopt_require(nlohmann_json nlohmann-json3-dev)
walkopt_require(tinyxml2 libtinyxml2-dev)
find_package(Threads REQUIRED)
# Distributed evaluation under mpirun (docs/cluster.md): on when OpenMPI is installed.
option(WALKOPT_MPI "Distribute evaluations over MPI ranks (openmpi)" ON)
if(WALKOPT_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(NOT MPI_CXX_FOUND)
    message(STATUS "walkopt: MPI not found (apt-get install libopenmpi-dev): building without it")
    set(WALKOPT_MPI OFF)
  endif()
endif()
find_package(benchmark QUIET)

set(WALKOPT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_compile_definitions(WALKOPT_VERSION="${PROJECT_VERSION}"
                        WALKOPT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Dependency direction: study, python -> optimizers, problems -> env -> base. Never back. Inside
# env/: the engines' libraries over a shared core (env/CMakeLists.txt); inside study/: tasks <- run <-
# walking, benchmark <- viewer <- cli (study/CMakeLists.txt).
add_subdirectory(base)
add_subdirectory(env)
add_subdirectory(problems)
add_subdirectory(optimizers)
add_subdirectory(study)
include(cmake/WalkoptPackage.cmake)  # install rules, the exported CMake package
option(WALKOPT_PYTHON_MODULE "Build the Python package (off in sanitizer builds)" ON)
if(WALKOPT_PYTHON_MODULE)
  add_subdirectory(python)  # -> optimizers, problems, study's task scheduler
endif()

enable_testing()
add_subdirectory(tests)
if(benchmark_FOUND)
  add_subdirectory(bench)  # Google Benchmark micro-benchmarks, not `study bench`
endif()
