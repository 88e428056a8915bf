// Definitions and parsing of the robust-loss flags (see robust_flags.h).
#include "apps/robust_flags.h"

DEFINE_string(robust, "none",
              "robust loss on the pixel residuals: none | huber | cauchy");
DEFINE_double(robust_scale_px, 3.0, "robust loss scale, pixels (> 0)");
DEFINE_double(reject_sigma, 0.0,
              "drop observations with |residual| / sigma_px above this and solve again "
              "until none is added (0 = off; >= 2; e.g. 5 with --robust=cauchy); "
              "residuals.csv marks them outlier = 1");

namespace boresight::app {

bool RobustFromFlags(RobustLoss* loss, double* scale_px, double* reject_sigma,
                     std::string* why) {
  if (!ParseRobustLoss(FLAGS_robust, loss)) {
    *why = "--robust: expected none|huber|cauchy, found '" + FLAGS_robust + "'";
    return false;
  }
  *scale_px = FLAGS_robust_scale_px;
  *reject_sigma = FLAGS_reject_sigma;
  return true;
}

}  // namespace boresight::app
