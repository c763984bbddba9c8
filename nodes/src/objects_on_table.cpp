#include "servotree/nodes/objects_on_table.hpp"

#include "servotree/servo/table_clusters.hpp"

namespace servotree::nodes {

bt::PortsList ObjectsOnTable::providedPorts() {
  return {bt::InputPort<int>("min_count", 1, "how many objects must be seen for SUCCESS"),
          bt::OutputPort<int>("count", "{objects_on_table}", "block-sized objects seen on the table"), reasonPort()};
}

bt::NodeStatus ObjectsOnTable::tick() {
  const int min_count = input<int>("min_count");
  if (min_count < 1) invalid("min_count must be at least 1, got " + std::to_string(min_count));
  const robot::Observation o = arm().observe();
  const servo::TableSegmentation seen = servo::segmentTable(servo::rgbdView(o), o.T_base_tcp * o.T_tcp_cam, {});
  const int count = static_cast<int>(seen.clusters.size());
  output("count", count);
  JsonObject json;
  json.add("count", count);
  if (count >= min_count) {
    emitStep("check", std::to_string(count) + " object(s) on the table", json);
    return bt::NodeStatus::SUCCESS;
  }
  return fail(std::to_string(count) + " object(s) on the table, need " + std::to_string(min_count) +
              (seen.note.empty() ? "" : " (" + seen.note + ")"));
}

}  // namespace servotree::nodes
