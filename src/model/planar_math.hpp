#pragma once
// Small planar helpers shared by the model sources (rotation about +y, see planar.hpp).
#include "rcbf/model/planar.hpp"

#include <cmath>

namespace rcbf::model::detail {

// R(phi) b: world coordinates of body vector b for a body at angle phi.
inline Vec2 rotate(double phi, const Vec2& b) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {c * b.x() + s * b.y(), -s * b.x() + c * b.y()};
}
// The same with (cos phi, sin phi) precomputed (Workspace::cs).
inline Vec2 rotate(const Vec2& cs, const Vec2& b) {
  return {cs.x() * b.x() + cs.y() * b.y(), -cs.y() * b.x() + cs.x() * b.y()};
}
// omega x r for a unit angular velocity about +y: the velocity of r's tip per rad/s.
inline Vec2 perp(const Vec2& r) { return {r.y(), -r.x()}; }
// (r x f)_y, the y moment of force f applied at r.
inline double cross(const Vec2& r, const Vec2& f) { return r.y() * f.x() - r.x() * f.y(); }

}  // namespace rcbf::model::detail
