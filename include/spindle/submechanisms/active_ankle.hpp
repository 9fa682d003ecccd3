#pragma once
/// @file active_ankle.hpp
/// @brief The ACTIVE ANKLE 3-R[2-SS] = 3[R2[SS]] (book ch. 5; RECUPERA's ankle and hip), closed
/// analytically apart from its forward kinematics, which is Newton's method as in the book.

#include <array>
#include <string>

#include "spindle/error.hpp"
#include "spindle/submechanisms/active_ankle_kinematics.hpp"
#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// Three actuated cranks (revolute joints hanging from the module's base link, y = u = the crank
/// angles in spec.active order) each carry two rods on universal joints (two revolutes U1, U2 with a
/// common origin, the first on the crank); the rod end (the one frame fixed to the rod link besides
/// the link itself, e.g. a link on a fixed joint) is pinned to the platform by a spherical cut
/// joint. The platform hangs from the base through three prismatic joints and then three revolutes
/// with orthonormal, right-handed axes and coincident origins, since its centre moves a little (the
/// parasitic shift e). All geometry is read from the URDF at q = 0, where it must be assembled.
/// The workspace is where the loops close (Newton converges, no singular U or constraint Jacobian)
/// with every module joint inside its URDF position limits (if the URDF gives them): the
/// mechanism also assembles far beyond its physical range (ball-joint pivot ±25° in the book).
///
/// closure: the platform pose (R_E, e) from the six rod equations by Newton's method from the
/// previous solution (the book has no closed form; its FK reference [29] is not in the book), then
/// the chain joints from (R_E, e) and the U angles from the rod directions in closed form. G and g
/// follow from the 6×6 rod-constraint Jacobian in (ω, ė) and its 6×3 part in q̇ (fixed-size LU),
/// then the chain and U rates in closed form. u → y is the identity; rotativeInverse() is the
/// book's RIKM, the crank angles for a commanded orientation.
///
/// Assembly modes: since y = u, assemblyModes(u) is the one y = u (if the loops close there within
/// the URDF limits in some mode); the assembly modes proper are the platform poses for one u, which
/// platformPoses() enumerates (multi-start Newton, see active_ankle::forwardKinematicsAll) and
/// closureFrom() selects. closure() follows the mode continuous with the previous state.
class ActiveAnkleModule final : public Submechanism {
 public:
  /// Loads spec.file_path (the module URDF or a spanning tree containing the module);
  /// `source_file` names the submechanism file in messages. Throws ModelError (naming the URDF,
  /// the module and the reason) if the tree is not a 3-R[2-SS] as described above.
  ActiveAnkleModule(const ModuleSpec& spec, const std::string& source_file);

  std::string typeName() const override { return "3-R[2-SS]"; }
  /// The reference state y = 0 with q = 0 and a workspace holding the reference pose.
  ModuleState createState() const override;
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  /// y = u (the cranks are the actuators), then closure(u, 0).
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;
  /// The one y = u if the loops close there in some assembly mode with every joint inside its URDF
  /// limits, empty otherwise. Throws NumericalError naming the module unless u has 3 finite entries.
  std::vector<VectorX> assemblyModes(ConstVectorRef u) const override;

  /// Every assembly mode for crank angles y [rad]: all the real platform poses found from a
  /// `grid`³ seed grid (active_ankle::forwardKinematicsAll; completeness rests on the seeding),
  /// joint limits not applied, the one nearest the reference pose (q = 0) first; empty if the rods
  /// cannot hold the platform at all. Throws NumericalError naming the module for a non-finite y.
  std::vector<AnklePose> platformPoses(const Vector3& y, int grid = 12) const;
  /// closure(y, ẏ) in the assembly mode of `start` (e.g. one of platformPoses(y)): Newton starts
  /// from it, and later closures follow that mode. Throws as closure() does (e.g. a mode beyond
  /// the URDF limits), leaving the state as it was.
  void closureFrom(const AnklePose& start, ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const;

  /// The mechanism's geometry in the module's base frame, as read from the URDF.
  const ActiveAnkleGeometry& geometry() const { return geometry_; }
  /// The platform pose for crank angles y [rad], by Newton from `pose` (overwritten). Throws
  /// NumericalError naming the module outside the workspace.
  void platformPose(const Vector3& y, AnklePose& pose) const;
  /// RIKM: the crank angles y [rad] (spec.active order) that give the platform orientation R (in
  /// the base frame), and the parasitic platform origin e [m] if `e` is given. Normal working mode,
  /// ε = (1e-11 × longest rod)² on E_rgd. Throws NumericalError naming the module if R is out of
  /// reach (no RIKM solution, or a crank beyond its URDF limits).
  Vector3 rotativeInverse(const Matrix3& R, Vector3* e = nullptr) const;
  /// Platform link and base link names.
  ///@{
  const std::string& platformLink() const { return platform_link_; }
  const std::string& baseLink() const { return base_link_; }
  ///@}

  /// One rod's universal joint, resolved from the URDF at q = 0.
  struct Rod {
    Matrix3 R1;           ///< U1 joint frame in the crank link frame
    Vector3 a1;           ///< U1 axis in its joint frame
    Matrix3 R12;          ///< U2 joint frame in the U1 link frame (same origin)
    Vector3 a2;           ///< U2 axis in its joint frame
    Vector3 f;            ///< rod end in the rod (U2 child) link frame [m]
    double branch = 1.0;  ///< which of the two U solutions holds q = 0
    int i1 = -1;          ///< module coordinate (index into q) of U1
    int i2 = -1;          ///< module coordinate of U2
  };

 private:
  struct Kinematics;
  using VectorQ = Eigen::Matrix<double, 21, 1>;
  using MatrixG = Eigen::Matrix<double, 21, 3>;
  const char* solve(const Vector3& y, AnklePose& pose, Kinematics& k) const;
  VectorQ positions(const Vector3& y, const Kinematics& k) const;
  VectorQ rates(const Kinematics& k, const Vector3& qd, const Vector6& x) const;
  VectorQ bias(const Kinematics& k, const Vector3& qd) const;
  void write(const Vector3& y, const Vector3& yd, const Kinematics& k, ModuleState& s) const;
  [[noreturn]] void fail(const std::string& reason) const;

  std::string source_;
  ActiveAnkleGeometry geometry_;
  std::array<Matrix3, 3> crank_R_;  ///< crank joint frames in the base frame
  std::array<Vector3, 3> crank_a_;  ///< crank axes in their joint frames
  std::array<int, 3> crank_i_{};    ///< module coordinates of the cranks (spec.active order)
  std::array<Rod, 6> rods_;
  Matrix3 P_inv_;                   ///< inverse of the prismatic axes [P1 P2 P3] (base frame)
  Vector3 origin0_;                 ///< platform origin at q = 0 [m]
  Matrix3 R_A_;                     ///< rotation of the first chain revolute's joint frame (base frame)
  Matrix3 A_;                       ///< the three chain revolute axes [a1 a2 a3] (orthonormal, det +1)
  std::array<int, 6> chain_i_{};    ///< module coordinates of the chain joints (3 P, 3 R)
  double scale_ = 1.0;              ///< longest rod [m]
  std::array<double, 21> lower_{};  ///< URDF position limits per module coordinate (±∞ if none)
  std::array<double, 21> upper_{};  ///< (see lower_)
  std::string platform_link_, base_link_;
};

/// Factory of the registry's "3-R[2-SS]" row.
SubmechanismPtr createActiveAnkleModule(const ModuleSpec& spec, const std::string& source_file);

}  // namespace spindle
