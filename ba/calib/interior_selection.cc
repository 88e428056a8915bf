// Parsing of --estimate_interior (see interior_selection.h).
#include "ba/calib/interior_selection.h"

#include <sstream>

namespace boresight {

const char* InteriorParameterName(int j) {
  static const char* const kNames[kInteriorParameters] = {"cx", "cy", "k1", "k2",
                                                          "k3", "p1", "p2"};
  return j >= 0 && j < kInteriorParameters ? kNames[j] : "?";
}

bool ParseInteriorSelection(const std::string& text, InteriorSelection* selection,
                            std::string* why) {
  InteriorSelection s;
  if (text == "all") {
    *selection = s;
    return true;
  }
  s.selected.reset();
  if (text == "none") {
    *selection = s;
    return true;
  }
  std::stringstream in(text);
  std::string word;
  bool any = false;
  while (std::getline(in, word, ',')) {
    int j = 0;
    while (j < kInteriorParameters && word != InteriorParameterName(j)) ++j;
    if (j == kInteriorParameters) {
      *why = "expected all, none or a list of cx, cy, k1, k2, k3, p1, p2, found '" + word +
             "' in '" + text + "'";
      return false;
    }
    if (s.selected[j]) {
      *why = "expected each parameter once, found '" + word + "' twice in '" + text + "'";
      return false;
    }
    s.selected.set(j);
    any = true;
  }
  if (!any || text.back() == ',') {
    *why = "expected all, none or a list of cx, cy, k1, k2, k3, p1, p2, found '" + text + "'";
    return false;
  }
  *selection = s;
  return true;
}

std::string InteriorSelectionText(const InteriorSelection& selection) {
  if (selection.selected.all()) return "all";
  if (selection.selected.none()) return "none";
  std::string out;
  for (int j = 0; j < kInteriorParameters; ++j)
    if (selection.selected[j]) out += std::string(out.empty() ? "" : ",") + InteriorParameterName(j);
  return out;
}

}  // namespace boresight
