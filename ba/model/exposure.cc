// C_JE of each image: the file's Earth-fixed attitude, or C_JI(t) C_IE with the EOP
// table's UT1-UTC and polar motion at the image time; telemetry sets are interpolated.
#include "ba/model/exposure.h"

#include "ba/model/telemetry_exposure.h"

namespace boresight {

bool ComputeExposures(const ImageSet& set, std::vector<Exposure>* exposures,
                      std::string* error) {
  if (set.telemetry) return TelemetryExposures(set, exposures, error);
  for (const Camera& camera : set.cameras) {
    if (camera.HasClock()) {
      // A pose given per image is already the pose of its exposure; moving it by a
      // clock offset needs the motion, which only the streams give.
      *error = "camera.csv: camera '" + camera.id +
               "': expected no time_offset_s or sigma_time_offset_s without telemetry "
               "streams (attitude.csv, ephemeris.csv), found a clock offset with "
               "images.csv poses";
      return false;
    }
  }
  exposures->clear();
  exposures->reserve(set.images.size());
  for (const Image& image : set.images) {
    Exposure e;
    e.position_m = image.position_m;
    e.sigma_st_rad = image.SigmaStRad();
    e.sigma_pos_m = image.sigma_pos_m;
    e.epoch = image.time;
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
