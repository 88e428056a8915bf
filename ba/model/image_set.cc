// Linear id look-ups (image sets are read once and indexed by the reader, so these are
// for tools and tests, not inner loops) and the camera's interior accessors.
#include "ba/model/image_set.h"

namespace boresight {
namespace {
template <typename T>
int FindById(const std::vector<T>& items, const std::string& id) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].id == id) return static_cast<int>(i);
  return -1;
}
}  // namespace

Eigen::Matrix<double, 7, 1> Camera::InteriorSigmas() const {
  Eigen::Matrix<double, 7, 1> s;
  s << sigma_cx_px, sigma_cy_px, sigma_k1, sigma_k2, sigma_k3, sigma_p1, sigma_p2;
  return s;
}

bool Camera::HasInterior() const {
  const BrownConrady& d = distortion;
  return !d.IsZero() || InteriorSigmas().any();
}

const char* PointRoleName(PointRole role) {
  switch (role) {
    case PointRole::kControl: return "control";
    case PointRole::kCheck: return "check";
    case PointRole::kObject: return "object";
  }
  return "?";
}

int ImageSet::CameraIndex(const std::string& id) const { return FindById(cameras, id); }
int ImageSet::ImageIndex(const std::string& id) const { return FindById(images, id); }
int ImageSet::PointIndex(const std::string& id) const { return FindById(points, id); }

}  // namespace boresight
