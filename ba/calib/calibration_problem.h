// The Ceres problem of a calibration, assembled once for every user of the model: the
// solver (ceres_calibration.cc) and the Cramer-Rao bound (ba/stats/cramer_rao.h), so that
// the planner and the estimator share one set of residuals and priors. Parameter blocks
// are corrections to the measured values (residuals/collinearity_residual.h); blocks that
// are not estimated stay in the problem as constants.
#ifndef BORESIGHT_BA_CALIB_CALIBRATION_PROBLEM_H_
#define BORESIGHT_BA_CALIB_CALIBRATION_PROBLEM_H_

#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <ceres/problem.h>

#include "ba/calib/ceres_calibration.h"
#include "ba/calib/sightings.h"

namespace boresight {

using Block3 = std::array<double, 3>;

// The focal corrections df, one per camera, each the first double of a Block3 of the
// shared storage (so every block lives in one buffer).
class FocalBlocks {
 public:
  FocalBlocks() = default;
  explicit FocalBlocks(std::span<Block3> blocks) : blocks_(blocks) {}
  double& operator[](size_t c) { return blocks_[c][0]; }
  const double& operator[](size_t c) const { return blocks_[c][0]; }
  size_t size() const { return blocks_.size(); }

 private:
  std::span<Block3> blocks_;
};

// Parameter values, in the blocks' order of the measurement residuals. Every block lives
// in one buffer in this layout: Ceres orders blocks by address (covariance.cc walks them
// in that order), so one buffer makes the order, and hence every floating-point sum, the
// same in every run and every thread; separate vectors would order by heap address.
struct CalibrationParameters {
  CalibrationParameters() = default;
  CalibrationParameters(const CalibrationParameters&) = delete;  // the views point inside
  CalibrationParameters& operator=(const CalibrationParameters&) = delete;
  // Sizes the buffer and the views (all zero).
  void Resize(size_t cameras, size_t images, size_t points);

  std::vector<Block3> storage;
  std::span<Block3> theta;     // per camera, rad (C_EK = Exp(-theta) C_EK*)
  FocalBlocks focal;           // per camera, df (f = f0 (1 + df))
  std::span<Block3> attitude;  // per image, delta rad (C_JE = C_JE* Exp(delta))
  std::span<Block3> position;  // per image, dR m (O = R* + dR)
  std::span<Block3> point;     // per point, ECEF m (catalogue for markers)
};

struct CalibrationProblem {
  // Addresses of the blocks in `params` are registered with `problem`: both live and
  // die together here, and the vectors are never resized after building.
  CalibrationParameters params;
  std::unique_ptr<ceres::Problem> problem;
  std::vector<bool> camera_used, image_used, point_used;
  int residual_count = 0;
  int free_parameters = 0;
};

// Builds the problem of `data` with the model, nuisance switches, robust loss and held
// angles of `options`, every block at its measured value (theta = 0, corrections 0,
// points at the catalogue). False with *error when the options are invalid.
bool BuildCalibrationProblem(const CalibrationData& data, const CeresCalibrationOptions& options,
                             CalibrationProblem* out, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_CALIBRATION_PROBLEM_H_
