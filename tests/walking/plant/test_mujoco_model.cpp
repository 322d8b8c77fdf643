// The one MJCF of the project (mujoco_model.hpp), run by the MuJoCo plant: it loads, carries the settings, and its
// dynamics and geometry are our model's (mass matrix and bias against walking::makeBiped with the load, rotor
// inertia and link errors; foot sites against our kinematics). The dynamics cross-check of the model layer.
#include "../../common/data_root.hpp"
#include "rcbf/model/planar.hpp"
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/config/uncertainty_set.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/plant/mujoco_model.hpp"
#include "rcbf/walking/plant/mujoco_plant.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <random>

namespace {

using namespace rcbf;
using namespace rcbf::walking;

// 200 random floating states (hip in a 2 m box, angles +-1.5 rad, rates +-3): MuJoCo's M and bias (qfrc_bias) of
// the one MJCF (mujocoMjcf, loaded by MujocoRabbitModel as the plant loads it) against model::massMatrix /
// biasForces of walking::makeBiped on the same description and options, link errors included.
void compareDynamics(const walking::Options& options) {
  const walking::Description desc = walking::loadModel(walking::defaultModelPath());
  const model::Planar p = walking::makeBiped(desc, options);
  model::Workspace ws(p);
  MujocoRabbitModel mj(desc, options);
  const mjModel* m = mj.model();
  ASSERT_EQ(mj.nv(), 7);
  EXPECT_NEAR(mj_getTotalmass(m), Rabbit(desc, options).totalMass(), 1e-12);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-1.0, 1.0), ang(-1.5, 1.5), vel(-3.0, 3.0);
  double worst_M = 0.0, worst_joint_M = 0.0, worst_h = 0.0;
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd q(7), v(7);
    q << pos(rng), 0.8 + pos(rng), ang(rng), ang(rng), ang(rng), ang(rng), ang(rng);
    for (int i = 0; i < 7; ++i) v[i] = vel(rng);
    mj.forward(q, v);
    const Eigen::MatrixXd Mmj = mj.massMatrix();
    const Eigen::VectorXd hmj = mj.biasForces();
    const Eigen::MatrixXd M = model::massMatrix(p, ws, q);
    const Eigen::VectorXd h = model::biasForces(p, ws, q, v);
    const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
    worst_M = std::max(worst_M, (M - Mmj).cwiseAbs().maxCoeff() / scale);
    // The joint block (pitch and the four leg joints) with the base held: what a pinned base sees.
    worst_joint_M = std::max(worst_joint_M, (M - Mmj).bottomRightCorner<5, 5>().cwiseAbs().maxCoeff() / scale);
    worst_h = std::max(worst_h, (h - hmj).cwiseAbs().maxCoeff() / std::max(1.0, h.cwiseAbs().maxCoeff()));
  }
  std::printf("load %.1f kg at %.2f m, rotor %d: worst relative error M %.2e (joint block %.2e), bias %.2e\n",
              options.load_mass, options.loadPosition(desc), options.rotor_inertia, worst_M, worst_joint_M, worst_h);
  EXPECT_LE(worst_M, 1e-12);
  EXPECT_LE(worst_joint_M, 1e-12);
  EXPECT_LE(worst_h, 1e-12);
}

TEST(MujocoModel, MassMatrixAndBiasAreOurs) { compareDynamics({}); }

TEST(MujocoModel, MassMatrixAndBiasAreOursWithTheTorsoLoad) {
  walking::Options o;
  o.load_mass = 15.0;
  compareDynamics(o);
  o.load_position = 0.55;  // away from the torso's COM
  compareDynamics(o);
}

TEST(MujocoModel, MassMatrixAndBiasAreOursWithRotorInertia) {
  walking::Options o;
  o.rotor_inertia = true;
  compareDynamics(o);
  o.load_mass = 7.5;
  compareDynamics(o);
}

