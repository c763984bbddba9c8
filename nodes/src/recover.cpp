#include "servotree/nodes/recover.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "servotree/nodes/pool_ranking.hpp"

namespace servotree::nodes {

namespace {

std::string centimetres(double value_m) { return formatShort(value_m * 100.0) + " cm"; }

// "(0.312, -0.084) m": a table position to the millimetre.
std::string at(const Eigen::Vector3d& p) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "(%.3f, %.3f) m", p.x(), p.y());
  return buffer;
}

}  // namespace

bt::PortsList Recover::providedPorts() {
  return {bt::InputPort<double>("max_score", kDefaultMaxScore,
                                "a grasp demo matches when it scores at most this (the context's distance; "
                                "the default is measured for reprojection)"),
          bt::InputPort<std::string>("objects", "", "';'-separated target objects the grasp demos must have; empty: every object"),
          bt::InputPort<int>("max_clusters", 6, "at most this many table clusters are visited"),
          bt::InputPort<double>("max_object_height_m", servo::TableClusterParams{}.max_cluster_height_m,
                                "clusters up to this high above the table are searched (default: one block; "
                                "a stack of blocks is taller)"),
          bt::InputPort<double>("lift_min_z_m", 0.25, "the lift ends at least this high (base z of the TCP)"),
          bt::InputPort<double>("lift_m", 0.08, "and at least this far above where it started"),
          bt::InputPort<double>("speed_mps", 0.20, "cap on the TCP speed of every move"),
          bt::OutputPort<std::string>("demo", "{demo}", "the grasp demo that matches the final view"),
          bt::OutputPort<std::string>("object", "{object}", "its target object"),
          bt::OutputPort<double>("score", "{score}", "its score (lower is better)"),
          bt::OutputPort<int>("clusters_visited", "{clusters_visited}", "table clusters the camera was moved above"),
          reasonPort()};
}

bt::NodeStatus Recover::onStart() {
  TaskContext& ctx = context();
  if (ctx.pool.empty()) invalid("the task context's demonstration pool is empty, so there is no observation pose");
  (void)flow();
  max_score_ = input<double>("max_score");
  if (std::isnan(max_score_)) invalid("max_score is not a number");
  max_clusters_ = input<int>("max_clusters");
  if (max_clusters_ < 0) invalid("max_clusters must be >= 0, got " + std::to_string(max_clusters_));
  clusters_ = servo::TableClusterParams{};
  clusters_.max_cluster_height_m = input<double>("max_object_height_m");
  if (!(clusters_.max_cluster_height_m > 0.0) || !std::isfinite(clusters_.max_cluster_height_m))
    invalid("max_object_height_m must be a positive number, got " + formatShort(clusters_.max_cluster_height_m));
  // The height band must hold the whole object, the top of its sides included.
  clusters_.max_height_m = std::max(clusters_.max_height_m, clusters_.max_cluster_height_m + 0.015);
  if (const std::string problem = clusters_.problem(); !problem.empty()) invalid(problem);
  lift_min_z_m_ = input<double>("lift_min_z_m");
  lift_m_ = input<double>("lift_m");
  if (!std::isfinite(lift_min_z_m_)) invalid("lift_min_z_m is not a finite number");
  if (!(lift_m_ >= 0.0) || !std::isfinite(lift_m_)) invalid("lift_m must be >= 0");
  speed_mps_ = input<double>("speed_mps");
  if (!(speed_mps_ > 0.0)) invalid("speed_mps must be positive, got " + std::to_string(speed_mps_));

  selection_ = ctx.selection;
  selection_.filter = servo::CandidateFilter{};
  selection_.filter.objects = splitList(input<std::string>("objects"));
  selection_.filter.part = "grasp";
  selection_.keep_diagnostics = false;  // scores only; flow fields and warped images are costly
  std::vector<std::size_t> demos;
  try {
    demos = servo::filterCandidates(ctx.pool, selection_.filter);
  } catch (const std::invalid_argument& e) {
    invalid(e.what());
  }

  // A grasp demo matches a view only where it shows its block about where the demo saw it (the
  // flow does not bridge a block's move across the image), so a cluster is approached so that it
  // shows at the block pixel of one demo, the one closest in colour.
  looks_.clear();
  for (const std::size_t i : demos) {
    const servo::DemoKeyframe target = ctx.pool.target(i, ctx.pool.partStart(i, "grasp").value_or(0));
    const std::optional<Eigen::Vector2d> ray = foregroundRay(target);
    if (!ray) continue;
    DemoLook look;
    look.index = i;
    look.ray = *ray;
    if (!target.view.rgb.empty()) {
      const cv::Scalar mean = cv::mean(target.view.rgb, target.mask);
      look.rgb = Eigen::Vector3d(mean[0], mean[1], mean[2]);
    }
    looks_.push_back(look);
  }
  if (looks_.empty()) invalid("no grasp demo of the pool has a foreground mask in its first grasp frame");

  T_obs_ = ctx.pool[0].first().T_base_tcp;
  ticks_ = 0;
  phase_ticks_ = 0;
  candidates_.clear();
  visited_ = 0;
  best_score_ = std::numeric_limits<double>::infinity();
  best_where_.clear();
  notes_.clear();
  output("clusters_visited", 0);
  arm().commandGripper(robot::GripperCommand::kOpen);
  phase_ = Phase::Opening;
  return step();
}

