#include "spindle/submechanisms/registry.hpp"

#include <map>
#include <regex>

#include "spindle/error.hpp"
#include "spindle/submechanisms/active_ankle.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/parallelogram_chain.hpp"
#include "spindle/submechanisms/rrpr.hpp"
#include "spindle/submechanisms/rus3.hpp"
#include "spindle/submechanisms/rus6.hpp"
#include "spindle/submechanisms/serial.hpp"
#include "spindle/submechanisms/slider_crank.hpp"
#include "spindle/submechanisms/sprr2u1.hpp"
#include "spindle/submechanisms/spu2u1.hpp"
#include "spindle/submechanisms/surrpr2u1.hpp"
#include "spindle/submechanisms/transmission.hpp"
#include "spindle/submechanisms/ups6.hpp"

namespace spindle {

namespace {

using Factory = SubmechanismPtr (*)(const ModuleSpec&, const std::string&);

struct AnalyticalType {
  const char* canonical;
  std::vector<const char*> aliases;  // book and HyRoDyn spellings
  Factory factory;                   // nullptr: known but not implemented yet
};

// The analytical library. Types of the book and of the public models are listed even where not
// implemented, so that such a file gets "not implemented" rather than "unknown".
const std::vector<AnalyticalType>& analyticalTypes() {
  static const std::vector<AnalyticalType> types = {
      {"1-RRPR", {"rrPr", "RRPR", "1-RRPR", "lambda"}, createRrprModule},
      {"2-SPRR+1U", {"2SPRR+1U", "2-SPRR+1U"}, createSprr2u1Module},
      // 2UPS-1U (book ch. 20) has the spherical joint at the other end of each rod; in the spanning
      // tree (two revolutes at the base, the rod, a spherical cut at the platform) it is the same.
      {"2-SPU+1U", {"2SPU+1U", "2-SPU+1U", "2UPS-1U", "2-UPS-1U", "2UPS+1U", "2-UPS+1U"}, createSpu2u1Module},
      {"2-SU[RRPR]+1U", {"2SURRPR+1U", "2SU[RRPR]+1U", "2-SU[RRPR]+1U", "2SPU+2RSU+1U"}, createSurrpr2u1Module},
      {"6-UPS", {"6UPS", "6-UPS"}, createUps6Module},
      {"6-RUS", {"6RUS", "6-RUS"}, createRus6Module},
      // The orientation mechanism: three R-U-S legs around a central spherical joint. HyRoDyn's
      // "3RUS2" is the ACTIVE ANKLE below, not this.
      {"3-RUS", {"3RUS", "3-RUS", "3-RUS+1S", "3RUS+1S"}, createRus3Module},
      {"3-R[2-SS]", {"3RUS2", "3RUS2_ANKLE", "3-R[2-SS]", "3R2SS", "ACTIVE_ANKLE"}, createActiveAnkleModule},
      // Book §7.1.5: crank, rod with an SU or SS pair, slider (the SS rod's spin is held at 0).
      {"3D-SLIDER-CRANK",
       {"3D-SLIDER-CRANK", "1-RSUP", "1-RSSP", "RSUP", "RSSP", "SLIDER_CRANK_3D"},
       createSliderCrankModule},
      {"TRANSMISSION", {"TRANSMISSION"}, createTransmissionModule},
      {"PARALLELOGRAMCHAIN", {"PARALLELOGRAMCHAIN"}, createParallelogramChainModule},
  };
  return types;
}

const AnalyticalType* findAnalytical(const std::string& type) {
  for (const AnalyticalType& t : analyticalTypes()) {
    for (const char* a : t.aliases) {
      if (type == a) return &t;
    }
  }
  return nullptr;
}

bool isSerialLabel(const std::string& type) {
  static const std::regex serial("^[0-9]*[RP]+$");
  // 5R_overconstrained: RH5's torso yaw, published as a single-joint module whose loop is not in
  // the spanning tree; for the tree it is a serial joint.
  return std::regex_match(type, serial) || type == "serial" || type == "SERIAL" || type == "5R_overconstrained";
}

}  // namespace

ModuleKind classifyModuleType(const std::string& type) {
  // Analytical names first: "RRPR" would otherwise read as a serial label.
  if (findAnalytical(type)) return ModuleKind::Analytical;
  if (isSerialLabel(type)) return ModuleKind::Serial;
  if (type == "3T+3R" || type == "FREEFLYER" || type == "free-flyer") return ModuleKind::FreeFlyer;
  if (type == "NUMERICAL") return ModuleKind::Numerical;
  if (findAnalytical(type)) return ModuleKind::Analytical;
  return ModuleKind::Unknown;
}

std::string canonicalModuleType(const std::string& type) {
  const AnalyticalType* t = findAnalytical(type);
  return t ? t->canonical : type;
}

std::vector<std::string> implementedAnalyticalTypes() {
  std::vector<std::string> out;
  for (const AnalyticalType& t : analyticalTypes()) {
    if (t.factory) out.emplace_back(t.canonical);
  }
  return out;
}

SubmechanismPtr createSubmechanism(const ModuleSpec& spec, const std::string& source, const std::string& tree_urdf) {
  const std::string who = "module '" + spec.label() + "'";
  switch (classifyModuleType(spec.type)) {
    case ModuleKind::Serial: return std::make_shared<SerialModule>(spec, source);
    case ModuleKind::FreeFlyer: return std::make_shared<FreeFlyerModule>(spec);
    case ModuleKind::Numerical: return std::make_shared<NumericalModule>(spec, source, tree_urdf);
    case ModuleKind::Analytical: {
      const AnalyticalType* t = findAnalytical(spec.type);
      if (!t->factory) {
        throw ModelError(source, who,
                         "type '" + spec.type + "' (" + t->canonical +
                             ") is not implemented yet; use type: NUMERICAL with loop_constraints for this module");
      }
      if (spec.file_path.empty() && !tree_urdf.empty()) {
        // No module URDF: read the mechanism's parameters from the spanning tree itself.
        ModuleSpec on_tree = spec;
        on_tree.file_path = tree_urdf;
        return t->factory(on_tree, source);
      }
      return t->factory(spec, source);
    }
    case ModuleKind::Unknown: break;
  }
  std::string known = "serial labels (R, RR, 3R, ...), 3T+3R, NUMERICAL";
  for (const AnalyticalType& t : analyticalTypes()) known += std::string(", ") + t.aliases.front();
  throw ModelError(source, who, "unknown type '" + spec.type + "' (known: " + known + ")");
}

}  // namespace spindle
