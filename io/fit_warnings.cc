// The failures are recognised by the solvers' own wording (ChiSquareVerdict, the
// rejection and convergence sentences of ba/calib and ba/georef) so that each is said
// once, where it was found, and only ordered and given advice here.
#include "io/fit_warnings.h"

#include "ba/estimation/fit_statistics.h"
#include "io/number_format.h"

namespace boresight::io {
namespace {

constexpr char kNotConverged[] = "did not converge";
constexpr char kChiSquare[] = "the fit fails the chi-square test";
constexpr char kRejected[] = "observations with |residual| / sigma_px >";
constexpr char kSigma0[] = "the chi-square test cannot reject it";

bool Has(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

// What to try, by failure; the sigma0 sentence carries its own.
std::string Advice(const std::string& w) {
  if (Has(w, kNotConverged))
    return "; try a larger --max_iterations, a robust loss (--robust=cauchy) if some "
           "residuals are large, and boresight validate --diagnose for a misread "
           "quaternion or time scale";
  if (Has(w, kChiSquare))
    return "; check the stated sigmas and their units (boresight validate --diagnose "
           "compares sigma0 with the usual unit mistakes)";
  if (Has(w, kRejected))
    return "; check those markers' ids, coordinates and measurements; many rejected "
           "means the sigmas or the model are wrong, not the points";
  return "";
}

}  // namespace

std::string Sigma0Warning(const std::optional<double>& sigma0, int degrees_of_freedom,
                          const std::optional<double>& chi2_p_value) {
  if (!sigma0 || !chi2_p_value || *chi2_p_value < kChiSquareTestLevel) return "";
  if (*sigma0 <= kSigma0Far && *sigma0 >= 1.0 / kSigma0Far) return "";
  return "sigma0 = " + FormatWith("%.4g", *sigma0) + " with only " +
         std::to_string(degrees_of_freedom) + " degrees of freedom: " + kSigma0 +
         " (p = " + FormatWith("%.3g", *chi2_p_value) +
         "), but the stated sigmas may be off by that factor: check them (boresight "
         "validate --diagnose)";
}

bool IsFitFailure(const std::string& warning) {
  return Has(warning, kNotConverged) || Has(warning, kChiSquare) ||
         Has(warning, kRejected) || Has(warning, kSigma0);
}

std::vector<std::string> FitFailuresFirst(const std::vector<std::string>& warnings) {
  std::vector<std::string> out;
  for (const std::string& w : warnings) {
    if (!IsFitFailure(w)) continue;
    const std::string advice = Advice(w);
    // Idempotent: a list already ordered keeps its advice once.
    const bool has = !advice.empty() && w.size() >= advice.size() &&
                     w.compare(w.size() - advice.size(), advice.size(), advice) == 0;
    out.push_back(has ? w : w + advice);
  }
  for (const std::string& w : warnings)
    if (!IsFitFailure(w)) out.push_back(w);
  return out;
}

std::string StderrWarningLine(const std::string& command, const std::string& warning) {
  return "boresight " + command +
         (IsFitFailure(warning) ? ": WARNING: " : ": warning: ") + warning;
}

}  // namespace boresight::io
