# boresight: in-flight boresight calibration of a spacecraft camera against its star
# tracker, and geo-referencing from the calibrated images. One library per folder; the
# `boresight` executable is built at build/boresight.
cmake_minimum_required(VERSION 3.25)
project(boresight VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra)

set(BORESIGHT_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined (empty: none)")
if(BORESIGHT_SANITIZE)
  # No recovery: a sanitizer finding fails the test that triggers it.
  add_compile_options(-fsanitize=${BORESIGHT_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${BORESIGHT_SANITIZE})
  # Eigen switches to its hand-made aligned allocator under ASan; libceres (built without
  # it) allocates Eigen matrices that our code frees (e.g. GradientChecker::ProbeResults),
  # so both sides must agree: glibc's and ASan's malloc are 16-byte aligned on x86_64.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.0 REQUIRED)
find_package(gflags REQUIRED)
find_package(glog REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
find_package(Threads REQUIRED)

# Sources include each other by path from the top: #include "ba/geometry/rotation.h".
include_directories(${PROJECT_SOURCE_DIR})

add_subdirectory(ba)
foreach(dir residuals io)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(apps)

# libFuzzer targets per reader (fuzz/README.md); a separate clang build directory.
option(BORESIGHT_FUZZ "Build the libFuzzer targets under fuzz/ (clang only)" OFF)
if(BORESIGHT_FUZZ)
  add_subdirectory(fuzz)
endif()

option(BORESIGHT_BUILD_TESTS "Build the GoogleTest suite" ON)
if(BORESIGHT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

option(BORESIGHT_BUILD_BENCH "Build the Google Benchmark target boresight_bench" ON)
if(BORESIGHT_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
