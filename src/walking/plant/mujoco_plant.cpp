// The MuJoCo plant: controller coordinates <-> MuJoCo state, zero-order hold over the substeps, contact forces.
#include "rcbf/walking/plant/mujoco_plant.hpp"

#include "rcbf/walking/plant/mujoco_model.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace rcbf::walking {
namespace {

int find(const mjModel* m, int type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw std::runtime_error(std::string("MuJoCo plant: no element named ") + name);
  return id;
}

constexpr double kTorqueLimit = 150.0;  // N m, the motors' ctrlrange (mujoco_model.cpp)

}  // namespace

MujocoPlant::MujocoPlant(const Rabbit& rabbit, const MujocoSettings& settings, const GuardSettings& guard,
                         const Terrain* terrain)
    : rabbit_(rabbit), settings_(settings), guard_(guard), ws_(rabbit) {
  mjcf_ = mujocoMjcf(rabbit.description(), rabbit.options(), settings, terrain);
  m_ = loadMjcf(mjcf_);
  d_ = mj_makeData(m_);
  auto joint = [&](const char* name, int& qpos, int& dof) {
    const int j = find(m_, mjOBJ_JOINT, name);
    qpos = m_->jnt_qposadr[j];
    dof = m_->jnt_dofadr[j];
  };
  joint(mjcf::kSlideX, id_.qpos_x, id_.dof_x);
  joint(mjcf::kSlideZ, id_.qpos_z, id_.dof_z);
  joint(mjcf::kPitch, id_.qpos_pitch, id_.dof_pitch);
  for (int i = 0; i < 2; ++i) {
    joint(mjcf::kHip[i], id_.qpos_hip[i], id_.dof_hip[i]);
    joint(mjcf::kKnee[i], id_.qpos_knee[i], id_.dof_knee[i]);
    id_.act_hip[i] = find(m_, mjOBJ_ACTUATOR, mjcf::kHip[i]);
    id_.act_knee[i] = find(m_, mjOBJ_ACTUATOR, mjcf::kKnee[i]);
    id_.site_foot[i] = find(m_, mjOBJ_SITE, mjcf::kFoot[i]);
    id_.geom_foot[i] = find(m_, mjOBJ_GEOM, mjcf::kFootGeom[i]);
  }
  id_.geom_ground = find(m_, mjOBJ_GEOM, mjcf::kGround);
  const int torso = find(m_, mjOBJ_BODY, mjcf::kTorso);
  z0_ = m_->body_pos[3 * torso + 2];
  if (m_->nq != 7 || m_->nv != 7 || m_->nu != 4)
    throw std::runtime_error("MuJoCo plant: expected nq = nv = 7 and nu = 4 in the generated model");
  reset(Vec10::Zero(), 1, Vec2::Zero());
}

MujocoPlant::~MujocoPlant() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

int MujocoPlant::substeps(double control_period) const {
  // The period is a difference of clock readings (t_anchor + k T minus MuJoCo's time, which sums its timesteps): its
  // round-off grows with the time, ~1e-12 s after 6 s of 0.5 ms steps, so the tolerance is a fraction of a timestep
  // (a relative 1e-9 of the period refused a 6 s walk).
  const double n = std::round(control_period / settings_.timestep);
  if (!(n >= 1) || std::abs(n * settings_.timestep - control_period) > 1e-6 * settings_.timestep)
    throw std::invalid_argument("MuJoCo plant: the control period " + std::to_string(control_period) +
                                " s is not a whole number of timesteps (" + std::to_string(settings_.timestep) +
                                " s)");
  return static_cast<int>(n);
}

Vec2 MujocoPlant::groundedFoot(const Vec10& x, double x_foot, double ground) const {
  const double th = x[kQ1] + x[kQ31] + x[kQ41];
  return Vec2(x_foot, ground + settings_.foot_radius * (1.0 - std::cos(th)));
}

