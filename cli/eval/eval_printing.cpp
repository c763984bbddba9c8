#include "eval_printing.hpp"

#include <fstream>
#include <iostream>

#include "command.hpp"
#include "servotree/eval/episode_record.hpp"
#include "servotree/eval/report.hpp"

namespace servotree::cli {
namespace fs = std::filesystem;

int printReport(const fs::path& dir, const eval::EvalConfig& config) {
  std::size_t missing = 0;
  const std::vector<nlohmann::json> episodes = eval::finishedEpisodes(dir, config, missing);
  const std::string note = eval::writeReport(dir, config, episodes);
  if (!note.empty()) std::cerr << "servotree eval: " << note << "\n";
  std::ifstream summary(dir / "summary.md");
  std::cout << summary.rdbuf();
  std::cout << "\nwritten: " << (dir / "steps.csv").string() << ", steps.jsonl, summary.md, summary.json"
            << (note.empty() ? ", success.png, failures.png, servo_steps.png" : "")
            << (config.features ? ", training.csv" : "") << "\n";
  if (missing) std::cout << missing << " episode(s) not finished: run the same command again to go on\n";
  return missing ? kFailure : kSuccess;
}

int invalidEvalInput(const std::string& message) {
  std::cerr << "servotree eval: " << message << "\n";
  return kInvalidInput;
}

}  // namespace servotree::cli
