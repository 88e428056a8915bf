// A boresight that changes over a campaign (FLIGHT-DATA.md "Boresight that changes over
// time"): theta(t) = theta0 + rate (t - t0) + sum_{k=1..K} [a_k cos(k u) + b_k sin(k u)],
// t0 the set's first exposure, u the argument of latitude at the exposure. The model is
// linear in its terms: theta_i = sum_j basis_j(i) term_j with basis_0 = 1, so each
// exposure's theta is a fixed combination of 3-vectors the estimation core holds. Units
// inside: rad for every term, rad per day for the rate (its basis is days since t0).
#ifndef BORESIGHT_BA_MODEL_THETA_MODEL_H_
#define BORESIGHT_BA_MODEL_THETA_MODEL_H_

#include <Eigen/Core>
#include <string>
#include <vector>

namespace boresight {

constexpr double kSecondsPerDay = 86400.0;

struct ThetaModel {
  bool drift = false;  // a rate term
  int harmonics = 0;   // K: orbit-periodic terms cos(k u), sin(k u), k = 1..K

  bool IsConstant() const { return !drift && harmonics == 0; }
  // Terms after theta0, in the order of theta_model.csv: "rate_per_day" (drift), then
  // "cos1", "sin1", "cos2", ...
  std::vector<std::string> TermNames() const;
  int TermCount() const { return (drift ? 1 : 0) + 2 * harmonics; }
  // The basis of those terms at an exposure `days` after t0 with argument of latitude
  // u_rad (theta0's basis, 1, is not included).
  std::vector<double> Basis(double days, double u_rad) const;
  // theta at that exposure from theta0 and the further terms (TermCount() of them).
  Eigen::Vector3d Evaluate(const Eigen::Vector3d& theta0,
                           const std::vector<Eigen::Vector3d>& terms, double days,
                           double u_rad) const;
  bool NeedsOrbitPhase() const { return harmonics > 0; }
};

constexpr int kMaxThetaHarmonics = 4;

// "constant" | "drift" | "orbital:K" | "drift+orbital:K" (K = 1..kMaxThetaHarmonics) ->
// model. False with *why ("expected constant, drift, orbital:K or drift+orbital:K
// (K 1 to 4), found ...") otherwise.
bool ParseThetaModel(const std::string& text, ThetaModel* model, std::string* why);
std::string ThetaModelName(const ThetaModel& model);  // the text ParseThetaModel reads

// Terms of model `from` (values in its TermNames order) in the order of model `to`:
// a term both have keeps its value, a term only `to` has is zero (the truth of a term
// the simulation did not have).
std::vector<Eigen::Vector3d> TermsInModel(const ThetaModel& from,
                                          const std::vector<Eigen::Vector3d>& terms,
                                          const ThetaModel& to);

// The nested models from constant up to `model`, each adding one group of terms:
// constant, drift (when model has it), then orbital:1..K on top (the model-choice test
// compares neighbours of this chain).
std::vector<ThetaModel> NestedThetaModels(const ThetaModel& model);

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_THETA_MODEL_H_
