// The five-link biped tree from a model description and options.
#include "rcbf/walking/robot/biped.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

namespace rcbf::walking {

using model::Base;
using model::Link;
using model::Planar;
using model::Vec2;

void validate(const Description& d, const Options& o) {
  std::ostringstream msg;
  if (!(o.load_mass >= 0.0)) {
    msg << d.source << ": option load mass: expected >= 0 kg, got " << o.load_mass;
    throw std::invalid_argument(msg.str());
  }
  const double pos = o.loadPosition(d);
  if (!(pos >= 0.0 && pos <= d.torso.length)) {
    msg << d.source << ": option load position: expected in [0, " << d.torso.length << "] m along the torso, got "
        << pos;
    throw std::invalid_argument(msg.str());
  }
}

LinkParams loadedTorso(const Description& d, const Options& o) {
  validate(d, o);
  const LinkParams& t = d.torso;
  const double m = t.mass + o.load_mass;
  const double pos = o.loadPosition(d);
  const double com = (t.mass * t.com + o.load_mass * pos) / m;
  // Parallel axis: torso inertia moved to the combined COM plus the point load's m r^2.
  const double inertia = t.inertia + t.mass * (t.com - com) * (t.com - com) + o.load_mass * (pos - com) * (pos - com);
  return {m, t.length, inertia, com};
}

Planar makeBiped(const Description& d, const Options& o) {
  const LinkParams torso = loadedTorso(d, o);
  const double armature = o.rotor_inertia ? d.actuators.reflectedInertia() : 0.0;
  Planar p(Base::Floating, Vec2(0.0, -d.gravity));
  const int t = p.addLink({biped::kTorso, -1, Vec2::Zero(), torso.mass, Vec2(0.0, torso.com), torso.inertia, 0.0});
  const Link femur{"", t, Vec2::Zero(), d.femur.mass, Vec2(0.0, -d.femur.com), d.femur.inertia, armature};
  Link f1 = femur, f2 = femur;
  f1.name = biped::kFemur1;
  f2.name = biped::kFemur2;
  const int i1 = p.addLink(f1), i2 = p.addLink(f2);
  const Link tibia{"", -1, Vec2(0.0, -d.femur.length), d.tibia.mass, Vec2(0.0, -d.tibia.com), d.tibia.inertia,
                   armature};
  Link t1 = tibia, t2 = tibia;
  t1.name = biped::kTibia1;
  t1.parent = i1;
  t2.name = biped::kTibia2;
  t2.parent = i2;
  const int k1 = p.addLink(t1), k2 = p.addLink(t2);
  p.addPoint(biped::kHip, t, Vec2::Zero());
  p.addPoint(biped::kTorsoTop, t, Vec2(0.0, d.torso.length));
  p.addPoint(biped::kKnee1, k1, Vec2::Zero());
  p.addPoint(biped::kKnee2, k2, Vec2::Zero());
  p.addPoint(biped::kFoot1, k1, Vec2(0.0, -d.tibia.length));
  p.addPoint(biped::kFoot2, k2, Vec2(0.0, -d.tibia.length));
  return p;
}

}  // namespace rcbf::walking
