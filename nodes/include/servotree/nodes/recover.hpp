// Recover: after a drop or a failed step, brings the robot back to a state from which the task
// can go on: fingers open, lifted clear, at the observation pose with a grasp demonstration
// matching the view. When none matches there it searches the table with the wrist depth
// (servo::segmentTable) and moves the camera above each block-sized cluster in turn until one
// does. Ports, the search and its measured defaults: docs/recover.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "servotree/bt/factory.hpp"
#include "servotree/nodes/task_node.hpp"
#include "servotree/servo/demo_keyframe.hpp"
#include "servotree/servo/ranking.hpp"
#include "servotree/servo/table_clusters.hpp"

namespace servotree::nodes {

/// One control period per tick: opens the fingers, lifts the TCP straight up to
/// max(lift_min_z_m, z + lift_m) (capped by the workspace), moves to the observation pose
/// (frame 0's TCP pose of the pool's first demo) and ranks the pool's grasp demos (part "grasp",
/// the context's SelectionParams) against the view. SUCCESS with `demo`, `object`, `score` when
/// the best scores at most `max_score`. Otherwise it visits the table clusters seen from the lifted
/// pose, the observation pose and every pose visited since, one after the other (at most
/// `max_clusters`, closest in colour to a candidate demo's block first), each from the observation
/// pose shifted horizontally so that the cluster shows where the demo of the closest colour
/// shows its block in its first grasp frame, and ranks again there: SUCCESS above the
/// first cluster where a demo matches, FAILURE "searched N clusters, best score X above max_score
/// Y" when none does. A cluster pose the robot refuses is skipped with a note; a refused lift or
/// observation pose, contact, a fault or TaskContext::max_ticks_per_node ticks are FAILURE.
/// Invalid ports or a pool without grasp demos throw bt::RuntimeError. Halting stops the arm.
class Recover : public TaskNode<bt::StatefulActionNode> {
 public:
  using TaskNode::TaskNode;
  static bt::PortsList providedPorts();
  static constexpr const char* kDescription =
      "Opens the fingers, lifts clear, returns to the observation pose and, when no grasp demo matches "
      "the view there, searches the table for the block with the wrist depth.";
  /// Default limit for the reprojection distance (the context's default), measured on the
  /// shipped scene from the poses Recover ranks at: a grasp demo of the block shown there scored
  /// at most 72, of a block gone or another block at least 107 (docs/recover.md).
  static constexpr double kDefaultMaxScore = 90.0;
  /// Two clusters whose centroids are closer than this (horizontally) are one object seen twice.
  static constexpr double kSameClusterM = 0.04;

 protected:
  bt::NodeStatus onStart() override;
  bt::NodeStatus onRunning() override;
  void onHalted() override;

 private:
  enum class Phase { Opening, Lifting, ToObservation, ToCluster };
  /// Where and what a candidate demo's block is in its first grasp frame.
  struct DemoLook {
    std::size_t index = 0;                     ///< in the pool
    Eigen::Vector2d ray = Eigen::Vector2d::Zero();  ///< mask centroid, normalised (x/z, y/z)
    std::optional<Eigen::Vector3d> rgb;        ///< mean colour over the mask
  };
  struct Candidate {
    servo::TableCluster cluster;
    std::string seen_from;  ///< "lift", "observation", "cluster 2"
    bool visited = false;
    std::size_t look = 0;   ///< the DemoLook it is approached for
    double colour_distance = 0.0;  ///< RGB distance to that demo's block; 0 without colour
  };

  bt::NodeStatus step();
  bt::NodeStatus afterOpening();
  bt::NodeStatus arrived();
  /// Ranks the grasp candidates against `live`; SUCCESS when the best matches, else nullopt.
  std::optional<bt::NodeStatus> rankHere(const servo::Observation& live, const std::string& where);
  /// Adds the clusters of `live` that are not already known.
  void collectClusters(const servo::Observation& live, const std::string& where);
  /// Commands the next unvisited cluster's pose, skipping refused ones; FAILURE when none is left.
  bt::NodeStatus nextCluster(const Eigen::Isometry3d& T_tcp_cam);
  bt::NodeStatus moveTo(const Eigen::Isometry3d& T_base_tcp, Phase phase);
  bt::NodeStatus failSearch();
  void note(const std::string& text);

  // Ports.
  double max_score_ = kDefaultMaxScore;
  int max_clusters_ = 6;
  servo::TableClusterParams clusters_;  ///< the search's segmentation, max_object_height_m applied
  double speed_mps_ = 0.2;
  double lift_min_z_m_ = 0.25;
  double lift_m_ = 0.08;
  servo::SelectionParams selection_;

  Phase phase_ = Phase::Opening;
  int ticks_ = 0;
  int phase_ticks_ = 0;
  Eigen::Isometry3d T_obs_ = Eigen::Isometry3d::Identity();  ///< observation TCP pose
  std::vector<DemoLook> looks_;
  std::vector<Candidate> candidates_;
  int visited_ = 0;
  double best_score_ = 0.0;
  std::string best_where_;
  std::vector<std::string> notes_;
};

/// Where a demo frame shows its foreground object: the mask centroid as a ray in the camera
/// frame, normalised (x/z, y/z). None when the mask is empty.
std::optional<Eigen::Vector2d> foregroundRay(const servo::DemoKeyframe& frame);

/// The TCP pose, `T_base_tcp_obs` shifted horizontally, from which a camera mounted at
/// `T_tcp_cam` sees the base-frame point `p_base` along `ray` (normalised camera coordinates):
/// same height and orientation, so the point shows where that ray's pixel is. None when the ray
/// does not point down to the point's height.
std::optional<Eigen::Isometry3d> poseShowingPointAlongRay(const Eigen::Isometry3d& T_base_tcp_obs,
                                                          const Eigen::Isometry3d& T_tcp_cam,
                                                          const Eigen::Vector2d& ray, const Eigen::Vector3d& p_base);

/// Registers Recover (as "Recover") bound to `context`. Throws bt::RuntimeError for a null
/// context, bt::LogicError if "Recover" is already registered.
void registerRecover(bt::BehaviorTreeFactory& factory, TaskContextPtr context);

}  // namespace servotree::nodes