Vec2 MujocoPlant::lowestPointVelocity(int leg) const {
  if (leg != 1 && leg != 2)
    throw std::invalid_argument("MuJoCo plant: leg: expected 1 or 2, got " + std::to_string(leg));
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  mj_comVel(m_, d_);
  mjtNum v[6];  // [angular; linear] at the sphere's centre, world orientation
  mj_objectVelocity(m_, d_, mjOBJ_GEOM, id_.geom_foot[leg - 1], v, 0);
  // p = c - r z:  v_p = v_c + omega x (-r z) = v_c - r omega_y x  (planar: omega along +y)
  return Vec2(v[3] - settings_.foot_radius * v[1], v[5]);
}

Vec7 MujocoPlant::qFloating() const {
  Vec7 q;
  q << d_->qpos[id_.qpos_x], d_->qpos[id_.qpos_z] + z0_, d_->qpos[id_.qpos_pitch], d_->qpos[id_.qpos_hip[0]],
      d_->qpos[id_.qpos_hip[1]], d_->qpos[id_.qpos_knee[0]], d_->qpos[id_.qpos_knee[1]];
  return q;
}

Vec7 MujocoPlant::vFloating() const {
  Vec7 v;
  v << d_->qvel[id_.dof_x], d_->qvel[id_.dof_z], d_->qvel[id_.dof_pitch], d_->qvel[id_.dof_hip[0]],
      d_->qvel[id_.dof_hip[1]], d_->qvel[id_.dof_knee[0]], d_->qvel[id_.dof_knee[1]];
  return v;
}

void MujocoPlant::reset(const Vec10& x, int stance_leg, const Vec2& stance_foot, double time) {
  if (stance_leg != 1 && stance_leg != 2)
    throw std::invalid_argument("MuJoCo plant: stance leg: expected 1 or 2, got " + std::to_string(stance_leg));
  const Vec5 q = x.head<5>(), dq = x.tail<5>();
  // Role order [x_hip, z_hip, q1, q31, q32, q41, q42] -> MuJoCo's legs.
  Vec7 qf = toFloatingOrder(extendedCoordinates(rabbit_, ws_, q, stance_foot));
  Vec7 vf = toFloatingOrder(extendedVelocity(rabbit_, ws_, q, dq));
  if (stance_leg == 2) {
    std::swap(qf[3], qf[4]);
    std::swap(qf[5], qf[6]);
    std::swap(vf[3], vf[4]);
    std::swap(vf[5], vf[6]);
  }
  setState(qf, vf, stance_leg, time);
}

void MujocoPlant::setState(const Vec7& qf, const Vec7& vf, int stance_leg, double time) {
  if (stance_leg != 1 && stance_leg != 2)
    throw std::invalid_argument("MuJoCo plant: stance leg: expected 1 or 2, got " + std::to_string(stance_leg));
  mj_resetData(m_, d_);
  const int qa[7] = {id_.qpos_x, id_.qpos_z, id_.qpos_pitch, id_.qpos_hip[0], id_.qpos_hip[1], id_.qpos_knee[0],
                     id_.qpos_knee[1]};
  const int va[7] = {id_.dof_x, id_.dof_z, id_.dof_pitch, id_.dof_hip[0], id_.dof_hip[1], id_.dof_knee[0],
                     id_.dof_knee[1]};
  for (int i = 0; i < 7; ++i) {
    d_->qpos[qa[i]] = qf[i];
    d_->qvel[va[i]] = vf[i];
  }
  d_->qpos[id_.qpos_z] -= z0_;
  d_->time = time;
  stance_ = stance_leg;
  armed_ = false;
  mj_forward(m_, d_);
  checkWarnings();
  Vec2 f[2];
  footForces(f);
  meas_ = PlantMeasurement{};
  for (int leg = 0; leg < 2; ++leg) {
    FootMeasurement& fm = meas_.feet[leg];
    fm.force_mean = fm.force_last = f[leg];
    fm.normal_min = fm.normal_max = f[leg][1];
    fm.ratio_max = f[leg][1] > 0 ? std::abs(f[leg][0]) / f[leg][1] : 0.0;
    fm.in_contact = contact_[leg] = f[leg][1] > 0;
    slip_ref_[leg] = rollCoordinate(leg, d_->qpos);
  }
  const FootMeasurement& st = meas_.feet[stance_leg - 1];
  meas_.stance_force_mean = st.force_mean;
  meas_.stance_normal_min = st.normal_min;
  meas_.stance_ratio_max = st.ratio_max;
  meas_.stance_lost = !st.in_contact;
  finish();
}

