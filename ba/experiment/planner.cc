// Bounds of a planned campaign (see planner.h).
#include "ba/experiment/planner.h"

#include <algorithm>

#include "ba/calib/sightings.h"
#include "ba/experiment/calibration_before.h"
#include "ba/experiment/cramer_rao.h"
#include "ba/sim/simulator.h"

namespace boresight {

namespace {

// Per axis, the smallest or largest finite value over the bounded objects.
Eigen::Vector3d Extreme(const std::vector<PlannedObject>& objects, bool enu,
                        bool smallest) {
  Eigen::Vector3d out = Eigen::Vector3d::Constant(NAN);
  for (const PlannedObject& o : objects) {
    if (o.draws == 0) continue;
    const Eigen::Vector3d& v = enu ? o.sd_enu_m : o.sd_xyz_m;
    for (int i = 0; i < 3; ++i)
      if (std::isfinite(v[i]) &&
          (!std::isfinite(out[i]) || (smallest ? v[i] < out[i] : v[i] > out[i])))
        out[i] = v[i];
  }
  return out;
}

}  // namespace

bool PlanOptions::HasCalibrationFor(const ScenarioOptions& scenario) const {
  return !NeedsCalibration() || calibration.has_value() || scenario.n_markers != 0;
}

bool PlanOptions::IsValid(std::string* why) const {
  if (draws < 1) {
    *why = "draws must be >= 1";
    return false;
  }
  if (!(height_sigma_m > 0.0)) {
    *why = "height_sigma_m must be > 0";
    return false;
  }
  return true;
}

bool IsGeorefScenario(const ScenarioOptions& scenario) {
  return scenario.object_grid_n > 0;
}

CeresCalibrationOptions PlanCalibrationModel(const PlanOptions& options) {
  CeresCalibrationOptions model;
  model.estimate_attitudes = model.estimate_positions = model.estimate_points =
      model.estimate_focal = options.nuisance;
  return model;
}

GeorefOptions PlanGeorefOptions(const ImageSet& set, const PlanOptions& options) {
  GeorefOptions o;
  o.method = set.images.size() >= 2 ? GeorefMethod::kMulti : GeorefMethod::kSingle;
  o.height.kind = HeightSourceKind::kEllipsoid;
  o.height.sigma_m = options.height_sigma_m;
  o.locate.estimate_attitudes = o.locate.estimate_positions = options.nuisance;
  o.locate.propagate_theta = o.locate.propagate_focal = true;
  return o;
}

bool BoundTheta(const ScenarioOptions& scenario, const PlanOptions& options,
                ThetaBound* bound, std::string* error) {
  if (!options.IsValid(error)) return false;
  const CeresCalibrationOptions model = PlanCalibrationModel(options);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 7, 1> interior_sum = Eigen::Matrix<double, 7, 1>::Zero();
  for (int k = 0; k < options.draws; ++k) {
    ImageSet set;
    SimulationReport report;
    CalibrationData data;
    std::vector<Eigen::Matrix3d> cov;
    std::vector<Eigen::Matrix<double, 7, 7>> interior;
    bool ok = Simulate(scenario, options.seed, k, &set, error, &report) &&
              BuildCalibrationData(set, &data, error);
    const CalibrationTruth truth = ok ? TruthOfSimulation(data, report.truth)
                                      : CalibrationTruth{};
    ok = ok && CramerRaoTheta(data, model, truth, &cov, error) && !cov.empty();
    bound->has_interior = ok && set.cameras[0].InteriorSigmas().any();
    if (ok && bound->has_interior)
      ok = CramerRaoInterior(data, model, truth, &interior, error) && !interior.empty();
    if (!ok) {
      *error = "draw " + std::to_string(k) + ": " + *error;
      return false;
    }
    sum += cov[0].diagonal();
    if (bound->has_interior) interior_sum += interior[0].diagonal();
    bound->images = static_cast<int>(set.images.size());
    bound->sightings = static_cast<int>(data.sightings.size());
  }
  bound->sd_rad = (sum / options.draws).cwiseSqrt();
  bound->interior_sd = (interior_sum / options.draws).cwiseMax(0.0).cwiseSqrt();
  return true;
}

bool BoundThetaModel(const ScenarioOptions& scenario, const CampaignOptions& campaign,
                     const ThetaModel& model, const PlanOptions& options,
                     ThetaModelBound* bound, std::string* error) {
  if (!options.IsValid(error)) return false;
  CeresCalibrationOptions calibration = PlanCalibrationModel(options);
  calibration.theta_model = model;
  bound->terms = model.TermNames();
  bound->terms.insert(bound->terms.begin(), "theta0");
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(3 * bound->terms.size());
  for (int k = 0; k < options.draws; ++k) {
    ImageSet set;
    CampaignReport report;
    CalibrationData data;
    std::vector<Eigen::MatrixXd> cov;
    bool ok =
        SimulateCampaign(scenario, campaign, options.seed, k, &set, error, &report) &&
        BuildCalibrationData(set, &data, error) && ThetaModelApplies(data, model, error);
    if (ok) {
      CalibrationTruth truth = TruthOfSimulation(data, report.truth);
      truth.theta_terms_rad.assign(
          set.cameras.size(),
          TermsInModel(scenario.theta_model_true, report.truth.theta_terms_rad, model));
      ok = CramerRaoThetaModel(data, calibration, truth, &cov, error) && !cov.empty();
    }
    if (!ok) {
      *error = "draw " + std::to_string(k) + ": " + *error;
      return false;
    }
    sum += cov[0].diagonal();
    bound->images = static_cast<int>(set.images.size());
    bound->sightings = static_cast<int>(data.sightings.size());
  }
  bound->sd = (sum / options.draws).cwiseMax(0.0).cwiseSqrt();
  return true;
}

std::vector<CameraCalibrationInput> PlannedCalibrationInputs(
    const ImageSet& set, const Eigen::Vector3d& theta_true_rad,
    const std::vector<CameraBound>& cameras, const PlanOptions& options) {
  std::vector<CameraCalibrationInput> inputs(set.cameras.size());
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    inputs[c].theta_rad = theta_true_rad;
    inputs[c].focal_m = set.cameras[c].focal_m;
    if (options.focal == PlanFocal::kPrior && set.cameras[c].sigma_focal_rel > 0.0)
      inputs[c].sd_focal_m = set.cameras[c].sigma_focal_rel * set.cameras[c].focal_m;
  }
  for (const CameraBound& b : cameras) {
    CameraCalibrationInput& in = inputs.at(b.camera);
    if (options.theta == PlanTheta::kCalibration)
      in.covariance_rad2 = b.theta_covariance_rad2;
    if (options.focal == PlanFocal::kCalibration && b.sd_focal_rel)
      in.sd_focal_m = *b.sd_focal_rel * in.focal_m;
  }
  return inputs;
}

