# ba_stats: distributions, Monte-Carlo statistics, Cramer-Rao bounds.
add_library(ba_stats chi_square.cc accuracy.cc)
target_link_libraries(ba_stats PUBLIC ba_geometry Eigen3::Eigen)
