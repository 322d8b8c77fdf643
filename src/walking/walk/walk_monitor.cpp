// Failure detection of one stepping-stone run on the true plant.
#include "rcbf/walking/walk/walk_monitor.hpp"

#include "rcbf/control/barrier.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rcbf::walking {

const char* toString(FailureReason r) {
  switch (r) {
    case FailureReason::None: return "none";
    case FailureReason::OutsideStone: return "outside_stone";
    case FailureReason::NormalForce: return "normal_force";
    case FailureReason::Friction: return "friction";
    case FailureReason::HipHeight: return "hip_height";
    case FailureReason::TorsoAngle: return "torso_angle";
    case FailureReason::GroundContact: return "ground_contact";
    case FailureReason::InvalidImpact: return "invalid_impact";
    case FailureReason::TimeLimit: return "time_limit";
    case FailureReason::Simulation: return "simulation";
    case FailureReason::LiftOff: return "lift_off";
    case FailureReason::Slip: return "slip";
    case FailureReason::Stubbed: return "stubbed";
    case FailureReason::Missed: return "missed";
  }
  return "unknown";
}

namespace {
std::string fmt(const char* f, double a, double b) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}
}  // namespace

WalkMonitor::WalkMonitor(const Rabbit& kinematics, const Terrain& terrain, const ExperimentConfig& config,
                         double nominal_mass)
    : kinematics_(kinematics), ws_(kinematics), terrain_(terrain), config_(config),
      mg_(nominal_mass * kinematics.description().gravity) {
  stance_x_ = terrain.stones.front().center;
  stance_z_ = terrain.stones.front().top;
  if (config.plant.kind == PlantKind::Mujoco) face_margin_ = config.plant.mujoco.foot_radius;
  stub_depth_ = kStubDepth + face_margin_;
}

void WalkMonitor::fail(const Failure& f) {
  if (!failure_) failure_ = f;
}

FootstepWindow WalkMonitor::currentWindow() const {
  const int target = std::min(stepsDone() + 1, terrain_.steps());
  return barrierWindow(stepWindow(terrain_, target, stance_x_), config_.barriers);
}

FootstepValues WalkMonitor::footstep(const Vec10& x) {
  const FootstepWindow w = currentWindow();
  const SwingFoot sf = swingFoot(kinematics_, ws_, x);
  const PositionBarrier b1 = footstepG1(w, config_.barriers, sf.p), b2 = footstepG2(w, config_.barriers, sf.p),
                        b3 = footstepG3(w, config_.barriers, sf.p);
  const double gb = config_.controller.gamma_b;
  FootstepValues v;
  v.g1 = b1.g;
  v.g2 = b2.g;
  v.h1 = control::positionBarrierValue(gb, b1.g, b1.dg.dot(sf.v));  // eq. (20)
  v.h2 = control::positionBarrierValue(gb, b2.g, b2.dg.dot(sf.v));
  v.g3 = b3.g;
  v.h3 = control::positionBarrierValue(gb, b3.g, b3.dg.dot(sf.v));
  return v;
}

// The stance-phase contact criteria of one held interval: lift-off, N, |F/N|, slip (in this order).
bool WalkMonitor::checkContact(double t, int step, const ContactInterval& contact) {
  auto& e = extremes_;
  const FailureCriteria& c = config_.failure;
  if (contact.lifted) {
    const double n_ratio = contact.normal_min / mg_;
    e.min_normal_ratio = std::min(e.min_normal_ratio, n_ratio);
    fail({FailureReason::LiftOff, t, step, n_ratio, c.normal_min, n_ratio - c.normal_min,
          "the stance foot lost contact with the ground"});
    return false;
  }
  const double n_ratio = contact.normal_min / mg_;
  e.min_normal_ratio = std::min(e.min_normal_ratio, n_ratio);
  if (n_ratio < c.normal_min) {
    fail({FailureReason::NormalForce, t, step, n_ratio, c.normal_min, n_ratio - c.normal_min,
          fmt("N = %.4g m g < %.4g m g", n_ratio, c.normal_min)});
    return false;
  }
  const double f_ratio = contact.ratio_max;
  e.max_friction_ratio = std::max(e.max_friction_ratio, f_ratio);
  if (f_ratio > c.friction) {
    fail({FailureReason::Friction, t, step, f_ratio, c.friction, c.friction - f_ratio,
          fmt("|F/N| = %.4g > %.4g", f_ratio, c.friction)});
    return false;
  }
  const double slip = std::abs(contact.slip);
  e.max_slip = std::max(e.max_slip, slip);
  if (slip > c.slip_max) {
    fail({FailureReason::Slip, t, step, slip, c.slip_max, c.slip_max - slip,
          fmt("stance-foot slip %.4g m > %.4g m", slip, c.slip_max)});
    return false;
  }
  return true;
}

