#include "servotree/servo/object_locator.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace servotree::servo {

namespace {

// The demo's object turned by `turn_deg` about `centre`, cut to the turned mask's box: the
// template, its 3-channel mask and where the template's corner sits relative to `centre`.
struct TurnedTemplate {
  cv::Mat rgb, mask3;
  cv::Point2d corner_from_centre;
  int pixels = 0;
};

TurnedTemplate turnedTemplate(const cv::Mat& rgb, const cv::Mat& mask, cv::Point2f centre, double turn_deg) {
  TurnedTemplate t;
  // Fresh outputs: warping into a header of the input would overwrite the caller's image.
  cv::Mat turned_rgb, turned_mask;
  if (turn_deg == 0.0) {
    turned_rgb = rgb;
    turned_mask = mask;
  } else {
    const cv::Mat R = cv::getRotationMatrix2D(centre, turn_deg, 1.0);
    cv::warpAffine(rgb, turned_rgb, R, rgb.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::warpAffine(mask, turned_mask, R, mask.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
  }
  const cv::Rect box = cv::boundingRect(turned_mask);
  t.pixels = cv::countNonZero(turned_mask);
  if (t.pixels == 0) return t;
  t.rgb = turned_rgb(box);
  cv::cvtColor(turned_mask(box), t.mask3, cv::COLOR_GRAY2RGB);
  t.corner_from_centre = cv::Point2d(box.x - centre.x, box.y - centre.y);
  return t;
}

struct Placement {
  double sqdiff = 0.0;
  cv::Point corner;  // of the template in the searched image
};

Placement bestPlacement(const cv::Mat& image, const TurnedTemplate& t) {
  cv::Mat score;
  // Squared differences over the mask only: the background the demo saw around the object
  // says nothing about where the object is now.
  cv::matchTemplate(image, t.rgb, score, cv::TM_SQDIFF, t.mask3);
  Placement p;
  cv::minMaxLoc(score, &p.sqdiff, nullptr, &p.corner, nullptr);
  return p;
}

}  // namespace

std::optional<ObjectLocation> locateObject(const cv::Mat& demo_rgb, const cv::Mat& demo_mask, const cv::Mat& live_rgb,
                                           const LocatorParams& params) {
  const int pixels = cv::countNonZero(demo_mask);
  if (pixels == 0 || 2 * pixels > demo_mask.rows * demo_mask.cols) return std::nullopt;
  const cv::Rect box = cv::boundingRect(demo_mask);
  // A turned box is at most its diagonal wide; it must fit in the live image.
  const double diagonal = std::hypot(box.width, box.height);
  const double max_turn = params.max_turn_deg > 0 ? params.max_turn_deg : 0.0;
  if ((max_turn > 0 ? diagonal : std::max(box.width, box.height)) >= std::min(live_rgb.cols, live_rgb.rows))
    return std::nullopt;
  // The centre of the box's pixels: a half turn then maps the box's pixels onto pixels.
  const cv::Point2f centre(box.x + (box.width - 1) / 2.0f, box.y + (box.height - 1) / 2.0f);

  // Coarse: every turn on the scaled images.
  const double scale = std::clamp(std::max(params.search_scale, 8.0 / std::max(1, std::min(box.width, box.height))),
                                  0.05, 1.0);
  cv::Mat demo_small = demo_rgb, mask_small = demo_mask, live_small = live_rgb;
  if (scale < 1.0) {
    cv::resize(demo_rgb, demo_small, cv::Size(), scale, scale, cv::INTER_AREA);
    cv::resize(demo_mask, mask_small, demo_small.size(), 0, 0, cv::INTER_NEAREST);
    cv::resize(live_rgb, live_small, demo_small.size(), 0, 0, cv::INTER_AREA);
  }
  const cv::Point2f centre_small(centre.x * static_cast<float>(scale), centre.y * static_cast<float>(scale));
  const double step = params.turn_step_deg > 0 ? params.turn_step_deg : 360.0;
  double best_turn = 0.0, best_rms = HUGE_VAL;
  cv::Point2d best_centre_small;
  // Small turns first, so that a symmetric object (equally good at several turns) keeps the
  // smallest.
  std::vector<double> turns{0.0};
  for (double t = step; t <= max_turn + 1e-9; t += step) {
    turns.push_back(t);
    if (t < 180.0 - 1e-9) turns.push_back(-t);
  }
  for (double turn : turns) {
    const TurnedTemplate t = turnedTemplate(demo_small, mask_small, centre_small, turn);
    if (t.pixels == 0 || t.rgb.cols >= live_small.cols || t.rgb.rows >= live_small.rows) continue;
    const Placement p = bestPlacement(live_small, t);
    const double rms = std::sqrt(std::max(0.0, p.sqdiff) / (3.0 * t.pixels));
    if (rms < best_rms) {
      best_rms = rms;
      best_turn = turn;
      best_centre_small = cv::Point2d(p.corner.x - t.corner_from_centre.x, p.corner.y - t.corner_from_centre.y);
    }
  }
  if (!std::isfinite(best_rms)) return std::nullopt;

  // Fine: the best turn at full resolution, near the coarse place.
  const TurnedTemplate t = turnedTemplate(demo_rgb, demo_mask, centre, best_turn);
  const int reach = static_cast<int>(std::ceil(2.0 / scale)) + 2;
  const cv::Point2d coarse_corner(best_centre_small.x / scale + t.corner_from_centre.x,
                                  best_centre_small.y / scale + t.corner_from_centre.y);
  const cv::Rect window = cv::Rect(static_cast<int>(std::floor(coarse_corner.x)) - reach,
                                   static_cast<int>(std::floor(coarse_corner.y)) - reach, t.rgb.cols + 2 * reach,
                                   t.rgb.rows + 2 * reach) &
                          cv::Rect(0, 0, live_rgb.cols, live_rgb.rows);
  if (window.width < t.rgb.cols || window.height < t.rgb.rows) return std::nullopt;
  const Placement fine = bestPlacement(live_rgb(window), t);

  ObjectLocation location;
  const cv::Point2d live_centre(window.x + fine.corner.x - t.corner_from_centre.x,
                                window.y + fine.corner.y - t.corner_from_centre.y);
  location.offset_px = cv::Point2f(static_cast<float>(live_centre.x - centre.x), static_cast<float>(live_centre.y - centre.y));
  location.turn_rad = best_turn * M_PI / 180.0;
  const cv::Mat R = cv::getRotationMatrix2D(centre, best_turn, 1.0);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) location.demo_to_live(r, c) = R.at<double>(r, c);
  location.demo_to_live(0, 2) += location.offset_px.x;
  location.demo_to_live(1, 2) += location.offset_px.y;
  const auto rms = [](double sum, int n) { return std::sqrt(std::max(0.0, sum) / (3.0 * n)); };
  location.rms_colour_error = rms(fine.sqdiff, t.pixels);
  const TurnedTemplate still = turnedTemplate(demo_rgb, demo_mask, centre, 0.0);
  cv::Mat at_demo;
  cv::matchTemplate(live_rgb(box), still.rgb, at_demo, cv::TM_SQDIFF, still.mask3);
  location.rms_at_demo_position = rms(at_demo.at<float>(0, 0), still.pixels);
  return location;
}

}  // namespace servotree::servo
