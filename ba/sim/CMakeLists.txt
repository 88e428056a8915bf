# ba_sim: the paper's simulation scenario (orbit, pointing, error sources) -> an image
# set with truth. No I/O, no flags: everything comes in through ScenarioOptions.
boresight_add_library(ba_sim SOURCES random.cc orbit.cc pointing.cc ground_points.cc scenario.cc
            simulator.cc paper_scenarios.cc calibration_field.cc campaign.cc)
target_link_libraries(ba_sim PUBLIC ba_model ba_geometry Eigen3::Eigen)
boresight_precompile_headers(ba_sim eigen)
