// BM_CollinearityAnalytic against BM_CollinearityAutoDiff: residual plus every Jacobian
// block of one observation through the ceres::CostFunction interface (one virtual call,
// as Ceres makes it), with the same camera, pose, pixel and parameter values. The
// scene is a 670 km off-nadir view with non-trivial rotations and a distortion, so no
// term is zero. BM_CollinearityPinholeHeld is what a pinhole image set costs: interior
// all zero and held (Ceres asks for no Jacobian of a constant block).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <array>
#include <memory>

#include "ba/geometry/rotation.h"
#include "residuals/collinearity_residual.h"
#include "tests/residuals/collinearity_twin.h"

namespace boresight {
namespace {

constexpr double kArcsec = 4.84813681109536e-6;  // rad

struct Inputs {
  PinholeCamera camera;
  MeasuredPose pose;
  PixelObservation observation;
  Eigen::Vector3d theta{120.0 * kArcsec, -340.0 * kArcsec, 560.0 * kArcsec};
  double focal_rel = 2.5e-3;
  Eigen::Vector3d delta{0.7 * kArcsec, -0.4 * kArcsec, 3.1 * kArcsec};
  Eigen::Vector3d position_correction{1.5, -2.0, 0.7};
  Eigen::Vector3d point;
  // Principal-point shift and a mild distortion, so no distortion term is zero.
  InteriorVector interior =
      (InteriorVector() << 0.8, -1.1, -2e-3, 4e-4, -1e-5, 3e-5, -2e-5).finished();
  std::array<const double*, 6> Blocks() const {
    return {theta.data(),
            &focal_rel,
            interior.data(),
            delta.data(),
            position_correction.data(),
            point.data()};
  }
};

// The camera of the paper (f0 = 1.5633 m, 7 um pixels, 12000 px) looking 690 km down a
// direction off the image centre; the measurement is half a pixel off the prediction.
Inputs MakeInputs() {
  Inputs in;
  in.camera.c_ek_model = ExpRotation(Eigen::Vector3d(0.01, -0.02, 0.03));
  in.camera.focal_m = 1.5633;
  in.camera.pixel_m = 7e-6;
  in.camera.cx_px = in.camera.cy_px = 5999.5;
  in.pose.c_je_measured = ExpRotation(Eigen::Vector3d(0.3, -0.2, 0.5));
  in.pose.position_m = Eigen::Vector3d(3.9e6, 2.3e6, 5.1e6);
  const Eigen::Vector3d dir_k = Eigen::Vector3d(0.012, -0.018, -1.0).normalized();
  in.point =
      in.pose.position_m + in.pose.c_je_measured * (in.camera.c_ek_model * dir_k) * 690e3;
  Eigen::Vector2d pixel;
  ProjectPoint(in.camera, in.pose, in.theta, in.focal_rel, in.interior, in.delta,
               in.position_correction, in.point, &pixel);
  in.observation = {pixel.x() + 0.4, pixel.y() - 0.25, 0.29};
  return in;
}

void EvaluateLoop(benchmark::State& state, const ceres::CostFunction& cost,
                  const Inputs& in, bool interior_held = false) {
  const std::array<const double*, 6> blocks = in.Blocks();
  alignas(32) double residuals[2];
  alignas(32) double j_theta[6], j_focal[2], j_interior[14], j_delta[6], j_position[6],
      j_point[6];
  double* jacobians[6] = {j_theta, j_focal,    interior_held ? nullptr : j_interior,
                          j_delta, j_position, j_point};
  for (auto _ : state) {
    const bool ok = cost.Evaluate(blocks.data(), residuals, jacobians);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(residuals);
    benchmark::DoNotOptimize(jacobians);
    benchmark::ClobberMemory();
  }
  if (!cost.Evaluate(blocks.data(), residuals, jacobians)) state.SkipWithError("behind");
}

void BM_CollinearityAnalytic(benchmark::State& state) {
  const Inputs in = MakeInputs();
  const CollinearityResidual cost(in.camera, in.pose, in.observation);
  EvaluateLoop(state, cost, in);
}
BENCHMARK(BM_CollinearityAnalytic);

void BM_CollinearityPinholeHeld(benchmark::State& state) {
  Inputs in = MakeInputs();
  in.interior.setZero();
  const CollinearityResidual cost(in.camera, in.pose, in.observation);
  EvaluateLoop(state, cost, in, /*interior_held=*/true);
}
BENCHMARK(BM_CollinearityPinholeHeld);

void BM_CollinearityAutoDiff(benchmark::State& state) {
  const Inputs in = MakeInputs();
  const auto cost = testing::MakeTwin(in.camera, in.pose, in.observation);
  EvaluateLoop(state, *cost, in);
}
BENCHMARK(BM_CollinearityAutoDiff);

}  // namespace
}  // namespace boresight
