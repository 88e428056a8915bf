// The simulated campaign: every assumption of the paper's scenario (MODEL.md sections 4
// and 5) as a field whose default is the paper's value or, where the paper is silent,
// our stated choice. SI units inside (rad, m, s, px); each field names its unit.
// Pitch convention: see ba/sim/pointing.h (positive = looking forward).
#ifndef BORESIGHT_BA_SIM_SCENARIO_H_
#define BORESIGHT_BA_SIM_SCENARIO_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "ba/geometry/earth_orientation.h"
#include "ba/geometry/lens_distortion.h"
#include "ba/geometry/wgs84.h"
#include "ba/model/image_set.h"
#include "ba/model/theta_model.h"
#include "ba/model/units.h"

namespace boresight {

// Where each exposure is aimed (before the pointing error).
enum class AimMode {
  kMarkers,  // the midpoint (centroid) of the markers: calibration shots
  kObject,   // one object of the grid (ScenarioOptions::aim_object): geo-referencing
  kTarget,   // the target point itself (the sub-satellite point at the epoch)
};

// Star-tracker sigmas about E axes 1, 2, 3 (rad) of a named class: "cmos" (0.4", 0.4",
// 4") or "bokz" (BOKZ-M: 2", 2", 30"). False for any other name.
bool StarTrackerPreset(const std::string& name, Eigen::Vector3d* sigma_rad);

// A point given by its offset from the target in the ground-track frame: along track
// (forward), across track (to the right of the flight direction), height above the
// ellipsoid. Metres.
struct TrackOffset {
  double along_m = 0.0;
  double cross_m = 0.0;
  double h_m = 0.0;
};

struct ScenarioOptions {
  // --- Orbit and time -----------------------------------------------------------------
  // Epoch t0 (ISO 8601 UTC): the spacecraft is straight above the target at t0.
  std::string epoch_utc = "2026-06-21T10:00:00Z";
  double altitude_m = 670e3;                  // geodetic height above the target at t0
  double inclination_rad = 97.9 * kDegToRad;  // sun-synchronous for 670 km
  Geodetic target{50.0 * kDegToRad, 30.0 * kDegToRad, 0.0};  // target area (h ignored)
  bool ascending = false;  // pass direction over the target; false = descending (south)
  EopTable eop;            // empty: UT1-UTC and polar motion zero (copied into the set)

  // --- Exposures ----------------------------------------------------------------------
  // Requested pitch of each image toward the aim point (rad), in exposure order.
  std::vector<double> pitches_rad = {2.5 * kDegToRad, -2.5 * kDegToRad};
  // 0: each exposure time is solved from its pitch. > 0: times are spaced by this many
  // seconds, centred on the time of the mean of the first and last pitch; the pitches
  // are then what that spacing gives (reported), not the requested ones.
  double spacing_s = 0.0;
  // Roll of each exposure (rad, positive = looking right of the track; empty = none, else
  // one per pitch): the aim point moves across track by altitude_m * tan(roll), so a
  // small field falls at other places of the frame (a calibration field's roll
  // diversity).
  std::vector<double> rolls_rad;
  AimMode aim = AimMode::kMarkers;
  int aim_object = 7;  // 1-based object number for AimMode::kObject
  // A strip (> 0, m): exposure k of n is aimed at the aim point above moved along track
  // by (k - (n - 1) / 2) * aim_step_m (set back on the ground at the aim point's
  // height), its time solved from its pitch toward that point: with pitch 0 a nadir
  // strip whose footprint (sensor_cols * ground_resolution_m along track) sees each
  // ground point in about footprint / aim_step_m images. 0 = every exposure aimed at
  // the one aim point. Needs a given sensor (sensor_cols/sensor_rows; the automatic one
  // would hold the whole strip in every image) and no telemetry.
  double aim_step_m = 0.0;
  // Uniform pointing error on the ground, +-pointing_error_m per east/north axis of the
  // aim point (m; 0 = exact aiming). It stands for all aiming errors of the platform.
  double pointing_error_m = 1200.0;
  AttitudeFrame attitude_frame = AttitudeFrame::kInertial;  // C_IE (GCRS) or C_JE

