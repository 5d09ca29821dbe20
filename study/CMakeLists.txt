# study/ is six libraries, each depending only on those before it:
#   tasks (the task scheduler, worker pool, task server and cluster: work handed to threads
#          and ranks; the Python module shares its scheduler)
#   <- run (config, runner, recorders, evaluator, checkpoint, results files)
#   <- walking (replay, course runs, check, rescore, plot, trajectories), benchmark (study bench)
#   <- viewer (`study view`: the recording, its page and the viewer's script)
#   <- cli (the `study` commands).
function(walkopt_study_library name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cc)
  list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cc)  # the executable's
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${WALKOPT_SOURCE_DIR}>)
  target_link_libraries(${name} PUBLIC ${ARGN})
endfunction()

add_library(walkopt_tasks STATIC tasks/task_scheduler.cc tasks/task_server.cc tasks/worker_pool.cc)
target_include_directories(walkopt_tasks PUBLIC $<BUILD_INTERFACE:${WALKOPT_SOURCE_DIR}>)
target_link_libraries(walkopt_tasks PUBLIC walkopt_problems nlohmann_json::nlohmann_json yaml-cpp
                                           Threads::Threads)
# The cluster: MPI when the build has it (WALKOPT_MPI), otherwise one process that refuses a
# launch of several ranks.
if(WALKOPT_MPI)
  target_sources(walkopt_tasks PRIVATE tasks/cluster_mpi.cc)
  target_link_libraries(walkopt_tasks PUBLIC MPI::MPI_CXX)
else()
  target_sources(walkopt_tasks PRIVATE tasks/cluster_serial.cc)
endif()
walkopt_study_library(walkopt_study_run run walkopt_tasks walkopt_optimizers walkopt_problems
                      nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
walkopt_study_library(walkopt_study_walking walking walkopt_study_run)
walkopt_study_library(walkopt_study_benchmark benchmark walkopt_study_run)
walkopt_study_library(walkopt_study_viewer viewer walkopt_study_walking)
walkopt_study_library(walkopt_study_cli cli walkopt_study_viewer walkopt_study_benchmark
                      CLI11::CLI11)

# The viewer of `study view`: its page, script and Debian's three.js (libjs-three) compiled in,
# so the pages it writes stand alone offline and the binary reads nothing at run time.
set(WALKOPT_THREE_DIR /usr/share/javascript/three CACHE PATH "libjs-three's folder")
# The viewer's script is its files in the order they run, each adding its part to
# window.walkoptView: the recording, terrain, robot, scene, episode table, then playback.
set(viewer_scripts recording terrain robot scene panel viewer)
list(TRANSFORM viewer_scripts PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/)
list(TRANSFORM viewer_scripts APPEND .js)
set(page ${CMAKE_CURRENT_SOURCE_DIR}/viewer/page.html)
set(three ${WALKOPT_THREE_DIR}/build/three.min.js)
set(controls ${WALKOPT_THREE_DIR}/examples/js/controls/OrbitControls.js)
set(WALKOPT_VIEW_FILES ${page} ${viewer_scripts} ${three} ${controls})
foreach(file ${WALKOPT_VIEW_FILES})
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${file} is missing: run scripts/install-deps (Debian package libjs-three)")
  endif()
endforeach()
list(JOIN viewer_scripts "|" viewer)  # one argument (a ; would split it), quoted by VERBATIM
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/view_assets.cc -DPAGE=${page}
          -DVIEWER=${viewer} -DTHREE=${three} -DCONTROLS=${controls}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed.cmake
  DEPENDS ${WALKOPT_VIEW_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed.cmake
  COMMENT "Embedding the viewer's files"
  VERBATIM)
target_sources(walkopt_study_viewer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cc)

# Everything study/ offers, for the tests and the micro-benchmarks.
add_library(walkopt_study INTERFACE)
target_link_libraries(walkopt_study INTERFACE walkopt_study_cli)

add_executable(study cli/main.cc)
target_link_libraries(study PRIVATE walkopt_study_cli)
