// The simulation scenario as flags, shared by `simulate` and the experiment commands:
// one flag per ScenarioOptions field in flag units (deg, arcsec, arcmin), parsed and
// checked into a ScenarioOptions (an --eop file is read here too).
#ifndef BORESIGHT_APPS_SCENARIO_FLAGS_H_
#define BORESIGHT_APPS_SCENARIO_FLAGS_H_

#include <string>

#include "ba/sim/scenario.h"

namespace boresight::app {

// The scenario the flags describe. False with *why naming the flag for a usage error;
// *bad_data set as well when a file named by a flag (--eop) is unreadable or malformed.
bool ScenarioFromFlags(ScenarioOptions* options, std::string* why, bool* bad_data);

}  // namespace boresight::app

#endif  // BORESIGHT_APPS_SCENARIO_FLAGS_H_