bool BoundObjects(const ScenarioOptions& scenario, const PlanOptions& options,
                  ObjectsBound* bound, std::string* error) {
  *bound = ObjectsBound{};
  if (!options.IsValid(error)) return false;
  const CeresCalibrationOptions model = PlanCalibrationModel(options);
  std::vector<Eigen::Vector3d> sum_xyz, sum_enu;
  Eigen::Vector3d theta_sum = Eigen::Vector3d::Zero();
  double focal_sum = 0.0;
  int theta_n = 0, focal_n = 0;
  for (int k = 0; k < options.draws; ++k) {
    const std::string draw = "draw " + std::to_string(k) + ": ";
    ImageSet set, calibration_set;
    SimulationReport report, calibration_report;
    // With a calibration before, the geo-referencing set draws its own errors, as the
    // experiment simulates it.
    const ScenarioOptions georef =
        options.calibration ? GeorefScenarioOf(*options.calibration, scenario) : scenario;
    if (!Simulate(georef, options.seed, k, &set, error, &report)) {
      *error = draw + *error;
      return false;
    }
    std::vector<CameraBound> cameras;
    if (options.NeedsCalibration()) {
      const ImageSet* cal = &set;
      const SimulationReport* cal_report = &report;
      if (options.calibration) {
        if (!Simulate(*options.calibration, options.seed, k, &calibration_set, error,
                      &calibration_report)) {
          *error = draw + "the calibration: " + *error;
          return false;
        }
        // As the experiment: a calibration of another camera does not apply.
        if (!CalibrationFitsCamera(calibration_set, set, error)) return false;
        cal = &calibration_set;
        cal_report = &calibration_report;
      }
      CalibrationData data;
      if (!BuildCalibrationData(*cal, &data, error) ||
          !CramerRaoCameras(data, model, TruthOfSimulation(data, cal_report->truth),
                            &cameras, error)) {
        *error = draw + "the calibration's bound: " + *error;
        return false;
      }
    }
    const std::vector<CameraCalibrationInput> inputs =
        PlannedCalibrationInputs(set, report.truth.theta_rad, cameras, options);
    if (options.theta == PlanTheta::kCalibration)
      for (const CameraBound& b : cameras) {
        theta_sum += b.theta_covariance_rad2.diagonal();
        ++theta_n;
      }
    for (const CameraCalibrationInput& in : inputs)
      if (in.sd_focal_m) {
        focal_sum += std::pow(*in.sd_focal_m / in.focal_m, 2);
        ++focal_n;
      }
    GeorefContext context;
    std::vector<ObjectBound> bounds;
    if (!MakeGeorefContext(set, inputs, &context, error) ||
        !CramerRaoObjects(context, PlanGeorefOptions(set, options),
                          GeorefTruthOfSimulation(context, report.truth), &bounds,
                          error)) {
      *error = draw + *error;
      return false;
    }
    if (bound->objects.empty()) {
      bound->images = static_cast<int>(set.images.size());
      for (const ObjectBound& b : bounds) {
        PlannedObject o;
        o.id = set.points[b.point].id;
        bound->objects.push_back(o);
      }
      sum_xyz.assign(bounds.size(), Eigen::Vector3d::Zero());
      sum_enu.assign(bounds.size(), Eigen::Vector3d::Zero());
    }
    if (bounds.size() != bound->objects.size()) {
      *error = draw + "the number of objects changed between draws";
      return false;
    }
    for (size_t j = 0; j < bounds.size(); ++j) {
      const ObjectBound& b = bounds[j];
      if (b.method.empty()) continue;
      PlannedObject& o = bound->objects[j];
      if (o.draws++ == 0) {
        o.method = b.method;
        o.n_images = b.n_images;
      } else if (o.method != b.method) {
        o.method = "mixed";
      }
      sum_xyz[j] += b.covariance_m2.diagonal();
      sum_enu[j] += b.covariance_enu_m2.diagonal();
    }
  }
  for (size_t j = 0; j < bound->objects.size(); ++j) {
    PlannedObject& o = bound->objects[j];
    if (o.draws == 0) continue;
    o.sd_xyz_m = (sum_xyz[j] / o.draws).cwiseSqrt();
    o.sd_enu_m = (sum_enu[j] / o.draws).cwiseSqrt();
  }
  if (theta_n > 0) bound->theta_sd_rad = (theta_sum / theta_n).cwiseSqrt();
  if (focal_n > 0) bound->focal_sd_rel = std::sqrt(focal_sum / focal_n);
  return true;
}

Eigen::Vector3d ObjectsBound::XyzMin() const { return Extreme(objects, false, true); }
Eigen::Vector3d ObjectsBound::XyzMax() const { return Extreme(objects, false, false); }
Eigen::Vector3d ObjectsBound::EnuMin() const { return Extreme(objects, true, true); }
Eigen::Vector3d ObjectsBound::EnuMax() const { return Extreme(objects, true, false); }
int ObjectsBound::Bounded() const {
  return static_cast<int>(
      std::count_if(objects.begin(), objects.end(),
                    [](const PlannedObject& o) { return o.draws > 0; }));
}

}  // namespace boresight
