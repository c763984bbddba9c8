// Dense optical flow from a demo image to a live image, with the OpenCV backends chosen by name
// and parameters ("dis:preset=fast", "farneback:levels=4") so trees and the command line can
// pick one. Consistency checking is in flow_consistency.hpp.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace servotree::servo {

// A backend name and its parameters as text. Text form: "NAME" or "NAME:key=value,key=value".
// Backends and their parameters (defaults in docs/servo.md):
//   dis        preset (ultrafast|fast|medium; default medium), finest_scale, patch_size,
//              patch_stride, gradient_iterations, refinement_iterations, alpha, delta, gamma,
//              mean_normalization, spatial_propagation, coarse (ultrafast|fast|medium|off;
//              default fast: the whole-image pass of computeInRegion)
//   farneback  pyr_scale, levels, winsize, iterations, poly_n, poly_sigma
//   deepflow   (none)
//   dualtvl1   tau, lambda, theta, scales, warps, epsilon, inner_iterations,
//              outer_iterations, scale_step, median_filtering
//   rlof       grid_step, forward_backward_threshold, interpolation (epic|geo), post_processing
struct FlowSpec {
  std::string backend = "dis";
  std::map<std::string, std::string> params;

  // The text form, parameters in name order.
  std::string toString() const;
};

// Parses the text form. Throws std::invalid_argument naming the text and what is wrong (the
// backend and parameter names are checked by makeOpticalFlow).
FlowSpec parseFlowSpec(const std::string& text);

// Names of all backends, for help texts.
std::vector<std::string> flowBackendNames();

// One configured flow backend. Not thread-safe (backends keep buffers); use one per thread.
class OpticalFlow {
 public:
  virtual ~OpticalFlow() = default;

  // Flow from `demo` to `live`: CV_32FC2 of demo's size, flow(v, u) = (du, dv) such that demo
  // pixel (u, v) shows what live shows at (u + du, v + dv), in pixels (sub-pixel, not rounded).
  // Images are CV_8UC3 (R, G, B) or CV_8UC1 of equal size (e.g. flowInputGray, cacheable).
  // Throws std::invalid_argument naming the backend and the problem for other inputs.
  cv::Mat compute(const cv::Mat& demo, const cv::Mat& live);

  // The same flow where only `region` of the demo image matters (the bounding box of its
  // foreground mask). Inside the region it is as accurate as compute(); outside it may be
  // coarser. DIS spends the full preset only around the region (a cheap whole-image pass finds
  // the large motion, the preset refines it in the region); other backends compute everything.
  // An empty region means the whole image.
  cv::Mat computeInRegion(const cv::Mat& demo, const cv::Mat& live, const cv::Rect& region);

  const FlowSpec& spec() const { return spec_; }

 protected:
  explicit OpticalFlow(FlowSpec spec) : spec_(std::move(spec)) {}
  // Inputs already checked: equal size, both CV_8UC1 or both CV_8UC3.
  virtual cv::Mat computeChecked(const cv::Mat& demo, const cv::Mat& live) = 0;
  // `region` is non-empty and inside the image.
  virtual cv::Mat computeRegionChecked(const cv::Mat& demo, const cv::Mat& live, const cv::Rect& region) {
    (void)region;
    return computeChecked(demo, live);
  }

 private:
  FlowSpec spec_;
};

// Builds the backend `spec` names. Throws std::invalid_argument for an unknown backend, an
// unknown parameter (listing the known ones) or a value out of range.
std::unique_ptr<OpticalFlow> makeOpticalFlow(const FlowSpec& spec);
inline std::unique_ptr<OpticalFlow> makeOpticalFlow(const std::string& text) {
  return makeOpticalFlow(parseFlowSpec(text));
}

}  // namespace servotree::servo
