#pragma once
// Reading a biped model file (YAML). Format and meaning of every key: docs/model.md.
#include "rcbf/walking/robot/biped.hpp"

#include <string>

namespace rcbf::walking {

// The default model file: models/rabbit.yaml of the data folder (rcbf::dataRoot(); the 32 kg RABBIT of Westervelt
// et al. 2007).
std::string defaultModelPath();

// Reads and validates a model file: YAML, or URDF when the path ends in .urdf (walking::readUrdf; its joint map and
// limits are dropped here). Throws rcbf::InputError with a one-line message naming the file, the
// key path and the expectation, e.g. "models/x.yaml: links.femur.mass: expected a number > 0, got -6.8", for a
// missing file, a YAML syntax error, a missing or unknown key, a non-number, mass <= 0, length <= 0,
// inertia < 0, COM outside [0, length], gravity <= 0, gear ratio <= 0, rotor inertia < 0.
Description loadModel(const std::string& path);

// The same from YAML text; `source` names it in messages.
Description parseModel(const std::string& yaml_text, const std::string& source);

// The model file (YAML) of a description, laid out as models/rabbit.yaml; parseModel gives it back exactly
// (shortest round-trip digits).
std::string writeModel(const Description& d);

}  // namespace rcbf::walking
