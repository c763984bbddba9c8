#include "servotree/servo/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/QR>
#include <opencv2/imgproc.hpp>

#include "servotree/servo/fit_verification.hpp"
#include "servotree/servo/rgbd_geometry.hpp"

namespace servotree::servo {

namespace {

bool validDepth(float d) { return d > 0.0f && std::isfinite(d); }

cv::Mat disc(int radius) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
}

// Demo -> live turn by `turn_rad` about the grid centre (column = x, row = y), as warpAffine's
// forward matrix.
cv::Mat turnAboutCentre(double turn_rad, double centre) {
  const double c = std::cos(turn_rad), s = std::sin(turn_rad);
  return (cv::Mat_<double>(2, 3) << c, -s, centre - c * centre + s * centre, s, c, centre - s * centre - c * centre);
}

cv::Mat turned(const cv::Mat& silhouette, double turn_rad);

double iouAt(const cv::Mat& demo, const cv::Mat& live, double turn_rad) {
  const cv::Mat t = turned(demo, turn_rad);
  const int both = cv::countNonZero(t & live);
  const int either = cv::countNonZero(t | live);
  return either > 0 ? static_cast<double>(both) / either : 0.0;
}

cv::Mat turned(const cv::Mat& silhouette, double turn_rad) {
  cv::Mat out;
  cv::warpAffine(silhouette, out, turnAboutCentre(turn_rad, 0.5 * (silhouette.cols - 1)), silhouette.size(), cv::INTER_NEAREST,
                 cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

cv::Mat outlineOf(const cv::Mat& silhouette) {
  cv::Mat inner;
  cv::erode(silhouette, inner, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  return silhouette & ~inner;
}

// Distances (cells) from each outline pixel of `a` to the nearest outline pixel of `b`, appended.
void outlineDistances(const cv::Mat& a, const cv::Mat& b, std::vector<float>& out) {
  cv::Mat to_b;
  cv::distanceTransform(~b, to_b, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  for (int v = 0; v < a.rows; ++v)
    for (int u = 0; u < a.cols; ++u)
      if (a.at<std::uint8_t>(v, u)) out.push_back(to_b.at<float>(v, u));
}

double outlineDeviation(const cv::Mat& demo_turned, const cv::Mat& live, double cell_m) {
  const cv::Mat a = outlineOf(demo_turned), b = outlineOf(live);
  std::vector<float> d;
  outlineDistances(a, b, d);
  outlineDistances(b, a, d);
  if (d.empty()) return std::numeric_limits<double>::infinity();
  // The mean of the largest fifth: where the outlines differ most, smoother than one percentile
  // of distances that come in steps of a cell.
  const auto from = d.begin() + static_cast<std::ptrdiff_t>(0.8 * static_cast<double>(d.size()));
  std::nth_element(d.begin(), from, d.end());
  double sum = 0.0;
  for (auto it = from; it != d.end(); ++it) sum += *it;
  return sum / static_cast<double>(d.end() - from) * cell_m;
}

}  // namespace

double FootprintMatch::similarity() const {
  // The outlines of one block differ by about a cell (2 mm) from the grid's rounding alone.
  constexpr double kRounding = 0.002, kScale = 0.002;
  return std::isfinite(outline_deviation_m) ? iou * std::exp(-std::max(0.0, outline_deviation_m - kRounding) / kScale) : 0.0;
}

std::optional<Footprint> footprintOfPoints(const std::vector<Eigen::Vector3d>& points, const FootprintParams& params) {
  if (points.size() < std::max<std::size_t>(params.min_points, 1)) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());

  const int n = params.grid_cells;
  const double half = 0.5 * (n - 1);
  cv::Mat hits(n, n, CV_8UC1, cv::Scalar(0));
  for (const Eigen::Vector3d& p : points) {
    const int col = static_cast<int>(std::lround((p.x() - mean.x()) / params.cell_m + half));
    const int row = static_cast<int>(std::lround((p.y() - mean.y()) / params.cell_m + half));
    if (col >= 0 && row >= 0 && col < n && row < n) hits.at<std::uint8_t>(row, col) = 255;
  }
  // Pixels sample the object more coarsely than the grid far from the camera: close the gaps,
  // then keep the largest outline, filled (the object seen from above is solid).
  cv::morphologyEx(hits, hits, cv::MORPH_CLOSE, disc(2));
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(hits, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  if (outlines.empty()) return std::nullopt;
  const auto largest = std::max_element(outlines.begin(), outlines.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  cv::Mat filled(n, n, CV_8UC1, cv::Scalar(0));
  cv::drawContours(filled, outlines, static_cast<int>(largest - outlines.begin()), cv::Scalar(255), cv::FILLED);
  const cv::Moments m = cv::moments(filled, true);
  if (m.m00 <= 0.0) return std::nullopt;
  const double cx = m.m10 / m.m00, cy = m.m01 / m.m00;

  Footprint out;
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, half - cx, 0, 1, half - cy);
  cv::warpAffine(filled, out.silhouette, shift, filled.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
  out.centre_base = Eigen::Vector3d(mean.x() + (cx - half) * params.cell_m, mean.y() + (cy - half) * params.cell_m, mean.z());
  out.area_m2 = m.m00 * params.cell_m * params.cell_m;
  const std::vector<cv::Point>& outline = *largest;
  double widest = 0.0;
  for (std::size_t i = 0; i < outline.size(); ++i)
    for (std::size_t j = i + 1; j < outline.size(); ++j) widest = std::max(widest, cv::norm(outline[i] - outline[j]));
  out.extent_m = widest * params.cell_m;
  out.points = points.size();
  return out;
}

std::optional<Footprint> demoFootprint(const DemoKeyframe& demo, const FootprintParams& params) {
  const cv::Mat& mask = demo.mask;
  const cv::Mat& depth = demo.view.depth_m;
  if (mask.empty() || depth.empty() || mask.size() != depth.size()) return std::nullopt;
  const Eigen::Isometry3d T_base_cam = demo.T_base_tcp * demo.T_tcp_cam;
  const auto base = [&](int u, int v) {
    return Eigen::Vector3d(T_base_cam * backProject(demo.view.intrinsics, u, v, depth.at<float>(v, u)));
  };
  cv::Mat near, far;
  cv::dilate(mask, near, disc(params.table_ring_inner_px));
  cv::dilate(mask, far, disc(params.table_ring_outer_px));
  const cv::Mat ring = far & ~near;
  std::vector<double> table_z;
  std::vector<Eigen::Vector3d> object;
  const cv::Rect box = cv::boundingRect(far);
  for (int v = box.y; v < box.y + box.height; ++v)
    for (int u = box.x; u < box.x + box.width; ++u) {
      if (!validDepth(depth.at<float>(v, u))) continue;
      if (ring.at<std::uint8_t>(v, u)) table_z.push_back(base(u, v).z());
      else if (mask.at<std::uint8_t>(v, u)) object.push_back(base(u, v));
    }
  if (table_z.size() < 10) return std::nullopt;
  std::nth_element(table_z.begin(), table_z.begin() + static_cast<std::ptrdiff_t>(table_z.size() / 2), table_z.end());
  const double table = table_z[table_z.size() / 2];
  std::vector<Eigen::Vector3d> standing;
  for (const Eigen::Vector3d& p : object) {
    const double h = p.z() - table;
    if (h >= params.min_height_m && h <= params.max_height_m) standing.push_back(p);
  }
  return footprintOfPoints(standing, params);
}

std::vector<LiveObject> liveObjects(const Observation& live, const FootprintParams& params, const TableClusterParams& table) {
  const Eigen::Isometry3d T_base_cam = live.T_base_tcp * live.T_tcp_cam;
  const TableSegmentation seg = segmentTable(rgbdView(live), T_base_cam, table);
  std::vector<LiveObject> out;
  if (!seg.plane_base || seg.clusters.empty()) return out;
  const Eigen::Vector4d& plane = *seg.plane_base;
  // Each cluster's points from the voxel grid are sparse; its footprint takes every live pixel of
  // the height band within its bounds (a few millimetres of slack for the voxels' rounding).
  constexpr double kSlack = 0.004;
  std::vector<std::vector<Eigen::Vector3d>> points(seg.clusters.size());
  const cv::Mat& depth = live.depth_m;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float d = depth.at<float>(v, u);
      if (!validDepth(d)) continue;
      const Eigen::Vector3d p = T_base_cam * backProject(live.intrinsics, u, v, d);
      const double h = plane.head<3>().dot(p) + plane.w();
      if (h < std::max(params.min_height_m, table.min_height_m) || h > std::min(params.max_height_m, table.max_height_m)) continue;
      for (std::size_t k = 0; k < seg.clusters.size(); ++k) {
        const TableCluster& c = seg.clusters[k];
        if (p.x() >= c.min_base.x() - kSlack && p.x() <= c.max_base.x() + kSlack && p.y() >= c.min_base.y() - kSlack &&
            p.y() <= c.max_base.y() + kSlack) {
          points[k].push_back(p);
          break;
        }
      }
    }
  for (std::size_t k = 0; k < seg.clusters.size(); ++k)
    if (std::optional<Footprint> f = footprintOfPoints(points[k], params)) out.push_back({seg.clusters[k], std::move(*f)});
  return out;
}

FootprintMatch compareFootprints(const Footprint& demo, const Footprint& live, const FootprintParams& params) {
  FootprintMatch best;
  if (demo.silhouette.empty() || live.silhouette.empty() || demo.silhouette.size() != live.silhouette.size()) return best;
  const double ratio = demo.area_m2 > 0.0 && live.area_m2 > 0.0 ? std::max(demo.area_m2, live.area_m2) / std::min(demo.area_m2, live.area_m2)
                                                                 : std::numeric_limits<double>::infinity();
  if (ratio > params.max_area_ratio) return best;
  const double step = std::max(0.5, params.turn_step_deg) * M_PI / 180.0;
  const int n = static_cast<int>(std::ceil(2.0 * M_PI / step));
  std::vector<double> iou(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) iou[static_cast<std::size_t>(k)] = iouAt(demo.silhouette, live.silhouette, k * step);
  // Each local maximum of the scan refined by a finer look around it; a symmetric block has one
  // per symmetry (four for a square), all about as good.
  struct Peak {
    double iou, turn;
  };
  std::vector<Peak> peaks;
  for (int k = 0; k < n; ++k) {
    const double here = iou[static_cast<std::size_t>(k)];
    if (here < iou[static_cast<std::size_t>((k + n - 1) % n)] || here <= iou[static_cast<std::size_t>((k + 1) % n)]) continue;
    Peak p{here, k * step};
    for (const double delta : {-0.5, -0.25, 0.25, 0.5}) {
      const double turn = k * step + delta * step;
      const double v = iouAt(demo.silhouette, live.silhouette, turn);
      if (v > p.iou) p = {v, turn};
    }
    peaks.push_back(p);
  }
  if (peaks.empty()) return best;
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.iou > b.iou; });
  best.iou = peaks.front().iou;
  best.turn_rad = std::remainder(peaks.front().turn, 2.0 * M_PI);
  for (const Peak& p : peaks)
    if (p.iou >= best.iou - params.equivalent_turn_iou) best.equivalent_turns_rad.push_back(std::remainder(p.turn, 2.0 * M_PI));
  best.outline_deviation_m = outlineDeviation(turned(demo.silhouette, best.turn_rad), live.silhouette, params.cell_m);
  return best;
}

bool fitsWhereTheDemosWent(const Footprint& live, const Footprint& demo, const FootprintParams& params) {
  return live.area_m2 <= params.larger_area_ratio * demo.area_m2 && live.extent_m <= demo.extent_m + params.larger_extent_m;
}

const LiveObject* liveObjectNear(const std::vector<LiveObject>& objects, const Eigen::Vector3d& point, double max_distance_m) {
  const LiveObject* nearest = nullptr;
  double best = max_distance_m;
  for (const LiveObject& o : objects) {
    const double d = (o.footprint.centre_base.head<2>() - point.head<2>()).norm();
    if (d <= best) {
      best = d;
      nearest = &o;
    }
  }
  return nearest;
}

Eigen::Vector3d fittedObjectCentre(const DemoKeyframe& demo, const Observation& live, const Footprint& demo_footprint,
                                   const Eigen::Isometry3d& fit_T_live_demo_tcp) {
  return live.T_base_tcp * (fit_T_live_demo_tcp * (demo.T_base_tcp.inverse() * demo_footprint.centre_base));
}

namespace {

// The demo-pixel -> live-pixel affine map of the demo's object pixels moved on the table by
// `turn` about the demo footprint's centre onto `to` (heights kept) and projected into the live
// camera, by least squares; nullopt with fewer than 6 pixels that project.
std::optional<cv::Matx23d> tableMoveInImage(const DemoKeyframe& demo, const Footprint& from_footprint, const Footprint& to,
                                            double turn_rad, const Observation& live) {
  const Eigen::Isometry3d T_base_demo_cam = demo.T_base_tcp * demo.T_tcp_cam;
  const Eigen::Isometry3d T_live_cam_base = (live.T_base_tcp * live.T_tcp_cam).inverse();
  const Eigen::Rotation2Dd turn(turn_rad);
  const Eigen::Vector3d& from = from_footprint.centre_base;
  const cv::Rect box = cv::boundingRect(demo.mask);
  const int stride = std::max(1, static_cast<int>(std::sqrt(box.area() / 400.0)));
  std::vector<Eigen::Vector2d> src, dst;
  for (int v = box.y; v < box.y + box.height; v += stride)
    for (int u = box.x; u < box.x + box.width; u += stride) {
      const float d = demo.view.depth_m.at<float>(v, u);
      if (!demo.mask.at<std::uint8_t>(v, u) || !validDepth(d)) continue;
      const Eigen::Vector3d p = T_base_demo_cam * backProject(demo.view.intrinsics, u, v, d);
      const Eigen::Vector2d xy = turn * (p.head<2>() - from.head<2>()) + to.centre_base.head<2>();
      const Eigen::Vector3d q(xy.x(), xy.y(), p.z() - from.z() + to.centre_base.z());
      const std::optional<Eigen::Vector2d> px = project(live.intrinsics, T_live_cam_base * q);
      if (!px) continue;
      src.emplace_back(u, v);
      dst.push_back(*px);
    }
  if (src.size() < 6) return std::nullopt;
  Eigen::MatrixXd X(static_cast<Eigen::Index>(src.size()), 3);
  Eigen::MatrixXd Y(static_cast<Eigen::Index>(src.size()), 2);
  for (std::size_t i = 0; i < src.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    X.row(r) << src[i].x(), src[i].y(), 1.0;
    Y.row(r) << dst[i].x(), dst[i].y();
  }
  const Eigen::MatrixXd A = X.colPivHouseholderQr().solve(Y);  // 3 x 2
  return cv::Matx23d(A(0, 0), A(1, 0), A(2, 0), A(0, 1), A(1, 1), A(2, 1));
}

cv::Mat affineFlow(const cv::Matx23d& A, cv::Size size) {
  cv::Mat flow(size, CV_32FC2);
  for (int v = 0; v < size.height; ++v) {
    cv::Vec2f* f = flow.ptr<cv::Vec2f>(v);
    for (int u = 0; u < size.width; ++u)
      f[u] = cv::Vec2f(static_cast<float>(A(0, 0) * u + A(0, 1) * v + A(0, 2) - u),
                       static_cast<float>(A(1, 0) * u + A(1, 1) * v + A(1, 2) - v));
  }
  return flow;
}

}  // namespace

std::optional<ShapeLocation> locateByShape(const DemoKeyframe& demo, const Footprint& demo_footprint,
                                           const std::vector<LiveObject>& objects, const Observation& live, double min_similarity,
                                           const FootprintParams& params, double preferred_turn_rad) {
  ShapeLocation found;
  for (const LiveObject& o : objects) {
    if (!fitsWhereTheDemosWent(o.footprint, demo_footprint, params)) continue;
    const FootprintMatch m = compareFootprints(demo_footprint, o.footprint, params);
    if (m.similarity() >= min_similarity && (!found.object || m.similarity() > found.match.similarity())) {
      found.match = m;
      found.object = &o;
    }
  }
  if (!found.object) return std::nullopt;
  // A symmetric block fits its footprint at several turns; its printed texture (band-passed
  // grey, which a new colour or light leaves alone) tells which one the demo's is, when it
  // clearly does. Otherwise (a disc, a faint print) the turn nearest `preferred_turn_rad`: a
  // servo asking step after step then keeps one turn instead of swinging between equals.
  struct Candidate {
    cv::Matx23d A;
    double turn, zncc;
  };
  std::vector<Candidate> candidates;
  for (const double turn : found.match.equivalent_turns_rad) {
    const std::optional<cv::Matx23d> A = tableMoveInImage(demo, demo_footprint, found.object->footprint, turn, live);
    if (!A) continue;
    const bool compare = found.match.equivalent_turns_rad.size() > 1 && !demo.view.rgb.empty() && !live.rgb.empty();
    const double zncc =
        compare ? textureCorrelation(demo.view.rgb, live.rgb, affineFlow(*A, demo.mask.size()), demo.mask).value_or(-1.0) : 0.0;
    candidates.push_back({*A, turn, zncc});
  }
  if (candidates.empty()) return std::nullopt;
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.zncc > b.zncc; });
  const Candidate* pick = &candidates.front();
  const bool texture_decides = candidates.size() == 1 || (pick->zncc >= params.min_texture_zncc &&
                                                          pick->zncc - candidates[1].zncc >= params.min_texture_margin);
  if (!texture_decides)
    for (const Candidate& c : candidates)
      if (std::abs(std::remainder(c.turn - preferred_turn_rad, 2 * M_PI)) <
          std::abs(std::remainder(pick->turn - preferred_turn_rad, 2 * M_PI)))
        pick = &c;
  found.match.turn_rad = pick->turn;
  const std::optional<cv::Matx23d> chosen = pick->A;
  if (!chosen) return std::nullopt;
  ObjectLocation& loc = found.location;
  const cv::Matx23d& A = *chosen;
  loc.demo_to_live = A;
  const cv::Rect box = cv::boundingRect(demo.mask);
  const cv::Point2d c(box.x + 0.5 * box.width, box.y + 0.5 * box.height);
  loc.offset_px = cv::Point2f(static_cast<float>(A(0, 0) * c.x + A(0, 1) * c.y + A(0, 2) - c.x),
                              static_cast<float>(A(1, 0) * c.x + A(1, 1) * c.y + A(1, 2) - c.y));
  loc.turn_rad = std::atan2(A(1, 0), A(0, 0));
  return found;
}

}  // namespace servotree::servo
