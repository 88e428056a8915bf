// truth/ of an image set (written by the simulator, never read by an adjustment):
// cameras.csv, points.csv and images.csv, each row naming an id of the set.
#ifndef BORESIGHT_IO_TRUTH_IO_H_
#define BORESIGHT_IO_TRUTH_IO_H_

#include <string>

#include "ba/model/image_set.h"

namespace boresight::io {

// Reads the three files of `truth_dir`; ids must exist in `set` and be unique per file.
bool ReadTruth(const std::string& truth_dir, const ImageSet& set, Truth* truth,
               std::string* error);

// Writes the three files into the existing directory `truth_dir`.
bool WriteTruth(const Truth& truth, const std::string& truth_dir, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_TRUTH_IO_H_
