boresight_add_test(NAME test_apps SOURCES app_test_util.cc calibrate_app_test.cc camera_app_test.cc
                   determinism_test.cc flagfile_test.cc hostile_cli_test.cc
                   interrupt_schedule_test.cc stale_temporary_app_test.cc clock_app_test.cc
                   flag_ranges_test.cc finite_results_test.cc
                   global_flags_test.cc
                   LIBS boresight_io boresight_app_checks)
add_dependencies(test_apps boresight)
