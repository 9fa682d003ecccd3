#pragma once
// The position and velocity loop closure shared by the hybrid algorithms (algorithms.cpp) and the
// constraint embedding: checks the sizes of y and ẏ, closes every module (γ, G, g into
// data.modules) and writes q, y and ẏ into data.

#include "spindle/hybrid/hybrid_data.hpp"
#include "spindle/hybrid/hybrid_model.hpp"

namespace spindle::detail {

void closeLoops(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd);

}  // namespace spindle::detail
