// Scenario flags (see scenario_flags.h). Lists are comma-separated; triples are
// "a,b,c;a,b,c".
#include "apps/scenario_flags.h"

#include <gflags/gflags.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "ba/model/units.h"
#include "io/eop_io.h"

// Orbit and time.
DEFINE_string(epoch_utc, "2026-06-21T10:00:00Z",
              "t0, ISO 8601 UTC: the spacecraft is straight above the target at t0");
DEFINE_double(altitude_m, 670000.0,
              "geodetic height above the target at t0, m (circular orbit)");
DEFINE_double(inclination_deg, 97.9, "orbit inclination, deg in (0, 180)");
DEFINE_double(target_lat_deg, 50.0, "target latitude, deg (WGS 84 geodetic)");
DEFINE_double(target_lon_deg, 30.0, "target longitude, deg");
DEFINE_string(pass, "descending", "pass direction over the target: ascending|descending");
DEFINE_string(eop, "",
              "eop.csv to use for C_JI and to copy into the set; empty = EOP zero");
// Exposures.
DEFINE_string(
    pitches_deg, "2.5,-2.5",
    "pitch of each image toward the aim point, deg, comma-separated, in exposure "
    "order; positive = looking forward (along the ground track)");
DEFINE_int32(n_images, 0,
             "> 0: N pitches evenly from --pitch_from_deg to --pitch_to_deg (replaces "
             "--pitches_deg)");
DEFINE_double(pitch_from_deg, 25.0, "first pitch with --n_images, deg");
DEFINE_double(pitch_to_deg, -25.0, "last pitch with --n_images, deg");
DEFINE_double(
    spacing_s, 0.0,
    "0: solve each exposure time from its pitch; > 0: fixed spacing, s, centred "
    "on the time of the mean of the first and last pitch (pitches then follow)");
DEFINE_string(rolls_deg, "",
              "roll of each image, deg, comma-separated, one per pitch (positive = looking "
              "right of the track; the aim point moves across track by altitude * tan(roll)); "
              "empty = none");
DEFINE_string(aim, "markers",
              "aim point: markers (their midpoint)|target|object:K (K 1-based)");
DEFINE_double(aim_step_m, 0.0,
              "> 0: a strip: image k of n aimed at the aim point moved along track by "
              "(k - (n-1)/2) * this, m, its time solved from its pitch toward that point "
              "(pitch 0: a nadir strip); needs --sensor_cols/--sensor_rows; 0 = one aim "
              "point");
DEFINE_double(
    pointing_error_m, 1200.0,
    "uniform pointing error on the ground, +-m per east/north axis (0 = exact)");
DEFINE_string(attitude_frame, "inertial",
              "attitude written: inertial (C_IE, GCRS)|earth_fixed (C_JE, ITRS)");
// Camera.
DEFINE_double(resolution_m, 3.0,
              "ground resolution at nadir, m per pixel (sets the focal length)");
DEFINE_double(pixel_m, 7e-6,
              "pixel pitch, m (> 0); simulated focal = pixel * altitude / resolution");
DEFINE_int32(sensor_cols, 0,
             "sensor columns, px; 0 (with --sensor_rows=0) = sized to the scene");
DEFINE_int32(sensor_rows, 0,
             "sensor rows, px; 0 (with --sensor_cols=0) = sized to the scene");
DEFINE_double(sensor_margin_px, 16.0, "spare pixels on each side of an automatic sensor");
DEFINE_string(model_mount_deg, "0,0,0",
              "model mount C_EK* = Exp(v) for the rotation vector v, deg, 'v1,v2,v3'");
DEFINE_bool(boresight_error, true, "draw the true boresight angles theta ~ N(0, sigma)");
DEFINE_string(theta_true_arcsec, "",
              "true boresight angles t1,t2,t3 in arcsec instead of a random draw (empty: draw)");
