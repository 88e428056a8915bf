// The joint star-tracker prior (see star_tracker_correlation.h).
#include "ba/calib/star_tracker_correlation.h"

#include <algorithm>
#include <cmath>

#include "ba/model/units.h"

namespace boresight {
namespace {

// A combination the covariance gives no variance (two exposures at one epoch: one
// attitude) is held to a thousandth of the smallest sample sigma, which is exact for
// any data the star tracker itself can resolve.
constexpr double kFloorFraction = 1e-3;

}  // namespace

Eigen::MatrixXd StarTrackerCovariance(const ImageSet& set,
                                      const std::vector<Exposure>& exposures,
                                      const std::vector<int>& images) {
  const Telemetry& tm = *set.telemetry;
  const auto& samples = tm.attitude.samples;
  const Eigen::Index n = static_cast<Eigen::Index>(images.size());
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  for (Eigen::Index a = 0; a < n; ++a) {
    const Exposure& ea = exposures[images[a]];
    for (Eigen::Index b = a; b < n; ++b) {
      const Exposure& eb = exposures[images[b]];
      Eigen::Matrix3d block = Eigen::Matrix3d::Zero();
      for (const SampleWeight& wa : ea.attitude_weights)
        for (const SampleWeight& wb : eb.attitude_weights)
          if (wa.sample == wb.sample) {
            const Eigen::Vector3d sd = samples[wa.sample].sigma_st_arcsec * kArcsecToRad;
            block += wa.weight * sd.array().square().matrix().asDiagonal() *
                     wb.weight.transpose();
          }
      if (tm.noise) {
        const double dt = std::abs(SecondsBetween(ea.epoch, eb.epoch));
        const Eigen::Vector3d gm = tm.noise->gm_sigma_arcsec * kArcsecToRad;
        block += std::exp(-dt / tm.noise->gm_tau_s) *
                 Eigen::Matrix3d(gm.array().square().matrix().asDiagonal());
      }
      cov.block<3, 3>(3 * a, 3 * b) = block;
      cov.block<3, 3>(3 * b, 3 * a) = block.transpose();
    }
  }
  return cov;
}

void CorrelateStarTrackerErrors(const ImageSet& set, const std::vector<Exposure>& exposures,
                                ProblemSpec* spec) {
  if (!set.telemetry) return;
  AttitudeGroupPrior group;
  std::vector<int> sources;
  for (size_t i = 0; i < spec->images.size(); ++i) {
    ImageSpec& image = spec->images[i];
    if (!image.attitude_sigma_rad) continue;
    image.attitude_sigma_rad.reset();
    group.images.push_back(static_cast<int>(i));
    sources.push_back(image.source);
  }
  if (group.images.empty()) return;
  group.covariance = StarTrackerCovariance(set, exposures, sources);
  double smallest = INFINITY;
  for (const AttitudeSample& s : set.telemetry->attitude.samples)
    smallest = std::min(smallest, s.sigma_st_arcsec.minCoeff() * kArcsecToRad);
  group.floor_variance = std::pow(kFloorFraction * smallest, 2);
  spec->attitude_groups.push_back(std::move(group));
}

}  // namespace boresight
