// Ground shapes of objects.gpkg (see ground_shapes.h).
#include "ba/georef/ground_shapes.h"

#include <cmath>

#include "ba/georef/georef.h"
#include "ba/georef/line_of_sight.h"
#include "ba/stats/error_ellipse.h"

namespace boresight {

std::vector<Geodetic> ErrorEllipseRing(const Eigen::Vector3d& position_m,
                                       const Eigen::Matrix3d& covariance_ecef_m2,
                                       int n_vertices) {
  const Geodetic g = GeodeticFromEcef(position_m);
  const Eigen::Matrix3d r = EcefFromEnu(g.lat_rad, g.lon_rad);
  const Eigen::Matrix3d enu = r.transpose() * covariance_ecef_m2 * r;
  const ErrorEllipse e = EllipseOfCovariance(enu.topLeftCorner<2, 2>());
  const Eigen::Vector2d major(std::cos(e.angle_rad), std::sin(e.angle_rad));
  const Eigen::Vector2d minor(-major.y(), major.x());
  std::vector<Geodetic> ring;
  ring.reserve(n_vertices);
  for (int k = 0; k < n_vertices; ++k) {
    const double t = 2.0 * M_PI * k / n_vertices;
    const Eigen::Vector2d en = kEllipse95Scale * (e.semi_major_m * std::cos(t) * major +
                                                  e.semi_minor_m * std::sin(t) * minor);
    Geodetic v = GeodeticFromEcef(position_m + r.col(0) * en.x() + r.col(1) * en.y());
    v.h_m = g.h_m;
    ring.push_back(v);
  }
  return ring;
}

std::array<Geodetic, 2> ScaledErrorVector(const Eigen::Vector3d& catalogue_m,
                                          const Eigen::Vector3d& located_m,
                                          double scale) {
  return {GeodeticFromEcef(catalogue_m),
          GeodeticFromEcef(catalogue_m + scale * (located_m - catalogue_m))};
}

bool ImageFootprint(const GeorefContext& context, int image, const TerrainGrid* terrain,
                    std::array<Geodetic, 4>* corners, std::string* error) {
  const ImageSet& set = *context.set;
  const Camera& camera = set.cameras[set.images[image].camera];
  const double c = camera.cols - 0.5, r = camera.rows - 0.5;
  const std::array<Eigen::Vector2d, 4> pixels = {
      Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(c, -0.5), Eigen::Vector2d(c, r),
      Eigen::Vector2d(-0.5, r)};
  for (int k = 0; k < 4; ++k) {
    LineOfSight line;
    Eigen::Vector3d point;
    double h = 0.0;
    const bool ok =
        MakePixelLineOfSight(set, context.exposures, context.calibration, image,
                             pixels[k].x(), pixels[k].y(), &line, error) &&
        (terrain != nullptr ? IntersectTerrain(line, *terrain, &point, &h, error)
                            : IntersectSurface(line, 0.0, &point, error));
    if (!ok) {
      *error = "image '" + set.images[image].id + "': footprint corner (" +
               std::to_string(pixels[k].x()) + ", " + std::to_string(pixels[k].y()) +
               "): " + *error;
      return false;
    }
    (*corners)[k] = GeodeticFromEcef(point);
  }
  return true;
}

}  // namespace boresight
