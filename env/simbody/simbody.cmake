# Which Simbody env/simbody/ builds against. Debian's libsimbody-dev is built with Simbody's
# debug checks on (NDEBUG undefined); scripts/build-simbody builds the same source with NDEBUG
# into a cache outside the clone, and WALKOPT_SIMBODY_PREFIX (set by scripts/build when that
# cache exists) selects it. Simbody's headers change class layouts with NDEBUG, so every translation unit that
# includes them must see the library's setting: WALKOPT_SIMBODY_DEFINITIONS carries it, and the
# configure step below refuses a library whose debug symbols contradict it.
set(WALKOPT_SIMBODY_PREFIX "" CACHE PATH
    "Simbody built with NDEBUG by scripts/build-simbody (empty: Debian's libsimbody-dev)")
if(WALKOPT_SIMBODY_PREFIX)
  if(NOT EXISTS "${WALKOPT_SIMBODY_PREFIX}/walkopt-simbody-ndebug.txt")
    message(FATAL_ERROR "walkopt: WALKOPT_SIMBODY_PREFIX=${WALKOPT_SIMBODY_PREFIX} holds no "
                        "finished build (run scripts/build-simbody, or configure without it)")
  endif()
  find_package(Simbody CONFIG REQUIRED PATHS "${WALKOPT_SIMBODY_PREFIX}" NO_DEFAULT_PATH)
  set(WALKOPT_SIMBODY_NDEBUG ON)
  set(WALKOPT_SIMBODY_DEFINITIONS NDEBUG WALKOPT_SIMBODY_NDEBUG=1)
  # Installed programs keep the cache's lib/ in their RPATH, or the loader finds Debian's copy.
  set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
else()
  walkopt_require(Simbody libsimbody-dev)
  set(WALKOPT_SIMBODY_NDEBUG OFF)
  set(WALKOPT_SIMBODY_DEFINITIONS WALKOPT_SIMBODY_NDEBUG=0)
endif()

# A debug-checked SimTKcommon exports CacheEntryInfo::validatePrerequisiteVersions, which its
# headers declare only without NDEBUG: its presence tells how the library was built.
get_target_property(_walkopt_simtk_common SimTKcommon LOCATION)
file(STRINGS "${_walkopt_simtk_common}" _walkopt_debug_symbol LIMIT_COUNT 1
     REGEX "validatePrerequisiteVersions")
if(_walkopt_debug_symbol AND WALKOPT_SIMBODY_NDEBUG)
  message(FATAL_ERROR "walkopt: ${_walkopt_simtk_common} was built without NDEBUG, but "
                      "${WALKOPT_SIMBODY_PREFIX} claims an NDEBUG build: rebuild it with "
                      "scripts/build-simbody")
elseif(NOT _walkopt_debug_symbol AND NOT WALKOPT_SIMBODY_NDEBUG)
  message(FATAL_ERROR "walkopt: ${_walkopt_simtk_common} was built with NDEBUG; point "
                      "WALKOPT_SIMBODY_PREFIX at its scripts/build-simbody prefix so the "
                      "headers match it")
endif()
message(STATUS "walkopt: Simbody ${Simbody_ROOT_DIR} (NDEBUG ${WALKOPT_SIMBODY_NDEBUG})")
