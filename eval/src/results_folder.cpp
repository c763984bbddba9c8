#include "servotree/eval/results_folder.hpp"

#include <fstream>
#include <stdexcept>
#include <vector>

#include "servotree/util/atomic_write.hpp"
#include "text.hpp"

namespace servotree::eval {

namespace fs = std::filesystem;

std::optional<EvalConfig> readConfig(const fs::path& dir, std::string& error) {
  std::ifstream in(dir / "config.json");
  if (!in) {
    error = (dir / "config.json").string() + ": missing; not an evaluation folder";
    return std::nullopt;
  }
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  try {
    if (j.is_discarded()) throw std::invalid_argument("not JSON");
    return EvalConfig::fromJson(j);
  } catch (const std::exception& e) {
    error = (dir / "config.json").string() + ": " + e.what();
    return std::nullopt;
  }
}

bool claimFolder(const fs::path& dir, const EvalConfig& config, std::string& error) {
  if (fs::exists(dir / "config.json")) {
    const std::optional<EvalConfig> stored = readConfig(dir, error);
    if (!stored) return false;
    const std::vector<std::string> diff = differences(*stored, config, true);
    if (!diff.empty()) {
      error = dir.string() + " holds the results of another evaluation (it differs in: " + joined(diff) +
              "); give another --out, or remove the folder to start over";
      return false;
    }
    return true;
  }
  if (fs::exists(dir) && !fs::is_directory(dir)) {
    error = "--out " + dir.string() + ": not a folder";
    return false;
  }
  if (fs::exists(dir) && !fs::is_empty(dir)) {
    error = "--out " + dir.string() + ": the folder is not empty and holds no evaluation (no config.json); "
            "give an empty or new folder";
    return false;
  }
  fs::create_directories(dir);
  util::writeFileAtomically(dir / "config.json", config.toJson().dump(2) + "\n");
  return true;
}

}  // namespace servotree::eval
