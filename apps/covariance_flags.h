// --scale_covariance_by_sigma0, shared by calibrate and adjust (each lists
// apps/covariance_flags.cc among its flag files): one switch, applied to the solver's
// result before anything is written (ba/calib/sigma0_scaling.h), so that every output
// (calibration.csv, points.csv, objects.csv, report.md) shows the same scaled figures.
#ifndef BORESIGHT_APPS_COVARIANCE_FLAGS_H_
#define BORESIGHT_APPS_COVARIANCE_FLAGS_H_

#include <gflags/gflags.h>

DECLARE_bool(scale_covariance_by_sigma0);

#endif  // BORESIGHT_APPS_COVARIANCE_FLAGS_H_