double MujocoPlant::tibiaAngle(int leg, const double* qpos) const {
  return qpos[id_.qpos_pitch] + qpos[id_.qpos_hip[leg]] + qpos[id_.qpos_knee[leg]];
}

double MujocoPlant::rollCoordinate(int leg, const double* qpos) const {
  return d_->geom_xpos[3 * id_.geom_foot[leg]] - settings_.foot_radius * tibiaAngle(leg, qpos);
}

void MujocoPlant::footForces(Vec2 (&f)[2]) const {
  f[0].setZero();
  f[1].setZero();
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    int leg = -1;
    double sign = 1.0;  // MuJoCo's contact force acts on geom2, along the normal from geom1 to geom2
    for (int l = 0; l < 2; ++l) {
      if (c.geom2 == id_.geom_foot[l]) leg = l;
      if (c.geom1 == id_.geom_foot[l]) leg = l, sign = -1.0;
    }
    if (leg < 0) continue;
    mjtNum local[6];
    mj_contactForce(m_, d_, i, local);
    // World force: local components along the frame's rows (normal, tangent 1, tangent 2).
    double world[3];
    for (int k = 0; k < 3; ++k)
      world[k] = local[0] * c.frame[k] + local[1] * c.frame[3 + k] + local[2] * c.frame[6 + k];
    f[leg][0] += sign * world[0];
    f[leg][1] += sign * world[2];
  }
}

void MujocoPlant::checkWarnings() const {
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC})
    if (d_->warning[w].number > 0)
      throw std::runtime_error("MuJoCo plant: the simulation diverged (bad qpos / qvel / qacc) at t = " +
                               std::to_string(d_->time) + " s");
}

