#include "support/synthetic_scene.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace servotree::servo::testing {

namespace {

// Lattice value noise: a hashed random value per integer lattice point, smoothly interpolated.
double latticeValue(long i, long j, std::uint32_t salt) {
  std::uint32_t h = static_cast<std::uint32_t>(i) * 73856093u ^ static_cast<std::uint32_t>(j) * 19349663u ^ salt * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 0xffffu) / 65535.0;
}

double valueNoise(double x, double y, std::uint32_t salt) {
  const double fx = std::floor(x), fy = std::floor(y);
  const long i = static_cast<long>(fx), j = static_cast<long>(fy);
  const double a = x - fx, b = y - fy;
  const double sa = a * a * (3 - 2 * a), sb = b * b * (3 - 2 * b);
  const double v00 = latticeValue(i, j, salt), v10 = latticeValue(i + 1, j, salt);
  const double v01 = latticeValue(i, j + 1, salt), v11 = latticeValue(i + 1, j + 1, salt);
  return (1 - sa) * (1 - sb) * v00 + sa * (1 - sb) * v10 + (1 - sa) * sb * v01 + sa * sb * v11;
}

// Non-periodic texture in [0, 1] with structure at 1-4 cm (x, y in metres), so that optical
// flow has something to lock on to and no shift of the texture looks like another.
double texture(double x, double y, double phase) {
  const std::uint32_t salt = static_cast<std::uint32_t>(std::lround(phase * 1000.0));
  return 0.5 * valueNoise(x / 0.04, y / 0.04, salt) + 0.3 * valueNoise(x / 0.02, y / 0.02, salt + 1) +
         0.2 * valueNoise(x / 0.01, y / 0.01, salt + 2);
}

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  int id = -1;
  Eigen::Vector3d colour = Eigen::Vector3d::Zero();
};

void hitBox(const Box& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, Hit& hit) {
  const Eigen::Isometry3d T_box_world = box.T_world_box.inverse();
  const Eigen::Vector3d o = T_box_world * origin;
  const Eigen::Vector3d d = T_box_world.linear() * dir;
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (std::abs(o[k]) > box.half_extent_m[k]) return;
      continue;
    }
    double a = (-box.half_extent_m[k] - o[k]) / d[k];
    double b = (box.half_extent_m[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 > t1 || t1 <= 0.0) return;
  const double t = t0 > 0.0 ? t0 : t1;
  if (t >= hit.t) return;
  const Eigen::Vector3d p = o + t * d;
  // Texture on the face: use the two coordinates of the face plane.
  const Eigen::Vector3d rel = p.cwiseQuotient(box.half_extent_m);
  int axis = 0;
  rel.cwiseAbs().maxCoeff(&axis);
  const double u = p[(axis + 1) % 3], v = p[(axis + 2) % 3];
  const double shade = 0.55 + 0.45 * texture(1.7 * u + 0.01 * axis, 1.7 * v, 0.5 * box.id);
  hit.t = t;
  hit.id = box.id;
  hit.colour = box.colour * shade;
}

}  // namespace

cv::Mat RenderedView::mask(int id) const {
  cv::Mat m(object_id.size(), CV_8UC1);
  for (int v = 0; v < m.rows; ++v)
    for (int u = 0; u < m.cols; ++u) m.at<std::uint8_t>(v, u) = object_id.at<int>(v, u) == id ? 255 : 0;
  return m;
}

CameraIntrinsics defaultIntrinsics(int width, int height) {
  const double f = 0.5 * width / std::tan(30.0 * M_PI / 180.0);
  return {f, f, (width - 1) / 2.0, (height - 1) / 2.0, width, height};
}

Eigen::Isometry3d cameraLookingDown(double x, double y, double height_m, double yaw_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::Vector3d(1, -1, -1).asDiagonal();
  T.translation() = Eigen::Vector3d(x, y, height_m);
  return T;
}

