// A small multilayer perceptron for the learned selection distance (paper: 64-64-32 ReLU,
// sigmoid output): inputs standardised, forward pass, binary cross-entropy and its exact
// gradients, and a documented text weight file (docs/servo.md). Training is in mlp_training.hpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace servotree::servo {

class Mlp {
 public:
  // Layer sizes from inputs to the single output, e.g. {3, 64, 64, 32, 1}; ReLU after every
  // hidden layer, sigmoid at the output. Weights drawn He-normal from `seed`, biases 0, inputs
  // unscaled (mean 0, std 1) until setInputScaling.
  Mlp(std::vector<int> layer_sizes, std::uint64_t seed);

  int inputCount() const { return sizes_.front(); }
  const std::vector<int>& layerSizes() const { return sizes_; }
  const std::vector<std::string>& inputNames() const { return input_names_; }
  void setInputNames(std::vector<std::string> names);

  // Inputs are standardised as (x - mean) / std before the first layer.
  void setInputScaling(Eigen::VectorXd mean, Eigen::VectorXd std);
  const Eigen::VectorXd& inputMean() const { return mean_; }
  const Eigen::VectorXd& inputStd() const { return std_; }

  // P(success) for each column of X (inputCount() rows, raw features).
  Eigen::VectorXd predict(const Eigen::MatrixXd& X) const;
  double predict(const Eigen::VectorXd& x) const;

  // Mean binary cross-entropy of the predictions for X against labels y (0 or 1), computed from
  // the logits for stability; when gradients are wanted, dW[l], db[l] receive dLoss/dW, dLoss/db.
  double loss(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, std::vector<Eigen::MatrixXd>* dW = nullptr,
              std::vector<Eigen::VectorXd>* db = nullptr) const;

  // Parameters, layer l maps layer l's activations to layer l + 1's.
  std::vector<Eigen::MatrixXd>& weights() { return W_; }
  std::vector<Eigen::VectorXd>& biases() { return b_; }
  const std::vector<Eigen::MatrixXd>& weights() const { return W_; }
  const std::vector<Eigen::VectorXd>& biases() const { return b_; }

  // Text weight file (format "servotree-mlp 1", see docs/servo.md); values written with 17
  // significant digits, so load(save(m)) predicts exactly as m. Throws std::runtime_error on I/O
  // failure; load throws it naming the file, line and problem on a malformed file.
  void save(const std::filesystem::path& file) const;
  static Mlp load(const std::filesystem::path& file);

 private:
  Mlp() = default;
  Eigen::MatrixXd standardise(const Eigen::MatrixXd& X) const;
  std::vector<int> sizes_;
  std::vector<Eigen::MatrixXd> W_;
  std::vector<Eigen::VectorXd> b_;
  Eigen::VectorXd mean_, std_;
  std::vector<std::string> input_names_;
};

}  // namespace servotree::servo
