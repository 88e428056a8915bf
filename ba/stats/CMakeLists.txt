# ba_stats: distributions, Monte-Carlo statistics, Cramer-Rao bounds.
add_library(ba_stats chi_square.cc)
