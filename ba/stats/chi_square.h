// The chi-square distribution, for the a-posteriori variance test of an adjustment
// (2 * cost ~ chi2(dof) when the sigmas are right) and for NEES intervals of a series.
// Regularised incomplete gamma by series / continued fraction (Numerical Recipes 6.2).
#ifndef BORESIGHT_BA_STATS_CHI_SQUARE_H_
#define BORESIGHT_BA_STATS_CHI_SQUARE_H_

namespace boresight {

// P(X <= x) for X ~ chi2(dof); dof > 0, x >= 0.
double ChiSquareCdf(double x, double dof);

// The x with ChiSquareCdf(x, dof) = p, p in (0, 1) (bisection on the CDF; 1e-12 rel).
double ChiSquareQuantile(double p, double dof);

}  // namespace boresight

#endif  // BORESIGHT_BA_STATS_CHI_SQUARE_H_