bt::NodeStatus Recover::onRunning() { return step(); }

void Recover::onHalted() { arm().halt(); }

void Recover::note(const std::string& text) {
  notes_.push_back(text);
  emitStep("recover", text, JsonObject().add("note", text));
}

bt::NodeStatus Recover::step() {
  robot::Robot& robot = arm();
  if (ticks_ >= context().max_ticks_per_node) {
    robot.halt();
    return fail("timeout after " + std::to_string(ticks_) + " control steps (" + std::to_string(visited_) +
                " clusters visited)");
  }
  const robot::MotionReport report = robot.advance();
  ++ticks_;
  ++phase_ticks_;
  if (report.state == robot::MotionState::kFault) {
    robot.halt();
    return fail(std::string("robot fault: ") + report.message);
  }
  if (phase_ == Phase::Opening) {
    // The fingers need a moment to start before "not moving" means "open".
    const bool waited = phase_ticks_ * robot.controlPeriod() >= 0.25 - 1e-9;
    if (waited && !report.gripper_moving) return afterOpening();
    if (phase_ticks_ >= context().sequence.gripper_timeout_ticks)
      return fail("the fingers did not open within " + std::to_string(phase_ticks_) + " control periods");
    return bt::NodeStatus::RUNNING;
  }
  switch (report.state) {
    case robot::MotionState::kReached: return arrived();
    case robot::MotionState::kBlocked:
      robot.halt();
      return fail("blocked by contact on the way " +
                  std::string(phase_ == Phase::Lifting ? "up" : phase_ == Phase::ToObservation ? "to the observation pose"
                                                                                                : "to a cluster") +
                  ": " + report.message);
    case robot::MotionState::kIdle: return fail("the robot dropped the motion (idle)");
    default: return bt::NodeStatus::RUNNING;
  }
}

bt::NodeStatus Recover::afterOpening() {
  robot::Robot& robot = arm();
  Eigen::Isometry3d T = robot.observe().T_base_tcp;
  const double z_m = T.translation().z();
  double lifted_m = std::max(lift_min_z_m_, z_m + lift_m_);
  const double top_m = robot.workspace().max_m.z();
  if (lifted_m > top_m) {
    note("lift capped at the workspace top z = " + formatShort(top_m) + " m (wanted " + formatShort(lifted_m) + " m)");
    lifted_m = std::max(top_m, z_m);
  }
  T.translation().z() = lifted_m;
  return moveTo(T, Phase::Lifting);
}

bt::NodeStatus Recover::moveTo(const Eigen::Isometry3d& T_base_tcp, Phase phase) {
  robot::TcpTarget target = robot::TcpTarget::fullPose(T_base_tcp);
  target.max_speed_mps = speed_mps_;
  const robot::CommandResult c = arm().commandTcp(target);
  if (!c) {
    if (phase == Phase::Lifting) return fail("lift refused: " + c.error);
    return fail("observation pose refused: " + c.error);
  }
  phase_ = phase;
  phase_ticks_ = 0;
  return bt::NodeStatus::RUNNING;
}

bt::NodeStatus Recover::arrived() {
  const servo::Observation live = arm().observe();
  switch (phase_) {
    case Phase::Lifting:
      // The lifted view looks down where the fingers were, where a dropped block lies.
      collectClusters(live, "lift");
      return moveTo(T_obs_, Phase::ToObservation);
    case Phase::ToObservation:
      if (auto done = rankHere(live, "the observation pose")) return *done;
      collectClusters(live, "observation");
      return nextCluster(live.T_tcp_cam);
    case Phase::ToCluster: {
      const std::string where = "cluster " + std::to_string(visited_);
      if (auto done = rankHere(live, where)) return *done;
      collectClusters(live, where);
      return nextCluster(live.T_tcp_cam);
    }
    case Phase::Opening: break;
  }
  return bt::NodeStatus::RUNNING;
}

