#pragma once
// The cut-joint twins of analytical modules: NumericalModules on the same spec whose loop
// constraints are the type's natural cut joints (implicit_dynamics.hpp lists them).

#include <memory>
#include <string>

#include "spindle/submechanisms/numerical.hpp"

namespace spindle::detail {

/// The twin of a 1-RRPR, 2-SPRR+1U or 2-SPU+1U module, or null for any other type. Throws
/// ModelError if the module's geometry does not fit the cut joints the twin can express.
std::shared_ptr<const NumericalModule> cutJointTwin(const Submechanism& mod, const std::string& source_file);

}  // namespace spindle::detail
