// Fuzz target: the model file (walking::parseModel, what `rcbf model --model FILE` and every --model flag read).
// Oracle: the text is refused with rcbf::InputError, or it reads and RABBIT's model builds from it, without and
// with a torso load (what every command does next); no other exception, no sanitizer report.
#include "fuzz_common.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rcbf::walking;
  const std::string yaml = rcbf::fuzz::text(data, size);
  Description d;
  if (!rcbf::fuzz::accepts([&] { d = parseModel(yaml, "fuzz.yaml"); })) return 0;
  const Rabbit plain(d);
  Options loaded;
  loaded.load_mass = 15.0;
  const Rabbit heavy(d, loaded);
  if (!(heavy.totalMass() >= plain.totalMass())) rcbf::fuzz::fail("a 15 kg load took mass away");
  return 0;
}