const PlantMeasurement& MujocoPlant::advance(const Vec4& u, double control_period) {
  const int n = substeps(control_period);
  const int s = stance_ - 1, o = 1 - s;  // MuJoCo leg index of the stance / other leg
  d_->ctrl[id_.act_hip[s]] = u[0];
  d_->ctrl[id_.act_hip[o]] = u[1];
  d_->ctrl[id_.act_knee[s]] = u[2];
  d_->ctrl[id_.act_knee[o]] = u[3];
  meas_ = PlantMeasurement{};
  meas_.torque_clamped = u.cwiseAbs().maxCoeff() > kTorqueLimit;
  meas_.substeps = n;
  for (auto& fm : meas_.feet) fm.normal_min = INFINITY;
  meas_.stance_normal_min = INFINITY;
  Vec2 sum[2] = {Vec2::Zero(), Vec2::Zero()}, stance_sum = Vec2::Zero();
  const bool rk4 = settings_.integrator == MujocoIntegrator::kRK4;
  double qpre[7];
  for (int k = 0; k < n; ++k) {
    std::memcpy(qpre, d_->qpos, sizeof(qpre));
    // Forward dynamics at the substep's start state (kinematics, contacts, constraint forces), then integrate:
    // mj_step1 + mj_step2 is mj_step for euler and implicit; for rk4, mj_forward then mj_RungeKutta is mj_step.
    if (rk4) {
      mj_checkPos(m_, d_);
      mj_checkVel(m_, d_);
      mj_forward(m_, d_);
      mj_checkAcc(m_, d_);
    } else {
      mj_step1(m_, d_);
    }
    // Swing-foot kinematics for the guard (the stance leg is that of the period's start until its end).
    mjtNum vel[6];
    mj_objectVelocity(m_, d_, mjOBJ_SITE, id_.site_foot[o], vel, 0);
    const double ahead = d_->site_xpos[3 * id_.site_foot[o]] - d_->site_xpos[3 * id_.site_foot[s]];
    armed_ = ahead >= guard_.min_step && (vel[5] < 0.0 || armed_);
    if (rk4)
      mj_RungeKutta(m_, d_, 4);
    else
      mj_step2(m_, d_);  // forces of the start state, then qpos / qvel integrated; contacts and efc_force stay
    Vec2 f[2];
    footForces(f);
    for (int leg = 0; leg < 2; ++leg) {
      FootMeasurement& fm = meas_.feet[leg];
      const double N = f[leg][1];
      sum[leg] += f[leg];
      fm.force_last = f[leg];
      fm.normal_min = std::min(fm.normal_min, N);
      fm.normal_max = std::max(fm.normal_max, N);
      const bool contact = N > 0.0;
      if (contact) {
        ++fm.contact_substeps;
        fm.ratio_max = std::max(fm.ratio_max, std::abs(f[leg][0]) / N);
      }
      // A swing foot's slip is counted from the substep its contact began (geom_xpos: this substep's start).
      if (contact && !contact_[leg] && leg == o) slip_ref_[leg] = rollCoordinate(leg, qpre);
      contact_[leg] = contact;
      fm.in_contact = contact;
    }
    if (!meas_.touchdown && armed_ && f[o][1] > settings_.touchdown_force) {
      meas_.touchdown = true;
      meas_.touchdown_substep = k;
    }
    const Vec2& fs = f[meas_.touchdown ? o : s];  // this substep's stance foot
    stance_sum += fs;
    meas_.stance_normal_min = std::min(meas_.stance_normal_min, fs[1]);
    if (fs[1] > 0.0)
      meas_.stance_ratio_max = std::max(meas_.stance_ratio_max, std::abs(fs[0]) / fs[1]);
    else
      meas_.stance_lost = true;
  }
  checkWarnings();
  for (int leg = 0; leg < 2; ++leg) meas_.feet[leg].force_mean = sum[leg] / n;
  meas_.stance_force_mean = stance_sum / n;
  if (meas_.touchdown) {
    stance_ = 3 - stance_;
    armed_ = false;
  }
  finish();
  return meas_;
}

void MujocoPlant::finish() {
  // End-of-period kinematics of the current qpos (positions, and what the site Jacobians need).
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  const int s = stance_ - 1, o = 1 - s;
  meas_.time = d_->time;
  meas_.stance = stance_;
  const double* qp = d_->qpos;
  const double* qv = d_->qvel;
  meas_.x << qp[id_.qpos_hip[s]], qp[id_.qpos_hip[o]], qp[id_.qpos_knee[s]], qp[id_.qpos_knee[o]],
      qp[id_.qpos_pitch], qv[id_.dof_hip[s]], qv[id_.dof_hip[o]], qv[id_.dof_knee[s]], qv[id_.dof_knee[o]],
      qv[id_.dof_pitch];
  meas_.hip = Vec2(qp[id_.qpos_x], qp[id_.qpos_z] + z0_);
  mjtNum jacp[3 * 7];
  for (int leg = 0; leg < 2; ++leg) {
    FootMeasurement& fm = meas_.feet[leg];
    const int site = id_.site_foot[leg];
    fm.position = Vec2(d_->site_xpos[3 * site], d_->site_xpos[3 * site + 2]);
    mj_jacSite(m_, d_, jacp, nullptr, site);
    double vx = 0.0, vz = 0.0;
    for (int j = 0; j < 7; ++j) {
      vx += jacp[j] * qv[j];
      vz += jacp[2 * 7 + j] * qv[j];
    }
    fm.velocity = Vec2(vx, vz);
    fm.slip = rollCoordinate(leg, qp) - slip_ref_[leg];
  }
  meas_.stance_foot = meas_.feet[s].position;
  meas_.stance_foot_velocity = meas_.feet[s].velocity;
}

}  // namespace rcbf::walking
