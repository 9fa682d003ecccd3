#pragma once
// Bundled models the CLI tests run on.

#include <string>

#include "test_models.hpp"

namespace spindle::test {

inline std::string kukaUrdf() { return modelPath("arc-opt-wbc/models/kuka/urdf/kuka_iiwa.urdf"); }
inline std::string rh5LegUrdf() { return modelPath("arc-opt-wbc/models/rh5/urdf/rh5_single_leg_hybrid.urdf"); }
/// Has an indefinite rotational inertia on LLAnkle_E11_Link (and more implausible links).
inline std::string hyrodynLegUrdf() { return modelPath("dfki-hyrodyn/robot/leg/urdf/leg.urdf"); }

}  // namespace spindle::test
