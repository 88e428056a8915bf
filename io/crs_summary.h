// What `boresight validate` says of a set's reference systems (FLIGHT-DATA.md
// "Coordinates in other reference systems"): crs.txt's system as PROJ names it, the
// transformation to WGS 84 it uses, and the range of h_m - h_crs over the points (the
// geoid undulation where h_crs is an orthometric height).
#ifndef BORESIGHT_IO_CRS_SUMMARY_H_
#define BORESIGHT_IO_CRS_SUMMARY_H_

#include <string>

#include "ba/model/image_set.h"

namespace boresight::io {

// Lines ending in '\n'; empty for a set without crs.txt (its output stays as before).
// False with *error when crs.txt's system no longer transforms (it did on read).
bool CrsSummaryText(const ImageSet& set, std::string* text, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_CRS_SUMMARY_H_
