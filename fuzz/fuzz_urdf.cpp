// Fuzzes the URDF loader (spindle::loadUrdfString) and its options.
//
// Input: URDF text; the last byte selects the options (bit 0 floating base, bit 1 strict, bits 2-3
// a joint order derived from a first successful load: 1 = reversed, 2 = rotated by one,
// 3 = the loaded order with a duplicate). A spindle::Error is an accepted outcome; any other
// exception, a crash, a sanitizer report or a model with non-finite numbers is a bug.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"

namespace {

void checkModel(const spindle::Model& model) {
  SPINDLE_FUZZ_EXPECT(model.nbodies >= 1);
  SPINDLE_FUZZ_EXPECT(static_cast<int>(model.parent.size()) == model.nbodies);
  SPINDLE_FUZZ_EXPECT(static_cast<int>(model.inertia.size()) == model.nbodies);
  for (int i = 0; i < model.nbodies; ++i) {
    SPINDLE_FUZZ_EXPECT(model.parent[i] < i);
    const spindle::Inertia& I = model.inertia[i];
    SPINDLE_FUZZ_EXPECT(std::isfinite(I.mass()));
    SPINDLE_FUZZ_EXPECT(I.firstMoment().allFinite());
    SPINDLE_FUZZ_EXPECT(I.inertiaOrigin().allFinite());
    SPINDLE_FUZZ_EXPECT(model.joint_placement[i].R.allFinite());
    SPINDLE_FUZZ_EXPECT(model.joint_placement[i].p.allFinite());
    SPINDLE_FUZZ_EXPECT(model.axis[i].allFinite());
  }
  for (const spindle::Frame& f : model.frames) {
    SPINDLE_FUZZ_EXPECT(f.body >= 0 && f.body < model.nbodies);
    SPINDLE_FUZZ_EXPECT(f.placement.R.allFinite() && f.placement.p.allFinite());
  }
  SPINDLE_FUZZ_EXPECT(model.neutral().size() == model.nq);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t flags = data[size - 1];
  const std::string xml(reinterpret_cast<const char*>(data), size - 1);
  spindle::UrdfOptions options;
  options.floating_base = flags & 1;
  options.strict = flags & 2;
  try {
    const spindle::Model model = spindle::loadUrdfString(xml, "fuzz.urdf", options);
    checkModel(model);
    const int order = (flags >> 2) & 3;
    if (order == 0) return 0;
    std::vector<std::string> names;
    for (int i = 1; i < model.nbodies; ++i)
      if (model.joint_type[i] != spindle::JointType::Floating || !options.floating_base || i != 1)
        names.push_back(model.joint_name[i]);
    if (names.empty()) return 0;
    if (order == 1) names.assign(names.rbegin(), names.rend());
    if (order == 2) names.push_back(names.front()), names.erase(names.begin());
    if (order == 3) names.push_back(names.back());
    options.joint_order = names;
    checkModel(spindle::loadUrdfString(xml, "fuzz.urdf", options));
  } catch (const spindle::Error&) {
    // a clean, named error: accepted
  }
  return 0;
}
