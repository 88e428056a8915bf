// The estimation-core entries of an image set's cameras, images and markers, shared by
// every spec built from a set (calibration, the joint adjustment, one point's location):
// one rule for what the set's sigmas mean. A sigma > 0 is a prior and the block is
// estimated with it (when the caller estimates that kind); 0 or absent means known
// exactly and the block is held, never given an infinite weight.
#ifndef BORESIGHT_BA_CALIB_SPEC_ENTRIES_H_
#define BORESIGHT_BA_CALIB_SPEC_ENTRIES_H_

#include <vector>

#include <Eigen/Core>

#include "ba/calib/interior_selection.h"
#include "ba/estimation/problem_spec.h"
#include "ba/model/exposure.h"
#include "ba/model/image_set.h"

namespace boresight {

// Camera c at the model (theta 0, df 0, its camera.csv interior orientation), `held`
// angles; df with the camera's sigma_focal_rel prior when estimate_focal; each interior
// parameter selected by `interior` with its camera.csv prior (sigma > 0), the rest held.
CameraSpec CameraEntry(const ImageSet& set, int c, const Eigen::Vector3i& held,
                       bool estimate_focal, const InteriorSelection& interior);

// Image i at its measured pose (corrections 0), its star-tracker and GPS priors when
// estimated.
ImageSpec ImageEntry(const ImageSet& set, const std::vector<Exposure>& exposures, int i,
                     bool estimate_attitude, bool estimate_position);

// Every camera and image of the set as above, appended to spec->cameras and
// spec->images (spec indices are the set's), the star-tracker priors independent (for
// a telemetry set the caller makes them joint: ba/calib/star_tracker_correlation.h).
void AddCameraAndImageEntries(const ImageSet& set, const std::vector<Exposure>& exposures,
                              const std::vector<Eigen::Vector3i>& held, bool estimate_focal,
                              const InteriorSelection& interior, bool estimate_attitudes, bool estimate_positions,
                              ProblemSpec* spec);

// Point k starting at `catalogue_m`: with `estimate` and all three ENU sigmas of
// points.csv, free with that catalogue prior; else held there.
PointSpec MarkerEntry(const ImageSet& set, int k, const Eigen::Vector3d& catalogue_m,
                      bool estimate);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_SPEC_ENTRIES_H_
