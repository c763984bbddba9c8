// Switch2..Switch6, as BehaviorTree.CPP v4's SwitchNode<N> and its CheckStringEquality.
#include "servotree/bt/controls/switch_node.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

#include "node_helpers.hpp"

namespace servotree::bt {
namespace {

bool toInteger(std::string_view text, const EnumsTable* enums, std::int64_t& out) {
  if (enums) {
    if (auto it = enums->find(text); it != enums->end()) {
      out = it->second;
      return true;
    }
  }
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end;
}

bool toReal(std::string_view text, double& out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end;
}

}  // namespace

bool switchValuesMatch(std::string_view variable, std::string_view case_value, const EnumsTable* enums) {
  if (variable == case_value) return true;
  std::int64_t a = 0, b = 0;
  if (toInteger(variable, enums, a) && toInteger(case_value, enums, b) && a == b) return true;
  double x = 0, y = 0;
  constexpr double eps = std::numeric_limits<float>::epsilon();
  return toReal(variable, x) && toReal(case_value, y) && std::abs(x - y) <= eps;
}

SwitchNodeBase::SwitchNodeBase(std::string name, NodeConfig config, std::size_t cases)
    : ControlNode(std::move(name), std::move(config)) {
  const auto& ports = this->config().input_ports;
  for (std::size_t i = 1; i <= cases; ++i) {
    case_ports_.push_back("case_" + std::to_string(i));
    // Cases are nearly always literals: read them once rather than on every tick.
    std::optional<std::string> literal;
    if (auto it = ports.find(case_ports_.back()); it != ports.end() && !blackboardKeyOf(it->second, it->first))
      literal = it->second;
    case_literals_.push_back(std::move(literal));
  }
}

std::size_t SwitchNodeBase::matchingChild() const {
  const std::size_t default_child = case_ports_.size();
  // No value for the variable (e.g. the entry is not set yet): the default branch.
  auto variable = getInput<std::string>("variable");
  if (!variable) return default_child;
  const EnumsTable* enums = config().enums.get();
  for (std::size_t i = 0; i < case_ports_.size(); ++i) {
    if (case_literals_[i]) {
      if (switchValuesMatch(*variable, *case_literals_[i], enums)) return i;
    } else if (auto value = getInput<std::string>(case_ports_[i]); value && switchValuesMatch(*variable, *value, enums)) {
      return i;
    }
  }
  return default_child;
}

NodeStatus SwitchNodeBase::tick() {
  if (children_.size() != case_ports_.size() + 1)
    throw LogicError(describe() + ": a Switch" + std::to_string(case_ports_.size()) + " must have " +
                     std::to_string(case_ports_.size() + 1) + " children (one per case and the default), it has " +
                     std::to_string(children_.size()));

  const std::size_t match = matchingChild();
  // The case changed while another branch was running: stop that branch.
  if (running_child_ != -1 && std::size_t(running_child_) != match) haltChild(std::size_t(running_child_));

  const NodeStatus status = children_[match]->executeTick();
  if (status == NodeStatus::SKIPPED) {
    running_child_ = -1;
  } else if (status == NodeStatus::RUNNING) {
    running_child_ = int(match);
  } else {
    resetChildren();
    running_child_ = -1;
  }
  return status;
}

void SwitchNodeBase::halt() {
  running_child_ = -1;
  ControlNode::halt();
}

}  // namespace servotree::bt
