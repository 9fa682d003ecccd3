#include "twin_checks.hpp"

#include <algorithm>

#include "../algorithms/fd.hpp"
#include "test_models.hpp"

namespace spindle::test {

namespace {

double maxAbs(const MatrixX& a) { return a.cwiseAbs().maxCoeff(); }

}  // namespace

TwinErrors compareWithNumericalTwin(const Submechanism& analytical, const NumericalModule& twin, const Sampler& sample,
                                    int samples, std::mt19937& rng) {
  ModuleState sa = analytical.createState();
  ModuleState sn = twin.createState();
  TwinErrors e;
  for (int it = 0; it < samples; ++it) {
    const VectorX y = sample(rng);
    const VectorX yd = randomVector(analytical.m(), rng);
    analytical.closure(y, yd, sa);
    twin.closure(y, yd, sn);
    e.q = std::max(e.q, maxAbs(sa.q - sn.q));
    e.G = std::max(e.G, maxAbs(sa.G - sn.G));
    e.g = std::max(e.g, maxAbs(sa.g - sn.g));
    e.residual = std::max(e.residual, maxAbs(twin.residual(sa.q)));
    e.Gu = std::max(e.Gu, maxAbs(sa.Gu - sa.G(analytical.activeIndex(), Eigen::all)));
  }
  return e;
}

DerivativeErrors compareWithFiniteDifferences(const Submechanism& module, const Sampler& sample, int samples,
                                              std::mt19937& rng, const ActuatorMaps* maps) {
  ModuleState s = module.createState();
  ModuleState t = module.createState();
  const int m = module.m();
  const VectorX zero = VectorX::Zero(m);
  DerivativeErrors e;
  for (int it = 0; it < samples; ++it) {
    const VectorX y = sample(rng);
    const VectorX yd = randomVector(m, rng);
    module.closure(y, yd, s);
    const MatrixX G = s.G;
    const VectorX g = s.g;
    for (int j = 0; j < m; ++j) {
      const VectorX fd = centralDifference([&](double h) {
        VectorX yh = y;
        yh[j] += h;
        module.closure(yh, zero, t);
        return VectorX(t.q);
      });
      e.G = std::max(e.G, maxAbs(fd - G.col(j)));
      if (maps) {
        const VectorX fd_u = centralDifference([&](double h) {
          VectorX yh = y;
          yh[j] += h;
          return maps->actuated(yh);
        });
        e.A = std::max(e.A, maxAbs(fd_u - maps->jacobian(y).col(j)));
      }
    }
    const VectorX fd_g = centralDifference([&](double h) {
      module.closure(VectorX(y + h * yd), zero, t);
      return VectorX(t.G * yd);
    });
    e.g = std::max(e.g, maxAbs(fd_g - g));
  }
  return e;
}

RoundTripErrors forwardMapRoundTrips(const Submechanism& module, const ActuatorMaps& maps, const Sampler& sample,
                                     const WarmStart& warm, int samples, std::mt19937& rng) {
  ModuleState s = module.createState();
  const VectorX zero = VectorX::Zero(module.m());
  RoundTripErrors e;
  for (int it = 0; it < samples; ++it) {
    const VectorX y = sample(rng);
    const VectorX u = maps.actuated(y);
    module.closure(warm(y, rng), zero, s);
    module.independentFromActuated(u, s);
    e.y = std::max(e.y, maxAbs(s.y - y));
    e.u = std::max(e.u, maxAbs(maps.actuated(s.y) - u));
    e.jacobian = std::max(e.jacobian, maxAbs(maps.jacobian(s.y) - s.Gu));
    e.q_active = std::max(e.q_active, maxAbs(s.q(module.activeIndex()) - u));
  }
  return e;
}

}  // namespace spindle::test
