// The nested fits and their likelihood-ratio steps (see theta_model_choice.h).
#include "ba/calib/theta_model_choice.h"

#include <algorithm>
#include <map>

#include "ba/stats/chi_square.h"

namespace boresight {

bool CompareThetaModels(const CalibrationData& data,
                        const CeresCalibrationOptions& options,
                        const CalibrationResult& primary, double alpha,
                        ThetaModelChoice* choice, std::string* error) {
  *choice = ThetaModelChoice{};
  choice->alpha = alpha;
  if (options.robust != RobustLoss::kNone)
    choice->caveat = std::string("with --robust=") + RobustLossName(options.robust) +
                     " the costs are not chi-square: the test is indicative only";
  // The primary solve's rejected sightings stay out of every fit: the models must be
  // compared on the same data for the test to hold.
  std::map<int, bool> outlier;
  for (const ObservationResidual& r : primary.residuals)
    outlier[r.observation] = r.outlier;
  CeresCalibrationOptions o = options;
  o.compute_covariance = false;
  o.reject_sigma = 0.0;
  o.trace = false;
  o.excluded_sightings.assign(data.sightings.size(), false);
  for (size_t k = 0; k < data.sightings.size(); ++k) {
    const auto it = outlier.find(data.sightings[k].observation);
    o.excluded_sightings[k] = it != outlier.end() && it->second;
  }
  for (const ThetaModel& model : NestedThetaModels(options.theta_model)) {
    o.theta_model = model;
    CalibrationResult r;
    if (!SolveCeres(data, o, &r, error)) {
      *error = "model choice, --theta_model=" + ThetaModelName(model) + ": " + *error;
      return false;
    }
    ThetaModelFit fit;
    fit.model = model;
    fit.chi2 = 2.0 * r.final_cost;
    fit.degrees_of_freedom = r.degrees_of_freedom;
    fit.converged = r.converged;
    if (!choice->fits.empty()) {
      const ThetaModelFit& before = choice->fits.back();
      fit.lr = std::max(0.0, before.chi2 - fit.chi2);
      fit.lr_dof = before.degrees_of_freedom - fit.degrees_of_freedom;
      fit.p_value = fit.lr_dof > 0 ? 1.0 - ChiSquareCdf(fit.lr, fit.lr_dof) : 1.0;
      if (fit.lr_dof > 0 && fit.p_value < alpha) choice->supported = model;
    }
    choice->fits.push_back(fit);
  }
  return true;
}

}  // namespace boresight
