// The shapes on the ground that objects.gpkg draws (FLIGHT-DATA.md "Outputs for the
// next tools"), as geodetic vertices: a located point's horizontal 95 % error ellipse
// (its ECEF covariance turned to east/north, ba/stats/error_ellipse.h's axes scaled by
// sqrt(chi2_2(0.95))), a check point's error vector magnified by a stated factor, and an
// image's footprint (its four sensor corners located by the single-image location of
// georef: the terrain when the height source is one, else the ellipsoid).
#ifndef BORESIGHT_BA_GEOREF_GROUND_SHAPES_H_
#define BORESIGHT_BA_GEOREF_GROUND_SHAPES_H_

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "ba/geometry/wgs84.h"
#include "ba/georef/locate.h"
#include "ba/georef/terrain.h"

namespace boresight {

// n_vertices (>= 3) points of the 95 % ellipse around position_m, counter-clockwise from
// the major axis's end, at the point's height; the ring is not closed (the first vertex
// is not repeated).
std::vector<Geodetic> ErrorEllipseRing(const Eigen::Vector3d& position_m,
                                       const Eigen::Matrix3d& covariance_ecef_m2,
                                       int n_vertices);

// From catalogue_m to catalogue_m + scale (located_m - catalogue_m), ECEF in, geodetic
// out (a straight segment in ECEF: lat/lon of its ends).
std::array<Geodetic, 2> ScaledErrorVector(const Eigen::Vector3d& catalogue_m,
                                          const Eigen::Vector3d& located_m, double scale);

// The four corners of image `image` (the outer pixel edges, in the order (-0.5, -0.5),
// (cols - 0.5, -0.5), (cols - 0.5, rows - 0.5), (-0.5, rows - 0.5)) on `terrain`, or on
// the ellipsoid when it is null. False with *error naming the image and the corner.
bool ImageFootprint(const GeorefContext& context, int image, const TerrainGrid* terrain,
                    std::array<Geodetic, 4>* corners, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_GROUND_SHAPES_H_
