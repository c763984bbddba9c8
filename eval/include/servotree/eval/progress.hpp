// The evaluation's progress line (docs/eval.md, "Progress"): the episodes done out of the
// shard's, the success so far per variant (first block, all blocks), episodes per minute and
// the time left. util::ProgressLine shows it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "servotree/eval/config.hpp"

namespace servotree::eval {

class Progress {
 public:
  /// Counts the `total` episodes of `config`'s shard (which must outlive this object).
  Progress(const EvalConfig& config, std::size_t total);

  /// An episode found finished (a resumed run): counted, but not in the rate.
  void kept(int variant, const nlohmann::json& result);
  /// An episode run now, `result` its `servotree run --result`.
  void ran(int variant, const nlohmann::json& result);

  /// "eval: 3/20 episodes | default first 2/3 all 1/3, 2.0 episodes/min, about 8 min 30 s
  /// left", the rate from the episodes run in `elapsed_s`.
  std::string text(double elapsed_s) const;

 private:
  void add(int variant, const nlohmann::json& result);

  const EvalConfig& config_;
  std::size_t total_, done_ = 0, kept_ = 0;
  std::vector<long> first_, all_, count_;
};

}  // namespace servotree::eval
