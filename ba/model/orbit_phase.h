// Where each exposure lies on the campaign's clock and on its orbit, for a boresight that
// changes over time (ba/model/theta_model.h): days since the set's first exposure and
// the argument of latitude u, from the exposure's ITRS position turned to GCRS with the
// set's EOP. The plane of the orbit comes from the velocity when the exposure has one
// (telemetry: v_I = C_JI^T (v_J + Omega x r_J)), else from the position of the nearest
// other exposure within kPhaseNeighbourS of it (images.csv poses: both lie in the plane
// of a pass, and time order gives the direction of motion).
#ifndef BORESIGHT_BA_MODEL_ORBIT_PHASE_H_
#define BORESIGHT_BA_MODEL_ORBIT_PHASE_H_

#include <string>
#include <vector>

#include "ba/model/exposure.h"
#include "ba/model/image_set.h"

namespace boresight {

constexpr double kPhaseNeighbourS = 600.0;

struct OrbitPhase {
  double days = 0.0;   // since t0: the earliest exposure epoch of the set, or as given
  bool has_u = false;  // false: no velocity and no other exposure within kPhaseNeighbourS
  double u_rad = 0.0;  // [0, 2 pi)
};

// Per image of `set` (exposures as ComputeExposures gives them), days counted from *t0
// when given (a calibration's epoch applied to another set), else from the set's
// earliest exposure. False with *error only when an epoch lies outside the set's EOP
// table (ComputeExposures has checked that).
bool ComputeOrbitPhases(const ImageSet& set, const std::vector<Exposure>& exposures,
                        std::vector<OrbitPhase>* phases, std::string* error,
                        const UtcTime* t0 = nullptr);

// The earliest exposure epoch (t0 of a theta model); exposures must not be empty.
UtcTime EarliestEpoch(const std::vector<Exposure>& exposures);

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_ORBIT_PHASE_H_
