// Simulate's output for scenarios that predate the strip options (ScenarioOptions::
// aim_step_m, the rectangular grids), fingerprinted: a 64-bit FNV-1a hash over every
// number (to 12 digits) and id of the set. The constants were recorded from the simulator
// before those options existed (commit b47350b), so new options whose defaults change any
// existing set by one bit fail here.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "ba/sim/paper_scenarios.h"
#include "ba/sim/simulator.h"

namespace boresight {
namespace {

class Fnv {
 public:
  void Add(const void* data, size_t n) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ull;
  }
  // 12 significant digits: what the set's files keep and more, while a last-bit
  // difference of another compiler's libm or optimisation level does not show.
  void Add(double v) {
    char buf[32];
    const int n = std::snprintf(buf, sizeof(buf), "%.12g", v);
    Add(buf, static_cast<size_t>(n));
  }
  void Add(int v) { Add(&v, sizeof(v)); }
  void Add(const std::string& s) { Add(s.data(), s.size()); }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 1469598103934665603ull;
};

uint64_t Fingerprint(const ScenarioOptions& o, uint64_t seed, int run) {
  ImageSet set;
  std::string error;
  EXPECT_TRUE(Simulate(o, seed, run, &set, &error)) << error;
  Fnv f;
  for (const Camera& c : set.cameras) {
    f.Add(c.id);
    f.Add(c.cols);
    f.Add(c.rows);
    f.Add(c.focal_m);
    f.Add(c.cx_px);
    f.Add(c.cy_px);
  }
  for (const Image& i : set.images) {
    f.Add(i.id);
    f.Add(i.t_utc);
    for (int a = 0; a < 3; ++a) f.Add(i.position_m[a]);
    for (int a = 0; a < 4; ++a) f.Add(i.q_attitude.coeffs()[a]);
  }
  for (const Point& p : set.points) {
    f.Add(p.id);
    f.Add(p.lat_deg);
    f.Add(p.lon_deg);
    f.Add(p.h_m);
  }
  for (const Observation& obs : set.observations) {
    f.Add(obs.image_id);
    f.Add(obs.point_id);
    f.Add(obs.col_px);
    f.Add(obs.row_px);
    f.Add(obs.sigma_px);
  }
  if (set.truth) {
    for (const Truth::PointTruth& p : set.truth->points) {
      f.Add(p.lat_deg);
      f.Add(p.lon_deg);
      f.Add(p.h_m);
    }
    for (const Truth::ImageTruth& t : set.truth->images) {
      for (int a = 0; a < 3; ++a) f.Add(t.position_m[a]);
      for (int a = 0; a < 4; ++a) f.Add(t.q_je.coeffs()[a]);
    }
  }
  return f.value();
}

// A marker field with relief and rolls, an object grid off the target, a sensor sized
// to the scene: the layouts and aims the strip options touch.
ScenarioOptions FieldWithObjects() {
  ScenarioOptions o = PaperTable2();
  o.marker_grid_n = 4;
  o.marker_grid_side_m = 6000.0;
  o.marker_relief_m = 300.0;
  o.object_grid_n = 5;
  o.object_grid_side_m = 3000.0;
  o.object_offset_along_m = 500.0;
  o.object_offset_cross_m = -300.0;
  o.rolls_rad.assign(o.pitches_rad.size(), 0.0);
  for (size_t k = 0; k < o.rolls_rad.size(); ++k)
    o.rolls_rad[k] = (k % 2 ? 1.0 : -1.0) * 2.0 * kDegToRad;
  return o;
}

ScenarioOptions ObjectAim() {
  ScenarioOptions o;
  o.n_markers = 0;
  o.object_grid_n = 4;
  o.aim = AimMode::kObject;
  o.aim_object = 7;
  o.pitches_rad = {24.8 * kDegToRad, -25.1 * kDegToRad};
  o.sensor_cols = 3001;
  o.sensor_rows = 1501;
  return o;
}

TEST(SimulatorFingerprintTest, PresentScenariosUnchangedBitForBit) {
  const uint64_t table1 = Fingerprint(PaperTable1(), 1, 0);
  const uint64_t table2 = Fingerprint(PaperTable2(), 7, 3);
  const uint64_t field = Fingerprint(FieldWithObjects(), 2, 1);
  const uint64_t object = Fingerprint(ObjectAim(), 5, 0);
  // Recorded at b47350b (EXPECT_EQ prints the new value when one changes).
  EXPECT_EQ(table1, 0xb983eb760b7bb43aull);
  EXPECT_EQ(table2, 0x7f6636f887178c05ull);
  EXPECT_EQ(field, 0x45a6dfb4fe89abbdull);
  EXPECT_EQ(object, 0x1c85f7d9df32530aull);
}

}  // namespace
}  // namespace boresight
