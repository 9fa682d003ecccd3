#pragma once
// `spindle info` for hybrid robots: the module table of book Table 18.1.

#include <ostream>

#include "spindle/hybrid/hybrid_model.hpp"

namespace spindle::cli {

void printHybridInfoText(const HybridModel& model, std::ostream& out);
void printHybridInfoJson(const HybridModel& model, std::ostream& out);

}  // namespace spindle::cli
