// The OpenCV optical-flow backends behind OpticalFlow, and their parameter parsing.
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/optflow.hpp>
#include <opencv2/optflow/rlofflow.hpp>
#include <opencv2/video/tracking.hpp>

#include "servotree/servo/flow.hpp"
#include "servotree/servo/flow_image.hpp"
#include "servotree/servo/stage_clock.hpp"
#include "flow_params.hpp"

namespace servotree::servo {

namespace {

using detail::ParamReader;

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
  const ScopedStage timed(Stage::kFlow);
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

cv::Mat OpticalFlow::computeInRegion(const cv::Mat& demo, const cv::Mat& live, const cv::Rect& region) {
  const ScopedStage timed(Stage::kFlow);
  const cv::Rect inside = region & cv::Rect(0, 0, demo.cols, demo.rows);
  if (inside.empty() || demo.size() != live.size() || demo.type() != live.type() ||
      (demo.type() != CV_8UC1 && demo.type() != CV_8UC3))
    return compute(demo, live);  // compute() checks the inputs and names what is wrong
  return computeRegionChecked(demo, live, inside);
}

std::unique_ptr<OpticalFlow> makeOpticalFlow(const FlowSpec& spec) {
  if (spec.backend == "dis") return detail::makeDisFlow(spec);
  if (spec.backend == "farneback") return makeFarneback(spec);
  if (spec.backend == "deepflow") return makeDeepFlow(spec);
  if (spec.backend == "dualtvl1") return makeDualTvl1(spec);
  if (spec.backend == "rlof") return makeRlof(spec);
  std::string list;
  for (const std::string& name : flowBackendNames()) list += (list.empty() ? "" : ", ") + name;
  throw std::invalid_argument("unknown optical flow backend '" + spec.backend + "' (known: " + list + ")");
}

}  // namespace servotree::servo
