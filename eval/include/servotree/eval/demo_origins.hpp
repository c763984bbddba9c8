// The evaluation's protocol (docs/eval.md, "Honest figures"): a demonstration must never come
// from a scene the evaluation scores, or the figure measures replaying a scene it has seen.
// Every demo records the seed of the scene it was recorded in; `eval` refuses a pool with one
// from an evaluated seed unless told otherwise, and then the configuration and the summary
// say which demos they were.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace servotree::eval {

/// A demonstration of the pool and the seed of the scene it was recorded in.
struct DemoOrigin {
  std::string name;
  std::uint64_t scene_seed = 0;
};

/// The demos of `pool` recorded in one of `seeds`, as "circle_3 (seed 1003)", in pool order.
std::vector<std::string> demosFromEvaluatedScenes(const std::vector<DemoOrigin>& pool,
                                                  const std::vector<std::uint64_t>& seeds);

/// The refusal's message: how many demos, the first few of them, and the way out.
std::string evaluatedSceneRefusal(const std::vector<std::string>& clashes);

}  // namespace servotree::eval
