#include "servotree/servo/mlp_training.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "servotree/util/seed_mix.hpp"

namespace servotree::servo {

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

TrainingSet loadTrainingCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("training file '" + file.string() + "': cannot open");
  const auto fail = [&](int line, const std::string& what) {
    throw std::runtime_error("training file '" + file.string() + "' line " + std::to_string(line) + ": " + what);
  };
  TrainingSet set;
  std::vector<std::vector<double>> rows;
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = splitCsv(line);
    if (!header) {
      if (cells.size() < 2 || cells.back() != "success")
        fail(number, "the header must list the features and end with a 'success' column");
      set.feature_names.assign(cells.begin(), cells.end() - 1);
      header = true;
      continue;
    }
    if (cells.size() != set.feature_names.size() + 1)
      fail(number, std::to_string(cells.size()) + " columns, the header has " + std::to_string(set.feature_names.size() + 1));
    std::vector<double> row;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      const std::string column = c < set.feature_names.size() ? set.feature_names[c] : "success";
      if (cells[c].empty() || *end != '\0' || !std::isfinite(v))
        fail(number, "column '" + column + "': '" + cells[c] + "' is not a finite number");
      if (c == set.feature_names.size() && v != 0.0 && v != 1.0)
        fail(number, "column 'success': " + cells[c] + " is not 0 or 1");
      row.push_back(v);
    }
    rows.push_back(std::move(row));
  }
  if (!header) throw std::runtime_error("training file '" + file.string() + "': no header line");
  if (rows.empty()) throw std::runtime_error("training file '" + file.string() + "': no samples");
  const Eigen::Index features = static_cast<Eigen::Index>(set.feature_names.size());
  set.features.resize(features, static_cast<Eigen::Index>(rows.size()));
  set.success.resize(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (Eigen::Index f = 0; f < features; ++f) set.features(f, static_cast<Eigen::Index>(i)) = rows[i][static_cast<std::size_t>(f)];
    set.success[static_cast<Eigen::Index>(i)] = rows[i].back();
  }
  return set;
}

