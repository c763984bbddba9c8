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
  if (!(params_.reversal_gain_factor > 0.0 && params_.reversal_gain_factor <= 1.0) ||
      !(params_.min_gain_share > 0.0 && params_.min_gain_share <= 1.0))
    throw std::invalid_argument("KeyframeServo: reversal_gain_factor and min_gain_share must be in (0, 1]");
  if (params_.relax_factor_per_step < 1.0)
    throw std::invalid_argument("KeyframeServo: relax_factor_per_step must be >= 1");
}

void KeyframeServo::reset() {
  steps_ = 0;
  consecutive_fit_failures_ = 0;
  finished_.reset();
  finished_reason_.clear();
  last_correction_.reset();
  damping_ = 1.0;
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

bool KeyframeServo::fitOnTarget(const Observation& live, const FrameMatch& match) {
  const Footprint* demo = keyframeFootprint();
  if (!demo || !match.fit) return false;
  const Eigen::Vector3d there = fittedObjectCentre(target_, live, *demo, match.fit.fit->T_dst_src);
  return (there.head<2>() - params_.target_object->centre_base.head<2>()).norm() <= params_.target_max_offset_m;
}

bool KeyframeServo::shapeCorrects(const FrameMatch& grey, const FrameMatch& shape) const {
  const Eigen::Isometry3d d = grey.fit.fit->T_dst_src.inverse() * shape.fit.fit->T_dst_src;
  const double apart_m = d.translation().norm();
  return Eigen::AngleAxisd(d.linear()).angle() <= params_.geometry_agreement_rad &&
         apart_m > params_.geometry_agreement_m && apart_m <= params_.geometry_max_correction_m;
}

bool KeyframeServo::keepToTarget(const Observation& live, FrameMatch& match) {
  if (!keyframeFootprint()) return false;
  if (fitOnTarget(live, match)) return true;
  const std::optional<ShapeLocation> where = locateTarget(live);
  if (!where) return false;
  FrameMatch started = matchFrameFrom(target_, live, *flow_, where->location, params_.match);
  if (!fitOnTarget(live, started)) return false;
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

std::string KeyframeServo::judge(const Observation& live, const FrameMatch& match, bool on_target, bool appearance,
                                 bool& cautious) const {
  cautious = false;
  const FitResult& fit = match.fit;
  if (!fit) return std::string("no fit (") + toString(fit.reason) + "): " + fit.message;
  std::ostringstream poor;
  const double colour_error = appearance && params_.max_mean_colour_error > 0.0 ? *meanInlierColourError(match) : 0.0;
  // The shape test needs a fit good by its geometry: a poor one (few inliers, from a start far
  // from the keyframe) puts parts of the object where they are not even on the right block.
  // Poor fits are judged by their appearance alone and then only ever take a cautious step.
  const bool good_geometry =
      fit.fit->inlier_ratio >= params_.min_inlier_ratio && fit.fit->mean_residual_m <= params_.max_mean_residual_m;
  FitVerificationParams verify = params_.verify;
  if (!good_geometry) verify.min_shape_agreement = 0.0;
  // On the object the selection found by its shape in depth, appearance has nothing left to
  // tell: a block in another colour or light (or one of several alike) is still that object,
  // and a flow that struggles with its print from afar would only be refused for it. A match
  // made on the geometry alone is judged by its geometry alone.
  if (on_target || !appearance) {
    verify.max_mapped_colour_error = 0.0;
    verify.min_zncc = -1.0;
  }
  const FitVerification verified = params_.verify_fit ? verifyFit(target_, live, match, verify) : FitVerification{};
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
  return poor.str();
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

  const auto finish = [&](ServoStatus status, const std::string& reason) {
    finished_ = status;
    finished_reason_ = reason;
    out.status = status;
    out.reason = reason;
    out.T_base_tcp_goal.reset();
  };

  bool cautious = false;  // poor geometry, but enough agreeing inliers to step towards the fit
  out.match = matchFrame(target_, live, *flow_, params_.match);
  const bool on_target = params_.target_object && keepToTarget(live, out.match);
  std::string problem = judge(live, out.match, on_target, true, cautious);
  // The shape of the scene in depth as well: another light turns a block's shading and moves
  // the hand's shadow over it, a new colour or print changes the grey image, and the flow on
  // it then follows neither, while the shape is the demo's. The grey image's fit is kept when
  // the shape's agrees with it (it is the more precise on a print); the shape's is taken when
  // the grey image gives no good fit or one the shape contradicts.
  if (params_.match_geometry) {
    FrameMatch by_shape = matchFrameByGeometry(target_, live, *flow_, params_.match);
    bool shape_cautious = false;
    const bool shape_good = (!params_.target_object || fitOnTarget(live, by_shape)) &&
                            judge(live, by_shape, false, false, shape_cautious).empty() && !shape_cautious;
    const bool grey_good = problem.empty() && !cautious;
    if (shape_good && (!grey_good || shapeCorrects(out.match, by_shape))) {
      out.match = std::move(by_shape);
      out.by_geometry = true;
      problem.clear();
      cautious = false;
    }
  }
  if (out.match.fit) {
    out.correction = out.match.fit.fit->T_dst_src;
    out.loss = servoLoss(out.correction, params_.loss);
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
  // A correction that points back against the last one (by more than half a millimetre) means
  // the last move overshot: near some keyframes the fit swings between two readings a few
  // millimetres apart, and at full gain the arm then swings with it until the step limit.
  // Each reversal shrinks the gain (ServoParams::reversal_gain_factor, down to min_gain_share).
  Eigen::Isometry3d move = out.correction;
  if (last_correction_ && last_correction_->translation().dot(out.correction.translation()) < 0.0 &&
      out.correction.translation().norm() > 0.0005)
    damping_ = std::max(params_.min_gain_share, damping_ * params_.reversal_gain_factor);
  last_correction_ = out.correction;
  const double gain = params_.gain * damping_;
  if (gain < 1.0) move = scaleMotion(move, gain);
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
