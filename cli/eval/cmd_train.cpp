// `servotree train`: the learned selection distance trained the paper's way, from the
// training sets `servotree eval --features` writes (docs/eval.md, "Training the learned
// distance"): the first N samples train the network (servo/mlp_training.hpp's recipe), the rest
// test it, and the weight file is written for SelectDemo distance="learned".
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

#include "args.hpp"
#include "command.hpp"
#include "servotree/servo/mlp_training.hpp"
#include "servotree/servo/ranking.hpp"

namespace servotree::cli {
namespace {

namespace fs = std::filesystem;

int runTrain(const std::vector<std::string>& args) {
  std::vector<std::string> data_files;
  std::string out, train_text = "1000", seed_text = "0", iterations_text = "2500";
  ArgParser parser("servotree train --data TRAINING.csv... --out FILE.mlp [options]",
                   "Trains the learned selection distance (an MLP over point quality, colour quality and\n"
                   "reprojection; Adam on the cross-entropy, the paper's recipe) on the first N samples of the\n"
                   "training sets and tests it on the rest. Exit status: 0 written, 2 invalid input.");
  parser.repeated("--data", &data_files, "TRAINING.csv", "a training set of servotree eval --features (repeatable, joined in order)");
  parser.option("--out", &out, "FILE.mlp", "the weight file to write");
  parser.option("--train-samples", &train_text, "N", "samples used for training, the rest test (default 1000)");
  parser.option("--seed", &seed_text, "S", "initial weights and batch order (default 0)");
  parser.option("--iterations", &iterations_text, "N", "Adam iterations (default 2500)");
  if (auto exit_code = parser.parseOrExit(args, "servotree train")) return *exit_code;
  long train_n = 0, seed = 0, iterations = 0;
  if (data_files.empty() || out.empty()) {
    std::cerr << "servotree train: --data and --out are needed\n";
    return kInvalidInput;
  }
  if (!parseLong(train_text, train_n) || train_n < 1 || !parseLong(seed_text, seed) || seed < 0 ||
      !parseLong(iterations_text, iterations) || iterations < 1) {
    std::cerr << "servotree train: --train-samples and --iterations must be whole numbers >= 1, --seed >= 0\n";
    return kInvalidInput;
  }
  servo::TrainingSet all;
  try {
    all = servo::joinTrainingSets({data_files.begin(), data_files.end()},
                                  {std::begin(servo::kLearnedInputNames), std::end(servo::kLearnedInputNames)});
  } catch (const std::exception& e) {
    std::cerr << "servotree train: " << e.what() << "\n";
    return kInvalidInput;
  }
  const Eigen::Index n = all.features.cols();
  if (n < 2) {
    std::cerr << "servotree train: " << n << " sample(s); need at least 2\n";
    return kInvalidInput;
  }
  const auto [training, test] = servo::splitTrainingSet(all, std::min<Eigen::Index>(train_n, n - 1));
  const Eigen::Index train = training.features.cols();
  servo::TrainParams params;
  params.seed = std::uint64_t(seed);
  params.iterations = int(iterations);
  servo::TrainReport report;
  std::optional<servo::Mlp> mlp;
  try {
    mlp = servo::trainMlp(training, params, &report);
    mlp->save(out);
  } catch (const std::exception& e) {
    std::cerr << "servotree train: " << e.what() << "\n";
    return kInvalidInput;
  }
  std::cout << std::fixed << std::setprecision(3) << "samples: " << n << " (" << train << " training, " << n - train
            << " test; " << training.success.sum() << " training successes)\n"
            << "training loss " << report.initial_loss << " -> " << report.final_loss << ", training accuracy "
            << report.accuracy << ", test accuracy " << servo::classificationAccuracy(*mlp, test) << "\n"
            << "written: " << out << "\n";
  return kSuccess;
}

const bool registered = registerCommand({"train", "train the learned selection distance from eval --features data", &runTrain});

}  // namespace
}  // namespace servotree::cli
