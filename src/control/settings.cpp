#include "rcbf/control/controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcbf::control {
namespace {

void positive(const char* field, double v) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("ControllerSettings.") + field + " = " + std::to_string(v) +
                                ", expected finite and > 0");
}

}  // namespace

const char* toString(Fallback f) {
  switch (f) {
    case Fallback::None: return "none";
    case Fallback::SlackQp: return "slack-qp";
    case Fallback::Saturation: return "saturation";
  }
  return "unknown";
}

void ControllerSettings::validate(const Dimensions& dims) const {
  rcbf::control::validate(dims);
  if (!(eps > 0.0 && eps < 1.0))
    throw std::invalid_argument("ControllerSettings.eps = " + std::to_string(eps) + ", expected in (0, 1) (eq. 7)");
  positive("p", p);
  positive("p1", p1);
  positive("p2", p2);
  positive("fallback_weight", fallback_weight);
  if (!(min_rcond >= 0.0)) throw std::invalid_argument("ControllerSettings.min_rcond must be >= 0");
  if (!barriers.empty() && static_cast<int>(barriers.size()) != dims.n_barriers)
    throw std::invalid_argument("ControllerSettings.barriers: " + std::to_string(barriers.size()) +
                                " entries, expected 0 or n_barriers = " + std::to_string(dims.n_barriers));
  for (std::size_t j = 0; j < barriers.size(); ++j) {
    const BarrierSettings& b = barriers[j];
    if (!(b.gamma > 0.0) || !std::isfinite(b.gamma))
      throw std::invalid_argument("ControllerSettings.barriers[" + std::to_string(j) + "].gamma = " +
                                  std::to_string(b.gamma) + ", expected finite and > 0");
    if (!(b.h_floor >= 0.0) || !std::isfinite(b.h_floor))
      throw std::invalid_argument("ControllerSettings.barriers[" + std::to_string(j) + "].h_floor must be finite and >= 0");
  }
  const int m = dims.n_outputs;
  if (u_min.size() != u_max.size())
    throw std::invalid_argument("ControllerSettings.u_min / u_max: sizes " + std::to_string(u_min.size()) + " and " +
                                std::to_string(u_max.size()) + ", expected both 0 or both " + std::to_string(m));
  if (u_min.size() != 0 && u_min.size() != m)
    throw std::invalid_argument("ControllerSettings.u_min: size " + std::to_string(u_min.size()) + ", expected " +
                                std::to_string(m));
  for (Eigen::Index i = 0; i < u_min.size(); ++i) {
    if (std::isnan(u_min(i)) || std::isnan(u_max(i)) || !(u_min(i) <= u_max(i)) || u_min(i) == qp::kInf ||
        u_max(i) == -qp::kInf)
      throw std::invalid_argument("ControllerSettings.u_min[" + std::to_string(i) + "] = " + std::to_string(u_min(i)) +
                                  ", u_max = " + std::to_string(u_max(i)) + ": expected u_min <= u_max");
  }
  if (qp.max_iterations < 1) throw std::invalid_argument("ControllerSettings.qp.max_iterations must be >= 1");
}

}  // namespace rcbf::control
