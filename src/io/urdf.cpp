#include "spindle/io/urdf.hpp"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "spindle/error.hpp"
#include "utf8_check.hpp"

namespace spindle {

namespace {

// ---------------------------------------------------------------------------------------------
// Validation on the raw XML: urdfdom reports problems on its console and returns null, so every
// check whose message matters is done here first, with the element's name.

struct RawJoint {
  std::string name, type, parent, child;
  int line = 0;
};

std::string elementName(const char* kind, const std::string& name) { return std::string(kind) + " '" + name + "'"; }

// Recurses once per XML level; checkNestingDepth bounds the depth (kMaxXmlDepth) first.
// NOLINTNEXTLINE(misc-no-recursion)
void checkNumbers(const std::string& file, const std::string& owner, const TiXmlElement* e) {
  static const std::set<std::string> numeric = {"xyz",      "rpy",        "value",  "ixx",     "ixy",     "ixz",
                                                "iyy",      "iyz",        "izz",    "lower",   "upper",   "effort",
                                                "velocity", "multiplier", "offset", "damping", "friction"};
  for (const TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    if (!numeric.contains(a->Name())) continue;
    const std::string where = owner + ": <" + e->Value() + " " + a->Name() + "=\"" + a->Value() + "\">";
    const std::string line = " (line " + std::to_string(e->Row()) + ")";
    std::istringstream in(a->Value());
    std::string tok;
    std::size_t count = 0;
    while (in >> tok) {
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0') {
        throw ParseError(file, where, std::string("'").append(tok).append("' is not a number").append(line));
      }
      if (!std::isfinite(x)) {
        throw ParseError(file, where, std::string("'").append(tok).append("' is not a finite number").append(line));
      }
      ++count;
    }
    // urdfdom rejects a wrong count without naming the element, or (inside <inertial>) silently
    // drops the whole inertia: check it here.
    const std::string name = a->Name();
    const std::size_t expected = (name == "xyz" || name == "rpy") ? 3 : 1;
    if (count != expected) {
      throw ParseError(file, where,
                       "expects " + std::to_string(expected) + (expected == 1 ? " number" : " numbers") + ", found " +
                           std::to_string(count) + line);
    }
  }
  for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) checkNumbers(file, owner, c);
}

