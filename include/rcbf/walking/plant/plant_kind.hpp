#pragma once
// The plants a walk can run on, by the one name a user gives them (`plant.kind` in a config, `--plant`, runs.csv,
// summary.json): one table of name, factory and config keys. A new plant is a PlantKind value, one row here and
// its class (implementing plant.hpp's Plant); the config reader, the CLI and the files take it from the table.
//   rigid   the project's pinned-stance model with the rigid impact map (the paper's setting, the default)
//   mujoco  MuJoCo 2.2.2's compliant contact (docs/mujoco.md); its settings are the `plant:` keys it lists
#include "rcbf/walking/plant/plant.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rcbf::walking {

struct PlantKindRow {
  PlantKind kind;
  const char* name;
  // The `plant:` keys (besides `kind`) that configure this plant (plant_config.hpp).
  std::vector<std::string> keys;
  std::unique_ptr<Plant> (*make)(const PlantSetup& setup);
};

// Every plant, in the table's order.
const std::vector<PlantKindRow>& plantKinds();
// "rigid", "mujoco".
const char* toString(PlantKind kind);
// The kind named `name`, or nothing.
std::optional<PlantKind> parsePlantKind(const std::string& name);
// Throws rcbf::InputError("FIELD: expected rigid or mujoco, got 'NAME'").
PlantKind plantKindFromString(const std::string& name, const std::string& field = "plant");
// "rigid or mujoco" (for messages and --help).
std::string plantKindNames();

// The plant of setup.config.kind. Throws std::invalid_argument on bad settings.
std::unique_ptr<Plant> makePlant(const PlantSetup& setup);

}  // namespace rcbf::walking
