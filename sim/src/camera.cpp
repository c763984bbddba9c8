#include "servotree/sim/camera.hpp"

#include <cmath>

#include "servotree/sim/rng.hpp"

namespace servotree::sim {

Eigen::Isometry3d wristCameraPose(const CameraSpec& spec) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = spec.p_tcp_cam_m;
  T.linear() = Eigen::AngleAxisd(spec.pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return T;
}

Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(up);
  if (x.norm() < 1e-9) x = z.cross(Eigen::Vector3d::UnitX());
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // image down
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

CameraView wristView(const CameraSpec& spec, const Eigen::Isometry3d& T_base_tcp, int w, int h) {
  CameraView v;
  v.intrinsics = d435Intrinsics(w, h, spec.fx_per_width);
  // Rendered from where the camera really is; the robot reports wristCameraPose(spec).
  v.T_base_cam = T_base_tcp * wristCameraPose(spec) * spec.T_camreported_cam;
  v.near_m = spec.near_m;
  v.far_m = spec.far_m;
  v.noise = spec.image_noise;
  return v;
}

CameraView sceneView(const SceneSpec& scene, int w, int h) {
  CameraView v;
  v.intrinsics = d435Intrinsics(w, h, 0.75);
  // In front of the table, to the right of the robot, looking past the blocks at the arm.
  const Eigen::Vector3d target(0.8 * scene.box.center_m.x(), 0.3 * scene.box.center_m.y(), 0.12);
  v.T_base_cam = lookAt(target + Eigen::Vector3d(0.95, -0.80, 0.70), target);
  v.near_m = 0.05;
  v.far_m = 6.0;
  return v;
}

void applyDepthNoise(cv::Mat& depth, const robot::CameraIntrinsics& k, const DepthNoiseSpec& s, std::uint64_t seed) {
  if (!s.enabled) return;
  CV_Assert(depth.type() == CV_32FC1);
  Rng rng(seed);
  const cv::Mat clean = depth.clone();
  const double scale = s.subpixel_px / (k.fx * s.baseline_m);
  for (int r = 0; r < depth.rows; ++r) {
    float* row = depth.ptr<float>(r);
    for (int c = 0; c < depth.cols; ++c) {
      const double z = clean.at<float>(r, c);
      if (z <= 0) continue;
      bool drop = z < s.min_range_m || z > s.max_range_m || rng.bernoulli(s.dropout_probability);
      if (!drop && c + 1 < depth.cols && std::abs(clean.at<float>(r, c + 1) - z) > s.edge_step_m)
        drop = rng.bernoulli(s.edge_dropout_probability);
      row[c] = drop ? 0.0f : static_cast<float>(z + z * z * scale * rng.normal());
    }
  }
}

}  // namespace servotree::sim
