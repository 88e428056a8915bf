// The clock analysis of clock_observability.h. Judged in standardised coordinates (the
// information scaled to a unit diagonal), so that seconds, radians and metres do not
// decide; figures in ms, the scale of a camera clock's error (1 ms is 7 m on the ground).
#include "ba/calib/clock_observability.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Dense>

#include "ba/calib/calibration_result.h"
#include "ba/calib/figure_text.h"
#include "ba/calib/problem_terms.h"

namespace boresight {
namespace {

const auto F = FigureText;

std::string Ms(double seconds) {
  return std::isfinite(seconds) ? F("%.3g", seconds * 1e3) + " ms" : std::string("inf");
}

// The inverse of a symmetric information matrix through its scaled eigen-decomposition;
// false when it is singular to working precision (an eigenvalue ratio beyond 1e14).
bool InvertInformation(const Eigen::MatrixXd& info, Eigen::MatrixXd* cov) {
  const Eigen::VectorXd d = info.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = d.asDiagonal() * info * d.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  if (!(lambda[0] > lambda[lambda.size() - 1] * 1e-14)) return false;
  *cov = d.asDiagonal() * eig.eigenvectors() * lambda.cwiseInverse().asDiagonal() *
         eig.eigenvectors().transpose() * d.asDiagonal();
  return true;
}

}  // namespace

std::vector<CameraClockObservability> AnalyseClockObservability(
    const CalibrationData& data, const std::vector<Eigen::Vector3i>& held,
    bool estimate_positions) {
  std::vector<CameraClockObservability> out;
  const ImageSet& set = *data.set;
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    const Camera& camera = set.cameras[c];
    if (!(camera.sigma_time_offset_s > 0.0) || data.sightings_of_camera[c].empty()) continue;
    CameraClockObservability r;
    r.camera = static_cast<int>(c);
    r.prior_sd_s = camera.sigma_time_offset_s;
    // Columns: the angles not held, dt, then one along-track correction per image.
    const Eigen::Vector3i h = HeldAngles(held, static_cast<int>(c));
    std::vector<int> angle_column(3, -1);
    int n = 0;
    for (int i = 0; i < 3; ++i)
      if (!h[i]) angle_column[i] = n++;
    const int dt = n++;
    std::vector<int> along_column(set.images.size(), -1);
    std::vector<int> column_image;
    for (int index : data.sightings_of_camera[c]) {
      const int image = data.sightings[index].image;
      const Exposure& e = data.exposures[image];
      if (!estimate_positions || !(e.sigma_pos_m > 0.0) || along_column[image] >= 0 ||
          e.velocity_mps.norm() == 0.0)
        continue;
      along_column[image] = n++;
      column_image.push_back(image);
    }
    Eigen::MatrixXd info = Eigen::MatrixXd::Zero(n, n);
    for (int index : data.sightings_of_camera[c]) {
      const Sighting& s = data.sightings[index];
      ClockJacobian j;
      if (!CollinearityJacobianClock(data, s, &j)) continue;
      Eigen::MatrixXd js = Eigen::MatrixXd::Zero(2, n);
      for (int i = 0; i < 3; ++i)
        if (angle_column[i] >= 0) js.col(angle_column[i]) = j.theta.col(i);
      js.col(dt) = j.dt;
      if (along_column[s.image] >= 0)
        js.col(along_column[s.image]) =
            j.position * data.exposures[s.image].velocity_mps.normalized();
      info += js.transpose() * js;
    }
    for (size_t k = 0; k < column_image.size(); ++k)
      info(dt + 1 + k, dt + 1 + k) += std::pow(data.exposures[column_image[k]].sigma_pos_m, -2);
    Eigen::MatrixXd cov_data;
    r.sd_data_s = InvertInformation(info, &cov_data) ? std::sqrt(cov_data(dt, dt))
                                                     : std::numeric_limits<double>::infinity();
    info(dt, dt) += 1.0 / (r.prior_sd_s * r.prior_sd_s);
    Eigen::MatrixXd cov;
    const std::string who = "camera '" + camera.id + "': clock offset dt";
    if (!InvertInformation(info, &cov)) {
      // Only the angles can be singular here (dt and the corrections have priors); the
      // angle observability check names them.
      r.sd_s = r.prior_sd_s;
      r.correlation_theta.setConstant(std::numeric_limits<double>::quiet_NaN());
    } else {
      r.sd_s = std::sqrt(cov(dt, dt));
      for (int i = 0; i < 3; ++i)
        r.correlation_theta[i] =
            angle_column[i] < 0
                ? std::numeric_limits<double>::quiet_NaN()
                : cov(dt, angle_column[i]) /
                      std::sqrt(cov(dt, dt) * cov(angle_column[i], angle_column[i]));
      for (size_t k = 0; k < column_image.size(); ++k) {
        const int col = dt + 1 + static_cast<int>(k);
        const double rho = cov(dt, col) / std::sqrt(cov(dt, dt) * cov(col, col));
        if (r.along_image < 0 || std::fabs(rho) > std::fabs(r.correlation_along)) {
          r.correlation_along = rho;
          r.along_image = column_image[k];
        }
      }
    }
    std::string figures;
    for (int i = 0; i < 3; ++i)
      if (angle_column[i] >= 0 && std::isfinite(r.correlation_theta[i]))
        figures += (figures.empty() ? "correlation with t" : ", t") + std::to_string(i + 1) +
                   " " + F("%+.3f", r.correlation_theta[i]);
    if (r.along_image >= 0)
      figures += "; with the GPS along-track correction of image '" +
                 set.images[r.along_image].id + "' " + F("%+.3f", r.correlation_along) +
                 " (the largest of " + std::to_string(column_image.size()) + " images)";
    else
      figures += "; GPS positions taken as known";
    r.summary = who + ": sd " + Ms(r.sd_s) + " with its prior of " + Ms(r.prior_sd_s) +
                ", " + Ms(r.sd_data_s) + " from the data alone; " + figures;
    r.unobservable = !(r.sd_data_s <= r.prior_sd_s);
    if (r.unobservable)
      r.diagnostic = who + " unobservable: its sd from the data alone would be " +
                     Ms(r.sd_data_s) + ", above its prior sd " + Ms(r.prior_sd_s) + " (" +
                     figures + ")";
    out.push_back(r);
  }
  return out;
}

}  // namespace boresight
