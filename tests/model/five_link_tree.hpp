#pragma once
// A floating planar five-link tree for the model tests, built with the Planar API alone (the model layer knows no
// robot): a torso and two two-link legs, rooted at the torso with its frame at the hip, legs hanging down (-z) in
// the zero configuration, q = [x, z, q_torso, q_hip1, q_hip2, q_knee1, q_knee2]. The numbers are those of
// models/rabbit.yaml. `load_mass` is a point mass at the torso's COM (the COM and the inertia about it do not
// move); `rotor_inertia` puts the armature 50^2 * 3.32e-4 = 0.83 kg m^2 on the four leg joints.
#include "rcbf/model/planar.hpp"

namespace rcbf::model::testing {

struct TreeOptions {
  double load_mass = 0.0;
  bool rotor_inertia = false;
};

inline Planar fiveLinkTree(const TreeOptions& o = {}) {
  const double armature = o.rotor_inertia ? 50.0 * 50.0 * 3.32e-4 : 0.0;
  Planar p(Base::Floating, Vec2(0.0, -9.81));
  const int t = p.addLink({"torso", -1, Vec2::Zero(), 12.0 + o.load_mass, Vec2(0.0, 0.24), 1.33, 0.0});
  const int f1 = p.addLink({"femur_1", t, Vec2::Zero(), 6.8, Vec2(0.0, -0.11), 0.47, armature});
  const int f2 = p.addLink({"femur_2", t, Vec2::Zero(), 6.8, Vec2(0.0, -0.11), 0.47, armature});
  const int k1 = p.addLink({"tibia_1", f1, Vec2(0.0, -0.40), 3.2, Vec2(0.0, -0.24), 0.20, armature});
  const int k2 = p.addLink({"tibia_2", f2, Vec2(0.0, -0.40), 3.2, Vec2(0.0, -0.24), 0.20, armature});
  p.addPoint("hip", t, Vec2::Zero());
  p.addPoint("torso_top", t, Vec2(0.0, 0.63));
  p.addPoint("knee_1", k1, Vec2::Zero());
  p.addPoint("knee_2", k2, Vec2::Zero());
  p.addPoint("foot_1", k1, Vec2(0.0, -0.40));
  p.addPoint("foot_2", k2, Vec2(0.0, -0.40));
  return p;
}

}  // namespace rcbf::model::testing
