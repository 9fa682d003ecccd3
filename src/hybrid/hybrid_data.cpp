#include "spindle/hybrid/hybrid_data.hpp"

#include <algorithm>

namespace spindle {

HybridData::HybridData(const HybridModel& model)
    : tree(model.tree),
      y(model.neutralY()),
      yd(VectorX::Zero(model.m)),
      ydd(VectorX::Zero(model.m)),
      q(model.tree.neutral()),
      qd(VectorX::Zero(model.n())),
      qdd(VectorX::Zero(model.n())),
      u(VectorX::Zero(model.p)),
      ud(VectorX::Zero(model.p)),
      udd(VectorX::Zero(model.p)),
      tau(VectorX::Zero(model.n())),
      tau_y(VectorX::Zero(model.m)),
      tau_u(VectorX::Zero(model.p)),
      Hy(MatrixX::Zero(model.m, model.m)),
      Hu(MatrixX::Zero(model.m, model.m)),
      MG(MatrixX::Zero(model.n(), model.m)),
      bias_y(VectorX::Zero(model.m)),
      Hy_llt(model.m),
      rhs(VectorX::Zero(model.m)),
      tmp_n(VectorX::Zero(model.n())),
      W1(MatrixX::Zero(model.m, std::max(model.m, 6))),
      W2(MatrixX::Zero(model.m, std::max(model.m, 6))) {
  modules.reserve(model.modules.size());
  for (const SubmechanismPtr& mod : model.modules) {
    modules.push_back(mod->createState());
    Gu_lu.emplace_back(mod->p());
  }
}

}  // namespace spindle
