// sigma0 and the chi-square variance test (see fit_statistics.h).
#include "ba/estimation/fit_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ba/stats/chi_square.h"

namespace boresight {

FitStatistics FitStatisticsOf(double final_cost, int residuals, int free_parameters) {
  FitStatistics f;
  f.degrees_of_freedom = residuals - free_parameters;
  if (f.degrees_of_freedom <= 0) return f;
  const double chi2 = 2.0 * final_cost;
  f.sigma0 = std::sqrt(chi2 / f.degrees_of_freedom);
  const double cdf = ChiSquareCdf(chi2, f.degrees_of_freedom);
  f.chi2_p_value = 2.0 * std::min(cdf, 1.0 - cdf);
  return f;
}

std::string ChiSquareVerdict(const FitStatistics& fit, double alpha) {
  if (!fit.sigma0 || !fit.chi2_p_value || *fit.chi2_p_value >= alpha) return "";
  char buf[320];
  std::snprintf(buf, sizeof(buf),
                "the fit fails the chi-square test: sigma0 = %.4g with %d degrees of "
                "freedom (p = %.3g < %g): the residuals do not fit the stated sigmas%s",
                *fit.sigma0, fit.degrees_of_freedom, *fit.chi2_p_value, alpha,
                *fit.sigma0 > 1.0 ? " (gross errors? --robust=cauchy --reject_sigma=5 "
                                    "finds and marks them)"
                                  : " (the sigmas are too large)");
  return buf;
}

}  // namespace boresight