DEFINE_string(theta_model_true, "constant",
              "the true boresight's change over time: constant, drift, orbital:K or "
              "drift+orbital:K (K 1 to 4), with --theta_terms_true_arcsec (images.csv "
              "poses only)");
DEFINE_string(theta_terms_true_arcsec, "",
              "the true terms after theta0 of --theta_model_true, t1,t2,t3 per term in "
              "its order (rate_per_day in arcsec/day, then cos1, sin1, ... in arcsec), "
              "terms separated by ';'");
DEFINE_double(sigma_boresight_arcmin, 10.0,
              "sigma of the true boresight angles, arcmin per axis");
DEFINE_bool(focal_error, true, "true focal = model * (1 + N(0, sigma_focal_rel))");
DEFINE_double(sigma_focal_rel, 0.0025,
              "relative sigma of the focal length (0.0025 = 0.25 %)");
DEFINE_string(distortion, "0,0,0,0,0",
              "model lens distortion 'k1,k2,k3,p1,p2' (Brown-Conrady, OpenCV convention, "
              "on normalised coordinates), written to camera.csv");
DEFINE_string(sigma_interior, "0,0,0,0,0,0,0",
              "prior sigmas 'cx_px,cy_px,k1,k2,k3,p1,p2' of the interior orientation, "
              "written to camera.csv; the true camera is the model plus N(0, sigma) each");
DEFINE_string(interior_error_true, "",
              "true minus model interior 'cx_px,cy_px,k1,k2,k3,p1,p2' instead of a draw "
              "(empty: draw)");
// Points.
DEFINE_int32(
    marker_grid, 0,
    "N > 0: an N x N grid of markers (a calibration field) centred on the target, "
    "replacing --n_markers (with --marker_grid_rows: N columns along track)");
DEFINE_double(marker_grid_side_m, 5000.0, "side of the square the marker grid fills, m");
DEFINE_int32(marker_grid_rows, 0,
             "> 0: the marker grid has this many rows across track (--marker_grid "
             "columns along), numbered column by column; 0 = --marker_grid rows");
DEFINE_double(
    marker_grid_cross_m, 0.0,
    "> 0: the marker grid fills --marker_grid_side_m along track by this across, "
    "m; 0 = --marker_grid_side_m (a square)");
DEFINE_double(marker_relief_m, 0.0,
              "marker-grid heights spread over --marker_h_m +- this/2 (a fixed pattern), m");
DEFINE_int32(n_markers, 2,
             "markers (control points) on the ground track, centred on the target");
DEFINE_double(marker_separation_m, 2800.0, "distance between neighbouring markers, m");
DEFINE_double(marker_h_m, 0.0, "marker height above the ellipsoid, m");
DEFINE_string(markers_llh, "",
              "explicit markers 'lat_deg,lon_deg,h_m;...' (replaces --n_markers)");
DEFINE_int32(object_grid, 0,
             "N: an N x N grid of objects O1..O(N*N), Fortran order (with "
             "--object_grid_rows: N columns along track, up to 10000); 0 = none");
DEFINE_double(object_grid_side_m, 2000.0, "side of the square the grid fills, m");
DEFINE_int32(object_grid_rows, 0,
             "> 0: the object grid has this many rows across track (--object_grid "
             "columns along, up to 10000), O(column * rows + row + 1); 0 = --object_grid "
             "rows (a square)");
DEFINE_double(object_grid_cross_m, 0.0,
              "> 0: the object grid fills --object_grid_side_m along track by this "
              "across, m; 0 = --object_grid_side_m (a square)");
DEFINE_double(object_h_m, 0.0, "true object height above the ellipsoid, m");
DEFINE_double(object_offset_along_m, 0.0,
              "grid centre ahead of the target along track, m");
DEFINE_double(object_offset_cross_m, 0.0, "grid centre right of the ground track, m");
DEFINE_double(object_sigma_u_m, 0.0,
              "> 0: write it as the objects' height prior sigma_u_m, m");
DEFINE_string(
    check_points, "",
    "check points 'along_m,cross_m,h_m;...' from the target in the track frame");
