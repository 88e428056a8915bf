// `boresight validate --dataset=DIR`: reads an image set strictly (DATASET.md) and
// prints what it holds (with telemetry streams: their sampling and coverage of the
// exposures). Bad data: the reader's one-line "path:line: expected ..., found ..." on
// stderr and exit 1; a good set: a readable summary on stdout, exit 0.
#include <gflags/gflags.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/telemetry_flags.h"
#include "ba/model/image_set.h"
#include "ba/model/summary.h"
#include "ba/model/units.h"
#include "io/crs_summary.h"
#include "io/image_set_io.h"
#include "io/telemetry_summary.h"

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
  if (set.telemetry && !summary.off_nadir_error.empty()) {
    std::cerr << FLAGS_dataset << "/" << summary.off_nadir_error << "\n";
    return kExitBadData;
  }
  std::string crs_text;
  if (!io::CrsSummaryText(set, &crs_text, &error)) {
    std::cerr << FLAGS_dataset << "/crs.txt: " << error << "\n";
    return kExitBadData;
  }
  Print(FLAGS_dataset, set, summary, std::cout);
  std::cout << crs_text;
  return kExitOk;
}

const Registrar kRegistrar({
    .name = "validate",
    .summary = "check an image set strictly and print a summary of it",
    .usage = "boresight validate --dataset=DIR",
    .flag_files = {"apps/cmd_validate.cc", "apps/telemetry_flags.cc"},
    .common_flags = {"dataset"},
    .run = RunValidate,
});

}  // namespace
}  // namespace boresight::app
