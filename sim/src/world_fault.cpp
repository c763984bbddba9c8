// Fault injection for the recovery experiment: the seeded forced openings of the gripper while
// it holds a block (FaultSpec), decided after every physics step.
#include <stdexcept>

#include "world_impl.hpp"

namespace servotree::sim {

void World::Impl::updateFault(double t) {
  if (!close_cmd || fault_open || !fault_rng) return;
  if (fault.max_faults > 0 && faults >= fault.max_faults) return;
  if (close_start_time >= 0 && t - close_start_time > 0.25 && width() > 0.004) {
    // Something is held: decide once per grasp whether the gripper lets go.
    close_start_time = -1;
    if (fault_rng->bernoulli(fault.probability)) {
      const double delay = fault_rng->uniform(fault.min_delay_s, fault.max_delay_s);
      if (fault.window == FaultWindow::kAfterGrasp) fault_time = t + delay;
      else {
        held_tcp_z = PandaModel::forwardTcp(jointPositionsNow()).translation().z();
        fault_delay = delay;
      }
    }
  }
  if (!std::isnan(held_tcp_z) &&
      PandaModel::forwardTcp(jointPositionsNow()).translation().z() > held_tcp_z + fault.lift_off_m) {
    fault_time = t + fault_delay;  // lift-off: the carry starts now
    held_tcp_z = NAN;
  }
  if (fault_time >= 0 && t >= fault_time) {
    fault_open = true;
    fault_time = -1;
    ++faults;
    applyGripperMotors();
  }
}

void World::setFault(const FaultSpec& f) {
  if (!(f.probability >= 0 && f.probability <= 1)) throw std::invalid_argument("fault probability must be in [0, 1]");
  if (!(f.min_delay_s >= 0 && f.max_delay_s >= f.min_delay_s)) throw std::invalid_argument("fault delays must satisfy 0 <= min <= max");
  if (!(f.lift_off_m > 0)) throw std::invalid_argument("fault lift_off_m must be positive");
  impl_->fault = f;
  impl_->fault_rng = std::make_unique<Rng>(f.seed);
}
int World::faultsFired() const { return impl_->faults; }

}  // namespace servotree::sim
