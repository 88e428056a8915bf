# The install test: `cmake --install` of this build into a temporary prefix, then an
# outside project (consumer/) that does find_package(boresight REQUIRED), links
# boresight::ba_calib and boresight::boresight_io and calibrates data/examples/table1
# (run.sh). The consumer is compiled with this build's compiler, build type and global
# flags (warnings, -Werror, sanitizers and their Eigen setting: a sanitized static library
# links only into a sanitized program).
if(BORESIGHT_FUZZ)
  # The fuzz build instruments boresight_io for libFuzzer, which a plain program cannot link.
  message(STATUS "tests/install: not registered in a BORESIGHT_FUZZ build")
  return()
endif()

get_directory_property(options DIRECTORY ${PROJECT_SOURCE_DIR} COMPILE_OPTIONS)
get_directory_property(definitions DIRECTORY ${PROJECT_SOURCE_DIR} COMPILE_DEFINITIONS)
get_directory_property(link_options DIRECTORY ${PROJECT_SOURCE_DIR} LINK_OPTIONS)
list(TRANSFORM definitions PREPEND -D)
list(JOIN options " " cxx_flags)
list(JOIN definitions " " definition_flags)
list(JOIN link_options " " linker_flags)
set(consumer_args
  -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
  "-DCMAKE_CXX_FLAGS=${cxx_flags} ${definition_flags}"
  "-DCMAKE_EXE_LINKER_FLAGS=${linker_flags}")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND consumer_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()

add_test(NAME install_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION} ${consumer_args})
set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 600)
