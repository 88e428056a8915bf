boresight_add_test(NAME test_io
  SOURCES csv_table_test.cc csv_writer_test.cc image_set_io_test.cc corpus_test.cc output_dir_test.cc
          output_dir_name_test.cc calibration_read_test.cc
          summary_test.cc validate_app_test.cc test_dirs.cc
          interrupt_cleanup_test.cc ellipse_plot_test.cc opencv_camera_test.cc
          id_lookup_test.cc
          interior_plot_test.cc telemetry_io_test.cc telemetry_summary_test.cc
          telemetry_exposure_test.cc crs_test.cc dem_io_test.cc gis_tools.cc
          iers_eop_io_test.cc fit_warnings_test.cc convention_diagnosis_test.cc
          theta_model_read_test.cc
          residual_tables_test.cc correlation_table_test.cc experiment_table_test.cc
          residual_vector_plot_test.cc calibration_plot_test.cc
          ../calib/calib_test_util.cc
  LIBS boresight_io ba_model ba_calib ba_sim)
# The app test runs the real executable.
add_dependencies(test_io boresight)
