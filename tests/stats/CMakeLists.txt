boresight_add_test(NAME test_stats SOURCES chi_square_test.cc accuracy_test.cc error_ellipse_test.cc
  LIBS ba_stats)
