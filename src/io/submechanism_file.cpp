// The submechanism description file (book §18.2.1 and §18.2.2) read with yaml-cpp.
//
// Reading is split in two passes: every module entry is read and checked on its own (keys, types,
// numbers, the module's internal consistency), then the file as a whole (a spanning-tree joint
// may belong to one module only; the free flyer comes first). Every failure, including the
// exceptions of yaml-cpp, becomes a ParseError naming the file, the module and the reason.

#include "spindle/io/submechanism_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "spindle/error.hpp"

namespace spindle {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Small helpers

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// 1-based line of a node (yaml-cpp counts from 0), or 0 if the node has no position.
int lineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

std::string withLine(const std::string& what, int line) {
  return line > 0 ? what + " (line " + std::to_string(line) + ")" : what;
}

std::string inQuotes(const std::string& s) { return "'" + s + "'"; }

std::string plural(std::size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

/// Levenshtein distance, used only to point at a misspelt key in a "missing key" message.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// Parses a YAML number. yaml-cpp's own conversion goes through iostreams, which rejects "nan"
/// and "inf"; parsing here lets those be reported as "not a finite number" rather than as
/// "not a number", which is the more useful message.
std::optional<double> parseNumber(const std::string& text) {
  const std::string l = lower(text);
  if (l == ".nan") return std::nan("");
  if (l == ".inf" || l == "+.inf") return HUGE_VAL;
  if (l == "-.inf") return -HUGE_VAL;
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);  // from_chars does not accept a leading '+'
  const char* first = std::to_address(digits.begin());
  const char* last = std::to_address(digits.end());
  double value = 0.0;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last || first == last) return std::nullopt;
  return value;
}

// ---------------------------------------------------------------------------------------------
// Typed access to a YAML map, with messages that name the file and the element being read

/// Where the reader is: the file and the element (e.g. "module 'left_knee_joint' (line 12)").
struct Context {
  std::string file;
  std::string element;

  [[noreturn]] void fail(const std::string& reason) const { throw ParseError(file, element, reason); }
  Context nested(const std::string& sub) const { return {file, element.empty() ? sub : element + ", " + sub}; }
};

/// "missing key 'x'", pointing at a present key that looks like a misspelling of it.
[[noreturn]] void failMissingKey(const YAML::Node& map, const std::string& key, const Context& ctx) {
  std::string reason = "missing key " + inQuotes(key);
  for (const auto& entry : map) {
    if (!entry.first.IsScalar()) continue;
    const std::string present = entry.first.Scalar();
    if (present != key && editDistance(present, key) <= 2) {
      reason += " (found " + inQuotes(present) + withLine("", lineOf(entry.first)) + "; misspelt?)";
      break;
    }
  }
  ctx.fail(reason);
}

/// The value of `key`, or an undefined node. A key with an empty value (`file_path:`) is null.
YAML::Node lookup(const YAML::Node& map, const std::string& key) { return map[key]; }

std::string scalarOf(const YAML::Node& node, const std::string& key, const Context& ctx) {
  if (!node.IsScalar()) ctx.fail(withLine(inQuotes(key) + " must be a string", lineOf(node)));
  return node.Scalar();
}

std::string optionalString(const YAML::Node& map, const std::string& key, const Context& ctx) {
  const YAML::Node node = lookup(map, key);
  if (!node.IsDefined() || node.IsNull()) return {};
  return scalarOf(node, key, ctx);
}

std::string requiredString(const YAML::Node& map, const std::string& key, const Context& ctx) {
  const YAML::Node node = lookup(map, key);
  if (!node.IsDefined()) failMissingKey(map, key, ctx);
  if (node.IsNull()) ctx.fail(withLine(inQuotes(key) + " is empty", lineOf(node)));
  std::string value = scalarOf(node, key, ctx);
  if (value.empty()) ctx.fail(withLine(inQuotes(key) + " is empty", lineOf(node)));
  return value;
}

