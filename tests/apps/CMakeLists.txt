boresight_add_test(NAME test_apps SOURCES app_test_util.cc calibrate_app_test.cc camera_app_test.cc
                   determinism_test.cc flagfile_test.cc hostile_cli_test.cc
                   interrupt_schedule_test.cc stale_temporary_app_test.cc
                   out_path_app_test.cc log_filter_test.cc ../../apps/log_filter.cc
                   LIBS boresight_io glog::glog gflags)
add_dependencies(test_apps boresight)
