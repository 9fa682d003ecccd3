#pragma once
// The checks every analytical module test runs against independent methods: the NUMERICAL twin
// on the same URDF, fourth-order finite differences, and round trips through the forward map.
// Each returns the measured maxima; the tests assert them against their own tolerances.

#include <functional>
#include <random>

#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/submechanism.hpp"

namespace spindle::test {

/// Draws a configuration y from the generator.
using Sampler = std::function<VectorX(std::mt19937&)>;

/// A module's typed actuator maps, as VectorX: u(y) and A(y) = ∂u/∂y.
struct ActuatorMaps {
  std::function<VectorX(const VectorX&)> actuated;
  std::function<MatrixX(const VectorX&)> jacobian;
};

/// Maxima over the samples of the analytical module minus its NUMERICAL twin.
struct TwinErrors {
  double q = 0.0;         ///< |Δq|
  double G = 0.0;         ///< |ΔG|
  double g = 0.0;         ///< |Δg|
  double residual = 0.0;  ///< the twin's constraint residual at the analytical q
  double Gu = 0.0;        ///< |G_u − G(active rows)| of the analytical state
};

/// Closes both modules at `samples` configurations y = sample(rng) with ẏ random in [−1, 1].
TwinErrors compareWithNumericalTwin(const Submechanism& analytical, const NumericalModule& twin, const Sampler& sample,
                                    int samples, std::mt19937& rng);

/// Maxima over the samples of the closure's derivatives minus central differences.
struct DerivativeErrors {
  double G = 0.0;  ///< |G − ∂γ/∂y|
  double g = 0.0;  ///< |g − d(G ẏ)/dt at ÿ = 0|
  double A = 0.0;  ///< |A − ∂u/∂y| (0 without actuator maps)
};

/// At `samples` configurations y = sample(rng) with ẏ random in [−1, 1]; the actuator Jacobian
/// too if `maps` is not null.
DerivativeErrors compareWithFiniteDifferences(const Submechanism& module, const Sampler& sample, int samples,
                                              std::mt19937& rng, const ActuatorMaps* maps = nullptr);

/// The configuration a forward-map solve starts from, near the solution y (the previous state).
using WarmStart = std::function<VectorX(const VectorX& y, std::mt19937&)>;

/// Maxima over the round trips u = u(y) → y' (the forward map from warm(y, rng)) → u(y').
struct RoundTripErrors {
  double y = 0.0;         ///< |y' − y|
  double u = 0.0;         ///< |u(y') − u|
  double jacobian = 0.0;  ///< |A(y') − G_u| of the state
  double q_active = 0.0;  ///< |q(active) − u| of the state
};

/// `samples` round trips at y = sample(rng), each warm-started from warm(y, rng).
RoundTripErrors forwardMapRoundTrips(const Submechanism& module, const ActuatorMaps& maps, const Sampler& sample,
                                     const WarmStart& warm, int samples, std::mt19937& rng);

}  // namespace spindle::test
