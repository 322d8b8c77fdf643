// `rcbf model`: summary of a biped model file, YAML or URDF (total mass, link table, actuators, options, a URDF's
// joint map), text or JSON; it also writes the model as YAML (--yaml), URDF (--urdf) or MJCF (--mjcf).
#include "command.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/plant/mujoco_model.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/rabbit.hpp"
#include "rcbf/walking/robot/urdf_file.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

namespace {

using namespace rcbf::model;
using namespace rcbf::walking;

nlohmann::json linkJson(const char* name, int count, const LinkParams& l) {
  return {{"name", name}, {"count", count},  {"mass_kg", l.mass},
          {"length_m", l.length}, {"inertia_kgm2", l.inertia}, {"com_m", l.com}};
}

nlohmann::json summary(const Description& d, const Options& o, double total_mass) {
  nlohmann::json j;
  j["model"] = d.name;
  j["file"] = d.source;
  j["total_mass_kg"] = total_mass;
  j["robot_mass_kg"] = d.totalMass();
  j["gravity_mps2"] = d.gravity;
  j["links"] = {linkJson("torso", 1, d.torso), linkJson("femur", 2, d.femur), linkJson("tibia", 2, d.tibia)};
  j["actuators"] = {{"count", 4},
                    {"joints", {"hip_1", "hip_2", "knee_1", "knee_2"}},
                    {"gear_ratio", d.actuators.gear_ratio},
                    {"rotor_inertia_kgm2", d.actuators.rotor_inertia},
                    {"reflected_inertia_kgm2", d.actuators.reflectedInertia()}};
  j["options"] = {{"load_mass_kg", o.load_mass},
                  {"load_position_m", o.loadPosition(d)},
                  {"rotor_inertia", o.rotor_inertia}};
  return j;
}

// A URDF's joint map: q_model = sign * q_urdf + offset, limits in model coordinates.
nlohmann::json urdfJson(const UrdfBiped& u) {
  nlohmann::json joints = nlohmann::json::array();
  for (const UrdfJoint& j : u.joints) {
    nlohmann::json o = {{"name", j.name}, {"coordinate", j.coordinate}, {"sign", j.sign}, {"offset_rad", j.offset}};
    if (j.lower) o["lower_rad"] = *j.lower;
    if (j.upper) o["upper_rad"] = *j.upper;
    joints.push_back(o);
  }
  return {{"links", u.links}, {"torso_offset_rad", u.torso_offset}, {"joints", joints}};
}

void printUrdf(const UrdfBiped& u) {
  std::printf("URDF links: torso %s, femurs %s %s, tibias %s %s; q_torso = root pitch %+.6g\n", u.links[0].c_str(),
              u.links[1].c_str(), u.links[2].c_str(), u.links[3].c_str(), u.links[4].c_str(), u.torso_offset);
  for (const UrdfJoint& j : u.joints) {
    std::printf("  %s = %s%s %+.6g", j.coordinate.c_str(), j.sign > 0 ? "" : "-", j.name.c_str(), j.offset);
    if (j.lower) std::printf(", limits [%.6g, %.6g] rad", *j.lower, *j.upper);
    std::printf("\n");
  }
}

void writeText(const std::string& flag, const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!(out << text)) throw rcbf::cli::InputError(flag + ": cannot write " + path);
}

void printText(const Description& d, const Options& o, double total_mass) {
  std::printf("model %s (%s)\n", d.name.c_str(), d.source.c_str());
  std::printf("total mass %.4g kg (robot %.4g kg + torso load %.4g kg), gravity %.4g m/s^2\n", total_mass,
              d.totalMass(), o.load_mass, d.gravity);
  std::printf("%-6s %5s %9s %9s %15s %7s\n", "link", "count", "mass kg", "length m", "inertia kg m^2", "com m");
  auto row = [](const char* n, int c, const LinkParams& l) {
    std::printf("%-6s %5d %9.4g %9.4g %15.4g %7.4g\n", n, c, l.mass, l.length, l.inertia, l.com);
  };
  row("torso", 1, d.torso);
  row("femur", 2, d.femur);
  row("tibia", 2, d.tibia);
  std::printf("(com: distance from the proximal joint along the link: hip for torso and femur, knee for tibia)\n");
  std::printf("actuators: 4 (both hips, both knees), gear ratio %.4g, rotor inertia %.4g kg m^2 (reflected %.4g kg m^2)\n",
              d.actuators.gear_ratio, d.actuators.rotor_inertia, d.actuators.reflectedInertia());
  std::printf("options: torso load %.4g kg at %.4g m from the hip; reflected rotor inertia %s\n", o.load_mass,
              o.loadPosition(d), o.rotor_inertia ? "on" : "off");
}

}  // namespace

