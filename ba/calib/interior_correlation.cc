// The correlation analysis of interior_correlation.h. Units for the messages: angles in
// arcsec, df in ppm, the principal point in px, coefficients unitless. The determined
// combination of a pair (a, b) with correlation rho is a - sign(rho) (sd_a / sd_b) b,
// whose sd is sd_a sqrt(2 (1 - |rho|)): the smaller eigen-direction of the pair's
// standardised covariance [[1 rho] [rho 1]], (1, -sign rho), in the pair's units.
#include "ba/calib/interior_correlation.h"

#include <cmath>
#include <cstdio>

#include <Eigen/Dense>

#include "ba/calib/calibration_result.h"
#include "ba/calib/figure_text.h"
#include "ba/calib/interior_selection.h"
#include "ba/calib/problem_terms.h"
#include "ba/model/units.h"

namespace boresight {
namespace {

const auto F = FigureText;

std::string WithUnit(double v, const std::string& unit) {
  return F("%.3g", v) + (unit.empty() ? "" : " " + unit);
}

bool IsAngle(const std::string& n) { return n[0] == 't'; }
bool IsPrincipalPoint(const std::string& n) { return n == "cx" || n == "cy"; }
bool IsDistortion(const std::string& n) { return n[0] == 'k' || n[0] == 'p'; }

// What separates the pair, in the words of an engineer planning the next images.
std::string Advice(const std::string& a, const std::string& b, const std::string& hold) {
  std::string remedy;
  if ((IsAngle(a) && IsPrincipalPoint(b)) || (IsPrincipalPoint(a) && IsAngle(b)))
    remedy = "add images that put points near the frame's edge (a wider field separates "
             "a principal-point shift from a rotation)";
  else if ((a == "df" && IsDistortion(b)) || (IsDistortion(a) && b == "df"))
    remedy = "add points across the whole frame, at many radii from its centre";
  else
    remedy = "add images or points that move them differently";
  // Holding is advice only for a parameter known better than its prior says: held, its
  // real error goes into its partner, unreported.
  return "hold " + hold + " only if it is known better than its prior says "
         "(--estimate_interior without it; held, its error goes unreported into the other), "
         "or " + remedy;
}

}  // namespace

std::vector<CameraCorrelation> AnalyseInteriorCorrelations(
    const CalibrationData& data, const CeresCalibrationOptions& options,
    const std::vector<Eigen::Vector3i>& held, const InteriorCorrelationOptions& limits) {
  std::vector<CameraCorrelation> out;
  const ImageSet& set = *data.set;
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    const Camera& camera = set.cameras[c];
    if (data.sightings_of_camera[c].empty()) continue;
    // The estimated columns of [theta | df | interior], their display scale and prior.
    std::vector<int> column;
    CameraCorrelation r;
    r.camera = static_cast<int>(c);
    std::vector<double> scale, prior;
    const Eigen::Vector3i h = HeldAngles(held, static_cast<int>(c));
    for (int i = 0; i < 3; ++i) {
      if (h[i]) continue;
      column.push_back(i);
      // Not "t" + std::string&&: GCC 12 false -Wstringop-overflow (io/csv_table.cc, RuleText).
      r.names.push_back(std::string("t") + std::to_string(i + 1));
      r.units.push_back("arcsec");
      scale.push_back(kRadToArcsec);
      prior.push_back(0.0);
    }
    if (options.estimate_focal && camera.sigma_focal_rel > 0.0) {
      column.push_back(3);
      r.names.push_back("df");
      r.units.push_back("ppm");
      scale.push_back(1e6);
      prior.push_back(camera.sigma_focal_rel);
    }
    const Eigen::Matrix<double, 7, 1> sigma = camera.InteriorSigmas();
    bool interior = false;
    for (int j = 0; j < kInteriorSize; ++j) {
      if (!options.estimate_interior.selected[j] || !(sigma[j] > 0.0)) continue;
      interior = true;
      column.push_back(4 + j);
      r.names.push_back(InteriorParameterName(j));
      r.units.push_back(j < 2 ? "px" : "");
      scale.push_back(1.0);
      prior.push_back(sigma[j]);
    }
    if (!interior) continue;
    const int n = static_cast<int>(column.size());
    Eigen::MatrixXd info = Eigen::MatrixXd::Zero(n, n);
    for (int index : data.sightings_of_camera[c]) {
      CameraJacobian j;
      if (!CollinearityJacobianCamera(data, data.sightings[index], &j)) continue;
      Eigen::MatrixXd js(2, n);
      for (int k = 0; k < n; ++k) js.col(k) = j.col(column[k]);
      info += js.transpose() * js;
    }
    r.prior_sd.resize(n);
    for (int k = 0; k < n; ++k) {
      if (prior[k] > 0.0) info(k, k) += 1.0 / (prior[k] * prior[k]);
      r.prior_sd[k] = prior[k] * scale[k];
    }
    const std::string who = "camera '" + camera.id + "': ";
    // Judged in standardised coordinates, so that radians and pixels do not decide.
    const Eigen::VectorXd d = info.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd scaled = d.asDiagonal() * info * d.asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
    const double lo = eig.eigenvalues()[0], hi = eig.eigenvalues()[n - 1];
    if (!(lo > hi / limits.max_condition)) {
      // The two largest components of the null direction name the combination.
      const Eigen::VectorXd v = eig.eigenvectors().col(0);
      int a = 0, b = 0;
      v.cwiseAbs().maxCoeff(&a);
      Eigen::VectorXd rest = v.cwiseAbs();
      rest[a] = 0.0;
      rest.maxCoeff(&b);
      r.refusal = who + "the combination of " + r.names[a] + " and " + r.names[b] +
                  " is determined by neither the data nor the priors (condition number " +
                  F("%.3g", lo > 0.0 ? hi / lo : INFINITY) + " of their scaled "
                  "information, limit " + F("%.3g", limits.max_condition) + "): " +
                  Advice(r.names[a], r.names[b],
                         prior[a] > 0.0 ? r.names[a] : r.names[b]);
      out.push_back(r);
      continue;
    }
    const Eigen::MatrixXd cov = d.asDiagonal() * scaled.inverse() * d.asDiagonal();
    r.sd.resize(n);
    for (int k = 0; k < n; ++k) r.sd[k] = std::sqrt(cov(k, k)) * scale[k];
    r.correlation = cov;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        r.correlation(a, b) = cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
    // An angle the interior orientation takes away, named with its strongest partner.
    for (int a = 0; a < n && r.refusal.empty(); ++a) {
      if (!IsAngle(r.names[a]) || r.sd[a] / kRadToArcsec <= limits.max_angle_sd_rad) continue;
      int b = a;
      double strongest = -1.0;
      for (int k = 0; k < n; ++k)
        if (k != a && std::fabs(r.correlation(a, k)) > strongest) {
          strongest = std::fabs(r.correlation(a, k));
          b = k;
        }
      const double rho = r.correlation(a, b);
      r.refusal = who + r.names[a] + " is not determined with " + r.names[b] +
                  " estimated: its sd would be " + WithUnit(r.sd[a], "arcsec") +
                  " (limit " + WithUnit(limits.max_angle_sd_rad * kRadToArcsec, "arcsec") +
                  "; correlation " + F("%+.6f", rho) + ", the data fix " + r.names[a] +
                  (rho > 0.0 ? " - " : " + ") + F("%.3g", r.sd[a] / r.sd[b]) + " " +
                  r.names[b] + " only): " +
                  Advice(r.names[a], r.names[b], r.names[b]);
    }
    if (!r.refusal.empty()) {
      out.push_back(r);
      continue;
    }
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        const double rho = r.correlation(a, b);
        if (!(std::fabs(rho) > limits.max_correlation)) continue;
        const double ratio = r.sd[a] / r.sd[b];
        const double combined = r.sd[a] * std::sqrt(2.0 * (1.0 - std::fabs(rho)));
        std::string line = who + r.names[a] + " and " + r.names[b] + " correlate at " +
                           F("%+.3f", rho) + ": the data fix " + r.names[a] +
                           (rho > 0.0 ? " - " : " + ") + F("%.3g", ratio) + " " +
                           r.names[b] + " to " + WithUnit(combined, r.units[a]) +
                           " (attitudes, positions and markers taken as known)";
        // The one of the pair the data leave to its prior, if any.
        std::string hold;
        for (int k : {b, a}) {
          if (!(r.prior_sd[k] > 0.0) || r.sd[k] <= limits.prior_share * r.prior_sd[k])
            continue;
          line += "; " + r.names[k] + " rests on its prior (sd " +
                  WithUnit(r.sd[k], r.units[k]) + " of the prior's " +
                  WithUnit(r.prior_sd[k], r.units[k]) + ")";
          if (hold.empty()) hold = r.names[k];
        }
        if (hold.empty()) hold = r.prior_sd[b] > 0.0 ? r.names[b] : r.names[a];
        r.findings.push_back(line + ": " + Advice(r.names[a], r.names[b], hold));
      }
    out.push_back(r);
  }
  return out;
}

}  // namespace boresight
