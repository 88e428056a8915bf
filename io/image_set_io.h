// Reader and writer of an image-set directory (DATASET.md): camera.csv, images.csv,
// points.csv, observations.csv, the optional eop.csv, the optional telemetry streams
// (FLIGHT-DATA.md, io/telemetry_io.h) and the optional truth/ folder.
// The reader is strict: every rejection is one line "path:line: expected ..., found
// ..." (with the column where one is at fault). The writer prints each number as its
// shortest round-trip decimal (std::to_chars), so read(write(set)) reproduces every
// number exactly and write(read(write(set))) is byte-identical.
#ifndef BORESIGHT_IO_IMAGE_SET_IO_H_
#define BORESIGHT_IO_IMAGE_SET_IO_H_

#include <string>
#include <vector>

#include "ba/model/image_set.h"

namespace boresight::io {

// Reads the image set in `dir`, resolving ids to indices. Returns false and sets
// *error on the first problem found; *set is then unspecified.
bool ReadImageSet(const std::string& dir, ImageSet* set, std::string* error);

// Writes every file of `set` (eop.csv if the table is non-empty, the stream files and
// an images.csv of exposure times only if set.telemetry is set, truth/ if present) into
// the existing directory `dir`.
bool WriteImageSet(const ImageSet& set, const std::string& dir, std::string* error);

// camera.csv alone, for a command that makes or reads a camera without a whole set
// (`boresight camera`): the same rules as within ReadImageSet / WriteImageSet.
bool ReadCameraCsv(const std::string& path, std::vector<Camera>* cameras,
                   std::string* error);
// The text of camera.csv for `cameras`; false with *error (naming `path`) when a field
// cannot be written so that the reader reads it back (an id with a comma, a NaN).
bool CameraCsvText(const std::vector<Camera>& cameras, const std::string& path,
                   std::string* text, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_IMAGE_SET_IO_H_
