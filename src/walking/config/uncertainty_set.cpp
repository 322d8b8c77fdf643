// Draws from the declared uncertainty set of the experiment config.
#include "rcbf/walking/config/uncertainty_set.hpp"

#include "rcbf/walking/plant/terrain.hpp"

#include <cstdio>
#include <cstring>
#include <random>

namespace rcbf::walking {

TruthDraw drawTruth(std::uint64_t run_seed, const ExperimentConfig& config) {
  TruthDraw d;
  std::mt19937_64 load_rng(deriveSeed(run_seed, 1));
  d.load = config.load_min + (config.load_max - config.load_min) * uniform01(load_rng);
  d.load_position = config.load_position;
  if (config.load_position_max) {
    std::mt19937_64 rng(deriveSeed(run_seed, 2));
    const double lo = config.load_position.value_or(0.0);
    d.load_position = lo + (*config.load_position_max - lo) * uniform01(rng);
  }
  if (config.link_errors.any()) {
    std::mt19937_64 rng(deriveSeed(run_seed, 3));
    const LinkErrorSet& E = config.link_errors;
    for (auto& e : d.link_errors.links) {
      e.mass = -E.mass + 2.0 * E.mass * uniform01(rng);
      e.inertia = -E.inertia + 2.0 * E.inertia * uniform01(rng);
      e.com = -E.com + 2.0 * E.com * uniform01(rng);
    }
  }
  if (config.contact.any()) {
    std::mt19937_64 rng(deriveSeed(run_seed, 21));
    ContactParameters c = contactOf(config.plant.mujoco);
    const ContactSet& k = config.contact;
    for (auto [range, out] : {std::pair{&k.timeconst, &c.timeconst}, {&k.dampratio, &c.dampratio},
                              {&k.friction, &c.friction}, {&k.foot_radius, &c.foot_radius}}) {
      const double u = uniform01(rng);
      if (*range) *out = (*range)->min + ((*range)->max - (*range)->min) * u;
    }
    d.contact = c;
  }
  return d;
}

walking::Options truthOptions(const TruthDraw& draw, const ExperimentConfig& config) {
  walking::Options o;
  o.load_mass = draw.load;
  o.load_position = draw.load_position;
  o.rotor_inertia = config.rotor_inertia;
  o.link_errors = draw.link_errors;
  return o;
}

std::uint64_t linkErrorsHash(const walking::LinkErrors& errors) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto feed = [&](double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    for (int i = 0; i < 8; ++i) {
      h ^= (bits >> (8 * i)) & 0xffu;
      h *= 0x100000001b3ull;
    }
  };
  for (const auto& e : errors.links) {
    feed(e.mass);
    feed(e.inertia);
    feed(e.com);
  }
  return h;
}

std::string hexHash(std::uint64_t hash) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(hash));
  return b;
}

}  // namespace rcbf::walking
