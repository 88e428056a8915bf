# A project outside the tree that builds on an installed boresight, as a user's would:
# find_package(boresight) and the imported targets, nothing else from the source tree.
# tests/install/run.sh configures it against a temporary install prefix.
cmake_minimum_required(VERSION 3.25)
project(boresight_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(boresight 0.1 REQUIRED)
message(STATUS "boresight ${boresight_VERSION} from ${boresight_DIR}")

add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE boresight::ba_calib boresight::boresight_io)
# The version find_package saw, to compare with the installed boresight/version.h.
target_compile_definitions(consumer PRIVATE
  CONSUMER_PACKAGE_VERSION="${boresight_VERSION}")
