// `boresight validate --dataset=DIR`: reads an image set strictly (DATASET.md) and
// prints what it holds (with telemetry streams: their sampling and coverage of the
// exposures). Bad data: the reader's one-line "path:line: expected ..., found ..." on
// stderr and exit 1; a good set: a readable summary on stdout, exit 0. --diagnose adds
// which reading of the quaternions and time tags fits the control points, and whether
// a quick calibration's sigma0 points at sigmas given in the wrong unit.
#include <gflags/gflags.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/telemetry_flags.h"
#include "ba/calib/calibrate.h"
#include "ba/model/convention_diagnosis.h"
#include "ba/model/image_set.h"
#include "ba/model/summary.h"
#include "ba/model/units.h"
#include "io/crs_summary.h"
#include "io/image_set_io.h"
#include "io/telemetry_summary.h"

DEFINE_bool(diagnose, false,
            "also try the usual misreadings of the attitude quaternions (scalar last, "
            "inverse, JPL) and time tags (GPS time, TAI) against the control points, "
            "and a quick Ceres calibration's sigma0 against sigmas in the wrong unit");

namespace boresight::app {
namespace {

std::string Fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  return buf;
}

std::string Number(double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.10g", value);
  return buf;
}

void PrintSampling(const char* file, const io::StreamSampling& s, const std::string& what,
                   std::ostream& out) {
  out << "  " << file << ": " << s.num_samples << " samples (" << what << "), "
      << Fixed(1.0 / s.median_interval_s, 3) << " Hz (median interval "
      << Fixed(s.median_interval_s, 3) << " s), largest gap "
      << Fixed(s.largest_interval_s, 3) << " s, " << s.num_long_intervals
      << " intervals above " << Number(io::kLongIntervalFactor) << " median intervals\n";
  out << "    span: " << s.first_t_utc << " to " << s.last_t_utc << " ("
      << Fixed(s.span_s, 3) << " s), exposures outside it: " << s.num_exposures_outside
      << "\n";
}

// The streams of FLIGHT-DATA.md: whether they cover the exposures and at what rate,
// before any interpolation is tried.
void PrintTelemetry(const io::TelemetrySummary& t, std::ostream& out) {
  out << "telemetry: attitude.csv and ephemeris.csv\n";
  out << "  exposures (t_utc + time_offset_s): " << t.first_exposure_utc << " to "
      << t.last_exposure_utc << " (" << Fixed(t.exposure_span_s, 3) << " s)\n";
  PrintSampling(
      "attitude.csv", t.attitude,
      t.attitude_frame == AttitudeFrame::kInertial ? "inertial C_IE" : "Earth-fixed C_JE",
      out);
  out << "    angular rate: " << Fixed(t.min_rate_rad_s * kRadToDeg, 4) << " to "
      << Fixed(t.max_rate_rad_s * kRadToDeg, 4) << " deg/s\n";
  PrintSampling("ephemeris.csv", t.ephemeris,
                t.speed_from_velocity ? "with velocity" : "positions only", out);
  out << "    speed: " << Fixed(t.min_speed_mps, 3) << " to " << Fixed(t.max_speed_mps, 3)
      << " m/s ("
      << (t.speed_from_velocity ? "vx_mps, vy_mps, vz_mps" : "consecutive positions")
      << ")\n";
  if (t.noise.has_value()) {
    const AttitudeNoise& n = *t.noise;
    out << "  attitude_noise.csv: Gauss-Markov sd " << Number(n.gm_sigma_arcsec[0])
        << ", " << Number(n.gm_sigma_arcsec[1]) << ", " << Number(n.gm_sigma_arcsec[2])
        << " arcsec, tau " << Number(n.gm_tau_s) << " s\n";
  } else {
    out << "  attitude_noise.csv: absent (white attitude noise only)\n";
  }
}

void Print(const std::string& dataset, const ImageSet& set, const ImageSetSummary& s,
           std::ostream& out) {
  out << "image set " << dataset << ": OK\n";
  out << "cameras: " << s.cameras.size() << "\n";
  for (size_t i = 0; i < s.cameras.size(); ++i) {
    const CameraSummary& c = s.cameras[i];
    out << "  " << c.id << ": focal " << Number(c.focal_m) << " m, pixel "
        << Number(c.pixel_m * 1e6) << " um, sensor " << c.cols << " x " << c.rows
        << " px";
    const Camera& camera = set.cameras[i];
    if (camera.HasClock()) {
      out << ", clock offset " << Number(camera.time_offset_s) << " s (prior sd "
          << Number(camera.sigma_time_offset_s) << " s)";
    }
    out << "\n";
  }
  if (set.telemetry.has_value()) {
    out << "images: " << s.num_images << " (poses from the telemetry streams)\n";
  } else {
    out << "images: " << s.num_images << " (" << s.num_inertial_attitude
        << " with inertial attitude C_IE, " << s.num_earth_fixed_attitude
        << " with Earth-fixed C_JE)\n";
  }
  if (s.num_images > 0) {
    out << "  time: " << s.first_t_utc << " to " << s.last_t_utc << " ("
        << Fixed(s.time_span_s, 3) << " s)\n";
  }
  if (s.off_nadir_error.empty()) {
    out << "  off-nadir angle: " << Fixed(s.off_nadir_min_rad * kRadToDeg, 3) << " to "
        << Fixed(s.off_nadir_max_rad * kRadToDeg, 3) << " deg\n";
  } else {
    out << "  off-nadir angle: not available (" << s.off_nadir_error << ")\n";
  }
  out << "points: " << s.num_control + s.num_check + s.num_object << " (" << s.num_control
      << " control, " << s.num_check << " check, " << s.num_object << " object, of which "
      << s.num_objects_with_position << " with an initial position)\n";
  out << "observations: " << s.num_observations << "; per image min "
      << s.observations_per_image.min << ", median " << Number(s.observations_per_image.median)
      << ", max " << s.observations_per_image.max << "\n";
  out << "points seen in fewer than two images: " << s.num_points_in_fewer_than_two_images;
  if (!s.points_in_fewer_than_two_images.empty()) {
    out << " (";
    for (size_t i = 0; i < s.points_in_fewer_than_two_images.size(); ++i)
      out << (i ? ", " : "") << s.points_in_fewer_than_two_images[i];
    if (s.num_points_in_fewer_than_two_images >
        static_cast<int>(s.points_in_fewer_than_two_images.size()))
      out << ", ...";
    out << ")";
  }
  out << "\n";
  if (s.eop_present) {
    out << "eop.csv: " << s.eop_rows << " rows, " << s.eop_first_date << " to "
        << s.eop_last_date << "\n";
  } else {
    out << "eop.csv: absent (UT1-UTC and polar motion taken as zero)\n";
  }
  out << "truth/: " << (s.truth_present ? "present" : "absent") << "\n";
  if (set.telemetry.has_value()) PrintTelemetry(io::SummarizeTelemetry(set), out);
}

// Unit mistakes a sigma0 far from 1 would point at: the factor between the unit meant
// and the unit given (sigma0 = stated sigmas' error factor: too small -> sigma0 > 1).
struct UnitFactor {
  double factor;
  const char* what;
};
constexpr UnitFactor kUnitFactors[] = {
    {206264.806, "arcsec (or px) given in radians"},
    {3600.0, "arcsec given in degrees"},
    {57.2957795, "degrees given in radians"},
    {60.0, "arcsec given in arcmin, or arcmin in degrees"},
};

void PrintSigmaCheck(const ImageSet& set, std::ostream& out) {
  out << "  sigmas: ";
  CalibrationData data;
  std::string error;
  CalibrateOptions options;
  options.hold_unobservable = true;  // a diagnosis, not a result: hold what it must
  CalibrationRun run;
  if (!BuildCalibrationData(set, &data, &error) ||
      !RunCalibration(data, options, &run, &error)) {
    out << "no quick calibration (" << error << ")\n";
    return;
  }
  const CalibrationResult& r = run.results.front();
  if (!r.sigma0) {
    out << "no redundancy (" << r.degrees_of_freedom
        << " degrees of freedom): sigma0 cannot be estimated\n";
    return;
  }
  const double s0 = *r.sigma0;
  out << "a quick Ceres calibration with that reading gives sigma0 = " << Number(s0)
      << " with " << r.degrees_of_freedom
      << " degrees of freedom (chi-square p = " << Number(r.chi2_p_value.value_or(0.0))
      << ")";
  // Within a factor of 2 of a unit factor, and not explained by chance (p < 0.01).
  const UnitFactor* match = nullptr;
  const bool too_small = s0 > 1.0;
  for (const UnitFactor& u : kUnitFactors) {
    const double ratio = too_small ? s0 / u.factor : (1.0 / s0) / u.factor;
    if (ratio > 0.5 && ratio < 2.0) {
      match = &u;
      break;
    }
  }
  if (r.chi2_p_value.value_or(1.0) >= 0.01) {
    out << ": consistent with the stated sigmas\n";
  } else if (match != nullptr) {
    out << ": the stated sigmas look " << Number(too_small ? s0 : 1.0 / s0)
        << " times too " << (too_small ? "small" : "large") << ", near the factor "
        << Number(match->factor) << " of " << match->what << "\n";
  } else {
    out << ": the stated sigmas do not describe the data ("
        << (too_small ? "too small, or gross errors: try calibrate --robust=cauchy"
                      : "too large")
        << ")\n";
  }
}

void PrintDiagnosis(const ImageSet& set, std::ostream& out) {
  const ConventionDiagnosis d = DiagnoseConventions(set);
  out << "diagnosis: control markers projected with theta = 0 under each reading of the "
         "attitude quaternions"
      << (d.time_enters ? " and time tags" : " (time tags do not enter: C_JE poses)")
      << " (RMS and median |predicted - measured|, px)\n";
  for (size_t i = 0; i < d.hypotheses.size(); ++i) {
    const ConventionHypothesis& h = d.hypotheses[i];
    out << (static_cast<int>(i) == d.best ? "  * " : "    ") << h.name << ": ";
    if (!h.error.empty()) {
      out << "not formed (" << h.error << ")\n";
      continue;
    }
    if (h.n_projected > 0)
      out << "RMS " << Fixed(h.rms_px, 1) << " px, median " << Fixed(h.median_px, 1)
          << " px";
    else
      out << "no marker in front of the camera";
    if (h.n_not_projected > 0) out << ", " << h.n_not_projected << " behind the camera";
    out << "\n";
  }
  const ConventionHypothesis& best = d.hypotheses[d.best];
  // The runner-up, printed beside the best as its margin.
  int second = -1;
  for (size_t i = 0; i < d.hypotheses.size(); ++i) {
    const ConventionHypothesis& h = d.hypotheses[i];
    if (static_cast<int>(i) == d.best || !h.error.empty() || h.n_projected == 0) continue;
    if (second < 0 || h.n_not_projected < d.hypotheses[second].n_not_projected ||
        (h.n_not_projected == d.hypotheses[second].n_not_projected &&
         h.rms_px < d.hypotheses[second].rms_px))
      second = static_cast<int>(i);
  }
  out << "  best fit: " << best.name;
  if (second >= 0 && best.n_projected > 0)
    out << " (RMS " << Fixed(best.rms_px, 1) << " px; next " << d.hypotheses[second].name
        << ", RMS " << Fixed(d.hypotheses[second].rms_px, 1) << " px)";
  out << "\n";
  out << "  quaternions: "
      << (best.quaternion == QuaternionReading::kAsWritten
              ? std::string("read as written (docs/format.md)")
              : "not as written: rewrite them as scalar first, Hamilton, C_IE or C_JE "
                "(docs/flight-data.md)")
      << "\n  time tags: ";
  if (!d.time_told_apart)
    out << "not told apart: shifting every tag turns the Earth under the attitude (4.5 "
           "arcmin for 18 s), as a boresight error of that size does; the scales' RMS "
           "differ by less than a factor "
        << Number(kTimeMargin) << ": ask the source which scale its tags are in\n";
  else if (best.time == TimeScaleReading::kUtc)
    out << "UTC as written\n";
  else
    out << "not UTC: convert them to UTC (docs/flight-data.md)\n";
  if (best.error.empty() && best.n_projected > 0)
    PrintSigmaCheck(ReadAs(set, best.quaternion, best.time), out);
}

int RunValidate() {
  if (FLAGS_dataset.empty()) return UsageError("validate", "missing --dataset=DIR");
  ImageSet set;
  std::string error;
  if (!ReadDatasetWithFlags(FLAGS_dataset, &set, &error)) {
    std::cerr << error << "\n";
    return kExitBadData;
  }
  const ImageSetSummary summary = Summarize(set);
  // A stream set whose exposures cannot be interpolated (outside a stream, in a gap)
  // cannot be solved: that is a refusal, not a line of the summary.
  // With --diagnose it is what the diagnosis is for (a stream on another time scale).
  if (set.telemetry && !summary.off_nadir_error.empty() && !FLAGS_diagnose) {
    std::cerr << FLAGS_dataset << "/" << summary.off_nadir_error << "\n";
    return kExitBadData;
  }
  std::string crs_text;
  if (!io::CrsSummaryText(set, &crs_text, &error)) {
    std::cerr << FLAGS_dataset << "/crs.txt: " << error << "\n";
    return kExitBadData;
  }
  // Refused before anything is printed: stdout is the whole summary or nothing.
  if (FLAGS_diagnose &&
      std::none_of(set.observations.begin(), set.observations.end(),
                   [&](const Observation& o) {
                     const int k = o.point >= 0 ? o.point : set.PointIndex(o.point_id);
                     return k >= 0 && set.points[k].role == PointRole::kControl;
                   })) {
    std::cerr << FLAGS_dataset
              << "/observations.csv: expected observations of control points for "
                 "--diagnose, found none\n";
    return kExitBadData;
  }
  Print(FLAGS_dataset, set, summary, std::cout);
  std::cout << crs_text;
  if (FLAGS_diagnose) PrintDiagnosis(set, std::cout);
  return kExitOk;
}

const Registrar kRegistrar({
    .name = "validate",
    .summary = "check an image set strictly and print a summary of it",
    .usage = "boresight validate --dataset=DIR [--diagnose]",
    .flag_files = {"apps/cmd_validate.cc", "apps/telemetry_flags.cc"},
    .common_flags = {"dataset"},
    .run = RunValidate,
});

}  // namespace
}  // namespace boresight::app