/// A list of non-empty strings without duplicates. A key with no value counts as an empty list.
std::vector<std::string> stringListOf(const YAML::Node& node, const std::string& key, const Context& ctx) {
  std::vector<std::string> out;
  if (node.IsNull()) return out;
  if (!node.IsSequence()) ctx.fail(withLine(inQuotes(key) + " must be a list of joint names", lineOf(node)));
  std::set<std::string> seen;
  for (const YAML::Node& item : node) {
    if (!item.IsScalar() || item.Scalar().empty()) {
      ctx.fail(
          withLine(inQuotes(key) + ": entry " + std::to_string(out.size() + 1) + " is not a joint name", lineOf(item)));
    }
    const std::string& name = item.Scalar();
    if (!seen.insert(name).second) {
      ctx.fail(withLine(inQuotes(key) + ": duplicate joint " + inQuotes(name), lineOf(item)));
    }
    out.push_back(name);
  }
  return out;
}

std::vector<std::string> requiredStringList(const YAML::Node& map, const std::string& key, const Context& ctx) {
  const YAML::Node node = lookup(map, key);
  if (!node.IsDefined()) failMissingKey(map, key, ctx);
  return stringListOf(node, key, ctx);
}

std::vector<std::string> optionalStringList(const YAML::Node& map, const std::string& key, const Context& ctx) {
  const YAML::Node node = lookup(map, key);
  if (!node.IsDefined()) return {};
  return stringListOf(node, key, ctx);
}

double finiteNumberOf(const YAML::Node& node, const std::string& what, const Context& ctx) {
  if (!node.IsScalar()) ctx.fail(withLine(what + " must be a number", lineOf(node)));
  const std::optional<double> value = parseNumber(node.Scalar());
  if (!value) ctx.fail(withLine(what + ": " + inQuotes(node.Scalar()) + " is not a number", lineOf(node)));
  if (!std::isfinite(*value)) {
    ctx.fail(withLine(what + ": " + inQuotes(node.Scalar()) + " is not a finite number", lineOf(node)));
  }
  return *value;
}

bool optionalBool(const YAML::Node& map, const std::string& key, const Context& ctx) {
  const YAML::Node node = lookup(map, key);
  if (!node.IsDefined() || node.IsNull()) return false;
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    ctx.fail(withLine(inQuotes(key) + " must be true or false", lineOf(node)));
  }
  return value;
}

// ---------------------------------------------------------------------------------------------
// Loop constraints (book §18.2.2)

ConstraintAxis readConstraintAxis(const YAML::Node& node, std::size_t index, const Context& parent) {
  Context ctx = parent.nested(withLine("constraint axis " + std::to_string(index + 1), lineOf(node)));
  if (!node.IsMap()) ctx.fail("a constraint axis must be a map with 'axis'");
  ConstraintAxis axis;
  axis.name = optionalString(node, "name", ctx);
  if (!axis.name.empty()) ctx = parent.nested(withLine("constraint axis " + inQuotes(axis.name), lineOf(node)));

  const YAML::Node values = lookup(node, "axis");
  if (!values.IsDefined()) failMissingKey(node, "axis", ctx);
  if (!values.IsSequence() || values.size() != 6) {
    const std::string found = values.IsSequence() ? plural(values.size(), "number") : "no list";
    ctx.fail(withLine("'axis' must be a spatial vector of 6 numbers [wx, wy, wz, vx, vy, vz], found " + found,
                      lineOf(values)));
  }
  for (std::size_t i = 0; i < 6; ++i) {
    axis.axis[static_cast<int>(i)] = finiteNumberOf(values[i], "'axis' entry " + std::to_string(i + 1), ctx);
  }
  // A zero direction constrains nothing and would make the constraint Jacobian rank deficient.
  if (axis.axis.isZero(0.0)) ctx.fail(withLine("'axis' is zero", lineOf(values)));

  const YAML::Node baumgarte = lookup(node, "baumgarte_stabilization_parameter");
  if (baumgarte.IsDefined() && !baumgarte.IsNull()) {
    axis.baumgarte = finiteNumberOf(baumgarte, "'baumgarte_stabilization_parameter'", ctx);
    if (axis.baumgarte < 0.0) ctx.fail(withLine("'baumgarte_stabilization_parameter' is negative", lineOf(baumgarte)));
  }
  return axis;
}

