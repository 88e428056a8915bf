// The robust-loss and outlier-rejection flags, shared by calibrate, experiment and adjust
// (each lists apps/robust_flags.cc among its flag files): the same words mean the same
// thing in every command.
#ifndef BORESIGHT_APPS_ROBUST_FLAGS_H_
#define BORESIGHT_APPS_ROBUST_FLAGS_H_

#include <gflags/gflags.h>

#include <string>

#include "ba/estimation/problem_spec.h"

DECLARE_string(robust);
DECLARE_double(robust_scale_px);
DECLARE_double(reject_sigma);

namespace boresight::app {

// False with *why ("--robust: expected none|huber|cauchy, found 'x'") on a bad value.
bool RobustFromFlags(RobustLoss* loss, double* scale_px, double* reject_sigma,
                     std::string* why);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_ROBUST_FLAGS_H_
