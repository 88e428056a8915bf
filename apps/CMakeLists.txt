# The `boresight` executable, built at build/boresight. Each apps/cmd_<name>.cc is one
# subcommand that registers itself (see command.h); the *_flags.cc files define the flags
# several commands share and parse them (and rows files) into ba/'s option structs.
file(GLOB BORESIGHT_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
add_executable(boresight main.cc common_flags.cc scenario_flags.cc calibration_flags.cc robust_flags.cc
  row_flags.cc ${BORESIGHT_COMMANDS})
target_link_libraries(boresight PRIVATE ba_model gflags glog::glog)
foreach(lib boresight_io residuals ba_sim ba_calib ba_georef ba_experiment ba_stats)
  if(TARGET ${lib})
    target_link_libraries(boresight PRIVATE ${lib})
  endif()
endforeach()
set_target_properties(boresight PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