LoopConstraintSpec readLoopConstraint(const YAML::Node& node, std::size_t index, const Context& parent) {
  Context ctx = parent.nested(withLine("loop constraint " + std::to_string(index + 1), lineOf(node)));
  if (!node.IsMap()) ctx.fail("a loop constraint must be a map with 'cut_joint', 'predecessor_body', ...");
  LoopConstraintSpec loop;
  loop.cut_joint = requiredString(node, "cut_joint", ctx);
  ctx = parent.nested(withLine("loop constraint " + inQuotes(loop.cut_joint), lineOf(node)));
  loop.predecessor_body = requiredString(node, "predecessor_body", ctx);
  loop.successor_body = requiredString(node, "successor_body", ctx);
  if (loop.predecessor_body == loop.successor_body) {
    ctx.fail("predecessor_body and successor_body are the same body " + inQuotes(loop.successor_body));
  }

  const YAML::Node axes = lookup(node, "constraint_axes");
  if (!axes.IsDefined()) failMissingKey(node, "constraint_axes", ctx);
  if (!axes.IsSequence() || axes.size() == 0) {
    ctx.fail(withLine("'constraint_axes' must be a non-empty list", lineOf(axes)));
  }
  for (std::size_t i = 0; i < axes.size(); ++i) loop.axes.push_back(readConstraintAxis(axes[i], i, ctx));
  return loop;
}

std::vector<LoopConstraintSpec> readLoopConstraints(const YAML::Node& module, const Context& ctx) {
  const YAML::Node list = lookup(module, "loop_constraints");
  std::vector<LoopConstraintSpec> loops;
  if (!list.IsDefined() || list.IsNull()) return loops;
  if (!list.IsSequence()) ctx.fail(withLine("'loop_constraints' must be a list", lineOf(list)));
  for (std::size_t i = 0; i < list.size(); ++i) loops.push_back(readLoopConstraint(list[i], i, ctx));
  return loops;
}

// ---------------------------------------------------------------------------------------------
// Modules

std::string moduleElement(const ModuleSpec& module, std::size_t index) {
  const std::string label = module.label();
  return withLine(label.empty() ? "module #" + std::to_string(index + 1) : "module " + inQuotes(label), module.line);
}

std::string resolveRelativeTo(const std::string& yaml_path, const std::string& file_path) {
  const fs::path target(file_path);
  if (target.is_absolute()) return target.lexically_normal().string();
  return (fs::path(yaml_path).parent_path() / target).lexically_normal().string();
}

void requireSubset(const std::vector<std::string>& subset, const std::string& subset_key,
                   const std::vector<std::string>& spanning_tree, const Context& ctx) {
  for (const std::string& joint : subset) {
    if (std::find(spanning_tree.begin(), spanning_tree.end(), joint) == spanning_tree.end()) {
      ctx.fail(subset_key + " joint " + inQuotes(joint) + " is not in jointnames_spanningtree");
    }
  }
}

/// The counts the book assumes (§1.4.5 rule 7): p = m, except for the free flyer (p = 0) and for
/// modules that state redundant actuation (p > m).
void checkActuation(const ModuleSpec& module, const Context& ctx) {
  const std::size_t p = module.active.size();
  const std::size_t m = module.independent.size();
  if (isFreeFlyerModuleType(module.type) || p == m) return;
  const std::string counts = plural(p, "active joint") + " for " + plural(m, "independent joint");
  if (p < m) ctx.fail(counts + " (an under-actuated module is not supported)");
  if (!module.redundant_actuation) ctx.fail(counts + " (set redundant_actuation: true if intended)");
}

