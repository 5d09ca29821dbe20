file(GLOB WALKOPT_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM WALKOPT_STUDY_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(walkopt_study STATIC ${WALKOPT_STUDY_SOURCES})
target_include_directories(walkopt_study PUBLIC ${WALKOPT_SOURCE_DIR})
target_link_libraries(walkopt_study PUBLIC walkopt_optimizers walkopt_problems CLI11::CLI11
                                           nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
add_executable(study main.cc)
target_link_libraries(study PRIVATE walkopt_study)
