// Validation and description of ScenarioOptions. Messages name the field and give
// values in the units a user types (deg, arcsec) since they end up on the command line.
#include "ba/sim/scenario.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "ba/geometry/utc_time.h"

namespace boresight {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

bool Fail(std::string* why, const std::string& field, const std::string& expected,
          double found) {
  if (why != nullptr) *why = field + ": expected " + expected + ", found " + Num(found);
  return false;
}

// The interior parameters as camera.csv names their sigmas (sigma_<name>).
const char* InteriorName(int j) {
  static const char* const kNames[7] = {"cx_px", "cy_px", "k1", "k2", "k3", "p1", "p2"};
  return kNames[j];
}

// ", roll a, b, ... deg" when the exposures have rolls.
std::string Rolls(const ScenarioOptions& o) {
  if (o.rolls_rad.empty()) return "";
  std::string s = ", roll";
  for (size_t k = 0; k < o.rolls_rad.size(); ++k)
    s += (k ? ", " : " ") + Num(o.rolls_rad[k] * kRadToDeg);
  return s + " deg (positive = right of the track)";
}

}  // namespace

bool StarTrackerPreset(const std::string& name, Eigen::Vector3d* sigma_rad) {
  if (name == "cmos") {
    *sigma_rad = Eigen::Vector3d(0.4, 0.4, 4.0) * kArcsecToRad;
  } else if (name == "bokz") {
    *sigma_rad = Eigen::Vector3d(2.0, 2.0, 30.0) * kArcsecToRad;
  } else {
    return false;
  }
  return true;
}

