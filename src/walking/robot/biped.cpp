// The five-link biped tree from a model description and options.
#include "rcbf/walking/robot/biped.hpp"

#include "rcbf/core/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace rcbf::walking {

void checkLoadMass(double mass, const std::string& field) {
  if (!(mass >= 0.0 && mass <= kLoadMassMax))
    throw rcbf::InputError(field + ": expected a value in [0, " + std::to_string(static_cast<int>(kLoadMassMax)) +
                           "] kg, got " + std::to_string(mass));
}

using model::Base;
using model::Link;
using model::Planar;
using model::Vec2;

bool LinkErrors::any() const {
  for (const auto& e : links)
    if (e.mass != 0.0 || e.inertia != 0.0 || e.com != 0.0) return true;
  return false;
}

double LinkErrors::maxAbs() const {
  double m = 0.0;
  for (const auto& e : links) m = std::max({m, std::abs(e.mass), std::abs(e.inertia), std::abs(e.com)});
  return m;
}

LinkErrors LinkErrors::mirrored() const {
  LinkErrors m = *this;
  std::swap(m.links[1], m.links[2]);
  std::swap(m.links[3], m.links[4]);
  return m;
}

LinkParams perturbed(const LinkParams& p, const LinkError& e) {
  return {p.mass * (1.0 + e.mass), p.length, p.inertia * (1.0 + e.inertia), p.com * (1.0 + e.com)};
}

void validate(const Description& d, const Options& o) {
  std::ostringstream msg;
  const LinkParams* base[LinkErrors::kLinks] = {&d.torso, &d.femur, &d.femur, &d.tibia, &d.tibia};
  for (int i = 0; i < LinkErrors::kLinks; ++i) {
    const LinkError& e = o.link_errors.links[static_cast<std::size_t>(i)];
    for (const auto& [name, v] : {std::pair{"mass", e.mass}, {"inertia", e.inertia}, {"com", e.com}})
      if (!(v > -1.0 && v < 1.0)) {
        msg << d.source << ": option link error " << LinkErrors::kNames[i] << "." << name
            << ": expected a relative error in (-1, 1), got " << v;
        throw rcbf::InputError(msg.str());
      }
    const double com = perturbed(*base[i], e).com;
    if (!(com >= 0.0 && com <= base[i]->length)) {
      msg << d.source << ": option link error " << LinkErrors::kNames[i] << ".com: the perturbed COM " << com
          << " m lies outside the link [0, " << base[i]->length << "] m";
      throw rcbf::InputError(msg.str());
    }
  }
  if (!(o.load_mass >= 0.0)) {
    msg << d.source << ": option load mass: expected >= 0 kg, got " << o.load_mass;
    throw rcbf::InputError(msg.str());
  }
  const double pos = o.loadPosition(d);
  if (!(pos >= 0.0 && pos <= d.torso.length)) {
    msg << d.source << ": option load position: expected in [0, " << d.torso.length << "] m along the torso, got "
        << pos;
    throw rcbf::InputError(msg.str());
  }
}

LinkParams loadedTorso(const Description& d, const Options& o) {
  validate(d, o);
  const LinkParams t = perturbed(d.torso, o.link_errors.links[0]);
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
  const auto& e = o.link_errors.links;
  auto femur = [&](const char* name, const LinkError& err) {
    const LinkParams f = perturbed(d.femur, err);
    return Link{name, t, Vec2::Zero(), f.mass, Vec2(0.0, -f.com), f.inertia, armature};
  };
  const int i1 = p.addLink(femur(biped::kFemur1, e[1])), i2 = p.addLink(femur(biped::kFemur2, e[2]));
  auto tibia = [&](const char* name, int parent, const LinkError& err) {
    const LinkParams b = perturbed(d.tibia, err);
    return Link{name, parent, Vec2(0.0, -d.femur.length), b.mass, Vec2(0.0, -b.com), b.inertia, armature};
  };
  const int k1 = p.addLink(tibia(biped::kTibia1, i1, e[3])), k2 = p.addLink(tibia(biped::kTibia2, i2, e[4]));
  p.addPoint(biped::kHip, t, Vec2::Zero());
  p.addPoint(biped::kTorsoTop, t, Vec2(0.0, d.torso.length));
  p.addPoint(biped::kKnee1, k1, Vec2::Zero());
  p.addPoint(biped::kKnee2, k2, Vec2::Zero());
  p.addPoint(biped::kFoot1, k1, Vec2(0.0, -d.tibia.length));
  p.addPoint(biped::kFoot2, k2, Vec2(0.0, -d.tibia.length));
  return p;
}

}  // namespace rcbf::walking
