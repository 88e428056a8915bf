// `boresight simulate --flagfile=F --out=DIR --seed=N [--run=K]`: one run of the paper's
// simulation scenario (ba/sim) written as an image set with truth/. One flag per
// ScenarioOptions field, in flag units (deg, arcsec, arcmin); exit 2 for invalid
// options, 1 when the output cannot be written (nothing partial is left behind).
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/campaign_flags.h"
#include "apps/command.h"
#include "apps/common_flags.h"
#include "apps/scenario_flags.h"
#include "ba/model/units.h"
#include "ba/sim/campaign.h"
#include "ba/sim/scenario.h"
#include "ba/sim/simulator.h"
#include "io/image_set_io.h"
#include "io/output_dir.h"
#include "io/text_file.h"

namespace boresight::app {
namespace {

constexpr char kName[] = "simulate";

std::string Num(double value, const char* format = "%.10g") {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, value);
  return buf;
}

void PrintSummary(const ScenarioOptions& o, const ImageSet& set,
                  const SimulationReport& r, const std::string& dir) {
  std::ostream& out = std::cout;
  out << "simulated " << dir << " (seed " << FLAGS_seed << ", run " << FLAGS_run << ")\n";
  for (const std::string& line : DescribeScenario(o)) out << "  " << line << "\n";
  const Camera& c = set.cameras[0];
  out << "camera " << c.id << ": focal " << Num(c.focal_m) << " m, pixel "
      << Num(c.pixel_m * 1e6) << " um, sensor " << c.cols << " x " << c.rows << " px"
      << (r.sensor_auto ? " (sized to the scene)" : "") << "\n";
  out << "images: " << set.images.size() << "\n";
  for (size_t k = 0; k < set.images.size(); ++k) {
    out << "  " << set.images[k].id << "  " << set.images[k].t_utc << "  t-t0 "
        << Num(r.time_offset_s[k], "%+.6f") << " s  pitch "
        << Num(r.pitch_rad[k] * kRadToDeg, "%+.6f") << " deg";
    if (o.spacing_s > 0.0)
      out << "  (pitch solve for " << Num(o.pitches_rad[k] * kRadToDeg, "%+.4f")
          << " deg: t-t0 " << Num(r.pitch_solved_offset_s[k], "%+.6f") << " s)";
    out << "\n";
  }
  if (set.images.size() > 1) {
    const double span = r.time_offset_s.back() - r.time_offset_s.front();
    const double solved =
        r.pitch_solved_offset_s.back() - r.pitch_solved_offset_s.front();
    const double n = static_cast<double>(set.images.size() - 1);
    out << "spacing: " << Num(span / n, "%.6f") << " s used; the pitch solve alone gives "
        << Num(solved / n, "%.6f") << " s\n";
  }
  int counts[3] = {0, 0, 0};
  for (const Point& p : set.points) ++counts[static_cast<int>(p.role)];
  out << "points: " << set.points.size() << " (" << counts[0] << " control, " << counts[1]
      << " check, " << counts[2] << " object)\n";
  out << "observations: " << r.n_observed << " of " << r.n_pairs << " image-point pairs; "
      << "skipped " << r.n_off_sensor << " off the sensor, " << r.n_behind
      << " behind the camera; " << r.n_outliers << " outliers\n";
  const Truth::CameraTruth& t = set.truth->cameras[0];
  out << "truth: theta " << Num(t.t1_arcsec, "%.3f") << "\", " << Num(t.t2_arcsec, "%.3f")
      << "\", " << Num(t.t3_arcsec, "%.3f") << "\"; focal " << Num(t.focal_m) << " m\n";
}

// truth/outliers.csv (image_id, point_id): only when there are outliers; the format's
// truth/ has no place for them, and nothing in the adjustment reads truth/.
bool WriteOutliers(const ImageSet& set, const SimTruth& truth, const std::string& dir,
                   std::string* error) {
  if (truth.outlier_observations.empty()) return true;
  std::string text = "image_id,point_id\n";
  for (int i : truth.outlier_observations)
    text += set.observations[i].image_id + "," + set.observations[i].point_id + "\n";
  return io::WriteTextFile(dir + "/truth/outliers.csv", text, error);
}

// The set and truth/outliers.csv into --out, whole or not at all; the skipped
// observations said first.
int WriteSet(const ImageSet& set, const SimTruth& truth, int off_sensor, int behind) {
  if (off_sensor + behind > 0)
    LOG(WARNING) << "skipped " << off_sensor << " observations off the sensor and "
                 << behind << " behind the camera";
  io::OutputDir dir;
  std::string error;
  if (!dir.Open(FLAGS_out, &error) || !io::WriteImageSet(set, dir.path(), &error) ||
      !WriteOutliers(set, truth, dir.path(), &error) || !dir.Commit(&error)) {
    std::cerr << "boresight simulate: " << error << "\n";
    return kExitBadData;
  }
  return kExitOk;
}

void PrintThetaModel(const ImageSet& set) {
  if (!set.truth || set.truth->theta_terms.empty()) return;
  std::cout << "truth theta model (arcsec; rate arcsec/day):\n";
  for (const Truth::ThetaTermTruth& t : set.truth->theta_terms)
    std::cout << "  " << t.term << "  " << Num(t.arcsec.x(), "%.4f") << ", "
              << Num(t.arcsec.y(), "%.4f") << ", " << Num(t.arcsec.z(), "%.4f") << "\n";
}

// Many passes merged into one set (ba/sim/campaign.h).
int RunCampaign(const ScenarioOptions& options, const CampaignOptions& campaign) {
  ImageSet set;
  CampaignReport report;
  std::string why;
  if (!SimulateCampaign(options, campaign, FLAGS_seed, FLAGS_run, &set, &why, &report))
    return UsageError(kName, why);
  if (const int rc = WriteSet(set, report.truth, report.n_off_sensor, report.n_behind);
      rc != kExitOk)
    return rc;
  std::cout << "simulated " << FLAGS_out << " (seed " << FLAGS_seed << ", run "
            << FLAGS_run << "): a campaign of " << campaign.passes << " passes over "
            << Num(campaign.span_days) << " days, "
            << (campaign.sites.empty() ? 1 : campaign.sites.size()) << " site(s)\n";
  std::cout << "images: " << set.images.size() << ", points: " << set.points.size()
            << ", observations: " << set.observations.size() << "\n";
  double u_min = 360.0, u_max = 0.0;
  for (double u : report.truth.image_u_rad) {
    u_min = std::min(u_min, u * kRadToDeg);
    u_max = std::max(u_max, u * kRadToDeg);
  }
  std::cout << "argument of latitude: " << Num(u_min, "%.2f") << " to "
            << Num(u_max, "%.2f") << " deg\n";
  PrintThetaModel(set);
  return kExitOk;
}

int RunSimulate() {
  if (FLAGS_out.empty()) return UsageError(kName, "--out=DIR is required");
  std::error_code ec;
  if (std::filesystem::exists(FLAGS_out, ec))
    return UsageError(
        kName, "--out: expected a directory that does not exist yet, found " + FLAGS_out);
  ScenarioOptions options;
  std::string why;
  bool bad_data = false;
  if (!ScenarioFromFlags(&options, &why, &bad_data)) {
    if (!bad_data) return UsageError(kName, why);
    std::cerr << why << "\n";
    return kExitBadData;
  }
  CampaignOptions campaign;
  if (!CampaignFromFlags(&campaign, &why)) return UsageError(kName, why);
  if (IsCampaign(campaign)) return RunCampaign(options, campaign);
  ImageSet set;
  SimulationReport report;
  if (!Simulate(options, FLAGS_seed, FLAGS_run, &set, &why, &report))
    return UsageError(kName, why);
  if (report.n_outliers > 0) LOG(INFO) << report.n_outliers << " gross outliers added";
  if (const int rc = WriteSet(set, report.truth, report.n_off_sensor, report.n_behind);
      rc != kExitOk)
    return rc;
  PrintSummary(options, set, report, FLAGS_out);
  PrintThetaModel(set);
  return kExitOk;
}

const Registrar kRegistrar({
    .name = kName,
    .summary = "simulate an image set with truth (the paper's scenario, every assumption "
               "a flag)",
    .usage = "boresight simulate --flagfile=F --out=DIR --seed=N [--run=K]",
    .flag_files = {"apps/cmd_simulate.cc", "apps/scenario_flags.cc",
                   "apps/campaign_flags.cc"},
    .common_flags = {"out", "seed", "run"},
    .run = RunSimulate,
});

}  // namespace
}  // namespace boresight::app
