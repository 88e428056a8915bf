# boresight_add_library(name SOURCES a.cc b.cc ...): one library of the project, as every
# folder's CMakeLists.txt declares it (dependencies follow with target_link_libraries):
# the target `name`, its alias boresight::name, and includes by path from the top
# ("ba/calib/calibrate.h") for the target and everything that links it.
include_guard(GLOBAL)

function(boresight_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES")
  if(arg_UNPARSED_ARGUMENTS OR NOT arg_SOURCES)
    message(FATAL_ERROR "usage: boresight_add_library(${name} SOURCES a.cc ...), "
                        "found extra arguments '${arg_UNPARSED_ARGUMENTS}'")
  endif()
  add_library(${name} ${arg_SOURCES})
  add_library(boresight::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
endfunction()
