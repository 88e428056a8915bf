// BuildProblem, MakeSolverOptions and the fit statistics on small hand-made specs:
// residual and free-parameter counts against counts made by hand (and against Ceres' own
// count of the built problem), ProblemSpec::IsValid's refusals with their messages, a
// point behind the camera, PixelResiduals against ProjectPoint and the autodiff twin of
// the collinearity residual, the linear-solver rule with its elimination ordering, the
// theta prior's 3 - held residuals, and sigma0 / chi-square against closed forms.
#include "ba/estimation/estimation_problem.h"

#include <gtest/gtest.h>

#include <ceres/ceres.h>

#include <cmath>
#include <memory>

#include "ba/estimation/fit_statistics.h"
#include "ba/estimation/problem_spec.h"
#include "ba/estimation/solve.h"
#include "residuals/collinearity_residual.h"
#include "tests/residuals/collinearity_twin.h"

namespace boresight {
namespace {

// A camera 622 km above the equator at longitude 0, looking straight down: K's third
// axis (scene -> camera) is ECEF x, so C_JE* has columns (y, z, x). 1 m focal length,
// 10 um pixels: a point 1 km off nadir is 161 px off centre.
constexpr double kEquatorM = 6378137.0;
constexpr double kCameraX = 7000e3;

MeasuredPose DownPose(double y_m = 0.0) {
  MeasuredPose pose;
  pose.c_je_measured.col(0) = Eigen::Vector3d::UnitY();
  pose.c_je_measured.col(1) = Eigen::Vector3d::UnitZ();
  pose.c_je_measured.col(2) = Eigen::Vector3d::UnitX();
  pose.position_m = Eigen::Vector3d(kCameraX, y_m, 0.0);
  return pose;
}

CameraSpec Camera() {
  CameraSpec c;
  c.pinhole.focal_m = 1.0;
  c.pinhole.pixel_m = 1e-5;
  c.pinhole.cx_px = 500.0;
  c.pinhole.cy_px = 400.0;
  return c;
}

ImageSpec Image(const std::string& name, double y_m) {
  ImageSpec im;
  im.name = name;
  im.pose = DownPose(y_m);
  return im;
}

PointSpec Point(const std::string& name, double y_m, double z_m, PointSpec::Kind kind) {
  PointSpec p;
  p.name = name;
  p.position_m = Eigen::Vector3d(kEquatorM, y_m, z_m);
  p.kind = kind;
  if (kind == PointSpec::Kind::kPrior) {
    p.prior_mean_m = p.position_m;
    p.prior_lat_rad = 0.0;
    p.prior_lon_rad = 0.0;
    p.prior_sigma_enu_m = Eigen::Vector3d(1.0, 2.0, 3.0);
  }
  return p;
}

// A measurement of point `point` in (camera, image), with the pixel its position
// projects to at zero corrections, offset by (dc, dr) px.
MeasurementSpec Measure(const ProblemSpec& spec, int camera, int image, int point,
                        int observation, double dc = 0.0, double dr = 0.0) {
  MeasurementSpec m;
  m.camera = camera;
  m.image = image;
  m.point = point;
  m.observation = observation;
  Eigen::Vector2d px;
  EXPECT_TRUE(ProjectPoint(spec.cameras[camera].pinhole, spec.images[image].pose,
                           Eigen::Vector3d::Zero(), 0.0, Eigen::Vector3d::Zero(),
                           Eigen::Vector3d::Zero(), spec.points[point].position_m, &px));
  m.pixel = PixelObservation{px.x() + dc, px.y() + dr, 0.5};
  return m;
}

// Every kind of block once (hand counts in CountsEqualTheHandCount):
//   camera 0: theta free, t3 held, prior on theta; focal with a prior
//   camera 1: theta constant, focal held; camera 2: unused (priors not counted)
//   image 0: attitude and position priors; image 1: attitude only; image 2: both held;
//   image 3: unused
//   points: 0 constant, 1 free, 2 catalogue prior, 3 free with a height prior,
//   4 unused, 5 seen only by an excluded measurement
ProblemSpec CountingSpec() {
  ProblemSpec spec;
  CameraSpec c0 = Camera();
  c0.held = Eigen::Vector3i(0, 0, 1);
  ThetaPrior prior;
  prior.sqrt_information.diagonal() << 1e5, 1e5, 0.0;  // zero row for the held t3
  c0.theta_prior = prior;
  c0.focal_sigma_rel = 1e-3;
  CameraSpec c1 = Camera();
  c1.theta_constant = true;
  CameraSpec c2 = Camera();
  c2.focal_sigma_rel = 1e-3;
  spec.cameras = {c0, c1, c2};
  ImageSpec i0 = Image("img0", 0.0), i1 = Image("img1", 300.0),
            i2 = Image("img2", -300.0), i3 = Image("img3", 0.0);
  i0.attitude_sigma_rad = Eigen::Vector3d(2e-6, 2e-6, 2e-5);
  i0.position_sigma_m = 2.0;
  i1.attitude_sigma_rad = Eigen::Vector3d(2e-6, 2e-6, 2e-5);
  i3.attitude_sigma_rad = Eigen::Vector3d(2e-6, 2e-6, 2e-5);
  i3.position_sigma_m = 2.0;
  spec.images = {i0, i1, i2, i3};
  spec.points = {Point("P0", 0.0, 0.0, PointSpec::Kind::kConstant),
                 Point("P1", 500.0, 200.0, PointSpec::Kind::kFree),
                 Point("P2", -400.0, 300.0, PointSpec::Kind::kPrior),
                 Point("P3", 100.0, -600.0, PointSpec::Kind::kFree),
                 Point("P4", 0.0, 900.0, PointSpec::Kind::kFree),
                 Point("P5", 700.0, 700.0, PointSpec::Kind::kFree)};
  spec.points[3].height = HeightConstraint{0.0, 1.0};
  const int pairs[][3] = {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 2},
                          {1, 2, 3}, {0, 0, 3}, {0, 2, 2}, {0, 0, 5}};
  int o = 0;
  for (const auto& [c, i, k] : pairs)
    spec.measurements.push_back(Measure(spec, c, i, k, o++));
  spec.measurements.back().excluded = true;  // P5's only measurement
  return spec;
}

int CeresFreeColumns(ceres::Problem* problem) {
  std::vector<double*> blocks;
  problem->GetParameterBlocks(&blocks);
  int n = 0;
  for (double* b : blocks)
    if (!problem->IsParameterBlockConstant(b)) n += problem->ParameterBlockTangentSize(b);
  return n;
}

TEST(EstimationProblemTest, CountsEqualTheHandCount) {
  EstimationProblem p;
  std::string error;
  ASSERT_TRUE(BuildProblem(CountingSpec(), &p, &error)) << error;
  // Residuals: 7 measurements x 2, theta prior 3 - 1 held, focal prior of camera 0 (1),
  // image 0's priors (3 + 3), image 1's attitude prior (3), P2's catalogue prior (3),
  // P3's height prior (1). Camera 2 and image 3 are unused: their priors are not built.
  EXPECT_EQ(p.residual_count(), 14 + 2 + 1 + 6 + 3 + 3 + 1);
  // Free: theta of camera 0 (2 of 3), its focal (1), image 0 (6), image 1 (3), the free
  // and prior points P1, P2, P3 (9). P4 and P5 are not in the problem.
  EXPECT_EQ(p.free_parameters(), 2 + 1 + 6 + 3 + 9);
  EXPECT_EQ(p.ReducedColumns(), 2 + 1 + 6 + 3);
  // Ceres' own count: every residual block's rows, less the theta prior's zero row.
  EXPECT_EQ(p.problem()->NumResiduals(), p.residual_count() + 1);
  EXPECT_EQ(CeresFreeColumns(p.problem()), p.free_parameters());
  EXPECT_EQ(p.problem()->NumResidualBlocks(), 7 + 1 + 1 + 2 + 1 + 1 + 1);

  EXPECT_TRUE(p.camera_used(0));
  EXPECT_TRUE(p.camera_used(1));
  EXPECT_FALSE(p.camera_used(2));
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(p.image_used(i)) << i;
  EXPECT_FALSE(p.image_used(3));
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(p.point_used(k)) << k;
  EXPECT_FALSE(p.point_used(4));
  EXPECT_FALSE(p.point_used(5));
  EXPECT_FALSE(p.problem()->HasParameterBlock(p.point(4)));
  EXPECT_FALSE(p.problem()->HasParameterBlock(p.theta(2)));
  EXPECT_FALSE(p.IsFree(p.point(0)));
  EXPECT_TRUE(p.IsFree(p.point(2)));
  EXPECT_FALSE(p.IsFree(p.theta(1)));
  EXPECT_FALSE(p.IsFree(p.focal(1)));
  EXPECT_FALSE(p.IsFree(p.attitude(2)));
  EXPECT_FALSE(p.IsFree(p.position(1)));
  const std::vector<double*> eliminated = p.EliminatedBlocks();
  ASSERT_EQ(eliminated.size(), 3u);
  EXPECT_EQ(eliminated[0], p.point(1));
  EXPECT_EQ(eliminated[1], p.point(2));
  EXPECT_EQ(eliminated[2], p.point(3));
  EXPECT_EQ(p.problem()->ParameterBlockTangentSize(p.theta(0)), 2);
}

// The one-buffer layout of estimation_problem.h: theta | df | delta | dR | P.
TEST(EstimationProblemTest, BlocksLiveInOneBufferInTheDocumentedLayout) {
  EstimationProblem p;
  std::string error;
  ASSERT_TRUE(BuildProblem(CountingSpec(), &p, &error)) << error;
  double* base = p.theta(0);
  EXPECT_EQ(p.theta(2) - base, 6);
  EXPECT_EQ(p.focal(0) - base, 9);
  // theta 3 x 3 | df 3 x 1 | interior 3 x 7 | dt 3 x 1 | delta | dR | P (four images).
  EXPECT_EQ(p.interior(0) - base, 12);
  EXPECT_EQ(p.clock(0) - base, 33);
  EXPECT_EQ(p.attitude(0) - base, 36);
  EXPECT_EQ(p.position(0) - base, 36 + 12);
  EXPECT_EQ(p.point(0) - base, 36 + 24);
  // No clock is estimated, so no dt block is in the problem.
  for (int c = 0; c < 3; ++c) EXPECT_FALSE(p.problem()->HasParameterBlock(p.clock(c)));
  EXPECT_EQ(p.Point(3), CountingSpec().points[3].position_m);
}

// The spec with one field broken, and the message IsValid (and so BuildProblem) gives.
struct Refusal {
  const char* what;
  void (*breaks)(ProblemSpec*);
  const char* message;
};

TEST(EstimationProblemTest, IsValidRefusesEachInconsistencyByName) {
  const Refusal refusals[] = {
      {"camera out of range", [](ProblemSpec* s) { s->measurements[2].camera = 3; },
       "measurement #2 refers to a missing block"},
      {"image out of range", [](ProblemSpec* s) { s->measurements[1].image = -1; },
       "measurement #1 refers to a missing block"},
      {"point out of range", [](ProblemSpec* s) { s->measurements[4].point = 6; },
       "measurement #4 refers to a missing block"},
      {"pixel sigma 0", [](ProblemSpec* s) { s->measurements[3].pixel.sigma_px = 0.0; },
       "measurement #3: its sigma must be > 0"},
      {"pixel sigma NaN", [](ProblemSpec* s) { s->measurements[0].pixel.sigma_px = NAN; },
       "measurement #0: its sigma must be > 0"},
      {"direction sigma 0",
       [](ProblemSpec* s) {
         s->model = MeasurementModel::kDirection;
         for (MeasurementSpec& m : s->measurements) m.direction_sigma_rad = 1e-6;
         s->measurements[5].direction_sigma_rad = 0.0;
       },
       "measurement #5: its sigma must be > 0"},
      {"all angles held",
       [](ProblemSpec* s) {
         s->cameras[1].theta_constant = false;
         s->cameras[1].held.setOnes();
       },
       "all three angles of camera #1 are held: nothing to estimate"},
      {"focal sd 0", [](ProblemSpec* s) { s->cameras[2].focal_sigma_rel = 0.0; },
       "camera #2: the focal prior sd must be > 0"},
      {"focal length < 0", [](ProblemSpec* s) { s->cameras[0].pinhole.focal_m = -1.0; },
       "camera #0: focal length and pixel pitch must be > 0"},
      {"attitude sd 0",
       [](ProblemSpec* s) {
         s->images[1].attitude_sigma_rad = Eigen::Vector3d(1e-6, 0.0, 1e-6);
       },
       "image #1: a prior sd must be > 0"},
      {"position sd < 0", [](ProblemSpec* s) { s->images[3].position_sigma_m = -2.0; },
       "image #3: a prior sd must be > 0"},
      {"catalogue sd 0",
       [](ProblemSpec* s) {
         s->points[2].prior_sigma_enu_m = Eigen::Vector3d(1.0, 1.0, 0.0);
       },
       "P2: the catalogue prior sd must be > 0"},
      {"height sd 0", [](ProblemSpec* s) { s->points[3].height->sigma_m = 0.0; },
       "P3: the height prior sd must be > 0"},
      {"robust scale 0", [](ProblemSpec* s) { s->robust_scale_px = 0.0; },
       "robust_scale_px must be > 0"},
      {"clock sd 0", [](ProblemSpec* s) { s->cameras[1].clock_sigma_s = 0.0; },
       "camera #1: a clock is estimated with a finite start, a prior sd > 0 and the "
       "collinearity model"},
      {"clock start NaN",
       [](ProblemSpec* s) {
         s->cameras[0].clock_sigma_s = 1e-3;
         s->cameras[0].clock_s = NAN;
       },
       "camera #0: a clock is estimated with a finite start, a prior sd > 0 and the "
       "collinearity model"},
      {"clock with the direction model",
       [](ProblemSpec* s) {
         s->model = MeasurementModel::kDirection;
         for (MeasurementSpec& m : s->measurements) m.direction_sigma_rad = 1e-6;
         s->cameras[2].clock_sigma_s = 1e-3;
       },
       "camera #2: a clock is estimated with a finite start, a prior sd > 0 and the "
       "collinearity model"},
  };
  std::string why;
  ASSERT_TRUE(CountingSpec().IsValid(&why)) << why;
  for (const Refusal& r : refusals) {
    ProblemSpec spec = CountingSpec();
    r.breaks(&spec);
    why.clear();
    EXPECT_FALSE(spec.IsValid(&why)) << r.what;
    EXPECT_EQ(why, r.message) << r.what;
    EstimationProblem p;
    std::string error;
    EXPECT_FALSE(BuildProblem(spec, &p, &error)) << r.what;
    EXPECT_EQ(error, r.message) << r.what;
  }
  // A constant theta may have every angle "held": there is nothing to estimate anyway.
  ProblemSpec spec = CountingSpec();
  spec.cameras[1].held.setOnes();
  EXPECT_TRUE(spec.IsValid(&why)) << why;
}

TEST(EstimationProblemTest, RefusesAPointBehindTheCamera) {
  ProblemSpec spec = CountingSpec();
  spec.points[1].position_m.x() = kCameraX + 1000.0;  // above the camera
  EstimationProblem p;
  std::string error;
  EXPECT_FALSE(BuildProblem(spec, &p, &error));
  EXPECT_EQ(error,
            "the initial position of point 'P1' is not in front of the camera of image "
            "'img0'");
  // Excluded, the measurement is never projected: the spec builds.
  spec.measurements[1].excluded = true;
  spec.measurements[2].excluded = true;
  EXPECT_TRUE(BuildProblem(spec, &p, &error)) << error;
}

// With non-zero values in every block: PixelResiduals against ProjectPoint and against
// the collinearity residual's autodiff twin (angle-axis rotations, no shared code), and
// against the problem's own residual vector (measurements first, whitened).
TEST(EstimationProblemTest, PixelResidualsEqualProjections) {
  ProblemSpec spec = CountingSpec();
  spec.cameras[0].theta_rad = Eigen::Vector3d(2e-4, -3e-4, 0.0);
  spec.cameras[0].focal_rel = 2e-3;
  spec.images[0].attitude_rad = Eigen::Vector3d(1e-5, -2e-5, 3e-5);
  spec.images[0].position_m = Eigen::Vector3d(1.5, -2.0, 0.5);
  spec.images[1].attitude_rad = Eigen::Vector3d(-1e-5, 4e-5, -3e-5);
  spec.points[1].position_m += Eigen::Vector3d(3.0, 20.0, -10.0);
  EstimationProblem p;
  std::string error;
  ASSERT_TRUE(BuildProblem(spec, &p, &error)) << error;
  const std::vector<ObservationResidual> residuals = p.PixelResiduals();
  ASSERT_EQ(residuals.size(), spec.measurements.size());
  std::vector<double> whitened;
  double cost = 0.0;
  ASSERT_TRUE(p.problem()->Evaluate(ceres::Problem::EvaluateOptions(), &cost, &whitened,
                                    nullptr, nullptr));
  for (size_t m = 0; m < spec.measurements.size(); ++m) {
    const MeasurementSpec& s = spec.measurements[m];
    const ObservationResidual& r = residuals[m];
    EXPECT_EQ(r.observation, s.observation);
    EXPECT_EQ(r.outlier, s.excluded) << m;
    const CameraSpec& c = spec.cameras[s.camera];
    const ImageSpec& im = spec.images[s.image];
    Eigen::Vector2d px;
    ASSERT_TRUE(ProjectPoint(c.pinhole, im.pose, c.theta_rad, c.focal_rel,
                             im.attitude_rad, im.position_m,
                             spec.points[s.point].position_m, &px));
    // The same function: equal to rounding of the subtraction.
    EXPECT_NEAR(r.res_col_px, px.x() - s.pixel.col_px, 1e-9) << m;
    EXPECT_NEAR(r.res_row_px, px.y() - s.pixel.row_px, 1e-9) << m;
    EXPECT_DOUBLE_EQ(r.norm_res,
                     std::hypot(r.res_col_px, r.res_row_px) / s.pixel.sigma_px);
    // The twin: rotations composed differently, ~1e-10 px on ~300 px coordinates.
    testing::CollinearityTwin twin{c.pinhole, im.pose, s.pixel};
    double twin_r[2];
    const double interior[7] = {0, 0, 0, 0, 0, 0, 0};  // a pinhole: no interior terms
    ASSERT_TRUE(twin(c.theta_rad.data(), &c.focal_rel, interior, im.attitude_rad.data(),
                     im.position_m.data(), spec.points[s.point].position_m.data(),
                     twin_r));
    EXPECT_NEAR(r.res_col_px, twin_r[0] * s.pixel.sigma_px, 1e-8) << m;
    EXPECT_NEAR(r.res_row_px, twin_r[1] * s.pixel.sigma_px, 1e-8) << m;
    if (m < 7) {  // the included measurements' residual blocks come first, in spec order
      EXPECT_NEAR(whitened[2 * m] * s.pixel.sigma_px, r.res_col_px, 1e-9) << m;
      EXPECT_NEAR(whitened[2 * m + 1] * s.pixel.sigma_px, r.res_row_px, 1e-9) << m;
    }
  }
  EXPECT_GT(std::abs(residuals[1].res_col_px), 1.0);  // the moved point and corrections

  // A point moved behind its camera is skipped (it has no projection).
  p.point(1)[0] = kCameraX + 1000.0;
  const std::vector<ObservationResidual> fewer = p.PixelResiduals();
  EXPECT_EQ(fewer.size(), spec.measurements.size() - 2);  // P1 is in measurements 1, 2
  for (const ObservationResidual& r : fewer) {
    EXPECT_NE(r.observation, 1);
    EXPECT_NE(r.observation, 2);
  }
}

bool HasOrdering(const ceres::Solver::Options& so) {
  return so.linear_solver_ordering != nullptr;
}

TEST(EstimationProblemTest, SolverRuleFollowsTheReducedSystemSize) {
  EstimationProblem p;
  std::string error;
  ASSERT_TRUE(BuildProblem(CountingSpec(), &p, &error)) << error;
  const int free = p.free_parameters(), reduced = p.ReducedColumns();  // 21, 12

  SolverSettings settings;  // dense_qr_max_columns 0, dense_schur_max_columns 2000
  ceres::Solver::Options so = MakeSolverOptions(&p, settings);
  EXPECT_EQ(so.linear_solver_type, ceres::DENSE_SCHUR);
  ASSERT_TRUE(HasOrdering(so));
  const ceres::ParameterBlockOrdering& ordering = *so.linear_solver_ordering;
  EXPECT_EQ(ordering.NumGroups(), 2);
  EXPECT_EQ(ordering.GroupSize(0), 3);
  for (double* b : p.EliminatedBlocks()) EXPECT_EQ(ordering.GroupId(b), 0);
  for (double* b : {p.theta(0), p.focal(0), p.attitude(0), p.position(0), p.attitude(1)})
    EXPECT_EQ(ordering.GroupId(b), 1);
  EXPECT_EQ(ordering.NumElements(), p.problem()->NumParameterBlocks());

  settings.dense_qr_max_columns = free;  // the whole problem is small enough
  so = MakeSolverOptions(&p, settings);
  EXPECT_EQ(so.linear_solver_type, ceres::DENSE_QR);
  settings.dense_qr_max_columns = free - 1;
  EXPECT_EQ(MakeSolverOptions(&p, settings).linear_solver_type, ceres::DENSE_SCHUR);

  settings.dense_qr_max_columns = 0;
  settings.dense_schur_max_columns = reduced;  // the boundary is inclusive
  EXPECT_EQ(MakeSolverOptions(&p, settings).linear_solver_type, ceres::DENSE_SCHUR);
  settings.dense_schur_max_columns = reduced - 1;
  so = MakeSolverOptions(&p, settings);
  EXPECT_EQ(so.linear_solver_type, ceres::SPARSE_SCHUR);
  ASSERT_TRUE(HasOrdering(so));
  EXPECT_EQ(so.linear_solver_ordering->GroupId(p.point(1)), 0);

  // The settings reach Ceres.
  settings.max_iterations = 17;
  settings.num_threads = 2;
  so = MakeSolverOptions(&p, settings);
  EXPECT_EQ(so.max_num_iterations, 17);
  EXPECT_EQ(so.num_threads, 2);
  EXPECT_EQ(so.trust_region_strategy_type, ceres::LEVENBERG_MARQUARDT);
  std::string why;
  EXPECT_TRUE(so.IsValid(&why)) << why;

  // Without free points Ceres picks what to eliminate, and every free column counts.
  ProblemSpec held = CountingSpec();
  for (PointSpec& point : held.points) {
    point.kind = PointSpec::Kind::kConstant;
    point.height.reset();
  }
  EstimationProblem q;
  ASSERT_TRUE(BuildProblem(held, &q, &error)) << error;
  ASSERT_TRUE(q.EliminatedBlocks().empty());
  ASSERT_EQ(q.free_parameters(), reduced);
  settings = SolverSettings{};
  so = MakeSolverOptions(&q, settings);
  EXPECT_EQ(so.linear_solver_type, ceres::DENSE_SCHUR);
  EXPECT_FALSE(HasOrdering(so));
  settings.dense_schur_max_columns = reduced - 1;
  EXPECT_EQ(MakeSolverOptions(&q, settings).linear_solver_type, ceres::SPARSE_SCHUR);
}

// The prior W (theta - mean) has three rows, but a held angle's row is zero: it is no
// observation, and the degrees of freedom must not count it.
TEST(EstimationProblemTest, ThetaPriorCountsThreeMinusHeldResiduals) {
  for (int n_held = 0; n_held <= 2; ++n_held) {
    ProblemSpec spec = CountingSpec();
    CameraSpec& c = spec.cameras[0];
    c.held.setZero();
    for (int i = 0; i < n_held; ++i) c.held[2 - i] = 1;
    EstimationProblem without, with;
    std::string error;
    c.theta_prior.reset();
    ASSERT_TRUE(BuildProblem(spec, &without, &error)) << error;
    ThetaPrior prior;
    for (int i = 0; i < 3; ++i) prior.sqrt_information(i, i) = c.held[i] ? 0.0 : 1e5;
    c.theta_prior = prior;
    ASSERT_TRUE(BuildProblem(spec, &with, &error)) << error;
    EXPECT_EQ(with.residual_count() - without.residual_count(), 3 - n_held) << n_held;
    EXPECT_EQ(with.free_parameters(), without.free_parameters()) << n_held;
    EXPECT_EQ(without.free_parameters(), 21 - 2 + (3 - n_held)) << n_held;
    EXPECT_EQ(with.problem()->NumResiduals() - without.problem()->NumResiduals(), 3);
  }
}

// sigma0 = sqrt(2 cost / dof); for 2 degrees of freedom the chi-square CDF is
// 1 - exp(-x / 2), so the two-sided p = 2 min(F, 1 - F) has a closed form, and alpha =
// 0.01 sits at x = -2 ln(0.995) (low side) and x = -2 ln(0.005) (high side).
TEST(FitStatisticsTest, SigmaZeroAndPValueEqualClosedForms) {
  for (double chi2 : {0.003, 0.5, 1.9, 4.0, 12.0}) {
    const FitStatistics f = FitStatisticsOf(chi2 / 2.0, 7, 5);
    EXPECT_EQ(f.degrees_of_freedom, 2);
    ASSERT_TRUE(f.sigma0.has_value());
    EXPECT_NEAR(*f.sigma0, std::sqrt(chi2 / 2.0), 1e-15);
    const double cdf = 1.0 - std::exp(-chi2 / 2.0);
    ASSERT_TRUE(f.chi2_p_value.has_value());
    EXPECT_NEAR(*f.chi2_p_value, 2.0 * std::min(cdf, 1.0 - cdf), 1e-9) << chi2;
  }
  // Larger dof: sigma0 alone.
  const FitStatistics f = FitStatisticsOf(30.0, 80, 20);
  EXPECT_EQ(f.degrees_of_freedom, 60);
  EXPECT_DOUBLE_EQ(*f.sigma0, 1.0);
  // No test without redundancy.
  for (int free : {7, 9}) {
    const FitStatistics none = FitStatisticsOf(1.0, 7, free);
    EXPECT_EQ(none.degrees_of_freedom, 7 - free);
    EXPECT_FALSE(none.sigma0.has_value());
    EXPECT_FALSE(none.chi2_p_value.has_value());
    EXPECT_EQ(ChiSquareVerdict(none), "");
  }
}

TEST(FitStatisticsTest, VerdictOnEachSideOfAlpha) {
  const double high = -2.0 * std::log(0.005), low = -2.0 * std::log(0.995);
  auto verdict = [](double chi2) {
    return ChiSquareVerdict(FitStatisticsOf(chi2 / 2.0, 7, 5));
  };
  EXPECT_EQ(verdict(0.99 * high), "");                 // p = 0.0105
  const std::string too_large = verdict(1.01 * high);  // p = 0.0095
  EXPECT_NE(too_large.find("the fit fails the chi-square test: sigma0 = "),
            std::string::npos)
      << too_large;
  EXPECT_NE(too_large.find("with 2 degrees of freedom"), std::string::npos) << too_large;
  EXPECT_NE(too_large.find("gross errors?"), std::string::npos) << too_large;
  EXPECT_EQ(verdict(1.01 * low), "");                 // p = 0.0101
  const std::string too_small = verdict(0.99 * low);  // p = 0.0099
  EXPECT_NE(too_small.find("fails the chi-square test"), std::string::npos) << too_small;
  EXPECT_NE(too_small.find("the sigmas are too large"), std::string::npos) << too_small;
  // Another alpha moves the boundary.
  EXPECT_EQ(ChiSquareVerdict(FitStatisticsOf(1.01 * high / 2.0, 7, 5), 0.005), "");
  EXPECT_NE(ChiSquareVerdict(FitStatisticsOf(high / 2.0, 7, 5), 0.05), "");
}

// On a solved problem: sigma0 from the core's counts equals sqrt(sum r^2 / (m - n)) over
// Ceres' residual vector, less the theta prior's zero row (which is identically 0).
TEST(FitStatisticsTest, SigmaZeroOfASolvedProblemEqualsTheResidualSum) {
  ProblemSpec spec = CountingSpec();
  // Measurement noise so the fit has a cost: a fixed pattern of +-0.4 px.
  for (size_t m = 0; m < spec.measurements.size(); ++m) {
    spec.measurements[m].pixel.col_px += (m % 2 ? 0.4 : -0.4);
    spec.measurements[m].pixel.row_px += (m % 3 ? -0.3 : 0.3);
  }
  EstimationProblem p;
  std::string error;
  ASSERT_TRUE(BuildProblem(spec, &p, &error)) << error;
  SolveReport report;
  ASSERT_TRUE(SolveProblem(&p, SolverSettings{}, {}, &report, &error)) << error;
  ASSERT_TRUE(report.converged) << report.termination;
  std::vector<double> r;
  double cost = 0.0;
  ASSERT_TRUE(p.problem()->Evaluate(ceres::Problem::EvaluateOptions(), &cost, &r, nullptr,
                                    nullptr));
  double sum = 0.0;
  for (double x : r) sum += x * x;
  const int dof = (static_cast<int>(r.size()) - 1) - CeresFreeColumns(p.problem());
  const FitStatistics f =
      FitStatisticsOf(report.final_cost, p.residual_count(), p.free_parameters());
  EXPECT_EQ(f.degrees_of_freedom, dof);
  ASSERT_TRUE(f.sigma0.has_value());
  EXPECT_NEAR(*f.sigma0, std::sqrt(sum / dof), 1e-12 * *f.sigma0);
  EXPECT_GT(*f.sigma0, 0.01);
}

}  // namespace
}  // namespace boresight
