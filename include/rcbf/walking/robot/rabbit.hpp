#pragma once
// RABBIT, the planar five-link biped of the paper (section V), in the reference coordinates of Westervelt et al.
// (docs/rabbit.md section 2): stance phase, extended model, guard, impact map with leg relabelling, ground reaction.
//
// Coordinates q = [q31, q32, q41, q42, q1]:
//   q31, q32  stance / swing hip: femur angle relative to the torso (rad)
//   q41, q42  stance / swing knee: tibia angle relative to its femur (rad)
//   q1        torso absolute angle from the vertical (rad)
// Absolute link angles: femur_i = q1 + q3i, tibia_i = q1 + q3i + q4i. All angles are rotations about the world +y
// axis with x forward (the walking direction) and z up, i.e. positive clockwise when the robot walks to the right
// (the Westervelt convention): q1 > 0 leans the torso forward; a leg with a positive absolute angle points
// backwards (its foot behind the hip); q4i > 0 bends the knee the human way (the tibia folds backwards).
// Zero configuration: torso upright, both legs straight down, hip at height femur + tibia length (0.8 m).
// State x = [q; dq] (10). Input u = [u31, u32, u41, u42] (N m), the four joint torques. Leg 1 of the planar tree
// (robot/biped.hpp) is always the stance leg; the impact map relabels the legs.
// Positions are in a frame with the stance foot at the origin unless said otherwise; units SI.
#include "rcbf/model/planar.hpp"
#include "rcbf/walking/robot/biped.hpp"

#include <Eigen/Dense>

#include <string>

namespace rcbf::walking {

inline constexpr int kNq = 5;   // pinned-stance coordinates
inline constexpr int kNx = 10;  // state [q; dq]
inline constexpr int kNu = 4;   // actuated joints
inline constexpr int kNqe = 7;  // extended coordinates [q; x_hip; z_hip]

// Indices into q (and into dq, u for the actuated ones).
enum RabbitIndex : int { kQ31 = 0, kQ32 = 1, kQ41 = 2, kQ42 = 3, kQ1 = 4 };
// Column names of q, in order, for logs: "q31", "q32", "q41", "q42", "q1".
inline constexpr const char* kCoordinateNames[kNq] = {"q31", "q32", "q41", "q42", "q1"};

using Vec2 = Eigen::Vector2d;
using Vec4 = Eigen::Matrix<double, 4, 1>;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Vec10 = Eigen::Matrix<double, 10, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Mat7 = Eigen::Matrix<double, 7, 7>;
using Mat54 = Eigen::Matrix<double, 5, 4>;
using Mat74 = Eigen::Matrix<double, 7, 4>;
using Mat25 = Eigen::Matrix<double, 2, 5>;
using Mat27 = Eigen::Matrix<double, 2, 7>;
using Mat24 = Eigen::Matrix<double, 2, 4>;
using Mat10x4 = Eigen::Matrix<double, 10, 4>;

// The guard (docs/rabbit.md section 3): an impact is the swing foot reaching the ground while descending and at
// least `min_step` ahead of the stance foot (so scuffing just after lift-off is not an impact).
struct GuardSettings {
  double min_step = 0.05;  // m, horizontal distance swing foot - stance foot
};

// Impact validity thresholds.
struct ImpactSettings {
  double friction = 0.8;   // friction coefficient mu of the cone |F| <= mu N on the impulse
};

// RABBIT's model: the description and options it was built from, and two planar trees built from them:
//   floating(): the 7-DOF floating-base tree (rooted at the torso, base at the hip), for the extended model;
//   pinned():   a 5-DOF fixed-base tree rooted at the stance foot, for the stance phase.
// Immutable; share it between threads, each with its own RabbitWorkspace.
class Rabbit {
 public:
  explicit Rabbit(const walking::Description& description, const walking::Options& options = {});
  // Reads the model file (walking::loadModel) and builds the model; throws std::invalid_argument on bad input.
  static Rabbit load(const std::string& path, const walking::Options& options = {});

  const walking::Description& description() const { return description_; }
  const walking::Options& options() const { return options_; }
  const model::Planar& floating() const { return floating_; }
  const model::Planar& pinned() const { return pinned_; }
  double totalMass() const { return floating_.totalMass(); }  // kg, including the load

