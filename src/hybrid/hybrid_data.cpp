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
      bias_y(VectorX::Zero(model.m)),
      Hy_factor(MatrixX::Zero(model.m, model.m)),
      rhs(VectorX::Zero(model.m)),
      tmp_p(VectorX::Zero(model.p)),
      W1(MatrixX::Zero(std::max(model.m, 6), model.m)),
      W2(MatrixX::Zero(std::max(model.m, 6), model.m)) {
  modules.reserve(model.modules.size());
  for (const SubmechanismPtr& mod : model.modules) {
    modules.push_back(mod->createState());
    const int sq = mod->p() == mod->m() ? mod->p() : mod->m();
    Gu_solve.emplace_back(MatrixX::Zero(mod->m(), mod->p()));
    Gu_work.emplace_back(MatrixX::Zero(sq, sq));
    Gu_normal.emplace_back(MatrixX::Zero(mod->m(), mod->m()));
    Gu_normal_inv.emplace_back(MatrixX::Zero(mod->m(), mod->m()));
  }
  embedding.build(model);
  projected.build(model);
}

}  // namespace spindle
