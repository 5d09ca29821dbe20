# What every layer includes, below env/: YAML reading with key paths in its errors
# (config_reader.h) and the data folder (data_dir.h). C++17, like env/ above it.
add_library(walkopt_base STATIC config_reader.cc data_dir.cc)
target_include_directories(walkopt_base PUBLIC $<BUILD_INTERFACE:${WALKOPT_SOURCE_DIR}>)
target_link_libraries(walkopt_base PUBLIC yaml-cpp)
set_target_properties(walkopt_base PROPERTIES CXX_STANDARD 17)
