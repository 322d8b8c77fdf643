// The table of plants.
#include "rcbf/walking/plant/plant_kind.hpp"

#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/plant/mujoco_walk_plant.hpp"
#include "rcbf/walking/plant/rigid_plant.hpp"

#include <stdexcept>

namespace rcbf::walking {

namespace {
std::unique_ptr<Plant> makeRigid(const PlantSetup& s) { return std::make_unique<RigidPlant>(s); }
std::unique_ptr<Plant> makeMujoco(const PlantSetup& s) { return std::make_unique<MujocoWalkPlant>(s); }
}  // namespace

const std::vector<PlantKindRow>& plantKinds() {
  static const std::vector<PlantKindRow> rows{
      {PlantKind::Rigid, "rigid", {}, &makeRigid},
      {PlantKind::Mujoco, "mujoco",
       {"timestep", "solver", "solver_iterations", "solver_tolerance", "integrator", "cone", "friction", "solref",
        "solimp", "impratio", "foot_radius", "touchdown_force"},
       &makeMujoco},
  };
  return rows;
}

namespace {
const PlantKindRow& row(PlantKind kind) {
  for (const PlantKindRow& r : plantKinds())
    if (r.kind == kind) return r;
  throw std::logic_error("plant kind without a row in plantKinds()");
}
}  // namespace

const char* toString(PlantKind kind) { return row(kind).name; }

std::optional<PlantKind> parsePlantKind(const std::string& name) {
  for (const PlantKindRow& r : plantKinds())
    if (name == r.name) return r.kind;
  return std::nullopt;
}

std::string plantKindNames() {
  std::string s;
  const auto& rows = plantKinds();
  for (std::size_t i = 0; i < rows.size(); ++i)
    s += (i == 0 ? "" : i + 1 == rows.size() ? " or " : ", ") + std::string(rows[i].name);
  return s;
}

PlantKind plantKindFromString(const std::string& name, const std::string& field) {
  if (const auto k = parsePlantKind(name)) return *k;
  throw rcbf::InputError(field + ": expected " + plantKindNames() + ", got '" + name + "'");
}

std::unique_ptr<Plant> makePlant(const PlantSetup& setup) {
  if (!setup.truth) throw std::invalid_argument("makePlant: no true model");
  return row(setup.config.kind).make(setup);
}

}  // namespace rcbf::walking
