// Simulate: one run of a scenario -> an ImageSet with truth/. Observations are the
// projection of the true point through the true position, the true attitude
// (C_JE = C_JI(t) C_IE), the true C_EK = Exp(-theta) C_EK* and the true focal length
// with the camera model of ba/model/camera_model.h; the written measurements carry the
// error sources of ScenarioOptions. Star tracker: C_IE* = C_IE Exp(-delta), so the
// true C_JE = C_JE* Exp(delta), delta ~ N(0, sigma_st) about E axes.
#ifndef BORESIGHT_BA_SIM_SIMULATOR_H_
#define BORESIGHT_BA_SIM_SIMULATOR_H_

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "ba/model/camera_model.h"
#include "ba/model/image_set.h"
#include "ba/sim/ground_points.h"
#include "ba/sim/orbit.h"
#include "ba/sim/scenario.h"

namespace boresight {

// The truth in SI form, for Monte-Carlo series that compare estimates with it without
// re-reading files. Every value is the one the files' truth/ reproduces on reading
// (positions from the written degrees, rotations from the written quaternions).
struct SimTruth {
  Eigen::Vector3d theta_rad = Eigen::Vector3d::Zero();  // true boresight angles
  // A simulated theta model (ScenarioOptions::theta_model_true): theta_rad is theta0 at
  // the model's t0, these its further terms (rad, the rate rad per day).
  std::vector<Eigen::Vector3d> theta_terms_rad;
  double focal_m = 0.0;                                 // true focal length
  InteriorOrientation interior;                         // true principal point, lens
  Eigen::Matrix3d c_ek = Eigen::Matrix3d::Identity();   // true C_EK = Exp(-theta) C_EK*
  std::vector<Eigen::Vector3d> point_position_j;        // per ImageSet::points, ECEF m
  std::vector<Eigen::Vector3d> image_position_j;        // per image, true O in J, m
  std::vector<Eigen::Matrix3d> image_c_je;              // per image, true C_JE
  std::vector<Eigen::Matrix3d> image_c_ji;              // per image, C_JI(t)
  // Per image: the true theta and C_EK at the exposure (the camera's own unless a theta
  // model is simulated), its days since the model's t0 and its argument of latitude.
  std::vector<Eigen::Vector3d> image_theta_rad;
  std::vector<Eigen::Matrix3d> image_c_ek;
  std::vector<double> image_days;
  std::vector<double> image_u_rad;
  std::vector<Eigen::Vector3d> star_tracker_error_rad;  // delta per image (E axes)
  std::vector<Eigen::Vector3d> gps_error_m;             // measured - true, ITRS
  std::vector<Eigen::Vector2d> pointing_error_en_m;     // aim offset east, north
  std::vector<Eigen::Vector3d> catalogue_error_enu_m;   // per point (0 for objects)
  std::vector<int> outlier_observations;                // indices into observations
  // Telemetry mode (ScenarioOptions::telemetry): the true exposure epochs (t_utc + the
  // true total clock offset, time_offset_s), and per stream sample the error drawn:
  // attitude (white + Gauss-Markov, E axes; measured C = true C Exp(-error)) and
  // position (measured - true, ITRS). The per-image star_tracker_error_rad and
  // gps_error_m are then zero: the exposures' errors are the interpolated samples'.
  double time_offset_s = 0.0;
  std::vector<UtcTime> image_epoch;
  std::vector<Eigen::Vector3d> attitude_sample_error_rad;
  std::vector<Eigen::Vector3d> ephemeris_sample_error_m;
};

struct SimulationReport {
  SimTruth truth;
  CircularOrbit orbit;
  TrackFrame track;
  Eigen::Vector3d aim_point_j = Eigen::Vector3d::Zero();  // before pointing error
  // Per image: t - t0 actually used (rounded to 1 us), the pitch (rad) it gives toward
  // the aim point, and the t - t0 the pitch solve gives for the requested pitch (equal
  // to the first up to rounding unless a fixed spacing is set).
  std::vector<double> time_offset_s;
  std::vector<double> pitch_rad;
  std::vector<double> pitch_solved_offset_s;
  bool sensor_auto = false;  // the sensor size was computed from the geometry
  // Observation counts over all (image, point) pairs.
  int n_pairs = 0;
  int n_observed = 0;
  int n_behind = 0;      // point not in front of the camera
  int n_off_sensor = 0;  // projection (or its noisy measurement) outside the sensor
  int n_outliers = 0;
};

// One run: `seed` and `run` name the random streams (ba/sim/random.h); the same
// (options, seed, run) give the same ImageSet bit for bit. Returns false with *error
// when the options are invalid or the geometry cannot be built (pitch not reached,
// time outside the EOP table).
bool Simulate(const ScenarioOptions& options, uint64_t seed, int run, ImageSet* out,
              std::string* error, SimulationReport* report = nullptr);

}  // namespace boresight

#endif  // BORESIGHT_BA_SIM_SIMULATOR_H_
