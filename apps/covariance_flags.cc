// --scale_covariance_by_sigma0 (see covariance_flags.h).
#include "apps/covariance_flags.h"

DEFINE_bool(scale_covariance_by_sigma0, false,
            "multiply the reported covariance (every sd, CE90, LE90) by sigma0^2, as "
            "bundle adjustments such as ISIS jigsaw do; default: the covariance of the "
            "stated sigmas, unscaled (docs/estimation.md says when not to scale)");
