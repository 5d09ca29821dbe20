# A program of its own built against an installed walkopt (docs/cmake-package.md):
#   cmake --install build --prefix ~/walkopt-install          # in the walkopt tree
#   cmake -S examples/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=~/walkopt-install
#   cmake --build /tmp/consumer && /tmp/consumer/walk_individual && /tmp/consumer/minimize
cmake_minimum_required(VERSION 3.22)
project(walkopt_consumer LANGUAGES CXX)

find_package(walkopt 0.1 REQUIRED)

# Builds an env, walks an individual file (default: the paper's Table 4 gait), prints the score.
add_executable(walk_individual walk_individual.cc)
target_link_libraries(walk_individual PRIVATE walkopt::problems)

# CMA-ES (or any registered optimizer) on an objective written here.
add_executable(minimize minimize.cc)
target_link_libraries(minimize PRIVATE walkopt::optimizers)