// A true plant of the uncertainty set: different errors on every link, so the two legs differ (MuJoCo's legs are
// fixed: leg 1 carries femur_1 / tibia_1's errors, as the floating tree does).
TEST(MujocoModel, MassMatrixAndBiasAreOursWithLinkErrors) {
  walking::Options o;
  o.load_mass = 10.0;
  const double e[5][3] = {{0.08, -0.05, 0.03}, {-0.1, 0.07, -0.04}, {0.06, 0.1, 0.05}, {0.09, -0.08, -0.06},
                          {-0.07, 0.04, 0.08}};
  for (int i = 0; i < 5; ++i) o.link_errors.links[static_cast<std::size_t>(i)] = {e[i][0], e[i][1], e[i][2]};
  compareDynamics(o);
}

// The plant loads the same text (one writer, one loader).
TEST(MujocoModel, ThePlantRunsTheCrossCheckedModel) {
  walking::Options o;
  o.load_mass = 10.0;
  o.link_errors.links[2] = {0.06, 0.1, 0.05};
  const Rabbit rabbit = Rabbit::load(walking::defaultModelPath(), o);
  MujocoPlant plant(rabbit);
  MujocoRabbitModel mj(rabbit.description(), o);
  EXPECT_EQ(plant.mjcf(), mj.mjcf());
  EXPECT_EQ(plant.model()->opt.gravity[2], -9.81);
  EXPECT_EQ(mj.model()->opt.gravity[2], -9.81);
}

TEST(MujocoModel, CarriesTheSettings) {
  MujocoSettings s;
  s.timestep = 0.00025;
  s.solver = MujocoSolver::kCG;
  s.solver_iterations = 37;
  s.solver_tolerance = 1e-9;
  s.integrator = MujocoIntegrator::kImplicit;
  s.cone = MujocoCone::kPyramidal;
  s.friction = 0.7;
  s.timeconst = 0.01;
  s.dampratio = 0.8;
  s.solimp = {0.8, 0.9, 0.002, 0.4, 3.0};
  s.foot_radius = 0.015;
  walking::Options o;
  o.load_mass = 10.0;
  o.load_position = 0.5;
  const Rabbit rabbit = Rabbit::load(walking::defaultModelPath(), o);
  MujocoPlant plant(rabbit, s);
  const mjModel* m = plant.model();
  EXPECT_EQ(m->opt.timestep, 0.00025);
  EXPECT_EQ(m->opt.solver, mjSOL_CG);
  EXPECT_EQ(m->opt.iterations, 37);
  EXPECT_EQ(m->opt.tolerance, 1e-9);
  EXPECT_EQ(m->opt.integrator, mjINT_IMPLICIT);
  EXPECT_EQ(m->opt.cone, mjCONE_PYRAMIDAL);
  EXPECT_EQ(m->opt.gravity[2], -9.81);
  for (const char* g : {"foot_1_sphere", "foot_2_sphere", "ground"}) {
    const int id = mj_name2id(m, mjOBJ_GEOM, g);
    ASSERT_GE(id, 0) << g;
    EXPECT_EQ(m->geom_friction[3 * id], 0.7) << g;
    EXPECT_EQ(m->geom_solref[2 * id], 0.01) << g;
    EXPECT_EQ(m->geom_solref[2 * id + 1], 0.8) << g;
    for (int i = 0; i < 5; ++i) EXPECT_EQ(m->geom_solimp[5 * id + i], s.solimp[i]) << g;
    EXPECT_EQ(m->geom_condim[id], 3) << g;
  }
  EXPECT_EQ(m->geom_size[3 * mj_name2id(m, mjOBJ_GEOM, "foot_1_sphere")], 0.015);
  // Only the two foot spheres and the ground can collide, and the feet not with each other.
  int colliding = 0;
  for (int g = 0; g < m->ngeom; ++g) colliding += (m->geom_contype[g] | m->geom_conaffinity[g]) != 0;
  EXPECT_EQ(colliding, 3);
  const int f1 = mj_name2id(m, mjOBJ_GEOM, "foot_1_sphere"), f2 = mj_name2id(m, mjOBJ_GEOM, "foot_2_sphere");
  EXPECT_EQ(m->geom_contype[f1] & m->geom_conaffinity[f2], 0);
  // Motors: hips and knees, gear 1, +-150 N m, clamped.
  ASSERT_EQ(m->nu, 4);
  for (int a = 0; a < 4; ++a) {
    EXPECT_EQ(m->actuator_gear[6 * a], 1.0);
    EXPECT_EQ(m->actuator_ctrllimited[a], 1);
    EXPECT_EQ(m->actuator_ctrlrange[2 * a], -150.0);
    EXPECT_EQ(m->actuator_ctrlrange[2 * a + 1], 150.0);
  }
  // The load: a welded body at 0.5 m along the torso holding 10 kg.
  const int load = mj_name2id(m, mjOBJ_BODY, "load");
  ASSERT_GE(load, 0);
  EXPECT_EQ(m->body_mass[load], 10.0);
  EXPECT_EQ(m->body_pos[3 * load + 2], 0.5);
  EXPECT_EQ(m->body_jntnum[load], 0);
}