bool WalkMonitor::sample(double t, const Vec10& x, const Vec4& u, const ContactInterval& contact) {
  if (failure_) return false;
  auto& e = extremes_;
  ++e.samples;
  const int step = stepsDone();
  const FailureCriteria& c = config_.failure;
  last_contact_ = contact;
  e.max_abs_u = std::max(e.max_abs_u, u.cwiseAbs().maxCoeff());
  if (!contact.in_impact && !checkContact(t, step, contact)) return false;
  const Points p = points(kinematics_, ws_, x.head<kNq>());
  e.min_hip_height = std::min(e.min_hip_height, p.hip.y());
  e.max_abs_torso = std::max(e.max_abs_torso, std::abs(x[kQ1]));
  if (p.hip.y() < c.hip_height_min) {
    fail({FailureReason::HipHeight, t, step, p.hip.y(), c.hip_height_min, p.hip.y() - c.hip_height_min,
          fmt("hip height %.4g m < %.4g m", p.hip.y(), c.hip_height_min)});
    return false;
  }
  if (std::abs(x[kQ1]) > c.torso_angle_max) {
    fail({FailureReason::TorsoAngle, t, step, std::abs(x[kQ1]), c.torso_angle_max,
          c.torso_angle_max - std::abs(x[kQ1]), fmt("|q1| = %.4g rad > %.4g rad", std::abs(x[kQ1]), c.torso_angle_max)});
    return false;
  }
  const double lowest = std::min({p.stance_knee.y(), p.swing_knee.y(), p.hip.y(), p.torso_top.y()});
  if (lowest <= 0.0) {
    fail({FailureReason::GroundContact, t, step, lowest, 0.0, lowest,
          fmt("a knee, the hip or the torso top touches the ground (z = %.4g m, limit %.4g m)", lowest, 0.0)});
    return false;
  }
  if (terrain_.heights && !checkStones(t, step, x)) return false;
  const FootstepValues fv = footstep(x);
  e.min_g1 = std::min(e.min_g1, fv.g1);
  e.min_g2 = std::min(e.min_g2, fv.g2);
  e.min_h1 = std::min(e.min_h1, fv.h1);
  e.min_h2 = std::min(e.min_h2, fv.h2);
  e.min_g3 = std::min(e.min_g3, fv.g3);
  e.min_h3 = std::min(e.min_h3, fv.h3);
  return true;
}

// The swing foot against the stones ahead of the stance stone: inside one below its top (a stub), or in the gap
// ahead of the stance stone below both tops (a miss).
bool WalkMonitor::checkStones(double t, int step, const Vec10& x) {
  const Vec2 p = swingFoot(kinematics_, ws_, x).p + Vec2(stance_x_, stance_z_);
  const int target = std::min(step + 1, terrain_.steps());
  for (int k = target; k <= terrain_.steps(); ++k) {
    const Stone& s = terrain_.stones[static_cast<std::size_t>(k)];
    if (p.x() >= s.lo() - face_margin_ && p.x() <= s.hi() + face_margin_ && p.y() < s.top - stub_depth_) {
      fail({FailureReason::Stubbed, t, step, p.y(), s.top, p.y() - s.top,
            fmt("the swing foot is inside stone's faces at x = %.4f m, %.4g m below its top", p.x(), s.top - p.y())});
      return false;
    }
  }
  const Stone& stance = terrain_.stones[static_cast<std::size_t>(target - 1)];
  const double lower = std::min(stance.top, terrain_.stones[static_cast<std::size_t>(target)].top);
  if (p.x() > stance.hi() && terrain_.stoneAt(p.x()) < 0 && p.y() < lower - kMissDepth) {
    fail({FailureReason::Missed, t, step, p.y(), lower - kMissDepth, p.y() - (lower - kMissDepth),
          fmt("the swing foot fell into the gap at x = %.4f m, z = %.4g m", p.x(), p.y())});
    return false;
  }
  return true;
}

