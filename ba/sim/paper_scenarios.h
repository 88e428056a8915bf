// The scenarios of the paper's tables as ScenarioOptions, for tests and benchmarks (the
// command line has the same in data/experiments/table{1..4}.flags): Table 1 is the
// default scenario (two images at +-2.5 deg, two markers 2.8 km apart); Table 2 takes 12
// images from +25 to -25 deg; Tables 3-4 image a 4 x 4 object grid 2 km wide without
// markers, aimed at object O7, from two images at +-2.5 deg (Table 3 row 1) or one at
// 2.5 deg (Table 4).
#ifndef BORESIGHT_BA_SIM_PAPER_SCENARIOS_H_
#define BORESIGHT_BA_SIM_PAPER_SCENARIOS_H_

#include "ba/sim/scenario.h"

namespace boresight {

ScenarioOptions PaperTable1();
ScenarioOptions PaperTable2();
ScenarioOptions PaperTable3();
ScenarioOptions PaperTable4();

}  // namespace boresight

#endif  // BORESIGHT_BA_SIM_PAPER_SCENARIOS_H_
