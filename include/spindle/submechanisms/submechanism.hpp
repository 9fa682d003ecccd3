#pragma once
/// @file submechanism.hpp
/// @brief The interface every module of a series-parallel hybrid robot implements (the book's
/// `ExplicitLoopConstraintSet`, chapter 7): the loop-closure function and its derivatives, and the
/// maps between actuated and independent joints.

#include <memory>
#include <string>
#include <vector>

#include "spindle/io/submechanism_file.hpp"
#include "spindle/spatial/types.hpp"

namespace spindle {

using ConstVectorRef = const Eigen::Ref<const VectorX>&;

/// Per-module workspace of a solver (Newton matrices, warm starts). Created once per HybridData.
struct ModuleWorkspace {
  ModuleWorkspace() = default;
  virtual ~ModuleWorkspace() = default;

 protected:
  /// Copies and moves only through the concrete workspace type (no slicing through the base).
  ///@{
  ModuleWorkspace(const ModuleWorkspace&) = default;
  ModuleWorkspace(ModuleWorkspace&&) = default;
  ModuleWorkspace& operator=(const ModuleWorkspace&) = default;
  ModuleWorkspace& operator=(ModuleWorkspace&&) = default;
  ///@}
};

/// The state of one module, owned by HybridData (one per thread). Sized once; algorithms write
/// into it without allocating.
struct ModuleState {
  VectorX y;   ///< independent positions (size nqy) [rad, m]
  VectorX yd;  ///< zeros of the size of ẏ (m), for closures at rest without allocating
  VectorX q;   ///< spanning-tree positions of the module, in its joint order (size nq) [rad, m]
  MatrixX G;   ///< ∂q/∂y, n×m (loop-closure Jacobian, book eq. 7.17)
  VectorX g;   ///< Ġ ẏ, size n (bias acceleration, q̈ = G ÿ + g) [rad/s², m/s²]
  MatrixX Gu;  ///< Q G, p×m: u̇ = G_u ẏ
  std::unique_ptr<ModuleWorkspace> work;  ///< the module's solver workspace (null if it needs none)
};

/// One module of the spanning tree. Modules are immutable after construction and shared between
/// threads; everything that changes lives in ModuleState.
///
/// Coordinates: the module's spanning-tree joints are the ones of `spec().spanning_tree`, in that
/// order; q has nq entries and n velocity coordinates (nq = n except for a free flyer). y has nqy
/// positions and m velocities. u (actuated joints) has p entries and is always a selection of q
/// (u = Q q, `activeIndex()`).
class Submechanism {
 public:
  virtual ~Submechanism() = default;

  /// The module's entry of the submechanism file (names, joint lists).
  const ModuleSpec& spec() const { return spec_; }
  /// Number of spanning-tree position coordinates q of the module.
  int nq() const { return nq_; }
  /// Number of spanning-tree velocity coordinates (DOF of the module's tree joints).
  int n() const { return n_; }
  /// Number of independent position coordinates y.
  int nqy() const { return nqy_; }
  /// Number of independent velocity coordinates (the module's DOF).
  int m() const { return m_; }
  /// Number of actuated joints.
  int p() const { return static_cast<int>(active_index_.size()); }
  /// Number of independent closed loops (book Table 18.1 column c).
  int loops() const { return loops_; }
  /// True for the identity closure (serial chains and the free flyer).
  virtual bool isSerial() const { return false; }
  /// Canonical type name (e.g. "1-RRPR", "2-SPRR+1U", "NUMERICAL", "serial", "free-flyer").
  virtual std::string typeName() const = 0;

  /// Remarks about how the module was built (for HybridModel::warnings).
  virtual std::vector<std::string> notes() const { return {}; }

  /// Indices into the module's velocity coordinates of the actuated joints (rows of Q).
  const std::vector<int>& activeIndex() const { return active_index_; }

  /// A ModuleState sized for this module, with y at the module's reference configuration (the
  /// configuration of its URDF at q = 0) and the solver workspace.
  virtual ModuleState createState() const;

  /// Loop closure: q = γ(y), G = ∂γ/∂y and g = Ġ ẏ, written into s.q, s.G, s.g (and s.Gu), all in
  /// module coordinates (the order of spec().spanning_tree) [rad, m; g in rad/s², m/s²]. y has
  /// nqy entries, yd (ẏ) m.
  /// s.y is set to y. Throws NumericalError if y is outside the module's workspace (no assembly),
  /// or if a numerical solve does not converge; the state stays usable for the next call.
  virtual void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const = 0;

  /// Forward kinematics of the parallel mechanism: the independent positions y that give the
  /// actuator positions u (size p) [m or rad]. Picks the assembly mode continuous with s.y (the previous
  /// solution) and writes it into s.y, then runs closure(s.y, 0) so s.q, s.G, s.Gu are current.
  /// Throws NumericalError if u is outside the workspace.
  virtual void independentFromActuated(ConstVectorRef u, ModuleState& s) const = 0;

  /// Every assembly mode: all real solutions y (nqy entries each) of the forward kinematics for the
  /// actuator values u (size p) [m or rad], the one nearest the reference configuration y = 0
  /// first; empty if u is outside the workspace. Types that cannot enumerate them (NUMERICAL,
  /// TRANSMISSION with a singular coupling, the free flyer) throw ModelError naming the module:
  /// their independentFromActuated finds the one continuous with the previous state.
  virtual std::vector<VectorX> assemblyModes(ConstVectorRef u) const;

 protected:
  /// For implementations: the sizes nq, n, nqy, m, the number of loops and the module coordinates
  /// (indices into q) of the actuated joints, in spec.active order.
  Submechanism(ModuleSpec spec, int nq, int n, int nqy, int m, int loops, std::vector<int> active_index)
      : spec_(std::move(spec)),
        nq_(nq),
        n_(n),
        nqy_(nqy),
        m_(m),
        loops_(loops),
        active_index_(std::move(active_index)) {}
  /// Copies and moves only through the concrete module type (no slicing through the base).
  ///@{
  Submechanism(const Submechanism&) = default;
  Submechanism(Submechanism&&) = default;
  Submechanism& operator=(const Submechanism&) = default;
  Submechanism& operator=(Submechanism&&) = default;
  ///@}

  /// Fills s.Gu = Q s.G from s.G.
  void updateActuatorJacobian(ModuleState& s) const;

 private:
  ModuleSpec spec_;
  int nq_, n_, nqy_, m_, loops_;
  std::vector<int> active_index_;
};

/// A module as HybridModel holds it: immutable, shared between models and threads.
using SubmechanismPtr = std::shared_ptr<const Submechanism>;

}  // namespace spindle