bool WalkMonitor::impactEnd(const ImpactEnd& end) {
  if (failure_) return false;
  const int step = stepsDone() - 1;  // the landing that started the impact
  const double mu = config_.failure.friction;
  const double ratio = std::abs(end.impulse[0] / end.impulse[1]);
  if (!(end.impulse[1] > 0.0) || ratio > mu) {
    fail({FailureReason::InvalidImpact, end.t, step, ratio, mu, mu - ratio,
          fmt("impact impulse |F/N| = %.4g > %.4g", ratio, mu)});
    return false;
  }
  if (!end.old_lifted) {
    fail({FailureReason::InvalidImpact, end.t, step, 0.0, 0.0, -1.0,
          "the old stance foot is still on the ground at the end of the impact"});
    return false;
  }
  if (!landings_.empty()) {
    Landing& l = landings_.back();
    l.margin = std::min(l.margin, std::min(end.foot_x - l.stone_lo, l.stone_hi - end.foot_x));
    stance_x_ = end.foot_x;
    if (end.foot_x < l.stone_lo || end.foot_x > l.stone_hi) {
      l.inside = false;
      fail({FailureReason::OutsideStone, end.t, step, end.foot_x, end.foot_x < l.stone_lo ? l.stone_lo : l.stone_hi,
            l.margin, fmt("foot came to rest at x = %.4f m after the impact, stone centre %.4f m", end.foot_x,
                          0.5 * (l.stone_lo + l.stone_hi))});
      return false;
    }
  }
  return true;
}

bool WalkMonitor::impact(const Touchdown& td) {
  if (failure_) return false;
  const int target = stepsDone() + 1;
  Landing l;
  l.step = target;
  l.t = td.t;
  l.step_length = td.step_length;
  l.foot_x = td.foot_x;
  l.foot_z = td.foot_z;
  l.impact_valid = td.valid;
  if (target <= terrain_.steps()) {
    const Stone& s = terrain_.stones[static_cast<std::size_t>(target)];
    l.stone_lo = s.lo();
    l.stone_hi = s.hi();
    l.stone_top = s.top;
    l.margin = std::min(l.foot_x - s.lo(), s.hi() - l.foot_x);
    l.inside = s.contains(l.foot_x);
  }
  landings_.push_back(l);
  stance_x_ = l.foot_x;
  if (terrain_.heights) {
    stance_z_ = l.stone_top;
    const bool near_face = l.foot_x >= l.stone_lo - face_margin_ && l.foot_x <= l.stone_hi + face_margin_;
    if (td.stubbed || (near_face && l.foot_z < l.stone_top - stub_depth_)) {
      l.inside = false;
      landings_.back().inside = false;
      fail({FailureReason::Stubbed, td.t, target - 1, l.foot_z, l.stone_top, l.foot_z - l.stone_top,
            fmt("the swing foot struck stone's face at x = %.4f m, %.4g m below its top", l.foot_x,
                l.stone_top - l.foot_z)});
      return false;
    }
  }
  if (!l.inside) {
    fail({FailureReason::OutsideStone, td.t, target - 1, l.foot_x, l.foot_x < l.stone_lo ? l.stone_lo : l.stone_hi,
          l.margin, fmt("foot landed at x = %.4f m, stone centre %.4f m", l.foot_x, 0.5 * (l.stone_lo + l.stone_hi))});
    return false;
  }
  if (!td.valid) {
    fail({FailureReason::InvalidImpact, td.t, target - 1, td.value, td.limit, td.margin, td.reason});
    return false;
  }
  return true;
}

}  // namespace rcbf::walking
