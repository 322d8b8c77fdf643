#include "rcbf/control/system.hpp"

#include <stdexcept>
#include <string>

namespace rcbf::control {
namespace {

void requireSize(const char* field, Eigen::Index got, Eigen::Index expected) {
  if (got != expected)
    throw std::invalid_argument(std::string("AffineTerms.") + field + ": size " + std::to_string(got) +
                                ", expected " + std::to_string(expected));
}

template <class M>
void requireFinite(const char* field, const M& v) {
  if (!v.allFinite()) throw std::invalid_argument(std::string("AffineTerms.") + field + ": non-finite value");
}

}  // namespace

void validate(const Dimensions& d) {
  auto nonneg = [](const char* f, int v) {
    if (v < 0) throw std::invalid_argument(std::string("Dimensions.") + f + " = " + std::to_string(v) + ", expected >= 0");
  };
  nonneg("n_state", d.n_state);
  nonneg("n_barriers", d.n_barriers);
  nonneg("n_constraints", d.n_constraints);
  if (d.n_outputs < 1)
    throw std::invalid_argument("Dimensions.n_outputs = " + std::to_string(d.n_outputs) + ", expected >= 1");
  if (d.n_inputs != d.n_outputs)
    throw std::invalid_argument("Dimensions.n_inputs = " + std::to_string(d.n_inputs) +
                                ", expected n_outputs = " + std::to_string(d.n_outputs) +
                                " (square decoupling matrix, eq. 3)");
}

void AffineTerms::resize(const Dimensions& d) {
  rcbf::control::validate(d);
  const int m = d.n_outputs, nb = d.n_barriers, k = d.n_constraints;
  y.setZero(m);
  dy.setZero(m);
  Lf2y.setZero(m);
  LgLfy.setZero(m, m);
  h.setZero(nb);
  Lfh.setZero(nb);
  Lgh.setZero(nb, m);
  Acu.setZero(k, m);
  bcu.setZero(k);
}

void AffineTerms::validate(const Dimensions& d) const {
  const int m = d.n_outputs, nb = d.n_barriers, k = d.n_constraints;
  requireSize("y", y.size(), m);
  requireSize("dy", dy.size(), m);
  requireSize("Lf2y", Lf2y.size(), m);
  requireSize("LgLfy.rows", LgLfy.rows(), m);
  requireSize("LgLfy.cols", LgLfy.cols(), m);
  requireSize("h", h.size(), nb);
  requireSize("Lfh", Lfh.size(), nb);
  requireSize("Lgh.rows", Lgh.rows(), nb);
  requireSize("Lgh.cols", Lgh.cols(), nb > 0 ? m : Lgh.cols());
  requireSize("Acu.rows", Acu.rows(), k);
  requireSize("Acu.cols", Acu.cols(), k > 0 ? m : Acu.cols());
  requireSize("bcu", bcu.size(), k);
  requireFinite("y", y);
  requireFinite("dy", dy);
  requireFinite("Lf2y", Lf2y);
  requireFinite("LgLfy", LgLfy);
  requireFinite("h", h);
  requireFinite("Lfh", Lfh);
  requireFinite("Lgh", Lgh);
  requireFinite("Acu", Acu);
  requireFinite("bcu", bcu);
}

}  // namespace rcbf::control
