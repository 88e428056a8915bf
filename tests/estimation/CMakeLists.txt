boresight_add_test(NAME test_estimation
  SOURCES ../calib/calib_test_util.cc covariance_test.cc schur_covariance_test.cc
          covariance_ceres_test.cc estimation_problem_test.cc
          outlier_rejection_test.cc schur_normal_equations_test.cc jacobian_crs_test.cc
          partitioned_reduced_system_test.cc tangent_residual_test.cc
  LIBS ba_estimation ba_calib ba_georef ba_sim ba_model)
