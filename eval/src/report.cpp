#include "servotree/eval/report.hpp"

#include "plots.hpp"
#include "servotree/eval/rows.hpp"
#include "servotree/eval/summary.hpp"
#include "servotree/util/atomic_write.hpp"
#include "step_files.hpp"
#include "summary_markdown.hpp"

namespace servotree::eval {

std::string writeReport(const std::filesystem::path& dir, const EvalConfig& config,
                        const std::vector<nlohmann::json>& episodes) {
  const std::vector<nlohmann::json> rows = rowsOf(episodes);
  const nlohmann::json summary = summarise(config, rows, episodes);
  writeStepsCsv(dir / "steps.csv", rows);
  writeStepsJsonLines(dir / "steps.jsonl", rows);
  util::writeFileAtomically(dir / "summary.json", summary.dump(2) + "\n");
  util::writeFileAtomically(dir / "summary.md", summaryMarkdown(config, summary));
  if (config.features) writeTrainingSet(dir / "training.csv", rows);
  return writePlots(dir, summary);
}

}  // namespace servotree::eval
