// Fuzz target: a campaign folder as `rcbf campaign --resume` finds it after a kill: campaign.json and runs.csv.
// The input is campaign.json's text, a line "%%", then runs.csv's text (no "%%": all of it is runs.csv, no
// campaign.json). The campaign: 3 runs, seed 1, nominal and robust, the default config; the walks are a stand-in
// (a fixed function of the draw, like tests/common/fake_worker.hpp), so an input costs file writes, not walks.
// Oracle: refused with rcbf::InputError, or the resumed campaign is complete and its runs.csv holds exactly the
// campaign's (run, controller) pairs, each once, each with its draw's seed, and reads back as the result's records.
#include "fuzz_common.hpp"
#include "rcbf/walking/batch/campaign.hpp"

#include <filesystem>
#include <memory>
#include <set>
#include <utility>

namespace {

using namespace rcbf::walking;

class StandIn : public RunWorker {
 public:
  RunRecord run(const RunDraw& d, ControllerKind controller) override {
    RunRecord r;
    r.run = d.index;
    r.seed = d.seed;
    r.load = d.load;
    r.controller = controller;
    r.success = controller == ControllerKind::Robust ? d.load < 14.0 : d.load < 6.0;
    r.reason = r.success ? "none" : "friction";
    r.sim_time = 1.0 / 3.0;
    return r;
  }
};

const ExperimentConfig& config() {
  static const ExperimentConfig c = loadExperimentConfig(rcbf::dataPath("config/experiment.yaml"));
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const std::string input = rcbf::fuzz::text(data, size);
  const fs::path dir = rcbf::fuzz::scratch() / "campaign";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::size_t cut = input.find("%%\n");
  if (cut == std::string::npos) {
    rcbf::fuzz::writeFile("campaign/runs.csv", input);
  } else {
    rcbf::fuzz::writeFile("campaign/campaign.json", input.substr(0, cut));
    rcbf::fuzz::writeFile("campaign/runs.csv", input.substr(cut + 3));
  }
  CampaignSettings s;
  s.runs = 3;
  s.seed = 1;
  s.jobs = 1;
  s.out_dir = dir.string();
  s.resume = true;
  CampaignResult result;
  if (!rcbf::fuzz::accepts([&] {
        result = runCampaign(s, config(), [] { return std::make_unique<StandIn>(); });
      }))
    return 0;
  if (!result.complete) rcbf::fuzz::fail("a resumed campaign is not complete");
  std::set<std::pair<int, ControllerKind>> want;
  for (int i = 0; i < s.runs; ++i)
    for (ControllerKind c : s.controllers) want.insert({i, c});
  std::set<std::pair<int, ControllerKind>> got;
  for (const RunRecord& r : result.records) {
    if (!got.insert({r.run, r.controller}).second)
      rcbf::fuzz::fail("run " + std::to_string(r.run) + " " + toString(r.controller) + " is in runs.csv twice");
    if (r.run >= 0 && r.run < s.runs && r.seed != drawRun(s.seed, r.run, config()).seed)
      rcbf::fuzz::fail("run " + std::to_string(r.run) + " " + toString(r.controller) + " has another draw's seed");
  }
  if (got != want) rcbf::fuzz::fail("runs.csv does not hold exactly the campaign's (run, controller) pairs");
  const std::vector<RunRecord> reread = readRuns((dir / "runs.csv").string());
  if (reread.size() != result.records.size()) rcbf::fuzz::fail("runs.csv does not read back as the result");
  int total = 0;
  for (const auto& [name, c] : result.controllers) total += c.runs;
  if (total != static_cast<int>(want.size())) rcbf::fuzz::fail("summary counts differ from the campaign's runs");
  return 0;
}