  // --- Camera -------------------------------------------------------------------------
  double ground_resolution_m = 3.0;  // one pixel on the ground at nadir from altitude_m
  double pixel_m = 7e-6;             // pixel pitch; focal = pixel * altitude / resolution
  // Sensor size (px); 0 = computed so every point is on the sensor at every exposure,
  // with the pointing error, 5 sigma of focal error and sensor_margin_px to spare.
  int sensor_cols = 0;
  int sensor_rows = 0;
  double sensor_margin_px = 16.0;
  Eigen::Vector3d model_mount_rad = Eigen::Vector3d::Zero();  // C_EK* = Exp(this)
  bool boresight_error = true;                       // draw theta_true (else zero)
  double sigma_boresight_rad = 10.0 * kArcminToRad;  // per axis, initial theta_E
  // When set, the true boresight angles (rad) instead of a draw (the draw is still made,
  // so the other streams do not change).
  std::optional<Eigen::Vector3d> theta_true_rad;
  bool focal_error = true;          // true focal = model (1 + N(0, sigma))
  double sigma_focal_rel = 0.0025;  // relative; camera.csv writes 0 when off
  // Interior orientation (FLIGHT-DATA.md). camera.csv gets the model: the principal
  // point at the sensor centre, `model_distortion`, and `sigma_interior` as the prior
  // sigmas [sigma_cx_px, sigma_cy_px, sigma_k1, sigma_k2, sigma_k3, sigma_p1,
  // sigma_p2]; the true camera is the model plus a draw N(0, sigma_interior^2) per
  // parameter (as the focal length), or plus interior_error_true when set (the draws
  // are still made). All zero: a pinhole camera, the set as before these options.
  BrownConrady model_distortion;
  Eigen::Matrix<double, 7, 1> sigma_interior = Eigen::Matrix<double, 7, 1>::Zero();
  std::optional<Eigen::Matrix<double, 7, 1>> interior_error_true;

  // --- Points -------------------------------------------------------------------------
  // Markers (role control), ids M1..: n_markers on the ground track, centred on the
  // target, marker_separation_m apart, at marker_h_m; or marker_list when non-empty.
  int n_markers = 2;
  double marker_separation_m = 2800.0;
  double marker_h_m = 0.0;
  std::vector<Geodetic> marker_list;
  // A calibration field instead (marker_grid_n > 0, replacing n_markers): an n x n grid
  // of markers filling a square of side marker_grid_side_m centred on the target,
  // numbered as the object grid, their heights marker_h_m + relief * (q / 4 - 1/2) with
  // q = (column + 2 row) mod 5 (a fixed pattern of five levels).
  int marker_grid_n = 0;
  double marker_grid_side_m = 5000.0;
  double marker_relief_m = 0.0;
  // A rectangular marker grid: marker_grid_n columns along track by marker_grid_rows
  // rows across (0 = marker_grid_n rows), filling marker_grid_side_m along track by
  // marker_grid_cross_m across (m; 0 = marker_grid_side_m), numbered column by column
  // (M(column * rows + row + 1)): a field spread over a strip.
  int marker_grid_rows = 0;
  double marker_grid_cross_m = 0.0;
  // Objects (role object), ids O1..: an object_grid_n x object_grid_n grid whose corners
  // are the corners of a square of side object_grid_side_m centred object_offset_* from
  // the target. Grid columns step along track (forward), rows across track (to the
  // right), numbered column by column (Fortran order): O7 of 4x4 = column 2, row 3.
  int object_grid_n = 0;
  double object_grid_side_m = 2000.0;
  // A rectangular object grid: object_grid_n columns along track by object_grid_rows
  // rows across (0 = object_grid_n rows, the square), filling object_grid_side_m along
  // track by object_grid_cross_m across (m; 0 = object_grid_side_m), numbered column by
  // column: O(column * rows + row + 1). A square grid has at most 100 columns, a
  // rectangular one 10000 columns, 1000 rows and 1000000 objects.
  int object_grid_rows = 0;
  double object_grid_cross_m = 0.0;
  double object_h_m = 0.0;  // true height above the ellipsoid
  double object_offset_along_m = 0.0;
  double object_offset_cross_m = 0.0;
  double object_sigma_u_m = 0.0;  // > 0: write it as a height prior
  // Check points (role check), ids C1..: known coordinates with catalogue errors like
  // the markers, not used by the adjustment.
  std::vector<TrackOffset> check_points;

  // --- Error sources (each: a switch and its sigma; sigmas are written even when the
  // --- source is off, so the adjustment weights do not change between error budgets)
  bool star_tracker_error = true;
  Eigen::Vector3d sigma_st_rad{0.4 * kArcsecToRad, 0.4 * kArcsecToRad,
                               4.0 * kArcsecToRad};  // about E axes 1, 2, 3
  bool gps_error = true;
  double sigma_gps_m = 2.0;  // per ITRS axis, > 0
  bool marker_error = true;
  double sigma_marker_m = 1.0;     // per ENU axis, markers and check points, > 0
  bool rounding = true;            // round image coordinates to pixel centres
  double centroid_sigma_px = 0.0;  // Gaussian centroid noise before rounding
  // sigma_px written: sqrt(rounding/12 + centroid^2), or this floor when both are off
  // (the format requires sigma_px > 0).
  double sigma_px_floor = 1e-3;
  double outlier_fraction = 0.0;  // share of observations made gross outliers
  // Measurement errors (pointing, star tracker, GPS, catalogue, image noise) of pass k
  // are independent of pass 0's for the same (seed, run), while the camera truth (theta,
  // focal) is the same: a geo-referencing set imaged after calibrating on pass 0.
  uint64_t error_pass = 0;
  double outlier_px = 20.0;       // their displacement (random direction), px

