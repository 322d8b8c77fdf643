// Fuzz target: the URDF reader (walking::parseUrdf, what `rcbf model --model FILE.urdf` and every --model flag
// with a .urdf file read; docs/model.md "URDF"). Oracle: the text is refused with rcbf::InputError, or it reads and
// its description survives the writer: parseUrdf(writeUrdf(d)) gives d back (every number to 1e-12 relative: the
// writer prints 17 digits, the reader recomputes lengths and offsets from the frames), with the writer's joints
// (zero offsets, sign +1), and writing that again gives the same text; no other exception, no sanitizer report.
#include "fuzz_common.hpp"
#include "rcbf/walking/robot/urdf_file.hpp"

#include <cmath>

namespace {

void same(double a, double b, const char* what) {
  if (!(std::abs(a - b) <= 1e-12 * std::max(1.0, std::max(std::abs(a), std::abs(b)))))
    rcbf::fuzz::fail(std::string("URDF round trip changed ") + what);
}

void sameLink(const rcbf::walking::LinkParams& a, const rcbf::walking::LinkParams& b, const std::string& link) {
  same(a.mass, b.mass, (link + " mass").c_str());
  same(a.length, b.length, (link + " length").c_str());
  same(a.inertia, b.inertia, (link + " inertia").c_str());
  same(a.com, b.com, (link + " com").c_str());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rcbf::walking;
  const std::string xml = rcbf::fuzz::text(data, size);
  UrdfBiped u;
  if (!rcbf::fuzz::accepts([&] { u = parseUrdf(xml, "fuzz.urdf"); })) return 0;
  const std::string written = writeUrdf(u.description);
  UrdfBiped back;
  if (!rcbf::fuzz::accepts([&] { back = parseUrdf(written, "written.urdf"); }))
    rcbf::fuzz::fail("the URDF written from an accepted file is refused");
  const Description& a = u.description;
  const Description& b = back.description;
  sameLink(a.torso, b.torso, "torso");
  sameLink(a.femur, b.femur, "femur");
  sameLink(a.tibia, b.tibia, "tibia");
  same(a.gravity, b.gravity, "gravity");
  same(a.actuators.gear_ratio, b.actuators.gear_ratio, "gear ratio");
  same(a.actuators.rotor_inertia, b.actuators.rotor_inertia, "rotor inertia");
  for (const UrdfJoint& j : back.joints)
    if (j.sign != 1.0 || j.offset != 0.0) rcbf::fuzz::fail("the written joint " + j.name + " has a sign or offset");
  if (back.torso_offset != 0.0) rcbf::fuzz::fail("the written torso has an offset");
  if (writeUrdf(b) != written) rcbf::fuzz::fail("writing the re-read URDF gives other text");
  return 0;
}
