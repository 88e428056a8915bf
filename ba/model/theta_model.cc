// The theta model's terms, basis and names (see theta_model.h).
#include "ba/model/theta_model.h"

#include <cmath>
#include <cstdlib>

namespace boresight {

std::vector<std::string> ThetaModel::TermNames() const {
  std::vector<std::string> names;
  if (drift) names.push_back("rate_per_day");
  for (int k = 1; k <= harmonics; ++k) {
    names.push_back("cos" + std::to_string(k));
    names.push_back("sin" + std::to_string(k));
  }
  return names;
}

std::vector<double> ThetaModel::Basis(double days, double u_rad) const {
  std::vector<double> basis;
  if (drift) basis.push_back(days);
  for (int k = 1; k <= harmonics; ++k) {
    basis.push_back(std::cos(k * u_rad));
    basis.push_back(std::sin(k * u_rad));
  }
  return basis;
}

Eigen::Vector3d ThetaModel::Evaluate(const Eigen::Vector3d& theta0,
                                     const std::vector<Eigen::Vector3d>& terms,
                                     double days, double u_rad) const {
  const std::vector<double> basis = Basis(days, u_rad);
  Eigen::Vector3d theta = theta0;
  for (size_t j = 0; j < basis.size() && j < terms.size(); ++j)
    theta += basis[j] * terms[j];
  return theta;
}

bool ParseThetaModel(const std::string& text, ThetaModel* model, std::string* why) {
  ThetaModel m;
  std::string rest = text;
  bool ok = true;
  if (rest == "constant") {
    rest.clear();
  } else if (rest == "drift") {
    m.drift = true;
    rest.clear();
  } else {
    if (rest.rfind("drift+", 0) == 0) {
      m.drift = true;
      rest = rest.substr(6);
    }
    ok = rest.rfind("orbital:", 0) == 0;
    if (ok) {
      const std::string k = rest.substr(8);
      ok = k.size() == 1 && k[0] >= '1' && k[0] <= '0' + kMaxThetaHarmonics;
      if (ok) m.harmonics = k[0] - '0';
    }
  }
  if (!ok) {
    *why = "expected constant, drift, orbital:K or drift+orbital:K (K 1 to " +
           std::to_string(kMaxThetaHarmonics) + "), found '" + text + "'";
    return false;
  }
  *model = m;
  return true;
}

std::string ThetaModelName(const ThetaModel& model) {
  if (model.harmonics == 0) return model.drift ? "drift" : "constant";
  const std::string orbital = "orbital:" + std::to_string(model.harmonics);
  return model.drift ? "drift+" + orbital : orbital;
}

std::vector<Eigen::Vector3d> TermsInModel(const ThetaModel& from,
                                          const std::vector<Eigen::Vector3d>& terms,
                                          const ThetaModel& to) {
  const std::vector<std::string> a = from.TermNames(), b = to.TermNames();
  std::vector<Eigen::Vector3d> out(b.size(), Eigen::Vector3d::Zero());
  for (size_t j = 0; j < b.size(); ++j)
    for (size_t k = 0; k < a.size() && k < terms.size(); ++k)
      if (a[k] == b[j]) out[j] = terms[k];
  return out;
}

std::vector<ThetaModel> NestedThetaModels(const ThetaModel& model) {
  std::vector<ThetaModel> chain{ThetaModel{}};
  if (model.drift) chain.push_back(ThetaModel{true, 0});
  for (int k = 1; k <= model.harmonics; ++k) chain.push_back(ThetaModel{model.drift, k});
  return chain;
}

}  // namespace boresight
