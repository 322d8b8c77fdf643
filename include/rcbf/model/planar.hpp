#pragma once
// Planar rigid-body dynamics of a kinematic tree (Pinocchio-style Model / Workspace split).
//
// Frames and signs. The world frame has x forward and z up; motion is in the x-z plane and every rotation is
// about the world +y axis. An angle phi > 0 rotates +z towards +x, so a body vector b = (bx, bz) maps to the
// world as  R(phi) b = (cos(phi) bx + sin(phi) bz, -sin(phi) bx + cos(phi) bz)  (this is MuJoCo's hinge with
// axis "0 1 0"). A link pointing up (+z) with phi > 0 leans forward; a link pointing down with phi > 0 points
// backwards. Moments and angular velocities are their y-components, (r x f)_y = r_z f_x - r_x f_z.
//
// Coordinates. Floating base: q = [x, z, phi_root, q_1 .. q_{n-1}], (x, z) the root link's frame origin in the
// world, phi_root its absolute angle, q_i the relative angle of link i to its parent (revolute joints), in the
// order the links were added. Fixed base: q = [phi_root, q_1 .. q_{n-1}], the root frame's origin pinned at
// `root_position`. Velocities v = dq/dt use the same order (nv = nq). Units: SI (m, rad, kg, s, N, N m).
//
// Equations of motion:  M(q) a + h(q, v) = tau,  h = Coriolis + centrifugal + gravity terms.
// No function below allocates on the heap: sizes are bounded by kMaxLinks / kMaxDof.
#include <Eigen/Dense>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rcbf::model {

inline constexpr int kMaxLinks = 8;
inline constexpr int kMaxDof = kMaxLinks + 2;

using Vec2 = Eigen::Vector2d;
using VectorX = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
using MatrixX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;
using Jacobian = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxDof>;
using RowJacobian = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxDof>;
using ConstVecRef = Eigen::Ref<const Eigen::VectorXd>;

enum class Base { Floating, Fixed };

// One rigid link and the revolute joint that connects it to its parent.
struct Link {
  std::string name;
  int parent = -1;          // parent link index; -1 only for the root (link 0)
  Vec2 joint{0.0, 0.0};     // joint (= this link's frame origin) in the parent's body frame, m; unused for root
  double mass = 0.0;        // kg, > 0
  Vec2 com{0.0, 0.0};       // centre of mass in the link's body frame, m
  double inertia = 0.0;     // rotational inertia about the COM (y axis), kg m^2, >= 0
  double armature = 0.0;    // added to M's diagonal at this link's joint coordinate (reflected rotor), kg m^2
};

// A named point fixed to a link (a foot, the hip, the torso top), given in the link's body frame.
struct Point {
  std::string name;
  int link = 0;
  Vec2 offset{0.0, 0.0};
};

// Immutable description of a planar tree. Build it with addLink / addPoint, then pass it by const reference.
class Planar {
 public:
  // gravity: world acceleration of gravity (m/s^2), e.g. (0, -9.81). root_position: the pinned root joint of a
  // fixed base (ignored for a floating base).
  Planar(Base base, Vec2 gravity, Vec2 root_position = Vec2::Zero());

  // Appends a link; the first link is the root (parent -1), every other parent must be an earlier link.
  // Returns its index. Throws std::invalid_argument on a bad parent, mass <= 0, inertia < 0, armature < 0,
  // a duplicate name, or more than kMaxLinks links.
  int addLink(const Link& link);
  // Adds a named point on `link`; returns its index. Throws std::invalid_argument on a bad link or duplicate.
  int addPoint(const std::string& name, int link, Vec2 offset);

  Base base() const { return base_; }
  const Vec2& gravity() const { return gravity_; }
  const Vec2& rootPosition() const { return root_position_; }
  int nq() const;                       // number of coordinates (= nv)
  int nv() const { return nq(); }
  int linkCount() const { return static_cast<int>(links_.size()); }
  const Link& link(int i) const { return links_.at(i); }
  const std::vector<Link>& links() const { return links_; }
  // Index in q of link i's angle coordinate (the root's absolute angle for i = 0).
  int angleIndex(int i) const { return (base_ == Base::Floating ? 2 : 0) + i; }
  int pointCount() const { return static_cast<int>(points_.size()); }
  const Point& point(int i) const { return points_.at(i); }
  // Index of the point called `name`; throws std::invalid_argument if there is none.
  int pointIndex(const std::string& name) const;
  // Index of the link called `name`; throws std::invalid_argument if there is none.
  int linkIndex(const std::string& name) const;
  double totalMass() const;             // kg
  // Identifies the link data: unique per constructed or modified model, kept by copies (same data). Lets a
  // Workspace skip a repeated position pass (forwardKinematics).
  std::uint64_t revision() const { return revision_; }

