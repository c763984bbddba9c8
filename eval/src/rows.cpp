#include "servotree/eval/rows.hpp"

namespace servotree::eval {

std::string causeOf(const nlohmann::json& r) {
  const std::string verdict = r["verdict"], in_hand = r["in_hand"], selected = r["selected_block"];
  const std::string type = r.value("failed_type", ""), reason = r["reason"];
  if (verdict == "inserted") return "";
  if (verdict == "out_of_time") return "out_of_time";
  if (!in_hand.empty() && !selected.empty() && in_hand != selected) return "wrong_block";
  if (verdict == "wrong_hole" || verdict == "jammed") return "insertion_missed";
  if (verdict == "dropped") {
    if (reason.find("dropped while carrying") != std::string::npos)
      return r["faults_fired"].get<int>() > 0 ? "forced_drop" : "grasp_slipped";
    return "insertion_missed";  // carried to the box and released, but not in it
  }
  // Never grasped: nothing selected, the fingers closed on nothing, or the servo gave up.
  if (type == "SelectDemo" || selected.empty()) return "no_selection";
  if (type == "Grasp") return "converged_off";
  return "servo_failed";
}

std::vector<nlohmann::json> rowsOf(const std::vector<nlohmann::json>& episodes) {
  std::vector<nlohmann::json> rows;
  for (const nlohmann::json& e : episodes) {
    const nlohmann::json& result = e["result"];
    for (const nlohmann::json& step : result["steps"]) {
      nlohmann::json row = {{"seed", e["seed"]}, {"variant", e["variant"]}};
      for (auto it = step.begin(); it != step.end(); ++it) row[it.key()] = it.value();
      row["episode_inserted"] = result.value("inserted", 0);
      row["blocks"] = result.contains("blocks") ? result["blocks"].size() : 0;
      row["tree_status"] = result.value("tree_status", "");
      row["faults_fired"] = result.value("faults_fired", 0);
      row["cause"] = causeOf(row);
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace servotree::eval
