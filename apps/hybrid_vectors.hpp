#pragma once
// The named vectors of the hybrid commands (y, yd, ..., tau_u): their coordinate names, sizes and
// where HybridData keeps them. One key names a vector everywhere: the JSON key, the CSV column
// prefix ("y_LLKnee") and the table column.

#include <string>
#include <vector>

#include "spindle/hybrid/hybrid_data.hpp"

namespace spindle::cli {

/// The three coordinate sets of a hybrid robot (book §7.3).
enum class CoordinateSet { Independent, Tree, Actuated };

/// What a key denotes. Positions (y, q) of a free flyer have 7 entries per 6 velocities.
struct VectorKind {
  CoordinateSet set;
  bool position;
};

/// The kind of a key: y yd ydd tau_y (independent), q qd qdd tau (tree), u ud udd tau_u
/// (actuated). Throws std::logic_error for another key (a bug in a command).
VectorKind vectorKind(const std::string& key);

/// Coordinate names of a hybrid model, computed once.
struct HybridNames {
  explicit HybridNames(const HybridModel& model);
  std::vector<std::string> y_position;     ///< nqy: a free flyer's are <joint>_x _y _z _qx _qy _qz _qw
  std::vector<std::string> y;              ///< m (HybridModel::y_names)
  std::vector<std::string> tree_position;  ///< nq
  std::vector<std::string> tree;           ///< n (Model::velocityNames)
  std::vector<std::string> u;              ///< p (HybridModel::u_names)

  /// The names of the entries of the vector `key` (their count is its size).
  const std::vector<std::string>& of(const std::string& key) const;
};

/// The result vector `key` in data.
const VectorX& dataVector(const HybridData& data, const std::string& key);

/// "model 'RH5' has nqy = 6" (with the free-flyer layout when there is one): why `key` has the size
/// it has, for length errors.
std::string sizeReason(const HybridModel& model, const std::string& key);

/// Checks the unit quaternions of the free flyers in independent positions y; throws
/// spindle::Error naming `what` (an option or a CSV row) and the entries otherwise.
void checkIndependentPositions(const HybridModel& model, const HybridNames& names, const VectorX& y,
                               const std::string& what);

}  // namespace spindle::cli
