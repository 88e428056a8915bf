// The table of flag ranges (see flag_ranges.h). The scenario's ranges are those of
// ScenarioOptions::IsValid (ba/sim/scenario.cc), which still checks them for library
// callers; here they are said in the flag's unit and before any work. docs/flags.md is
// this table in prose; tests/apps/flag_ranges_test.cc keeps the two (and the binary's
// flags) in step.
#include "apps/flag_ranges.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "io/number_format.h"

namespace boresight::app {
namespace {

constexpr FlagKind kInt = FlagKind::kInteger;
constexpr FlagKind kNum = FlagKind::kNumber;
constexpr double kInf = kNoBound;
constexpr double kInt32Max = 2147483647.0;
// A sigma below a millionth of its unit is no measurement's: its weight 1/sigma^2
// overflows the whitened residuals (io/field_readers.h kMinSigma, the same floor).
constexpr double kSigmaFloor = 1e-6;
// Passes and iterations: the rows files' N_L limit (io/experiment_io.cc), far beyond the
// paper's 50000; the time (and, with --trace, the rows kept) grows with it.
constexpr double kMaxPasses = 1e6;
constexpr char kPassesWhy[] =
    "the rows files' N_L limit; time and trace rows grow with it";
constexpr char kIterationsWhy[] = "Ceres keeps a summary per iteration";

std::vector<FlagRange> MakeTable() {
  std::vector<FlagRange> t = {
      // Shared flags (apps/common_flags.cc).
      {"seed", kInt, 0, kInf},
      {"run", kInt, 0, kInt32Max},
      {"threads", kInt, 0, 1024, true, true, std::nullopt, "",
       "0 = all cores; each thread is a worker with its own stack"},
      // Calibration solvers (apps/calibration_flags.cc, robust_flags.cc).
      {"iterations", kInt, 1, kMaxPasses, true, true, std::nullopt, "", kPassesWhy},
      {"fuzzy_passes", kInt, 1, kMaxPasses, true, true, std::nullopt, "", kPassesWhy},
      {"fuzzy_s0_arcmin", kNum, kSigmaFloor, 600, true, true, std::nullopt, "",
       "a sigma: from 1e-6 arcmin to 10 deg, the small-angle model's reach"},
      {"fuzzy_r_rad", kNum, 1e-12, 0.1, true, true, 0.0, "derived from the set's sigmas",
       "a direction noise, rad: 1e-12 is 2e-7 arcsec"},
      {"fuzzy_lambda", kNum, 0, 2, false, false},
      {"fuzzy_eps", kNum, 0, kInf},
      {"max_iterations", kInt, 1, 1e5, true, true, std::nullopt, "", kIterationsWhy},
      {"max_condition", kNum, 1, kInf, false},
      {"max_sd_arcsec", kNum, 0, kInf, false},
      {"robust_scale_px", kNum, kSigmaFloor, 1e4, true, true, std::nullopt, "",
       "pixels, from the pixel sigma floor"},
      {"reject_sigma", kNum, 2, 1e6, true, true, 0.0, "off"},
      {"max_gap_s", kNum, 0, 86400, false, true, 0.0, "5 median intervals",
       "a day is beyond any usable gap"},
      // georef and adjust.
      {"height_sigma_m", kNum, kSigmaFloor, 1e4, true, true, std::nullopt, "",
       "a sigma, m: from the readers' floor to 10 km"},
      {"min_convergence_deg", kNum, 0, 90},
      {"passes", kInt, 1, kMaxPasses, true, true, std::nullopt, "",
       "20 x the paper's 50000; the time grows with it"},
      {"dem_sigma_m", kNum, kSigmaFloor, 1e4, true, true, std::nullopt, "",
       "a sigma, m: from the readers' floor to 10 km"},
      {"objects_height_sigma_m", kNum, kSigmaFloor, 1e4, true, true, std::nullopt, "",
       "a sigma, m: from the readers' floor to 10 km"},
      {"adjust_max_iterations", kInt, 1, 1e5, true, true, std::nullopt, "",
       kIterationsWhy},
      {"rpc_height_margin_m", kNum, 1, 1e4, true, true, std::nullopt, "",
       "m: the fit needs a height extent; 10 km beyond the points is beyond any terrain"},
      // experiment and plan.
      {"runs", kInt, 1, 1e5, true, true, std::nullopt, "",
       "every run's record is kept in memory for the summaries"},
      {"georef_fuzzy_passes", kInt, 1, kMaxPasses, true, true, 0.0, "Ceres only",
       "as --passes: 20 x the paper's 50000"},
      {"draws", kInt, 1, 1e5, true, true, std::nullopt, "",
       "each draw is one Fisher information; the time grows with it"},
      {"target_t3_arcsec", kNum, 0, kInf},
      {"plan_height_sigma_m", kNum, kSigmaFloor, 1e4, true, true, std::nullopt, "",
       "a sigma, m: from the readers' floor to 10 km"},
      {"target_sd_m", kNum, 0, kInf},
      // camera --from_opencv: the quaternion's norm is checked with all four; the
      // interior priors within the simulator's limits of a model of the camera.
      {"qw_ek", kNum, -kInf, kInf},
      {"qx_ek", kNum, -kInf, kInf},
      {"qy_ek", kNum, -kInf, kInf},
      {"qz_ek", kNum, -kInf, kInf},
      {"sigma_cx_px", kNum, kSigmaFloor, 1000, true, true, 0.0, "known"},
      {"sigma_cy_px", kNum, kSigmaFloor, 1000, true, true, 0.0, "known"},
      {"sigma_k1", kNum, 1e-12, 1, true, true, 0.0, "known"},
      {"sigma_k2", kNum, 1e-12, 1, true, true, 0.0, "known"},
      {"sigma_k3", kNum, 1e-12, 1, true, true, 0.0, "known"},
      {"sigma_p1", kNum, 1e-12, 1, true, true, 0.0, "known"},
      {"sigma_p2", kNum, 1e-12, 1, true, true, 0.0, "known"},
      // The scenario (apps/scenario_flags.cc), as ScenarioOptions::IsValid.
      {"altitude_m", kNum, 150e3, 5000e3, true, true, std::nullopt, "", "a low orbit"},
      {"inclination_deg", kNum, 0, 180, false, false},
      {"target_lat_deg", kNum, -90, 90},
      {"target_lon_deg", kNum, -180, 180},
      {"n_images", kInt, 1, 1000, true, true, 0.0, "use --pitches_deg",
       "every image observes every point"},
      {"pitch_from_deg", kNum, -55, 55, true, true, std::nullopt, "",
       "well above the horizon"},
      {"pitch_to_deg", kNum, -55, 55, true, true, std::nullopt, "",
       "well above the horizon"},
      {"spacing_s", kNum, 0, 60},
      {"aim_step_m", kNum, 0, 100e3, true, true, std::nullopt, "",
       "0 = one aim point; the strip's ends also within 1000 km of its centre"},
      {"pointing_error_m", kNum, 0, 20e3},
      {"resolution_m", kNum, 0, 1000, false},
      {"pixel_m", kNum, 0, 1e-3, false},
      {"sensor_cols", kInt, 0, 1e5, true, true, std::nullopt, "",
       "0 = sized to the scene; 1e5 px is a 10-gigapixel sensor"},
      {"sensor_rows", kInt, 0, 1e5, true, true, std::nullopt, "",
       "0 = sized to the scene; 1e5 px is a 10-gigapixel sensor"},
      {"sensor_margin_px", kNum, 0, 1e4},
      {"sigma_boresight_arcmin", kNum, 0, 300},
      {"sigma_focal_rel", kNum, 0, 0.1},
      {"marker_grid", kInt, 0, 40, true, true, std::nullopt, "", "1600 markers"},
      {"marker_grid_side_m", kNum, 0, 200e3, false},
      {"marker_grid_rows", kInt, 1, 40, true, true, 0.0, "--marker_grid rows",
       "1600 markers"},
      {"marker_grid_cross_m", kNum, 0, 200e3, false, true, 0.0, "--marker_grid_side_m"},
      {"marker_relief_m", kNum, -5e3, 5e3},
      {"n_markers", kInt, 0, 1000},
      {"marker_separation_m", kNum, 0, 200e3, false},
      {"marker_h_m", kNum, -10e3, 10e3},
      {"object_grid", kInt, 0, 10000, true, true, std::nullopt, "",
       "columns; a square grid at most 100 (10000 objects), with --object_grid_rows "
       "at most 1000000 objects"},
      {"object_grid_side_m", kNum, 0, 200e3, false},
      {"object_grid_rows", kInt, 1, 1000, true, true, 0.0, "--object_grid rows, a square",
       "at most 1000000 objects with --object_grid"},
      {"object_grid_cross_m", kNum, 0, 200e3, false, true, 0.0, "--object_grid_side_m"},
      {"object_h_m", kNum, -10e3, 10e3},
      {"object_offset_along_m", kNum, -1e6, 1e6, true, true, std::nullopt, "",
       "beyond any swath"},
      {"object_offset_cross_m", kNum, -1e6, 1e6, true, true, std::nullopt, "",
       "beyond any swath"},
      {"object_sigma_u_m", kNum, kSigmaFloor, 1e4, true, true, 0.0, "none written",
       "a sigma, m: from the readers' floor to 10 km"},
      {"sigma_gps_m", kNum, kSigmaFloor, 1e4, true, true, std::nullopt, "",
       "the range images.csv accepts"},
      {"sigma_marker_m", kNum, kSigmaFloor, 1e4, true, true, std::nullopt, "",
       "the range points.csv accepts"},
      {"centroid_sigma_px", kNum, 0, 100},
      {"sigma_px_floor", kNum, kSigmaFloor, 100, true, true, std::nullopt, "",
       "the range observations.csv accepts"},
      {"outlier_fraction", kNum, 0, 0.5},
      {"outlier_px", kNum, 0, 1e4, false},
      {"error_pass", kInt, 0, kInf},
      {"attitude_rate_hz", kNum, 1.0 / 60.0, 1000, true, true, std::nullopt, "",
       "one sample a minute to 1 kHz"},
      {"ephemeris_rate_hz", kNum, 1.0 / 60.0, 1000, true, true, std::nullopt, "",
       "one sample a minute to 1 kHz"},
      {"clock_offset_true_s", kNum, -10, 10, false, false},
      {"sigma_time_offset_s", kNum, 0, 1},
      {"gm_tau_s", kNum, 0, 1e6, false},
      {"wobble_rate_deg_s", kNum, 0, 1, true, true, std::nullopt, "",
       "0 = pure tracking; 1 deg/s beyond it is an agile platform's slew"},
      {"wobble_period_s", kNum, 1, 86400},
      {"model_alpha", kNum, 0, 0.5, false, true, std::nullopt, "",
       "a test level; above 0.5 a term is kept more often than not by chance"},
      {"target_rate_sd", kNum, 0, kInf},
      {"target_orbital_sd_arcsec", kNum, 0, kInf},
      // A campaign of passes (apps/campaign_flags.cc).
      {"campaign_passes", kInt, 1, 1000, true, true, std::nullopt, "",
       "each pass is a whole simulated set"},
      {"campaign_days", kNum, 0, 3650, true, true, std::nullopt, "",
       "ten years; passes also need 0.01 day between them"},
  };
  std::sort(t.begin(), t.end(), [](const FlagRange& a, const FlagRange& b) {
    return std::string(a.name) < b.name;
  });
  return t;
}

bool InRange(const FlagRange& r, double v) {
  const bool above = r.min_inclusive ? v >= r.min : v > r.min;
  const bool below = r.max_inclusive ? v <= r.max : v < r.max;
  return above && below;
}

}  // namespace

const std::vector<FlagRange>& FlagRanges() {
  static const std::vector<FlagRange> table = MakeTable();
  return table;
}

const FlagRange* FindFlagRange(const std::string& name) {
  const std::vector<FlagRange>& t = FlagRanges();
  auto it = std::lower_bound(
      t.begin(), t.end(), name,
      [](const FlagRange& r, const std::string& n) { return r.name < n; });
  return it != t.end() && it->name == name ? &*it : nullptr;
}

std::string BoundText(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == std::floor(value) && std::fabs(value) < 1e15)
    return std::to_string(static_cast<long long>(value));
  return io::FormatNumber(value);
}

