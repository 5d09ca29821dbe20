file(GLOB WALKOPT_PROBLEMS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(walkopt_problems STATIC ${WALKOPT_PROBLEMS_SOURCES})
target_include_directories(walkopt_problems PUBLIC $<BUILD_INTERFACE:${WALKOPT_SOURCE_DIR}>)
target_link_libraries(walkopt_problems PUBLIC walkopt_env yaml-cpp)
