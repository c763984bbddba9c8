// Splits the wall time of a simulated episode into its parts (physics, rendering, flow, fitting,
// ranking, ...) from timers placed around the real parts (timed_robot.hpp, timed_flow.hpp,
// timed_node.hpp and the fit hook RansacParams::on_fit_timed). Times are exclusive: a part
// timed inside another (the flow inside a SelectDemo tick) is taken out of the outer one, so the
// shares add up to the episode without counting anything twice.
#pragma once

#include <array>
#include <chrono>

namespace servotree::bench {

class ShareClock {
 public:
  enum Share : int {
    kPhysics,     ///< Robot::advance(): the Bullet steps of one control period with the arm's IK and motors
    kRendering,   ///< Robot::observe(): the wrist camera's RGB-D render and read-back
    kCommands,    ///< Robot::commandTcp/commandGripper/halt: the IK check of each goal
    kFlow,        ///< every optical-flow computation (servoing, consistency check, selection)
    kFitting,     ///< every RANSAC rigid fit
    kRanking,     ///< SelectDemo's ticks, less the rendering, flow and fits inside them
    kTableCheck,  ///< ObjectsOnTable's ticks (PCL table plane and clusters), less their rendering
    kShareCount,
  };
  static const char* name(Share share);

  /// Times `share` while it lives; scopes nest (the innermost open one is charged).
  class Scope {
   public:
    Scope(ShareClock& clock, Share share);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    friend class ShareClock;  // charge() adds to the open scope's inner time
    ShareClock& clock_;
    Share share_;
    Scope* outer_;
    std::chrono::steady_clock::time_point start_;
    double inner_s_ = 0.0;  // time of the scopes and charges inside this one
  };

  /// Time measured elsewhere (the fit hook reports a duration after the fact) inside the
  /// innermost open scope, which it is taken out of.
  void charge(Share share, double seconds);

  /// Seconds of `share` alone, and including what was timed inside it.
  double exclusiveSeconds(Share share) const { return exclusive_s_[share]; }
  double inclusiveSeconds(Share share) const { return inclusive_s_[share]; }
  /// Sum of the exclusive times of every share.
  double timedSeconds() const;
  void reset();

 private:
  Scope* open_ = nullptr;
  std::array<double, kShareCount> exclusive_s_{};
  std::array<double, kShareCount> inclusive_s_{};
};

}  // namespace servotree::bench
