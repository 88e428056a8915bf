// Each image's theta under a calibrated model: the orbit phases of the located set with
// the calibration's t0, then theta = theta0 + sum_j basis_j term_j (ThetaModel).
#include "ba/georef/theta_model_input.h"

#include <cmath>
#include <cstdio>

#include "ba/georef/line_of_sight.h"
#include "ba/model/orbit_phase.h"

namespace boresight {

bool ResolveThetaModels(const ImageSet& set, const std::vector<Exposure>& exposures,
                        std::vector<CameraCalibrationInput>* calibration,
                        std::vector<std::string>* warnings, std::string* error) {
  const ThetaModelInput* first = nullptr;
  int with = -1, without = -1;  // a camera with a model, one without
  for (size_t c = 0; c < calibration->size(); ++c)
    ((*calibration)[c].theta_model ? with : without) = static_cast<int>(c);
  if (with >= 0 && without >= 0) {
    *error = "camera '" + set.cameras[without].id +
             "': expected a theta model as camera '" + set.cameras[with].id +
             "' has (the core estimates one list of terms), found none";
    return false;
  }
  for (size_t c = 0; c < calibration->size(); ++c) {
    const std::optional<ThetaModelInput>& m = (*calibration)[c].theta_model;
    if (!m) continue;
    if (first != nullptr && ThetaModelName(first->model) != ThetaModelName(m->model)) {
      *error = "camera '" + set.cameras[c].id + "': expected the theta model of the " +
               "other cameras, " + ThetaModelName(first->model) + ", found " +
               ThetaModelName(m->model);
      return false;
    }
    if (first == nullptr) first = &*m;
  }
  for (size_t c = 0; c < calibration->size(); ++c) {
    std::optional<ThetaModelInput>& m = (*calibration)[c].theta_model;
    if (!m) continue;
    std::vector<OrbitPhase> phases;
    if (!ComputeOrbitPhases(set, exposures, &phases, error, &m->t0)) return false;
    m->image_basis.assign(set.images.size(), {});
    m->image_theta_rad.assign(set.images.size(), (*calibration)[c].theta_rad);
    double furthest_days = 0.0;  // beyond the calibration's span (signed: before t0 < 0)
    std::string furthest_image;
    for (size_t i = 0; i < set.images.size(); ++i) {
      if (set.images[i].camera != static_cast<int>(c)) continue;
      const OrbitPhase& phase = phases[i];
      if (m->model.NeedsOrbitPhase() && !phase.has_u) {
        *error = "image '" + set.images[i].id +
                 "': expected an argument of latitude for " + "the theta model " +
                 ThetaModelName(m->model) +
                 " (a velocity, or another exposure within 600 s), found neither";
        return false;
      }
      m->image_basis[i] = m->model.Basis(phase.days, phase.u_rad);
      m->image_theta_rad[i] = m->model.Evaluate((*calibration)[c].theta_rad, m->terms_rad,
                                                phase.days, phase.u_rad);
      const double beyond = phase.days < 0.0            ? phase.days
                            : phase.days > m->span_days ? phase.days - m->span_days
                                                        : 0.0;
      if (std::fabs(beyond) > std::fabs(furthest_days)) {
        furthest_days = beyond;
        furthest_image = set.images[i].id;
      }
    }
    if (m->model.drift && std::fabs(furthest_days) > 1.0) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.1f", std::fabs(furthest_days));
      warnings->push_back("camera '" + set.cameras[c].id + "': image '" + furthest_image +
                          "' lies " + buf + " days " +
                          (furthest_days < 0.0 ? "before" : "after") +
                          " the calibration's exposures: its theta is the drift carried "
                          "beyond the data, with the sd that grows with it");
    }
  }
  return true;
}

}  // namespace boresight
