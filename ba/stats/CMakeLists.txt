# ba_stats: leaf statistics (chi-square quantiles, CE90/LE90, error ellipses). Uses only
# ba_geometry (WGS 84 for the local east/north/up frame of accuracy.h), so any folder of
# ba/ may link it; the series and the bounds that need the solvers are in ba/experiment.
boresight_add_library(ba_stats SOURCES chi_square.cc accuracy.cc error_ellipse.cc)
target_link_libraries(ba_stats PUBLIC ba_geometry Eigen3::Eigen)
boresight_precompile_headers(ba_stats eigen)
