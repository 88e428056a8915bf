// Geo-referencing on simulated sets with the true calibration: noise-free recovery from
// two images and from one image on the ellipsoid, convergence from 100 km off (Ceres,
// and the paper's fuzzy observer, whose eq. (4) sign a test decides), the 40 m height
// bias, terrain heights, and check points that change nothing.
#include "ba/georef/georef.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "ba/geometry/wgs84.h"
#include "ba/georef/line_of_sight.h"
#include "ba/georef/locate.h"
#include "tests/georef/georef_test_util.h"

namespace boresight::testing {
namespace {

// Error of every located object against the truth, m (largest).
double LargestError(const GeorefCase& c, const GeorefResult& r) {
  double worst = 0.0;
  for (const LocatedPoint& p : r.points) {
    EXPECT_TRUE(p.located) << c.set.points[p.point].id << ": " << p.note;
    worst =
        std::max(worst, (p.position_m - c.report.truth.point_position_j[p.point]).norm());
  }
  return worst;
}

TEST(GeorefTest, NoiseFreeTwoImagesRecoverObjectsWithinOneMillimetre) {
  const auto c = SimulateGeoref(NoiseFree(Table3()), 11, 0);
  GeorefOptions options;
  GeorefResult r;
  std::string error;
  ASSERT_TRUE(RunGeoref(c->context, options, &r, &error)) << error;
  ASSERT_EQ(r.points.size(), 16u);
  for (const LocatedPoint& p : r.points) {
    EXPECT_EQ(p.method, "multi");
    EXPECT_EQ(p.n_images, 2);
    // +-2.5 deg pitch: the lines converge at ~5.3 deg (the Earth's curvature adds a bit).
    EXPECT_NEAR(p.convergence_rad * kRadToDeg, 5.3, 0.5);
    EXPECT_FALSE(p.near_parallel);
    ASSERT_TRUE(p.covariance_m2.has_value());
    // The initial intersection (eq. 2) alone is exact for consistent data.
    EXPECT_LT((p.initial_m - c->report.truth.point_position_j[p.point]).norm(), 1e-3);
  }
  EXPECT_LT(LargestError(*c, r), 1e-3);
}

TEST(GeorefTest, NoiseFreeSingleImageOnTheEllipsoidWithinOneMillimetre) {
  const auto c = SimulateGeoref(NoiseFree(Table4()), 12, 0);
  for (SingleSolver solver : {SingleSolver::kCeres, SingleSolver::kClosedForm}) {
    GeorefOptions options;
    options.single_solver = solver;
    GeorefResult r;
    std::string error;
    ASSERT_TRUE(RunGeoref(c->context, options, &r, &error)) << error;
    for (const LocatedPoint& p : r.points) {
      EXPECT_EQ(p.method, "single");
      ASSERT_TRUE(p.height_used_m.has_value());
      EXPECT_EQ(*p.height_used_m, 0.0);
      EXPECT_LT(std::fabs(p.geodetic.h_m), 1e-6);
      ASSERT_TRUE(p.covariance_m2.has_value());
    }
    EXPECT_LT(LargestError(*c, r), 1e-3) << SingleSolverName(solver);
  }
}

// A start 100 km east and 5 km up of the truth, in the point's ENU frame.
Eigen::Vector3d FarStart(const Eigen::Vector3d& truth) {
  const Geodetic g = GeodeticFromEcef(truth);
  return truth + EcefFromEnu(g.lat_rad, g.lon_rad) * Eigen::Vector3d(100e3, 20e3, 5e3);
}

TEST(GeorefTest, CeresConvergesFrom100KmInAHandfulOfIterations) {
  const auto c = SimulateGeoref(NoiseFree(Table4()), 13, 0);
  const ImageSet& set = c->set;
  int worst_iterations = 0;
  for (size_t i = 0; i < set.observations.size(); ++i) {
    const int k = set.observations[i].point;
    const Eigen::Vector3d truth = c->report.truth.point_position_j[k];
    PointSolution s;
    std::string error;
    ASSERT_TRUE(LocatePoint(c->context, {static_cast<int>(i)}, HeightConstraint{0.0, 1.0},
                            FarStart(truth), LocateOptions{}, &s, &error))
        << error;
    EXPECT_LE(s.iterations, 10) << set.points[k].id;
    worst_iterations = std::max(worst_iterations, s.iterations);
    EXPECT_LT((s.position_m - truth).norm(), 1e-3) << set.points[k].id;
  }
  std::cout << "ceres from 100 km off: at most " << worst_iterations << " iterations\n";
}

TEST(GeorefTest, FuzzyObserverReachesTheClosedFormWithTheDerivedSignOfEquation4) {
  const auto c = SimulateGeoref(NoiseFree(Table4()), 14, 0);
  const int obs = 0;
  LineOfSight line;
  std::string error;
  ASSERT_TRUE(
      MakeLineOfSight(c->set, c->context.exposures, c->context.calibration, obs, &line, &error))
      << error;
  Eigen::Vector3d closed;
  ASSERT_TRUE(IntersectSurface(line, 0.0, &closed, &error)) << error;
  const Eigen::Vector3d start = FarStart(closed);

  // Derived sign, e°^T dr = s - a: converges; the error falls like 1/N_L (the gain of
  // a recursive estimator whose P is carried over), so 1 cm from 100 km needs ~1e5
  // passes, the order of the paper's 50,000.
  FuzzySingleOptions options;
  double previous = 1e300;
  for (int passes : {10, 1000, 200000}) {
    options.passes = passes;
    FuzzySingleResult r;
    ASSERT_TRUE(FuzzySingleImage(line, 0.0, start, options, &r, &error)) << error;
    const double d = (r.point_m - closed).norm();
    EXPECT_LT(d, previous) << passes;
    previous = d;
  }
  EXPECT_LT(previous, 0.01);

  // The printed sign, e°^T dr = a - s, with r* = r + dr: it pushes the estimate away
  // from the ellipsoid instead of onto it.
  options.printed_sign = true;
  options.passes = 1000;
  FuzzySingleResult r;
  const bool ok = FuzzySingleImage(line, 0.0, start, options, &r, &error);
  std::cout << "fuzzy, derived sign, 200000 passes: " << previous * 1e3
            << " mm from the closed form; printed sign: "
            << (ok ? std::to_string((r.point_m - closed).norm()) + " m off" : error)
            << "\n";
  if (ok) {
    EXPECT_GT((r.point_m - closed).norm(), 1e3);
  }
}

TEST(GeorefTest, ObjectsFortyMetresUpBiasedExactlyAsTheGeometryPredicts) {
  ScenarioOptions o = NoiseFree(Table4());
  o.object_h_m = 40.0;
  auto c = SimulateGeoref(o, 15, 0);
  // The height source "points": each object's true height in points.csv.
  for (size_t k = 0; k < c->set.points.size(); ++k) {
    const Geodetic g = GeodeticFromEcef(c->report.truth.point_position_j[k]);
    Point& p = c->set.points[k];
    p.has_position = true;
    p.lat_deg = g.lat_rad * kRadToDeg + 0.01;  // a rough position: only h_m is used
    p.lon_deg = g.lon_rad * kRadToDeg;
    p.h_m = 40.0;
    p.sigma_u_m = 0.5;
  }
  GeorefOptions known;
  known.height.kind = HeightSourceKind::kPoints;
  GeorefResult r;
  std::string error;
  ASSERT_TRUE(RunGeoref(c->context, known, &r, &error)) << error;
  for (const LocatedPoint& p : r.points) {
    EXPECT_EQ(*p.height_used_m, 40.0);
    EXPECT_EQ(*p.height_sigma_m, 0.5);
    EXPECT_LT((p.position_m - c->report.truth.point_position_j[p.point]).norm(), 0.1);
  }
  GeorefOptions bare;  // the ellipsoid, h = 0
  ASSERT_TRUE(RunGeoref(c->context, bare, &r, &error)) << error;
  for (const LocatedPoint& p : r.points) {
    const Eigen::Vector3d truth = c->report.truth.point_position_j[p.point];
    LineOfSight line;
    ASSERT_TRUE(MakeLineOfSight(c->set, c->context.exposures, c->context.calibration, [&] {
      for (size_t i = 0; i < c->set.observations.size(); ++i)
        if (c->set.observations[i].point == p.point) return static_cast<int>(i);
      return -1;
    }(), &line, &error)) << error;
    // 40 m down the line of sight, projected: t = 40 / (up . d) along d.
    const Geodetic g = GeodeticFromEcef(truth);
    const Eigen::Vector3d up = EcefFromEnu(g.lat_rad, g.lon_rad).col(2);
    const Eigen::Vector3d predicted = line.direction * (40.0 / -up.dot(line.direction));
    const Eigen::Vector3d bias = p.position_m - truth;
    EXPECT_LT((bias - predicted).norm(), 0.01 * predicted.norm())
        << c->set.points[p.point].id << " bias " << bias.norm() << " predicted "
        << predicted.norm();
  }
}

TEST(GeorefTest, TerrainHeightsAreUsedAndOutsideTheGridIsAnError) {
  ScenarioOptions o = NoiseFree(Table4());
  o.object_h_m = 40.0;
  const auto c = SimulateGeoref(o, 16, 0);
  // A flat 40 m grid around the target: the terrain source must remove the bias.
  TerrainGrid grid;
  grid.lat0_rad = 49.9 * kDegToRad;
  grid.lon0_rad = 29.9 * kDegToRad;
  grid.dlat_rad = grid.dlon_rad = 0.05 * kDegToRad;
  grid.n_lat = grid.n_lon = 5;
  grid.heights_m.assign(25, 40.0);
  GeorefOptions options;
  options.height.kind = HeightSourceKind::kTerrain;
  options.height.terrain = &grid;
  GeorefResult r;
  std::string error;
  ASSERT_TRUE(RunGeoref(c->context, options, &r, &error)) << error;
  for (const LocatedPoint& p : r.points) {
    EXPECT_NEAR(*p.height_used_m, 40.0, 1e-9);
    EXPECT_LT((p.position_m - c->report.truth.point_position_j[p.point]).norm(), 1e-3);
  }
  grid.lat0_rad = 10.0 * kDegToRad;
  EXPECT_FALSE(RunGeoref(c->context, options, &r, &error));
  EXPECT_NE(error.find("outside the terrain grid"), std::string::npos) << error;
}

TEST(GeorefTest, TerrainBilinearInterpolation) {
  TerrainGrid grid;
  grid.lat0_rad = 0.0;
  grid.lon0_rad = 0.0;
  grid.dlat_rad = grid.dlon_rad = 1.0 * kDegToRad;
  grid.n_lat = grid.n_lon = 2;
  grid.heights_m = {0.0, 10.0, 20.0, 30.0};  // h = 10 lon_deg + 20 lat_deg
  double h = 0.0;
  std::string error;
  ASSERT_TRUE(grid.HeightAt(0.25 * kDegToRad, 0.5 * kDegToRad, &h, &error));
  EXPECT_NEAR(h, 10.0, 1e-12);
  ASSERT_TRUE(grid.HeightAt(1.0 * kDegToRad, 1.0 * kDegToRad, &h, &error));  // corner
  EXPECT_NEAR(h, 30.0, 1e-12);
  EXPECT_FALSE(grid.HeightAt(1.1 * kDegToRad, 0.5 * kDegToRad, &h, &error));
  EXPECT_NE(error.find("outside the terrain grid"), std::string::npos);
}

TEST(GeorefTest, NearParallelLinesAreReportedAndFallBackToTheHeightSource) {
  const auto c = SimulateGeoref(NoiseFree(Table3()), 17, 0);
  GeorefOptions options;
  options.min_convergence_rad = 10.0 * kDegToRad;  // every pair is "near-parallel" now
  GeorefResult r;
  std::string error;
  ASSERT_TRUE(RunGeoref(c->context, options, &r, &error)) << error;
  int warned = 0;
  for (const std::string& w : r.warnings)
    warned += w.find("near-parallel") != std::string::npos;
  EXPECT_EQ(warned, 16);
  for (const LocatedPoint& p : r.points) {
    EXPECT_TRUE(p.near_parallel);
    EXPECT_EQ(p.method, "single");  // auto: the height source takes over
  }
  options.method = GeorefMethod::kMulti;  // forced: still intersected, still flagged
  ASSERT_TRUE(RunGeoref(c->context, options, &r, &error)) << error;
  for (const LocatedPoint& p : r.points) EXPECT_EQ(p.method, "multi");
}

TEST(GeorefTest, CheckPointsAreLocatedAndChangeNothing) {
  ScenarioOptions o = Table3();
  o.check_points = {{300.0, -200.0, 0.0}, {-500.0, 400.0, 0.0}};
  const auto c = SimulateGeoref(o, 18, 0);
  GeorefOptions options;
  GeorefResult with;
  std::string error;
  ASSERT_TRUE(RunGeoref(c->context, options, &with, &error)) << error;
  EXPECT_EQ(with.checks.n, 2);
  EXPECT_GT(with.checks.ce90_m, 0.0);

  // The same set without the check points and their observations.
  ImageSet reduced = c->set;
  std::vector<Point> points;
  for (const Point& p : reduced.points)
    if (p.role != PointRole::kCheck) points.push_back(p);
  reduced.points = points;
  std::vector<Observation> obs;
  for (Observation o2 : reduced.observations) {
    o2.point = reduced.PointIndex(o2.point_id);
    if (o2.point >= 0) obs.push_back(o2);
  }
  reduced.observations = obs;
  GeorefContext rc;
  ASSERT_TRUE(MakeGeorefContext(reduced, c->context.calibration, &rc, &error)) << error;
  GeorefResult without;
  ASSERT_TRUE(RunGeoref(rc, options, &without, &error)) << error;
  std::vector<const LocatedPoint*> objects;
  for (const LocatedPoint& p : with.points)
    if (c->set.points[p.point].role == PointRole::kObject) objects.push_back(&p);
  ASSERT_EQ(objects.size(), without.points.size());
  for (size_t i = 0; i < objects.size(); ++i)
    EXPECT_EQ(objects[i]->position_m, without.points[i].position_m);
}

}  // namespace
}  // namespace boresight::testing
