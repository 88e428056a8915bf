// The terms' information and the named undetermined term (see
// theta_model_observability.h).
#include "ba/calib/theta_model_observability.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "ba/calib/calibration_result.h"
#include "ba/calib/problem_terms.h"
#include "ba/model/units.h"

namespace boresight {
namespace {

const char* kAngleName[3] = {"t1", "t2", "t3"};

}  // namespace

std::vector<ThetaModelObservability> AnalyseThetaModelObservability(
    const CalibrationData& data, const ThetaModel& model,
    const std::vector<Eigen::Vector3i>& held, double max_condition, double max_sd_rad) {
  std::vector<ThetaModelObservability> out;
  std::vector<std::string> names = model.TermNames();
  names.insert(names.begin(), "theta0");
  const int width = 3 * static_cast<int>(names.size());
  for (size_t c = 0; c < data.set->cameras.size(); ++c) {
    if (data.sightings_of_camera[c].empty()) continue;
    const Eigen::Vector3i h = HeldAngles(held, static_cast<int>(c));
    ThetaModelObservability o;
    o.camera = static_cast<int>(c);
    o.information = Eigen::MatrixXd::Zero(width, width);
    double day_min = 1e300, day_max = -1e300;
    std::vector<double> us;
    std::set<int> images;
    for (int index : data.sightings_of_camera[c]) {
      const Sighting& s = data.sightings[index];
      Eigen::Matrix<double, 2, 3> j;
      if (!CollinearityJacobianTheta(data, s, Eigen::Vector3d::Zero(), &j)) continue;
      const OrbitPhase& phase = data.phases[s.image];
      const std::vector<double> basis = model.Basis(phase.days, phase.u_rad);
      Eigen::MatrixXd jb(2, width);
      jb.leftCols<3>() = j;
      for (size_t k = 0; k < basis.size(); ++k)
        jb.middleCols<3>(3 * (k + 1)) = basis[k] * j;
      o.information += jb.transpose() * jb;
      if (images.insert(s.image).second) {
        day_min = std::min(day_min, phase.days);
        day_max = std::max(day_max, phase.days);
        if (phase.has_u) us.push_back(phase.u_rad);
      }
    }
    o.days_span = images.empty() ? 0.0 : day_max - day_min;
    std::sort(us.begin(), us.end());
    if (!us.empty()) {
      o.u_min_rad = us.front();
      o.u_max_rad = us.back();
      o.distinct_u = 1;
      for (size_t k = 1; k < us.size(); ++k)
        if (us[k] - us[k - 1] > 1.0 * kDegToRad) ++o.distinct_u;
    }
    // Held angles leave every term: their rows and columns are dropped.
    std::vector<int> keep;
    for (int col = 0; col < width; ++col)
      if (!h[col % 3]) keep.push_back(col);
    const int n = static_cast<int>(keep.size());
    Eigen::MatrixXd info(n, n);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) info(a, b) = o.information(keep[a], keep[b]);
    o.sd = Eigen::VectorXd::Zero(width);
    Eigen::VectorXd scale(n);
    for (int a = 0; a < n; ++a)
      scale[a] = info(a, a) > 0.0 ? 1.0 / std::sqrt(info(a, a)) : 0.0;
    const Eigen::MatrixXd scaled = scale.asDiagonal() * info * scale.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
    const Eigen::VectorXd lambda = eig.eigenvalues();  // ascending
    const double top = lambda[n - 1];
    o.scaled_condition =
        lambda[0] > 0.0 ? top / lambda[0] : std::numeric_limits<double>::infinity();
    const bool degenerate = !(lambda[0] > top / max_condition) || scale.minCoeff() == 0.0;
    if (model.drift && o.days_span < kMinDriftDays) {
      char buf[300];
      std::snprintf(
          buf, sizeof(buf),
          "camera '%s': --theta_model=%s: term 'rate_per_day' is not determined by "
          "the data: expected sighting images spanning %.0f day or more (within a "
          "day a rate cannot be told from the orbit-periodic terms), found %.4f days",
          data.set->cameras[c].id.c_str(), ThetaModelName(model).c_str(), kMinDriftDays,
          o.days_span);
      o.diagnostic = buf;
    }
    if (degenerate) {
      int dominant = 0;
      eig.eigenvectors().col(0).cwiseAbs().maxCoeff(&dominant);
      if (scale.minCoeff() == 0.0) scale.cwiseAbs().minCoeff(&dominant);
      const int col = keep[dominant];
      const std::string& term = names[col / 3];
      char buf[400];
      std::snprintf(
          buf, sizeof(buf),
          "camera '%s': --theta_model=%s: term '%s' (%s) is not determined by the "
          "data: expected a scaled information condition below %.3g, found %.3g "
          "(the sighting images span %.4f days and arguments of latitude %.2f to "
          "%.2f deg, %d distinct values over 1 deg apart)",
          data.set->cameras[c].id.c_str(), ThetaModelName(model).c_str(), term.c_str(),
          kAngleName[col % 3], max_condition, o.scaled_condition, o.days_span,
          o.u_min_rad * kRadToDeg, o.u_max_rad * kRadToDeg, o.distinct_u);
      o.diagnostic = buf;
      for (int col2 = 0; col2 < width; ++col2)
        o.sd[col2] = h[col2 % 3] ? 0.0 : std::numeric_limits<double>::infinity();
    } else {
      const Eigen::MatrixXd cov = scale.asDiagonal() * eig.eigenvectors() *
                                  lambda.cwiseInverse().asDiagonal() *
                                  eig.eigenvectors().transpose() * scale.asDiagonal();
      for (int a = 0; a < n; ++a) o.sd[keep[a]] = std::sqrt(cov(a, a));
      // The largest effect over the campaign beyond max_sd_rad names the term; theta0
      // only when no further term is beyond it (theta0's sd grows with a term it cannot
      // be told from, and the term is the cause).
      int worst = -1;
      double worst_effect = max_sd_rad;
      auto largest = [&](int from, int to) {
        for (int k = from; k < to; ++k) {
          const double effect =
              o.sd[k] * (names[k / 3] == "rate_per_day" ? o.days_span : 1.0);
          if (effect > worst_effect) {
            worst = k;
            worst_effect = effect;
          }
        }
      };
      largest(3, width);                // the further terms
      if (worst < 0) largest(0, 3);     // theta0 itself
      if (worst >= 0 && o.diagnostic.empty()) {
        char buf[400];
        std::snprintf(
            buf, sizeof(buf),
            "camera '%s': --theta_model=%s: term '%s' (%s) is not determined by the "
            "data: expected an sd of its effect over the campaign from the data "
            "alone of at most --max_sd_arcsec=%.3g, found %.3g arcsec (the sighting "
            "images span %.4f days and arguments of latitude %.2f to %.2f deg)",
            data.set->cameras[c].id.c_str(), ThetaModelName(model).c_str(),
            names[worst / 3].c_str(), kAngleName[worst % 3], max_sd_rad * kRadToArcsec,
            worst_effect * kRadToArcsec, o.days_span, o.u_min_rad * kRadToDeg,
            o.u_max_rad * kRadToDeg);
        o.diagnostic = buf;
      }
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace boresight
