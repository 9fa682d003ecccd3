#include "spindle/hybrid/forward_dynamics.hpp"

#include "spindle/error.hpp"
#include "spindle/hybrid/constraint_embedding.hpp"
#include "spindle/hybrid/implicit_dynamics.hpp"

namespace spindle {

const std::vector<std::string>& forwardDynamicsMethodNames() {
  static const std::vector<std::string> names{"auto", "direct", "embedding", "implicit"};
  return names;
}

std::string forwardDynamicsMethodName(ForwardDynamicsMethod method) {
  return forwardDynamicsMethodNames()[static_cast<std::size_t>(method)];
}

ForwardDynamicsMethod parseForwardDynamicsMethod(const std::string& name) {
  const auto& names = forwardDynamicsMethodNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<ForwardDynamicsMethod>(i);
  }
  std::string valid;
  for (const std::string& n : names) valid += (valid.empty() ? "" : ", ") + n;
  throw Error("", "forward-dynamics method", "unknown method '" + name + "' (valid: " + valid + ")");
}

ForwardDynamicsMethod automaticForwardDynamicsMethod(const HybridModel& model) {
  return model.m < kEmbeddingFromDof ? ForwardDynamicsMethod::Direct : ForwardDynamicsMethod::Embedding;
}

ForwardDynamicsMethod resolveForwardDynamicsMethod(const HybridModel& model, ForwardDynamicsMethod method) {
  return method == ForwardDynamicsMethod::Automatic ? automaticForwardDynamicsMethod(model) : method;
}

void forwardDynamics(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                     ConstVectorRef tau_u, ForwardDynamicsMethod method, const ExternalForces* f_ext) {
  switch (resolveForwardDynamicsMethod(model, method)) {
    case ForwardDynamicsMethod::Embedding: forwardDynamicsEmbedding(model, data, y, yd, tau_u, f_ext); return;
    case ForwardDynamicsMethod::Implicit: forwardDynamicsImplicit(model, data, y, yd, tau_u, f_ext); return;
    case ForwardDynamicsMethod::Automatic:  // resolved above
    case ForwardDynamicsMethod::Direct: break;
  }
  forwardDynamics(model, data, y, yd, tau_u, f_ext);
}

void forwardDynamicsIndependent(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                                ConstVectorRef tau_y, ForwardDynamicsMethod method, const ExternalForces* f_ext) {
  switch (resolveForwardDynamicsMethod(model, method)) {
    case ForwardDynamicsMethod::Embedding:
      forwardDynamicsEmbeddingIndependent(model, data, y, yd, tau_y, f_ext);
      return;
    case ForwardDynamicsMethod::Implicit: forwardDynamicsImplicitIndependent(model, data, y, yd, tau_y, f_ext); return;
    case ForwardDynamicsMethod::Automatic:
    case ForwardDynamicsMethod::Direct: break;
  }
  forwardDynamicsIndependent(model, data, y, yd, tau_y, f_ext);
}

}  // namespace spindle
