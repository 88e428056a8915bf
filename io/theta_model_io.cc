// theta_model.csv, theta_model_covariance.csv and theta_per_image.csv (see
// theta_model_io.h).
#include "io/theta_model_io.h"

#include <cmath>

#include "ba/calib/theta_coefficients.h"
#include "ba/geometry/utc_time.h"
#include "ba/model/units.h"
#include "io/csv_writer.h"
#include "io/text_file.h"

namespace boresight::io {
namespace {

bool Finish(const CsvWriter& w, const std::string& path, std::string* error) {
  if (!w.ok()) {
    *error = w.error();
    return false;
  }
  return WriteTextFile(path, w.content(), error);
}

std::vector<std::string> AllTermNames(const ThetaModel& model) {
  std::vector<std::string> names = model.TermNames();
  names.insert(names.begin(), "theta0");
  return names;
}

bool WriteThetaModelCsv(const ImageSet& set, const CalibrationResult& result,
                        const ThetaModel& model, const std::string& path,
                        std::string* error) {
  CsvWriter w("theta_model.csv",
              {"camera_id", "term", "t1_arcsec", "t2_arcsec", "t3_arcsec", "sd1_arcsec",
               "sd2_arcsec", "sd3_arcsec", "extra_t0_utc", "extra_t_last_utc"});
  const UtcTime t0 = result.theta_t0;
  const UtcTime last = AddSeconds(t0, result.theta_span_days * kSecondsPerDay);
  const std::vector<std::string> names = AllTermNames(model);
  for (const CameraCalibration& cal : result.cameras) {
    for (size_t j = 0; j < names.size(); ++j) {
      w.Id(set.cameras[cal.camera].id);
      w.Id(names[j]);
      const Eigen::Vector3d value =
          j == 0 ? cal.theta_rad : cal.theta_terms_rad.at(j - 1);
      for (int a = 0; a < 3; ++a) w.Number(value[a] * kRadToArcsec);
      for (int a = 0; a < 3; ++a) {
        if (cal.theta_model_covariance_rad2) {
          const int k = static_cast<int>(3 * j) + a;
          w.Number(std::sqrt(std::max(0.0, (*cal.theta_model_covariance_rad2)(k, k))) *
                   kRadToArcsec);
        } else {
          w.Empty();
        }
      }
      w.Id(FormatIsoUtc(t0, 6));
      w.Id(FormatIsoUtc(last, 6));
      w.EndRow();
    }
  }
  return Finish(w, path, error);
}

bool WriteThetaModelCovarianceCsv(const ImageSet& set, const CalibrationResult& result,
                                  const ThetaModel& model, const std::string& path,
                                  std::string* error) {
  CsvWriter w("theta_model_covariance.csv",
              {"camera_id", "term_a", "axis_a", "term_b", "axis_b", "covariance"});
  const std::vector<std::string> names = AllTermNames(model);
  const char* axes[3] = {"t1", "t2", "t3"};
  for (const CameraCalibration& cal : result.cameras) {
    if (!cal.theta_model_covariance_rad2) continue;
    const Eigen::MatrixXd& cov = *cal.theta_model_covariance_rad2;
    const int n = static_cast<int>(cov.rows());
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        w.Id(set.cameras[cal.camera].id);
        w.Id(names.at(a / 3));
        w.Id(axes[a % 3]);
        w.Id(names.at(b / 3));
        w.Id(axes[b % 3]);
        w.Number(cov(a, b) * kRadToArcsec * kRadToArcsec);
        w.EndRow();
      }
  }
  return Finish(w, path, error);
}

bool WriteThetaPerImageCsv(const ImageSet& set, const std::vector<OrbitPhase>& phases,
                           const CalibrationResult& result, const ThetaModel& model,
                           const std::string& path, std::string* error) {
  CsvWriter w("theta_per_image.csv",
              {"image_id", "u_deg", "t1_arcsec", "t2_arcsec", "t3_arcsec", "sd1_arcsec",
               "sd2_arcsec", "sd3_arcsec"});
  for (size_t i = 0; i < set.images.size(); ++i) {
    const CameraCalibration* cal = nullptr;
    for (const CameraCalibration& c : result.cameras)
      if (c.camera == set.images[i].camera) cal = &c;
    if (cal == nullptr) continue;
    Eigen::Matrix3d cov;
    const Eigen::Vector3d theta = ThetaAtPhase(phases[i], model, *cal, &cov);
    w.Id(set.images[i].id);
    if (phases[i].has_u)
      w.Number(phases[i].u_rad * kRadToDeg);
    else
      w.Empty();
    for (int a = 0; a < 3; ++a) w.Number(theta[a] * kRadToArcsec);
    for (int a = 0; a < 3; ++a) {
      if (cal->theta_model_covariance_rad2)
        w.Number(std::sqrt(std::max(0.0, cov(a, a))) * kRadToArcsec);
      else
        w.Empty();
    }
    w.EndRow();
  }
  return Finish(w, path, error);
}

}  // namespace

Eigen::Vector3d ThetaAtPhase(const OrbitPhase& phase, const ThetaModel& model,
                             const CameraCalibration& cal, Eigen::Matrix3d* covariance) {
  const Eigen::MatrixXd b = ThetaBasisMatrix(model.Basis(phase.days, phase.u_rad));
  if (covariance != nullptr && cal.theta_model_covariance_rad2)
    *covariance = b * *cal.theta_model_covariance_rad2 * b.transpose();
  return b * ThetaCoefficients(cal);
}

bool WriteThetaModelFiles(const ImageSet& set, const std::vector<OrbitPhase>& phases,
                          const CalibrationResult& result, const std::string& dir,
                          std::string* error) {
  const ThetaModel& model = result.theta_model;
  return WriteThetaModelCsv(set, result, model, dir + "/theta_model.csv", error) &&
         WriteThetaModelCovarianceCsv(set, result, model,
                                      dir + "/theta_model_covariance.csv", error) &&
         WriteThetaPerImageCsv(set, phases, result, model, dir + "/theta_per_image.csv",
                               error);
}

}  // namespace boresight::io
