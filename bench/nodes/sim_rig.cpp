#include "sim_rig.hpp"

#include "servotree/nodes/objects_on_table.hpp"
#include "servotree/nodes/register.hpp"
#include "servotree/nodes/select_demo.hpp"
#include "timed_flow.hpp"
#include "timed_node.hpp"

namespace servotree::bench {

SimRig::SimRig(const sim::SceneSpec& scene, servo::DemoSet pool, std::uint64_t seed, bool frame_every_step) {
  world = std::make_unique<sim::World>(scene, seed);
  sim::SimRobotOptions options;
  options.image_width_px = pool[0].demo.intrinsics.width;
  options.image_height_px = pool[0].demo.intrinsics.height;
  sim_robot = std::make_unique<sim::SimRobot>(*world, options);
  robot = std::make_unique<TimedRobot>(*sim_robot, clock, frame_every_step);

  context = std::make_shared<nodes::TaskContext>();
  context->robot = robot.get();
  context->pool = std::move(pool);
  context->flow = std::make_unique<TimedFlow>(servo::makeOpticalFlow("dis"), clock);  // run --sim's default
  context->seed = seed;
  // Servoing and selection fit through their own copies of these parameters.
  const auto charge_fit = [c = &clock](double seconds) { c->charge(ShareClock::kFitting, seconds); };
  context->sequence.servo.match.ransac.on_fit_timed = charge_fit;
  context->selection.match.ransac.on_fit_timed = charge_fit;

  factory = std::make_unique<bt::BehaviorTreeFactory>();
  nodes::registerTaskNodes(*factory, context);
  registerTimed<nodes::SelectDemo>(*factory, "SelectDemo", context, clock, ShareClock::kRanking);
  registerTimed<nodes::ObjectsOnTable>(*factory, "ObjectsOnTable", context, clock, ShareClock::kTableCheck);
}

int SimRig::settleAndCountInserted() {
  world->stepFor(1.5);
  int inserted = 0;
  for (int b = 0; b < world->blockCount(); ++b) inserted += world->blockStatus(b).inserted ? 1 : 0;
  return inserted;
}

}  // namespace servotree::bench