const char* attr(const TiXmlElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

struct RawModel {
  std::vector<std::string> links;
  std::vector<RawJoint> joints;
};

/// URDF needs about six levels of elements (robot, link, visual, geometry, mesh). TinyXML's parse
/// time grows with the square of the nesting depth (20000 levels take seconds) and checkNumbers
/// recurses once per level, so absurdly deep documents are rejected before TinyXML sees them. The
/// scan skips comments, CDATA sections, declarations and quoted attribute values like TinyXML.
constexpr int kMaxXmlDepth = 64;

// One pass over the characters with a branch per XML construct (a small lexer).
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
void checkNestingDepth(const std::string& xml, const std::string& file) {
  int depth = 0;
  int line = 1;
  const std::size_t n = xml.size();
  // Moves i to the first character after `terminator` (or to the end), counting lines.
  auto skipPast = [&](std::size_t& i, const char* terminator) {
    const std::size_t end = xml.find(terminator, i);
    const std::size_t stop = end == std::string::npos ? n : end + std::char_traits<char>::length(terminator);
    for (; i < stop; ++i) {
      if (xml[i] == '\n') ++line;
    }
  };
  for (std::size_t i = 0; i < n;) {
    if (xml[i] != '<') {
      if (xml[i] == '\n') ++line;
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      skipPast(i, "-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      skipPast(i, "]]>");
    } else if (i + 1 < n && (xml[i + 1] == '?' || xml[i + 1] == '!')) {
      skipPast(i, ">");
    } else if (i + 1 < n && xml[i + 1] == '/') {
      if (depth > 0) --depth;
      skipPast(i, ">");
    } else {
      const int start_line = line;
      char quote = 0;
      std::size_t j = i + 1;
      for (; j < n; ++j) {
        const char c = xml[j];
        if (c == '\n') ++line;
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      const bool self_closing = j < n && xml[j - 1] == '/';
      if (!self_closing && ++depth > kMaxXmlDepth) {
        throw ParseError(
            file, "line " + std::to_string(start_line),
            "elements nested more than " + std::to_string(kMaxXmlDepth) + " levels deep (a URDF needs about 6)");
      }
      i = j < n ? j + 1 : n;
    }
  }
}

// One named ParseError per element and attribute URDF requires: a long, linear sequence of checks.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
RawModel validateXml(const std::string& xml, const std::string& file) {
  detail::checkUtf8(xml, file);
  checkNestingDepth(xml, file);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    throw ParseError(file, "line " + std::to_string(doc.ErrorRow()), std::string("malformed XML: ") + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw ParseError(file, "<robot>", "no <robot> root element");

  RawModel raw;
  std::set<std::string> link_set;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const std::string name = attr(l, "name");
    if (name.empty()) throw ParseError(file, "<link> at line " + std::to_string(l->Row()), "has no name");
    if (!link_set.insert(name).second) throw ParseError(file, elementName("link", name), "is defined twice");
    checkNumbers(file, elementName("link", name), l);
    if (const TiXmlElement* in = l->FirstChildElement("inertial")) {
      // urdfdom logs an incomplete <inertial> but keeps the link with a zero inertia: reject it.
      const std::string el = elementName("link", name);
      const std::string line = " (line " + std::to_string(in->Row()) + ")";
      const TiXmlElement* m = in->FirstChildElement("mass");
      if (!m || !m->Attribute("value")) throw ParseError(file, el, "<inertial> has no <mass value=...>" + line);
      if (std::strtod(m->Attribute("value"), nullptr) < 0.0) {
        throw ParseError(file, el, std::string("negative mass ") + m->Attribute("value"));
      }
      const TiXmlElement* I = in->FirstChildElement("inertia");
      if (!I) throw ParseError(file, el, "<inertial> has no <inertia>" + line);
      for (const char* k : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
        if (!I->Attribute(k)) throw ParseError(file, el, std::string("<inertia> has no ") + k + " attribute" + line);
      }
    }
    raw.links.push_back(name);
  }
  if (raw.links.empty()) throw ParseError(file, "<robot>", "has no <link>");

  std::set<std::string> joint_set;
  std::map<std::string, std::string> parent_joint_of;  // child link -> joint
  std::map<std::string, std::string> parent_link_of;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    RawJoint rj;
    rj.name = attr(j, "name");
    rj.type = attr(j, "type");
    rj.line = j->Row();
    if (rj.name.empty()) throw ParseError(file, "<joint> at line " + std::to_string(rj.line), "has no name");
    const std::string el = elementName("joint", rj.name);
    if (!joint_set.insert(rj.name).second) throw ParseError(file, el, "is defined twice");
    static const std::set<std::string> types = {"revolute", "continuous", "prismatic", "fixed", "floating", "planar"};
    if (!types.contains(rj.type)) throw ParseError(file, el, "unknown joint type '" + rj.type + "'");
    const TiXmlElement* p = j->FirstChildElement("parent");
    const TiXmlElement* c = j->FirstChildElement("child");
    if (!p || !p->Attribute("link")) throw ParseError(file, el, "has no <parent link=...>");
    if (!c || !c->Attribute("link")) throw ParseError(file, el, "has no <child link=...>");
    rj.parent = p->Attribute("link");
    rj.child = c->Attribute("link");
    if (!link_set.contains(rj.parent)) throw ParseError(file, el, "parent link '" + rj.parent + "' is not defined");
    if (!link_set.contains(rj.child)) throw ParseError(file, el, "child link '" + rj.child + "' is not defined");
    if (rj.parent == rj.child) throw ParseError(file, el, "connects link '" + rj.child + "' to itself");
    if (parent_joint_of.contains(rj.child)) {
      throw ParseError(file, el,
                       "child link '" + rj.child + "' already has parent joint '" + parent_joint_of[rj.child] +
                           "' (a closed loop must be cut: a URDF describes a tree)");
    }
    parent_joint_of[rj.child] = rj.name;
    parent_link_of[rj.child] = rj.parent;
    checkNumbers(file, el, j);
    if (rj.type == "revolute" || rj.type == "continuous" || rj.type == "prismatic") {
      if (const TiXmlElement* ax = j->FirstChildElement("axis")) {
        std::istringstream in(attr(ax, "xyz"));
        double x = 0;
        double y = 0;
        double z = 0;
        in >> x >> y >> z;
        if (std::sqrt(x * x + y * y + z * z) < 1e-12) throw ParseError(file, el, "has a zero <axis>");
      }
    }
    // What urdfdom requires of <limit> and <mimic>, checked here so that the message names the joint.
    if (const TiXmlElement* lim = j->FirstChildElement("limit")) {
      for (const char* k : {"effort", "velocity"}) {
        if (!lim->Attribute(k)) {
          throw ParseError(file, el,
                           std::string("<limit> has no ") + k + " attribute (line " + std::to_string(lim->Row()) + ")");
        }
      }
    } else if (rj.type == "revolute" || rj.type == "prismatic") {
      throw ParseError(file, el, "a " + rj.type + " joint needs <limit effort=... velocity=...>");
    }
    if (const TiXmlElement* mi = j->FirstChildElement("mimic")) {
      if (!mi->Attribute("joint")) throw ParseError(file, el, "<mimic> has no joint attribute");
      if (rj.name == mi->Attribute("joint")) throw ParseError(file, el, "mimics itself");
    }
    raw.joints.push_back(rj);
  }

  std::vector<std::string> roots;
  for (const std::string& l : raw.links) {
    if (!parent_link_of.contains(l)) roots.push_back(l);
  }
  // A cycle leaves a component without root; walking up from any of its links never ends.
  for (const std::string& l : raw.links) {
    std::string cur = l;
    for (std::size_t steps = 0; parent_link_of.contains(cur); ++steps) {
      if (steps > raw.links.size()) {
        throw ParseError(file, elementName("link", l), "lies on a cycle of joints (a URDF describes a tree)");
      }
      cur = parent_link_of[cur];
    }
  }
  if (roots.size() > 1) {
    throw ParseError(file, "<robot>",
                     "has " + std::to_string(roots.size()) + " root links ('" + roots[0] + "', '" + roots[1] +
                         "'): every link but one needs a parent joint");
  }
  return raw;
}