Mlp trainMlp(const TrainingSet& data, const TrainParams& p, TrainReport* report) {
  const Eigen::Index n = data.features.cols();
  if (n == 0) throw std::invalid_argument("trainMlp: no samples");
  if (data.success.size() != n) throw std::invalid_argument("trainMlp: labels and samples differ in number");
  if (((data.success.array() != 0.0) && (data.success.array() != 1.0)).any())
    throw std::invalid_argument("trainMlp: labels must be 0 or 1");
  if (p.iterations < 0 || p.batch_size < 1 || !(p.learning_rate > 0.0) || !(p.beta1 >= 0.0 && p.beta1 < 1.0) ||
      !(p.beta2 >= 0.0 && p.beta2 < 1.0))
    throw std::invalid_argument("trainMlp: iterations >= 0, batch_size >= 1, learning_rate > 0, betas in [0, 1)");

  std::vector<int> sizes{static_cast<int>(data.features.rows())};
  sizes.insert(sizes.end(), p.hidden.begin(), p.hidden.end());
  sizes.push_back(1);
  Mlp mlp(sizes, p.seed);
  if (!data.feature_names.empty()) mlp.setInputNames(data.feature_names);
  const Eigen::VectorXd mean = data.features.rowwise().mean();
  Eigen::VectorXd std = ((data.features.colwise() - mean).array().square().rowwise().sum() / static_cast<double>(n)).sqrt();
  for (Eigen::Index i = 0; i < std.size(); ++i)
    if (!(std[i] > 1e-12)) std[i] = 1.0;  // a constant feature: leave it unscaled
  mlp.setInputScaling(mean, std);
  if (report) report->initial_loss = mlp.loss(data.features, data.success);

  // Adam state per parameter tensor.
  std::vector<Eigen::MatrixXd> mW, vW;
  std::vector<Eigen::VectorXd> mb, vb;
  for (std::size_t l = 0; l < mlp.weights().size(); ++l) {
    mW.push_back(Eigen::MatrixXd::Zero(mlp.weights()[l].rows(), mlp.weights()[l].cols()));
    vW.push_back(mW.back());
    mb.push_back(Eigen::VectorXd::Zero(mlp.biases()[l].size()));
    vb.push_back(mb.back());
  }
  std::mt19937_64 rng(p.seed ^ util::kGoldenGamma);
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::size_t cursor = order.size();
  const Eigen::Index batch = std::min<Eigen::Index>(p.batch_size, n);
  Eigen::MatrixXd X(data.features.rows(), batch);
  Eigen::VectorXd y(batch);
  std::vector<Eigen::MatrixXd> dW;
  std::vector<Eigen::VectorXd> db;
  for (int it = 1; it <= p.iterations; ++it) {
    // Batches walk through a fresh shuffle of the data each epoch.
    for (Eigen::Index k = 0; k < batch; ++k) {
      if (cursor >= order.size()) {
        std::shuffle(order.begin(), order.end(), rng);
        cursor = 0;
      }
      const Eigen::Index i = order[cursor++];
      X.col(k) = data.features.col(i);
      y[k] = data.success[i];
    }
    mlp.loss(X, y, &dW, &db);
    const double c1 = 1.0 - std::pow(p.beta1, it), c2 = 1.0 - std::pow(p.beta2, it);
    for (std::size_t l = 0; l < dW.size(); ++l) {
      mW[l] = p.beta1 * mW[l] + (1 - p.beta1) * dW[l];
      vW[l] = p.beta2 * vW[l] + (1 - p.beta2) * dW[l].cwiseAbs2();
      mlp.weights()[l].array() -= p.learning_rate * (mW[l].array() / c1) / ((vW[l].array() / c2).sqrt() + p.epsilon);
      mb[l] = p.beta1 * mb[l] + (1 - p.beta1) * db[l];
      vb[l] = p.beta2 * vb[l] + (1 - p.beta2) * db[l].cwiseAbs2();
      mlp.biases()[l].array() -= p.learning_rate * (mb[l].array() / c1) / ((vb[l].array() / c2).sqrt() + p.epsilon);
    }
  }
  if (report) {
    report->final_loss = mlp.loss(data.features, data.success);
    const Eigen::VectorXd prob = mlp.predict(data.features);
    report->accuracy = ((prob.array() >= 0.5).cast<double>() == data.success.array()).cast<double>().mean();
  }
  return mlp;
}

TrainingSet joinTrainingSets(const std::vector<std::filesystem::path>& files,
                             const std::vector<std::string>& feature_names) {
  TrainingSet all;
  all.feature_names = feature_names;
  all.features.resize(static_cast<Eigen::Index>(feature_names.size()), 0);
  for (const std::filesystem::path& file : files) {
    const TrainingSet part = loadTrainingCsv(file);
    if (part.feature_names != feature_names) {
      std::string names;
      for (const std::string& n : feature_names) names += n + ", ";
      throw std::runtime_error(file.string() + ": the columns must be " + names + "success");
    }
    const Eigen::Index n0 = all.features.cols(), n1 = part.features.cols();
    all.features.conservativeResize(Eigen::NoChange, n0 + n1);
    all.success.conservativeResize(n0 + n1);
    all.features.rightCols(n1) = part.features;
    all.success.tail(n1) = part.success;
  }
  return all;
}

std::pair<TrainingSet, TrainingSet> splitTrainingSet(const TrainingSet& data, Eigen::Index first) {
  const Eigen::Index n = data.features.cols();
  first = std::clamp<Eigen::Index>(first, 0, n);
  return {TrainingSet{data.feature_names, data.features.leftCols(first), data.success.head(first)},
          TrainingSet{data.feature_names, data.features.rightCols(n - first), data.success.tail(n - first)}};
}

double classificationAccuracy(const Mlp& mlp, const TrainingSet& data) {
  if (data.features.cols() == 0) return 0.0;
  const Eigen::VectorXd p = mlp.predict(data.features);
  long right = 0;
  for (Eigen::Index i = 0; i < data.success.size(); ++i) right += (p[i] >= 0.5) == (data.success[i] >= 0.5);
  return static_cast<double>(right) / static_cast<double>(data.success.size());
}

}  // namespace servotree::servo
