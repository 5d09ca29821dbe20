# The `walkopt` Python package: a pybind11 extension (_walkopt) over env, problems and
# optimizers, plus the pure-Python layer in walkopt/. Built into build/python/walkopt/, so
# `PYTHONPATH=build/python /usr/bin/python3 -c 'import walkopt'` works without installing.

# Debian's pybind11, numpy and pytest belong to the system interpreter, not to whatever python3
# comes first on PATH (a pyenv shim on some machines).
set(WALKOPT_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
set(Python_EXECUTABLE ${WALKOPT_PYTHON})
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python_Development.Module_FOUND)
  message(FATAL_ERROR "walkopt: Python headers for ${WALKOPT_PYTHON} not found. Install them "
                      "with: apt-get install python3-dev (or run scripts/install-deps)")
endif()
walkopt_require(pybind11 pybind11-dev CONFIG)

# The static libraries end up inside a shared object.
set_target_properties(walkopt_base walkopt_env_core walkopt_env_simbody walkopt_env_mujoco walkopt_env
                      walkopt_problems walkopt_optimizers walkopt_tasks
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB WALKOPT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
# NO_EXTRAS: no LTO or stripping (a plain -O2 build like the rest of the tree).
pybind11_add_module(_walkopt MODULE NO_EXTRAS ${WALKOPT_PYTHON_SOURCES})
target_link_libraries(_walkopt PRIVATE walkopt_problems walkopt_optimizers walkopt_tasks)
set(WALKOPT_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/walkopt)
set_target_properties(_walkopt PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${WALKOPT_PYTHON_PACKAGE_DIR})

# The pure-Python files next to the extension (re-copied whenever one changes).
file(GLOB WALKOPT_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/walkopt/*.py)
foreach(file ${WALKOPT_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${WALKOPT_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
endforeach()
set(WALKOPT_PYTHONPATH ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/walkopt/_build_info.py.in
               ${WALKOPT_PYTHON_PACKAGE_DIR}/_build_info.py @ONLY)
