# Builds against an installed flourish, as another project would: proof that the CMake
# package works. scripts/test installs into a temporary prefix and builds this with
# -DCMAKE_PREFIX_PATH=<prefix>.
cmake_minimum_required(VERSION 3.25)
project(flourish_install_consumer LANGUAGES CXX)

find_package(flourish REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE flourish::project)
