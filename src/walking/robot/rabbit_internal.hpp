#pragma once
// Coordinate maps shared by the rabbit*.cpp sources.
#include "rcbf/walking/robot/rabbit.hpp"

namespace rcbf::walking::detail {

// Index in the floating tree's q of each extended coordinate qe = [q31, q32, q41, q42, q1, x_hip, z_hip].
inline constexpr int kFloatingIndex[kNqe] = {3, 4, 5, 6, 2, 0, 1};

// Coordinates of the pinned tree (rooted at the stance foot: stance tibia, stance femur, torso, swing femur,
// swing tibia): theta = T q = [q1 + q31 + q41, -q41, -q31, q32, q42].
inline Vec5 toPinned(const Vec5& q) {
  Vec5 t;
  t << q[kQ1] + q[kQ31] + q[kQ41], -q[kQ41], -q[kQ31], q[kQ32], q[kQ42];
  return t;
}
// The constant matrix T with theta = T q.
Mat5 pinnedMap();

// Foot point indices of the floating tree (walking::makeBiped adds hip, torso_top, knee_1, knee_2, foot_1, foot_2).
inline constexpr int kFloatingFoot1 = 4;
inline constexpr int kFloatingFoot2 = 5;

// Point indices of the pinned tree.
enum PinnedPoint : int { kStanceFoot = 0, kStanceKnee, kHip, kTorsoTop, kSwingKnee, kSwingFoot };

}  // namespace rcbf::walking::detail
