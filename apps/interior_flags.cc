// --estimate_interior (see interior_flags.h).
#include "apps/interior_flags.h"

DEFINE_string(estimate_interior, "all",
              "interior orientation to estimate, each only where camera.csv gives its prior "
              "sigma (sigma_cx_px .. sigma_p2): all | none | a list of cx,cy,k1,k2,k3,p1,p2");

namespace boresight::app {

bool InteriorFromFlags(InteriorSelection* selection, std::string* why) {
  if (ParseInteriorSelection(FLAGS_estimate_interior, selection, why)) return true;
  *why = "--estimate_interior: " + *why;
  return false;
}

}  // namespace boresight::app
