// Switch2..Switch6: a switch statement. The `variable` port is compared with case_1..case_N
// and the child of the first matching case is ticked; the last child is the default.
//   <Switch3 variable="{colour}" case_1="RED" case_2="42" case_3="1.5"> A B C Default </Switch3>
// Values match as text, as integers (enum names registered with the factory count as their
// value) or as reals (within float epsilon), as in BehaviorTree.CPP.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "servotree/bt/control_node.hpp"

namespace servotree::bt {

/// True if the two port values are the same text, the same integer or the same real number.
/// Unlike BehaviorTree.CPP, a number must be the whole text ("1.5" is not the integer 1).
bool switchValuesMatch(std::string_view variable, std::string_view case_value, const EnumsTable* enums);

/// The logic of every SwitchN; use SwitchNode<N>.
class SwitchNodeBase : public ControlNode {
 protected:
  SwitchNodeBase(std::string name, NodeConfig config, std::size_t cases);
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t matchingChild() const;

  std::vector<std::string> case_ports_;                 // "case_1", ...
  std::vector<std::optional<std::string>> case_literals_;  // a case's text, unless it is a {key}
  int running_child_ = -1;
};

template <std::size_t NUM_CASES>
class SwitchNode : public SwitchNodeBase {
 public:
  SwitchNode(std::string name, NodeConfig config) : SwitchNodeBase(std::move(name), std::move(config), NUM_CASES) {}

  /// One child per case, then the default.
  static constexpr std::pair<int, int> childrenRange() { return {NUM_CASES + 1, NUM_CASES + 1}; }

  static PortsList providedPorts() {
    PortsList ports;
    ports.insert(InputPort<std::string>("variable"));
    for (std::size_t i = 1; i <= NUM_CASES; ++i) ports.insert(InputPort<std::string>("case_" + std::to_string(i)));
    return ports;
  }
};

}  // namespace servotree::bt
