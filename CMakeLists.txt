# boresight: in-flight boresight calibration of a spacecraft camera against its star
# tracker, and geo-referencing from the calibrated images. One library per folder
# (cmake/BoresightLibrary.cmake); the `boresight` executable is built at build/boresight.
# `cmake --install build --prefix P` installs the libraries, their headers, the executable
# and the package find_package(boresight) reads (targets boresight::<library>).
cmake_minimum_required(VERSION 3.25)
# The one version: `boresight --version`, experiment.json, boresightConfigVersion.cmake.
project(boresight VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

# ccache when installed, unless a launcher is given (-DCMAKE_CXX_COMPILER_LAUNCHER=...).
option(BORESIGHT_CCACHE "Compile through ccache when it is installed" ON)
if(BORESIGHT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER
   AND NOT DEFINED ENV{CMAKE_CXX_COMPILER_LAUNCHER})
  find_program(BORESIGHT_CCACHE_PROGRAM ccache)
  if(BORESIGHT_CCACHE_PROGRAM)
    set(CMAKE_C_COMPILER_LAUNCHER ${BORESIGHT_CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${BORESIGHT_CCACHE_PROGRAM})
  endif()
endif()

add_compile_options(-Wall -Wextra)
option(BORESIGHT_WERROR "Treat compiler warnings as errors (CI: make test WERROR=1)" OFF)
if(BORESIGHT_WERROR)
  add_compile_options(-Werror)
endif()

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

# Every dependency, each missing one named with its Debian package (a configure error).
option(BORESIGHT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BORESIGHT_BUILD_BENCH "Build the Google Benchmark target boresight_bench" ON)
include(BoresightDependencies)
if(BORESIGHT_BUILD_TESTS)
  boresight_find_package(GTest "libgtest-dev (or -DBORESIGHT_BUILD_TESTS=OFF)")
endif()
if(BORESIGHT_BUILD_BENCH)
  boresight_find_package(benchmark "libbenchmark-dev (or -DBORESIGHT_BUILD_BENCH=OFF)")
endif()
if(BORESIGHT_MISSING)
  list(JOIN BORESIGHT_MISSING "\n  " missing)
  message(FATAL_ERROR "missing dependencies (scripts/install-deps.sh installs them all):\n"
                      "  ${missing}")
endif()

# build/generated/boresight/version.h, included as "boresight/version.h".
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/boresight/version.h @ONLY)

include(BoresightLibrary)
include(BoresightPrecompiledHeaders)
add_subdirectory(ba)
add_subdirectory(residuals)
add_subdirectory(io)
add_subdirectory(apps)

# The package: boresightConfig.cmake, its version file (same major.minor: 0.x releases
# may break the API), the exported targets and the dependency list they need.
include(CMakePackageConfigHelpers)
set(BORESIGHT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/boresight)
install(FILES ${PROJECT_BINARY_DIR}/generated/boresight/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/boresight)
install(EXPORT boresightTargets NAMESPACE boresight::
        DESTINATION ${BORESIGHT_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/boresightConfig.cmake.in
  ${PROJECT_BINARY_DIR}/boresightConfig.cmake INSTALL_DESTINATION ${BORESIGHT_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/boresightConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/boresightConfig.cmake
              ${PROJECT_BINARY_DIR}/boresightConfigVersion.cmake
              cmake/BoresightDependencies.cmake
        DESTINATION ${BORESIGHT_INSTALL_CMAKEDIR})

# libFuzzer targets per reader (fuzz/README.md); a separate clang build directory.
option(BORESIGHT_FUZZ "Build the libFuzzer targets under fuzz/ (clang only)" OFF)
if(BORESIGHT_FUZZ)
  add_subdirectory(fuzz)
endif()

if(BORESIGHT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(BORESIGHT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
