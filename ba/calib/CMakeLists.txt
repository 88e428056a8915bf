# ba_calib: boresight calibration solvers (Ceres full least squares on the estimation
# core; the paper's linear, iterated and fuzzy-observer reference solvers) and the
# observability check.
boresight_add_library(ba_calib SOURCES sightings.cc direction_equations.cc problem_terms.cc
            reference_solvers.cc fuzzy_observer.cc ceres_calibration.cc calibration_spec.cc spec_entries.cc
            interior_selection.cc interior_correlation.cc camera_record.cc sigma0_scaling.cc residuals_at.cc
            star_tracker_correlation.cc
            observability.cc clock_observability.cc calibrate.cc
            theta_model_observability.cc theta_model_choice.cc pass_estimates.cc)
target_link_libraries(ba_calib PUBLIC ba_estimation ba_model residuals ba_stats Ceres::ceres)
boresight_precompile_headers(ba_calib ceres)
