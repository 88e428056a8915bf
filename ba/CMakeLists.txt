# The core library, one target per concept folder; dependencies point downward only:
# geometry <- telemetry <- model <- residuals <- estimation <- calib, georef <- experiment
# (sim uses geometry and model; stats is a leaf anyone may use; telemetry is pure math on
# geometry, for model to use). Each folder declares its libraries with
# boresight_add_library (cmake/BoresightLibrary.cmake).
add_subdirectory(geometry)
add_subdirectory(telemetry)
add_subdirectory(model)
add_subdirectory(stats)
add_subdirectory(sim)
add_subdirectory(estimation)
add_subdirectory(calib)
add_subdirectory(georef)
add_subdirectory(experiment)
