// --allow_unconverged (see convergence_flags.h).
#include "apps/convergence_flags.h"

DEFINE_bool(allow_unconverged, false,
            "write the results even when Ceres stops without converging (exit 0, with a "
            "warning on stderr and in report.md); default: report the termination and exit 1 "
            "without output");