// The foot sites are our model's foot points, the spheres one radius above them along the tibia.
TEST(MujocoModel, FeetAreTheModelsFootPoints) {
  const Rabbit rabbit = Rabbit::load(walking::defaultModelPath());
  model::Workspace ws(rabbit.floating());
  MujocoSettings s;
  MujocoPlant plant(rabbit, s);
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ang(-1.5, 1.5);
  double worst_site = 0.0, worst_sphere = 0.0;
  for (int k = 0; k < 100; ++k) {
    Vec7 q;
    q << ang(rng), 0.8 + ang(rng), ang(rng), ang(rng), ang(rng), ang(rng), ang(rng);
    plant.setState(q, Vec7::Zero(), 1);
    for (int leg = 0; leg < 2; ++leg) {
      const Vec2 foot = model::pointPosition(rabbit.floating(), ws, q, leg == 0 ? 4 : 5);  // foot_1, foot_2
      const int site = mj_name2id(m, mjOBJ_SITE, leg == 0 ? "foot_1" : "foot_2");
      const int geom = mj_name2id(m, mjOBJ_GEOM, leg == 0 ? "foot_1_sphere" : "foot_2_sphere");
      worst_site = std::max({worst_site, std::abs(d->site_xpos[3 * site] - foot[0]),
                             std::abs(d->site_xpos[3 * site + 1]), std::abs(d->site_xpos[3 * site + 2] - foot[1])});
      const double th = q[2] + q[3 + leg] + q[5 + leg];  // the tibia's absolute angle
      const Vec2 centre = foot + s.foot_radius * Vec2(std::sin(th), std::cos(th));
      worst_sphere = std::max({worst_sphere, std::abs(d->geom_xpos[3 * geom] - centre[0]),
                               std::abs(d->geom_xpos[3 * geom + 2] - centre[1])});
    }
  }
  EXPECT_LE(worst_site, 1e-14);
  EXPECT_LE(worst_sphere, 1e-14);
  // Standing straight (qpos = 0): hip at 0.8 m, both spheres' lowest points at the model's feet (z = 0). MuJoCo
  // makes a contact only at a penetration (distance < margin = 0): 1 um down, both spheres penetrate by 1 um.
  plant.reset(Vec10::Zero(), 1, Vec2::Zero());
  EXPECT_NEAR(plant.measure().hip[1], 0.8, 1e-15);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(d->qpos[i], 0.0);
  EXPECT_EQ(d->ncon, 0);
  plant.reset(Vec10::Zero(), 1, Vec2(0.0, -1e-6));
  ASSERT_EQ(d->ncon, 2);
  for (int c = 0; c < 2; ++c) EXPECT_NEAR(d->contact[c].dist, -1e-6, 1e-15);
}

