#include "spindle/hybrid/hybrid_model.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/submechanism_file.hpp"
#include "spindle/io/urdf.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "spindle/submechanisms/serial.hpp"

namespace spindle {

namespace {

// Module URDFs are often rounded differently from the tree; even 1e-6 m of disagreement leaves
// loop-closure errors of that size in the tree, far above what the algorithms guarantee.
constexpr double kGeometryTolerance = 1e-9;

std::string baseName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// Module joints (as listed) of a loaded module URDF against the spanning tree: both must place
// every module link the same way relative to the module's base link, or the module's closure is
// computed on a different mechanism than the one the dynamics sees.
// Returns false if the module URDF places a module joint differently (warnings say how).
bool compareModuleGeometry(const Model& tree, const ModuleSpec& spec, std::vector<std::string>& warnings) {
  if (spec.file_path.empty() || spec.spanning_tree.empty()) return true;
  Model mod;
  try {
    mod = loadUrdf(spec.file_path);
  } catch (const Error&) {
    return true;  // the module itself reports problems with its URDF
  }
  // Reference: the link moved by the module's first joint, present in both files (the module's
  // base link often is not in its own URDF).
  const int first = tree.jointIndex(spec.spanning_tree.front());
  const std::string& base_link = tree.body_name[first];
  const auto base_mod = mod.findFrame(base_link);
  const auto base_tree = tree.findFrame(base_link);
  const std::string who = "module '" + spec.label() + "'";
  if (!base_mod || !base_tree) {
    warnings.push_back(who + ": link '" + base_link + "' is not in " + baseName(spec.file_path) +
                       "; module geometry not compared with the spanning tree");
    return true;
  }
  bool same = true;
  Data dt(tree);
  Data dm(mod);
  forwardKinematics(tree, dt, tree.neutral());
  forwardKinematics(mod, dm, mod.neutral());
  const SE3 Tt0 = framePlacement(tree, dt, *base_tree).inverse();
  const SE3 Tm0 = framePlacement(mod, dm, *base_mod).inverse();
  for (const std::string& j : spec.spanning_tree) {
    const int bt = tree.jointIndex(j);
    int bm = -1;
    for (int i = 1; i < mod.nbodies; ++i) {
      if (mod.joint_name[i] == j) bm = i;
    }
    if (bm < 0) {
      warnings.push_back(
          std::string(who).append(": joint '").append(j).append("' is not in ").append(baseName(spec.file_path)));
      same = false;
      continue;
    }
    const SE3 a = Tt0 * dt.oMi[bt];
    const SE3 b = Tm0 * dm.oMi[bm];
    const double dp = (a.p - b.p).norm();
    const double dR = (a.R - b.R).norm();
    const double dax = (a.R * tree.axis[bt] - b.R * mod.axis[bm]).norm();
    if (dp > kGeometryTolerance || dR > kGeometryTolerance || dax > kGeometryTolerance ||
        tree.joint_type[bt] != mod.joint_type[bm]) {
      std::ostringstream msg;
      msg << who << ": joint '" << j << "' differs between " << baseName(spec.file_path) << " and the spanning tree "
          << "(position by " << dp << " m, axis by " << dax << ")";
      warnings.push_back(msg.str());
      same = false;
    }
  }
  return same;
}

}  // namespace

int HybridModel::moduleIndex(const std::string& name) const {
  for (int i = 0; i < moduleCount(); ++i) {
    if (modules[i]->spec().name == name || modules[i]->spec().contextual_name == name) return i;
  }
  throw ModelError(submechanism_file, "module '" + name + "'", "no such module");
}

VectorX HybridModel::neutralY() const {
  VectorX y(nqy);
  for (int i = 0; i < moduleCount(); ++i) y.segment(y_offset[i], modules[i]->nqy()) = modules[i]->createState().y;
  return y;
}

// The loader's steps in order (read, match the modules to the URDF, build them, check), each
// failure with its own named ModelError.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
HybridModel loadHybridModel(const std::string& urdf, const std::string& submechanisms, const HybridOptions& options) {
  const std::string& yml = submechanisms;
  const SubmechanismFile file = loadSubmechanismFile(yml);
  if (file.modules.empty()) throw ParseError(yml, "submechanisms", "lists no module");

  const Model plain = loadUrdf(urdf);
  std::set<std::string> urdf_joints;
  for (int i = 1; i < plain.nbodies; ++i) urdf_joints.insert(plain.joint_name[i]);

  // A leading 3T+3R module becomes spindle's free flyer unless the URDF already models the base
  // with six 1-DOF joints (then it is a serial module of those joints).
  bool add_free_flyer = false;
  std::vector<std::string> order;
  std::map<std::string, std::string> owner;
  for (std::size_t k = 0; k < file.modules.size(); ++k) {
    const ModuleSpec& s = file.modules[k];
    const bool ff = classifyModuleType(s.type) == ModuleKind::FreeFlyer;
    if (ff && k != 0) {
      throw ModelError(yml, "module '" + s.label() + "'", "a free-flyer (3T+3R) module must come first");
    }
    if (ff && !s.spanning_tree.empty() && !urdf_joints.contains(s.spanning_tree.front())) {
      add_free_flyer = true;
      continue;
    }
    for (const std::string& j : s.spanning_tree) {
      if (!urdf_joints.contains(j)) {
        throw ModelError(yml, "module '" + s.label() + "'",
                         "joint '" + j + "' is not a movable joint of " + baseName(urdf));
      }
      if (owner.contains(j)) {
        throw ModelError(yml, "joint '" + j + "'", "is in module '" + owner[j] + "' and in module '" + s.label() + "'");
      }
      owner[j] = s.label();
      order.push_back(j);
    }
  }
  for (const std::string& j : urdf_joints) {
    if (!owner.contains(j)) throw ModelError(yml, "joint '" + j + "' of " + baseName(urdf), "is in no module");
  }

  HybridModel hm;
  hm.urdf_file = urdf;
  hm.submechanism_file = yml;
  UrdfOptions uo;
  uo.joint_order = order;
  uo.floating_base = add_free_flyer;
  if (add_free_flyer) {
    uo.floating_joint_name =
        file.modules.front().contextual_name.empty() ? "floating_base" : file.modules.front().contextual_name;
  }
  try {
    hm.tree = loadUrdf(urdf, uo);
  } catch (const ModelError& e) {
    throw ModelError(yml, "module order", e.what());
  }
  hm.warnings = hm.tree.warnings;

  int q_off = 0;
  int v_off = 0;
  int y_off = 0;
  int yd_off = 0;
  int u_off = 0;
  for (const ModuleSpec& s : file.modules) {
    SubmechanismPtr mod;
    const ModuleKind kind = classifyModuleType(s.type);
    if (kind == ModuleKind::FreeFlyer && !add_free_flyer) {
      mod = std::make_shared<SerialModule>(s, yml);
    } else if ((kind == ModuleKind::Numerical || kind == ModuleKind::Analytical) && !s.file_path.empty() &&
               !compareModuleGeometry(hm.tree, s, hm.warnings)) {
      if (options.module_urdf_as_given) {
        mod = createSubmechanism(s, yml, urdf);
      } else {
        hm.warnings.push_back("module '" + s.label() + "': built on the spanning tree's geometry instead of " +
                              baseName(s.file_path));
        ModuleSpec on_tree = s;
        on_tree.file_path.clear();
        mod = createSubmechanism(on_tree, yml, urdf);
      }
    } else {
      mod = createSubmechanism(s, yml, urdf);
    }
    hm.q_offset.push_back(q_off);
    hm.v_offset.push_back(v_off);
    hm.y_offset.push_back(y_off);
    hm.yd_offset.push_back(yd_off);
    hm.u_offset.push_back(u_off);
    q_off += mod->nq();
    v_off += mod->n();
    y_off += mod->nqy();
    yd_off += mod->m();
    u_off += mod->p();
    hm.loops += mod->loops();
    for (const std::string& a : s.active) hm.u_names.push_back(a);
    if (classifyModuleType(s.type) == ModuleKind::FreeFlyer && add_free_flyer) {
      for (const std::string& nm : hm.tree.velocityNames()) {
        if (hm.y_names.size() == 6) break;
        hm.y_names.push_back(nm);
      }
    } else {
      for (const std::string& y : s.independent) hm.y_names.push_back(y);
    }
    for (const std::string& note : mod->notes()) hm.warnings.push_back(note);
    hm.modules.push_back(std::move(mod));
  }
  hm.nqy = y_off;
  hm.m = yd_off;
  hm.p = u_off;
  if (q_off != hm.tree.nq || v_off != hm.tree.nv) {
    throw ModelError(yml, "modules",
                     "module sizes (" + std::to_string(v_off) + " DOF) do not add up to the spanning tree (" +
                         std::to_string(hm.tree.nv) + " DOF)");
  }
  if (options.strict && !hm.warnings.empty()) throw ModelError(yml, "strict mode", hm.warnings.front());
  return hm;
}

HybridModel loadSmurfModel(const std::string& smurf, const HybridOptions& options) {
  const SmurfFile f = loadSmurf(smurf);
  return loadHybridModel(f.urdf, f.submechanisms, options);
}

}  // namespace spindle
