// The DIS backend (OpenCV's dense inverse search), with the region mode servoing uses: the
// flow is only needed on the demo's foreground, which is a small part of the image, so a cheap
// preset covers the whole image and the configured preset refines only around the region.
#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/video/tracking.hpp>

#include "flow_params.hpp"
#include "servotree/servo/flow_image.hpp"

namespace servotree::servo::detail {
namespace {

int presetId(const std::string& preset) {
  if (preset == "ultrafast") return cv::DISOpticalFlow::PRESET_ULTRAFAST;
  if (preset == "fast") return cv::DISOpticalFlow::PRESET_FAST;
  return cv::DISOpticalFlow::PRESET_MEDIUM;
}

// Median of one flow channel over `roi` (the region's own motion, robust to the background
// it contains).
float medianOf(const cv::Mat& flow, const cv::Rect& roi, int channel) {
  std::vector<float> values;
  values.reserve(static_cast<std::size_t>(roi.area()));
  for (int v = roi.y; v < roi.y + roi.height; ++v) {
    const cv::Vec2f* f = flow.ptr<cv::Vec2f>(v);
    for (int u = roi.x; u < roi.x + roi.width; ++u) values.push_back(f[u][channel]);
  }
  auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// A DIS instance with the same parameters. The region pass needs its own instance per crop
// size: OpenCV 4.6's DIS crashes when one instance is given an initial flow after it has
// run on images of another size.
cv::Ptr<cv::DISOpticalFlow> sameSettings(const cv::DISOpticalFlow& p) {
  cv::Ptr<cv::DISOpticalFlow> d = cv::DISOpticalFlow::create();
  d->setFinestScale(p.getFinestScale());
  d->setPatchSize(p.getPatchSize());
  d->setPatchStride(p.getPatchStride());
  d->setGradientDescentIterations(p.getGradientDescentIterations());
  d->setVariationalRefinementIterations(p.getVariationalRefinementIterations());
  d->setVariationalRefinementAlpha(p.getVariationalRefinementAlpha());
  d->setVariationalRefinementDelta(p.getVariationalRefinementDelta());
  d->setVariationalRefinementGamma(p.getVariationalRefinementGamma());
  d->setUseMeanNormalization(p.getUseMeanNormalization());
  d->setUseSpatialPropagation(p.getUseSpatialPropagation());
  return d;
}

class DisFlow : public OpticalFlow {
 public:
  DisFlow(FlowSpec spec, cv::Ptr<cv::DISOpticalFlow> fine, cv::Ptr<cv::DISOpticalFlow> coarse)
      : OpticalFlow(std::move(spec)), fine_(std::move(fine)), coarse_(std::move(coarse)) {}

 protected:
  cv::Mat computeChecked(const cv::Mat& demo, const cv::Mat& live) override {
    cv::Mat flow;
    fine_->calc(flowInputGray(demo), flowInputGray(live), flow);
    return flow;
  }

  cv::Mat computeRegionChecked(const cv::Mat& demo, const cv::Mat& live, const cv::Rect& region) override {
    const cv::Rect image(0, 0, demo.cols, demo.rows);
    // Context around the region: two finest-level patches, so every patch touching the region
    // and the refinement's smoothing see the same image content as on the whole image.
    const int margin = (2 * fine_->getPatchSize()) << fine_->getFinestScale();
    const cv::Rect roi = cv::Rect(region.x - margin, region.y - margin, region.width + 2 * margin,
                                  region.height + 2 * margin) & image;
    // Not worth two passes when the region is most of the image anyway.
    if (!coarse_ || 2 * roi.area() > image.area()) return computeChecked(demo, live);

    const cv::Mat demo_gray = flowInputGray(demo), live_gray = flowInputGray(live);
    cv::Mat flow;
    coarse_->calc(demo_gray, live_gray, flow);

    // The live crop follows the region's motion so that large displacements stay inside it;
    // the refinement then starts from the coarse flow relative to that shift.
    const int sx = static_cast<int>(std::lround(medianOf(flow, region, 0)));
    const int sy = static_cast<int>(std::lround(medianOf(flow, region, 1)));
    cv::Rect live_roi = roi + cv::Point(sx, sy);
    live_roi.x = std::clamp(live_roi.x, 0, image.width - roi.width);
    live_roi.y = std::clamp(live_roi.y, 0, image.height - roi.height);
    const cv::Vec2f shift(static_cast<float>(live_roi.x - roi.x), static_cast<float>(live_roi.y - roi.y));

    cv::Mat refined = flow(roi) - cv::Scalar(shift[0], shift[1]);
    if (!region_ || region_size_ != roi.size()) {
      region_ = sameSettings(*fine_);
      region_size_ = roi.size();
    }
    region_->calc(demo_gray(roi).clone(), live_gray(live_roi).clone(), refined);
    cv::Mat(refined + cv::Scalar(shift[0], shift[1])).copyTo(flow(roi));
    return flow;
  }

 private:
  cv::Ptr<cv::DISOpticalFlow> fine_;
  cv::Ptr<cv::DISOpticalFlow> coarse_;  // null: computeInRegion uses the preset everywhere
  cv::Ptr<cv::DISOpticalFlow> region_;  // the preset on the last crop size
  cv::Size region_size_;
};

}  // namespace

std::unique_ptr<OpticalFlow> makeDisFlow(const FlowSpec& spec) {
  const ParamReader p(spec, {"preset", "finest_scale", "patch_size", "patch_stride", "gradient_iterations",
                             "refinement_iterations", "alpha", "delta", "gamma", "mean_normalization",
                             "spatial_propagation", "coarse"});
  const std::string preset = p.choice("preset", "medium", {"ultrafast", "fast", "medium"});
  cv::Ptr<cv::DISOpticalFlow> dis = cv::DISOpticalFlow::create(presetId(preset));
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

  // The whole-image pass of the region mode; pointless when it would be the preset itself.
  const std::string coarse = p.choice("coarse", "fast", {"ultrafast", "fast", "medium", "off"});
  cv::Ptr<cv::DISOpticalFlow> coarse_dis;
  if (coarse != "off" && coarse != preset) coarse_dis = cv::DISOpticalFlow::create(presetId(coarse));
  return std::make_unique<DisFlow>(spec, dis, coarse_dis);
}

}  // namespace servotree::servo::detail