/// The free flyer is six 1-DOF joints X, Y, Z, RX, RY, RZ that are all independent [B l.7073].
void checkFreeFlyer(const ModuleSpec& module, const Context& ctx) {
  if (module.spanning_tree.size() != 6 || module.independent.size() != 6) {
    ctx.fail("a free-flyer module (type 3T+3R) needs 6 spanning-tree and 6 independent joints, found " +
             std::to_string(module.spanning_tree.size()) + " and " + std::to_string(module.independent.size()));
  }
  if (!module.active.empty()) ctx.fail("a free-flyer module (type 3T+3R) has no active joints");
}

void checkModule(const ModuleSpec& module, const Context& ctx) {
  if (module.spanning_tree.empty()) ctx.fail("'jointnames_spanningtree' is empty");
  if (module.independent.empty()) ctx.fail("'jointnames_independent' is empty");
  if (module.active.empty() && !isFreeFlyerModuleType(module.type)) {
    ctx.fail("'jointnames_active' is empty (only the free flyer, type 3T+3R, has no active joints)");
  }
  requireSubset(module.independent, "independent", module.spanning_tree, ctx);
  requireSubset(module.active, "active", module.spanning_tree, ctx);
  if (isFreeFlyerModuleType(module.type)) checkFreeFlyer(module, ctx);

  const bool parallel = !isSerialModuleType(module.type) && !isFreeFlyerModuleType(module.type);
  // A NUMERICAL module without a file_path closes its loops on the spanning-tree URDF itself.
  if (parallel && module.type != "NUMERICAL" && module.file_path.empty()) {
    ctx.fail("file_path is required for a parallel module of type " + module.type);
  }
  // HyRoDyn silently treats a NUMERICAL module without loops as serial; that hides a typo.
  if (module.type == "NUMERICAL" && module.loop_constraints.empty()) {
    ctx.fail("NUMERICAL module " + inQuotes(module.label()) + " has no loop_constraints");
  }
  checkActuation(module, ctx);
}

ModuleSpec readModule(const YAML::Node& node, std::size_t index, const std::string& file) {
  ModuleSpec module;
  module.line = lineOf(node);
  Context ctx{file, moduleElement(module, index)};
  if (!node.IsMap()) ctx.fail("a module must be a map with 'type' and the joint lists");

  // The names come first so that every later message can name the module.
  module.name = optionalString(node, "name", ctx);
  module.contextual_name = optionalString(node, "contextual_name", ctx);
  ctx.element = moduleElement(module, index);

  module.type = requiredString(node, "type", ctx);
  const std::string file_path = optionalString(node, "file_path", ctx);
  if (!file_path.empty()) module.file_path = resolveRelativeTo(file, file_path);
  module.jointnames = optionalStringList(node, "jointnames", ctx);
  module.spanning_tree = requiredStringList(node, "jointnames_spanningtree", ctx);
  module.independent = requiredStringList(node, "jointnames_independent", ctx);
  module.active = requiredStringList(node, "jointnames_active", ctx);
  module.loop_constraints = readLoopConstraints(node, ctx);
  module.redundant_actuation = optionalBool(node, "redundant_actuation", ctx);
  checkModule(module, ctx);
  return module;
}

// ---------------------------------------------------------------------------------------------
// The file as a whole

/// A joint is a coordinate of exactly one module: the global q is the concatenation of the
/// modules' spanning trees (§1.4.5 rule 1), so a joint listed twice would be counted twice.
void checkDisjointSpanningTrees(const SubmechanismFile& result) {
  std::map<std::string, std::size_t> owner;
  for (std::size_t i = 0; i < result.modules.size(); ++i) {
    const ModuleSpec& module = result.modules[i];
    for (const std::string& joint : module.spanning_tree) {
      const auto [it, inserted] = owner.emplace(joint, i);
      if (!inserted) {
        throw ParseError(result.path, moduleElement(module, i),
                         "joint " + inQuotes(joint) + " is also in the spanning tree of " +
                             moduleElement(result.modules[it->second], it->second));
      }
    }
  }
}

