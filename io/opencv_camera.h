// OpenCV's camera calibration file: a cv::FileStorage file (YAML or JSON) with
// image_width, image_height, camera_matrix (3x3 K = [fx 0 cx; 0 fy cy; 0 0 1], pixels)
// and distortion_coefficients (k1 k2 p1 p2 [k3], OpenCV's order), read strictly and
// written so that cv::FileStorage reads it. OpenCV's pixel grid, normalised coordinates
// and Brown-Conrady coefficients are ours unchanged (docs/camera-import.md derives it),
// so the mapping to a Camera only multiplies the focal length by the pixel pitch.
#ifndef BORESIGHT_IO_OPENCV_CAMERA_H_
#define BORESIGHT_IO_OPENCV_CAMERA_H_

#include <string>

#include "ba/geometry/lens_distortion.h"
#include "ba/model/camera_model.h"
#include "ba/model/image_set.h"

namespace boresight::io {

// What boresight models of an OpenCV calibration: square pixels (fx = fy), no skew, the
// five Brown-Conrady terms. The reader refuses anything else.
struct OpenCvCamera {
  int image_width = 0, image_height = 0;  // px, > 0
  double f_px = 0.0;                      // fx = fy, px, > 0
  double cx_px = 0.0, cy_px = 0.0;        // K[0][2], K[1][2]: column, row of the axis
  BrownConrady distortion;                // by name: OpenCV's k1 k2 p1 p2 k3
};

// fx and fy may differ by this much, relative, and are then averaged; beyond it the
// pixels are not square and the file is refused. The skew K[0][1] may be this times fx.
constexpr double kOpenCvSquarePixelTolerance = 1e-6;

// Parses the text of a FileStorage file; `path` names it in messages. JSON when the
// first character that is not blank (or a UTF-8 byte-order mark) is '{', otherwise
// YAML (with OpenCV's `%YAML:1.0` header or none); XML is refused. Keys other than the
// four are read past (calibration tools add their own: nframes, image_points); nesting
// beyond 100 levels, or more than 100,000 values under the four keys, is refused.
// False with *error = "path[:line]: [key: ]expected ..., found ..." (the line where the
// parser gives one: always for YAML, for JSON on a syntax error).
bool ParseOpenCvCamera(const std::string& text, const std::string& path,
                       OpenCvCamera* camera, std::string* error);
// The same for the file `path` (a regular file of at most 16 MiB).
bool ReadOpenCvCamera(const std::string& path, OpenCvCamera* camera, std::string* error);

enum class OpenCvFormat { kYaml, kJson };
// The file as cv::FileStorage writes it: the four keys, matrices of dt d, every number
// with 17 significant digits (%.16e, as OpenCV prints doubles), so it reads back exactly.
std::string OpenCvCameraText(const OpenCvCamera& camera, OpenCvFormat format);

// The camera of DATASET.md for pixel pitch `pixel_m` (> 0): focal_m = f_px * pixel_m,
// cols, rows, principal point and distortion as they are. Id, q_ek and the priors are
// left at their defaults (identity, 0 = known) for the caller to set.
Camera CameraFromOpenCv(const OpenCvCamera& opencv, double pixel_m);
// The inverse for focal length `focal_m` and the interior orientation `interior` (the
// camera's own, or a calibration's): f_px = focal_m / pixel_m, exact to 1 ulp
// (focal_m / pixel_m need not give back the fx that made focal_m = fx * pixel_m).
OpenCvCamera OpenCvFromCamera(const Camera& camera, double focal_m,
                              const InteriorOrientation& interior);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_OPENCV_CAMERA_H_
