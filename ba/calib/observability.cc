// Information of theta from the collinearity residuals alone (nuisance known): cheap,
// always computable, and an upper bound of the information the full problem has, so an
// angle it cannot fix is certainly unobservable. Near-degenerate directions are named by
// the largest component of the eigenvector of the smallest eigenvalue.
#include "ba/calib/observability.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include <Eigen/Dense>

#include "ba/calib/problem_terms.h"
#include "ba/model/units.h"

namespace boresight {
namespace {

std::string Format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), fmt, a, b, c);
  return buf;
}

const char* kAngleName[3] = {"t1", "t2", "t3"};

}  // namespace

std::vector<CameraObservability> AnalyseObservability(const CalibrationData& data,
                                                      const ObservabilityOptions& options) {
  std::vector<CameraObservability> out;
  const Eigen::Vector3d theta0 = Eigen::Vector3d::Zero();
  for (size_t c = 0; c < data.set->cameras.size(); ++c) {
    CameraObservability o;
    o.camera = static_cast<int>(c);
    std::set<int> markers, images;
    for (int index : data.sightings_of_camera[c]) {
      const Sighting& s = data.sightings[index];
      Eigen::Matrix<double, 2, 3> j;
      if (!CollinearityJacobianTheta(data, s, theta0, &j)) continue;  // behind the camera
      o.information += j.transpose() * j;
      markers.insert(s.point);
      images.insert(s.image);
      ++o.sightings;
    }
    o.markers = static_cast<int>(markers.size());
    o.images = static_cast<int>(images.size());
    const std::string who = "camera '" + data.set->cameras[c].id + "': ";
    if (o.sightings == 0) {
      o.unobservable.setOnes();
      o.sd_rad.setConstant(std::numeric_limits<double>::infinity());
      o.condition = std::numeric_limits<double>::infinity();
      o.diagnostics.push_back(who + "no marker sightings: t1, t2, t3 unobservable");
      out.push_back(o);
      continue;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(o.information);
    const Eigen::Vector3d lambda = eig.eigenvalues();  // ascending
    o.condition = lambda[0] > 0.0 ? lambda[2] / lambda[0]
                                  : std::numeric_limits<double>::infinity();
    // Conditional sd of each angle: sqrt of the diagonal of the (pseudo-)inverse; an
    // angle touching a zero eigenvalue gets infinity.
    for (int i = 0; i < 3; ++i) {
      double var = 0.0;
      bool infinite = false;
      for (int k = 0; k < 3; ++k) {
        const double v = eig.eigenvectors()(i, k);
        if (lambda[k] <= lambda[2] * 1e-16) {
          if (std::fabs(v) > 1e-6) infinite = true;
        } else {
          var += v * v / lambda[k];
        }
      }
      o.sd_rad[i] = infinite ? std::numeric_limits<double>::infinity() : std::sqrt(var);
    }
    for (int k = 0; k < 3; ++k) {
      const bool degenerate = lambda[k] <= lambda[2] / options.max_condition;
      if (!degenerate) continue;
      int dominant;
      eig.eigenvectors().col(k).cwiseAbs().maxCoeff(&dominant);
      o.unobservable[dominant] = 1;
    }
    for (int i = 0; i < 3; ++i)
      if (!(o.sd_rad[i] <= options.max_sd_rad)) o.unobservable[i] = 1;
    for (int i = 0; i < 3; ++i) {
      if (!o.unobservable[i]) continue;
      o.diagnostics.push_back(
          who + kAngleName[i] + " unobservable: " +
          Format("its sd from the data alone would be %.3g arcsec (limit %.3g arcsec); "
                 "condition number of the information matrix %.3g",
                 o.sd_rad[i] * kRadToArcsec, options.max_sd_rad * kRadToArcsec,
                 o.condition) +
          " (" + std::to_string(o.markers) + " marker(s) in " + std::to_string(o.images) +
          " image(s))");
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace boresight
