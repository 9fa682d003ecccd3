#include "spindle/algorithms/crba.hpp"

#include "crba_steps.hpp"

namespace spindle {

// The composite inertias and the motion subspaces are expressed in the world frame (as Pinocchio
// does): an entry M(r, c) is then one dot product Sᵣᵀ (Y_i S_c) for every ancestor row r, where the
// body-frame recursion of the book carries the force through each ancestor's placement first. The
// world-frame composite inertia of a parent is the plain sum of its children's.
const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q) {
  detail::placeBodies(model, data, q);
  detail::fillColumns(model, data);
  return data.M;
}

}  // namespace spindle
