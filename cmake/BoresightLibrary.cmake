# boresight_add_library(name SOURCES a.cc b.cc ...): one library of the project, as every
# folder's CMakeLists.txt declares it (dependencies follow with target_link_libraries):
# - the target `name`, and the alias boresight::name, the name users of the installed
#   package get from find_package(boresight);
# - includes by path from the top ("ba/calib/calibrate.h", "boresight/version.h") in the
#   build tree, and from include/boresight (and include, for boresight/version.h) once
#   installed;
# - the install of the library into the export set boresightTargets, and of the folder's
#   headers (*.h, once per folder: ba/stats holds two libraries) under
#   include/boresight/<folder>/.
include_guard(GLOBAL)
include(GNUInstallDirs)

set(BORESIGHT_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/boresight)

function(boresight_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES")
  if(arg_UNPARSED_ARGUMENTS OR NOT arg_SOURCES)
    message(FATAL_ERROR "usage: boresight_add_library(${name} SOURCES a.cc ...), "
                        "found extra arguments '${arg_UNPARSED_ARGUMENTS}'")
  endif()
  add_library(${name} ${arg_SOURCES})
  add_library(boresight::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:${BORESIGHT_INSTALL_INCLUDEDIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${name} EXPORT boresightTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  get_directory_property(headers_installed BORESIGHT_HEADERS_INSTALLED)
  if(NOT headers_installed)
    file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
    file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    install(FILES ${headers} DESTINATION ${BORESIGHT_INSTALL_INCLUDEDIR}/${folder})
    set_directory_properties(PROPERTIES BORESIGHT_HEADERS_INSTALLED TRUE)
  endif()
endfunction()
