// Reconstruction of the fuzzy observer (see fuzzy_observer.h and docs/fuzzy-observer.md).
// kalman:     K = P G^T (G P G^T + R)^-1, dtheta = K z, P <- Joseph form, R = r^2 I.
// projection: dtheta = lambda G^T (G G^T + eps I)^+ z (pseudo-inverse: G has rank 2).
// Every elementary correction is applied at once; the next equation is evaluated at the
// corrected theta, which is what makes it "fuzzy" rather than a batch solve.
#include "ba/calib/fuzzy_observer.h"

#include <chrono>

#include <Eigen/Dense>

#include "ba/calib/direction_equations.h"

namespace boresight {

bool FuzzyOptions::IsValid(std::string* why) const {
  if (passes < 1) {
    *why = "passes (N_L) must be >= 1, found " + std::to_string(passes);
    return false;
  }
  if (gain == FuzzyGain::kKalman && !(s0_rad > 0.0)) {
    *why = "s0 (initial uncertainty) must be > 0 rad";
    return false;
  }
  if (gain == FuzzyGain::kProjection && !(lambda > 0.0 && lambda < 2.0)) {
    *why = "lambda must lie in (0, 2), found " + std::to_string(lambda);
    return false;
  }
  if (!(eps >= 0.0)) {
    *why = "eps must be >= 0";
    return false;
  }
  return true;
}

namespace {

struct ObserverState {
  Eigen::Vector3d theta = Eigen::Vector3d::Zero();
  Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
};

void Correct(const CalibrationData& data, const Camera& camera, const Sighting& s,
             const FuzzyOptions& options, const Eigen::Vector3i& held,
             ObserverState* state) {
  const DirectionEquation eq = EvaluateDirection(camera, s, state->theta);
  if (options.gain == FuzzyGain::kKalman) {
    const double r = options.r_rad > 0.0 ? options.r_rad : DirectionSigma(*data.set, s);
    const Eigen::Matrix3d rr = r * r * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d s_mat = eq.g * state->p * eq.g.transpose() + rr;
    const Eigen::Matrix3d k = state->p * eq.g.transpose() * s_mat.inverse();
    state->theta += k * eq.z;
    const Eigen::Matrix3d a = Eigen::Matrix3d::Identity() - k * eq.g;
    state->p = a * state->p * a.transpose() + k * rr * k.transpose();
  } else {
    const Eigen::Matrix3d ggt =
        eq.g * eq.g.transpose() + options.eps * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d pinv =
        ggt.completeOrthogonalDecomposition().pseudoInverse();
    Eigen::Vector3d dx = options.lambda * eq.g.transpose() * pinv * eq.z;
    for (int i = 0; i < 3; ++i)
      if (held[i]) dx[i] = 0.0;
    state->theta += dx;
  }
}

}  // namespace

bool SolveFuzzy(const CalibrationData& data, const FuzzyOptions& options,
                CalibrationResult* result, std::string* error) {
  if (!options.IsValid(error)) return false;
  const auto start = std::chrono::steady_clock::now();
  *result = CalibrationResult{};
  result->solver = "fuzzy";
  for (size_t c = 0; c < data.set->cameras.size(); ++c) {
    const std::vector<int>& mine = data.sightings_of_camera[c];
    if (mine.empty()) continue;
    const Camera& camera = data.set->cameras[c];
    ObserverState state;
    const Eigen::Vector3i held = HeldAngles(options.held, static_cast<int>(c));
    // A held angle starts certain (P = 0), so the gain never corrects it.
    state.p = (options.s0_rad * options.s0_rad * (Eigen::Vector3i::Ones() - held).cast<double>())
                  .asDiagonal();
    if (options.loop_order == FuzzyLoopOrder::kSweep) {
      for (int pass = 1; pass <= options.passes; ++pass) {
        for (int index : mine) Correct(data, camera, data.sightings[index], options, held, &state);
        if (options.trace) result->trace.push_back({pass, static_cast<int>(c), state.theta});
      }
    } else {
      // Group the camera's sightings by image, in the order images first appear.
      std::vector<std::vector<int>> by_image;
      std::vector<int> image_of_group;
      for (int index : mine) {
        const int image = data.sightings[index].image;
        size_t g = 0;
        while (g < image_of_group.size() && image_of_group[g] != image) ++g;
        if (g == image_of_group.size()) {
          image_of_group.push_back(image);
          by_image.emplace_back();
        }
        by_image[g].push_back(index);
      }
      for (const std::vector<int>& group : by_image) {
        for (int pass = 1; pass <= options.passes; ++pass) {
          for (int index : group) Correct(data, camera, data.sightings[index], options, held, &state);
          if (options.trace)
            result->trace.push_back({pass, static_cast<int>(c), state.theta});
        }
      }
    }
    CameraCalibration cal;
    cal.camera = static_cast<int>(c);
    cal.theta_rad = state.theta;
    cal.focal_m = camera.focal_m;
    cal.held = held;
    result->cameras.push_back(cal);
  }
  result->iterations = options.passes;
  result->converged = true;
  result->termination = "fixed number of passes N_L = " + std::to_string(options.passes);
  double cost = 0.0;
  for (const CameraCalibration& cal : result->cameras) {
    for (int index : data.sightings_of_camera[cal.camera]) {
      const Sighting& s = data.sightings[index];
      const DirectionEquation eq =
          EvaluateDirection(data.set->cameras[cal.camera], s, cal.theta_rad);
      cost += 0.5 * eq.z.squaredNorm() / std::pow(DirectionSigma(*data.set, s), 2);
    }
  }
  result->final_cost = cost;
  result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                        .count();
  return true;
}

}  // namespace boresight
