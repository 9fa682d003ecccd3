// Fuzzes the submechanism-file parser (spindle::parseSubmechanismYaml, book §18.2 templates and
// HyRoDyn's form). Input: YAML text. A spindle::Error is an accepted outcome; any other
// exception, a crash, a sanitizer report, or a parsed file that breaks what the parser promises
// (finite unit-free axes, non-negative Baumgarte parameters, non-empty joint lists, disjoint
// spanning trees) is a bug.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

#include "fuzz_check.hpp"
#include "spindle/error.hpp"
#include "spindle/io/submechanism_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  try {
    const spindle::SubmechanismFile file =
        spindle::parseSubmechanismYaml(yaml, SPINDLE_MODELS_DIR "/fuzz/submechanisms.yml");
    SPINDLE_FUZZ_EXPECT(!file.modules.empty());
    std::set<std::string> tree_joints;
    for (const spindle::ModuleSpec& module : file.modules) {
      SPINDLE_FUZZ_EXPECT(!module.type.empty());
      SPINDLE_FUZZ_EXPECT(!module.spanning_tree.empty());
      SPINDLE_FUZZ_EXPECT(!module.independent.empty());
      for (const std::string& joint : module.spanning_tree) SPINDLE_FUZZ_EXPECT(tree_joints.insert(joint).second);
      for (const spindle::LoopConstraintSpec& loop : module.loop_constraints) {
        SPINDLE_FUZZ_EXPECT(!loop.axes.empty());
        for (const spindle::ConstraintAxis& axis : loop.axes) {
          SPINDLE_FUZZ_EXPECT(axis.axis.allFinite());
          SPINDLE_FUZZ_EXPECT(!axis.axis.isZero(0.0));
          SPINDLE_FUZZ_EXPECT(std::isfinite(axis.baumgarte) && axis.baumgarte >= 0.0);
        }
      }
      (void)module.label();
      (void)spindle::isSerialModuleType(module.type);
    }
  } catch (const spindle::Error&) {
    // a clean, named error: accepted
  }
  return 0;
}