// Error sources.
DEFINE_string(star_tracker, "cmos",
              "star-tracker class: cmos (0.4\",0.4\",4\")|bokz (2\",2\",30\")");
DEFINE_string(sigma_st_arcsec, "",
              "'s1,s2,s3' star-tracker sigmas, arcsec, each 1e-6 to 3600 (overrides "
              "--star_tracker)");
DEFINE_bool(star_tracker_error, true,
            "apply the star-tracker error (sigmas are written either way)");
DEFINE_bool(gps_error, true, "apply the GPS error (sigma is written either way)");
DEFINE_double(sigma_gps_m, 2.0, "GPS sigma per axis, m (1e-6 to 1e4)");
DEFINE_bool(marker_error, true, "apply the marker (and check-point) catalogue error");
DEFINE_double(sigma_marker_m, 1.0,
              "marker catalogue sigma per east/north/up axis, m (> 0)");
DEFINE_bool(rounding, true,
            "round image coordinates to pixel centres (the resolution error)");
DEFINE_double(centroid_sigma_px, 0.0,
              "Gaussian centroid noise before rounding, px (0 = none)");
DEFINE_double(sigma_px_floor, 1e-3,
              "sigma_px written when there is no rounding and no noise, px (1e-6 to 100)");
DEFINE_double(outlier_fraction, 0.0, "share of observations made gross outliers, 0..0.5");
DEFINE_double(outlier_px, 20.0, "outlier displacement, px (random direction)");
DEFINE_uint64(error_pass, 0,
              "independent measurement errors (pointing, star tracker, GPS, catalogue, "
              "image) for the same --seed/--run and camera truth: e.g. a geo-referencing "
              "set after calibrating on pass 0");
// Telemetry streams.
DEFINE_bool(telemetry, false,
            "write attitude.csv + ephemeris.csv (the camera tracking the aim point "
            "continuously) instead of a pose per image; needs --pointing_error_m=0 and no "
            "--rolls_deg");
DEFINE_double(attitude_rate_hz, 4.0,
              "--telemetry: star-tracker samples per second, 1/60 to 1000 Hz");
DEFINE_double(ephemeris_rate_hz, 1.0,
              "--telemetry: GPS/orbit samples per second, 1/60 to 1000 Hz");
DEFINE_double(clock_offset_true_s, 0.0,
              "--telemetry: the camera clock's error, s (|.| < 10): true exposure epoch = "
              "t_utc + camera time_offset_s (0) + this");
DEFINE_double(sigma_time_offset_s, 0.0,
              "--telemetry: camera.csv sigma_time_offset_s, the prior sd of the clock "
              "correction dt, s (0 to 1; 0 = held)");
DEFINE_string(gm_sigma_arcsec, "0,0,0",
              "--telemetry: 's1,s2,s3' stationary sds of a first-order Gauss-Markov "
              "star-tracker error, arcsec (0 to 3600; any > 0 writes attitude_noise.csv)");
DEFINE_double(gm_tau_s, 100.0,
              "--telemetry: correlation time of the Gauss-Markov error, s (0, 1e6]");
DEFINE_double(wobble_rate_deg_s, 0.0,
              "--telemetry: a sinusoidal pitch manoeuvre about the tracking attitude whose "
              "rate departs from tracking by up to this, deg/s (0 to 1; 0 = pure tracking)");
DEFINE_double(wobble_period_s, 60.0, "--telemetry: period of that manoeuvre, s (1 to 86400)");

namespace boresight::app {
namespace {

bool ParseDouble(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(*value);
}

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, sep)) parts.push_back(part);
  return parts;
}

