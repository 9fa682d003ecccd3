#include "spindle/submechanisms/parallelogram_chain.hpp"

#include <algorithm>
#include <cmath>

#include "module_geometry.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"

namespace spindle {

namespace {

using detail::indexOf;
using detail::moduleLabel;
using detail::str;
using Vector2 = Eigen::Vector2d;

// Hand-written URDFs give exact axes; beyond this they are not one planar mechanism.
constexpr double kAxisTolerance = 1e-6;  // [rad]
// Relative to the loop's length scale: cut points closer than this coincide, and a loop whose
// coupler and rocker are closer than this to collinear is singular.
constexpr double kMeetTolerance = 1e-9;

double cross2(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vector2 perp(const Vector2& v) { return {-v.y(), v.x()}; }
Vector2 rotate(double angle, const Vector2& v) {
  double s = 0.0;
  double c = 1.0;
  detail::sinCos(angle, s, c);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// The crank's module coordinate, checked: one independent joint, actuated.
int crankOf(const ModuleSpec& spec, const std::string& source) {
  const std::string who = moduleLabel(spec);
  const std::size_t n = spec.spanning_tree.size();
  if (n < 3 || n % 2 == 0) {
    throw ModelError(source, who,
                     "a PARALLELOGRAMCHAIN module has 2K + 1 spanning-tree joints (a crank and two per four-bar "
                     "loop), not " +
                         std::to_string(n));
  }
  if (spec.independent.size() != 1 || spec.active.size() != 1) {
    throw ModelError(source, who, "a PARALLELOGRAMCHAIN module has one independent and one active joint (the crank)");
  }
  detail::requireJointsInSpanningTree(spec, source, who);
  if (spec.independent[0] != spec.active[0]) {
    throw ModelError(
        source, who,
        "the active joint '" + spec.active[0] + "' must be the independent crank '" + spec.independent[0] + "'");
  }
  return indexOf(spec.spanning_tree, spec.independent[0]);
}

using Loop = ParallelogramChainModule::Loop;

// The module URDF at q = 0, in the plane normal to the crank axis, and the search for its loops.
struct Layout {
  const ModuleSpec& spec;
  const Model& model;
  std::string who;
  std::vector<SE3> body;     // body poses at q = 0 in the root frame
  std::vector<int> body_of;  // module coordinate → body of its joint
  std::vector<double> sign;  // module coordinate → ±1, its axis along or against n
  Vector3 n, e1, e2;         // plane normal (crank axis) and in-plane basis
  std::string near_miss;     // the last candidate loop whose cut links did not meet, for messages

  Layout(const ModuleSpec& s, const Model& m, int crank) : spec(s), model(m), who(moduleLabel(s)) {
    const int nj = static_cast<int>(spec.spanning_tree.size());
    for (int i = 0; i < nj; ++i) {
      body_of.push_back(model.jointIndex(spec.spanning_tree[i]));
      if (model.joint_type[body_of[i]] != JointType::Revolute) {
        fail("joint '" + spec.spanning_tree[i] + "' is not revolute; a PARALLELOGRAMCHAIN has only revolute joints");
      }
    }
    body.resize(model.parent.size());
    for (std::size_t b = 1; b < model.parent.size(); ++b) body[b] = body[model.parent[b]] * model.joint_placement[b];
    n = jointAxis(body_of[crank]).normalized();
    e1 = n.unitOrthogonal();
    e2 = n.cross(e1);
    for (int i = 0; i < nj; ++i) {
      const Vector3 a = jointAxis(body_of[i]).normalized();
      const double tilt = std::asin(std::min(1.0, a.cross(n).norm()));
      if (tilt > kAxisTolerance) {
        fail("the axis of joint '" + spec.spanning_tree[i] + "' is not parallel to the crank axis of '" +
             spec.independent[0] + "' (" + str(tilt) + " rad apart); a PARALLELOGRAMCHAIN is planar");
      }
      sign.push_back(a.dot(n) > 0.0 ? 1.0 : -1.0);
    }
  }

  [[noreturn]] void fail(const std::string& reason) const { throw ModelError(spec.file_path, who, reason); }
  Vector2 project(const Vector3& p) const { return {e1.dot(p), e2.dot(p)}; }
  Vector2 jointPoint(int b) const { return project(body[model.parent[b]].act(model.joint_placement[b].p)); }
  Vector3 jointAxis(int b) const { return body[b].R * model.axis[b]; }
  int parentOf(int i) const { return model.parent[body_of[i]]; }

  // A frame of body `coupler` and one of body `rocker` that meet in the plane at q = 0: the cut.
  bool meetPoint(int coupler, int rocker, double scale, Vector2& cut) const {
    for (const Frame& fc : model.frames) {
      if (fc.body != coupler) continue;
      const Vector2 pc = project(body[coupler].act(fc.placement.p));
      for (const Frame& fr : model.frames) {
        if (fr.body == rocker && (project(body[rocker].act(fr.placement.p)) - pc).norm() <= kMeetTolerance * scale) {
          cut = pc;
          return true;
        }
      }
    }
    return false;
  }

  // The four-bar on input `in` closed by coupler joint `a` and rocker joint `d`, if their links meet.
  bool tryLoop(int in, int a, int d, Loop& lp) {
    const std::vector<std::string>& names = spec.spanning_tree;
    lp.input = in;
    lp.coupler = a;
    lp.rocker = d;
    lp.s_input = sign[in];
    lp.s_coupler = sign[a];
    lp.s_rocker = sign[d];
    lp.o_input = jointPoint(body_of[in]);
    lp.o_rocker = jointPoint(body_of[d]);
    const Vector2 a0 = jointPoint(body_of[a]);
    lp.length_scale = std::max({(a0 - lp.o_input).norm(), (lp.o_rocker - lp.o_input).norm(), 1e-3});
    Vector2 cut;
    if (!meetPoint(body_of[a], body_of[d], lp.length_scale, cut)) {
      near_miss = "joints '" + names[a] + "' and '" + names[d] + "' could close a four-bar on '" + names[in] +
                  "', but no frame of link '" + model.body_name[body_of[a]] + "' meets a frame of link '" +
                  model.body_name[body_of[d]] + "' in the plane at q = 0 (the cut)";
      return false;
    }
    lp.r_crank = a0 - lp.o_input;
    lp.r_coupler = cut - a0;
    lp.r_rocker = cut - lp.o_rocker;
    const double side = cross2(lp.o_rocker - a0, lp.r_coupler);
    if (std::abs(side) <= kMeetTolerance * lp.length_scale * lp.length_scale) {
      fail("the four-bar closed by '" + names[a] + "' and '" + names[d] +
           "' is singular at q = 0 (coupler and rocker aligned): its branch is undefined");
    }
    lp.branch = side > 0.0 ? 1.0 : -1.0;
    return true;
  }

  // The next loop driven by input joint `in`: a coupler joint on its child link and a rocker joint
  // on its parent link, neither in a loop yet.
  bool nextLoop(int in, const std::vector<bool>& known, Loop& lp) {
    const int nj = static_cast<int>(known.size());
    for (int a = 0; a < nj; ++a) {
      if (known[a] || parentOf(a) != body_of[in]) continue;
      for (int d = 0; d < nj; ++d) {
        if (!known[d] && d != a && parentOf(d) == parentOf(in) && tryLoop(in, a, d, lp)) return true;
      }
    }
    return false;
  }
};

}  // namespace

ParallelogramChainModule::ParallelogramChainModule(const ModuleSpec& spec, const std::string& source_file)
    : Submechanism(spec, static_cast<int>(spec.spanning_tree.size()), static_cast<int>(spec.spanning_tree.size()), 1, 1,
                   static_cast<int>(spec.spanning_tree.size() / 2), {crankOf(spec, source_file)}),
      source_(source_file) {
  if (spec.file_path.empty()) {
    throw ModelError(source_file, moduleLabel(spec), "a PARALLELOGRAMCHAIN module needs a file_path to its URDF");
  }
  i_crank_ = crankOf(spec, source_file);
  const Model model = loadUrdf(spec.file_path);
  Layout layout(spec, model, i_crank_);

  // Breadth first from the crank: every solved joint may drive further loops.
  const int nj = static_cast<int>(spec.spanning_tree.size());
  std::vector<bool> known(nj, false);
  known[i_crank_] = true;
  std::vector<int> inputs{i_crank_};
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    Loop lp;
    while (layout.nextLoop(inputs[k], known, lp)) {
      loops_.push_back(lp);
      known[lp.coupler] = known[lp.rocker] = true;
      inputs.push_back(lp.coupler);
      inputs.push_back(lp.rocker);
    }
  }
  for (int i = 0; i < nj; ++i) {
    if (!known[i]) {
      layout.fail(
          "joint '" + spec.spanning_tree[i] +
          "' is in no four-bar loop: the spanning tree is not a chain of four-bars (see parallelogram_chain.hpp)" +
          (layout.near_miss.empty() ? std::string() : "; " + layout.near_miss));
    }
  }
}

ModuleState ParallelogramChainModule::createState() const {
  ModuleState s = Submechanism::createState();
  closure(s.y, s.yd, s);
  return s;
}

void ParallelogramChainModule::throwAt(double y, const char* why, int loop) const {
  const Loop& lp = loops_[static_cast<std::size_t>(loop)];
  throw NumericalError(source_.empty() ? spec().file_path : source_, moduleLabel(spec()),
                       "crank angle y = " + str(y) + " rad: the four-bar closed by '" +
                           spec().spanning_tree[lp.coupler] + "' and '" + spec().spanning_tree[lp.rocker] + "' " + why);
}

void ParallelogramChainModule::closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const {
  const double theta = y[0];
  const double theta_dot = yd[0];
  if (!std::isfinite(theta) || !std::isfinite(theta_dot)) {
    throw NumericalError(source_.empty() ? spec().file_path : source_, moduleLabel(spec()),
                         "crank angle y = " + str(theta) + " rad (velocity " + str(theta_dot) + ") is not finite");
  }
  s.y[0] = theta;
  s.q[i_crank_] = theta;
  s.G(i_crank_, 0) = 1.0;
  s.g[i_crank_] = 0.0;
  for (std::size_t k = 0; k < loops_.size(); ++k) {
    const Loop& lp = loops_[k];
    const double phi_in = lp.s_input * s.q[lp.input];
    const Vector2 u1 = rotate(phi_in, lp.r_crank);    // A − I
    const Vector2 d = lp.o_rocker - lp.o_input - u1;  // D − A
    const double r2 = lp.r_coupler.squaredNorm();
    const double r3 = lp.r_rocker.squaredNorm();
    const double dd = d.squaredNorm();
    // Circle about A (coupler) meets circle about D (rocker).
    const double along = (r2 - r3 + dd) / (2.0 * dd);
    const double h2 = r2 / dd - along * along;
    if (!(h2 >= 0.0) || !(dd > 0.0)) throwAt(theta, "cannot close (outside the workspace)", static_cast<int>(k));
    const Vector2 u2 = along * d + lp.branch * std::sqrt(h2) * perp(d);  // cut − A
    const Vector2 u3 = u2 - d;                                           // cut − D
    const double det = cross2(u3, u2);                                   // of [u2, −u3]
    if (std::abs(det) <= kMeetTolerance * lp.length_scale * lp.length_scale) {
      throwAt(theta, "is singular (coupler and rocker aligned)", static_cast<int>(k));
    }
    const Vector2 c_ref = rotate(phi_in, lp.r_coupler);
    const double th_a = lp.s_coupler * std::atan2(cross2(c_ref, u2), c_ref.dot(u2));
    const double th_d = lp.s_rocker * std::atan2(cross2(lp.r_rocker, u3), lp.r_rocker.dot(u3));
    s.q[lp.coupler] = th_a;
    s.q[lp.rocker] = th_d;

    // u1 ω1 + u2 ω2 − u3 ω3 = 0 (ωi the absolute rates of crank, coupler, rocker), differentiated
    // again: u1 α1 + u2 α2 − u3 α3 = −J (u1 ω1² + u2 ω2² − u3 ω3²), J the quarter turn.
    const auto solve = [&](const Vector2& rhs, double& x2, double& x3) {
      // [u2, −u3] [x2; x3] = rhs by Cramer's rule.
      x2 = cross2(rhs, -u3) / cross2(u2, -u3);
      x3 = cross2(u2, rhs) / cross2(u2, -u3);
    };
    const double G1 = lp.s_input * s.G(lp.input, 0);
    double G2 = 0.0;
    double G3 = 0.0;
    solve(-u1 * G1, G2, G3);
    const double w1 = G1 * theta_dot;
    const double w2 = G2 * theta_dot;
    const double w3 = G3 * theta_dot;
    const double a1 = lp.s_input * s.g[lp.input];
    const Vector2 w = u1 * (w1 * w1) + u2 * (w2 * w2) - u3 * (w3 * w3);
    double a2 = 0.0;
    double a3 = 0.0;
    solve(-perp(w) - u1 * a1, a2, a3);
    s.G(lp.coupler, 0) = lp.s_coupler * (G2 - G1);
    s.g[lp.coupler] = lp.s_coupler * (a2 - a1);
    s.G(lp.rocker, 0) = lp.s_rocker * G3;
    s.g[lp.rocker] = lp.s_rocker * a3;
  }
  updateActuatorJacobian(s);
}

void ParallelogramChainModule::independentFromActuated(ConstVectorRef u, ModuleState& s) const { closure(u, s.yd, s); }

std::vector<VectorX> ParallelogramChainModule::assemblyModes(ConstVectorRef u) const { return {VectorX(u)}; }

SubmechanismPtr createParallelogramChainModule(const ModuleSpec& spec, const std::string& source_file) {
  return std::make_shared<ParallelogramChainModule>(spec, source_file);
}

}  // namespace spindle
