// Fit failures said out loud (issue 16): a solve that did not converge (kept with
// --allow_unconverged), a chi-square test that rejects the model, a sigma0 far from 1
// that too few degrees of freedom cannot reject, observations rejected as outliers.
// They come first under a report's Warnings, with what to try, and on stderr as
// `boresight <command>: WARNING: ...` lines (other warnings keep `warning:`).
#ifndef BORESIGHT_IO_FIT_WARNINGS_H_
#define BORESIGHT_IO_FIT_WARNINGS_H_

#include <optional>
#include <string>
#include <vector>

namespace boresight::io {

// A sigma0 outside [1/kSigma0Far, kSigma0Far] whose chi-square test passes (p >= 0.01,
// few degrees of freedom) is said too: the test's silence is not a fit.
constexpr double kSigma0Far = 2.0;

// The sentence for such a sigma0, or "" (no sigma0, within range, or the test rejects
// it: ChiSquareVerdict says that one).
std::string Sigma0Warning(const std::optional<double>& sigma0, int degrees_of_freedom,
                          const std::optional<double>& chi2_p_value);

// Whether a warning (as the solvers word them, maybe behind a "solver: " prefix) is a
// fit failure: not converged, the chi-square verdict, observations rejected, sigma0.
bool IsFitFailure(const std::string& warning);

// The fit failures first, each with what to try appended, then the other warnings;
// each group in its given order.
std::vector<std::string> FitFailuresFirst(const std::vector<std::string>& warnings);

// "boresight <command>: WARNING: <w>" for a fit failure, "... warning: <w>" otherwise.
std::string StderrWarningLine(const std::string& command, const std::string& warning);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_FIT_WARNINGS_H_
