// The paper's error budget (MODEL.md section 4): the series run with one error source at
// a time, every other source switched off but still weighted, and the share of the
// Cramer-Rao bound that source contributes. Names as the --error_source flag spells them.
#ifndef BORESIGHT_BA_EXPERIMENT_ERROR_SOURCE_H_
#define BORESIGHT_BA_EXPERIMENT_ERROR_SOURCE_H_

#include <optional>
#include <string>

#include <Eigen/Core>

#include "ba/experiment/cramer_rao.h"
#include "ba/sim/scenario.h"

namespace boresight {

enum class ErrorSource { kAll, kStar, kGps, kResolution, kMarkers, kFocal, kLinearisation };
// "all" or "only:star|gps|resolution|markers|focal|linearisation". False if unknown.
bool ParseErrorSource(const std::string& text, ErrorSource* source);
std::string ErrorSourceName(ErrorSource source);  // inverse of ParseErrorSource
// Switches every error source but `source` off (kLinearisation: all off, leaving the
// initial boresight angles, whose linearisation is then the only error). The weights
// do not change: sigmas are written either way, and without rounding sigma_px is held at
// the rounding's sqrt(1/12 + centroid^2) px instead of falling to its floor.
void ApplyErrorSource(ErrorSource source, ScenarioOptions* scenario);

// The residual group of the bound that a budget source's errors enter (none for kAll and
// kLinearisation).
std::optional<BoundSource> BoundSourceOf(ErrorSource source);

// The paper's error budget for Table 1 conditions, sd of t1, t2, t3 in arcsec as the
// paper prints them (NaN where it gives no figure for an axis; none for a source it does
// not list). Report figures only: they never enter a computation.
std::optional<Eigen::Vector3d> PaperBudgetSdArcsec(ErrorSource source);

}  // namespace boresight

#endif  // BORESIGHT_BA_EXPERIMENT_ERROR_SOURCE_H_