TEST(MujocoModel, BadSettingsAreRefused) {
  const walking::Description desc = walking::loadModel(walking::defaultModelPath());
  MujocoSettings s;
  s.foot_radius = 0.2;
  try {
    mujocoMjcf(desc, {}, s);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("plant.foot_radius: expected a value in (0, 0.05] m, got 0.2"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace

namespace {

// The MuJoCo stones are the rigid terrain's: one box per stone, x over [lo, hi], from the floor up to its top; the
// ground plane at the floor. A flat terrain leaves the model text for text as it was.
TEST(MujocoModel, StonesAreTheTerrainsGeometry) {
  const Rabbit rabbit = Rabbit::load(walking::defaultModelPath());
  TerrainSettings ts;
  ts.height_min = -0.15;
  ts.height_max = 0.1;
  const Terrain t = makeTerrain(ts, 21);
  ASSERT_TRUE(t.heights);
  MujocoPlant plant(rabbit, {}, {}, &t);
  const mjModel* m = plant.model();
  double worst = 0.0;
  for (std::size_t k = 0; k < t.stones.size(); ++k) {
    const Stone& s = t.stones[k];
    const int g = mj_name2id(m, mjOBJ_GEOM, mjcf::stone(static_cast<int>(k)).c_str());
    ASSERT_GE(g, 0) << k;
    EXPECT_EQ(m->geom_type[g], mjGEOM_BOX);
    const double* pos = m->geom_pos + 3 * g;
    const double* size = m->geom_size + 3 * g;
    worst = std::max({worst, std::abs(pos[0] - size[0] - s.lo()), std::abs(pos[0] + size[0] - s.hi()),
                      std::abs(pos[2] + size[2] - s.top), std::abs(pos[2] - size[2] - t.floor)});
    EXPECT_EQ(m->geom_contype[g], 2);
    EXPECT_EQ(m->geom_conaffinity[g], 1);
  }
  std::printf("stones: worst geometry difference %.2e m over %zu stones\n", worst, t.stones.size());
  EXPECT_LE(worst, 1e-15);
  const int ground = mj_name2id(m, mjOBJ_GEOM, mjcf::kGround);
  EXPECT_EQ(m->geom_pos[3 * ground + 2], -2.0);
  // Colliding geoms: two feet, the floor and the 11 stones.
  int colliding = 0;
  for (int g = 0; g < m->ngeom; ++g) colliding += (m->geom_contype[g] | m->geom_conaffinity[g]) != 0;
  EXPECT_EQ(colliding, 3 + 11);
  // A flat terrain (heights false) writes the flat experiment's model.
  const Terrain flat = makeTerrain({}, 21);
  EXPECT_EQ(mujocoMjcf(rabbit.description(), rabbit.options(), {}, &flat),
            mujocoMjcf(rabbit.description(), rabbit.options(), {}));
}

}  // namespace

// A run's drawn contact (uncertainty.contact, uncertainty_set.hpp) reaches MuJoCo: the mjModel the plant loads
// carries the drawn friction, solref and foot radius on the feet and the ground, bit for bit, the rest as configured.
TEST(MujocoModel, CarriesADrawnContact) {
  const ExperimentConfig c = parseExperimentConfig(
      "plant: {kind: mujoco}\nuncertainty:\n  contact:\n    time_constant: {min: 0.002, max: 0.02}\n"
      "    damping_ratio: {min: 0.5, max: 2}\n    friction: {min: 0.6, max: 1.2}\n"
      "    foot_radius: {min: 0.01, max: 0.03}\n",
      "contact.yaml");
  const Rabbit rabbit = Rabbit::load(walking::defaultModelPath());
  for (std::uint64_t seed : {1ull, 2ull, 77ull}) {
    const TruthDraw d = drawTruth(seed, c);
    ASSERT_TRUE(d.contact);
    MujocoSettings s = c.plant.mujoco;
    applyContact(s, *d.contact);
    MujocoPlant plant(rabbit, s);
    const mjModel* m = plant.model();
    for (const char* g : {"foot_1_sphere", "foot_2_sphere", "ground"}) {
      const int id = mj_name2id(m, mjOBJ_GEOM, g);
      ASSERT_GE(id, 0) << g;
      EXPECT_EQ(m->geom_friction[3 * id], d.contact->friction) << g;
      EXPECT_EQ(m->geom_solref[2 * id], d.contact->timeconst) << g;
      EXPECT_EQ(m->geom_solref[2 * id + 1], d.contact->dampratio) << g;
      for (int i = 0; i < 5; ++i) EXPECT_EQ(m->geom_solimp[5 * id + i], c.plant.mujoco.solimp[i]) << g;
    }
    for (const char* g : {"foot_1_sphere", "foot_2_sphere"})
      EXPECT_EQ(m->geom_size[3 * mj_name2id(m, mjOBJ_GEOM, g)], d.contact->foot_radius) << g;
    EXPECT_EQ(m->opt.timestep, c.plant.mujoco.timestep);
    EXPECT_GT(std::abs(d.contact->timeconst - 0.005), 0.0);
  }
}
