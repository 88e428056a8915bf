// One residual block as Ceres' Problem::Evaluate sees it: its cost function called at the
// blocks' values, its robust loss applied, the Jacobians of its free blocks moved to
// tangent space by each block's manifold and corrected for the loss as Ceres' Corrector
// does (Triggs et al. 1999, loss_correction.h). The batched Schur step and the
// covariance's Jacobian both evaluate through it, so the two see one model.
#ifndef BORESIGHT_BA_ESTIMATION_TANGENT_RESIDUAL_H_
#define BORESIGHT_BA_ESTIMATION_TANGENT_RESIDUAL_H_

#include <ceres/cost_function.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>

#include <Eigen/Core>
#include <vector>

namespace boresight {

using RowMajorMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A parameter block of the residual, as the cost function takes it.
struct TangentParameter {
  const double* values = nullptr;
  bool wanted = false;  // its Jacobian is wanted (a free block); else it is held
  int ambient = 0, tangent = 0;
  const ceres::Manifold* manifold = nullptr;
  // Its manifold's PlusJacobian at `values` when the caller holds it (a block many
  // residuals share); null: found here.
  const RowMajorMatrix* plus = nullptr;
};

// Scratch and results of one evaluation; one per thread.
class TangentResidual {
 public:
  // Evaluates the block at params[0 .. count). With `jacobians`, the wanted blocks'
  // tangent Jacobians, loss corrected, and the residual scaled by the correction (the
  // robustified problem's Gauss-Newton model at this block). False when the cost
  // function fails, or a residual or a wanted Jacobian is not finite (a cost beyond
  // double range is the caller's to report: it is not an evaluation failure).
  bool Evaluate(const ceres::CostFunction& cost, const ceres::LossFunction* loss,
                const TangentParameter* params, int count, bool jacobians);

  int rows() const { return rows_; }
  double half_rho() const { return half_rho_; }  // 1/2 rho(|r|^2)
  const double* residual() const { return residual_.data(); }
  // Block k's tangent Jacobian, row-major rows() x tangent (null: not wanted).
  const double* jacobian(int k) const { return jacobian_[k]; }

 private:
  int rows_ = 0;
  double half_rho_ = 0.0;
  std::vector<double> residual_;
  std::vector<std::vector<double>> ambient_, tangent_;
  std::vector<double*> ambient_ptrs_, jacobian_;
  std::vector<const double*> param_ptrs_;
  RowMajorMatrix plus_;
};

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_TANGENT_RESIDUAL_H_
