// Which interior-orientation parameters a run may estimate (`--estimate_interior`):
// a parameter is estimated when it is selected here AND camera.csv gives it a prior
// sigma > 0 (FLIGHT-DATA.md: "0 or absent = known"); every other one is held at its
// camera.csv value. The default selects all, so the camera file alone decides.
#ifndef BORESIGHT_BA_CALIB_INTERIOR_SELECTION_H_
#define BORESIGHT_BA_CALIB_INTERIOR_SELECTION_H_

#include <bitset>
#include <string>

namespace boresight {

// In the order of the estimation's interior block (residuals/collinearity_residual.h).
constexpr int kInteriorParameters = 7;
// "cx", "cy", "k1", "k2", "k3", "p1", "p2" for j = 0..6.
const char* InteriorParameterName(int j);

struct InteriorSelection {
  std::bitset<kInteriorParameters> selected = std::bitset<kInteriorParameters>().set();
  bool operator==(const InteriorSelection& o) const { return selected == o.selected; }
};

// "all", "none" or a comma-separated list of names (e.g. "cx,cy,k1"), each at most once.
// False with *why naming the first word that is not one of them.
bool ParseInteriorSelection(const std::string& text, InteriorSelection* selection,
                            std::string* why);
// The inverse: "all", "none" or the list in block order.
std::string InteriorSelectionText(const InteriorSelection& selection);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_INTERIOR_SELECTION_H_