std::optional<bt::NodeStatus> Recover::rankHere(const servo::Observation& live, const std::string& where) {
  TaskContext& ctx = context();
  servo::SelectionParams params = selection_;
  params.random_seed = ctx.seed;
  params.random_draw = ctx.selections;  // a check, not a selection: the draw is not advanced
  servo::Ranking ranking;
  try {
    ranking = servo::rankDemonstrations(live, ctx.pool, flow(), params);
  } catch (const std::exception& e) {
    arm().halt();
    invalid(e.what());
  }
  const servo::DistanceKind distance = params.distance;
  JsonObject json = rankingJson(ranking, ctx.pool, distance, "grasp");
  json.add("where", where).add("max_score", max_score_);
  if (ranking.best) {
    const servo::CandidateScore& best = ranking.candidates[*ranking.best];
    if (best.score < best_score_) {
      best_score_ = best.score;
      best_where_ = where + " (" + best.name + ")";
    }
    if (best.score <= max_score_) {
      emitStep("recover", "at " + where + ": " + rankingSummary(ranking, distance) + " matches", json);
      output("demo", best.name);
      output("object", ctx.pool[best.index].demo.target_object);
      output("score", best.score);
      output("clusters_visited", visited_);
      return bt::NodeStatus::SUCCESS;
    }
  }
  emitStep("recover", "at " + where + ": no grasp demo under max_score " + formatShort(max_score_) + " (best " +
                          rankingSummary(ranking, distance) + ")",
           json);
  return std::nullopt;
}

void Recover::collectClusters(const servo::Observation& live, const std::string& where) {
  servo::TableSegmentation seg;
  try {
    seg = servo::segmentTable(servo::rgbdView(live), live.T_base_tcp * live.T_tcp_cam, clusters_);
  } catch (const std::invalid_argument& e) {
    arm().halt();
    invalid(e.what());
  }
  int added = 0;
  std::string list;
  for (const servo::TableCluster& c : seg.clusters) {
    const bool known = std::any_of(candidates_.begin(), candidates_.end(), [&](const Candidate& k) {
      return (k.cluster.centroid_base.head<2>() - c.centroid_base.head<2>()).norm() < kSameClusterM;
    });
    if (known) continue;
    Candidate candidate{c, where, false, 0, 0.0};
    if (c.mean_rgb) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < looks_.size(); ++k) {
        if (!looks_[k].rgb) continue;
        const double d = (*looks_[k].rgb - *c.mean_rgb).norm();
        if (d < nearest) {
          nearest = d;
          candidate.look = k;
          candidate.colour_distance = d;
        }
      }
    }
    candidates_.push_back(candidate);
    ++added;
    list += (list.empty() ? "" : ", ") + at(c.centroid_base);
  }
  JsonObject json;
  json.add("where", where).add("clusters", static_cast<int>(seg.clusters.size())).add("new", added);
  json.add("rejected_tall", static_cast<int>(seg.rejected_tall)).add("rejected_wide", static_cast<int>(seg.rejected_wide));
  if (!seg.note.empty()) json.add("note", seg.note);
  std::string message = "table seen from " + where + ": " + std::to_string(seg.clusters.size()) + " clusters, " +
                        std::to_string(added) + " new" + (list.empty() ? "" : " at " + list);
  if (!seg.note.empty()) message += " (" + seg.note + ")";
  emitStep("recover", message, json);
}

