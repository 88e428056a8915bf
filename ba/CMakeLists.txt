# The core library, one target per concept folder; dependencies point downward only.
add_subdirectory(geometry)
add_subdirectory(model)
foreach(dir stats sim estimation calib georef)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
