include(GoogleTest)
# Labels and a timeout for every test of a gtest binary: `fast` or `slow` and the source folder
# (`ctest -L env`). gtest_discover_tests' PROPERTIES cannot carry a list (CMake 3.25 flattens
# "fast;env" on the way into the generated file, which then holds LABELS fast and no TIMEOUT),
# so a file included after the discovered tests sets them on the binary's test list.
function(walkopt_gtest_properties target labels timeout)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_LIST ${target}_TESTS)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/${target}_properties.cmake)
  file(WRITE ${file}
       "if(${target}_TESTS)\n"
       "  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${labels}\" "
       "TIMEOUT ${timeout})\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${file})
endfunction()
# One test binary per source folder (its subfolders included), for every folder of tests/ named
# after a library walkopt_<folder>, so a new folder gets its binary, labels and timeouts; files
# named *_slow_test.cc go into a second binary whose tests carry the ctest label `slow`
# (excluded from bin/test, run by bin/test --all).
file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(NOT TARGET walkopt_${dir})
    file(GLOB stray ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
    if(stray)
      message(FATAL_ERROR "tests/${dir}: C++ tests but no library walkopt_${dir} to link them to")
    endif()
    continue()
  endif()
  file(GLOB_RECURSE fast CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  file(GLOB_RECURSE slow CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_slow_test.cc)
  if(slow)
    list(REMOVE_ITEM fast ${slow})
  endif()
  set(libs walkopt_${dir})
  if(fast)
    add_executable(${dir}_tests ${fast})
    target_link_libraries(${dir}_tests PRIVATE ${libs} GTest::gtest GTest::gtest_main)
    if(dir STREQUAL "env")
      set_target_properties(${dir}_tests PROPERTIES CXX_STANDARD 17)  # includes Simbody
      target_compile_definitions(${dir}_tests PRIVATE ${WALKOPT_SIMBODY_DEFINITIONS})
    endif()
    walkopt_gtest_properties(${dir}_tests "fast;${dir}" 600)
  endif()
  if(slow)
    add_executable(${dir}_slow_tests ${slow})
    target_link_libraries(${dir}_slow_tests PRIVATE ${libs} GTest::gtest GTest::gtest_main)
    if(dir STREQUAL "env")
      set_target_properties(${dir}_slow_tests PROPERTIES CXX_STANDARD 17)
      target_compile_definitions(${dir}_slow_tests PRIVATE ${WALKOPT_SIMBODY_DEFINITIONS})
    endif()
    walkopt_gtest_properties(${dir}_slow_tests "slow;${dir}" 3600)
  endif()
endforeach()
# GAlib 2.4.7 (Debian's libga-dev, no CMake package): the reference the paper's GA is
# compared with (optimizers/galib_reference_test.cc).
find_library(WALKOPT_GALIB_LIBRARY ga)
find_path(WALKOPT_GALIB_INCLUDE_DIR ga/GASStateGA.h)
if(NOT WALKOPT_GALIB_LIBRARY OR NOT WALKOPT_GALIB_INCLUDE_DIR)
  message(FATAL_ERROR "walkopt: GAlib not found. Install it with: apt-get install libga-dev "
                      "(or run scripts/install-deps)")
endif()
if(TARGET optimizers_tests)
  target_include_directories(optimizers_tests SYSTEM PRIVATE ${WALKOPT_GALIB_INCLUDE_DIR})
  target_link_libraries(optimizers_tests PRIVATE ${WALKOPT_GALIB_LIBRARY})
endif()
# The study CLI tests run the real executable.
if(TARGET study_tests)
  target_compile_definitions(study_tests PRIVATE WALKOPT_STUDY_BIN="$<TARGET_FILE:study>")
  add_dependencies(study_tests study)
endif()
# The study view page in Debian's chromium (headless, driven by playwright-core from npm, both
# installed by scripts/install-deps); exits 77, a skip, only when chromium is not installed.
find_program(WALKOPT_NODE node)
if(WALKOPT_NODE)
  add_test(NAME ViewBrowserTest
           COMMAND ${WALKOPT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/view_test.mjs
                   $<TARGET_FILE:study> ${WALKOPT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser)
else()
  add_test(NAME ViewBrowserTest COMMAND sh -c "echo 'node is missing: run scripts/install-deps'; exit 1")
endif()
set_tests_properties(ViewBrowserTest PROPERTIES LABELS "fast;study;browser" SKIP_RETURN_CODE 77
                                                TIMEOUT 300)
# The Python package's tests: pytest under the interpreter the module was built for, one
# CTest test per file so they run in parallel. A file whose tests were all skipped exits 77
# (conftest.py), a ctest skip; -rs prints the reason bin/test names.
if(TARGET _walkopt)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test ${python_tests})
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${WALKOPT_PYTHON} -m pytest -q -rs -p no:cacheprovider ${test}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${name} PROPERTIES LABELS "fast;python" TIMEOUT 600
      SKIP_RETURN_CODE 77
      ENVIRONMENT "PYTHONPATH=${WALKOPT_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1;WALKOPT_STUDY=$<TARGET_FILE:study>")
  endforeach()
endif()
# env/ by engine: Simbody's headers only in env/simbody/, MuJoCo's only in env/mujoco/, and
# neither the shared core nor the MuJoCo engine holds a Simbody symbol.
add_test(NAME EngineBoundaries
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/env/engine_boundaries.sh ${WALKOPT_SOURCE_DIR}
                 $<TARGET_FILE:walkopt_env_core> $<TARGET_FILE:walkopt_env_mujoco>)
set_tests_properties(EngineBoundaries PROPERTIES LABELS "fast;env;lint" TIMEOUT 120)
# The project's lint: no words of the development process in any tracked file, README.md at
# most 250 lines, every study config under configs/ validates.
add_test(NAME ProjectLint
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint/project_lint.sh ${WALKOPT_SOURCE_DIR}
                 $<TARGET_FILE:study>)
set_tests_properties(ProjectLint PROPERTIES LABELS "fast;lint" TIMEOUT 300)
add_test(NAME ProjectLintSelfTest
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint/project_lint_selftest.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/lint/project_lint.sh $<TARGET_FILE:study>)
set_tests_properties(ProjectLintSelfTest PROPERTIES LABELS "fast;lint" TIMEOUT 120)
# Every test the docs name ("test `X` shows ...", ctest `X`, --gtest_filter patterns) exists;
# the self-test plants missing names.
add_test(NAME DocTestNames
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lint/doc_test_names.py
                 ${WALKOPT_SOURCE_DIR})
set_tests_properties(DocTestNames PROPERTIES LABELS "fast;lint" TIMEOUT 60)
add_test(NAME DocTestNamesSelfTest
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lint/doc_test_names.py --self-test)
set_tests_properties(DocTestNamesSelfTest PROPERTIES LABELS "fast;lint" TIMEOUT 60)
# The scripts' name selections fail on a renamed test (scripts/test-selection.sh).
add_test(NAME TestSelectionSelfTest
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint/test_selection_selftest.sh ${WALKOPT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})
set_tests_properties(TestSelectionSelfTest PROPERTIES LABELS "fast;lint" TIMEOUT 120)
# Every ctest entry keeps its labels and timeout as ctest reads them (the gtest ones by folder).
add_test(NAME CtestProperties
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lint/ctest_properties.py
                 ${CMAKE_BINARY_DIR})
set_tests_properties(CtestProperties PROPERTIES LABELS "fast;lint" TIMEOUT 120)
# Reliability (docs/reliability.md): the bad-input corpus runs the real study binary on every
# case of tests/reliability/bad_input_cases.txt; the fault harness kills and resumes studies
# (slow); the sanitizer run rebuilds the tree under ASan+UBSan and TSan in build-sanitize*/ (slow).
add_test(NAME BadInputCorpus
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reliability/bad_input_corpus.py
                 $<TARGET_FILE:study>)
set_tests_properties(BadInputCorpus PROPERTIES LABELS "fast;study;reliability" TIMEOUT 900)
add_test(NAME FaultHarness
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reliability/fault_harness.py
                 $<TARGET_FILE:study> --trials 10)
set_tests_properties(FaultHarness PROPERTIES LABELS "slow;study;reliability" TIMEOUT 3600)
add_test(NAME Sanitizers COMMAND ${WALKOPT_SOURCE_DIR}/scripts/sanitize)
set_tests_properties(Sanitizers PROPERTIES LABELS "slow;reliability" TIMEOUT 14400)
# Distributed evaluation under a real mpirun (2 ranks, oversubscribed, allowed as root as CI
# runs): layouts compared byte for byte, a killed rank resumed, a hung rank reported.
if(WALKOPT_MPI)
  add_test(NAME MpiStudyTest
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/study/run/mpi_study_test.py
                   $<TARGET_FILE:study> ${MPIEXEC_EXECUTABLE})
  set_tests_properties(MpiStudyTest PROPERTIES LABELS "fast;study;mpi" TIMEOUT 600 RUN_SERIAL ON)
else()
  # Built without MPI: the entry stays, reported as skipped with the reason.
  add_test(NAME MpiStudyTest
           COMMAND sh -c "echo 'skipped: built without MPI (apt-get install libopenmpi-dev openmpi-bin, then reconfigure)'; exit 77")
  set_tests_properties(MpiStudyTest PROPERTIES LABELS "fast;study;mpi" SKIP_RETURN_CODE 77
                                               TIMEOUT 60)
endif()
# The installed CMake package: cmake --install into a temporary prefix, examples/consumer built
# against it from outside the tree, its score against the installed `study replay`.
add_test(NAME CMakePackage
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cmake/package_test.py
                 --build ${CMAKE_BINARY_DIR} --source ${WALKOPT_SOURCE_DIR}
                 --cmake ${CMAKE_COMMAND} --cxx ${CMAKE_CXX_COMPILER})
set_tests_properties(CMakePackage PROPERTIES LABELS "slow;package" TIMEOUT 1800)
