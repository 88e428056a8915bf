# boresight_io: strict CSV image sets (DATASET.md), eop.csv, atomic output directories
# and checked text files. Uses ba_model's types; nothing in ba/ depends on it.
boresight_add_library(boresight_io SOURCES
  csv_table.cc number_format.cc csv_writer.cc field_readers.cc eop_io.cc iers_eop_io.cc truth_io.cc
  fit_warnings.cc fit_summary.cc residual_tables.cc correlation_table.cc
  image_set_reader.cc image_set_writer.cc telemetry_io.cc output_dir.cc text_file.cc)
target_link_libraries(boresight_io PUBLIC ba_model PRIVATE PkgConfig::ERFA)
# Outputs of calibrate: calibration.csv, residuals.csv, points.csv, report.md, and the
# interior-orientation plots (distortion field, residuals before/after; gnuplot files).
target_sources(boresight_io PRIVATE calibration_io.cc calibration_report.cc interior_report.cc residual_vector_plot.cc
  calibration_plot.cc
  interior_plot.cc theta_model_io.cc theta_model_read.cc applied_theta_model_report.cc theta_model_report.cc theta_model_plot.cc)
target_link_libraries(boresight_io PUBLIC ba_calib ba_stats)
# Outputs of experiment, merge and plan (tables, CSV, JSON, gnuplot files) from
# ba_experiment's records, summaries and bounds.
target_sources(boresight_io PRIVATE experiment_io.cc theta_model_series_io.cc plan_io.cc ellipse_plot.cc gnuplot_runner.cc
  plot_util.cc)
target_link_libraries(boresight_io PUBLIC ba_experiment)
target_sources(boresight_io PRIVATE interrupt_cleanup.cc)
target_link_libraries(boresight_io PRIVATE Threads::Threads)
# Outputs of georef and adjust: objects.csv, the terrain grid reader, report.md.
target_sources(boresight_io PRIVATE georef_io.cc terrain_io.cc georef_report.cc adjust_report.cc)
# crs.txt through PROJ (converted to WGS 84 on read, outputs back) and DEM rasters
# through GDAL, both into the in-memory types of ba/ (which never sees either library).
target_sources(boresight_io PRIVATE crs_transform.cc crs_io.cc crs_summary.cc dem_io.cc)
# The outputs for the next tools: RPC00B sidecars (rpc/) and objects.gpkg through OGR.
target_sources(boresight_io PRIVATE rpc_io.cc objects_gpkg.cc geodata_export.cc)
target_link_libraries(boresight_io PRIVATE PROJ::proj GDAL::GDAL)
target_link_libraries(boresight_io PUBLIC ba_georef)
target_sources(boresight_io PRIVATE point_fields.cc)
# What validate reports of the telemetry streams (sampling, spans, rates).
target_sources(boresight_io PRIVATE telemetry_summary.cc)
# OpenCV FileStorage camera files (boresight camera): YAML and JSON parsers, private.
target_sources(boresight_io PRIVATE opencv_camera.cc)
target_link_libraries(boresight_io PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
boresight_precompile_headers(boresight_io ceres)
