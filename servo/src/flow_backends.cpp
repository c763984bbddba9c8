// The OpenCV optical-flow backends behind OpticalFlow, and their parameter parsing.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/optflow.hpp>
#include <opencv2/optflow/rlofflow.hpp>
#include <opencv2/video/tracking.hpp>

#include "servotree/servo/flow.hpp"
#include "servotree/servo/flow_image.hpp"

namespace servotree::servo {

namespace {

// Reads a backend's parameters, rejecting unknown names and out-of-range values.
class ParamReader {
 public:
  ParamReader(const FlowSpec& spec, std::vector<std::string> known) : spec_(spec) {
    for (const auto& [key, value] : spec.params) {
      (void)value;
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        throw std::invalid_argument("flow backend '" + spec.backend + "': unknown parameter '" + key +
                                    "' (known: " + (list.empty() ? "none" : list) + ")");
      }
    }
  }

  double real(const std::string& key, double fallback, double min, double max) const {
    auto it = spec_.params.find(key);
    if (it == spec_.params.end()) return fallback;
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end != '\0' || errno != 0 || !std::isfinite(value))
      fail(key, "'" + it->second + "' is not a number");
    if (value < min || value > max)
      fail(key, it->second + " is out of range [" + num(min) + ", " + num(max) + "]");
    return value;
  }

  int integer(const std::string& key, int fallback, int min, int max) const {
    auto it = spec_.params.find(key);
    if (it == spec_.params.end()) return fallback;
    char* end = nullptr;
    errno = 0;
    const long value = std::strtol(it->second.c_str(), &end, 10);
    if (end == it->second.c_str() || *end != '\0' || errno != 0)
      fail(key, "'" + it->second + "' is not an integer");
    if (value < min || value > max)
      fail(key, it->second + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    return static_cast<int>(value);
  }

  bool flag(const std::string& key, bool fallback) const {
    auto it = spec_.params.find(key);
    if (it == spec_.params.end()) return fallback;
    if (it->second == "true" || it->second == "1") return true;
    if (it->second == "false" || it->second == "0") return false;
    fail(key, "'" + it->second + "' is not true or false");
  }

  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& options) const {
    auto it = spec_.params.find(key);
    if (it == spec_.params.end()) return fallback;
    if (std::find(options.begin(), options.end(), it->second) == options.end()) {
      std::string list;
      for (const std::string& o : options) list += (list.empty() ? "" : ", ") + o;
      fail(key, "'" + it->second + "' is not one of " + list);
    }
    return it->second;
  }

  bool has(const std::string& key) const { return spec_.params.count(key) != 0; }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::invalid_argument("flow backend '" + spec_.backend + "': parameter '" + key + "': " + what);
  }
  static std::string num(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  }
  const FlowSpec& spec_;
};

cv::Mat toGray(const cv::Mat& image) { return flowInputGray(image); }

// Any cv::DenseOpticalFlow on grey images.
class DenseGrayFlow : public OpticalFlow {
 public:
  DenseGrayFlow(FlowSpec spec, cv::Ptr<cv::DenseOpticalFlow> algorithm)
      : OpticalFlow(std::move(spec)), algorithm_(std::move(algorithm)) {}

 protected:
  cv::Mat computeChecked(const cv::Mat& demo, const cv::Mat& live) override {
    cv::Mat flow;
    algorithm_->calc(toGray(demo), toGray(live), flow);
    return flow;
  }

 private:
  cv::Ptr<cv::DenseOpticalFlow> algorithm_;
};

// RLOF works on colour images.
class RlofFlow : public OpticalFlow {
 public:
  RlofFlow(FlowSpec spec, cv::Ptr<cv::DenseOpticalFlow> algorithm)
      : OpticalFlow(std::move(spec)), algorithm_(std::move(algorithm)) {}

