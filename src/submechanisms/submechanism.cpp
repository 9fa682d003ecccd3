#include "spindle/submechanisms/submechanism.hpp"

#include "spindle/error.hpp"

namespace spindle {

ModuleState Submechanism::createState() const {
  ModuleState s;
  s.y = VectorX::Zero(nqy_);
  s.yd = VectorX::Zero(m_);
  s.q = VectorX::Zero(nq_);
  s.G = MatrixX::Zero(n_, m_);
  s.g = VectorX::Zero(n_);
  s.Gu = MatrixX::Zero(p(), m_);
  return s;
}

std::vector<VectorX> Submechanism::assemblyModes(ConstVectorRef /*u*/) const {
  throw ModelError(spec_.file_path, "module '" + spec_.label() + "'",
                   "a " + typeName() +
                       " module does not enumerate its assembly modes; independentFromActuated finds the one "
                       "continuous with the previous state");
}

void Submechanism::updateActuatorJacobian(ModuleState& s) const {
  for (int r = 0; r < p(); ++r) s.Gu.row(r) = s.G.row(active_index_[r]);
}

}  // namespace spindle
