// Off-nadir rather than pitch: a signed pitch needs the along-track direction (the
// velocity), which an image set does not carry; the unsigned angle to nadir does not.
#include "ba/model/summary.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "ba/geometry/wgs84.h"
#include "ba/model/exposure.h"

namespace boresight {
namespace {

CountStats Stats(std::vector<int> counts) {
  CountStats s;
  if (counts.empty()) return s;
  std::sort(counts.begin(), counts.end());
  const size_t n = counts.size();
  s.min = counts.front();
  s.max = counts.back();
  s.median = n % 2 == 1 ? counts[n / 2] : 0.5 * (counts[n / 2 - 1] + counts[n / 2]);
  return s;
}

}  // namespace

double OffNadirAngle(const Eigen::Matrix3d& c_je, const Eigen::Matrix3d& c_ek,
                     const Eigen::Vector3d& position_m) {
  const Eigen::Vector3d look = -(c_je * c_ek * Eigen::Vector3d::UnitZ());
  const Geodetic below = GeodeticFromEcef(position_m);
  const Eigen::Vector3d nadir = -EcefFromEnu(below.lat_rad, below.lon_rad).col(2);
  // atan2 of |cross| and dot keeps precision near 0, where acos of the dot does not.
  return std::atan2(look.cross(nadir).norm(), look.dot(nadir));
}

ImageSetSummary Summarize(const ImageSet& set) {
  ImageSetSummary s;
  for (const Camera& c : set.cameras)
    s.cameras.push_back({c.id, c.focal_m, c.pixel_m, c.cols, c.rows});

  s.num_images = static_cast<int>(set.images.size());
  if (!set.images.empty()) {
    const Image* first = &set.images.front();
    const Image* last = first;
    for (const Image& im : set.images) {
      (im.attitude_frame == AttitudeFrame::kInertial ? s.num_inertial_attitude
                                                     : s.num_earth_fixed_attitude)++;
      if (SecondsBetween(im.time, first->time) > 0.0) first = &im;
      if (SecondsBetween(last->time, im.time) > 0.0) last = &im;
    }
    s.first_t_utc = first->t_utc;
    s.last_t_utc = last->t_utc;
    s.time_span_s = SecondsBetween(first->time, last->time);
  }

  std::vector<Exposure> exposures;
  if (ComputeExposures(set, &exposures, &s.off_nadir_error)) {
    for (size_t i = 0; i < set.images.size(); ++i) {
      const Image& im = set.images[i];
      const int camera = im.camera >= 0 ? im.camera : set.CameraIndex(im.camera_id);
      if (camera < 0 || camera >= static_cast<int>(set.cameras.size())) {
        s.off_nadir_rad.clear();
        s.off_nadir_error = "image '" + im.id + "': unknown camera '" + im.camera_id + "'";
        break;
      }
      s.off_nadir_rad.push_back(OffNadirAngle(exposures[i].c_je,
                                              set.cameras[camera].CekModel(),
                                              exposures[i].position_m));
    }
    if (!s.off_nadir_rad.empty()) {
      const auto [lo, hi] = std::minmax_element(s.off_nadir_rad.begin(), s.off_nadir_rad.end());
      s.off_nadir_min_rad = *lo;
      s.off_nadir_max_rad = *hi;
    }
  }

  for (const Point& p : set.points) {
    switch (p.role) {
      case PointRole::kControl: ++s.num_control; break;
      case PointRole::kCheck: ++s.num_check; break;
      case PointRole::kObject:
        ++s.num_object;
        s.num_objects_with_position += p.has_position;
        break;
    }
  }

  s.num_observations = static_cast<int>(set.observations.size());
  std::vector<int> per_image(set.images.size(), 0);
  std::vector<std::set<int>> images_of_point(set.points.size());
  for (const Observation& o : set.observations) {
    const int image = o.image >= 0 ? o.image : set.ImageIndex(o.image_id);
    const int point = o.point >= 0 ? o.point : set.PointIndex(o.point_id);
    if (image >= 0 && image < static_cast<int>(per_image.size())) ++per_image[image];
    if (point >= 0 && point < static_cast<int>(images_of_point.size()))
      images_of_point[point].insert(image);
  }
  s.observations_per_image = Stats(per_image);
  for (size_t i = 0; i < set.points.size(); ++i) {
    if (images_of_point[i].size() >= 2) continue;
    if (s.num_points_in_fewer_than_two_images++ < ImageSetSummary::kMaxListedIds)
      s.points_in_fewer_than_two_images.push_back(set.points[i].id);
  }

  s.eop_present = !set.eop.empty();
  s.eop_rows = static_cast<int>(set.eop.rows().size());
  if (s.eop_present) {
    s.eop_first_date = set.eop.rows().front().date;
    s.eop_last_date = set.eop.rows().back().date;
  }
  s.truth_present = set.truth.has_value();
  return s;
}

}  // namespace boresight