 protected:
  cv::Mat computeChecked(const cv::Mat& demo, const cv::Mat& live) override {
    cv::Mat flow;
    algorithm_->calc(toColour(demo), toColour(live), flow);
    return flow;
  }

 private:
  static cv::Mat toColour(const cv::Mat& image) {
    if (image.channels() == 3) return image;
    cv::Mat colour;
    cv::cvtColor(image, colour, cv::COLOR_GRAY2RGB);
    return colour;
  }
  cv::Ptr<cv::DenseOpticalFlow> algorithm_;
};

std::unique_ptr<OpticalFlow> makeDis(const FlowSpec& spec) {
  const ParamReader p(spec, {"preset", "finest_scale", "patch_size", "patch_stride", "gradient_iterations",
                             "refinement_iterations", "alpha", "delta", "gamma", "mean_normalization",
                             "spatial_propagation"});
  const std::string preset = p.choice("preset", "medium", {"ultrafast", "fast", "medium"});
  const int preset_id = preset == "ultrafast" ? cv::DISOpticalFlow::PRESET_ULTRAFAST
                      : preset == "medium"    ? cv::DISOpticalFlow::PRESET_MEDIUM
                                              : cv::DISOpticalFlow::PRESET_FAST;
  cv::Ptr<cv::DISOpticalFlow> dis = cv::DISOpticalFlow::create(preset_id);
  // Only parameters given explicitly override the preset.
  if (p.has("finest_scale")) dis->setFinestScale(p.integer("finest_scale", 0, 0, 10));
  if (p.has("patch_size")) dis->setPatchSize(p.integer("patch_size", 8, 2, 64));
  if (p.has("patch_stride")) dis->setPatchStride(p.integer("patch_stride", 4, 1, 64));
  if (p.has("gradient_iterations"))
    dis->setGradientDescentIterations(p.integer("gradient_iterations", 12, 1, 1000));
  if (p.has("refinement_iterations"))
    dis->setVariationalRefinementIterations(p.integer("refinement_iterations", 0, 0, 1000));
  if (p.has("alpha")) dis->setVariationalRefinementAlpha(static_cast<float>(p.real("alpha", 20, 0, 1e6)));
  if (p.has("delta")) dis->setVariationalRefinementDelta(static_cast<float>(p.real("delta", 5, 0, 1e6)));
  if (p.has("gamma")) dis->setVariationalRefinementGamma(static_cast<float>(p.real("gamma", 10, 0, 1e6)));
  if (p.has("mean_normalization")) dis->setUseMeanNormalization(p.flag("mean_normalization", true));
  if (p.has("spatial_propagation")) dis->setUseSpatialPropagation(p.flag("spatial_propagation", true));
  return std::make_unique<DenseGrayFlow>(spec, dis);
}

std::unique_ptr<OpticalFlow> makeFarneback(const FlowSpec& spec) {
  const ParamReader p(spec, {"pyr_scale", "levels", "winsize", "iterations", "poly_n", "poly_sigma"});
  const double pyr_scale = p.real("pyr_scale", 0.5, 0.1, 0.9);
  const int levels = p.integer("levels", 5, 1, 20);
  const int winsize = p.integer("winsize", 13, 3, 101);
  const int iterations = p.integer("iterations", 10, 1, 100);
  const int poly_n = p.integer("poly_n", 5, 5, 7);
  if (poly_n != 5 && poly_n != 7)
    throw std::invalid_argument("flow backend 'farneback': parameter 'poly_n': must be 5 or 7");
  const double poly_sigma = p.real("poly_sigma", 1.1, 0.1, 10.0);
  return std::make_unique<DenseGrayFlow>(
      spec, cv::FarnebackOpticalFlow::create(levels, pyr_scale, false, winsize, iterations, poly_n, poly_sigma));
}

std::unique_ptr<OpticalFlow> makeDeepFlow(const FlowSpec& spec) {
  const ParamReader p(spec, {});
  return std::make_unique<DenseGrayFlow>(spec, cv::optflow::createOptFlow_DeepFlow());
}

