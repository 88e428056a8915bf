# boresight_precompile_headers(target GROUP): compile target with GROUP's precompiled
# header. Parsing Eigen, Ceres and GoogleTest takes 1-2 s of most translation units
# (Release, GCC 12) and a precompiled header loads in ~0.3 s: a clean build's CPU time fell
# by a fifth (README.md). The heaviest units (Eigen's decompositions) spend their time in
# the optimiser, which this does not change.
# Each group's header is compiled once, by its own target boresight_pch_<GROUP>, which
# every target of the group reuses (REUSE_FROM). A precompiled header is valid only with
# the same macros as where it was made, so the groups follow the usage requirements:
#   eigen       libraries without Ceres (ba_geometry, ba_model, ...: no glog macros);
#   ceres       everything that links Ceres (glog's and gflags' definitions come with it);
#   test        test executables without Ceres (GTEST_HAS_PTHREAD comes with GTest);
#   test_ceres  test executables that link Ceres.
# CMake compiles with -Winvalid-pch, so a target put in the wrong group fails under
# -DBORESIGHT_WERROR=ON (and is only slower without it): GCC falls back to the text
# header. ccache caches both the headers' and the users' compiles (it needs
# sloppiness=pch_defines,time_macros, as in the development machine's ccache.conf).
# GCC 12 inlines std::string's operators differently with the header and then flagged
# three false -Warray-bounds / -Wstringop-overflow (see io/csv_table.cc, RuleText); the
# sanitizers' build (-O2) may differ from Release's (-O3) in which.
# -DBORESIGHT_PCH=OFF builds without, e.g. to check that every file includes what it
# uses (the precompiled header hides a missing #include of the headers below).
include_guard(GLOBAL)

option(BORESIGHT_PCH "Precompiled headers for Eigen, Ceres and GoogleTest" ON)
# The fuzz build instruments a few libraries with their own flags, which a shared header
# compiled without them does not match.
if(BORESIGHT_FUZZ)
  set(BORESIGHT_PCH OFF)
endif()

# The standard headers most of the sources include, then the heavy ones per group.
set(BORESIGHT_PCH_STD <algorithm> <cmath> <cstdio> <filesystem> <functional> <map>
    <memory> <optional> <set> <sstream> <string> <vector>)
set(BORESIGHT_PCH_eigen ${BORESIGHT_PCH_STD} <Eigen/Dense>)
set(BORESIGHT_PCH_ceres ${BORESIGHT_PCH_eigen} <ceres/ceres.h>)
set(BORESIGHT_PCH_test ${BORESIGHT_PCH_eigen} <gtest/gtest.h>)
set(BORESIGHT_PCH_test_ceres ${BORESIGHT_PCH_ceres} <gtest/gtest.h>)
# What the group's users link that brings compile definitions or include paths.
set(BORESIGHT_PCH_LINK_eigen Eigen3::Eigen)
set(BORESIGHT_PCH_LINK_ceres Eigen3::Eigen Ceres::ceres)
set(BORESIGHT_PCH_LINK_test Eigen3::Eigen GTest::gtest)
set(BORESIGHT_PCH_LINK_test_ceres Eigen3::Eigen Ceres::ceres GTest::gtest)

function(boresight_precompile_headers target group)
  if(NOT BORESIGHT_PCH)
    return()
  endif()
  if(NOT DEFINED BORESIGHT_PCH_${group})
    message(FATAL_ERROR "boresight_precompile_headers(${target} ${group}): the groups are "
                        "eigen, ceres, test and test_ceres")
  endif()
  set(owner boresight_pch_${group})
  if(NOT TARGET ${owner})
    # An object library that compiles the header, with the global compile options (no
    # folder adds its own) and the group's usage requirements. CMake precompiles for the
    # languages of a target's sources, hence one empty C++ source.
    set(anchor ${PROJECT_BINARY_DIR}/generated/pch/${owner}.cc)
    file(CONFIGURE OUTPUT ${anchor} CONTENT "// ${owner}: see BoresightPrecompiledHeaders.cmake\n")
    add_library(${owner} OBJECT ${anchor})
    target_link_libraries(${owner} PRIVATE ${BORESIGHT_PCH_LINK_${group}})
    target_precompile_headers(${owner} PRIVATE ${BORESIGHT_PCH_${group}})
  endif()
  target_precompile_headers(${target} REUSE_FROM ${owner})
endfunction()

# boresight_links(out wanted lib...): whether linking lib... brings wanted's usage
# requirements (directly, or through a library's public or interface dependencies; a
# private one, $<LINK_ONLY:...>, brings none). For the tests, whose libraries all exist
# by the time tests/ is read.
function(boresight_links out wanted)
  set(queue ${ARGN})
  set(seen)
  set(${out} FALSE PARENT_SCOPE)
  while(queue)
    list(POP_FRONT queue lib)
    if(lib STREQUAL wanted)
      set(${out} TRUE PARENT_SCOPE)
      return()
    endif()
    if(TARGET ${lib} AND NOT lib IN_LIST seen)
      list(APPEND seen ${lib})
      get_target_property(deps ${lib} INTERFACE_LINK_LIBRARIES)
      if(deps)
        list(FILTER deps EXCLUDE REGEX "^\\$<LINK_ONLY:")
        list(APPEND queue ${deps})
      endif()
    endif()
  endwhile()
endfunction()
