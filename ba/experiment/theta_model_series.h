// Monte-Carlo series of a campaign with a time-varying boresight (FLIGHT-DATA.md
// "Boresight that changes over time"): R runs of simulate campaign -> calibrate with the
// theta model (Ceres) -> the Cramer-Rao bound of [theta0; terms] at the run's truth, from
// the same specification. Run k uses the streams (seed, k) and results are collected by
// k, so they do not depend on the thread count. With model_choice, each run also makes
// the nested models' likelihood-ratio test (ba/calib/theta_model_choice.h) and the
// series counts which model it picks (its false-alarm rate when the truth is smaller).
#ifndef BORESIGHT_BA_EXPERIMENT_THETA_MODEL_SERIES_H_
#define BORESIGHT_BA_EXPERIMENT_THETA_MODEL_SERIES_H_

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "ba/calib/ceres_calibration.h"
#include "ba/sim/campaign.h"
#include "ba/sim/scenario.h"

namespace boresight {

struct ThetaModelSeriesOptions {
  ScenarioOptions scenario;  // with its theta_model_true and terms
  CampaignOptions campaign;
  CeresCalibrationOptions ceres;  // its theta_model is the estimated one
  int runs = 100;                 // >= 1
  uint64_t seed = 1;
  int threads = 1;  // >= 1
  bool model_choice = false;
  double alpha = 0.01;
  std::function<void(int done, int total)> progress;

  bool IsValid(std::string* why) const;
};

// One run: the coefficients' errors (estimate - truth, [theta0; terms], rad and rad per
// day), the covariance the solver reported and the bound at the truth; the model the
// test picked.
struct ThetaModelRun {
  int run = 0;
  Eigen::VectorXd error;
  Eigen::MatrixXd reported, bound;
  double nees = 0.0;   // error^T reported^-1 error over the estimated components
  std::string picked;  // model_choice only
};

struct ThetaModelSeriesSummary {
  std::vector<std::string> terms;  // "theta0", then the model's terms
  int runs = 0, dof = 0;           // dof: estimated components (held angles left out)
  Eigen::VectorXd mean_error, mc_sd, reported_sd, bound_sd;  // per component (RMS of sds)
  Eigen::VectorXi estimated;  // 1 where the component is estimated
  double nees_mean = 0.0, nees_lo99 = 0.0, nees_hi99 = 0.0;
  std::map<std::string, int> picked;  // model_choice: model name -> runs
};

bool RunThetaModelSeries(const ThetaModelSeriesOptions& options,
                         std::vector<ThetaModelRun>* runs, std::string* error);

ThetaModelSeriesSummary SummariseThetaModelSeries(const ThetaModelSeriesOptions& options,
                                                  const std::vector<ThetaModelRun>& runs);

}  // namespace boresight

#endif  // BORESIGHT_BA_EXPERIMENT_THETA_MODEL_SERIES_H_
