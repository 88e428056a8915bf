// The camera's blocks in request order (see camera_record.h).
#include "ba/calib/camera_record.h"

#include <algorithm>
#include <cmath>

#include "ba/calib/problem_terms.h"
#include "ba/model/orbit_phase.h"

namespace boresight {

void RequestCameraBlocks(EstimationProblem* p, int c, CovarianceRequest* request) {
  const CameraSpec& spec = p->spec().cameras[c];
  request->joint = true;  // the report's correlation matrix of the camera's parameters
  request->blocks.push_back(p->theta(c));
  request->blocks.push_back(p->focal(c));
  if (spec.EstimatesInterior()) request->blocks.push_back(p->interior(c));
  if (spec.clock_sigma_s) request->blocks.push_back(p->clock(c));
}

CameraCalibration CameraRecordOf(const ImageSet& set, const EstimationProblem& p, int c,
                                 const Eigen::Vector3i& held,
                                 const CovarianceResult* covariance, size_t* slot) {
  const Camera& camera = set.cameras[c];
  const CameraSpec& spec = p.spec().cameras[c];
  CameraCalibration cal;
  cal.camera = c;
  cal.theta_rad = p.Theta(c);
  for (size_t j = 0; j < p.spec().theta_terms.size(); ++j)
    cal.theta_terms_rad.push_back(p.ThetaTerm(c, static_cast<int>(j)));
  cal.held = held;
  cal.focal_m = camera.focal_m * (1.0 + p.Focal(c));
  cal.interior = InteriorFromBlock(camera, p.Interior(c));
  for (int j = 0; j < kInteriorSize; ++j) cal.interior_estimated[j] = spec.interior_sigma[j] > 0.0;
  cal.clock_estimated = spec.clock_sigma_s.has_value();
  cal.time_offset_s = camera.time_offset_s + (cal.clock_estimated ? p.Clock(c) : 0.0);
  size_t next = *slot;
  const size_t theta = next++, focal = next++;
  const size_t interior = spec.EstimatesInterior() ? next++ : 0;
  const size_t clock = cal.clock_estimated ? next++ : 0;
  *slot = next;
  if (covariance == nullptr) return cal;
  cal.covariance_rad2 = Eigen::Matrix3d(covariance->blocks[theta].topLeftCorner<3, 3>());
  if (!cal.theta_terms_rad.empty())
    cal.theta_model_covariance_rad2 = covariance->blocks[theta];
  if (spec.focal_sigma_rel)
    cal.sd_focal_m = camera.focal_m * std::sqrt(covariance->blocks[focal](0, 0));
  if (spec.EstimatesInterior())
    cal.interior_covariance = Eigen::Matrix<double, 7, 7>(covariance->blocks[interior]);
  if (cal.clock_estimated)
    cal.sd_time_offset_s = std::sqrt(std::max(0.0, covariance->blocks[clock](0, 0)));
  if (covariance->joint.size() > 0) {
    // The estimated ones of theta0, df, the interior and dt, read from the joint
    // covariance at their blocks' offsets (held: left out, their variance is zero).
    auto offset = [&](size_t block) {
      Eigen::Index o = 0;
      for (size_t k = 0; k < block; ++k) o += covariance->blocks[k].rows();
      return o;
    };
    static const char* kInterior[kInteriorSize] = {"cx", "cy", "k1", "k2",
                                                   "k3", "p1", "p2"};
    std::vector<Eigen::Index> at;
    for (int i = 0; i < 3; ++i)
      if (!held[i]) {
        at.push_back(offset(theta) + i);
        cal.parameter_names.push_back(std::string(1, 't') + static_cast<char>('1' + i));
      }
    if (spec.focal_sigma_rel) {
      at.push_back(offset(focal));
      cal.parameter_names.push_back("df");
    }
    if (spec.EstimatesInterior())
      for (int j = 0; j < kInteriorSize; ++j)
        if (cal.interior_estimated[j]) {
          at.push_back(offset(interior) + j);
          cal.parameter_names.push_back(kInterior[j]);
        }
    if (cal.clock_estimated) {
      at.push_back(offset(clock));
      cal.parameter_names.push_back("dt");
    }
    Eigen::MatrixXd joint(at.size(), at.size());
    for (size_t a = 0; a < at.size(); ++a)
      for (size_t b = 0; b < at.size(); ++b)
        joint(a, b) = covariance->joint(at[a], at[b]);
    cal.parameter_covariance = joint;
  }
  return cal;
}

void RecordThetaModel(const ThetaModel& model, const std::vector<Exposure>& exposures,
                      CalibrationResult* result) {
  if (model.IsConstant() || exposures.empty()) return;
  result->theta_model = model;
  result->theta_t0 = EarliestEpoch(exposures);
  result->theta_span_days = 0.0;
  for (const Exposure& e : exposures)
    result->theta_span_days =
        std::max(result->theta_span_days,
                 SecondsBetween(result->theta_t0, e.epoch) / kSecondsPerDay);
}

}  // namespace boresight
