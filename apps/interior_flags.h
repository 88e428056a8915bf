// --estimate_interior, shared by calibrate and adjust (each lists apps/interior_flags.cc
// among its flag files): which interior-orientation parameters may be estimated, each
// only where camera.csv gives it a prior sigma (ba/calib/interior_selection.h).
#ifndef BORESIGHT_APPS_INTERIOR_FLAGS_H_
#define BORESIGHT_APPS_INTERIOR_FLAGS_H_

#include <gflags/gflags.h>

#include <string>

#include "ba/calib/interior_selection.h"

DECLARE_string(estimate_interior);

namespace boresight::app {

// False with *why ("--estimate_interior: expected all, none or ...") on a bad value.
bool InteriorFromFlags(InteriorSelection* selection, std::string* why);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_INTERIOR_FLAGS_H_
