#include "servotree/servo/servo_controller.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "servotree/servo/step_limit.hpp"

namespace servotree::servo {

const char* toString(ServoStatus status) {
  switch (status) {
    case ServoStatus::Moving: return "moving";
    case ServoStatus::Converged: return "converged";
    case ServoStatus::FitFailed: return "fit failed";
    case ServoStatus::Failed: return "failed";
  }
  return "unknown";
}

KeyframeServo::KeyframeServo(DemoKeyframe target, double threshold, OpticalFlow& flow, ServoParams params)
    : target_(std::move(target)), threshold_(threshold), flow_(&flow), params_(std::move(params)) {
  if (!(threshold > 0.0)) throw std::invalid_argument("KeyframeServo: threshold must be positive");
  if (!(params_.gain > 0.0 && params_.gain <= 1.0)) throw std::invalid_argument("KeyframeServo: gain must be in (0, 1]");
  if (!(params_.max_step_m > 0.0 && params_.max_step_rad > 0.0))
    throw std::invalid_argument("KeyframeServo: max_step_m and max_step_rad must be positive");
  if (params_.step_limit < 1) throw std::invalid_argument("KeyframeServo: step_limit must be >= 1");
  if (params_.relax_factor_per_step < 1.0)
    throw std::invalid_argument("KeyframeServo: relax_factor_per_step must be >= 1");
}

void KeyframeServo::reset() {
  steps_ = 0;
  consecutive_fit_failures_ = 0;
  finished_.reset();
  finished_reason_.clear();
}

double KeyframeServo::thresholdAt(int step) const {
  const int relaxed_steps = std::max(0, step - params_.relax_after_steps);
  const double relaxed = threshold_ * std::pow(params_.relax_factor_per_step, relaxed_steps);
  return std::max(threshold_, std::min(params_.max_threshold, relaxed));
}

const Footprint* KeyframeServo::keyframeFootprint() {
  if (!keyframe_footprint_) keyframe_footprint_ = demoFootprint(target_, params_.footprint);
  return *keyframe_footprint_ ? &**keyframe_footprint_ : nullptr;
}

std::optional<ShapeLocation> KeyframeServo::locateTarget(const Observation& live) {
  const Footprint* demo = keyframeFootprint();
  if (!demo) return std::nullopt;
  const std::vector<LiveObject> only{LiveObject{TableCluster{}, *params_.target_object}};
  std::optional<ShapeLocation> where =
      locateByShape(target_, *demo, only, live, params_.target_min_similarity, params_.footprint, last_turn_rad_);
  if (where) last_turn_rad_ = where->match.turn_rad;
  return where;
}

bool KeyframeServo::keepToTarget(const Observation& live, FrameMatch& match) {
  const Footprint* demo = keyframeFootprint();
  if (!demo) return false;
  const Footprint& wanted = *params_.target_object;
  const auto onTarget = [&](const FrameMatch& m) {
    if (!m.fit) return false;
    const Eigen::Vector3d there = fittedObjectCentre(target_, live, *demo, m.fit.fit->T_dst_src);
    return (there.head<2>() - wanted.centre_base.head<2>()).norm() <= params_.target_max_offset_m;
  };
  if (onTarget(match)) return true;
  const std::optional<ShapeLocation> where = locateTarget(live);
  if (!where) return false;
  FrameMatch started = matchFrameFrom(target_, live, *flow_, where->location, params_.match);
  if (!onTarget(started)) return false;
  match = std::move(started);
  return true;
}

std::optional<Eigen::Isometry3d> KeyframeServo::shapeCorrection(const Observation& live) {
  const std::optional<ShapeLocation> where = locateTarget(live);
  if (!where) return std::nullopt;
  const Footprint& demo = *keyframeFootprint();
  // The object's move on the table, demo -> live (base frame): the turn about its centre, then
  // the shift; the table is at one height in both.
  Eigen::Isometry3d move = Eigen::Isometry3d::Identity();
  move.linear() = Eigen::AngleAxisd(where->match.turn_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Vector3d shift = params_.target_object->centre_base - move.linear() * demo.centre_base;
  shift.z() = 0.0;
  move.translation() = shift;
  // The demo's TCP pose moved with the object, as a correction in the live TCP frame.
  return live.T_base_tcp.inverse() * move * target_.T_base_tcp;
}

ServoStep KeyframeServo::step(const Observation& live) {
  ServoStep out;
  if (finished_) {
    out.status = *finished_;
    out.reason = finished_reason_;
    out.step = steps_;
    out.threshold = thresholdAt(steps_);
    return out;
  }
  out.step = ++steps_;
  out.threshold = thresholdAt(steps_);
  out.match = matchFrame(target_, live, *flow_, params_.match);
  const bool on_target = params_.target_object && keepToTarget(live, out.match);

  const auto finish = [&](ServoStatus status, const std::string& reason) {
    finished_ = status;
    finished_reason_ = reason;
    out.status = status;
    out.reason = reason;
    out.T_base_tcp_goal.reset();
  };

  std::string problem;
  bool cautious = false;  // poor geometry, but enough agreeing inliers to step towards the fit
  const FitResult& fit = out.match.fit;
  if (!fit) {
    problem = std::string("no fit (") + toString(fit.reason) + "): " + fit.message;
  } else {
    out.correction = fit.fit->T_dst_src;
    out.loss = servoLoss(out.correction, params_.loss);
    std::ostringstream poor;
    const double colour_error = params_.max_mean_colour_error > 0.0 ? *meanInlierColourError(out.match) : 0.0;
    // The shape test needs a fit good by its geometry: a poor one (few inliers, from a start far
    // from the keyframe) puts parts of the object where they are not even on the right block.
    // Poor fits are judged by their appearance alone and then only ever take a cautious step.
    const bool good_geometry = fit.fit->inlier_ratio >= params_.min_inlier_ratio &&
                               fit.fit->mean_residual_m <= params_.max_mean_residual_m;
    FitVerificationParams verify = params_.verify;
    if (!good_geometry) verify.min_shape_agreement = 0.0;
    // On the object the selection found by its shape in depth, appearance has nothing left to
    // tell: a block in another colour or light (or one of several alike) is still that object,
    // and a flow that struggles with its print from afar would only be refused for it.
    if (on_target) {
      verify.max_mapped_colour_error = 0.0;
      verify.min_zncc = -1.0;
    }
    const FitVerification verified = params_.verify_fit ? verifyFit(target_, live, out.match, verify) : FitVerification{};
    if (params_.max_mean_colour_error > 0.0 && colour_error > params_.max_mean_colour_error) {
      poor << "poor fit: inliers' mean colour error " << colour_error << " above " << params_.max_mean_colour_error;
    } else if (!verified.accepted()) {
      poor << "poor fit, not the demo's object: " << verified.problem;
    } else {
      if (fit.fit->inlier_ratio < params_.min_inlier_ratio)
        poor << "poor fit: inlier ratio " << fit.fit->inlier_ratio << " below " << params_.min_inlier_ratio;
      else if (fit.fit->mean_residual_m > params_.max_mean_residual_m)
        poor << "poor fit: mean residual " << fit.fit->mean_residual_m * 1000.0 << " mm above "
             << params_.max_mean_residual_m * 1000.0 << " mm";
      cautious = !poor.str().empty() && params_.cautious_min_inlier_ratio > 0.0 &&
                 fit.fit->inlier_ratio >= params_.cautious_min_inlier_ratio;
    }
    problem = poor.str();
  }
  // A poor fit on the way to the selected object (the flow could not follow its print from afar):
  // the object's footprint says where it is and how it is turned, enough for a cautious step.
  if (!problem.empty() && !cautious && params_.target_object)
    if (const std::optional<Eigen::Isometry3d> towards = shapeCorrection(live)) {
      out.correction = *towards;
      problem = "by the object's shape, the fit being poor: " + problem;
      cautious = true;
    }
  if (cautious) {
    // A step on this fit, never convergence: held still, the arm would see the same view and
    // compute the same poor fit again.
    if (steps_ >= params_.step_limit) {
      finish(ServoStatus::Failed, target_.label + ": step limit of " + std::to_string(params_.step_limit) +
                                      " reached, last: " + problem);
      return out;
    }
    out.T_base_tcp_goal = live.T_base_tcp * limitStep(scaleMotion(out.correction, params_.cautious_gain),
                                                      params_.max_step_m, params_.max_step_rad);
    out.reason = target_.label + ": cautious step, " + problem;
    out.status = ServoStatus::Moving;
    return out;
  }
  if (!problem.empty()) {
    ++consecutive_fit_failures_;
    out.status = ServoStatus::FitFailed;
    out.reason = target_.label + ": " + problem;
    if (consecutive_fit_failures_ >= params_.max_consecutive_fit_failures)
      finish(ServoStatus::Failed, target_.label + ": " + std::to_string(consecutive_fit_failures_) +
                                      " failed fits in a row, last: " + problem);
    else if (steps_ >= params_.step_limit)
      finish(ServoStatus::Failed, target_.label + ": step limit of " + std::to_string(params_.step_limit) +
                                      " reached, last: " + problem);
    return out;
  }
  consecutive_fit_failures_ = 0;

  // The commanded move is a limited fraction of the correction along the same screw motion.
  Eigen::Isometry3d move = out.correction;
  if (params_.gain < 1.0) move = scaleMotion(move, params_.gain);
  move = limitStep(move, params_.max_step_m, params_.max_step_rad);
  out.T_base_tcp_goal = live.T_base_tcp * move;

  if (*out.loss < out.threshold) {
    finished_ = ServoStatus::Converged;
    out.status = ServoStatus::Converged;
    return out;
  }
  if (steps_ >= params_.step_limit) {
    std::ostringstream reason;
    reason << target_.label << ": step limit of " << params_.step_limit << " reached, loss " << *out.loss
           << " above threshold " << out.threshold;
    finish(ServoStatus::Failed, reason.str());
    return out;
  }
  out.status = ServoStatus::Moving;
  return out;
}

}  // namespace servotree::servo
