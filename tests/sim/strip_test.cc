// A strip (ScenarioOptions::aim_step_m) over rectangular object and marker grids: with a
// fixed seed each ground point is seen in the images whose nadir footprint reaches it,
// footprint / step of them inside the strip and down to 3 at the object field's ends;
// markers spread over the strip; the new options' defaults (and their explicit square
// equivalents) leave the set as it was; IsValid names each new field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "ba/sim/campaign.h"
#include "ba/sim/paper_scenarios.h"
#include "ba/sim/simulator.h"

namespace boresight {
namespace {

// The scale script's pass (scripts/scale-sparse.sh) made smaller: n nadir images 600 m
// apart along track, a 2000 x 2000 px sensor at 3 m/px (a 6000 m footprint: 10 steps),
// objects over the strip where at least 3 images see them.
constexpr int kImages = 30;
constexpr double kStepM = 600.0;
constexpr int kCols = 2000;
constexpr double kFootprintM = kCols * 3.0;
// Object field's ends: half a step inside the place where coverage falls below 3
// (the first image's footprint edge plus two steps).
constexpr double kHalfFieldM =
    0.5 * (kImages - 1) * kStepM + 0.5 * kFootprintM - 2.0 * kStepM - 0.5 * kStepM;

ScenarioOptions Strip() {
  ScenarioOptions o;
  o.pitches_rad.assign(kImages, 0.0);
  o.aim = AimMode::kTarget;
  o.aim_step_m = kStepM;
  o.pointing_error_m = 0.0;
  o.sensor_cols = kCols;
  o.sensor_rows = 2000;
  o.n_markers = 0;
  o.marker_grid_n = 10;
  o.marker_grid_rows = 3;
  o.marker_grid_side_m = 2.0 * kHalfFieldM;
  o.marker_grid_cross_m = 5400.0;
  o.object_grid_n = 120;
  o.object_grid_rows = 5;
  o.object_grid_side_m = 2.0 * kHalfFieldM;
  o.object_grid_cross_m = 5400.0;
  return o;
}

struct SimRun {
  ImageSet set;
  SimulationReport report;
};

SimRun Simulated(const ScenarioOptions& o, uint64_t seed = 11) {
  SimRun r;
  std::string error;
  EXPECT_TRUE(Simulate(o, seed, 0, &r.set, &error, &r.report)) << error;
  return r;
}

std::vector<int> Sightings(const ImageSet& set) {
  std::vector<int> n(set.points.size(), 0);
  for (const Observation& obs : set.observations) ++n[obs.point];
  return n;
}

// Along- and across-track offset of truth point j from the target (m).
Eigen::Vector2d TrackOffsetOf(const SimRun& r, size_t j) {
  const TrackFrame& f = r.report.track;
  const Eigen::Vector3d d = r.report.truth.point_position_j[j] - f.origin_j;
  return {d.dot(f.along_j), d.dot(f.cross_j)};
}

// Images whose nadir footprint (kFootprintM along track, centred on the image's aim
// point) holds along-track offset x.
int PredictedSightings(double x) {
  int n = 0;
  for (int k = 0; k < kImages; ++k) {
    const double aim = (k - 0.5 * (kImages - 1)) * kStepM;
    if (std::abs(x - aim) < 0.5 * kFootprintM) ++n;
  }
  return n;
}

TEST(StripTest, ImagesStepAlongTheTrackAtNadir) {
  const SimRun r = Simulated(Strip());
  ASSERT_EQ(r.set.images.size(), static_cast<size_t>(kImages));
  // Ground speed ~6.9 km/s at 670 km: 600 m is ~0.087 s; a fixed spacing, pitch 0.
  const double dt0 = r.report.time_offset_s[1] - r.report.time_offset_s[0];
  EXPECT_NEAR(dt0, 0.087, 0.005);
  for (int k = 0; k < kImages; ++k) {
    EXPECT_NEAR(r.report.pitch_rad[k], 0.0, 1e-5) << k;  // 1 us of flight is 7 mm
    if (k > 0) {
      EXPECT_NEAR(r.report.time_offset_s[k] - r.report.time_offset_s[k - 1], dt0, 2e-5);
    }
  }
  // The centre image's time is the target's (offset 0 at the middle of an even count:
  // the two middle images straddle it).
  EXPECT_NEAR(
      r.report.time_offset_s[kImages / 2] + r.report.time_offset_s[kImages / 2 - 1], 0.0,
      1e-4);
}

TEST(StripTest, EachObjectSeenInTheImagesItsFootprintPredicts) {
  const SimRun r = Simulated(Strip());
  const std::vector<int> seen = Sightings(r.set);
  EXPECT_EQ(r.report.n_behind, 0);
  std::map<int, int> histogram;
  int objects = 0;
  for (size_t j = 0; j < r.set.points.size(); ++j) {
    if (r.set.points[j].role != PointRole::kObject) continue;
    ++objects;
    const Eigen::Vector2d xy = TrackOffsetOf(r, j);
    EXPECT_LE(std::abs(xy.y()), 2700.0 + 1.0);
    // Within one image of the nadir footprint's count: the focal error (0.25 %: 15 m of
    // 6000), the ellipsoid's curvature and the pixel edges move a point near a footprint
    // edge into or out of one image.
    const int predicted = PredictedSightings(xy.x());
    EXPECT_NEAR(seen[j], predicted, 1) << r.set.points[j].id << " at " << xy.x() << " m";
    // Interior points: footprint / step = 10 images, 11 when a footprint edge grazes.
    if (std::abs(xy.x()) < 0.5 * (kImages - 1) * kStepM - 0.5 * kFootprintM) {
      EXPECT_TRUE(seen[j] == 10 || seen[j] == 11) << r.set.points[j].id << " " << seen[j];
    }
    ++histogram[seen[j]];
  }
  EXPECT_EQ(objects, 120 * 5);
  // The stated bounds: 3 at the field's ends, at most 11 inside.
  EXPECT_EQ(histogram.begin()->first, 3);
  EXPECT_LE(histogram.rbegin()->first, 11);
  // Every step of coverage at the ends is there, 3 through 9, on both ends.
  for (int n = 3; n <= 9; ++n) EXPECT_GT(histogram[n], 0) << n;
  // Observations: the histogram's total, each point's sightings in distinct images.
  int total = 0;
  for (const auto& [n, count] : histogram) total += n * count;
  int object_observations = 0;
  for (const Observation& obs : r.set.observations)
    if (r.set.points[obs.point].role == PointRole::kObject) ++object_observations;
  EXPECT_EQ(total, object_observations);
}

TEST(StripTest, MarkersSpreadOverTheStrip) {
  const SimRun r = Simulated(Strip());
  const std::vector<int> seen = Sightings(r.set);
  std::vector<Eigen::Vector2d> markers;
  for (size_t j = 0; j < r.set.points.size(); ++j)
    if (r.set.points[j].role == PointRole::kControl)
      markers.push_back(TrackOffsetOf(r, j));
  ASSERT_EQ(markers.size(), 30u);
  // Column by column: M(c * 3 + row + 1), columns along the whole object field, rows
  // across it.
  const double along_step = 2.0 * kHalfFieldM / 9.0;
  for (int c = 0; c < 10; ++c)
    for (int row = 0; row < 3; ++row) {
      const int j = c * 3 + row;
      char id[8];
      std::snprintf(id, sizeof(id), "M%d", j + 1);
      EXPECT_EQ(r.set.points[j].id, id);
      EXPECT_NEAR(markers[j].x(), -kHalfFieldM + c * along_step, 0.5);
      EXPECT_NEAR(markers[j].y(), -2700.0 + row * 2700.0, 0.5);
      EXPECT_GE(seen[j], 3) << id;
      EXPECT_LE(seen[j], 11) << id;
    }
}

TEST(StripTest, ExplicitSquareGridsAndZeroStepAreTheDefaultSet) {
  // A square grid given with rows and side explicitly, and a zero step, is the default
  // layout bit for bit (simulator_fingerprint_test.cc pins the default to b47350b).
  ScenarioOptions base = PaperTable2();
  base.object_grid_n = 4;
  base.marker_grid_n = 3;
  base.n_markers = 0;
  ScenarioOptions explicit_square = base;
  explicit_square.object_grid_rows = 4;
  explicit_square.object_grid_cross_m = base.object_grid_side_m;
  explicit_square.marker_grid_rows = 3;
  explicit_square.marker_grid_cross_m = base.marker_grid_side_m;
  explicit_square.aim_step_m = 0.0;
  const SimRun a = Simulated(base, 3), b = Simulated(explicit_square, 3);
  ASSERT_EQ(a.set.observations.size(), b.set.observations.size());
  for (size_t i = 0; i < a.set.observations.size(); ++i) {
    EXPECT_EQ(a.set.observations[i].col_px, b.set.observations[i].col_px);
    EXPECT_EQ(a.set.observations[i].row_px, b.set.observations[i].row_px);
  }
  ASSERT_EQ(a.set.points.size(), b.set.points.size());
  for (size_t j = 0; j < a.set.points.size(); ++j) {
    EXPECT_EQ(a.set.points[j].id, b.set.points[j].id);
    EXPECT_EQ(a.report.truth.point_position_j[j], b.report.truth.point_position_j[j]);
  }
  for (size_t k = 0; k < a.set.images.size(); ++k) {
    EXPECT_EQ(a.set.images[k].t_utc, b.set.images[k].t_utc);
    EXPECT_EQ(a.set.images[k].q_attitude.coeffs(), b.set.images[k].q_attitude.coeffs());
  }
  EXPECT_EQ(DescribeScenario(base), DescribeScenario(explicit_square));
}

TEST(StripTest, ACampaignOfStripsKeepsEveryPassSparse) {
  ScenarioOptions o = Strip();
  CampaignOptions c;
  c.passes = 2;
  c.span_days = 1.0;
  ImageSet set;
  std::string error;
  ASSERT_TRUE(SimulateCampaign(o, c, 11, 0, &set, &error)) << error;
  EXPECT_EQ(set.images.size(), 2u * kImages);
  EXPECT_EQ(set.points.size(), 2u * (30 + 600));
  const std::vector<int> seen = Sightings(set);
  for (size_t j = 0; j < set.points.size(); ++j) {
    EXPECT_GE(seen[j], 3) << set.points[j].id;
    EXPECT_LE(seen[j], 11) << set.points[j].id;
  }
  // Each point is seen only by its own pass's images.
  for (const Observation& obs : set.observations)
    EXPECT_EQ(set.images[obs.image].id.substr(0, 4),
              set.points[obs.point].id.substr(0, 4));
}

TEST(StripTest, DescribedInTheScenarioLines) {
  std::string all;
  for (const std::string& line : DescribeScenario(Strip())) all += line + "\n";
  EXPECT_NE(all.find("a strip: moved 600 m along track per image"), std::string::npos)
      << all;
  EXPECT_NE(all.find("10x3 marker grid in"), std::string::npos) << all;
  EXPECT_NE(all.find("120x5 objects in"), std::string::npos) << all;
  EXPECT_NE(all.find("x 5400 m across"), std::string::npos) << all;
}

// Each bad value is refused with the field's name in the reason.
void ExpectRefused(const ScenarioOptions& o, const std::string& field) {
  std::string why;
  EXPECT_FALSE(o.IsValid(&why)) << field;
  EXPECT_EQ(why.rfind(field + ":", 0), 0u) << why;
}

TEST(StripTest, InvalidStripAndGridOptionsNameTheirField) {
  EXPECT_TRUE(Strip().IsValid(nullptr));
  ScenarioOptions o = Strip();
  o.aim_step_m = -1.0;
  ExpectRefused(o, "aim_step_m");
  o.aim_step_m = std::nan("");
  ExpectRefused(o, "aim_step_m");
  o = Strip();
  o.pitches_rad.assign(1000, 0.0);
  o.aim_step_m = 5000.0;  // ends 2497 km from the centre
  ExpectRefused(o, "aim_step_m");
  o = Strip();
  o.sensor_cols = o.sensor_rows = 0;
  ExpectRefused(o, "aim_step_m/sensor_cols");
  o = Strip();
  o.telemetry = true;
  ExpectRefused(o, "telemetry/aim_step_m");
  o = Strip();
  o.object_grid_rows = 1001;
  ExpectRefused(o, "object_grid_rows");
  o.object_grid_rows = -1;
  ExpectRefused(o, "object_grid_rows");
  o = Strip();
  o.object_grid_n = 10001;
  ExpectRefused(o, "object_grid");
  o.object_grid_n = 2000;
  o.object_grid_rows = 1000;
  ExpectRefused(o, "object_grid/object_grid_rows");
  o = Strip();
  o.object_grid_rows = 0;  // a square grid keeps its 100 per side
  ExpectRefused(o, "object_grid");
  o = Strip();
  o.object_grid_cross_m = -5.0;
  ExpectRefused(o, "object_grid_cross_m");
  o.object_grid_cross_m = 300e3;
  ExpectRefused(o, "object_grid_cross_m");
  o = Strip();
  o.marker_grid_rows = 41;
  ExpectRefused(o, "marker_grid_rows");
  o = Strip();
  o.marker_grid_cross_m = std::nan("");
  ExpectRefused(o, "marker_grid_cross_m");
}

}  // namespace
}  // namespace boresight
