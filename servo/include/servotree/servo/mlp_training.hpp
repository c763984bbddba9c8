// Training the learned selection distance: a CSV of (distances..., success) rows, and Adam on
// the binary cross-entropy with the paper's recipe as defaults (lr 1e-5, betas 0.9/0.999,
// batch 128, 2500 iterations, hidden layers 64-64-32).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "servotree/servo/mlp.hpp"

namespace servotree::servo {

struct TrainingSet {
  std::vector<std::string> feature_names;
  Eigen::MatrixXd features;  // one column per sample
  Eigen::VectorXd success;   // 0 or 1 per sample
};

// CSV with a header line: feature names, then a last column named "success"; one sample per
// line, numbers only, success 0 or 1; '#' lines are comments. Throws std::runtime_error naming
// the file, line and column on anything else.
TrainingSet loadTrainingCsv(const std::filesystem::path& file);

// The training sets of `files` joined in order; each must have the columns `feature_names`
// (then "success"). Throws std::runtime_error naming the file whose columns differ, and what
// loadTrainingCsv() throws.
TrainingSet joinTrainingSets(const std::vector<std::filesystem::path>& files,
                             const std::vector<std::string>& feature_names);

// The first `first` samples of `data` and the rest.
std::pair<TrainingSet, TrainingSet> splitTrainingSet(const TrainingSet& data, Eigen::Index first);

// The fraction of `data` that `mlp` classifies right at P = 0.5; 0 for an empty set.
double classificationAccuracy(const Mlp& mlp, const TrainingSet& data);

struct TrainParams {
  std::vector<int> hidden = {64, 64, 32};
  int iterations = 2500;
  int batch_size = 128;
  double learning_rate = 1e-5;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
  std::uint64_t seed = 0;  // weights and batch order
};

struct TrainReport {
  double initial_loss = 0.0;  // mean BCE over the whole set before and after training
  double final_loss = 0.0;
  double accuracy = 0.0;      // fraction classified right at P = 0.5
};

// Trains a network on `data` (inputs standardised with the data's mean and std). Throws
// std::invalid_argument for an empty set, labels other than 0/1 or bad parameters.
Mlp trainMlp(const TrainingSet& data, const TrainParams& params = {}, TrainReport* report = nullptr);

}  // namespace servotree::servo
