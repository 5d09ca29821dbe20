file(GLOB WALKOPT_OPTIMIZERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(walkopt_optimizers STATIC ${WALKOPT_OPTIMIZERS_SOURCES})
target_include_directories(walkopt_optimizers PUBLIC $<BUILD_INTERFACE:${WALKOPT_SOURCE_DIR}>)
target_link_libraries(walkopt_optimizers PUBLIC Eigen3::Eigen NLopt::nlopt Ceres::ceres
                                                nlohmann_json::nlohmann_json)
# pagmo2 (and the Boost it brings) only behind optimizers/pagmo_optimizer.cc.
target_link_libraries(walkopt_optimizers PRIVATE Pagmo::pagmo)
