// Fuzz target: the uncertainty bounds file (walking::loadBoundsFile: a config's `bounds:`, --bounds FILE).
// Oracle: refused with rcbf::InputError, or read; bounds that read survive their writer (boundsToYaml of the
// re-read file is the same text), and boundsFor gives the robust controllers' bounds or refuses with InputError.
#include "fuzz_common.hpp"
#include "rcbf/walking/config/bounds_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rcbf::walking;
  const std::string path = rcbf::fuzz::writeFile("bounds.yaml", rcbf::fuzz::text(data, size));
  BoundsFile b;
  if (!rcbf::fuzz::accepts([&] { b = loadBoundsFile(path); })) return 0;
  const std::string once = boundsToYaml(b);
  const std::string path2 = rcbf::fuzz::writeFile("bounds-written.yaml", once);
  BoundsFile again;
  if (!rcbf::fuzz::accepts([&] { again = loadBoundsFile(path2); }))
    rcbf::fuzz::fail("the writer's text of a bounds file that read is refused:\n" + once);
  if (boundsToYaml(again) != once) rcbf::fuzz::fail("a written bounds file does not read back the same:\n" + once);
  // RABBIT's controllers: 10 states, 4 outputs and inputs, 3 barrier rows (or none: clf, robust-clf), 3 contact rows.
  for (const auto& dims : {rcbf::control::Dimensions{10, 4, 4, 3, 3}, rcbf::control::Dimensions{10, 4, 4, 0, 3}})
    rcbf::fuzz::accepts([&] { (void)boundsFor(b, dims); });
  return 0;
}
