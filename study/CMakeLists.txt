file(GLOB WALKOPT_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM WALKOPT_STUDY_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(walkopt_study STATIC ${WALKOPT_STUDY_SOURCES})
target_include_directories(walkopt_study PUBLIC ${WALKOPT_SOURCE_DIR})
target_link_libraries(walkopt_study PUBLIC walkopt_optimizers walkopt_problems CLI11::CLI11
                                           nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
add_executable(study main.cc)
target_link_libraries(study PRIVATE walkopt_study)

# The viewer of `study view`: its page, script and Debian's three.js (libjs-three) compiled in,
# so the pages it writes stand alone offline and the binary reads nothing at run time.
set(WALKOPT_THREE_DIR /usr/share/javascript/three CACHE PATH "libjs-three's folder")
set(WALKOPT_VIEW_FILES ${CMAKE_CURRENT_SOURCE_DIR}/viewer/page.html
    ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js ${WALKOPT_THREE_DIR}/build/three.min.js
    ${WALKOPT_THREE_DIR}/examples/js/controls/OrbitControls.js)
foreach(file ${WALKOPT_VIEW_FILES})
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${file} is missing: run scripts/install-deps (Debian package libjs-three)")
  endif()
endforeach()
list(GET WALKOPT_VIEW_FILES 0 page)
list(GET WALKOPT_VIEW_FILES 1 viewer)
list(GET WALKOPT_VIEW_FILES 2 three)
list(GET WALKOPT_VIEW_FILES 3 controls)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cc
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/view_assets.cc -DPAGE=${page}
          -DVIEWER=${viewer} -DTHREE=${three} -DCONTROLS=${controls}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed.cmake
  DEPENDS ${WALKOPT_VIEW_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/embed.cmake
  COMMENT "Embedding the viewer's files")
target_sources(walkopt_study PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/view_assets.cc)
