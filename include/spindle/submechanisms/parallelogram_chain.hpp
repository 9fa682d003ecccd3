#pragma once
/// @file parallelogram_chain.hpp
/// @brief A chain of planar four-bar loops (HyRoDyn type "PARALLELOGRAMCHAIN": RECUPERA's
/// double-parallelogram shoulder and parallelogram wrist, book ch. 14), closed analytically.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// Planar four-bar loops in series, every revolute axis parallel, driven by one actuated crank
/// (y = u = the crank angle [rad]; m = p = 1, n = 2K + 1 for K loops).
///
/// URDF convention (the module's spanning tree, assembled at q = 0): loop k is found from an input
/// joint I whose angle is already known (the crank for the first loop, a dependent joint of an
/// earlier loop otherwise), with parent link P (the loop's ground) and child link C (its crank).
/// Two more spanning-tree joints close it: a coupler joint A hanging from C and a rocker joint D
/// hanging from P. The removed (cut) revolute joint is where a frame of A's child link and a frame
/// of D's child link coincide in the plane normal to the axes at q = 0; in a URDF this is a link
/// attached by a fixed joint to each (a "tip" link), the two tips placed at the same point. These
/// are the cut bodies of the NUMERICAL twin (two in-plane translations constrained).
///
/// Each loop is solved by circle–circle intersection (the branch of q = 0 kept), and its two
/// dependent rates by a 2×2 solve of the differentiated planar loop equation; for an exact
/// parallelogram this is the linear map q_dep = ±y.
class ParallelogramChainModule final : public Submechanism {
 public:
  /// One four-bar of the chain, in the plane of its ground link at q = 0 (module root frame).
  struct Loop {
    int input = 0;              ///< module coordinate (index into q) of the input joint I
    int coupler = 0;            ///< module coordinate of the coupler joint A
    int rocker = 0;             ///< module coordinate of the rocker joint D
    double s_input = 1.0;       ///< ±1: I's axis along (+) or against (−) the plane normal
    double s_coupler = 1.0;     ///< ±1: the same for A
    double s_rocker = 1.0;      ///< ±1: the same for D
    Eigen::Vector2d o_input;    ///< pivot of I in the plane [m]
    Eigen::Vector2d o_rocker;   ///< pivot of D in the plane [m]
    Eigen::Vector2d r_crank;    ///< A − I at q = 0 [m]
    Eigen::Vector2d r_coupler;  ///< cut point − A at q = 0 [m]
    Eigen::Vector2d r_rocker;   ///< cut point − D at q = 0 [m]
    double branch = 1.0;        ///< ±1: the side of the line A–D the cut point is on at q = 0
    double length_scale = 1.0;  ///< for relative tolerances [m]
  };

  /// Loads spec.file_path (the module URDF or a spanning tree that contains the module);
  /// `source_file` names the submechanism file in messages. Throws ModelError naming the file,
  /// the module, the joint and the reason for a joint that is not revolute, non-parallel axes, a
  /// layout that is not a chain of four-bars, a loop whose cut links do not meet at q = 0, or a
  /// loop that is singular at q = 0.
  ParallelogramChainModule(const ModuleSpec& spec, const std::string& source_file);

  std::string typeName() const override { return "PARALLELOGRAMCHAIN"; }
  /// The reference state (y = 0, q = 0) with G and G_u filled in.
  ModuleState createState() const override;
  /// q, G, g of all loops in closed form; NumericalError naming the module where a loop cannot
  /// close or is singular (coupler and rocker aligned).
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  /// The actuated joint is the independent crank: y = u.
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;
  /// The one assembly mode y = u (the loops' branches are those of q = 0).
  std::vector<VectorX> assemblyModes(ConstVectorRef u) const override;

  /// The loops in the order they are solved.
  const std::vector<Loop>& loopBranches() const { return loops_; }

 private:
  [[noreturn]] void throwAt(double y, const char* why, int loop) const;

  std::string source_;
  int i_crank_ = 0;
  std::vector<Loop> loops_;
};

/// Factory of the registry's "PARALLELOGRAMCHAIN" row.
SubmechanismPtr createParallelogramChainModule(const ModuleSpec& spec, const std::string& source_file);

}  // namespace spindle
