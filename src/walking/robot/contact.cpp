#include "rcbf/walking/robot/contact.hpp"

#include <stdexcept>
#include <string>

namespace rcbf::walking {

ContactLimits contactLimits(const Rabbit& rabbit, double normal_fraction, double friction) {
  if (!(normal_fraction >= 0.0))
    throw std::invalid_argument("contact: normal force fraction of m g must be >= 0, got " +
                                std::to_string(normal_fraction));
  if (!(friction > 0.0))
    throw std::invalid_argument("contact: friction coefficient must be > 0, got " + std::to_string(friction));
  const walking::Description& d = rabbit.description();
  return {normal_fraction * d.totalMass() * d.gravity, friction};
}

ContactRows contactRows(const GroundReaction& r, const ContactLimits& lim) {
  const double k = lim.friction;
  const auto AF = r.A.row(0), AN = r.A.row(1);
  const double bF = r.b(0), bN = r.b(1);
  ContactRows c;
  c.A.row(0) = -AN;
  c.b(0) = bN - lim.min_normal;
  c.A.row(1) = AF - k * AN;
  c.b(1) = k * bN - bF;
  c.A.row(2) = -AF - k * AN;
  c.b(2) = k * bN + bF;
  return c;
}

Eigen::Vector3d contactMargins(const Vec2& lambda, const ContactLimits& lim) {
  const double F = lambda(0), N = lambda(1);
  return {N - lim.min_normal, lim.friction * N - F, lim.friction * N + F};
}

}  // namespace rcbf::walking
