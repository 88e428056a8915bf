// The measured geometry of one exposure in the Earth-fixed frame J: the star tracker's
// C_JE (C_JI(t) C_IE for an inertial attitude, or the file's C_JE) and the GPS position.
#ifndef BORESIGHT_BA_MODEL_EXPOSURE_H_
#define BORESIGHT_BA_MODEL_EXPOSURE_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ba/model/image_set.h"

namespace boresight {

struct Exposure {
  Eigen::Matrix3d c_je = Eigen::Matrix3d::Identity();  // E -> J, measured
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // O in J, measured
};

// Exposures of every image of the set, in image order. Returns false with *error
// ("images.csv: image 'id': ...") when an image time lies outside a given EOP table.
bool ComputeExposures(const ImageSet& set, std::vector<Exposure>* exposures,
                      std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_EXPOSURE_H_
