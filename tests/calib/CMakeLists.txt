boresight_add_test(NAME test_calib
  SOURCES calib_test_util.cc noise_free_test.cc same_objective_test.cc
          statistics_test.cc observability_test.cc fuzzy_observer_test.cc
          gauge_sign_test.cc multi_camera_test.cc outlier_test.cc degenerate_test.cc
          interior_test.cc telemetry_clock_test.cc star_tracker_nees_test.cc
          clock_observability_test.cc theta_model_test.cc sigma0_scaling_test.cc
          residuals_at_test.cc
  LIBS ba_calib ba_sim ba_model ba_experiment)
