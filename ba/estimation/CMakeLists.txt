# ba_estimation: the one estimation core. A problem specification (what is variable,
# constant or with a prior), the one builder of a Ceres problem, the solver rule, the
# covariance entry point (dense, sparse, Schur), sigma0 with its chi-square test and the
# outlier-rejection loop.
boresight_add_library(ba_estimation SOURCES problem_spec.cc estimation_problem.cc solve.cc
            covariance.cc jacobian_crs.cc partitioned_reduced_system.cc schur_covariance.cc
            schur_normal_equations.cc tangent_residual.cc
            levenberg_marquardt.cc fit_statistics.cc outlier_rejection.cc)
target_link_libraries(ba_estimation PUBLIC ba_model residuals ba_stats Ceres::ceres)
boresight_precompile_headers(ba_estimation ceres)
