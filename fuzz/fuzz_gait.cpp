// Fuzz target: the gait file (walking::parseGait, what --gait FILE and a config's gait library read).
// Oracle: refused with rcbf::InputError, or read; a gait that reads survives its writer: gaitToYaml of the re-read
// gait is the same text (the writer's 17 digits make a re-read gait bit-identical, gait.hpp).
#include "fuzz_common.hpp"
#include "rcbf/walking/gait/gait.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rcbf::walking;
  const std::string yaml = rcbf::fuzz::text(data, size);
  GaitFile g;
  if (!rcbf::fuzz::accepts([&] { g = parseGait(yaml, "fuzz.yaml"); })) return 0;
  const std::string once = gaitToYaml(g);
  GaitFile again;
  if (!rcbf::fuzz::accepts([&] { again = parseGait(once, "fuzz-written.yaml"); }))
    rcbf::fuzz::fail("the writer's text of a gait that read is refused:\n" + once);
  if (gaitToYaml(again) != once) rcbf::fuzz::fail("a written gait does not read back the same:\n" + once);
  return 0;
}
