#include "servotree/servo/mlp.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace servotree::servo {

namespace {

Eigen::ArrayXXd sigmoid(const Eigen::ArrayXXd& z) { return 1.0 / (1.0 + (-z).exp()); }

}  // namespace

Mlp::Mlp(std::vector<int> layer_sizes, std::uint64_t seed) : sizes_(std::move(layer_sizes)) {
  if (sizes_.size() < 2) throw std::invalid_argument("Mlp: need at least an input and an output layer");
  if (sizes_.back() != 1) throw std::invalid_argument("Mlp: the output layer must have 1 unit");
  for (int s : sizes_)
    if (s < 1) throw std::invalid_argument("Mlp: layer sizes must be positive");
  std::mt19937_64 rng(seed);
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    std::normal_distribution<double> he(0.0, std::sqrt(2.0 / sizes_[l]));
    Eigen::MatrixXd W(sizes_[l + 1], sizes_[l]);
    for (Eigen::Index i = 0; i < W.size(); ++i) W.data()[i] = he(rng);
    W_.push_back(W);
    b_.push_back(Eigen::VectorXd::Zero(sizes_[l + 1]));
  }
  mean_ = Eigen::VectorXd::Zero(sizes_[0]);
  std_ = Eigen::VectorXd::Ones(sizes_[0]);
  for (int i = 0; i < sizes_[0]; ++i) input_names_.push_back("x" + std::to_string(i));
}

void Mlp::setInputNames(std::vector<std::string> names) {
  if (static_cast<int>(names.size()) != inputCount())
    throw std::invalid_argument("Mlp::setInputNames: " + std::to_string(names.size()) + " names for " +
                                std::to_string(inputCount()) + " inputs");
  for (const std::string& n : names)
    if (n.empty() || n.find_first_of(" \t\n") != std::string::npos)
      throw std::invalid_argument("Mlp::setInputNames: names must be non-empty words, got '" + n + "'");
  input_names_ = std::move(names);
}

void Mlp::setInputScaling(Eigen::VectorXd mean, Eigen::VectorXd std) {
  if (mean.size() != inputCount() || std.size() != inputCount())
    throw std::invalid_argument("Mlp::setInputScaling: sizes do not match the input count");
  if ((std.array() <= 0.0).any() || !std.allFinite() || !mean.allFinite())
    throw std::invalid_argument("Mlp::setInputScaling: std must be positive and finite");
  mean_ = std::move(mean);
  std_ = std::move(std);
}

Eigen::MatrixXd Mlp::standardise(const Eigen::MatrixXd& X) const {
  if (X.rows() != inputCount())
    throw std::invalid_argument("Mlp: input has " + std::to_string(X.rows()) + " features, expected " +
                                std::to_string(inputCount()));
  return ((X.colwise() - mean_).array().colwise() / std_.array()).matrix();
}

Eigen::VectorXd Mlp::predict(const Eigen::MatrixXd& X) const {
  Eigen::MatrixXd a = standardise(X);
  for (std::size_t l = 0; l < W_.size(); ++l) {
    Eigen::MatrixXd z = (W_[l] * a).colwise() + b_[l];
    a = l + 1 < W_.size() ? Eigen::MatrixXd(z.cwiseMax(0.0)) : Eigen::MatrixXd(sigmoid(z.array()).matrix());
  }
  return a.row(0).transpose();
}

double Mlp::predict(const Eigen::VectorXd& x) const { return predict(Eigen::MatrixXd(x))[0]; }

double Mlp::loss(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, std::vector<Eigen::MatrixXd>* dW,
                 std::vector<Eigen::VectorXd>* db) const {
  if (y.size() != X.cols())
    throw std::invalid_argument("Mlp::loss: " + std::to_string(y.size()) + " labels for " + std::to_string(X.cols()) + " samples");
  const double n = static_cast<double>(X.cols());
  std::vector<Eigen::MatrixXd> activations{standardise(X)};
  std::vector<Eigen::MatrixXd> pre;
  for (std::size_t l = 0; l < W_.size(); ++l) {
    pre.push_back((W_[l] * activations.back()).colwise() + b_[l]);
    if (l + 1 < W_.size()) activations.push_back(pre.back().cwiseMax(0.0));
  }
  const Eigen::ArrayXd z = pre.back().row(0).transpose().array();
  // BCE from logits: max(z, 0) - z y + log(1 + exp(-|z|)).
  const double loss = (z.max(0.0) - z * y.array() + (1.0 + (-z.abs()).exp()).log()).sum() / n;
  if (!dW && !db) return loss;

  std::vector<Eigen::MatrixXd> gW(W_.size());
  std::vector<Eigen::VectorXd> gb(W_.size());
  Eigen::MatrixXd delta = ((sigmoid(z) - y.array()) / n).matrix().transpose();  // dLoss/dz, 1 x n
  for (std::size_t l = W_.size(); l-- > 0;) {
    gW[l] = delta * activations[l].transpose();
    gb[l] = delta.rowwise().sum();
    if (l > 0) delta = ((W_[l].transpose() * delta).array() * (pre[l - 1].array() > 0.0).cast<double>()).matrix();
  }
  if (dW) *dW = std::move(gW);
  if (db) *db = std::move(gb);
  return loss;
}

