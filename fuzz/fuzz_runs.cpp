// Fuzz target: runs.csv as `rcbf campaign --resume` and `campaign merge` read it (walking::readRuns, one
// walking::parseRunLine a line). Oracle: refused with rcbf::InputError, or read; every record read survives the
// writer: formatRunLine of the re-parsed line is the same text (runs.csv's 17 digits invert exactly, campaign.hpp).
#include "fuzz_common.hpp"
#include "rcbf/walking/batch/campaign.hpp"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rcbf::walking;
  const std::string path = rcbf::fuzz::writeFile("runs.csv", rcbf::fuzz::text(data, size));
  std::vector<RunRecord> records;
  if (!rcbf::fuzz::accepts([&] { records = readRuns(path); })) return 0;
  for (const RunRecord& r : records) {
    const std::string once = formatRunLine(r);
    RunRecord again;
    if (!rcbf::fuzz::accepts([&] { again = parseRunLine(once, "fuzz-written"); }))
      rcbf::fuzz::fail("the writer's line of a record that read is refused: " + once);
    if (formatRunLine(again) != once) rcbf::fuzz::fail("a written runs.csv line does not read back the same: " + once);
  }
  return 0;
}
