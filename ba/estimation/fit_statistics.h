// How well a solution fits its own noise model: the a-posteriori standard deviation of
// unit weight sigma0 = sqrt(chi2 / dof), chi2 = 2 x final cost of the whitened residuals,
// and the two-sided p-value of the variance test (small: the sigmas do not describe the
// data, or the fit failed). One place for every estimator of the core.
#ifndef BORESIGHT_BA_ESTIMATION_FIT_STATISTICS_H_
#define BORESIGHT_BA_ESTIMATION_FIT_STATISTICS_H_

#include <optional>
#include <string>

namespace boresight {

struct FitStatistics {
  int degrees_of_freedom = 0;  // residuals - free parameters
  std::optional<double> sigma0;
  std::optional<double> chi2_p_value;  // two-sided
};

// final_cost: 1/2 sum of squared whitened residuals (no robust loss: the test assumes
// Gaussian residuals). No sigma0 when dof <= 0.
FitStatistics FitStatisticsOf(double final_cost, int residuals, int free_parameters);

// The level of the variance test in every verdict, warning and report line.
constexpr double kChiSquareTestLevel = 0.01;

// The verdict said out loud: a sentence when the variance test rejects the fit at
// level alpha (two-sided p below it), naming sigma0, the degrees of freedom and p, and
// the usual cause; empty when the fit passes or has no test.
std::string ChiSquareVerdict(const FitStatistics& fit,
                             double alpha = kChiSquareTestLevel);

}  // namespace boresight

#endif  // BORESIGHT_BA_ESTIMATION_FIT_STATISTICS_H_
