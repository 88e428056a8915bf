// Numbers rounded for reading, as every report's.
#include "io/fit_summary.h"

#include <cmath>

#include "ba/estimation/fit_statistics.h"
#include "ba/stats/chi_square.h"
#include "io/number_format.h"

namespace boresight::io {

Sigma0Interval Sigma0IntervalOf(double sigma0, int degrees_of_freedom) {
  const double dof = degrees_of_freedom;
  Sigma0Interval i;
  i.expected_lo = std::sqrt(ChiSquareQuantile(0.025, dof) / dof);
  i.expected_hi = std::sqrt(ChiSquareQuantile(0.975, dof) / dof);
  i.factor_lo = sigma0 / i.expected_hi;
  i.factor_hi = sigma0 / i.expected_lo;
  return i;
}

std::string Sigma0Line(const CalibrationResult& r) {
  if (!r.sigma0 || r.degrees_of_freedom < 1)
    return "- no redundancy (degrees of freedom " + std::to_string(r.degrees_of_freedom) +
           "): sigma0 cannot be estimated.\n";
  const Sigma0Interval i = Sigma0IntervalOf(*r.sigma0, r.degrees_of_freedom);
  const double p = r.chi2_p_value.value_or(1.0);
  return "- a-posteriori sigma0 = " + FormatWith("%.4f", *r.sigma0) + " with " +
         std::to_string(r.degrees_of_freedom) +
         " degrees of freedom; if the stated sigmas are right it falls in [" +
         FormatWith("%.3f", i.expected_lo) + ", " + FormatWith("%.3f", i.expected_hi) +
         "] with 95 % probability (chi-square); " +
         "the 95 % confidence interval of the factor the sigmas are off by is [" +
         FormatWith("%.3f", i.factor_lo) + ", " + FormatWith("%.3f", i.factor_hi) +
         "]; chi-square test of 2 x cost: p = " + FormatWith("%.3g", p) +
         (p < kChiSquareTestLevel ? " (**the data do not fit the stated sigmas**)"
                                  : " (consistent with the stated sigmas)") +
         ".\n";
}

std::string CovarianceScaleLine(const CalibrationResult& r) {
  if (r.covariance_scaled_by_sigma0) {
    const double s = *r.covariance_scaled_by_sigma0;
    return "- covariance **scaled by sigma0^2 = " + FormatWith("%.4g", s * s) +
           "** (--scale_covariance_by_sigma0): " +
           "every sd, CE90 and LE90 of this run's files is sigma0 = " +
           FormatWith("%.4g", s) + " times the one of the stated sigmas.\n";
  }
  if (r.sigma0)
    return "- covariance of the stated sigmas, not scaled by sigma0^2 "
           "(--scale_covariance_by_sigma0 would multiply every sd by sigma0 = " +
           FormatWith("%.4g", *r.sigma0) + ").\n";
  return "";
}

}  // namespace boresight::io
