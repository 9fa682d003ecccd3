#include "spindle/submechanisms/transmission.hpp"

#include "module_geometry.hpp"

#include <tinyxml.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"

namespace spindle {

namespace {

using detail::indexOf;
using detail::moduleLabel;

// One dependence q_joint += multiplier · q_on + offset.
struct Term {
  std::string on;
  double multiplier = 1.0, offset = 0.0;
};

double number(const TiXmlElement* e, const char* name, double fallback, const std::string& file,
              const std::string& where) {
  const char* v = e->Attribute(name);
  if (!v) return fallback;
  std::istringstream in(v);
  double x = 0.0;
  in >> x;
  if (in.fail() || !(in >> std::ws).eof() || !std::isfinite(x)) {
    throw ParseError(file, where, std::string("attribute ") + name + " = '" + v + "' is not a finite number");
  }
  return x;
}

// The <transmission> elements below `root` (not inside one another), in document order: a
// depth-first walk with an explicit stack, one entry per open level holding the next sibling.
std::vector<const TiXmlElement*> collectTransmissions(const TiXmlElement* root) {
  std::vector<const TiXmlElement*> out;
  std::vector<const TiXmlElement*> next{root->FirstChildElement()};
  while (!next.empty()) {
    const TiXmlElement* c = next.back();
    if (!c) {
      next.pop_back();
      continue;
    }
    next.back() = c->NextSiblingElement();
    if (std::string(c->Value()) == "transmission") {
      out.push_back(c);
    } else {
      next.push_back(c->FirstChildElement());
    }
  }
  return out;
}

// The couplings of a transmission URDF by dependent joint: <transmission> elements (urdfdom does
// not keep them) and mimic tags.
struct Couplings {
  std::map<std::string, std::vector<Term>> from_transmission;
  std::map<std::string, std::vector<Term>> from_mimic;
};

void readTransmissionTerms(const TiXmlElement* robot, const std::string& file, Couplings& out) {
  for (const TiXmlElement* t : collectTransmissions(robot)) {
    const std::string tname = t->Attribute("name") ? t->Attribute("name") : "";
    for (const TiXmlElement* j = t->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      const char* jn = j->Attribute("name");
      if (!jn) throw ParseError(file, "<transmission name=\"" + tname + "\">", "a <joint> without a name");
      const std::string where = "<transmission name=\"" + tname + "\"> joint '" + jn + "'";
      for (const TiXmlElement* d = j->FirstChildElement("depends_on"); d; d = d->NextSiblingElement("depends_on")) {
        const char* on = d->Attribute("joint");
        if (!on) throw ParseError(file, where, "<depends_on> without a joint attribute");
        out.from_transmission[jn].push_back(
            {on, number(d, "multiplier", 1.0, file, where), number(d, "offset", 0.0, file, where)});
      }
    }
  }
}

void readMimicTerms(const TiXmlElement* robot, const std::string& file, Couplings& out) {
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const TiXmlElement* mimic = j->FirstChildElement("mimic");
    const char* jn = j->Attribute("name");
    if (!mimic || !jn) continue;
    const std::string where = std::string("joint '") + jn + "' <mimic>";
    const char* on = mimic->Attribute("joint");
    if (!on) throw ParseError(file, where, "no joint attribute");
    out.from_mimic[jn].push_back(
        {on, number(mimic, "multiplier", 1.0, file, where), number(mimic, "offset", 0.0, file, where)});
  }
}

Couplings readCouplings(const std::string& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  TiXmlDocument doc;
  doc.Parse(text.str().c_str());
  if (doc.Error()) {
    throw ParseError(file, "line " + std::to_string(doc.ErrorRow()), std::string("malformed XML: ") + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw ParseError(file, "<robot>", "no <robot> root element");
  Couplings couplings;
  readTransmissionTerms(robot, file, couplings);
  readMimicTerms(robot, file, couplings);
  return couplings;
}

// The module's joint names must name its own independent/active joints, and 1-DOF joints of the URDF.
void checkJoints(const ModuleSpec& spec, const std::string& source_file, const std::string& who) {
  detail::requireJointsInSpanningTree(spec, source_file, who);

  // Every module joint must be a 1-DOF joint of the URDF.
  const std::string& file = spec.file_path;
  const Model model = loadUrdf(file);
  for (const std::string& j : spec.spanning_tree) {
    const auto it = std::find(model.joint_name.begin(), model.joint_name.end(), j);
    if (it == model.joint_name.end()) {
      throw ModelError(file, who, "joint '" + j + "' is not a movable joint of the URDF");
    }
    if (model.joint_type[it - model.joint_name.begin()] == JointType::Floating) {
      throw ModelError(file, who, "joint '" + j + "' is floating; a transmission couples 1-DOF joints");
    }
  }
}

// The coupling terms of dependent joint j: its <transmission> entry, else its mimic tag.
// Throws if it has neither.
const std::vector<Term>& termsOf(const Couplings& couplings, const std::string& j, const std::string& file,
                                 const std::string& who) {
  const auto t = couplings.from_transmission.find(j);
  if (t != couplings.from_transmission.end()) return t->second;
  const auto mi = couplings.from_mimic.find(j);
  if (mi != couplings.from_mimic.end()) return mi->second;
  throw ModelError(file, who,
                   "joint '" + j + "' is neither independent nor coupled (no <transmission> <joint name=\"" + j +
                       "\"> with <depends_on> and no <mimic>)");
}

}  // namespace

TransmissionModule::TransmissionModule(const ModuleSpec& spec, const std::string& source_file)
    : Submechanism(spec, static_cast<int>(spec.spanning_tree.size()), static_cast<int>(spec.spanning_tree.size()),
                   static_cast<int>(spec.independent.size()), static_cast<int>(spec.independent.size()), 0,
                   [&] {
                     std::vector<int> idx;
                     for (const std::string& a : spec.active) idx.push_back(indexOf(spec.spanning_tree, a));
                     return idx;
                   }()),
      source_(source_file) {
  const std::string who = moduleLabel(spec);
  const std::string& file = spec.file_path;
  if (file.empty()) throw ModelError(source_file, who, "a TRANSMISSION module needs a file_path to its URDF");
  if (spec.independent.empty()) throw ModelError(source_file, who, "a TRANSMISSION module needs independent joints");
  checkJoints(spec, source_file, who);
  const Couplings couplings = readCouplings(file);

  const int nn = n();
  const int mm = m();
  G_ = MatrixX::Zero(nn, mm);
  offset_ = VectorX::Zero(nn);
  for (int i = 0; i < nn; ++i) {
    const std::string& j = spec.spanning_tree[i];
    const int yi = indexOf(spec.independent, j);
    if (yi >= 0) {
      if (couplings.from_transmission.contains(j) || couplings.from_mimic.contains(j)) {
        // A load-time note, at most once per module joint: not worth an append chain.
        // NOLINTNEXTLINE(performance-inefficient-string-concatenation)
        notes_.push_back(who + ": independent joint '" + j + "' also has a coupling in " + file + "; it is ignored");
      }
      G_(i, yi) = 1.0;
      continue;
    }
    for (const Term& term : termsOf(couplings, j, file, who)) {
      const int on = indexOf(spec.independent, term.on);
      if (on < 0) {
        throw ModelError(
            file, who,
            "joint '" + j + "' depends on '" + term.on + "', which is not an independent joint of the module");
      }
      G_(i, on) += term.multiplier;
      offset_[i] += term.offset;
    }
  }

  // Forward map: the actuators must determine y.
  const int pp = p();
  MatrixX Gu(pp, mm);
  offset_u_.resize(pp);
  for (int r = 0; r < pp; ++r) {
    Gu.row(r) = G_.row(activeIndex()[r]);
    offset_u_[r] = offset_[activeIndex()[r]];
  }
  if (pp < mm) throw ModelError(file, who, "fewer actuators than independent joints: u cannot determine y");
  const Eigen::JacobiSVD<MatrixX> svd(Gu, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  if (!(sv[mm - 1] > 1e-12 * std::max(1.0, sv[0]))) {
    throw ModelError(file, who, "the actuated rows of the transmission are rank deficient: u does not determine y");
  }
  Gu_pinv_ = svd.solve(MatrixX::Identity(pp, pp));
  if (pp > mm && !spec.redundant_actuation) {
    notes_.push_back(who + ": " + std::to_string(pp) + " actuators for " + std::to_string(mm) +
                     " independent joints; the forward map is the least-squares solution");
  }
}

ModuleState TransmissionModule::createState() const {
  ModuleState s = Submechanism::createState();
  s.q = offset_;
  s.G = G_;
  updateActuatorJacobian(s);
  return s;
}

void TransmissionModule::fail(const std::string& reason) const {
  throw NumericalError(source_.empty() ? spec().file_path : source_, moduleLabel(spec()), reason);
}

void TransmissionModule::closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const {
  if (y.size() != m() || yd.size() != m()) fail("closure needs y and ẏ of size " + std::to_string(m()));
  if (!y.allFinite() || !yd.allFinite()) fail("y or ẏ is not finite");
  s.y = y;
  s.q.noalias() = G_ * y;
  s.q += offset_;
  s.G = G_;
  s.g.setZero();
  updateActuatorJacobian(s);
}

void TransmissionModule::independentFromActuated(ConstVectorRef u, ModuleState& s) const {
  if (u.size() != p()) fail("independentFromActuated needs u of size " + std::to_string(p()));
  if (!u.allFinite()) fail("actuator values u are not finite");
  s.y.noalias() = Gu_pinv_ * u;
  s.y.noalias() -= Gu_pinv_ * offset_u_;
  s.q.noalias() = G_ * s.y;
  s.q += offset_;
  s.G = G_;
  s.g.setZero();
  updateActuatorJacobian(s);
}

std::vector<VectorX> TransmissionModule::assemblyModes(ConstVectorRef u) const {
  if (u.size() != p()) fail("assemblyModes needs u of size " + std::to_string(p()));
  if (!u.allFinite()) fail("actuator values u are not finite");
  return {VectorX(Gu_pinv_ * (u - offset_u_))};
}

SubmechanismPtr createTransmissionModule(const ModuleSpec& spec, const std::string& source_file) {
  return std::make_shared<TransmissionModule>(spec, source_file);
}

}  // namespace spindle
