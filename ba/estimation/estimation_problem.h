// The one builder of a Ceres problem of the measurement model (the only place in ba/
// where a ceres::Problem is made): from a ProblemSpec, every measurement residual, every
// prior and every held block. All parameter blocks live in one buffer, in this layout:
//   theta (3, or 3 (1 + terms) with a theta model) per camera | df (1) per camera |
//   interior (7) per camera | dt (1) per camera | delta (3) per image | dR (3) per image
//   | P (3) per point.
// A camera's dt block enters the problem only when its clock is estimated, so a problem
// without clocks has the blocks, and the order, it had before they existed.
// Ceres orders the blocks of an elimination group, and the covariance walks them, by
// address: one buffer makes that order, and so every floating-point sum, the same in
// every run and every thread (separate allocations would order by heap address).
#ifndef BORESIGHT_BA_ESTIMATION_ESTIMATION_PROBLEM_H_
#define BORESIGHT_BA_ESTIMATION_ESTIMATION_PROBLEM_H_

#include <memory>
#include <string>
#include <vector>

#include <ceres/problem.h>
#include <Eigen/Core>

#include "ba/estimation/problem_spec.h"
#include "residuals/collinearity_residual.h"

namespace boresight {

// The adjusted residual of one measurement, pixels (predicted - measured).
struct ObservationResidual {
  int observation = -1;
  double res_col_px = 0.0, res_row_px = 0.0;
  double norm_res = 0.0;  // |res| / sigma_px
  bool outlier = false;   // excluded from the problem (rejected)
};

class EstimationProblem {
 public:
  EstimationProblem() = default;
  EstimationProblem(const EstimationProblem&) = delete;  // the problem holds addresses
  EstimationProblem& operator=(const EstimationProblem&) = delete;

  // Camera c's theta block: theta0, then the spec's theta_terms (3 each).
  double* theta(int c) { return buffer_.data() + ThetaWidth() * c; }
  double* focal(int c) { return buffer_.data() + ThetaWidth() * nc_ + c; }
  double* interior(int c) {
    return buffer_.data() + (ThetaWidth() + 1) * nc_ + kInteriorSize * c;
  }
  double* clock(int c) {
    return buffer_.data() + (ThetaWidth() + 1 + kInteriorSize) * nc_ + c;
  }
  double* attitude(int i) { return buffer_.data() + CameraEnd() + 3 * i; }
  double* position(int i) { return buffer_.data() + CameraEnd() + 3 * (ni_ + i); }
  double* point(int k) { return buffer_.data() + CameraEnd() + 6 * ni_ + 3 * k; }
  Eigen::Vector3d Theta(int c) const { return V(ThetaWidth() * c); }  // theta0
  // Term j (0-based, after theta0) of camera c's theta model.
  Eigen::Vector3d ThetaTerm(int c, int j) const {
    return V(ThetaWidth() * c + 3 * (j + 1));
  }
  // Camera c's theta at image i's exposure: theta0 + sum_j basis_j term_j.
  Eigen::Vector3d ThetaAt(int c, int i) const;
  int ThetaWidth() const { return static_cast<int>(3 * (1 + nt_)); }
  double Focal(int c) const { return buffer_[ThetaWidth() * nc_ + c]; }
  InteriorVector Interior(int c) const {
    return Eigen::Map<const InteriorVector>(buffer_.data() + (ThetaWidth() + 1) * nc_ +
                                            kInteriorSize * c);
  }
  double Clock(int c) const {
    return buffer_[(ThetaWidth() + 1 + kInteriorSize) * nc_ + c];
  }
  Eigen::Vector3d Attitude(int i) const { return V(CameraEnd() + 3 * i); }
  Eigen::Vector3d Position(int i) const { return V(CameraEnd() + 3 * (ni_ + i)); }
  Eigen::Vector3d Point(int k) const { return V(CameraEnd() + 6 * ni_ + 3 * k); }

  ceres::Problem* problem() { return problem_.get(); }
  const ProblemSpec& spec() const { return spec_; }
  // Whether a block takes part in the problem (a measurement uses it) and is estimated.
  bool camera_used(int c) const { return camera_used_[c]; }
  bool image_used(int i) const { return image_used_[i]; }
  bool point_used(int k) const { return point_used_[k]; }
  bool IsFree(const double* block) const;
  // The free point blocks in point order: the blocks the Schur complement eliminates
  // (each measurement touches one point).
  std::vector<double*> EliminatedBlocks();
  // The problem's parameter blocks, not counting the interior block of a camera whose
  // interior orientation is all zero and held (a pinhole camera: its block exists only
  // because the collinearity residual always takes one), so that reports of pinhole
  // image sets keep their size line.
  int ReportedParameterBlocks() const;
  int residual_count() const { return residual_count_; }
  int free_parameters() const { return free_parameters_; }
  // Free tangent parameters of everything but the eliminated points.
  int ReducedColumns() const;

  // Pixel residuals of every measurement of the spec at the current values (excluded
  // ones marked outlier; a point behind its camera is skipped).
  std::vector<ObservationResidual> PixelResiduals() const;
  // The residual of measurement m (spec order). False when its point is behind its
  // camera at the current values.
  bool MeasurementResidual(size_t m, ObservationResidual* residual) const;

 private:
  friend bool BuildProblem(ProblemSpec spec, EstimationProblem* out, std::string* error);
  size_t CameraEnd() const {
    return (ThetaWidth() + 2 + kInteriorSize) * nc_;
  }  // first delta
  // The measured pose of image i as measurement m's camera sees it: moved by the
  // camera's dt when its clock is estimated.
  MeasuredPose PoseOf(const MeasurementSpec& m) const;
  Eigen::Vector3d V(size_t first) const {
    return Eigen::Vector3d(buffer_[first], buffer_[first + 1], buffer_[first + 2]);
  }

  ProblemSpec spec_;
  size_t nc_ = 0, ni_ = 0, nt_ = 0;
  std::vector<double> buffer_;
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<bool> camera_used_, image_used_, point_used_;
  int residual_count_ = 0;
  int free_parameters_ = 0;
};

// Builds the problem of `spec` with every block at the spec's starting value. Order of
// the residual blocks: the measurements in spec order, then per camera the theta and
// focal priors, the prior of its estimated interior parameters (the others held by a
// SubsetManifold) and of its clock correction, per image the attitude and position priors, per point its catalogue
// or height prior. A measurement whose point is not in front of its
// camera at the start is refused (the residual could not be evaluated). False with
// *error when the spec is invalid.
bool BuildProblem(ProblemSpec spec, EstimationProblem* out, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_ESTIMATION_PROBLEM_H_
