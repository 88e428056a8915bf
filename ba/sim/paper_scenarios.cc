#include "ba/sim/paper_scenarios.h"

#include "ba/model/units.h"

namespace boresight {

ScenarioOptions PaperTable1() { return ScenarioOptions{}; }

ScenarioOptions PaperTable2() {
  ScenarioOptions o;
  o.pitches_rad.clear();
  for (int i = 0; i < 12; ++i) o.pitches_rad.push_back((25.0 - 50.0 * i / 11.0) * kDegToRad);
  return o;
}

ScenarioOptions PaperTable3() {
  ScenarioOptions o;
  o.n_markers = 0;
  o.object_grid_n = 4;
  o.object_grid_side_m = 2000.0;
  o.aim = AimMode::kObject;
  o.aim_object = 7;
  o.pitches_rad = {2.5 * kDegToRad, -2.5 * kDegToRad};
  return o;
}

ScenarioOptions PaperTable4() {
  ScenarioOptions o = PaperTable3();
  o.pitches_rad = {2.5 * kDegToRad};
  return o;
}

}  // namespace boresight
