boresight_add_test(NAME test_estimation
  SOURCES ../calib/calib_test_util.cc covariance_test.cc schur_covariance_test.cc
  LIBS ba_estimation ba_calib ba_sim ba_model)
