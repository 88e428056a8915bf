// Gauss-Newton on equation (1): theta <- theta + (sum G^T W G)^-1 sum G^T W z, with G
// the exact -dz/dtheta at the current theta (each sighting gives rank 2 of 3). The
// paper's "iteration" recomputes every e_J* from the corrected C_EK; so does this.
#include "ba/calib/reference_solvers.h"

#include <chrono>

#include <Eigen/Dense>

#include "ba/calib/direction_equations.h"

namespace boresight {

bool IteratedOptions::IsValid(std::string* why) const {
  if (iterations < 1) {
    *why = "iterations (N_L) must be >= 1, found " + std::to_string(iterations);
    return false;
  }
  for (const Eigen::Vector3i& h : held) {
    if (h.sum() == 3) {
      *why = "all three angles of a camera are held: nothing to estimate";
      return false;
    }
  }
  return true;
}

namespace {

// Normal equations of one camera's sightings at theta, and the cost 1/2 sum |z/s|^2.
double NormalEquations(const CalibrationData& data, int camera,
                       const Eigen::Vector3d& theta, Eigen::Matrix3d* n, Eigen::Vector3d* b) {
  n->setZero();
  b->setZero();
  double cost = 0.0;
  const Camera& cam = data.set->cameras[camera];
  for (int index : data.sightings_of_camera[camera]) {
    const Sighting& s = data.sightings[index];
    const DirectionEquation eq = EvaluateDirection(cam, s, theta);
    const double w = 1.0 / std::pow(DirectionSigma(*data.set, s), 2);
    *n += w * eq.g.transpose() * eq.g;
    *b += w * eq.g.transpose() * eq.z;
    cost += 0.5 * w * eq.z.squaredNorm();
  }
  return cost;
}

// Solves n x = b over the free angles only (held angles get 0).
Eigen::Vector3d SolveFree(const Eigen::Matrix3d& n, const Eigen::Vector3d& b,
                          const Eigen::Vector3i& held) {
  int free_count = 0;
  int index[3];
  for (int i = 0; i < 3; ++i)
    if (!held[i]) index[free_count++] = i;
  Eigen::MatrixXd nf(free_count, free_count);
  Eigen::VectorXd bf(free_count);
  for (int i = 0; i < free_count; ++i) {
    bf[i] = b[index[i]];
    for (int j = 0; j < free_count; ++j) nf(i, j) = n(index[i], index[j]);
  }
  const Eigen::VectorXd xf = nf.ldlt().solve(bf);
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int i = 0; i < free_count; ++i) x[index[i]] = xf[i];
  return x;
}

}  // namespace

bool SolveIterated(const CalibrationData& data, const IteratedOptions& options,
                   CalibrationResult* result, std::string* error) {
  if (!options.IsValid(error)) return false;
  const auto start = std::chrono::steady_clock::now();
  *result = CalibrationResult{};
  result->solver = options.iterations == 1 ? "linear" : "iterated";
  double total_cost = 0.0;
  for (size_t c = 0; c < data.set->cameras.size(); ++c) {
    const int camera = static_cast<int>(c);
    if (data.sightings_of_camera[c].empty()) continue;
    Eigen::Vector3d theta = Eigen::Vector3d::Zero();
    Eigen::Matrix3d n;
    Eigen::Vector3d b;
    for (int it = 0; it < options.iterations; ++it) {
      NormalEquations(data, camera, theta, &n, &b);
      theta += SolveFree(n, b, HeldAngles(options.held, camera));
      if (options.trace) result->trace.push_back({it + 1, camera, theta});
    }
    total_cost += NormalEquations(data, camera, theta, &n, &b);
    CameraCalibration cal;
    cal.camera = camera;
    cal.theta_rad = theta;
    cal.held = HeldAngles(options.held, camera);
    cal.focal_m = data.set->cameras[c].focal_m;
    result->cameras.push_back(cal);
  }
  result->iterations = options.iterations;
  result->final_cost = total_cost;
  result->converged = true;  // a fixed number of steps by definition (the paper's N_L)
  result->termination = "fixed number of iterations N_L = " +
                        std::to_string(options.iterations);
  result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                        .count();
  return true;
}

}  // namespace boresight
