# The packages boresight's libraries need, each with the Debian 12 package that provides
# it. Included by the top CMakeLists.txt and, installed beside boresightConfig.cmake, by a
# user's find_package(boresight): both look for the same packages. Every package missing
# adds a line "<name> not found: apt-get install <debian package>" to BORESIGHT_MISSING;
# the includer stops with all of them (a configure error, or boresight not found).
# Ceres finds glog and gflags itself (glog uses gflags); they are named here so that a
# missing one is reported with its own package.

# boresight_find_package(name debian_package [find_package arguments...])
macro(boresight_find_package name debian)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    list(APPEND BORESIGHT_MISSING "${name} not found: apt-get install ${debian}")
  endif()
endmacro()

# boresight_pkg_check_module(PREFIX module debian_package): the imported target
# PkgConfig::PREFIX of a pkg-config module.
macro(boresight_pkg_check_module prefix module debian)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(${prefix} QUIET IMPORTED_TARGET ${module})
  endif()
  if(NOT ${prefix}_FOUND)
    list(APPEND BORESIGHT_MISSING
         "${module} (pkg-config module) not found: apt-get install ${debian}")
  endif()
endmacro()

boresight_find_package(Eigen3 libeigen3-dev 3.3 NO_MODULE)
boresight_find_package(gflags libgflags-dev)
boresight_find_package(glog libgoogle-glog-dev)
boresight_find_package(Ceres libceres-dev 2.0)
boresight_find_package(Threads libc6-dev)
boresight_find_package(PkgConfig pkg-config)
# OpenCV FileStorage files (io/opencv_camera.cc): YAML and JSON. Debian 12's yaml-cpp 0.7
# exports the target `yaml-cpp` (0.8 renames it yaml-cpp::yaml-cpp).
boresight_find_package(yaml-cpp libyaml-cpp-dev)
boresight_find_package(nlohmann_json nlohmann-json3-dev 3.2)
# No CMake package for either (DESIGN.md, Build notes): their pkg-config files.
boresight_pkg_check_module(ERFA erfa liberfa-dev)
boresight_pkg_check_module(GEOGRAPHICLIB geographiclib libgeographiclib-dev)
# Reference systems and DEM rasters (io/crs_transform.cc, io/dem_io.cc): PROJ converts
# crs.txt's coordinates (its geoid grids come with proj-data), GDAL reads the rasters.
# Both ship CMake config packages (PROJ::proj, GDAL::GDAL).
boresight_find_package(PROJ "libproj-dev proj-data" CONFIG)
boresight_find_package(GDAL libgdal-dev CONFIG)
