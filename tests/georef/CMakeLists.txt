boresight_add_test(NAME test_georef
  SOURCES georef_test_util.cc georef_test.cc adjust_test.cc adjust_batched_test.cc consistency_test.cc app_test.cc
          adjust_robust_test.cc gis_app_test.cc readme_dem_test.cc terrain_frame_test.cc rpc_fit_test.cc geodata_app_test.cc theta_model_georef_test.cc ../apps/app_test_util.cc ../io/gis_tools.cc
          ../io/test_dirs.cc
  LIBS ba_georef ba_sim ba_model boresight_io)
add_dependencies(test_georef boresight)