std::string ExpectedText(const FlagRange& r) {
  std::string text = r.kind == FlagKind::kInteger ? "an integer" : "a finite number";
  const bool has_min = std::isfinite(r.min), has_max = std::isfinite(r.max);
  if (has_min && has_max) {
    text += std::string(" in ") + (r.min_inclusive ? "[" : "(") + BoundText(r.min) +
            ", " + BoundText(r.max) + (r.max_inclusive ? "]" : ")");
  } else if (has_min) {
    text += std::string(r.min_inclusive ? " >= " : " > ") + BoundText(r.min);
  } else if (has_max) {
    text += std::string(r.max_inclusive ? " <= " : " < ") + BoundText(r.max);
  }
  if (r.special) text = BoundText(*r.special) + " (" + r.special_meaning + ") or " + text;
  return text;
}

std::string CheckFlagValue(const std::string& name, const std::string& value) {
  const FlagRange* r = FindFlagRange(name);
  if (r == nullptr) return "";
  // gflags has parsed the text as the flag's type already; read it the same way. An
  // integer is compared as a double: every bound is an integer far below 2^53.
  // gflags reads an integer in base 16 after "0x", else in base 10 ("010" is ten).
  const int base = value.rfind("0x", 0) == 0 || value.rfind("0X", 0) == 0 ? 16 : 10;
  double v;
  if (r->kind == FlagKind::kNumber) {
    v = std::strtod(value.c_str(), nullptr);
  } else if (value.find('-') == std::string::npos) {
    v = static_cast<double>(std::strtoull(value.c_str(), nullptr, base));
  } else {
    v = static_cast<double>(std::strtoll(value.c_str(), nullptr, base));
  }
  if (std::isfinite(v) && ((r->special && v == *r->special) || InRange(*r, v))) return "";
  std::string why = "--" + name + ": expected " + ExpectedText(*r) + ", found " + value;
  if (*r->why != '\0') why += std::string(" (") + r->why + ")";
  return why;
}

}  // namespace boresight::app
