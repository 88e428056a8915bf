# ba_experiment: the Monte-Carlo series of simulate -> calibrate (-> georef) for the
# paper's tables and the rules of their rows (error budget, the calibration before a
# geo-referencing row), the Cramer-Rao bounds of the calibration problem and of
# geo-referenced objects (the estimators' own specs at the truth), the series'
# consistency checks, and the planner (bounds of a planned campaign, no Monte Carlo).
# On top of ba/: it needs ba_sim, ba_calib and ba_georef; nothing in ba/ depends on it.
boresight_add_library(ba_experiment SOURCES series.cc error_source.cc calibration_before.cc
  experiment_rows.cc cramer_rao.cc cramer_rao_objects.cc cramer_rao_adjustment.cc planner.cc
  theta_model_series.cc)
target_link_libraries(ba_experiment PUBLIC ba_sim ba_calib ba_georef ba_stats Threads::Threads)
boresight_precompile_headers(ba_experiment ceres)
