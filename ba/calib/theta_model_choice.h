// Which theta model the data support (FLIGHT-DATA.md "Boresight that changes over
// time"): the nested models from constant up to the requested one (NestedThetaModels)
// solved on the same sightings (the requested model's rejected ones left out of all),
// each step compared with the one before by the likelihood-ratio test: the drop of the
// chi-square (2 x final cost) is chi2(extra free parameters) when the smaller model is
// true. The supported model is the largest whose own step is significant at alpha.
#ifndef BORESIGHT_BA_CALIB_THETA_MODEL_CHOICE_H_
#define BORESIGHT_BA_CALIB_THETA_MODEL_CHOICE_H_

#include <string>
#include <vector>

#include "ba/calib/calibration_result.h"
#include "ba/calib/ceres_calibration.h"
#include "ba/calib/sightings.h"
#include "ba/model/theta_model.h"

namespace boresight {

struct ThetaModelFit {
  ThetaModel model;
  double chi2 = 0.0;  // 2 x final cost
  int degrees_of_freedom = 0;
  bool converged = false;
  // Against the model before it in the chain (none for the first, constant).
  double lr = 0.0;  // chi2 of the smaller model minus this one's
  int lr_dof = 0;   // the extra free parameters
  double p_value = 1.0;
};

struct ThetaModelChoice {
  std::vector<ThetaModelFit> fits;  // the chain, constant first
  double alpha = 0.01;
  ThetaModel supported;
  // Set when the costs are not chi-square (a robust loss): the test is then indicative.
  std::string caveat;
};

// `options` as the requested model's solve used them; `primary` its result (its
// rejected observations are left out of every fit). False with *error when a fit fails.
bool CompareThetaModels(const CalibrationData& data,
                        const CeresCalibrationOptions& options,
                        const CalibrationResult& primary, double alpha,
                        ThetaModelChoice* choice, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_THETA_MODEL_CHOICE_H_
