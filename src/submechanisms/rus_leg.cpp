#include "rus_leg.hpp"

#include <algorithm>
#include <vector>

#include "spindle/algorithms/kinematics.hpp"
#include "spindle/io/urdf.hpp"

namespace spindle::detail {

namespace {

struct LegRoles {
  int crank = -1, u1 = -1, u2 = -1, end = -1;  // `end`: the rod-end frame (index into Model::frames)
};

}  // namespace

// A long, linear sequence of checks with a named error each, which split up would only scatter.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
double readRusLegs(const Model& model, const ModuleSpec& spec, int base, int first, int platform,
                   std::span<RusLeg> legs, const std::string& chain_name, const RusFail& bad, const RusFail& misfit) {
  const auto coord = [&](int body) { return body <= 0 ? -1 : indexOf(spec.spanning_tree, model.joint_name[body]); };
  const auto inModule = [&](int body) { return coord(body) >= 0; };
  const auto revolute = [&](int body) { return model.joint_type[body] == JointType::Revolute; };
  const auto children = [&](int body) { return moduleChildren(model, spec, body); };
  const std::string count_word = legs.size() == 3 ? "three" : legs.size() == 6 ? "six" : std::to_string(legs.size());

  std::vector<LegRoles> chains;
  for (int b : model.children[base]) {
    if (b == first || !inModule(b)) continue;
    LegRoles c;
    c.crank = b;
    const std::vector<int> k0 = children(b);
    if (!revolute(b) || k0.size() != 1) {
      bad("'" + model.joint_name[b] + "' must be a revolute with one child joint (R_i)");
    }
    c.u1 = k0[0];
    const std::vector<int> k1 = children(c.u1);
    if (!revolute(c.u1) || k1.size() != 1) {
      bad("'" + model.joint_name[c.u1] + "' must be a revolute with one child joint (U_i1)");
    }
    c.u2 = k1[0];
    if (!revolute(c.u2) || !children(c.u2).empty()) {
      bad("'" + model.joint_name[c.u2] + "' must be a revolute ending the leg (U_i2)");
    }
    for (std::size_t f = 0; f < model.frames.size(); ++f) {
      const Frame& fr = model.frames[f];
      if (fr.body != c.u2 || fr.name == model.body_name[c.u2]) continue;
      if (c.end >= 0) {
        bad("the rod link '" + model.body_name[c.u2] + "' must carry exactly one fixed link (the rod end)");
      }
      c.end = static_cast<int>(f);
    }
    if (c.end < 0) bad("the rod link '" + model.body_name[c.u2] + "' carries no fixed link marking the rod end");
    chains.push_back(c);
  }
  if (chains.size() != legs.size()) {
    bad("the base link '" + model.body_name[base] + "' must carry exactly " + count_word +
        " legs R_i-U_i1-U_i2 besides the " + chain_name + ", not " + std::to_string(chains.size()));
  }

  Data data(model);
  forwardKinematics(model, data, model.neutral());
  const SE3 base_inv = data.oMi[base].inverse();
  for (SE3& T : data.oMi) T = base_inv * T;
  const SE3 T_p0_inv = data.oMi[platform].inverse();
  const auto rodEnd = [&](const LegRoles& c) {
    return (data.oMi[c.u2] * model.frames[static_cast<std::size_t>(c.end)].placement).p;
  };

  double length_scale = 0.0;
  for (const LegRoles& c : chains) length_scale = std::max(length_scale, (rodEnd(c) - data.oMi[c.crank].p).norm());
  if (!(length_scale > 0.0)) bad("the legs have zero length at q = 0");

  for (std::size_t i = 0; i < legs.size(); ++i) {
    const std::string& crank = spec.active[i];
    const int r = model.jointIndex(crank);
    const auto chain = std::find_if(chains.begin(), chains.end(), [&](const LegRoles& c) { return c.crank == r; });
    if (chain == chains.end()) bad("active joint '" + crank + "' is not the crank of a leg");
    RusLeg& leg = legs[i];
    const int u1 = chain->u1;
    const int u2 = chain->u2;
    leg.iR = coord(r);
    leg.iU1 = coord(u1);
    leg.iU2 = coord(u2);
    leg.lim0 = model.limits[r];
    leg.lim1 = model.limits[u1];
    leg.lim2 = model.limits[u2];
    const SE3& X0 = model.joint_placement[r];
    const SE3& X12 = model.joint_placement[u2];
    if (X12.p.norm() > kRusCollapseTolerance * length_scale) {
      misfit("'" + model.joint_name[u1] + "' and '" + model.joint_name[u2] + "' do not share their origin (" +
             str(X12.p.norm()) + " m apart): no universal joint at the crank end");
    }
    leg.a = X0.p;
    leg.R0 = X0.R;
    leg.a0 = model.axis[r];
    leg.X1 = model.joint_placement[u1];
    leg.a1 = model.axis[u1];
    leg.R12 = X12.R;
    leg.a2 = model.axis[u2];
    if (leg.a1.cross(leg.R12 * leg.a2).norm() < 1e-6) {
      misfit("'" + model.joint_name[u1] + "' and '" + model.joint_name[u2] + "' have parallel axes");
    }
    leg.o = model.frames[static_cast<std::size_t>(chain->end)].placement.p;
    if (!(leg.o.norm() > kRusCollapseTolerance * length_scale)) bad("the rod of crank '" + crank + "' has zero length");
    // The rod end at q = 0 is a point of the platform.
    leg.p = T_p0_inv.act(rodEnd(*chain));
    // The crank branch: of θ = atan2(Q, P) ± acos(R/ρ) the one that is 0 at q = 0.
    const Vector3 d = leg.R0.transpose() * (rodEnd(*chain) - leg.a);
    const Vector3 c_perp = leg.X1.p - leg.a0.dot(leg.X1.p) * leg.a0;
    const double phase = std::atan2(d.dot(leg.a0.cross(c_perp)), d.dot(c_perp));
    if (std::abs(phase) < 1e-6) misfit("the crank '" + crank + "' is singular at q = 0 (crank and rod aligned)");
    leg.crank_branch = phase > 0.0 ? -1.0 : 1.0;
    const Vector3 l0 = leg.R12 * leg.o;
    const Vector3 w = leg.a1.cross(leg.R12 * leg.a2);
    const double side = w.dot(l0) / (w.norm() * l0.norm());
    if (std::abs(side) < 1e-6) misfit("the U joint of crank '" + crank + "' is singular at q = 0");
    leg.u_branch = side > 0.0 ? 1.0 : -1.0;
  }
  return length_scale;
}

SubmechanismPtr numericalRus(const ModuleSpec& spec, const std::string& source_file, const std::string& why) {
  const Model model = loadUrdf(spec.file_path);
  const auto moduleChild = [&](int body) {
    for (int k : model.children[body]) {
      if (indexOf(spec.spanning_tree, model.joint_name[k]) >= 0) return k;
    }
    return -1;
  };
  std::vector<std::string> rod_ends;
  for (const std::string& a : spec.active) {
    const int u2 = moduleChild(moduleChild(model.jointIndex(a)));
    std::string end;
    for (const Frame& fr : model.frames) {
      if (u2 > 0 && fr.body == u2 && fr.name != model.body_name[u2]) end = fr.name;
    }
    rod_ends.push_back(end);
  }
  return numericalStewart(spec, source_file, model, rod_ends, why);
}

}  // namespace spindle::detail
