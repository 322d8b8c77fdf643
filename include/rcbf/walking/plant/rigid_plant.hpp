#pragma once
// The rigid plant (plant.hpp): RABBIT's pinned-stance flow with the rigid impact map (robot/rabbit_system.hpp),
// integrated by the hybrid simulator (Dormand-Prince 5(4), the guard located to 1e-12 s). This is the paper's
// plant and the project's default: the stance foot is a pin, an impact is instantaneous.
//   contact:   the ground reaction at the interval's start, lambda(x(t), u) (groundReactionForce): the force the
//              held input produces at the sampled state; normal_min = N, ratio_max = |F / N|, no lift-off or slip
//   touch-down: the located guard crossing; the impact map gives x_plus, the impulse and the old stance foot's
//              lift-off velocity; invalid (impulse outside the cone |F| <= impact_friction N, or the old stance
//              foot not lifting off) stops the plant
// With a mirror (a plant whose two legs differ) every valid impact switches to the other model.
// On a terrain with heights (PlantSetup::terrain) the guard is the swing foot reaching the surface under it (the top
// of the stone there, else the floor), relative to the stance foot's height; an event where the foot is below that
// top by more than kStubTolerance is the foot crossing a stone's face: a stub (Touchdown::stubbed, the plant stops).
#include "rcbf/hybrid/simulator.hpp"
#include "rcbf/walking/plant/plant.hpp"
#include "rcbf/walking/robot/rabbit_system.hpp"

#include <memory>

namespace rcbf::walking {

class RigidPlant final : public Plant {
 public:
  static constexpr double kStubTolerance = 1e-6;  // m, a landing's swing foot is on the top to the event tolerance
  // Keeps references to *setup.truth and *setup.mirror (must outlive the plant).
  explicit RigidPlant(const PlantSetup& setup);
  ~RigidPlant() override;

  const char* name() const override { return "rigid"; }
  void reset(double t, const Vec10& x, double stance_x) override;
  double time() const override { return sim_->time(); }
  const Vec10& state() const override { return x_; }
  Vec2 stanceFootVelocity() const override { return Vec2::Zero(); }
  PlantStep advance(const Vec4& u, double t_stop) override;
  const Rabbit& kinematics() const override { return system_.rabbit(); }
  PlantWork work() const override {
    return {sim_->rhsEvaluations(), sim_->guardEvaluations(), sim_->integratorSteps()};
  }

  const RabbitSystem& system() const { return system_; }

 private:
  RabbitWorkspace& ws() { return system_.ws(); }
  const Rabbit& truth_;
  RabbitSystem system_;
  std::unique_ptr<hybrid::Simulator> sim_;
  double impact_friction_;
  double stance_x_ = 0.0;
  double stance_z_ = 0.0;  // world z of the stance foot (the stance stone's top; 0 on flat terrain)
  const Terrain* terrain_ = nullptr;  // with heights only
  Vec10 x_ = Vec10::Zero();
  Eigen::VectorXd u_;
};

}  // namespace rcbf::walking