std::unique_ptr<OpticalFlow> makeDualTvl1(const FlowSpec& spec) {
  const ParamReader p(spec, {"tau", "lambda", "theta", "scales", "warps", "epsilon", "inner_iterations",
                             "outer_iterations", "scale_step", "median_filtering"});
  return std::make_unique<DenseGrayFlow>(
      spec, cv::optflow::DualTVL1OpticalFlow::create(
                p.real("tau", 0.25, 1e-3, 1.0), p.real("lambda", 0.15, 1e-4, 100.0), p.real("theta", 0.3, 1e-3, 1.0),
                p.integer("scales", 5, 1, 20), p.integer("warps", 5, 1, 50), p.real("epsilon", 0.01, 1e-6, 1.0),
                p.integer("inner_iterations", 30, 1, 1000), p.integer("outer_iterations", 10, 1, 1000),
                p.real("scale_step", 0.8, 0.1, 0.99), 0.0, p.integer("median_filtering", 5, 1, 15)));
}

std::unique_ptr<OpticalFlow> makeRlof(const FlowSpec& spec) {
  const ParamReader p(spec, {"grid_step", "forward_backward_threshold", "interpolation", "post_processing"});
  const int grid = p.integer("grid_step", 6, 1, 64);
  const float fb = static_cast<float>(p.real("forward_backward_threshold", 1.0, 0.0, 100.0));
  const std::string interp = p.choice("interpolation", "epic", {"epic", "geo"});
  const bool post = p.flag("post_processing", true);
  auto rlof = cv::optflow::DenseRLOFOpticalFlow::create(
      cv::Ptr<cv::optflow::RLOFOpticalFlowParameter>(), fb, cv::Size(grid, grid),
      interp == "geo" ? cv::optflow::INTERP_GEO : cv::optflow::INTERP_EPIC, 128, 0.05f, 999.0f, 15, 100, post);
  return std::make_unique<RlofFlow>(spec, rlof);
}

}  // namespace

std::vector<std::string> flowBackendNames() { return {"dis", "farneback", "deepflow", "dualtvl1", "rlof"}; }

cv::Mat OpticalFlow::compute(const cv::Mat& demo, const cv::Mat& live) {
  const std::string who = "optical flow '" + spec_.backend + "': ";
  if (demo.empty() || live.empty()) throw std::invalid_argument(who + "an input image is empty");
  if (demo.size() != live.size())
    throw std::invalid_argument(who + "demo image is " + std::to_string(demo.cols) + "x" + std::to_string(demo.rows) +
                                " but live image is " + std::to_string(live.cols) + "x" + std::to_string(live.rows));
  const auto ok = [](const cv::Mat& m) { return m.type() == CV_8UC1 || m.type() == CV_8UC3; };
  if (!ok(demo) || !ok(live))
    throw std::invalid_argument(who + "images must be 8-bit RGB or grey");
  if (demo.type() != live.type()) {
    // Mixed inputs (a cached grey demo, a colour live image): bring both to grey.
    return computeChecked(flowInputGray(demo), flowInputGray(live));
  }
  return computeChecked(demo, live);
}

std::unique_ptr<OpticalFlow> makeOpticalFlow(const FlowSpec& spec) {
  if (spec.backend == "dis") return makeDis(spec);
  if (spec.backend == "farneback") return makeFarneback(spec);
  if (spec.backend == "deepflow") return makeDeepFlow(spec);
  if (spec.backend == "dualtvl1") return makeDualTvl1(spec);
  if (spec.backend == "rlof") return makeRlof(spec);
  std::string list;
  for (const std::string& name : flowBackendNames()) list += (list.empty() ? "" : ", ") + name;
  throw std::invalid_argument("unknown optical flow backend '" + spec.backend + "' (known: " + list + ")");
}

}  // namespace servotree::servo
