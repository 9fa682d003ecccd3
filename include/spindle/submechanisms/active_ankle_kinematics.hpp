#pragma once
/// @file active_ankle_kinematics.hpp
/// @brief The geometric algorithms of the ACTIVE ANKLE 3-R[2-SS] (book ch. 5): three-sphere
/// intersection (SPHINT, Alg. 5.4), full inverse kinematics (IKM, Alg. 5.1), relaxed inverse
/// kinematics (IKM*, Alg. 5.7), relaxed translative forward kinematics (TFKM*, Alg. 5.8), rotative
/// inverse kinematics (RIKM, Alg. 5.9) and the forward kinematics by Newton's method.
///
/// The functions work on a general three-leg geometry (crank centres and axes, crank points, EE
/// points and rod lengths); ActiveAnkleGeometry::book gives the book's layout (eqs. 5.1, 5.2), for
/// which the rod equations are the book's (5.4)–(5.9). Everything in SI (m, rad). Functions that can
/// fail return nullptr on success and otherwise a static string saying why; they allocate nothing.

#include <array>
#include <vector>

#include "spindle/spatial/types.hpp"

namespace spindle {

/// The geometry of a 3-R[2-SS] in its base frame. Leg k (0, 1, 2) is crank k with rods 2k and 2k+1.
struct ActiveAnkleGeometry {
  std::array<Vector3, 3> centre;               ///< crank centres b_k [m]
  std::array<Vector3, 3> axis;                 ///< unit crank axes (positive crank angle about it)
  std::array<Vector3, 6> crank_point;          ///< crank point c_i at q = 0 minus its crank centre b_k [m]
  std::array<Vector3, 6> ee_point;             ///< EE point e_i in the platform frame [m]
  std::array<double, 6> rod_length{};          ///< rod lengths l_i [m]
  Vector3 reference_origin = Vector3::Zero();  ///< platform origin e at q = 0 (TFKM* mode choice) [m]