// "a,b,c" -> numbers; `count` < 0: any number >= 1.
bool ParseList(const std::string& flag, const std::string& text, int count,
               std::vector<double>* values, std::string* why) {
  values->clear();
  for (const std::string& part : Split(text, ',')) {
    double v;
    if (!ParseDouble(part, &v)) {
      *why = "--" + flag + ": expected a number, found '" + part + "'";
      return false;
    }
    values->push_back(v);
  }
  if ((count < 0 && values->empty()) ||
      (count >= 0 && static_cast<int>(values->size()) != count)) {
    *why = "--" + flag + ": expected " +
           (count < 0 ? std::string("at least one number")
                      : std::to_string(count) + " numbers") +
           ", found '" + text + "'";
    return false;
  }
  return true;
}

// "a,b,c;d,e,f" -> triples.
bool ParseTriples(const std::string& flag, const std::string& text,
                  std::vector<Eigen::Vector3d>* triples, std::string* why) {
  triples->clear();
  if (text.empty()) return true;
  for (const std::string& item : Split(text, ';')) {
    std::vector<double> v;
    if (!ParseList(flag, item, 3, &v, why)) return false;
    triples->emplace_back(v[0], v[1], v[2]);
  }
  return true;
}

bool OptionsFromFlags(ScenarioOptions* o, std::string* why) {
  o->epoch_utc = FLAGS_epoch_utc;
  o->altitude_m = FLAGS_altitude_m;
  o->inclination_rad = FLAGS_inclination_deg * kDegToRad;
  o->target =
      Geodetic{FLAGS_target_lat_deg * kDegToRad, FLAGS_target_lon_deg * kDegToRad, 0.0};
  if (FLAGS_pass != "ascending" && FLAGS_pass != "descending") {
    *why = "--pass: expected ascending|descending, found '" + FLAGS_pass + "'";
    return false;
  }
  o->ascending = FLAGS_pass == "ascending";

  std::vector<double> v;
  o->pitches_rad.clear();
  if (FLAGS_n_images > 0) {
    for (int k = 0; k < FLAGS_n_images; ++k) {
      const double f =
          FLAGS_n_images > 1 ? static_cast<double>(k) / (FLAGS_n_images - 1) : 0.0;
      o->pitches_rad.push_back(
          (FLAGS_pitch_from_deg + f * (FLAGS_pitch_to_deg - FLAGS_pitch_from_deg)) *
          kDegToRad);
    }
  } else {  // 0: the list (a negative count is refused by its range)
    if (!ParseList("pitches_deg", FLAGS_pitches_deg, -1, &v, why)) return false;
    for (double p : v) o->pitches_rad.push_back(p * kDegToRad);
  }
  o->spacing_s = FLAGS_spacing_s;
  o->rolls_rad.clear();
  if (!FLAGS_rolls_deg.empty()) {
    if (!ParseList("rolls_deg", FLAGS_rolls_deg, -1, &v, why)) return false;
    for (double r : v) o->rolls_rad.push_back(r * kDegToRad);
  }
  if (FLAGS_aim == "markers") {
    o->aim = AimMode::kMarkers;
  } else if (FLAGS_aim == "target") {
    o->aim = AimMode::kTarget;
  } else if (FLAGS_aim.rfind("object:", 0) == 0) {
    o->aim = AimMode::kObject;
    double k;
    if (!ParseDouble(FLAGS_aim.substr(7), &k) || k != std::floor(k)) {
      *why = "--aim: expected object:K with an integer K, found '" + FLAGS_aim + "'";
      return false;
    }
    o->aim_object = static_cast<int>(k);
  } else {
    *why = "--aim: expected markers|target|object:K, found '" + FLAGS_aim + "'";
    return false;
  }
  o->aim_step_m = FLAGS_aim_step_m;
  o->pointing_error_m = FLAGS_pointing_error_m;
  if (FLAGS_attitude_frame == "inertial") {
    o->attitude_frame = AttitudeFrame::kInertial;
  } else if (FLAGS_attitude_frame == "earth_fixed") {
    o->attitude_frame = AttitudeFrame::kEarthFixed;
  } else {
    *why = "--attitude_frame: expected inertial|earth_fixed, found '" +
           FLAGS_attitude_frame + "'";
    return false;
  }

  o->ground_resolution_m = FLAGS_resolution_m;
  o->pixel_m = FLAGS_pixel_m;
  o->sensor_cols = FLAGS_sensor_cols;
  o->sensor_rows = FLAGS_sensor_rows;
  o->sensor_margin_px = FLAGS_sensor_margin_px;
  if (!ParseList("model_mount_deg", FLAGS_model_mount_deg, 3, &v, why)) return false;
  o->model_mount_rad = Eigen::Vector3d(v[0], v[1], v[2]) * kDegToRad;
  o->boresight_error = FLAGS_boresight_error;
  o->sigma_boresight_rad = FLAGS_sigma_boresight_arcmin * kArcminToRad;
  if (!FLAGS_theta_true_arcsec.empty()) {
    std::vector<double> t;
    if (!ParseList("theta_true_arcsec", FLAGS_theta_true_arcsec, 3, &t, why)) return false;
    o->theta_true_rad = Eigen::Vector3d(t[0], t[1], t[2]) * kArcsecToRad;
  }
  std::string model_why;
  if (!ParseThetaModel(FLAGS_theta_model_true, &o->theta_model_true, &model_why)) {
    *why = "--theta_model_true: " + model_why;
    return false;
  }
  std::vector<Eigen::Vector3d> terms;
  if (!ParseTriples("theta_terms_true_arcsec", FLAGS_theta_terms_true_arcsec, &terms,
                    why))
    return false;
  if (static_cast<int>(terms.size()) != o->theta_model_true.TermCount()) {
    *why = "--theta_terms_true_arcsec: expected " +
           std::to_string(o->theta_model_true.TermCount()) +
           " terms (t1,t2,t3 each) for "
           "--theta_model_true=" +
           FLAGS_theta_model_true + ", found " + std::to_string(terms.size());
    return false;
  }
  o->theta_terms_true_rad.clear();
  for (const Eigen::Vector3d& t : terms)
    o->theta_terms_true_rad.push_back(t * kArcsecToRad);
  o->focal_error = FLAGS_focal_error;
  o->sigma_focal_rel = FLAGS_sigma_focal_rel;
  if (!ParseList("distortion", FLAGS_distortion, 5, &v, why)) return false;
  o->model_distortion = BrownConrady::FromArray(v.data());
  if (!ParseList("sigma_interior", FLAGS_sigma_interior, 7, &v, why)) return false;
  o->sigma_interior = Eigen::Map<const Eigen::Matrix<double, 7, 1>>(v.data());
  o->interior_error_true.reset();
  if (!FLAGS_interior_error_true.empty()) {
    if (!ParseList("interior_error_true", FLAGS_interior_error_true, 7, &v, why)) return false;
    o->interior_error_true = Eigen::Map<const Eigen::Matrix<double, 7, 1>>(v.data());
  }

  o->n_markers = FLAGS_n_markers;
  o->marker_grid_n = FLAGS_marker_grid;
  o->marker_grid_side_m = FLAGS_marker_grid_side_m;
  o->marker_relief_m = FLAGS_marker_relief_m;
  o->marker_grid_rows = FLAGS_marker_grid_rows;
  o->marker_grid_cross_m = FLAGS_marker_grid_cross_m;
  o->marker_separation_m = FLAGS_marker_separation_m;
  o->marker_h_m = FLAGS_marker_h_m;
  std::vector<Eigen::Vector3d> triples;
  if (!ParseTriples("markers_llh", FLAGS_markers_llh, &triples, why)) return false;
  o->marker_list.clear();
  for (const Eigen::Vector3d& t : triples)
    o->marker_list.push_back({t[0] * kDegToRad, t[1] * kDegToRad, t[2]});
  o->object_grid_n = FLAGS_object_grid;
  o->object_grid_side_m = FLAGS_object_grid_side_m;
  o->object_grid_rows = FLAGS_object_grid_rows;
  o->object_grid_cross_m = FLAGS_object_grid_cross_m;
  o->object_h_m = FLAGS_object_h_m;
  o->object_offset_along_m = FLAGS_object_offset_along_m;
  o->object_offset_cross_m = FLAGS_object_offset_cross_m;
  o->object_sigma_u_m = FLAGS_object_sigma_u_m;
  if (!ParseTriples("check_points", FLAGS_check_points, &triples, why)) return false;
  o->check_points.clear();
  for (const Eigen::Vector3d& t : triples) o->check_points.push_back({t[0], t[1], t[2]});

  if (!StarTrackerPreset(FLAGS_star_tracker, &o->sigma_st_rad)) {
    *why = "--star_tracker: expected cmos|bokz, found '" + FLAGS_star_tracker + "'";
    return false;
  }
  if (!FLAGS_sigma_st_arcsec.empty()) {
    if (!ParseList("sigma_st_arcsec", FLAGS_sigma_st_arcsec, 3, &v, why)) return false;
    o->sigma_st_rad = Eigen::Vector3d(v[0], v[1], v[2]) * kArcsecToRad;
  }
  o->star_tracker_error = FLAGS_star_tracker_error;
  o->gps_error = FLAGS_gps_error;
  o->sigma_gps_m = FLAGS_sigma_gps_m;
  o->marker_error = FLAGS_marker_error;
  o->sigma_marker_m = FLAGS_sigma_marker_m;
  o->rounding = FLAGS_rounding;
  o->centroid_sigma_px = FLAGS_centroid_sigma_px;
  o->sigma_px_floor = FLAGS_sigma_px_floor;
  o->outlier_fraction = FLAGS_outlier_fraction;
  o->outlier_px = FLAGS_outlier_px;
  o->error_pass = FLAGS_error_pass;

  o->telemetry = FLAGS_telemetry;
  o->attitude_rate_hz = FLAGS_attitude_rate_hz;
  o->ephemeris_rate_hz = FLAGS_ephemeris_rate_hz;
  o->clock_offset_true_s = FLAGS_clock_offset_true_s;
  o->sigma_time_offset_s = FLAGS_sigma_time_offset_s;
  if (!ParseList("gm_sigma_arcsec", FLAGS_gm_sigma_arcsec, 3, &v, why)) return false;
  o->gm_sigma_rad = Eigen::Vector3d(v[0], v[1], v[2]) * kArcsecToRad;
  o->gm_tau_s = FLAGS_gm_tau_s;
  o->wobble_rate_rad_s = FLAGS_wobble_rate_deg_s * kDegToRad;
  o->wobble_period_s = FLAGS_wobble_period_s;
  if (!o->IsValid(why)) {
    // IsValid names fields; the telemetry refusals name the flags that clash.
    if (why->rfind("telemetry/", 0) == 0)
      *why = "--telemetry with --" + why->substr(std::string("telemetry/").size());
    // The strip's and the grids' rules, said in flags (their ranges alone pass).
    static const char* const kFlagOf[][2] = {
        {"aim_step_m/sensor_cols:", "--aim_step_m with --sensor_cols=0:"},
        {"aim_step_m:", "--aim_step_m:"},
        {"object_grid/object_grid_rows:", "--object_grid with --object_grid_rows:"},
        {"object_grid:", "--object_grid:"},
    };
    for (const auto& [field, flag] : kFlagOf) {
      if (why->rfind(field, 0) == 0) {
        *why = flag + why->substr(std::string(field).size());
        break;
      }
    }
    return false;
  }
  return true;
}

}  // namespace

bool ScenarioFromFlags(ScenarioOptions* options, std::string* why, bool* bad_data) {
  *bad_data = false;
  if (!OptionsFromFlags(options, why)) return false;
  if (!FLAGS_eop.empty() && !io::ReadEopCsv(FLAGS_eop, &options->eop, why)) {
    *bad_data = true;
    return false;
  }
  return true;
}

}  // namespace boresight::app