RCBF_COMMAND(100, [](CLI::App& app, std::function<int()>& run) {
  struct Args {
    std::string file;
    double load = 0.0;
    double load_position = -1.0;
    bool rotor = false;
    bool json = false;
    std::string mjcf;
    std::string config;
    std::string yaml;
    std::string urdf;
    std::optional<unsigned long long> terrain_seed;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand("model", "Summary of a model file: total mass, link table, options");
  sub->add_option("--model", args->file, "model file (YAML, or URDF when it ends in .urdf; default: "
                                        "models/rabbit.yaml)");
  sub->add_option("--load", args->load, "torso point load, kg")->capture_default_str();
  sub->add_option("--load-position", args->load_position, "load position along the torso from the hip, m "
                                                          "(default: the torso COM)");
  sub->add_flag("--rotor-inertia", args->rotor, "add the reflected rotor inertia gear^2 J_rotor at each joint");
  sub->add_flag("--json", args->json, "print JSON instead of text");
  sub->add_option("--mjcf", args->mjcf, "also write the MuJoCo plant's MJCF (docs/mujoco.md) to this file, for "
                                        "MuJoCo's viewer (`simulate FILE`)");
  sub->add_option("--config", args->config, "experiment config whose `plant:` section sets the MJCF's options "
                                            "(default: the plant defaults)");
  sub->add_option("--terrain-seed", args->terrain_seed,
                  "with --mjcf: the stones of this run seed's terrain (the `terrain:` section of --config) as box "
                  "geoms, when the terrain has heights (docs/mujoco.md)");
  sub->add_option("--yaml", args->yaml, "also write the model as a YAML model file (docs/model.md)");
  sub->add_option("--urdf", args->urdf, "also write the model as URDF (docs/model.md \"URDF\")");
  sub->callback([&run, args] {
    run = [args] {
      const std::string path = args->file.empty() ? defaultModelPath() : rcbf::resolveDataPath(args->file);
      std::optional<UrdfBiped> urdf;
      if (isUrdfPath(path)) urdf = readUrdf(path);
      const Description d = urdf ? urdf->description : loadModel(path);
      Options o;
      o.load_mass = args->load;
      if (args->load_position >= 0.0) o.load_position = args->load_position;
      o.rotor_inertia = args->rotor;
      const rcbf::walking::Rabbit rabbit(d, o);  // validates the options and builds both trees
      if (!args->config.empty() && args->mjcf.empty()) throw rcbf::cli::InputError("--config: needs --mjcf FILE");
      if (args->terrain_seed && args->mjcf.empty()) throw rcbf::cli::InputError("--terrain-seed: needs --mjcf FILE");
      if (!args->mjcf.empty()) {
        const rcbf::walking::ExperimentConfig cfg =
            args->config.empty() ? rcbf::walking::ExperimentConfig{} : rcbf::walking::loadExperimentConfig(args->config);
        const rcbf::walking::MujocoSettings settings =
            args->config.empty() ? rcbf::walking::MujocoSettings{} : cfg.plant.mujoco;
        // The stones: of --terrain-seed, else (a config with heights) of seed 0; none on a flat terrain.
        std::optional<rcbf::walking::Terrain> terrain;
        if (args->terrain_seed || cfg.terrain.hasHeights())
          terrain = rcbf::walking::makeTerrain(cfg.terrain, args->terrain_seed.value_or(0));
        const std::string xml = rcbf::walking::mujocoMjcf(d, o, settings, terrain ? &*terrain : nullptr);
        writeText("--mjcf", args->mjcf, xml);
      }
      if (!args->yaml.empty()) writeText("--yaml", args->yaml, writeModel(d));
      if (!args->urdf.empty()) writeText("--urdf", args->urdf, writeUrdf(d));
      if (args->json) {
        nlohmann::json j = summary(d, o, rabbit.totalMass());
        if (urdf) j["urdf"] = urdfJson(*urdf);
        std::cout << j.dump(2) << "\n";
      } else {
        printText(d, o, rabbit.totalMass());
        if (urdf) printUrdf(*urdf);
      }
      return rcbf::cli::kExitOk;
    };
  });
});