void Mlp::save(const std::filesystem::path& file) const {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("Mlp::save: cannot write '" + file.string() + "'");
  out.precision(17);
  out << "servotree-mlp 1\n";
  out << "layers";
  for (int s : sizes_) out << ' ' << s;
  out << "\ninputs";
  for (const std::string& n : input_names_) out << ' ' << n;
  out << "\nmean";
  for (Eigen::Index i = 0; i < mean_.size(); ++i) out << ' ' << mean_[i];
  out << "\nstd";
  for (Eigen::Index i = 0; i < std_.size(); ++i) out << ' ' << std_[i];
  out << '\n';
  for (std::size_t l = 0; l < W_.size(); ++l) {
    out << "# layer " << l << ": weights " << W_[l].rows() << "x" << W_[l].cols() << " (one row per line), then biases\n";
    for (Eigen::Index r = 0; r < W_[l].rows(); ++r) {
      for (Eigen::Index c = 0; c < W_[l].cols(); ++c) out << (c ? " " : "") << W_[l](r, c);
      out << '\n';
    }
    for (Eigen::Index r = 0; r < b_[l].size(); ++r) out << (r ? " " : "") << b_[l][r];
    out << '\n';
  }
  if (!out) throw std::runtime_error("Mlp::save: error writing '" + file.string() + "'");
}

namespace {

// Reads a weight file line by line, skipping comments, with errors naming file and line.
class LineReader {
 public:
  explicit LineReader(const std::filesystem::path& file) : file_(file), in_(file) {
    if (!in_) throw std::runtime_error("mlp weights '" + file.string() + "': cannot open");
  }
  std::vector<std::string> words() {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_;
      if (line.empty() || line[0] == '#') continue;
      std::istringstream s(line);
      std::vector<std::string> out;
      for (std::string w; s >> w;) out.push_back(w);
      if (!out.empty()) return out;
    }
    fail("unexpected end of file");
  }
  // A line of `expected` numbers.
  std::vector<double> numbers(std::size_t expected, const std::string& what) { return parse(words(), 0, expected, what); }
  // A line "KEY n1 n2 ...".
  std::vector<double> keyed(const std::string& key, std::size_t expected) {
    const std::vector<std::string> w = words();
    if (w[0] != key) fail("expected '" + key + "' and " + std::to_string(expected) + " numbers");
    return parse(w, 1, expected, key);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("mlp weights '" + file_.string() + "' line " + std::to_string(line_) + ": " + what);
  }

 private:
  std::vector<double> parse(const std::vector<std::string>& w, std::size_t skip, std::size_t expected, const std::string& what) const {
    if (w.size() != expected + skip)
      fail(what + ": expected " + std::to_string(expected) + " numbers, got " + std::to_string(w.size() - skip));
    std::vector<double> out;
    for (std::size_t i = skip; i < w.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(w[i].c_str(), &end);
      if (end == w[i].c_str() || *end != '\0' || !std::isfinite(v)) fail(what + ": '" + w[i] + "' is not a finite number");
      out.push_back(v);
    }
    return out;
  }
  std::filesystem::path file_;
  std::ifstream in_;
  int line_ = 0;
};

}  // namespace

Mlp Mlp::load(const std::filesystem::path& file) {
  LineReader r(file);
  std::vector<std::string> w = r.words();
  if (w.size() != 2 || w[0] != "servotree-mlp") r.fail("not a servotree-mlp weight file");
  if (w[1] != "1") r.fail("format version " + w[1] + " is not supported (this build reads 1)");
  w = r.words();
  if (w.empty() || w[0] != "layers" || w.size() < 3) r.fail("expected 'layers N0 N1 ... 1'");
  Mlp m;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const int s = std::atoi(w[i].c_str());
    if (s < 1 || std::to_string(s) != w[i]) r.fail("layer size '" + w[i] + "' is not a positive integer");
    m.sizes_.push_back(s);
  }
  if (m.sizes_.back() != 1) r.fail("the output layer must have 1 unit");
  const std::size_t inputs = static_cast<std::size_t>(m.sizes_[0]);
  w = r.words();
  if (w.empty() || w[0] != "inputs" || w.size() != inputs + 1)
    r.fail("expected 'inputs' and " + std::to_string(inputs) + " names");
  m.input_names_.assign(w.begin() + 1, w.end());
  const std::vector<double> mean = r.keyed("mean", inputs);
  const std::vector<double> std = r.keyed("std", inputs);
  for (double v : std)
    if (!(v > 0.0)) r.fail("std: values must be positive");
  m.mean_ = Eigen::Map<const Eigen::VectorXd>(mean.data(), static_cast<Eigen::Index>(inputs));
  m.std_ = Eigen::Map<const Eigen::VectorXd>(std.data(), static_cast<Eigen::Index>(inputs));
  for (std::size_t l = 0; l + 1 < m.sizes_.size(); ++l) {
    const int rows = m.sizes_[l + 1], cols = m.sizes_[l];
    Eigen::MatrixXd W(rows, cols);
    for (int i = 0; i < rows; ++i) {
      const std::vector<double> row = r.numbers(static_cast<std::size_t>(cols), "layer " + std::to_string(l) + " weights row " + std::to_string(i));
      for (int j = 0; j < cols; ++j) W(i, j) = row[static_cast<std::size_t>(j)];
    }
    const std::vector<double> bias = r.numbers(static_cast<std::size_t>(rows), "layer " + std::to_string(l) + " biases");
    m.W_.push_back(W);
    m.b_.push_back(Eigen::Map<const Eigen::VectorXd>(bias.data(), rows));
  }
  return m;
}

}  // namespace servotree::servo
