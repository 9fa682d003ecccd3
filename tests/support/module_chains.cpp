#include "module_chains.hpp"

#include <sstream>

#include "test_models.hpp"

namespace spindle::test {

namespace {

// RH5's left knee lambda as in the spanning tree models/arc-opt-wbc/models/rh5/urdf/
// rh5_single_leg_hybrid.urdf: crank LLKnee and passive LLKnee_B11 hang from the thigh, the piston
// LLKnee_Act1 from LLKnee_B11; the piston's end is the cut point on the crank link.
constexpr const char* kCrankOrigin = R"(xyz="0.10788 -0.0005 -0.39684" rpy="3.1416 1.309 -2.9949e-15")";
constexpr const char* kPassiveOrigin = R"(xyz="0.020175 0.070737 -0.075294" rpy="-0.15081 1.3059 -0.15617")";
constexpr const char* kPistonOrigin = R"(xyz="0.27341 0.0 0.0" rpy="0 0 0")";

struct LinkInertia {
  const char* com;
  double mass;
  const char* inertia;
};
constexpr LinkInertia kCrankLink{
    "0.11911 -0.001888 0.00058411", 0.94401,
    R"(ixx="0.0017333" ixy="-5.494e-05" ixz="-0.00010491" iyy="0.01483" iyz="2.0836e-06" izz="0.014618")"};
constexpr LinkInertia kPassiveLink{
    "0.16939 0.00046866 4.4515e-05", 1.224,
    R"(ixx="0.00077764" ixy="5.3789e-05" ixz="-4.184e-07" iyy="0.0059454" iyz="3.0443e-08" izz="0.0059571")"};
constexpr LinkInertia kPistonLink{"-0.10645 0 0", 0.16503,
                                  R"(ixx="3.4113e-06" ixy="0" ixz="0" iyy="0.00081967" iyz="0" izz="0.00081963")"};
constexpr LinkInertia kSerialLink{"0.05 0.01 0.12", 0.8,
                                  R"(ixx="0.004" ixy="0.0002" ixz="-0.0001" iyy="0.005" iyz="0.0003" izz="0.002")"};
constexpr LinkInertia kBaseLink{"0.01 -0.02 0.05", 4.0,
                                R"(ixx="0.05" ixy="0.001" ixz="0" iyy="0.04" iyz="0.002" izz="0.03")"};

std::string prefix(int j) { return "M" + std::to_string(j); }

void link(std::ostringstream& out, const std::string& name, const LinkInertia& in, bool massless) {
  out << "  <link name=\"" << name << "\">\n";
  if (massless) {
    out << "    <inertial><origin xyz=\"0 0 0\"/><mass value=\"0\"/>"
        << "<inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial>\n";
  } else {
    out << "    <inertial><origin xyz=\"" << in.com << "\"/><mass value=\"" << in.mass << "\"/><inertia " << in.inertia
        << "/></inertial>\n";
  }
  out << "  </link>\n";
}

void joint(std::ostringstream& out, const std::string& name, const char* type, const std::string& origin,
           const std::string& axis, const std::string& parent, const std::string& child, double lower, double upper) {
  out << "  <joint name=\"" << name << "\" type=\"" << type << "\">\n    <origin " << origin << "/>\n    <axis xyz=\""
      << axis << "\"/>\n    <parent link=\"" << parent << "\"/>\n    <child link=\"" << child << "\"/>\n"
      << "    <limit lower=\"" << lower << "\" upper=\"" << upper
      << "\" effort=\"100\" velocity=\"10\"/>\n  </joint>\n";
}

// Link names of module j's bodies, indexed as GeneratedModule::attach.
std::string bodyOf(const GeneratedRobot& robot, int j, int attach) {
  if (j < 0) return "base_link";
  const std::string P = prefix(j);
  switch (robot.modules[j].kind) {
    case ModuleKind::Lambda:
    case ModuleKind::LambdaNumerical:
      return attach == 1 ? P + "_B11_Link" : attach == 2 ? P + "_Act1_Link" : P + "_Link";
    case ModuleKind::Revolute: return P + "_Link";
    case ModuleKind::ThreeR: return attach == 1 ? P + "_1_Link" : attach == 2 ? P + "_2_Link" : P + "_3_Link";
  }
  return P + "_Link";
}

// Serial joints lean a little off the previous axis so that no two consecutive ones are parallel.
std::string serialOrigin(int j, int k) {
  std::ostringstream o;
  o << "xyz=\"0.02 -0.01 0.25\" rpy=\"" << 0.3 + 0.1 * k << " " << -0.2 + 0.05 * j << " " << 0.4 << "\"";
  return o.str();
}

}  // namespace

GeneratedRobot lambdaChain(int k) {
  GeneratedRobot r;
  for (int j = 0; j < k; ++j) r.modules.push_back({ModuleKind::Lambda, j - 1, 0, false});
  return r;
}

GeneratedRobot threeRLambdaR() {
  GeneratedRobot r;
  r.modules.push_back({ModuleKind::ThreeR, -1, 0, false});
  r.modules.push_back({ModuleKind::Lambda, 0, 0, false});
  r.modules.push_back({ModuleKind::Revolute, 1, 0, false});
  return r;
}

GeneratedRobot randomModuleTree(std::mt19937& rng, int count, bool floating_base) {
  GeneratedRobot r;
  r.floating_base = floating_base;
  std::uniform_int_distribution<int> kind(0, 3), attach(0, 2);
  for (int j = 0; j < count; ++j) {
    GeneratedModule m;
    m.kind = static_cast<ModuleKind>(kind(rng));
    m.parent = std::uniform_int_distribution<int>(-1, j - 1)(rng);
    m.attach = m.parent >= 0 && r.modules[m.parent].kind == ModuleKind::Revolute ? 0 : attach(rng);
    r.modules.push_back(m);
  }
  return r;
}

GeneratedFiles generatedFiles(const GeneratedRobot& robot, const std::string& urdf_path) {
  std::ostringstream urdf, yml;
  urdf << "<?xml version=\"1.0\"?>\n<robot name=\"generated_modules\">\n";
  link(urdf, "base_link", kBaseLink, false);
  yml << "submechanisms:\n";
  if (robot.floating_base) {
    yml << "- name: floating_base\n  type: 3T+3R\n  contextual_name: free_flyer\n"
        << "  jointnames_independent: [fb_x, fb_y, fb_z, fb_rx, fb_ry, fb_rz]\n"
        << "  jointnames_spanningtree: [fb_x, fb_y, fb_z, fb_rx, fb_ry, fb_rz]\n  jointnames_active: []\n";
  }
  for (int j = 0; j < static_cast<int>(robot.modules.size()); ++j) {
    const GeneratedModule& m = robot.modules[j];
    const std::string P = prefix(j), parent = bodyOf(robot, m.parent, m.attach);
    switch (m.kind) {
      case ModuleKind::Lambda:
      case ModuleKind::LambdaNumerical: {
        joint(urdf, P, "revolute", kCrankOrigin, "0 0 1", parent, P + "_Link", -0.026, 1.43);
        link(urdf, P + "_Link", kCrankLink, m.massless);
        joint(urdf, P + "_B11", "revolute", kPassiveOrigin, "0 0 -1", parent, P + "_B11_Link", -3.13, 3.13);
        link(urdf, P + "_B11_Link", kPassiveLink, m.massless);
        joint(urdf, P + "_Act1", "prismatic", kPistonOrigin, "1 0 0", P + "_B11_Link", P + "_Act1_Link", -0.2, 0.2);
        link(urdf, P + "_Act1_Link", kPistonLink, m.massless);
        yml << "- name: lambda_mechanism\n  contextual_name: " << P << "_lambda\n"
            << "  jointnames_independent: [" << P << "]\n"
            << "  jointnames_spanningtree: [" << P << ", " << P << "_B11, " << P << "_Act1]\n"
            << "  jointnames_active: [" << P << "_Act1]\n";
        if (m.kind == ModuleKind::Lambda) {
          yml << "  type: 1-RRPR\n  file_path: " << urdf_path << "\n";
        } else {
          yml << "  type: NUMERICAL\n  loop_constraints:\n  - cut_joint: " << P << "_cut\n"
              << "    predecessor_body: " << P << "_Act1_Link\n    successor_body: " << P << "_Link\n"
              << "    constraint_axes:\n    - {name: loopTX, axis: [0, 0, 0, 1, 0, 0]}\n"
              << "    - {name: loopTY, axis: [0, 0, 0, 0, 1, 0]}\n";
        }
        break;
      }
      case ModuleKind::Revolute:
        joint(urdf, P, "revolute", serialOrigin(j, 0), "0 1 0", parent, P + "_Link", -1.0, 1.0);
        link(urdf, P + "_Link", kSerialLink, m.massless);
        yml << "- name: " << P << "\n  type: R\n  jointnames_independent: [" << P << "]\n  jointnames_spanningtree: ["
            << P << "]\n  jointnames_active: [" << P << "]\n";
        break;
      case ModuleKind::ThreeR: {
        std::string previous = parent, names;
        const char* axes[3] = {"0 0 1", "0 1 0", "1 0 0"};
        for (int k = 1; k <= 3; ++k) {
          const std::string J = P + "_" + std::to_string(k);
          joint(urdf, J, "revolute", serialOrigin(j, k), axes[k - 1], previous, J + "_Link", -1.0, 1.0);
          link(urdf, J + "_Link", kSerialLink, m.massless);
          previous = J + "_Link";
          names += (k > 1 ? ", " : "") + J;
        }
        yml << "- name: " << P << "\n  type: 3R\n  jointnames_independent: [" << names << "]\n"
            << "  jointnames_spanningtree: [" << names << "]\n  jointnames_active: [" << names << "]\n";
        break;
      }
    }
  }
  urdf << "</robot>\n";
  return {urdf.str(), yml.str()};
}

HybridModel loadGenerated(const GeneratedRobot& robot, const std::string& tag) {
  const std::string urdf_path = tempPath(tag + ".urdf");
  const GeneratedFiles files = generatedFiles(robot, urdf_path);
  writeTempFile(tag + ".urdf", files.urdf);
  const std::string yml = writeTempFile(tag + ".yml", files.submechanisms);
  return loadHybridModel(urdf_path, yml);
}

}  // namespace spindle::test
