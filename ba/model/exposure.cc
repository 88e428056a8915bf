// C_JE of each image: the file's Earth-fixed attitude, or C_JI(t) C_IE with the EOP
// table's UT1-UTC and polar motion at the image time.
#include "ba/model/exposure.h"

namespace boresight {

bool ComputeExposures(const ImageSet& set, std::vector<Exposure>* exposures,
                      std::string* error) {
  exposures->clear();
  exposures->reserve(set.images.size());
  for (const Image& image : set.images) {
    Exposure e;
    e.position_m = image.position_m;
    const Eigen::Matrix3d attitude = image.q_attitude.toRotationMatrix();
    if (image.attitude_frame == AttitudeFrame::kEarthFixed) {
      e.c_je = attitude;
    } else {
      EarthOrientation eop;
      std::string why;
      if (!set.eop.At(image.time, &eop, &why)) {
        *error = "images.csv: image '" + image.id + "': " + why;
        return false;
      }
      e.c_je = CelestialToTerrestrial(image.time, eop) * attitude;
    }
    exposures->push_back(e);
  }
  return true;
}

}  // namespace boresight
