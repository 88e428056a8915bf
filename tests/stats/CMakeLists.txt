boresight_add_test(NAME test_stats SOURCES chi_square_test.cc accuracy_test.cc error_ellipse_test.cc
  LIBS ba_stats)
boresight_add_test(NAME test_series SOURCES cramer_rao_test.cc bound_shares_test.cc series_test.cc
  cramer_rao_objects_test.cc cramer_rao_adjustment_test.cc ../georef/georef_test_util.cc
  LIBS ba_series)
