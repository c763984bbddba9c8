#include "step_files.hpp"

#include <iomanip>
#include <sstream>
#include <string>

#include "servotree/util/atomic_write.hpp"
#include "text.hpp"

namespace servotree::eval {
namespace {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string scoresText(const nlohmann::json& candidates) {
  std::string text;
  for (const nlohmann::json& c : candidates)
    text += (text.empty() ? "" : ";") + c.value("name", "") + "=" +
            (c["score"].is_number() ? fixed(c["score"].get<double>(), 3) : std::string("inf"));
  return text;
}

}  // namespace

void writeStepsCsv(const std::filesystem::path& file, const std::vector<nlohmann::json>& rows) {
  static const std::vector<std::string> columns = {
      "seed", "variant", "step", "in_hand", "selected_demo", "selected_block", "distance", "scores", "servo_steps",
      "ticks", "failed_node", "reason", "verdict", "cause", "episode_inserted", "blocks", "tree_status", "faults_fired", "select_wall_s", "wall_s"};
  std::ostringstream out;
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c];
  out << "\n";
  for (const nlohmann::json& r : rows) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::string& name = columns[c];
      std::string text;
      if (name == "scores") text = scoresText(r["candidates"]);
      else if (name == "wall_s" || name == "select_wall_s") text = fixed(r.value(name, 0.0), 3);
      else if (r[name].is_string()) text = r[name].get<std::string>();
      else text = r[name].dump();
      out << (c ? "," : "") << csvField(text);
    }
    out << "\n";
  }
  util::writeFileAtomically(file, out.str());
}

void writeStepsJsonLines(const std::filesystem::path& file, const std::vector<nlohmann::json>& rows) {
  std::ostringstream out;
  for (const nlohmann::json& r : rows) out << r.dump() << "\n";
  util::writeFileAtomically(file, out.str());
}

// The other candidates were not followed, so whether following them would have succeeded is
// unknown; they are left out.
void writeTrainingSet(const std::filesystem::path& file, const std::vector<nlohmann::json>& rows) {
  std::ostringstream out;
  out << "# servotree eval --features: one line per step, the selected demo's distances; success = step inserted\n"
      << "point_quality_m,colour_quality,reprojection,success\n";
  out << std::setprecision(10);
  for (const nlohmann::json& r : rows) {
    if (!r.contains("features")) continue;
    for (const nlohmann::json& f : r["features"]) {
      if (f.value("name", "") != r.value("selected_demo", "") || !f["reprojection"].is_number()) continue;
      out << f["point_quality_m"].get<double>() << "," << f["colour_quality"].get<double>() << ","
          << f["reprojection"].get<double>() << "," << (r["verdict"] == "inserted" ? 1 : 0) << "\n";
    }
  }
  util::writeFileAtomically(file, out.str());
}

}  // namespace servotree::eval