RenderedView render(const Scene& scene, const CameraIntrinsics& K, const Eigen::Isometry3d& T_world_cam) {
  RenderedView out;
  out.T_world_cam = T_world_cam;
  out.view.intrinsics = K;
  out.view.rgb.create(K.height, K.width, CV_8UC3);
  out.view.depth_m.create(K.height, K.width, CV_32FC1);
  out.object_id.create(K.height, K.width, CV_32SC1);
  const Eigen::Vector3d origin = T_world_cam.translation();
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d ray_cam((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);  // z = 1: t is depth
      const Eigen::Vector3d dir = T_world_cam.linear() * ray_cam;
      Hit hit;
      if (std::abs(dir.z()) > 1e-12) {
        const double t = (scene.table_z_m - origin.z()) / dir.z();
        if (t > 0.0) {
          const Eigen::Vector3d p = origin + t * dir;
          const double shade = texture(p.x(), p.y(), scene.texture_phase);
          hit.t = t;
          hit.id = 0;
          hit.colour = Eigen::Vector3d(60 + 150 * shade, 70 + 120 * shade, 80 + 100 * (1 - shade));
        }
      }
      for (const Box& box : scene.boxes) hitBox(box, origin, dir, hit);
      const bool seen = std::isfinite(hit.t);
      const Eigen::Vector3d c = hit.colour.cwiseMax(0.0).cwiseMin(255.0);
      out.view.rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(static_cast<std::uint8_t>(std::lround(c[0])),
                                                   static_cast<std::uint8_t>(std::lround(c[1])),
                                                   static_cast<std::uint8_t>(std::lround(c[2])));
      out.view.depth_m.at<float>(v, u) = seen ? static_cast<float>(hit.t) : 0.0f;
      out.object_id.at<int>(v, u) = hit.id;
    }
  return out;
}

cv::Mat groundTruthFlow(const RenderedView& a, const RenderedView& b) {
  const CameraIntrinsics& Ka = a.view.intrinsics;
  const CameraIntrinsics& Kb = b.view.intrinsics;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cv::Mat flow(Ka.height, Ka.width, CV_32FC2, cv::Scalar(nan, nan));
  const Eigen::Isometry3d T_b_a = b.T_world_cam.inverse() * a.T_world_cam;
  for (int v = 0; v < Ka.height; ++v)
    for (int u = 0; u < Ka.width; ++u) {
      const float d = a.view.depth_m.at<float>(v, u);
      if (!(d > 0.0f)) continue;
      const Eigen::Vector3d p_b = T_b_a * backProject(Ka, u, v, d);
      const auto px = project(Kb, p_b);
      if (!px || px->x() < 0 || px->y() < 0 || px->x() > Kb.width - 1 || px->y() > Kb.height - 1) continue;
      const float db = b.view.depth_m.at<float>(static_cast<int>(std::lround(px->y())), static_cast<int>(std::lround(px->x())));
      if (std::abs(db - p_b.z()) > 0.005) continue;  // occluded in b
      flow.at<cv::Vec2f>(v, u) = cv::Vec2f(static_cast<float>(px->x() - u), static_cast<float>(px->y() - v));
    }
  return flow;
}

Demonstration demoFromView(const RenderedView& v, int id, const std::string& name,
                           const Eigen::Isometry3d& T_tcp_cam, const Eigen::Isometry3d& T_base_tcp) {
  Demonstration demo;
  demo.name = name;
  demo.task = "test";
  demo.target_object = "object_" + std::to_string(id);
  demo.intrinsics = v.view.intrinsics;
  demo.T_tcp_cam = T_tcp_cam;
  DemoFrame f;
  f.T_base_tcp = T_base_tcp;
  f.keyframe = true;
  f.part = "grasp";
  f.rgb = v.view.rgb;
  f.depth_m = v.view.depth_m;
  f.mask = v.mask(id);
  demo.frames.push_back(f);
  return demo;
}

Eigen::Isometry3d testTcpCam() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.05, 0.0, 0.0);
  T.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

Scene blockScene(bool yellow, bool blue, double yellow_yaw_rad) {
  Scene scene;
  if (yellow) {
    Box b;
    b.T_world_box = Eigen::Translation3d(0.01, -0.005, 0.015) * Eigen::AngleAxisd(yellow_yaw_rad, Eigen::Vector3d::UnitZ());
    b.colour = {235, 205, 40};
    b.id = 1;
    scene.boxes.push_back(b);
  }
  if (blue) {
    Box b;
    b.T_world_box = Eigen::Translation3d(-0.07, 0.06, 0.02) * Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitZ());
    b.half_extent_m = {0.025, 0.018, 0.02};
    b.colour = {40, 90, 230};
    b.id = 2;
    scene.boxes.push_back(b);
  }
  return scene;
}

}  // namespace servotree::servo::testing