bt::NodeStatus Recover::nextCluster(const Eigen::Isometry3d& T_tcp_cam) {
  robot::Robot& robot = arm();
  TaskContext& ctx = context();
  while (true) {
    // The cluster that looks most like a demo's block first; ties in the order they were seen.
    Candidate* next = nullptr;
    for (Candidate& c : candidates_)
      if (!c.visited && (!next || c.colour_distance < next->colour_distance)) next = &c;
    if (!next) break;
    if (visited_ >= max_clusters_) {
      note("stopped after max_clusters = " + std::to_string(max_clusters_) + " clusters");
      break;
    }
    next->visited = true;
    const Eigen::Vector3d& p = next->cluster.centroid_base;
    const DemoLook& look = looks_[next->look];
    const std::string& demo = ctx.pool[look.index].demo.name;
    const std::optional<Eigen::Isometry3d> T = poseShowingPointAlongRay(T_obs_, T_tcp_cam, look.ray, p);
    if (!T) {
      note("cluster at " + at(p) + " skipped: the observation camera does not look down at it");
      continue;
    }
    robot::TcpTarget target = robot::TcpTarget::fullPose(*T);
    target.max_speed_mps = speed_mps_;
    const robot::CommandResult result = robot.commandTcp(target);
    if (!result) {
      note("cluster at " + at(p) + " (seen from " + next->seen_from + ") skipped: the camera pose for it (as " + demo +
           " sees its block) was refused: " + result.error);
      continue;
    }
    ++visited_;
    output("clusters_visited", visited_);
    JsonObject json;
    json.add("cluster", visited_).add("x_m", p.x()).add("y_m", p.y()).add("z_m", p.z());
    json.add("points", static_cast<int>(next->cluster.point_count)).add("size_m", next->cluster.size_m());
    json.add("seen_from", next->seen_from).add("aligned_to", demo);
    if (next->cluster.mean_rgb) json.add("colour_distance", next->colour_distance);
    emitStep("recover",
             "to cluster " + std::to_string(visited_) + " at " + at(p) + " (" + std::to_string(next->cluster.point_count) +
                 " points, " + centimetres(next->cluster.size_m()) + " across, seen from " + next->seen_from +
                 "), shown where " + demo + " shows its block",
             json);
    phase_ = Phase::ToCluster;
    phase_ticks_ = 0;
    return bt::NodeStatus::RUNNING;
  }
  return failSearch();
}

bt::NodeStatus Recover::failSearch() {
  std::string reason = "searched " + std::to_string(visited_) + " clusters, best score " + formatShort(best_score_);
  if (!best_where_.empty()) reason += " at " + best_where_;
  reason += " above max_score " + formatShort(max_score_);
  if (candidates_.empty()) reason += "; no block-sized cluster seen on the table";
  for (const std::string& n : notes_) reason += "; " + n;
  return fail(reason);
}

std::optional<Eigen::Vector2d> foregroundRay(const servo::DemoKeyframe& frame) {
  if (frame.mask.empty()) return std::nullopt;
  const cv::Moments m = cv::moments(frame.mask, true);
  if (m.m00 < 1.0) return std::nullopt;
  const servo::CameraIntrinsics& K = frame.view.intrinsics;
  return Eigen::Vector2d((m.m10 / m.m00 - K.cx) / K.fx, (m.m01 / m.m00 - K.cy) / K.fy);
}

std::optional<Eigen::Isometry3d> poseShowingPointAlongRay(const Eigen::Isometry3d& T_base_tcp_obs,
                                                          const Eigen::Isometry3d& T_tcp_cam,
                                                          const Eigen::Vector2d& ray, const Eigen::Vector3d& p_base) {
  const Eigen::Isometry3d T_base_cam = T_base_tcp_obs * T_tcp_cam;
  const Eigen::Vector3d dir = T_base_cam.linear() * Eigen::Vector3d(ray.x(), ray.y(), 1.0);
  const double dz = p_base.z() - T_base_cam.translation().z();
  if (!(dir.z() < -1e-6) || !(dz < 0.0)) return std::nullopt;
  // A pure translation moves the camera and everything it sees along together, so shifting the
  // pose by (point - where the ray meets the point's height) puts the point on the ray.
  const Eigen::Vector3d hit = T_base_cam.translation() + (dz / dir.z()) * dir;
  Eigen::Isometry3d T = T_base_tcp_obs;
  T.translation().head<2>() += p_base.head<2>() - hit.head<2>();
  return T;
}

void registerRecover(bt::BehaviorTreeFactory& factory, TaskContextPtr context) {
  if (!context) throw bt::RuntimeError("registerRecover: the task context is null");
  bt::TreeNodeManifest manifest;
  manifest.type = bt::NodeType::Action;
  manifest.registration_id = "Recover";
  manifest.ports = Recover::providedPorts();
  manifest.description = Recover::kDescription;
  factory.registerBuilder(std::move(manifest), [context](const std::string& name, bt::NodeConfig config) {
    return bt::TreeNode::Ptr(new Recover(name, std::move(config), context));
  });
}

}  // namespace servotree::nodes
