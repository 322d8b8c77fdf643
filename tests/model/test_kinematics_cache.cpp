// forwardKinematics skips a repeated position pass (same model revision, same q): the cached results must be
// exactly those of a fresh workspace, also when one workspace alternates between models of equal size.
#include "five_link_tree.hpp"
#include "rcbf/model/planar.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace rcbf::model;
using namespace rcbf::model::testing;

VectorX someState(int n, double phase) {
  VectorX q(n);
  for (int i = 0; i < n; ++i) q[i] = 0.3 * std::sin(1.7 * i + phase);
  return q;
}

TEST(KinematicsCache, AlternatingModelsOnOneWorkspaceMatchFreshWorkspaces) {
  TreeOptions loaded;
  loaded.load_mass = 15.0;
  const Planar a = fiveLinkTree(), b = fiveLinkTree(loaded);
  ASSERT_EQ(a.nq(), b.nq());
  ASSERT_NE(a.revision(), b.revision());
  Workspace shared(a);
  for (int k = 0; k < 5; ++k) {
    const VectorX q = someState(a.nq(), 0.4 * k), v = someState(a.nv(), 1.0 + k);
    for (const Planar* m : {&a, &b, &a, &b}) {
      Workspace fresh(*m);
      const MatrixX M_shared = massMatrix(*m, shared, q);
      const VectorX h_shared = biasForces(*m, shared, q, v);
      EXPECT_EQ(M_shared, massMatrix(*m, fresh, q));
      EXPECT_EQ(h_shared, biasForces(*m, fresh, q, v));
    }
  }
  // The load changes the torso COM, so the two models really differ at the same q.
  Workspace wa(a), wb(b);
  const VectorX q = someState(a.nq(), 0.1);
  EXPECT_GT((massMatrix(a, wa, q) - massMatrix(b, wb, q)).norm(), 1e-3);
}

TEST(KinematicsCache, CopiesShareTheRevisionAndAddLinkChangesIt) {
  const Planar a = fiveLinkTree();
  const Planar copy = a;
  EXPECT_EQ(copy.revision(), a.revision());
  Planar grown(Base::Fixed, Vec2(0.0, -9.81));
  Link l;
  l.name = "first";
  l.parent = -1;
  l.mass = 1.0;
  l.inertia = 0.1;
  l.com = Vec2(0.0, 0.5);
  const auto r0 = grown.revision();
  grown.addLink(l);
  const auto r1 = grown.revision();
  EXPECT_NE(r0, r1);
  Workspace ws(grown);
  VectorX q1(1);
  q1 << 0.3;
  forwardKinematics(grown, ws, q1);
  const Vec2 com1 = ws.com[0];
  // A second link changes nq and the revision: the next pass must recompute (not reuse the 1-link result).
  l.name = "second";
  l.parent = 0;
  l.joint = Vec2(0.0, 1.0);
  grown.addLink(l);
  EXPECT_NE(grown.revision(), r1);
  Workspace ws2(grown);
  VectorX q2(2);
  q2 << 0.3, -0.2;
  forwardKinematics(grown, ws2, q2);
  EXPECT_EQ(ws2.com[0], com1);
  EXPECT_NEAR(ws2.com[1].x(), ws2.origin[1].x() + (std::cos(0.1) * 0.0 + std::sin(0.1) * 0.5), 1e-15);
}

}  // namespace
