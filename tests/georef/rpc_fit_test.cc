// The RPC00B fit against closed forms: a mapping that is itself an RPC is recovered
// (coefficients and pixels) from ground points that span its normalisation; the
// calibrated camera of a simulated image is reproduced on pixels and heights not in the
// fit grid (drawn at random, located by the tool's own line of sight) within 0.01 px;
// the 95 % ellipse ring lies on the chi-square contour of its covariance; the height
// range follows the image's points.
#include "ba/georef/rpc_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "ba/geometry/wgs84.h"
#include "ba/georef/ground_shapes.h"
#include "ba/georef/image_rpc.h"
#include "ba/georef/line_of_sight.h"
#include "ba/model/units.h"
#include "ba/stats/error_ellipse.h"
#include "io/geodata_export.h"
#include "io/rpc_io.h"
#include "tests/apps/app_test_util.h"
#include "tests/georef/georef_test_util.h"

namespace boresight::testing {
namespace {

// An RPC with every kind of term and a denominator far from 1 (within 1 +- 0.4 over
// the cube): a genuine ratio, whose coefficients the samples determine (a near-constant
// denominator would leave numerator and denominator a near-common factor free).
RpcModel KnownRpc() {
  RpcModel m;
  m.line_off = 920.0;
  m.samp_off = 1054.0;
  m.line_scale = 920.5;
  m.samp_scale = 1054.5;
  m.lat_off_rad = 50.0 * kDegToRad;
  m.lon_off_rad = 30.0 * kDegToRad;
  m.height_off_m = 100.0;
  m.lat_scale_rad = 0.03 * kDegToRad;
  m.lon_scale_rad = 0.05 * kDegToRad;
  m.height_scale_m = 500.0;
  for (int i = 0; i < 20; ++i) {
    // Decreasing with the term's order (1, 3 first-order, 6 second, 10 third).
    const double size = i == 0 ? 1e-3 : i < 4 ? 1.0 : i < 10 ? 1e-3 : 1e-5;
    m.line_num[i] = size * std::sin(1.0 + i);
    m.samp_num[i] = size * std::cos(2.0 + i);
    m.line_den[i] = i == 0 ? 1.0 : 0.1 * size * std::sin(3.0 + i);
    m.samp_den[i] = i == 0 ? 1.0 : 0.1 * size * std::cos(4.0 + i);
  }
  m.line_num[2] = -1.2;  // line mostly along latitude, sample along longitude
  m.samp_num[1] = 1.1;
  return m;
}

// n^3 ground points on the model's normalisation cube (offset 0: its faces included;
// 0.5: the cell centres), with the model's pixel.
std::vector<RpcSample> CubeSamples(const RpcModel& m, int n, double offset) {
  std::vector<RpcSample> out;
  const int k = offset > 0.0 ? n - 1 : n;
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b)
      for (int c = 0; c < k; ++c) {
        auto u = [&](int i) { return -1.0 + 2.0 * (i + offset) / (n - 1); };
        RpcSample s;
        s.lat_rad = m.lat_off_rad + u(a) * m.lat_scale_rad;
        s.lon_rad = m.lon_off_rad + u(b) * m.lon_scale_rad;
        s.h_m = m.height_off_m + u(c) * m.height_scale_m;
        const Eigen::Vector2d px = m.Pixel(s.lat_rad, s.lon_rad, s.h_m);
        s.col_px = px.x();
        s.row_px = px.y();
        out.push_back(s);
      }
  return out;
}

TEST(RpcFitTest, RecoversAnRpcRepresentableMapping) {
  const RpcModel truth = KnownRpc();
  RpcModel fit;
  std::string error;
  ASSERT_TRUE(FitRpc(CubeSamples(truth, 8, 0.0), 2109, 1841, &fit, &error)) << error;
  // The samples span exactly the truth's cube and image: the same normalisation.
  EXPECT_NEAR(fit.lat_off_rad, truth.lat_off_rad, 1e-15);
  EXPECT_NEAR(fit.lon_scale_rad, truth.lon_scale_rad, 1e-15);
  EXPECT_NEAR(fit.height_off_m, truth.height_off_m, 1e-9);
  EXPECT_EQ(fit.line_off, truth.line_off);
  EXPECT_EQ(fit.samp_scale, truth.samp_scale);
  // Coefficients to 1e-7 (a determined ratio is solved exactly but for rounding); the
  // pixels off the fit points within 1e-6 px.
  for (int i = 0; i < 20; ++i) {
    EXPECT_NEAR(fit.line_num[i], truth.line_num[i], 1e-7) << i;
    EXPECT_NEAR(fit.samp_num[i], truth.samp_num[i], 1e-7) << i;
    EXPECT_NEAR(fit.line_den[i], truth.line_den[i], 1e-7) << i;
    EXPECT_NEAR(fit.samp_den[i], truth.samp_den[i], 1e-7) << i;
  }
  const RpcFitError check = RpcErrorOn(fit, CubeSamples(truth, 8, 0.5));
  EXPECT_EQ(check.n, 7 * 7 * 7);
  EXPECT_LT(check.max_px, 1e-6);
}

TEST(RpcFitTest, RefusesTooFewOrFlatSamples) {
  const RpcModel truth = KnownRpc();
  RpcModel fit;
  std::string error;
  std::vector<RpcSample> few = CubeSamples(truth, 3, 0.0);  // 27 < 39
  EXPECT_FALSE(FitRpc(few, 2109, 1841, &fit, &error));
  EXPECT_EQ(error, "an RPC fit needs at least 39 ground points, found 27");
  std::vector<RpcSample> flat = CubeSamples(truth, 5, 0.0);
  for (RpcSample& s : flat) s.h_m = 0.0;
  EXPECT_FALSE(FitRpc(flat, 2109, 1841, &fit, &error));
  EXPECT_EQ(error,
            "an RPC fit needs ground points spread in latitude, longitude and height");
}

TEST(RpcFitTest, TermsInRpc00bOrder) {
  // P = 2, L = 3, H = 5: 1 L P H LP LH PH L^2 P^2 H^2 PLH L^3 LP^2 LH^2 L^2P P^3 PH^2
  // L^2H P^2H H^3.
  const RpcCoefficients t = RpcTerms(2.0, 3.0, 5.0);
  const RpcCoefficients expected = {1,  3,  2,  5,  6,  15, 10, 9,  4,  25,
                                    30, 27, 12, 75, 18, 8,  50, 45, 20, 125};
  for (int i = 0; i < 20; ++i) EXPECT_EQ(t[i], expected[i]) << i;
}

// The calibrated camera of a simulated image (Table 3: 2 images, objects on a 4 x 4
// grid; the true calibration applied).
TEST(ImageRpcTest, ReproducesTheCameraOffTheFitGrid) {
  const auto c = SimulateGeoref(NoiseFree(Table3()), 21, 0);
  const GeorefContext& context = c->context;
  const ImageSet& set = c->set;
  for (int image = 0; image < static_cast<int>(set.images.size()); ++image) {
    const Eigen::Vector2d range = ImageHeightRanges(set, nullptr, 500.0)[image];
    const double lo = range[0], hi = range[1];
    ImageRpc rpc;
    std::string error;
    ASSERT_TRUE(FitImageRpc(context, image, lo, hi, ImageRpcOptions{}, &rpc, &error))
        << error;
    EXPECT_LT(rpc.check.max_px, 0.01);
    EXPECT_LE(rpc.check.rms_px, rpc.check.max_px);
    // Independent points: pixels and heights at random, located by the line of sight.
    const Camera& camera = set.cameras[set.images[image].camera];
    std::mt19937_64 rng(7 + image);
    std::uniform_real_distribution<double> col(-0.5, camera.cols - 0.5),
        row(-0.5, camera.rows - 0.5), height(lo, hi);
    double worst = 0.0;
    for (int k = 0; k < 500; ++k) {
      const double u = col(rng), v = row(rng), h = height(rng);
      LineOfSight line;
      ASSERT_TRUE(MakePixelLineOfSight(set, context.exposures, context.calibration, image,
                                       u, v, &line, &error))
          << error;
      Eigen::Vector3d p;
      ASSERT_TRUE(IntersectSurface(line, h, &p, &error)) << error;
      // The line of sight's inverse returns the pixel (1e-6 px: Newton on h to 1e-7 m).
      Eigen::Vector2d back;
      ASSERT_TRUE(
          PixelOfPoint(set, context.exposures, context.calibration, image, p, &back));
      EXPECT_NEAR(back.x(), u, 1e-6);
      EXPECT_NEAR(back.y(), v, 1e-6);
      const Geodetic g = GeodeticFromEcef(p);
      const Eigen::Vector2d px = rpc.model.Pixel(g.lat_rad, g.lon_rad, h);
      worst = std::max(worst, (px - Eigen::Vector2d(u, v)).norm());
    }
    EXPECT_LT(worst, 0.01) << "image " << image;
    // The check grid's figure is a fair estimate of it: same order of magnitude.
    EXPECT_LT(worst, 10.0 * rpc.check.max_px + 1e-9);
  }
}

// A fifth-order distortion (k2 r^4, 6 % at the frame's corner) is beyond the RPC's
// cubics: the check grid shows it and the export names the image in a warning.
TEST(ImageRpcTest, AFitAboveTheBoundIsAWarning) {
  auto c = SimulateGeoref(NoiseFree(Table3()), 23, 0);
  GeorefContext& context = c->context;
  const Camera& camera = c->set.cameras[0];
  const double corner = FrameCornerRadius(camera, context.calibration[0].focal_m);
  InteriorOrientation interior = InteriorOf(camera);
  interior.distortion.k2 = 0.06 / std::pow(corner, 4);
  context.calibration[0].interior = interior;
  const std::string dir = MakeTempDir("rpc_warn"), two = MakeTempDir("rpc_warn_two");
  io::RpcExport rpc, rpc_two;
  std::string error;
  ASSERT_TRUE(io::WriteRpcDirectory(context, nullptr, 500.0, "measured", true, 1, dir,
                                    &rpc, &error))
      << error;
  // On two threads (two fixed halves of the images): the same files and warnings, in
  // the same order.
  ASSERT_TRUE(io::WriteRpcDirectory(context, nullptr, 500.0, "measured", true, 2, two,
                                    &rpc_two, &error))
      << error;
  EXPECT_EQ(rpc_two.warnings, rpc.warnings);
  ASSERT_EQ(rpc_two.files, rpc.files);
  for (const std::string& file : rpc.files)
    EXPECT_EQ(ReadFile(two + "/" + file), ReadFile(dir + "/" + file)) << file;
  std::filesystem::remove_all(two);
  ASSERT_EQ(rpc.images.size(), c->set.images.size());
  EXPECT_GT(rpc.images[0].check.max_px, io::kRpcWarnPx);
  ASSERT_EQ(rpc.warnings.size(), c->set.images.size());  // one camera: every image
  EXPECT_NE(rpc.warnings[0].find("image '" + c->set.images[0].id +
                                 "': its RPC misses the camera by "),
            std::string::npos)
      << rpc.warnings[0];
  EXPECT_NE(rpc.warnings[0].find("above 0.01 px"), std::string::npos) << rpc.warnings[0];
  EXPECT_NE(io::RpcReportSection(c->set, rpc).find("Warnings:"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ImageRpcTest, HeightRangeOfTheImagesPoints) {
  const auto c = SimulateGeoref(NoiseFree(JointScenario()), 22, 0);  // with markers
  const ImageSet& set = c->set;
  double lo_expected = INFINITY, hi_expected = -INFINITY;
  for (const Observation& o : set.observations)
    if (o.image == 0 && set.points[o.point].has_position) {
      lo_expected = std::min(lo_expected, set.points[o.point].h_m);
      hi_expected = std::max(hi_expected, set.points[o.point].h_m);
    }
  ASSERT_TRUE(std::isfinite(lo_expected));
  const Eigen::Vector2d range = ImageHeightRanges(set, nullptr, 250.0)[0];
  EXPECT_DOUBLE_EQ(range[0], lo_expected - 250.0);
  EXPECT_DOUBLE_EQ(range[1], hi_expected + 250.0);
  // A located height replaces the catalogue's (an image-0 point raised by 1 km).
  int seen = -1;
  for (const Observation& o : set.observations)
    if (o.image == 0 && seen < 0) seen = o.point;
  std::vector<LocatedPoint> located(1);
  located[0].point = seen;
  located[0].located = true;
  located[0].geodetic.h_m = hi_expected + 1000.0;
  EXPECT_DOUBLE_EQ(ImageHeightRanges(set, &located, 250.0)[0][1], hi_expected + 1250.0);
}

TEST(GroundShapesTest, EllipseRingOnTheChiSquareContour) {
  const Geodetic at{50.0 * kDegToRad, 30.0 * kDegToRad, 120.0};
  const Eigen::Vector3d p = EcefFromGeodetic(at);
  const Eigen::Matrix3d r = EcefFromEnu(at.lat_rad, at.lon_rad);
  Eigen::Matrix3d enu;
  enu << 9.0, 2.0, 0.5, 2.0, 1.0, 0.1, 0.5, 0.1, 4.0;  // m^2
  const std::vector<Geodetic> ring = ErrorEllipseRing(p, r * enu * r.transpose(), 36);
  ASSERT_EQ(ring.size(), 36u);
  const Eigen::Matrix2d inv = enu.topLeftCorner<2, 2>().inverse();
  for (const Geodetic& v : ring) {
    const Eigen::Vector3d d =
        r.transpose() * (EcefFromGeodetic({v.lat_rad, v.lon_rad, at.h_m}) - p);
    // On the 95 % contour x^T C^-1 x = chi2_2(0.95) = -2 ln 0.05 (the ENU plane is
    // tangent: the ellipsoid's curvature over 10 m moves a vertex by ~1e-5 m).
    EXPECT_NEAR(d.head<2>().dot(inv * d.head<2>()), -2.0 * std::log(0.05), 1e-5);
    EXPECT_NEAR(v.h_m, at.h_m, 1e-9);
  }
}

TEST(RpcIoTest, FileStemsAreOneToOneAndStayInTheDirectory) {
  EXPECT_EQ(io::RpcFileStem("I01"), "I01");
  EXPECT_EQ(io::RpcFileStem("pass_2.img-3"), "pass_2.img-3");
  EXPECT_EQ(io::RpcFileStem("a/b"), "a%2Fb");
  EXPECT_EQ(io::RpcFileStem(".."), "%2E.");
  EXPECT_EQ(io::RpcFileStem("50%"), "50%25");
  EXPECT_NE(io::RpcFileStem("a b"), io::RpcFileStem("a_b"));
}

}  // namespace
}  // namespace boresight::testing