  /// The book's layout (Fig. 5.5, eqs. 5.1, 5.2): EE points ±d n̂, ±d â, ±d ŝ; cranks of radius r
  /// about x̂, ŷ, ẑ with centres l k̂, l î, l ĵ; rods of length l. d, r, l in m (the book: 35, 35,
  /// 100 mm).
  static ActiveAnkleGeometry book(double d, double r, double l);
};

/// A platform pose: orientation R_E and origin e (the EE centre) in the base frame.
struct AnklePose {
  Matrix3 R = Matrix3::Identity();  ///< R_E = [ŝ n̂ â]
  Vector3 e = Vector3::Zero();      ///< EE centre [m]
};

/// Which root of TFKM*'s sphere intersection to keep.
enum class AnkleMode {
  Normal,      ///< the root nearer the reference origin (the book: ‖e‖ < d)
  UpsideDown,  ///< the other root (book Fig. 5.8)
};

/// Options and result of RIKM.
struct RotativeIkResult {
  Vector3 q = Vector3::Zero();  ///< crank angles [rad]
  Vector3 e = Vector3::Zero();  ///< parasitic EE centre [m]
  double rigidity_error = 0.0;  ///< E_rgd at (q, e) [m²]
  int updates = 0;              ///< TFKM* updates of e (the book's iterations after the 0th)
};

/// The book's algorithms (the names of the book in the comments).
namespace active_ankle {

/// SPHINT (Alg. 5.4): the intersection points p± of the spheres (m_k, r_k) by Cayley–Menger
/// determinants. Fails if the spheres do not meet (D(1234) < 0) or the centres are collinear.
const char* sphereIntersection(const std::array<Vector3, 3>& m, const Vector3& radius, Vector3& plus, Vector3& minus);

/// CCP (Alg. 5.6): crank point c_i(q) of rod i for the crank angles q [rad] [m].
Vector3 crankPoint(const ActiveAnkleGeometry& g, int rod, const Vector3& q);
/// CCP (Alg. 5.6) for all six rods: the crank points c_i(q) [m].
std::array<Vector3, 6> crankPoints(const ActiveAnkleGeometry& g, const Vector3& q);
/// CEP (Alg. 5.5): EE point e_i of rod i at the pose [m].
Vector3 eePoint(const ActiveAnkleGeometry& g, int rod, const AnklePose& pose);
/// The rod-length errors ‖e_i − c_i‖ − l_i of the six rods [m] (eq. 5.3).
Vector6 rodLengthErrors(const ActiveAnkleGeometry& g, const Vector3& q, const AnklePose& pose);
/// E_rgd = Σ (‖e_i − c_i‖ − l_i)² (eqs. 5.20, 5.21) [m²].
double rigidityError(const ActiveAnkleGeometry& g, const Vector3& q, const AnklePose& pose);

/// IKM (Alg. 5.1): the crank angles q [rad] of a pose, each leg by the sphere–circle intersections
/// of its two rods (SPHINT with the circle replaced by two spheres) and the most consistent pair,
/// q the signed angle about the crank axis. Fails if a rod cannot reach its crank circle.
const char* inverseKinematics(const ActiveAnkleGeometry& g, const AnklePose& pose, Vector3& q);

/// IKM* (Alg. 5.7): the crank angles [rad] for which both rods of each leg have equal virtual
/// length errors (eq. 5.10, E cos q + F sin q + G = 0), the root of smaller |q| (the book's "min"
/// is an argmin). Fails if E² + F² < G² for a leg.
const char* relaxedInverseKinematics(const ActiveAnkleGeometry& g, const AnklePose& pose, Vector3& q);

/// TFKM* (Alg. 5.8): the EE centre e [m] for crank angles q [rad] and orientation R, from the first
/// rod of each leg (three spheres of radius l_i for e), the root of `mode`.
const char* relaxedTranslativeForwardKinematics(const ActiveAnkleGeometry& g, const Vector3& q, const Matrix3& R,
                                                AnkleMode mode, Vector3& e);

/// RIKM (Alg. 5.9, with the loop condition corrected to "until E_rgd < ε"): from e = 0 (the
/// reference origin), alternate q = IKM*(R, e) and e = TFKM*(q, R). `tolerance` is ε on E_rgd
/// [m²] (the book's 1e-6 mm² is 1e-12 m²). Fails outside the workspace or without convergence in
/// `max_updates`.
const char* rotativeInverseKinematics(const ActiveAnkleGeometry& g, const Matrix3& R, AnkleMode mode, double tolerance,
                                      int max_updates, RotativeIkResult& out);

/// The forward kinematics q → (R_E, e) is not in the book (its reference [29]); this solves the
/// six rod equations (5.3) by Newton's method in (ω, ė) from `pose` (the previous solution),
/// overwritten with the result. Fails on a singular constraint Jacobian or without convergence.
const char* forwardKinematics(const ActiveAnkleGeometry& g, const Vector3& q, AnklePose& pose, int max_iterations = 30);

/// Every assembly mode: all the real platform poses found for crank angles q [rad] (no joint
/// limits), sorted by their distance ‖R − R_ref‖_F + ‖e − e_ref‖ / l from `reference`; empty if
/// none is found. The rod equations have no elimination in the book, so this is forwardKinematics
/// from every cell centre of a `grid`³ grid of XYZ Euler angles on (−π, π]³ (R = R_x R_y R_z), e
/// seeded by TFKM* with either root at that orientation, roots merged within 1e-8 (R entries, e / l).
/// Completeness rests on the seeding (no bound on the Newton basins): on the tests the default 12³
/// grid finds the same modes as 20³, and at (5°, 10°, 15°) the same 16 as polynomial continuation.
std::vector<AnklePose> forwardKinematicsAll(const ActiveAnkleGeometry& g, const Vector3& q, const AnklePose& reference,
                                            int grid = 12);

/// The rod constraints φ_i = ½(‖e_i − c_i‖² − l_i²) differentiated: φ̇ = J_x (ω, ė) + J_q q̇, with
/// ω the platform's angular velocity and ė the velocity of its origin (base frame).
void rodConstraintJacobians(const ActiveAnkleGeometry& g, const Vector3& q, const AnklePose& pose, Matrix6& Jx,
                            Eigen::Matrix<double, 6, 3>& Jq);

}  // namespace active_ankle

}  // namespace spindle
