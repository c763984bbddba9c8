#include "servotree/eval/progress.hpp"

#include <sstream>

#include "servotree/util/progress_line.hpp"

namespace servotree::eval {

Progress::Progress(const EvalConfig& config, std::size_t total)
    : config_(config), total_(total), first_(config.variants.size(), 0), all_(config.variants.size(), 0),
      count_(config.variants.size(), 0) {}

void Progress::add(int variant, const nlohmann::json& result) {
  ++done_;
  ++count_[variant];
  const nlohmann::json& steps = result["steps"];
  first_[variant] += !steps.empty() && steps[0].value("verdict", "") == "inserted";
  all_[variant] += !result.contains("unfinished") && result.value("inserted", -1) == int(result["blocks"].size());
}

void Progress::kept(int variant, const nlohmann::json& result) {
  add(variant, result);
  ++kept_;
}

void Progress::ran(int variant, const nlohmann::json& result) { add(variant, result); }

std::string Progress::text(double elapsed_s) const {
  std::ostringstream line;
  line << "eval: " << done_ << "/" << total_ << " episodes";
  for (std::size_t v = 0; v < config_.variants.size(); ++v)
    line << " | " << config_.variants[v].name << " first " << first_[v] << "/" << count_[v] << " all " << all_[v]
         << "/" << count_[v];
  line << util::rateAndTimeLeft(done_ - kept_, total_ - done_, elapsed_s, "episodes");
  return line.str();
}

}  // namespace servotree::eval
