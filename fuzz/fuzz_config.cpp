// Fuzz target: the experiment config (walking::parseExperimentConfig: --config FILE, the scenarios of
// config/scenarios/ and their `base:` chains, which resolve against the source tree's config/).
// Oracle: refused with rcbf::InputError, or read and valid; a config that reads survives its writer (toYaml of
// the re-read config is the same text) and has a JSON form (what campaign.json records).
#include "fuzz_common.hpp"
#include "rcbf/walking/config/experiment_config.hpp"

#include <nlohmann/json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rcbf::walking;
  const std::string yaml = rcbf::fuzz::text(data, size);
  // Named as a file of config/scenarios/ so that `base: ../experiment.yaml` and `base: paper.yaml` resolve.
  const std::string source = std::string(RCBF_SOURCE_DIR) + "/config/scenarios/fuzz.yaml";
  ExperimentConfig c;
  if (!rcbf::fuzz::accepts([&] { c = parseExperimentConfig(yaml, source); })) return 0;
  c.validate();
  const std::string once = toYaml(c);
  ExperimentConfig again;
  if (!rcbf::fuzz::accepts([&] { again = parseExperimentConfig(once, source); }))
    rcbf::fuzz::fail("the writer's text of a config that read is refused:\n" + once);
  if (toYaml(again) != once) rcbf::fuzz::fail("a written config does not read back the same:\n" + once);
  if (nlohmann::json::parse(toJson(c)).is_discarded()) rcbf::fuzz::fail("toJson gave no JSON");
  return 0;
}
