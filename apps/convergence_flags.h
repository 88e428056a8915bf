// --allow_unconverged, shared by calibrate and adjust (each lists
// apps/convergence_flags.cc among its flag files): one policy for a solve that stops
// without converging. By default it is refused (exit 1, no output); with the flag the
// results are written and the command says on stderr, and report.md says, that they did
// not converge.
#ifndef BORESIGHT_APPS_CONVERGENCE_FLAGS_H_
#define BORESIGHT_APPS_CONVERGENCE_FLAGS_H_

#include <gflags/gflags.h>

DECLARE_bool(allow_unconverged);

#endif  // BORESIGHT_APPS_CONVERGENCE_FLAGS_H_
