// The learned distance's network: exact gradients (against finite differences), learning a
// separable toy problem, the weight file round trip, and the training CSV.
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "servotree/servo/mlp.hpp"
#include "servotree/servo/mlp_training.hpp"
#include "support/temp_dir.hpp"

namespace servotree::servo {
namespace {

using testing::TempDir;

TEST(ServoMlp, GradientsMatchFiniteDifferences) {
  Mlp mlp({3, 6, 5, 4, 1}, 1);
  mlp.setInputScaling(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(0.5, 2.0, 1.5));
  std::mt19937 rng(2);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd X(3, 16);
  Eigen::VectorXd y(16);
  for (int i = 0; i < 16; ++i) {
    X.col(i) = Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    y[i] = i % 3 == 0 ? 1.0 : 0.0;
  }
  std::vector<Eigen::MatrixXd> dW;
  std::vector<Eigen::VectorXd> db;
  mlp.loss(X, y, &dW, &db);
  const double h = 1e-6;
  double worst = 0.0;
  const auto check = [&](double& parameter, double analytic) {
    const double saved = parameter;
    parameter = saved + h;
    const double up = mlp.loss(X, y);
    parameter = saved - h;
    const double down = mlp.loss(X, y);
    parameter = saved;
    const double numeric = (up - down) / (2 * h);
    worst = std::max(worst, std::abs(numeric - analytic) / std::max(1e-6, std::abs(numeric) + std::abs(analytic)));
  };
  for (std::size_t l = 0; l < mlp.weights().size(); ++l) {
    for (Eigen::Index i = 0; i < mlp.weights()[l].size(); ++i) check(mlp.weights()[l].data()[i], dW[l].data()[i]);
    for (Eigen::Index i = 0; i < mlp.biases()[l].size(); ++i) check(mlp.biases()[l][i], db[l][i]);
  }
  EXPECT_LT(worst, 1e-5);
}

TrainingSet toyProblem(int n, std::uint32_t seed) {
  // Success when x0 + 2 x1 < 1, a third feature is noise.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  TrainingSet set;
  set.feature_names = {"a", "b", "noise"};
  set.features.resize(3, n);
  set.success.resize(n);
  for (int i = 0; i < n; ++i) {
    set.features.col(i) = Eigen::Vector3d(u(rng), u(rng) * 0.5, u(rng) * 100.0);
    set.success[i] = set.features(0, i) + 2 * set.features(1, i) < 1.0 ? 1.0 : 0.0;
  }
  return set;
}

TEST(ServoMlp, LearnsASeparableToyProblem) {
  TrainParams p;
  p.learning_rate = 3e-3;
  p.iterations = 400;
  p.seed = 4;
  TrainReport report;
  const Mlp mlp = trainMlp(toyProblem(1000, 3), p, &report);
  EXPECT_LT(report.final_loss, 0.5 * report.initial_loss);
  EXPECT_GT(report.accuracy, 0.95);
  const TrainingSet test = toyProblem(300, 99);
  const Eigen::VectorXd prob = mlp.predict(test.features);
  const double accuracy = ((prob.array() >= 0.5).cast<double>() == test.success.array()).cast<double>().mean();
  EXPECT_GT(accuracy, 0.93);
  EXPECT_DOUBLE_EQ(classificationAccuracy(mlp, test), accuracy);
  EXPECT_EQ(mlp.layerSizes(), (std::vector<int>{3, 64, 64, 32, 1}));
  EXPECT_EQ(mlp.inputNames(), (std::vector<std::string>{"a", "b", "noise"}));
}

TEST(ServoMlp, PaperDefaultsAreTheRecipe) {
  const TrainParams p;
  EXPECT_EQ(p.hidden, (std::vector<int>{64, 64, 32}));
  EXPECT_EQ(p.iterations, 2500);
  EXPECT_EQ(p.batch_size, 128);
  EXPECT_DOUBLE_EQ(p.learning_rate, 1e-5);
  EXPECT_DOUBLE_EQ(p.beta1, 0.9);
  EXPECT_DOUBLE_EQ(p.beta2, 0.999);
}

TEST(ServoMlp, TrainingIsSeeded) {
  TrainParams p;
  p.iterations = 20;
  const TrainingSet data = toyProblem(200, 1);
  const Mlp a = trainMlp(data, p), b = trainMlp(data, p);
  EXPECT_TRUE(a.weights()[0] == b.weights()[0]);
  p.seed = 1;
  EXPECT_FALSE(trainMlp(data, p).weights()[0] == a.weights()[0]);
}

TEST(ServoMlp, WeightFileRoundTripPredictsIdentically) {
  TempDir temp("mlp");
  TrainParams p;
  p.iterations = 50;
  p.learning_rate = 1e-3;
  const TrainingSet data = toyProblem(300, 5);
  const Mlp mlp = trainMlp(data, p);
  mlp.save(temp.path() / "w.txt");
  const Mlp loaded = Mlp::load(temp.path() / "w.txt");
  EXPECT_EQ(loaded.layerSizes(), mlp.layerSizes());
  EXPECT_EQ(loaded.inputNames(), mlp.inputNames());
  EXPECT_TRUE(loaded.predict(data.features) == mlp.predict(data.features));
}

TEST(ServoMlp, MalformedWeightFilesNameTheLine) {
  TempDir temp("mlp-bad");
  Mlp({2, 3, 1}, 0).save(temp.path() / "w.txt");
  std::ifstream in(temp.path() / "w.txt");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const auto writeWith = [&](std::size_t index, const std::string& replacement) {
    std::ofstream out(temp.path() / "bad.txt");
    for (std::size_t i = 0; i < lines.size(); ++i) out << (i == index ? replacement : lines[i]) << "\n";
  };
  const auto error = [&]() -> std::string {
    try {
      Mlp::load(temp.path() / "bad.txt");
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string file = "mlp weights '" + (temp.path() / "bad.txt").string() + "' line ";
  writeWith(0, "servotree-mlp 7");
  EXPECT_EQ(error(), file + "1: format version 7 is not supported (this build reads 1)");
  writeWith(3, "mean 0 x");
  EXPECT_EQ(error(), file + "4: mean: 'x' is not a finite number");
  writeWith(6, "0.5");  // first weight row of layer 0 needs 2 numbers
  EXPECT_EQ(error(), file + "7: layer 0 weights row 0: expected 2 numbers, got 1");
  writeWith(4, "std 1 0");
  EXPECT_EQ(error(), file + "5: std: values must be positive");
  EXPECT_THROW(Mlp::load(temp.path() / "missing.txt"), std::runtime_error);
}

TEST(ServoMlpTraining, CsvLoadsAndErrorsNameLineAndColumn) {
  TempDir temp("csv");
  const auto write = [&](const std::string& text) {
    std::ofstream(temp.path() / "d.csv") << text;
    return temp.path() / "d.csv";
  };
  const TrainingSet set = loadTrainingCsv(write("# episodes\npoint_quality_m,colour_quality,reprojection,success\n0.001,10,20,1\n0.004, 90, 80, 0\n"));
  EXPECT_EQ(set.feature_names, (std::vector<std::string>{"point_quality_m", "colour_quality", "reprojection"}));
  ASSERT_EQ(set.features.cols(), 2);
  EXPECT_DOUBLE_EQ(set.features(1, 1), 90.0);
  EXPECT_DOUBLE_EQ(set.success[1], 0.0);
  const auto error = [&](const std::string& text) -> std::string {
    try {
      loadTrainingCsv(write(text));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string file = "training file '" + (temp.path() / "d.csv").string() + "'";
  EXPECT_EQ(error("a,b\n1,2\n"), file + " line 1: the header must list the features and end with a 'success' column");
  EXPECT_EQ(error("a,success\n1,2\n"), file + " line 2: column 'success': 2 is not 0 or 1");
  EXPECT_EQ(error("a,success\n1\n"), file + " line 2: 1 columns, the header has 2");
  EXPECT_EQ(error("a,success\nx,1\n"), file + " line 2: column 'a': 'x' is not a finite number");
  EXPECT_EQ(error("a,success\n"), file + ": no samples");
}

TEST(ServoMlpTraining, TrainingSetsJoinInOrderAndSplitIntoTrainingAndTest) {
  TempDir temp("join");
  const std::vector<std::string> names = {"point_quality_m", "colour_quality", "reprojection"};
  std::ofstream(temp.path() / "a.csv") << "point_quality_m,colour_quality,reprojection,success\n0.001,10,20,1\n";
  std::ofstream(temp.path() / "b.csv") << "point_quality_m,colour_quality,reprojection,success\n0.002,11,21,0\n0.003,12,22,1\n";
  std::ofstream(temp.path() / "c.csv") << "a,b,c,success\n1,2,3,0\n";
  const TrainingSet all = joinTrainingSets({temp.path() / "a.csv", temp.path() / "b.csv"}, names);
  ASSERT_EQ(all.features.cols(), 3);
  EXPECT_DOUBLE_EQ(all.features(1, 0), 10.0);
  EXPECT_DOUBLE_EQ(all.features(2, 2), 22.0);
  EXPECT_EQ(all.success, Eigen::Vector3d(1, 0, 1));
  const auto [training, test] = splitTrainingSet(all, 2);
  EXPECT_EQ(training.features.cols(), 2);
  ASSERT_EQ(test.features.cols(), 1);
  EXPECT_DOUBLE_EQ(test.features(0, 0), 0.003);
  EXPECT_EQ(splitTrainingSet(all, 7).first.features.cols(), 3);
  try {
    joinTrainingSets({temp.path() / "a.csv", temp.path() / "c.csv"}, names);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (temp.path() / "c.csv").string() +
                                         ": the columns must be point_quality_m, colour_quality, reprojection, success");
  }
}

}  // namespace
}  // namespace servotree::servo
