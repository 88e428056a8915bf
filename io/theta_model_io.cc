// theta_model.csv and theta_per_image.csv (see theta_model_io.h).
#include "io/theta_model_io.h"

#include <cmath>

#include "ba/calib/theta_coefficients.h"
#include "ba/model/units.h"
#include "io/csv_writer.h"
#include "io/text_file.h"

namespace boresight::io {
namespace {

// B_i = [I, basis_1 I, ...] (3 x 3 (1 + m)).
Eigen::MatrixXd BasisMatrix(const std::vector<double>& basis) {
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(3, 3 * (1 + basis.size()));
  b.leftCols<3>().setIdentity();
  for (size_t j = 0; j < basis.size(); ++j)
    b.middleCols<3>(3 * (j + 1)) = basis[j] * Eigen::Matrix3d::Identity();
  return b;
}

bool Finish(const CsvWriter& w, const std::string& path, std::string* error) {
  if (!w.ok()) {
    *error = w.error();
    return false;
  }
  return WriteTextFile(path, w.content(), error);
}

}  // namespace

Eigen::Vector3d ThetaAtImage(const CalibrationData& data, const ThetaModel& model,
                             const CameraCalibration& cal, int image,
                             Eigen::Matrix3d* covariance) {
  const OrbitPhase& phase = data.phases[image];
  const std::vector<double> basis = model.Basis(phase.days, phase.u_rad);
  const Eigen::MatrixXd b = BasisMatrix(basis);
  if (covariance != nullptr && cal.theta_model_covariance_rad2)
    *covariance = b * *cal.theta_model_covariance_rad2 * b.transpose();
  return b * ThetaCoefficients(cal);
}

bool WriteThetaModelCsv(const ImageSet& set, const CalibrationResult& result,
                        const ThetaModel& model, const std::string& path,
                        std::string* error) {
  CsvWriter w("theta_model.csv", {"camera_id", "term", "t1_arcsec", "t2_arcsec",
                                  "t3_arcsec", "sd1_arcsec", "sd2_arcsec", "sd3_arcsec"});
  std::vector<std::string> names = model.TermNames();
  names.insert(names.begin(), "theta0");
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
      w.EndRow();
    }
  }
  return Finish(w, path, error);
}

bool WriteThetaPerImageCsv(const CalibrationData& data, const CalibrationResult& result,
                           const ThetaModel& model, const std::string& path,
                           std::string* error) {
  const ImageSet& set = *data.set;
  CsvWriter w("theta_per_image.csv",
              {"image_id", "u_deg", "t1_arcsec", "t2_arcsec", "t3_arcsec", "sd1_arcsec",
               "sd2_arcsec", "sd3_arcsec"});
  for (size_t i = 0; i < set.images.size(); ++i) {
    const CameraCalibration* cal = nullptr;
    for (const CameraCalibration& c : result.cameras)
      if (c.camera == set.images[i].camera) cal = &c;
    if (cal == nullptr) continue;
    Eigen::Matrix3d cov;
    const Eigen::Vector3d theta =
        ThetaAtImage(data, model, *cal, static_cast<int>(i), &cov);
    w.Id(set.images[i].id);
    if (data.phases[i].has_u)
      w.Number(data.phases[i].u_rad * kRadToDeg);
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

}  // namespace boresight::io
