# The core library, one target per concept folder; dependencies point downward only:
# geometry <- model <- residuals <- estimation <- calib, georef <- experiment (sim uses
# geometry and model; stats is a leaf anyone may use).
add_subdirectory(geometry)
add_subdirectory(model)
foreach(dir stats sim estimation calib georef experiment)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
