# ba_stats: distributions, Monte-Carlo statistics, Cramer-Rao bounds.
boresight_add_library(ba_stats SOURCES chi_square.cc accuracy.cc error_ellipse.cc)
target_link_libraries(ba_stats PUBLIC ba_geometry Eigen3::Eigen)
# ba_series: Monte-Carlo series of simulate -> calibrate (-> georef) for the paper's
# tables, the Cramer-Rao bounds of the calibration problem and of geo-referenced objects,
# and the series' consistency checks. A library of its own because it needs ba_sim,
# ba_calib and ba_georef, which use ba_stats.
boresight_add_library(ba_series SOURCES series.cc cramer_rao.cc cramer_rao_objects.cc
            cramer_rao_adjustment.cc)
target_link_libraries(ba_series PUBLIC ba_sim ba_calib ba_georef ba_stats Threads::Threads)