 private:
  std::uint64_t revision_;
  Base base_;
  Vec2 gravity_;
  Vec2 root_position_;
  std::vector<Link> links_;
  std::vector<Point> points_;
};

// Per-thread scratch and results of the algorithms below. Construct one per model and per thread.
struct Workspace {
  explicit Workspace(const Planar& model);

  MatrixX M;        // massMatrix: nv x nv
  VectorX h;        // biasForces: nv
  VectorX tau;      // rnea: nv
  Jacobian J;       // pointJacobian: 2 x nv
  // Link kinematics of the last call (world frame): absolute angle, angular velocity and acceleration,
  // frame origin, COM position, COM velocity and acceleration.
  std::array<double, kMaxLinks> phi{}, omega{}, alpha{};
  std::array<Vec2, kMaxLinks> cs{};       // (cos phi, sin phi) of each link, computed once per forwardKinematics
  // The configuration (and model) of the last position pass: forwardKinematics(q) returns at once when called
  // again with the same model and the same q (the algorithms below each start with it).
  std::uint64_t fk_revision = 0;  // Planar::revision() of the last pass (0: none)
  VectorX fk_q;
  std::array<Vec2, kMaxLinks> origin{}, com{}, com_vel{}, com_acc{};
  std::array<Vec2, kMaxLinks> force{};    // rnea backward pass: force transmitted through each joint, N
  std::array<double, kMaxLinks> moment{}; // rnea backward pass: moment about each joint, N m
};

// Positions of all link frames and COMs: fills ws.phi, ws.cs, ws.origin, ws.com (skipped when q and the model
// are those of the previous call on ws).
void forwardKinematics(const Planar& model, Workspace& ws, const ConstVecRef& q);
// Positions and velocities: also fills ws.omega, ws.com_vel.
void forwardKinematics(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v);

// Joint-space inertia matrix M(q) (kg, kg m, kg m^2 blocks), symmetric positive definite, into ws.M; includes the
// armature of each link on its joint coordinate's diagonal. Composite-rigid-body algorithm.
const MatrixX& massMatrix(const Planar& model, Workspace& ws, const ConstVecRef& q);

// Bias forces h(q, v) = C(q, v) v + G(q) (Coriolis, centrifugal and gravity), into ws.h: h = rnea(q, v, 0).
const VectorX& biasForces(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v);

// Inverse dynamics tau = M(q) a + h(q, v) by the recursive Newton-Euler algorithm, into ws.tau.
const VectorX& rnea(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v,
                    const ConstVecRef& a);

// World position of named point `point` (m).
Vec2 pointPosition(const Planar& model, Workspace& ws, const ConstVecRef& q, int point);
// World velocity of the point (m/s) = pointJacobian * v.
Vec2 pointVelocity(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v, int point);
// Jacobian d(pointPosition)/dq (2 x nv) into ws.J.
const Jacobian& pointJacobian(const Planar& model, Workspace& ws, const ConstVecRef& q, int point);
// The velocity-product acceleration J'(q, v) v of the point (m/s^2): its acceleration is J a + J' v.
Vec2 pointJdotQdot(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v, int point);

// Kinetic energy 1/2 sum(m |v_com|^2 + I omega^2) from the link velocities (J); armature adds 1/2 a dq_j^2.
double kineticEnergy(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v);
// Potential energy -sum(m g . p_com) (J), zero with every COM at the world origin.
double potentialEnergy(const Planar& model, Workspace& ws, const ConstVecRef& q);
// Whole-body centre of mass (m).
Vec2 centerOfMass(const Planar& model, Workspace& ws, const ConstVecRef& q);
// Jacobian of the whole-body centre of mass d(centerOfMass)/dq (2 x nv) into ws.J.
const Jacobian& comJacobian(const Planar& model, Workspace& ws, const ConstVecRef& q);
// The velocity-product acceleration J_c'(q, v) v of the centre of mass (m/s^2): its acceleration is J_c a + J_c' v.
Vec2 comJdotQdot(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v);
// Whole-body linear momentum sum(m v_com) (kg m/s).
Vec2 linearMomentum(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v);
// Whole-body angular momentum about the world point `about` (y component, kg m^2/s); armature is not included
// (rotor spin is internal to the gearbox in the reflected-inertia approximation).
double angularMomentum(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v,
                       const Vec2& about);

}  // namespace rcbf::model