bool ScenarioOptions::IsValid(std::string* why) const {
  UtcTime t;
  std::string e;
  if (!ParseIsoUtc(epoch_utc, &t, &e)) {
    if (why != nullptr) *why = "epoch_utc: " + e;
    return false;
  }
  if (!(altitude_m >= 150e3 && altitude_m <= 5000e3))
    return Fail(why, "altitude_m", "150 km to 5000 km (low orbit)", altitude_m);
  if (!(inclination_rad > 0.0 && inclination_rad < kPi))
    return Fail(why, "inclination_deg", "in (0, 180)", inclination_rad * kRadToDeg);
  const double reach = std::asin(std::sin(inclination_rad)) - 0.5 * kDegToRad;
  if (!(std::abs(target.lat_rad) < reach))
    return Fail(why, "target_lat_deg",
                "|lat| < " + Num(reach * kRadToDeg) + " (what the inclination reaches)",
                target.lat_rad * kRadToDeg);
  if (!(std::abs(target.lon_rad) <= kPi))
    return Fail(why, "target_lon_deg", "in [-180, 180]", target.lon_rad * kRadToDeg);
  if (pitches_rad.empty()) return Fail(why, "pitches_deg", "at least one pitch", 0);
  for (double p : pitches_rad)
    if (!(std::abs(p) <= 55.0 * kDegToRad))
      return Fail(why, "pitches_deg", "|pitch| <= 55 deg (well above the horizon)",
                  p * kRadToDeg);
  if (!(spacing_s >= 0.0 && spacing_s <= 60.0))
    return Fail(why, "spacing_s", "0 (solve from pitch) or up to 60 s", spacing_s);
  if (spacing_s > 0.0 && pitches_rad.size() < 2)
    return Fail(why, "spacing_s", "at least two images when a spacing is given",
                static_cast<double>(pitches_rad.size()));
  if (!(aim_step_m >= 0.0 && aim_step_m <= 100e3))
    return Fail(why, "aim_step_m", "0 (one aim point) to 100 km", aim_step_m);
  // The strip's ends within +-1000 km of its centre: the pitch solve's +-300 s window
  // of flight (about +-2000 km of ground track) then reaches every one.
  const double strip_half_m =
      0.5 * (static_cast<double>(pitches_rad.size()) - 1.0) * aim_step_m;
  if (!(strip_half_m <= 1000e3))
    return Fail(why, "aim_step_m",
                "a strip within +-1000 km ((images - 1) * aim_step_m / 2, m)",
                strip_half_m);
  // The automatic sensor holds every point in every image: a strip would have each
  // image hold the whole strip, every point seen everywhere.
  if (aim_step_m > 0.0 && sensor_cols == 0)
    return Fail(why, "aim_step_m/sensor_cols",
                "a given sensor (sensor_cols and sensor_rows > 0) with a strip",
                sensor_cols);
  if (!(pointing_error_m >= 0.0 && pointing_error_m <= 20e3))
    return Fail(why, "pointing_error_m", "0 to 20000 m", pointing_error_m);
  if (!(ground_resolution_m > 0.0 && ground_resolution_m <= 1000.0))
    return Fail(why, "resolution_m", "in (0, 1000] m", ground_resolution_m);
  if (!(pixel_m > 0.0 && pixel_m <= 1e-3))
    return Fail(why, "pixel_m", "in (0, 1e-3] m", pixel_m);
  if (sensor_cols < 0 || sensor_rows < 0 || (sensor_cols == 0) != (sensor_rows == 0))
    return Fail(why, "sensor_cols/sensor_rows", "both 0 (automatic) or both > 0",
                sensor_cols == 0 ? sensor_rows : sensor_cols);
  if (!(sensor_margin_px >= 0.0))
    return Fail(why, "sensor_margin_px", ">= 0", sensor_margin_px);
  if (!(model_mount_rad.allFinite() && model_mount_rad.norm() < kPi))
    return Fail(why, "model_mount_deg", "a finite rotation vector under 180 deg",
                model_mount_rad.norm() * kRadToDeg);
  if (!(sigma_boresight_rad >= 0.0 && sigma_boresight_rad <= 5.0 * kDegToRad))
    return Fail(why, "sigma_boresight_arcmin", "0 to 300 arcmin",
                sigma_boresight_rad / kArcminToRad);
  if (!(sigma_focal_rel >= 0.0 && sigma_focal_rel <= 0.1))
    return Fail(why, "sigma_focal_rel", "0 to 0.1", sigma_focal_rel);
  // A principal point within 1000 px and coefficients within 1 of the model: beyond
  // that the model is not a model of the camera.
  const double interior_limit[7] = {1000.0, 1000.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  for (int j = 0; j < 7; ++j) {
    const std::string name = std::string("sigma_") + InteriorName(j);
    if (!(sigma_interior[j] >= 0.0 && sigma_interior[j] <= interior_limit[j]))
      return Fail(why, name, "0 to " + Num(interior_limit[j]), sigma_interior[j]);
    if (interior_error_true && !(std::abs((*interior_error_true)[j]) <= interior_limit[j]))
      return Fail(why, std::string("true interior error ") + InteriorName(j),
                  "within +-" + Num(interior_limit[j]), (*interior_error_true)[j]);
  }
  if (!rolls_rad.empty() && rolls_rad.size() != pitches_rad.size())
    return Fail(why, "rolls_deg", "one roll per pitch (" + std::to_string(pitches_rad.size()) +
                                      ")", static_cast<double>(rolls_rad.size()));
  for (double r : rolls_rad)
    if (!(std::abs(r) <= 45.0 * kDegToRad))
      return Fail(why, "rolls_deg", "each within +-45 deg", r * kRadToDeg);
  if (n_markers < 0 || n_markers > 1000)
    return Fail(why, "n_markers", "0 to 1000", n_markers);
  if (!(marker_separation_m > 0.0 && marker_separation_m <= 200e3))
    return Fail(why, "marker_separation_m", "in (0, 200 km]", marker_separation_m);
  if (!(std::abs(marker_h_m) <= 10e3))
    return Fail(why, "marker_h_m", "|h| <= 10 km", marker_h_m);
  if (object_grid_rows < 0 || object_grid_rows > 1000)
    return Fail(why, "object_grid_rows", "0 (a square grid) to 1000 rows",
                object_grid_rows);
  if (object_grid_rows == 0 && (object_grid_n < 0 || object_grid_n > 100))
    return Fail(why, "object_grid",
                "0 to 100 objects per side of a square grid (object_grid_rows 0)",
                object_grid_n);
  if (object_grid_rows > 0 && (object_grid_n < 0 || object_grid_n > 10000))
    return Fail(why, "object_grid", "0 to 10000 columns with object_grid_rows",
                object_grid_n);
  if (static_cast<double>(object_grid_n) * object_grid_rows > 1e6)
    return Fail(why, "object_grid/object_grid_rows", "at most 1000000 objects",
                static_cast<double>(object_grid_n) * object_grid_rows);
  if (!(object_grid_cross_m == 0.0 ||
        (object_grid_cross_m > 0.0 && object_grid_cross_m <= 200e3)))
    return Fail(why, "object_grid_cross_m", "0 (object_grid_side_m) or in (0, 200 km]",
                object_grid_cross_m);
  if (object_grid_n > 1 && !(object_grid_side_m > 0.0 && object_grid_side_m <= 200e3))
    return Fail(why, "object_grid_side_m", "in (0, 200 km]", object_grid_side_m);
  if (!(std::abs(object_h_m) <= 10e3))
    return Fail(why, "object_h_m", "|h| <= 10 km", object_h_m);
  if (!(object_sigma_u_m >= 0.0))
    return Fail(why, "object_sigma_u_m", ">= 0", object_sigma_u_m);
  if (marker_grid_n < 0 || marker_grid_n > 40)
    return Fail(why, "marker_grid", "0 to 40 (1600 markers)", marker_grid_n);
  if (!(marker_grid_side_m > 0.0 && marker_grid_side_m <= 200e3))
    return Fail(why, "marker_grid_side_m", "in (0, 200 km]", marker_grid_side_m);
  if (!(std::abs(marker_relief_m) <= 5e3))
    return Fail(why, "marker_relief_m", "within +-5000 m", marker_relief_m);
  if (marker_grid_rows < 0 || marker_grid_rows > 40)
    return Fail(why, "marker_grid_rows", "0 (a square grid) to 40 rows",
                marker_grid_rows);
  if (!(marker_grid_cross_m == 0.0 ||
        (marker_grid_cross_m > 0.0 && marker_grid_cross_m <= 200e3)))
    return Fail(why, "marker_grid_cross_m", "0 (marker_grid_side_m) or in (0, 200 km]",
                marker_grid_cross_m);
  const int n_markers_total = !marker_list.empty() ? static_cast<int>(marker_list.size())
                              : marker_grid_n > 0  ? marker_grid_n * MarkerGridRows()
                                                   : n_markers;
  const int n_objects = object_grid_n * (object_grid_n > 0 ? ObjectGridRows() : 0);
  if (n_markers_total + n_objects + static_cast<int>(check_points.size()) == 0)
    return Fail(why, "n_markers/object_grid/check_points", "at least one point", 0);
  if (aim == AimMode::kMarkers && n_markers_total == 0)
    return Fail(why, "aim", "markers to aim at (aim=markers needs n_markers > 0)", 0);
  if (aim == AimMode::kObject && n_objects == 0)
    return Fail(why, "aim", "an object grid (object_grid > 0) to aim at with object:K",
                0);
  if (aim == AimMode::kObject && (aim_object < 1 || aim_object > n_objects))
    return Fail(why, "aim", "object:K with K in 1.." + std::to_string(n_objects),
                aim_object);
  // The sigmas the set's files will carry: within the ranges the reader accepts
  // (docs/format.md), so that a simulated set always reads back.
  for (double s : {sigma_st_rad.x(), sigma_st_rad.y(), sigma_st_rad.z()})
    if (!(s >= 1e-6 * kArcsecToRad && s <= 1.0 * kDegToRad))
      return Fail(why, "sigma_st_arcsec", "each in [1e-6, 3600] arcsec", s * kRadToArcsec);
  if (!(sigma_gps_m >= 1e-6 && sigma_gps_m <= 1e4))
    return Fail(why, "sigma_gps_m", "in [1e-6, 10000] m", sigma_gps_m);
  if (!(sigma_marker_m > 0.0 && sigma_marker_m <= 1e4))
    return Fail(why, "sigma_marker_m", "in (0, 10000] m", sigma_marker_m);
  if (!(centroid_sigma_px >= 0.0 && centroid_sigma_px <= 100.0))
    return Fail(why, "centroid_sigma_px", "0 to 100 px", centroid_sigma_px);
  if (!(sigma_px_floor >= 1e-6 && sigma_px_floor <= 100.0))
    return Fail(why, "sigma_px_floor", "in [1e-6, 100] px", sigma_px_floor);
  if (!(outlier_fraction >= 0.0 && outlier_fraction <= 0.5))
    return Fail(why, "outlier_fraction", "0 to 0.5", outlier_fraction);
  if (!(outlier_px > 0.0)) return Fail(why, "outlier_px", "> 0", outlier_px);
  return IsValidTelemetry(why) && IsValidThetaModel(why);
}

bool ScenarioOptions::IsValidThetaModel(std::string* why) const {
  const int terms = theta_model_true.TermCount();
  if (static_cast<int>(theta_terms_true_rad.size()) != terms)
    return Fail(why, "theta_terms_true",
                std::to_string(terms) + " terms of " + ThetaModelName(theta_model_true),
                static_cast<double>(theta_terms_true_rad.size()));
  for (const Eigen::Vector3d& t : theta_terms_true_rad)
    if (!t.allFinite() || !(t.cwiseAbs().maxCoeff() <= 1.0 * kDegToRad))
      return Fail(why, "theta_terms_true", "each component within 3600 arcsec",
                  t.cwiseAbs().maxCoeff() * kRadToArcsec);
  // The streams' attitude is sampled between exposures; a theta that moves would have
  // to move there too (not modelled): the model is simulated for per-image poses only.
  if (terms > 0 && telemetry)
    return Fail(why, "theta_model_true", "constant with --telemetry", terms);
  if (!theta_epoch_utc.empty()) {
    UtcTime t;
    std::string e;
    if (!ParseIsoUtc(theta_epoch_utc, &t, &e)) {
      if (why != nullptr) *why = "theta_epoch_utc: " + e;
      return false;
    }
  }
  return true;
}

bool ScenarioOptions::IsValidTelemetry(std::string* why) const {
  // Rates from one sample per minute to 1 kHz: beyond either the streams are not those
  // of a star tracker or a GPS receiver (and the files would grow without purpose).
  if (!(attitude_rate_hz >= 1.0 / 60.0 && attitude_rate_hz <= 1000.0))
    return Fail(why, "attitude_rate_hz", "1/60 to 1000 Hz", attitude_rate_hz);
  if (!(ephemeris_rate_hz >= 1.0 / 60.0 && ephemeris_rate_hz <= 1000.0))
    return Fail(why, "ephemeris_rate_hz", "1/60 to 1000 Hz", ephemeris_rate_hz);
  // The reader's limits (io/image_set_reader.cc): |time_offset_s| < 10 s, sigma <= 1 s.
  if (!(std::abs(clock_offset_true_s) < 10.0))
    return Fail(why, "clock_offset_true_s", "|offset| < 10 s", clock_offset_true_s);
  if (!(sigma_time_offset_s >= 0.0 && sigma_time_offset_s <= 1.0))
    return Fail(why, "sigma_time_offset_s", "0 to 1 s", sigma_time_offset_s);
  for (double s : {gm_sigma_rad.x(), gm_sigma_rad.y(), gm_sigma_rad.z()})
    if (!(s >= 0.0 && s <= 1.0 * kDegToRad))
      return Fail(why, "gm_sigma_arcsec", "each 0 to 3600 arcsec", s * kRadToArcsec);
  if (!(gm_tau_s > 0.0 && gm_tau_s <= 1e6))
    return Fail(why, "gm_tau_s", "in (0, 1e6] s", gm_tau_s);
  // Up to 1 deg/s beyond the tracking rate (an agile platform's slew), over periods
  // from 1 s (above the 4 Hz streams' Nyquist limit at the default rate) to a day.
  if (!(wobble_rate_rad_s >= 0.0 && wobble_rate_rad_s <= 1.0 * kDegToRad))
    return Fail(why, "wobble_rate_deg_s", "0 to 1 deg/s", wobble_rate_rad_s * kRadToDeg);
  if (!(wobble_period_s >= 1.0 && wobble_period_s <= 86400.0))
    return Fail(why, "wobble_period_s", "1 to 86400 s", wobble_period_s);
  if (telemetry) {
    // A per-image pointing error or roll would make the tracked attitude jump between
    // exposures: no smooth stream could carry it, and ignoring it would be a lie.
    if (pointing_error_m != 0.0)
      return Fail(why, "telemetry/pointing_error_m",
                  "0 with --telemetry (a per-image aiming error cannot be smooth)",
                  pointing_error_m);
    if (!rolls_rad.empty())
      return Fail(why, "telemetry/rolls_deg",
                  "no rolls with --telemetry (a per-image roll cannot be smooth)",
                  static_cast<double>(rolls_rad.size()));
    if (aim_step_m != 0.0)
      return Fail(why, "telemetry/aim_step_m",
                  "0 with --telemetry (a strip's aim jumps between exposures)",
                  aim_step_m);
    return true;
  }
  // Without streams a pose is given per image: a clock offset would need the motion the
  // streams carry (ComputeExposures refuses it), and the noise file has no stream.
  if (clock_offset_true_s != 0.0)
    return Fail(why, "clock_offset_true_s", "0 without --telemetry", clock_offset_true_s);
  if (sigma_time_offset_s != 0.0)
    return Fail(why, "sigma_time_offset_s", "0 without --telemetry", sigma_time_offset_s);
  if (!gm_sigma_rad.isZero(0.0))
    return Fail(why, "gm_sigma_arcsec", "0 without --telemetry",
                gm_sigma_rad.maxCoeff() * kRadToArcsec);
  if (wobble_rate_rad_s != 0.0)
    return Fail(why, "wobble_rate_deg_s", "0 without --telemetry",
                wobble_rate_rad_s * kRadToDeg);
  return true;
}

double ScenarioOptions::WobbleRad(double t_s) const {
  if (wobble_rate_rad_s == 0.0) return 0.0;
  const double omega = 2.0 * M_PI / wobble_period_s;
  return wobble_rate_rad_s / omega * std::sin(omega * t_s);
}

std::vector<std::string> DescribeScenario(const ScenarioOptions& o) {
  std::vector<std::string> lines;
  auto add = [&lines](const std::string& s) { lines.push_back(s); };
  add("orbit: circular, " + Num(o.altitude_m / 1e3) + " km above the target at " +
      o.epoch_utc + ", inclination " + Num(o.inclination_rad * kRadToDeg) + " deg, " +
      (o.ascending ? "ascending" : "descending") + " pass over " +
      Num(o.target.lat_rad * kRadToDeg) + " N " + Num(o.target.lon_rad * kRadToDeg) +
      " E; EOP " + (o.eop.empty() ? "zero (no table)" : "from a table"));
  std::ostringstream p;
  for (size_t i = 0; i < o.pitches_rad.size(); ++i)
    p << (i ? ", " : "") << Num(o.pitches_rad[i] * kRadToDeg);
  add("exposures: " + std::to_string(o.pitches_rad.size()) + " at pitch " + p.str() +
      " deg (positive = forward)" + Rolls(o) +
      (o.spacing_s > 0.0 ? ", fixed spacing " + Num(o.spacing_s) + " s" : "") + "; aim " +
      (o.aim == AimMode::kMarkers  ? std::string("markers' midpoint")
       : o.aim == AimMode::kObject ? "object O" + std::to_string(o.aim_object)
                                   : std::string("target")) +
      (o.aim_step_m > 0.0
           ? ", a strip: moved " + Num(o.aim_step_m) + " m along track per image, centred"
           : std::string()) +
      ", pointing error uniform +-" + Num(o.pointing_error_m) + " m per axis");
  add("camera: " + Num(o.ground_resolution_m) + " m/px at nadir, pixel " +
      Num(o.pixel_m * 1e6) + " um, focal " + Num(o.ModelFocalM()) + " m, sensor " +
      (o.sensor_cols > 0
           ? std::to_string(o.sensor_cols) + "x" + std::to_string(o.sensor_rows)
           : std::string("sized to hold every point")) +
      "; theta_true " +
      (o.boresight_error ? "N(0, " + Num(o.sigma_boresight_rad / kArcminToRad) + "')"
                         : std::string("zero")) +
      " per axis; focal error " +
      (o.focal_error ? Num(o.sigma_focal_rel * 100) + " %" : std::string("off")));
  const BrownConrady& d = o.model_distortion;
  if (!o.sigma_interior.isZero(0.0) || o.interior_error_true ||
      !d.IsZero()) {
    std::string sigmas;
    for (int j = 0; j < 7; ++j)
      sigmas += std::string(j ? ", " : "") + InteriorName(j) + " " + Num(o.sigma_interior[j]);
    add("interior orientation: model distortion " + d.Describe() + "; true = model + " +
        (o.interior_error_true ? std::string("a set error") : "N(0, sigma)") +
        ", prior sigmas " + sigmas);
  }
  add("points: " +
      (!o.marker_list.empty() ? std::to_string(o.marker_list.size()) + " listed markers"
       : o.marker_grid_n > 0
           ? std::to_string(o.marker_grid_n) + "x" + std::to_string(o.MarkerGridRows()) +
                 " marker grid in " + Num(o.marker_grid_side_m) + " m" +
                 (o.MarkerGridCrossM() != o.marker_grid_side_m
                      ? " along x " + Num(o.MarkerGridCrossM()) + " m across"
                      : std::string()) +
                 ", relief " + Num(o.marker_relief_m) + " m"
       : o.n_markers == 0 ? std::string("no markers")
       : o.n_markers == 1
           ? std::string("1 marker at the target")
           : std::to_string(o.n_markers) + " markers " + Num(o.marker_separation_m) +
                 " m apart on the ground track") +
      (o.object_grid_n > 0
           ? ", " + std::to_string(o.object_grid_n) + "x" +
                 std::to_string(o.ObjectGridRows()) + " objects in " +
                 Num(o.object_grid_side_m) + " m" +
                 (o.ObjectGridCrossM() != o.object_grid_side_m
                      ? " along x " + Num(o.ObjectGridCrossM()) + " m across"
                      : std::string()) +
                 " at h " + Num(o.object_h_m) + " m"
           : std::string()) +
      (o.check_points.empty()
           ? std::string()
           : ", " + std::to_string(o.check_points.size()) + " check points"));
  add("errors: star tracker " +
      (o.star_tracker_error ? Num(o.sigma_st_rad.x() * kRadToArcsec) + "\", " +
                                  Num(o.sigma_st_rad.y() * kRadToArcsec) + "\", " +
                                  Num(o.sigma_st_rad.z() * kRadToArcsec) + "\""
                            : std::string("off")) +
      "; GPS " + (o.gps_error ? Num(o.sigma_gps_m) + " m" : std::string("off")) +
      "; markers " +
      (o.marker_error ? Num(o.sigma_marker_m) + " m" : std::string("off")) + "; image " +
      (o.rounding ? "rounded to pixels" : "not rounded") +
      (o.centroid_sigma_px > 0.0 ? " + centroid noise " + Num(o.centroid_sigma_px) + " px"
                                 : std::string()) +
      (o.outlier_fraction > 0.0 ? "; outliers " + Num(o.outlier_fraction * 100) +
                                      " % of " + Num(o.outlier_px) + " px"
                                : std::string()));
  if (o.telemetry)
    add("telemetry: attitude " + Num(o.attitude_rate_hz) + " Hz, ephemeris " +
        Num(o.ephemeris_rate_hz) + " Hz; camera tracking the aim point; clock error " +
        Num(o.clock_offset_true_s) + " s, prior sd " + Num(o.sigma_time_offset_s) +
        " s; Gauss-Markov " + Num(o.gm_sigma_rad.x() * kRadToArcsec) + "\", " +
        Num(o.gm_sigma_rad.y() * kRadToArcsec) + "\", " +
        Num(o.gm_sigma_rad.z() * kRadToArcsec) + "\", tau " + Num(o.gm_tau_s) + " s" +
        (o.wobble_rate_rad_s > 0.0
             ? "; pitch manoeuvre about the tracking attitude, rate up to " +
                   Num(o.wobble_rate_rad_s * kRadToDeg) + " deg/s, period " +
                   Num(o.wobble_period_s) + " s"
             : std::string()));
  return lines;
}

}  // namespace boresight
