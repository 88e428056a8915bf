boresight_add_test(NAME test_apps SOURCES app_test_util.cc calibrate_app_test.cc camera_app_test.cc
                   determinism_test.cc flagfile_test.cc hostile_cli_test.cc
                   interrupt_schedule_test.cc stale_temporary_app_test.cc clock_app_test.cc
                   flag_ranges_test.cc finite_results_test.cc
                   out_path_app_test.cc log_filter_test.cc ../../apps/log_filter.cc
                   global_flags_test.cc theta_model_app_test.cc eop_app_test.cc
                   diagnose_app_test.cc fit_warnings_app_test.cc sigma0_scaling_app_test.cc
                   LIBS boresight_io boresight_app_checks ba_geometry glog::glog gflags)
add_dependencies(test_apps boresight)