// ---------------------------------------------------------------------------------------------

SE3 toSE3(const urdf::Pose& p) {
  const Quaternion q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  return SE3(q.normalized().toRotationMatrix(), Vector3(p.position.x, p.position.y, p.position.z));
}

std::string shortNumber(double x) {
  std::ostringstream o;  // the default float format with precision 6 is printf's %.6g
  o.precision(6);
  o << x;
  return o.str();
}

void inertiaWarnings(const std::string& link, double mass, const Matrix3& I, std::vector<std::string>& out) {
  if (mass == 0.0 && I.isZero(0.0)) return;  // a massless link is a frame, not a body
  Eigen::SelfAdjointEigenSolver<Matrix3> es(I);
  const Vector3& l = es.eigenvalues();  // ascending
  const double scale = std::max(l.cwiseAbs().maxCoeff(), 1e-300);
  const std::string who = "link '" + link + "'";
  if (mass > 0.0 && l[2] <= 0.0) {
    out.push_back(who + ": zero rotational inertia with mass " + std::to_string(mass) + " kg");
  } else if (l[0] < -1e-12 * scale) {
    out.push_back(who + ": indefinite rotational inertia (smallest principal moment " + std::to_string(l[0]) + ")");
  } else if (l[0] + l[1] < l[2] * (1.0 - 1e-9)) {
    out.push_back(who + ": rotational inertia violates the triangle inequality (principal moments " +
                  std::to_string(l[0]) + ", " + std::to_string(l[1]) + ", " + std::to_string(l[2]) + ")");
  }
}

}  // namespace

