#include "rcbf/hybrid/system.hpp"

#include <stdexcept>

namespace rcbf::hybrid {

double ResetResult::diagnostic(const std::string& name) const {
  for (const auto& [key, value] : diagnostics)
    if (key == name) return value;
  throw std::invalid_argument("ResetResult: no diagnostic named '" + name + "'");
}

ResetResult HybridSystem::reset(int i, double, const ConstVecRef& x_minus) {
  if (guardCount() > 0)
    throw std::logic_error("HybridSystem: guard " + std::to_string(i) + " fired but reset() is not overridden");
  ResetResult r;
  r.x_plus = x_minus;
  return r;
}

}  // namespace rcbf::hybrid