 private:
  walking::Description description_;
  walking::Options options_;
  model::Planar floating_;
  model::Planar pinned_;
};

// L L' = A of a 5 x 5 symmetric positive definite matrix (the pinned stance's D), written out for this size: the
// loops of the textbook column Cholesky, which the compiler unrolls (about a third faster than Eigen::LLT<Mat5>).
// A matrix that is not positive definite gives a NaN factor (a pivot's square root of a negative number).
struct Cholesky5 {
  Mat5 L = Mat5::Zero();         // lower triangle (the strict upper triangle is not used)
  Vec5 inv_diag = Vec5::Zero();  // 1 / L_ii
  void compute(const Mat5& A);
  Vec5 solve(const Vec5& b) const;    // A^-1 b
  Mat54 solve(const Mat54& B) const;  // A^-1 B, column by column
};

// Per-thread scratch and results for one Rabbit.
struct RabbitWorkspace {
  explicit RabbitWorkspace(const Rabbit& rabbit);
  model::Workspace floating;  // for rabbit.floating()
  model::Workspace pinned;    // for rabbit.pinned()
  Mat5 D;                     // pinnedDynamics
  Vec5 H;
  Mat7 De;                    // extendedDynamics
  Vec7 He;
  // The state (and model) of the last pinnedDynamics: a call with the same ones returns at once, D and H as they
  // are; llt_ready: `llt` holds D's Cholesky factor (acceleration() makes it at most once per state).
  std::uint64_t pinned_revision = 0;  // model::Planar::revision() of rabbit.pinned() (0: none)
  Vec5 pinned_q, pinned_dq;
  bool llt_ready = false;
  Cholesky5 llt;
};

// B = [I4; 0] (5 x 4): the torques act on the four relative joints, not on q1.
Mat54 inputMatrix();
// Be = [I4; 0; 0; 0] (7 x 4) of the extended model.
Mat74 extendedInputMatrix();

// Pinned-stance dynamics D(q) ddq + H(q, dq) = B u (docs/rabbit.md section 2), H = C(q, dq) dq + G(q): into ws.D, ws.H.
// Skipped when (rabbit, q, dq) are those of the previous call on ws (the integrator's first stage of a sample is the
// last stage of the one before; the rigid plant's ground reaction is taken at that state too).
void pinnedDynamics(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q, const Vec5& dq);
// D's Cholesky factor at the state of the last pinnedDynamics on ws (made at most once per state).
const Cholesky5& pinnedFactor(RabbitWorkspace& ws);
// ddq = D^-1 (B u - H) of the pinned stance.
Vec5 acceleration(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x, const Vec4& u);
// The control-affine stance flow of eq. (1): x' = f(x) + g(x) u, f = [dq; -D^-1 H], g = [0; D^-1 B].
void stanceVectorFields(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x, Vec10& f, Mat10x4& g);

// Extended 7-DOF dynamics De(qe) ddqe + He(qe, dqe) = Be u (+ contact terms), qe = [q; x_hip; z_hip] with the hip
// in world coordinates (free-flying, no contact): into ws.De, ws.He.
void extendedDynamics(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec7& qe, const Vec7& dqe);
// Extended coordinates of a pinned configuration with the stance foot at `stance_foot` (world, m).
Vec7 extendedCoordinates(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q,
                         const Vec2& stance_foot = Vec2::Zero());
// Extended velocities of a pinned motion (stance foot at rest): [dq; hip velocity].
Vec7 extendedVelocity(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q, const Vec5& dq);
// World position (2) of the stance foot (leg 1) or the swing foot (leg 2) in the extended model, its Jacobian
// d p / d qe (2 x 7), and its velocity-product acceleration.
Vec2 extendedFootPosition(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec7& qe, bool swing);
Mat27 extendedFootJacobian(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec7& qe, bool swing);
Vec2 extendedFootJdotQdot(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec7& qe, const Vec7& dqe, bool swing);
// Conversion between qe and the floating tree's coordinate order [x_hip, z_hip, q1, q31, q32, q41, q42].
Vec7 toFloatingOrder(const Vec7& qe);
Vec7 fromFloatingOrder(const Vec7& q_planar);

// Key points of a pinned configuration, stance foot at the origin (m).
struct Points {
  Vec2 stance_foot, stance_knee, hip, swing_knee, swing_foot, torso_top, com;
};
Points points(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q);

// The swing foot relative to the stance foot: position p = (l_f, h_f) (m), velocity J dq (m/s), Jacobian
// J = dp/dq (2 x 5) and J' dq (m/s^2), so that p'' = J ddq + J' dq (for barriers and their Lie derivatives).
struct SwingFoot {
  Vec2 p;
  Vec2 v;
  Mat25 J;
  Vec2 Jdot_dq;
};
SwingFoot swingFoot(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x);

// The configuration q with the swing leg's joints (q32, q42) changed so that the swing foot moves by (0, dz) relative
// to the stance foot, everything else unchanged (Newton on the swing leg's 2 x 2 Jacobian block; converged to
// 1e-14 m or std::runtime_error, e.g. beyond the leg's reach or at a straight knee).
Vec5 liftSwingFoot(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q, double dz);

// The guard function: swing-foot height above the stance foot (m); an impact is a decreasing zero crossing.
double swingFootHeight(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q);
// Whether a crossing at x counts as an impact: swing foot descending and at least settings.min_step ahead.
bool guardArmed(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x, const GuardSettings& settings = {});

// Leg relabelling after an impact: swaps (q31, q32) and (q41, q42), keeps q1. relabel(relabel(q)) = q.
Vec5 relabel(const Vec5& q);
Mat5 relabelMatrix();

// The rigid plastic impact (docs/rabbit.md section 3): [De, -E'; E, 0] [dqe+; F_imp] = [De dqe-; 0] with E the swing
// foot's Jacobian in the extended model; then the legs are relabelled.
struct ImpactResult {
  Vec10 x_plus;            // post-impact state after relabelling (the old swing leg is the new stance leg)
  Vec7 dqe_plus;           // post-impact extended velocity before relabelling
  Vec2 impulse;            // [F, N] (N s) on the new stance foot: tangential (along +x) and normal (along +z)
  double step_length = 0;  // m, swing foot x - stance foot x at impact
  double liftoff_velocity = 0;  // m/s, the old stance foot's vertical velocity after impact
  bool friction_ok = false;     // N >= 0 and |F| <= mu N
  bool liftoff_ok = false;      // liftoff_velocity >= 0
  bool valid = false;           // friction_ok && liftoff_ok
  std::string reason;           // empty when valid, otherwise what failed and by how much
};
ImpactResult impactMap(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x_minus,
                       const ImpactSettings& settings = {});

// The pinned motion nearest to a floating one whose stance foot (leg 1) moves at `stance_foot_velocity` (world,
// m/s), in the kinetic-energy metric: dqe+ = dqe - De^-1 E' (E De^-1 E')^-1 E dqe with E the stance foot's Jacobian
// and E dqe = stance_foot_velocity, i.e. the velocity a plastic impulse at the stance foot leaves (the impact map's
// projection, applied to leg 1's foot; the angular momentum about the foot is unchanged). Returns [q; dq+]: the
// pinned model's state of a compliant contact's motion (docs/mujoco.md "The controller's state"). dqe's
// hip velocity is not needed: the correction depends on E dqe only. A zero foot velocity returns x unchanged.
Vec10 pinnedProjection(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x, const Vec2& stance_foot_velocity);

// Stance-foot ground reaction lambda = [F; N] (N; F tangential along +x, N normal along +z) on the robot, affine in
// the torque: lambda = A(x) u + b(x) (docs/rabbit.md section 3). Computed by Newton for the whole robot on the pinned
// model, lambda = m (J_c ddq + J_c' dq - g) with ddq = D^-1 (B u - H); equal to the multiplier of the extended
// model with the stance foot held (tested to 1e-9).
struct GroundReaction {
  Mat24 A;
  Vec2 b;
  Vec2 operator()(const Vec4& u) const { return A * u + b; }
};
GroundReaction groundReaction(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x);
// The same with D^-1 B and D^-1 H of the pinned dynamics at x already computed by the caller.
GroundReaction groundReaction(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x, const Mat54& Dinv_B,
                              const Vec5& Dinv_H);
// lambda = [F; N] for the torque u, from the acceleration u gives (one solve with pinnedFactor; groundReaction(x)(u)
// to round-off).
Vec2 groundReactionForce(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x, const Vec4& u);

// Energies of the pinned stance (J): kinetic 1/2 dq' D dq, potential with the stance foot at height 0.
double kineticEnergy(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x);
double potentialEnergy(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q);
double totalEnergy(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x);

}  // namespace rcbf::walking