  // --- Telemetry streams (FLIGHT-DATA.md "Telemetry streams") ---------------------------
  // Write attitude.csv and ephemeris.csv (images.csv then has only the exposure times)
  // instead of one pose per image. The true attitude is then a smooth function of time:
  // the camera tracks the aim point continuously, so per-image pointing errors and rolls
  // are refused (they would make it jump between exposures).
  bool telemetry = false;
  double attitude_rate_hz = 4.0;   // star-tracker samples per second, > 0
  double ephemeris_rate_hz = 1.0;  // GPS/orbit samples per second, > 0
  // The camera clock's error (s): the true exposure epoch is t_utc + camera.csv
  // time_offset_s (0 here) + this, so images.csv's t_utc are the true epochs minus it.
  double clock_offset_true_s = 0.0;
  // Written to camera.csv as sigma_time_offset_s: the prior sd of the clock correction
  // dt (s); 0 = the clock is held at its model value.
  double sigma_time_offset_s = 0.0;
  // First-order Gauss-Markov star-tracker error per E axis (rad, stationary sd; 0 =
  // none) with correlation time gm_tau_s (s), added to the white noise sigma_st_rad of
  // each sample; attitude_noise.csv is written when any sd is > 0. Applied only with
  // star_tracker_error, and written either way, like the white sigmas.
  Eigen::Vector3d gm_sigma_rad = Eigen::Vector3d::Zero();
  double gm_tau_s = 100.0;
  // A pitch manoeuvre about the tracking attitude (telemetry only): the camera turns
  // about its cross-track axis K2 by a(t) = A sin(2 pi t / wobble_period_s), t from the
  // epoch, A = wobble_rate_rad_s wobble_period_s / (2 pi), so its pitch rate departs
  // from the tracking rate by up to wobble_rate_rad_s (0 = pure tracking). A clock error
  // dt then turns the line of sight by (that departure) dt, different in every image:
  // what a tracking camera hides (its aim at t and t + dt is the same point).
  double wobble_rate_rad_s = 0.0;
  double wobble_period_s = 60.0;
  // The manoeuvre's pitch (rad) at `t_s` seconds from the epoch.
  double WobbleRad(double t_s) const;
  // --- A boresight that changes over time (FLIGHT-DATA.md; images.csv poses only) -----
  // The true theta of each exposure: the angles above (theta0, at theta_epoch_utc) plus
  // the model's terms theta_terms_true_rad (ThetaModel::TermNames order; rad, the rate
  // rad per day) at the exposure's days since theta_epoch_utc and its true argument of
  // latitude. Constant: one theta for every exposure, the set as before.
  ThetaModel theta_model_true;
  std::vector<Eigen::Vector3d> theta_terms_true_rad;
  std::string theta_epoch_utc;  // ISO 8601 UTC; empty: epoch_utc

  // True if the options describe a scenario the simulator can build; otherwise false
  // with *why naming the field, what was expected and what was found.
  bool IsValid(std::string* why) const;
  // The telemetry fields' part of IsValid.
  bool IsValidTelemetry(std::string* why) const;
  // The theta model's part of IsValid.
  bool IsValidThetaModel(std::string* why) const;

  // Rows of the object and marker grids (the given rows, else the square's), and the
  // grids' across-track sides (m).
  int ObjectGridRows() const {
    return object_grid_rows > 0 ? object_grid_rows : object_grid_n;
  }
  int MarkerGridRows() const {
    return marker_grid_rows > 0 ? marker_grid_rows : marker_grid_n;
  }
  double ObjectGridCrossM() const {
    return object_grid_cross_m > 0.0 ? object_grid_cross_m : object_grid_side_m;
  }
  double MarkerGridCrossM() const {
    return marker_grid_cross_m > 0.0 ? marker_grid_cross_m : marker_grid_side_m;
  }

  // Model focal length (m) implied by the resolution.
  double ModelFocalM() const { return pixel_m * altitude_m / ground_resolution_m; }
};

// The assumptions in human terms, one line each, for logs and reports.
std::vector<std::string> DescribeScenario(const ScenarioOptions& options);

}  // namespace boresight

#endif  // BORESIGHT_BA_SIM_SCENARIO_H_
