// model::Planar (the immutable tree description) and model::Workspace.
#include "rcbf/model/planar.hpp"

#include <atomic>
#include <stdexcept>

namespace rcbf::model {
namespace {
std::uint64_t nextRevision() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}
}  // namespace

Planar::Planar(Base base, Vec2 gravity, Vec2 root_position)
    : revision_(nextRevision()), base_(base), gravity_(gravity), root_position_(root_position) {
  if (!gravity.allFinite()) throw std::invalid_argument("Planar: gravity: expected finite numbers");
}

int Planar::nq() const { return (base_ == Base::Floating ? 2 : 0) + linkCount(); }

int Planar::addLink(const Link& link) {
  const std::string who = "Planar::addLink(" + link.name + "): ";
  if (linkCount() >= kMaxLinks)
    throw std::invalid_argument(who + "at most " + std::to_string(kMaxLinks) + " links");
  if (links_.empty() ? link.parent != -1 : (link.parent < 0 || link.parent >= linkCount()))
    throw std::invalid_argument(who + "parent: expected -1 for the first link, else an earlier link index, got " +
                                std::to_string(link.parent));
  if (!(link.mass > 0.0)) throw std::invalid_argument(who + "mass: expected > 0, got " + std::to_string(link.mass));
  if (!(link.inertia >= 0.0))
    throw std::invalid_argument(who + "inertia: expected >= 0, got " + std::to_string(link.inertia));
  if (!(link.armature >= 0.0))
    throw std::invalid_argument(who + "armature: expected >= 0, got " + std::to_string(link.armature));
  if (!link.joint.allFinite() || !link.com.allFinite())
    throw std::invalid_argument(who + "joint/com: expected finite numbers");
  for (const Link& l : links_)
    if (l.name == link.name) throw std::invalid_argument(who + "name: already used");
  links_.push_back(link);
  revision_ = nextRevision();
  return linkCount() - 1;
}

int Planar::addPoint(const std::string& name, int link, Vec2 offset) {
  if (link < 0 || link >= linkCount())
    throw std::invalid_argument("Planar::addPoint(" + name + "): link: expected an existing link index");
  for (const Point& p : points_)
    if (p.name == name) throw std::invalid_argument("Planar::addPoint(" + name + "): name: already used");
  points_.push_back({name, link, offset});
  return pointCount() - 1;
}

int Planar::pointIndex(const std::string& name) const {
  for (int i = 0; i < pointCount(); ++i)
    if (points_[i].name == name) return i;
  throw std::invalid_argument("Planar: no point named '" + name + "'");
}

int Planar::linkIndex(const std::string& name) const {
  for (int i = 0; i < linkCount(); ++i)
    if (links_[i].name == name) return i;
  throw std::invalid_argument("Planar: no link named '" + name + "'");
}

double Planar::totalMass() const {
  double m = 0.0;
  for (const Link& l : links_) m += l.mass;
  return m;
}

Workspace::Workspace(const Planar& model)
    : M(MatrixX::Zero(model.nv(), model.nv())),
      h(VectorX::Zero(model.nv())),
      tau(VectorX::Zero(model.nv())),
      J(Jacobian::Zero(2, model.nv())),
      fk_q(VectorX::Zero(model.nq())) {}

}  // namespace rcbf::model
