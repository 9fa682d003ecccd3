// Fuzzes the SMURF reader (spindle::parseSmurfYaml). Input: the SMURF file's YAML text, read as
// if it were models/dfki-hyrodyn/robot/leg/smurf/fuzz.smurf, so that the relative paths of the
// bundled leg (../urdf/leg.urdf, ../urdf/submechanisms.yml) resolve to real files. The listed
// files are only checked for existence (and YAML files for a `submechanisms` key), never written.
// A spindle::Error is an accepted outcome; anything else is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "spindle/error.hpp"
#include "spindle/io/submechanism_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  try {
    const spindle::SmurfFile smurf =
        spindle::parseSmurfYaml(yaml, SPINDLE_MODELS_DIR "/dfki-hyrodyn/robot/leg/smurf/fuzz.smurf");
    SPINDLE_FUZZ_EXPECT(!smurf.urdf.empty());
    SPINDLE_FUZZ_EXPECT(!smurf.submechanisms.empty());
  } catch (const spindle::Error&) {
    // a clean, named error: accepted
  }
  return 0;
}
