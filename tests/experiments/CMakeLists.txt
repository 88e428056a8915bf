# End-to-end tests of the experiment, merge and plan commands (they run build/boresight).
boresight_add_test(NAME test_experiments SOURCES experiment_command_test.cc LIBS)
add_dependencies(test_experiments boresight)
