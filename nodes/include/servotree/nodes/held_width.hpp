// Whether the fingers hold something, from the measured gripper width alone, as on a real Panda:
// an open gripper reads its full opening, fingers closed on nothing read almost zero, a block
// between them reads its width. Grasp, IsHolding and Insert decide with it, and the simulation's
// replay check judges a grasp the same way.
#pragma once

namespace servotree::nodes {

struct HeldWidth {
  double min_m = 0.004;  ///< closed on nothing reads below this
  double max_m = 0.075;  ///< open (or forced open) reads above this (the Panda opens to ~0.08)

  /// True when a width in (min_m, max_m) says something is between the fingers.
  bool holds(double gripper_width_m) const { return gripper_width_m > min_m && gripper_width_m < max_m; }
};

}  // namespace servotree::nodes