// The loader's steps in order (validate, parse, number the bodies, fold fixed joints, check).
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
Model loadUrdfString(const std::string& xml, const std::string& source_name, const UrdfOptions& options) {
  const std::string& file = source_name;
  const RawModel raw = validateXml(xml, file);

  urdf::ModelInterfaceSharedPtr u;
  try {
    u = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    throw ParseError(file, "<robot>", std::string("urdfdom rejected the file: ") + e.what());
  }
  if (!u) throw ParseError(file, "<robot>", "urdfdom rejected the file (see its console message above)");

  Model model;
  model.name = u->getName();
  model.source_file = file;
  std::vector<std::string> warnings;

  // Link -> (body, placement of the link frame in the body frame).
  std::map<std::string, std::pair<int, SE3>> link_body;
  const std::string root = u->getRoot()->name;

  auto add_body = [&](int parent, JointType type, const Vector3& axis, const SE3& placement, const std::string& link,
                      const std::string& joint, const JointLimits& lim) {
    model.parent.push_back(parent);
    model.joint_type.push_back(type);
    model.axis.push_back(axis);
    model.joint_placement.push_back(placement);
    model.inertia.push_back(Inertia::Zero());
    model.body_name.push_back(link);
    model.joint_name.push_back(joint);
    model.limits.push_back(lim);
    return static_cast<int>(model.parent.size()) - 1;
  };
  add_body(-1, JointType::Revolute, Vector3::UnitZ(), SE3(), options.floating_base ? "world" : root, "", {});
  if (options.floating_base) {
    model.floating_base = true;
    const int b = add_body(0, JointType::Floating, Vector3::Zero(), SE3(), root, options.floating_joint_name, {});
    link_body[root] = {b, SE3()};
  } else {
    link_body[root] = {0, SE3()};
  }

  // Stable topological order: fixed joints as soon as they can be placed, then the movable joint
  // that comes first (in joint_order if given, else in the document) among those whose parent
  // link is placed.
  std::vector<int> rank(raw.joints.size());
  {
    std::map<std::string, int> order;
    for (std::size_t k = 0; k < options.joint_order.size(); ++k) {
      if (!order.emplace(options.joint_order[k], static_cast<int>(k)).second) {
        throw ModelError(file, elementName("joint", options.joint_order[k]), "is listed twice in the joint order");
      }
    }
    std::set<std::string> movable;
    for (std::size_t k = 0; k < raw.joints.size(); ++k) {
      const RawJoint& rj = raw.joints[k];
      if (rj.type == "fixed") {
        rank[k] = -1;
        continue;
      }
      movable.insert(rj.name);
      if (options.joint_order.empty()) {
        rank[k] = static_cast<int>(k);
      } else if (auto it = order.find(rj.name); it != order.end()) {
        rank[k] = it->second;
      } else {
        throw ModelError(file, elementName("joint", rj.name), "is a movable joint missing from the given joint order");
      }
    }
    for (const std::string& name : options.joint_order) {
      if (!movable.contains(name)) {
        throw ModelError(file, elementName("joint", name),
                         "is in the joint order but is not a movable joint of the URDF");
      }
    }
  }
  std::vector<bool> done(raw.joints.size(), false);
  for (std::size_t placed = 0; placed < raw.joints.size();) {
    bool progress = false;
    std::size_t best = raw.joints.size();
    for (std::size_t k = 0; k < raw.joints.size(); ++k) {
      if (done[k] || !link_body.contains(raw.joints[k].parent)) continue;
      if (best == raw.joints.size() || rank[k] < rank[best]) best = k;
    }
    auto place = [&](std::size_t k) {
      const RawJoint& rj = raw.joints[k];
      const urdf::JointConstSharedPtr j = u->getJoint(rj.name);
      const auto [pbody, pplace] = link_body[rj.parent];
      const SE3 placement = pplace * toSE3(j->parent_to_joint_origin_transform);
      const std::string el = elementName("joint", rj.name);
      // Finite origins can still sum to infinity along a chain of fixed joints (1e308 + 1e308).
      if (!placement.p.allFinite()) {
        throw ParseError(file, el, "<origin> is not finite once composed with the fixed joints above it");
      }
      done[k] = true;
      ++placed;
      progress = true;
      if (j->type == urdf::Joint::FIXED) {
        link_body[rj.child] = {pbody, placement};
        return;
      }
      if (j->type == urdf::Joint::PLANAR) throw ModelError(file, el, "planar joints are not supported");
      JointLimits lim;
      if (j->limits) {
        if (j->type != urdf::Joint::CONTINUOUS) {
          lim.lower = j->limits->lower;
          lim.upper = j->limits->upper;
          if (lim.lower > lim.upper) {
            throw ParseError(
                file, el,
                "lower limit " + std::to_string(lim.lower) + " exceeds upper limit " + std::to_string(lim.upper));
          }
        }
        if (j->limits->velocity > 0.0) lim.velocity = j->limits->velocity;
        if (j->limits->effort > 0.0) lim.effort = j->limits->effort;
      }
      JointType type = JointType::Revolute;
      Vector3 axis(j->axis.x, j->axis.y, j->axis.z);
      if (j->type == urdf::Joint::PRISMATIC) type = JointType::Prismatic;
      if (j->type == urdf::Joint::FLOATING) {
        type = JointType::Floating;
        axis.setZero();
      } else {
        if (axis.norm() < 1e-12) throw ParseError(file, el, "has a zero <axis>");
        axis.normalize();
      }
      const int b = add_body(pbody, type, axis, placement, rj.child, rj.name, lim);
      link_body[rj.child] = {b, SE3()};
      if (j->mimic) model.mimics.push_back({rj.name, j->mimic->joint_name, j->mimic->multiplier, j->mimic->offset});
    };
    if (best < raw.joints.size()) place(best);
    if (!progress) throw ParseError(file, "<robot>", "joints do not form a tree rooted at '" + root + "'");
  }

  // Frames in document order, and inertias folded into the body that carries each link.
  for (const std::string& name : raw.links) {
    const auto it = link_body.find(name);
    if (it == link_body.end()) {
      throw ParseError(file, elementName("link", name), "is not connected to the root '" + root + "'");
    }
    const auto [body, placement] = it->second;
    model.frames.push_back({name, body, placement});
    const urdf::LinkConstSharedPtr link = u->getLink(name);
    if (!link->inertial) continue;
    const urdf::Inertial& in = *link->inertial;
    Matrix3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (in.mass < 0.0) throw ParseError(file, elementName("link", name), "negative mass " + std::to_string(in.mass));
    inertiaWarnings(name, in.mass, I, warnings);
    const SE3 com_frame = toSE3(in.origin);
    const Matrix3 I_link = com_frame.R * I * com_frame.R.transpose();
    const Inertia link_inertia = Inertia::fromMassComInertia(in.mass, com_frame.p, I_link);
    if (body == 0) continue;  // welded to the world: no dynamics
    model.inertia[body] += link_inertia.transformedBy(placement);
    // Finite but huge masses, offsets and moments overflow in the products above.
    const Inertia& folded = model.inertia[body];
    if (!std::isfinite(folded.mass()) || !folded.firstMoment().allFinite() || !folded.inertiaOrigin().allFinite()) {
      throw ParseError(file, elementName("link", name),
                       "<inertial> overflows: mass " + shortNumber(in.mass) + " kg at " +
                           shortNumber(com_frame.p.norm() + placement.p.norm()) +
                           " m from its body frame is not a finite spatial inertia");
    }
  }
  if (!options.joint_order.empty()) {
    // A child listed before its parent cannot keep its place in a regular numbering.
    for (std::size_t k = 0; k < options.joint_order.size(); ++k) {
      if (model.joint_name[k + 1 + (options.floating_base ? 1 : 0)] != options.joint_order[k]) {
        throw ModelError(file, elementName("joint", options.joint_order[k]),
                         "comes before the joint that carries its parent link in the given joint order "
                         "(a spanning-tree order must list parents first)");
      }
    }
  }
  for (const Mimic& m : model.mimics) {
    if (!u->getJoint(m.source)) {
      throw ParseError(file, elementName("joint", m.joint), "mimics joint '" + m.source + "', which is not defined");
    }
  }

  model.finalize();

  // A subtree without mass hanging from a joint makes the mass matrix singular.
  std::vector<double> sub_mass(model.nbodies, 0.0);
  std::vector<double> sub_inertia(model.nbodies, 0.0);
  for (int i = model.nbodies - 1; i >= 1; --i) {
    sub_mass[i] += model.inertia[i].mass();
    sub_inertia[i] += model.inertia[i].inertiaOrigin().trace();
    if (sub_mass[i] == 0.0 && sub_inertia[i] == 0.0) {
      warnings.push_back("link '" + model.body_name[i] + "': joint '" + model.joint_name[i] +
                         "' moves no mass (the mass matrix is singular)");
    }
    sub_mass[model.parent[i]] += sub_mass[i];
    sub_inertia[model.parent[i]] += sub_inertia[i];
  }

  if (options.strict && !warnings.empty()) throw ModelError(file, "strict mode", warnings.front());
  model.warnings = std::move(warnings);
  return model;
}

Model loadUrdf(const std::string& path, const UrdfOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return loadUrdfString(ss.str(), path, options);
}

}  // namespace spindle
