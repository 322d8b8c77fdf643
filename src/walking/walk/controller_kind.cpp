// The controller kinds' one table of names and their map to the control layer's QP form.
#include "rcbf/walking/walk/controller_kind.hpp"

#include "rcbf/core/input_error.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>

namespace rcbf::walking {
namespace {

struct Entry {
  ControllerKind kind;
  const char* name;
  control::Mode mode;
  bool footstep_barriers;
  GaitPolicyKind gaits;
};

// The one table: name, QP form, footstep barrier rows, how each step's gait is chosen.
constexpr Entry kTable[] = {
    {ControllerKind::Nominal, "nominal", control::Mode::Nominal, true, GaitPolicyKind::Library},
    {ControllerKind::Robust, "robust", control::Mode::Robust, true, GaitPolicyKind::Library},
    {ControllerKind::Clf, "clf", control::Mode::Nominal, false, GaitPolicyKind::Library},
    {ControllerKind::RobustClf, "robust-clf", control::Mode::RobustClf, false, GaitPolicyKind::Library},
    {ControllerKind::Adaptive, "adaptive", control::Mode::Robust, true, GaitPolicyKind::LoadEstimate},
};

const Entry& entry(ControllerKind kind) {
  for (const Entry& e : kTable)
    if (e.kind == kind) return e;
  throw std::logic_error("ControllerKind " + std::to_string(static_cast<int>(kind)) + " is not in the table");
}

}  // namespace

const char* toString(ControllerKind kind) { return entry(kind).name; }

std::optional<ControllerKind> parseControllerKind(const std::string& name) {
  for (const Entry& e : kTable)
    if (name == e.name) return e.kind;
  return std::nullopt;
}

ControllerKind controllerKindFromString(const std::string& name) {
  if (const auto k = parseControllerKind(name)) return *k;
  throw rcbf::InputError("controller: expected " + controllerKindNames() + ", got '" + name + "'");
}

std::vector<ControllerKind> parseControllerList(const std::string& text, const std::string& field) {
  std::vector<ControllerKind> kinds;
  std::size_t from = 0;
  while (from <= text.size() && !text.empty()) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    const std::string name = text.substr(from, comma - from);
    const std::optional<ControllerKind> k = parseControllerKind(name);
    if (!k) throw rcbf::InputError(field + ": expected " + controllerKindNames() + ", got '" + name + "'");
    kinds.push_back(*k);
    from = comma + 1;
  }
  return kinds;
}

std::string joinControllerList(const std::vector<ControllerKind>& kinds) {
  std::string s;
  for (ControllerKind k : kinds) s += (s.empty() ? "" : ",") + std::string(toString(k));
  return s;
}

const std::vector<ControllerKind>& controllerKinds() {
  static const std::vector<ControllerKind> kinds = [] {
    std::vector<ControllerKind> k;
    for (const Entry& e : kTable) k.push_back(e.kind);
    return k;
  }();
  return kinds;
}

std::string controllerKindNames() {
  std::string s;
  const auto n = std::size(kTable);
  for (std::size_t i = 0; i < n; ++i) s += std::string(i == 0 ? "" : i + 1 == n ? " or " : ", ") + kTable[i].name;
  return s;
}

control::Mode controlMode(ControllerKind kind) { return entry(kind).mode; }
bool usesFootstepBarriers(ControllerKind kind) { return entry(kind).footstep_barriers; }
bool isRobust(ControllerKind kind) { return controlMode(kind) != control::Mode::Nominal; }
GaitPolicyKind gaitPolicy(ControllerKind kind) { return entry(kind).gaits; }

}  // namespace rcbf::walking