/// The free flyer connects the robot to the world, so it must be the root module [B l.7073].
void checkFreeFlyerIsFirst(const SubmechanismFile& result) {
  for (std::size_t i = 1; i < result.modules.size(); ++i) {
    if (isFreeFlyerModuleType(result.modules[i].type)) {
      throw ParseError(result.path, moduleElement(result.modules[i], i),
                       "the free-flyer module (type 3T+3R) must be the first module");
    }
  }
}

YAML::Node loadYaml(const std::string& yaml, const std::string& path) {
  try {
    return YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    const std::string where =
        e.mark.is_null() ? std::string()
                         : "line " + std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1);
    throw ParseError(path, where, "malformed YAML: " + e.msg);
  }
}

SubmechanismFile readDocument(const YAML::Node& root, const std::string& path) {
  if (root.IsNull()) throw ParseError(path, "", "the file is empty: no top-level 'submechanisms' key");
  if (!root.IsMap()) {
    throw ParseError(path, withLine("top level", lineOf(root)),
                     "no top-level 'submechanisms' key (the document is not a map)");
  }
  const YAML::Node list = root["submechanisms"];
  if (!list.IsDefined()) failMissingKey(root, "submechanisms", Context{path, "top level"});
  if (list.IsNull() || (list.IsSequence() && list.size() == 0)) {
    throw ParseError(path, withLine("'submechanisms'", lineOf(list)), "the list of modules is empty");
  }
  if (!list.IsSequence()) {
    throw ParseError(path, withLine("'submechanisms'", lineOf(list)), "must be a list of modules");
  }

  SubmechanismFile result;
  result.path = path;
  for (std::size_t i = 0; i < list.size(); ++i) result.modules.push_back(readModule(list[i], i, path));
  checkFreeFlyerIsFirst(result);
  checkDisjointSpanningTrees(result);
  return result;
}

}  // namespace

bool isFreeFlyerModuleType(const std::string& type) { return type == "3T+3R"; }

bool isSerialModuleType(const std::string& type) {
  if (lower(type) == "serial" || type == "5R_overconstrained") return true;
  if (type == "RRPR") return false;  // the book's lambda mechanism (1-RRPR), although it spells like a chain
  // ^[0-9]*[RP]+$
  std::size_t i = 0;
  while (i < type.size() && std::isdigit(static_cast<unsigned char>(type[i])) != 0) ++i;
  if (i == type.size()) return false;
  return std::all_of(type.begin() + static_cast<std::ptrdiff_t>(i), type.end(),
                     [](char c) { return c == 'R' || c == 'P'; });
}

// ModuleSpec::label() is defined in src/io/module_spec.cpp.

SubmechanismFile parseSubmechanismYaml(const std::string& yaml, const std::string& path) {
  const YAML::Node root = loadYaml(yaml, path);
  try {
    return readDocument(root, path);
  } catch (const YAML::Exception& e) {
    // The reader checks node kinds before converting, so this is a safety net: no exception of
    // yaml-cpp may leave the library.
    throw ParseError(path, e.mark.is_null() ? std::string() : "line " + std::to_string(e.mark.line + 1),
                     "unexpected YAML structure: " + e.msg);
  }
}

SubmechanismFile loadSubmechanismFile(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ParseError(path, "", "file not found");
  if (fs::is_directory(path, ec)) throw ParseError(path, "", "is a directory, not a submechanism file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();  // an empty file leaves `text` failed; it is reported as empty by the parser
  if (in.bad()) throw ParseError(path, "", "cannot read the file");
  return parseSubmechanismYaml(text.str(), path);
}

}  // namespace spindle
