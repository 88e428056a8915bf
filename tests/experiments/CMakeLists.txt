# Unit tests of ba/experiment: the Cramer-Rao bounds of the angles and of the objects
# against independent computations, the error budget's shares, the series' statistics,
# the rules of an experiment's rows and of the planner.
boresight_add_test(NAME test_series SOURCES cramer_rao_test.cc bound_shares_test.cc series_test.cc
  cramer_rao_objects_test.cc cramer_rao_adjustment_test.cc ../georef/georef_test_util.cc
  experiment_rows_test.cc planner_test.cc theta_model_series_test.cc LIBS ba_experiment)
# End-to-end tests of the experiment, merge and plan commands (they run build/boresight).
boresight_add_test(NAME test_experiments SOURCES command_test_util.cc experiment_command_test.cc
  LIBS)
add_dependencies(test_experiments boresight)
# The geo-referencing tables (3-4): threads, shards and merge, the paper's object tables,
# the bound of the objects (plan) and the objects' error ellipses.
boresight_add_test(NAME test_georef_experiments SOURCES command_test_util.cc
  georef_experiment_test.cc plan_georef_test.cc LIBS)
add_dependencies(test_georef_experiments boresight)
