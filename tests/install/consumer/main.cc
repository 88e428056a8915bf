// The calibration of the bundled example data/examples/table1 through the installed
// libraries: read the image set, build the calibration data, run the Ceres calibration,
// and compare theta with truth/cameras.csv. Prints the angles and their sd; exits 1 when
// the run fails, does not converge or misses the truth by more than 5 sd.
// usage: consumer DATASET_DIR
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "ba/calib/calibrate.h"
#include "ba/calib/sightings.h"
#include "ba/model/image_set.h"
#include "ba/model/units.h"
#include "boresight/version.h"
#include "io/image_set_io.h"

namespace {

using boresight::kRadToArcsec;

// t1, t2, t3 (arcsec) of the one camera in truth/cameras.csv.
bool ReadTruth(const std::string& path, double truth_arcsec[3]) {
  std::ifstream in(path);
  std::string header, line;
  if (!std::getline(in, header) || !std::getline(in, line)) return false;
  std::istringstream fields(line);
  std::string id, value;
  std::getline(fields, id, ',');
  for (int i = 0; i < 3; ++i) {
    if (!std::getline(fields, value, ',')) return false;
    truth_arcsec[i] = std::stod(value);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer DATASET_DIR\n");
    return 2;
  }
  if (std::string(BORESIGHT_VERSION) != CONSUMER_PACKAGE_VERSION) {
    std::fprintf(stderr, "boresight/version.h says %s, find_package found %s\n",
                 BORESIGHT_VERSION, CONSUMER_PACKAGE_VERSION);
    return 1;
  }
  const std::string dir = argv[1];
  std::string error;
  boresight::ImageSet set;
  boresight::CalibrationData data;
  boresight::CalibrationRun run;
  if (!boresight::io::ReadImageSet(dir, &set, &error) ||
      !boresight::BuildCalibrationData(set, &data, &error) ||
      !boresight::RunCalibration(data, boresight::CalibrateOptions(), &run, &error)) {
    std::fprintf(stderr, "consumer: %s\n", error.c_str());
    return 1;
  }
  double truth[3];
  if (!ReadTruth(dir + "/truth/cameras.csv", truth)) {
    std::fprintf(stderr, "consumer: cannot read %s/truth/cameras.csv\n", dir.c_str());
    return 1;
  }
  const boresight::CalibrationResult& result = run.results.at(0);
  const boresight::CameraCalibration& camera = result.cameras.at(0);
  std::printf("boresight %s: %s, %s after %d iterations\n", BORESIGHT_VERSION,
              result.solver.c_str(), result.converged ? "converged" : "NOT converged",
              result.iterations);
  bool ok = result.converged && camera.covariance_rad2.has_value();
  for (int i = 0; i < 3; ++i) {
    const double theta = camera.theta_rad[i] * kRadToArcsec;
    const double sd = camera.covariance_rad2
                          ? std::sqrt((*camera.covariance_rad2)(i, i)) * kRadToArcsec
                          : NAN;
    const double miss = theta - truth[i];
    // 5 sd: a wrong model or wiring misses by far more; noise alone almost never does.
    const bool within = std::abs(miss) <= 5.0 * sd;
    std::printf("t%d = %.3f arcsec (sd %.3f), truth %.3f, error %.3f%s\n", i + 1, theta, sd,
                truth[i], miss, within ? "" : "  <- more than 5 sd");
    ok = ok && within;
  }
  return ok ? 0 : 1;
}
