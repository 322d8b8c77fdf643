#include "rcbf/walking/robot/contact.hpp"

#include <cmath>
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

double stanceFootPull(const Rabbit& rabbit, const Vec5& q, const Vec5& dq) {
  const double lf = rabbit.description().femur.length, lt = rabbit.description().tibia.length;
  const double pf = q(4) + q(0), wf = dq(4) + dq(0);
  const double pt = pf + q(2), wt = wf + dq(2);
  return wf * wf * lf * std::cos(pf) + wt * wt * lt * std::cos(pt);
}

ContactRows contactRows(const GroundReaction& r, const ContactLimits& lim, double pull) {
  const double k = lim.friction;
  const auto AF = r.A.row(0), AN = r.A.row(1);
  const double bF = r.b(0), bN = r.b(1);
  ContactRows c;
  c.A.row(0) = -AN;
  c.b(0) = bN - lim.min_normal;
  if (lim.pull_mass > 0.0) c.b(0) -= lim.pull_mass * pull;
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
