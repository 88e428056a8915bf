// Brown-Conrady lens distortion in the OpenCV convention (FLIGHT-DATA.md "camera.csv"),
// acting on normalised image coordinates x = -d1/d3, y = d2/d3 of a direction d from O
// to the point in K (so u = f x, v = f y), r2 = x^2 + y^2:
//   xd = x (1 + k1 r2 + k2 r2^2 + k3 r2^3) + 2 p1 x y + p2 (r2 + 2 x^2)
//   yd = y (1 + k1 r2 + k2 r2^2 + k3 r2^3) + p1 (r2 + 2 y^2) + 2 p2 x y
// All quantities are unitless (normalised coordinates); coefficients are absolute.
#ifndef BORESIGHT_BA_GEOMETRY_LENS_DISTORTION_H_
#define BORESIGHT_BA_GEOMETRY_LENS_DISTORTION_H_

#include <Eigen/Core>
#include <string>

namespace boresight {

// Jacobian of (xd, yd) w.r.t. the coefficients, columns k1, k2, k3, p1, p2.
using Matrix25 = Eigen::Matrix<double, 2, 5>;

struct BrownConrady {
  static constexpr int kSize = 5;       // k1, k2, k3, p1, p2
  double k1 = 0.0, k2 = 0.0, k3 = 0.0;  // radial
  double p1 = 0.0, p2 = 0.0;            // decentering (tangential)

  // From [k1 k2 k3 p1 p2].
  static BrownConrady FromArray(const double* coefficients);
  // Every coefficient exactly 0: no distortion (the pinhole camera).
  bool IsZero() const {
    return k1 == 0.0 && k2 == 0.0 && k3 == 0.0 && p1 == 0.0 && p2 == 0.0;
  }
  // "k1=..., k2=..., k3=..., p1=..., p2=..." (17 significant digits), for messages.
  std::string Describe() const;

  // xd - x, written so that with every coefficient zero it is exactly +-0: the pinhole
  // model is then reproduced to the last bit by x + Displacement(x).
  Eigen::Vector2d Displacement(const Eigen::Vector2d& x) const;
  // (xd, yd) = x + Displacement(x); optionally J_xd_x (2x2, exactly the identity when
  // every coefficient is zero) and J_xd_c (2x5, columns k1, k2, k3, p1, p2).
  Eigen::Vector2d Distort(const Eigen::Vector2d& x, Eigen::Matrix2d* J_xd_x = nullptr,
                          Matrix25* J_xd_c = nullptr) const;
};

// Newton on the forward map: x_{n+1} = x_n + J_xd_x(x_n)^-1 (xd - Distort(x_n)), from
// x_0 = xd. Converged when |Distort(x) - xd|_inf <= tolerance (1 + |xd|_inf): 1e-14 is
// 2e-9 px for a focal length of 2e5 px and far below any pixel for a wide field.
struct UndistortOptions {
  double tolerance = 1e-14;
  int max_iterations = 20;  // Newton needs 3-6 for realistic distortion
};

// The x with Distort(x) = xd. False, with *error naming the coefficients and xd, when
// det J_xd_x <= 0 at an iterate (the forward map folds there: no unique inverse), or the
// iteration does not converge within max_iterations (or meets a non-finite value).
bool Undistort(const BrownConrady& distortion, const Eigen::Vector2d& xd,
               Eigen::Vector2d* x, std::string* error,
               const UndistortOptions& options = {});

// Whether the distortion is monotone in r along every direction out to `max_radius`
// (the normalised radius of the frame's corner, > 0): det J_xd_x > 0 and |xd| strictly
// increasing with r. Checked on rays every 1 deg at max_radius / 1024 steps (a fold of
// this low-order polynomial is a curve across many samples), the first failing step
// bisected to 1e-12 max_radius; about 4e5 evaluations, a few ms, once per camera.
// False, with *why naming the coefficients, the radius where it folds and the direction,
// when it is not (a caller refuses such a camera: its images would have points with two
// pixels or none).
bool IsInvertibleOver(const BrownConrady& distortion, double max_radius,
                      std::string* why);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOMETRY_LENS_DISTORTION_H_
