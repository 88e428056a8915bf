// The paper's "fuzzy state observer" (razmytyi nablyudatel sostoyaniya), as a
// RECONSTRUCTION (docs/fuzzy-observer.md): the paper gives its behaviour, not
// its formulas. It processes equation (1) one marker sighting at a time, applies a small
// "elementary correction" of theta at once, and repeats N_L passes. Gain `kalman`: a
// recursive estimator whose covariance P is carried over passes; gain `projection`: a
// relaxed row projection (kept for comparison; it does not reproduce the paper).
#ifndef BORESIGHT_BA_CALIB_FUZZY_OBSERVER_H_
#define BORESIGHT_BA_CALIB_FUZZY_OBSERVER_H_

#include <string>
#include <vector>

#include "ba/calib/calibration_result.h"
#include "ba/calib/sightings.h"

namespace boresight {

enum class FuzzyGain { kKalman, kProjection };
enum class FuzzyLoopOrder {
  kImage,  // for each image, N_L passes over its markers, then the next image
  kSweep,  // N_L passes over all images
};

struct FuzzyOptions {
  FuzzyGain gain = FuzzyGain::kKalman;
  FuzzyLoopOrder loop_order = FuzzyLoopOrder::kImage;
  int passes = 60;  // N_L >= 1
  // kalman: a-priori sd of each initial angle (rad); the paper's series: 10 arcmin.
  double s0_rad = 10.0 * 2.908882086657216e-4;
  // kalman: direction noise r (rad); <= 0 means derived per sighting (DirectionSigma).
  double r_rad = 0.0;
  // projection: relaxation lambda in (0, 2) and regularisation eps >= 0.
  double lambda = 1.0;
  double eps = 0.0;
  bool trace = false;  // theta after every pass
  // Per camera (empty = none): angles held at zero (their P and corrections stay zero).
  std::vector<Eigen::Vector3i> held;

  bool IsValid(std::string* why) const;
};

bool SolveFuzzy(const CalibrationData& data, const FuzzyOptions& options,
                CalibrationResult* result, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_FUZZY_OBSERVER_H_
