// `spindle info MODEL [SUBMECHANISMS]`: what the loader made of a robot description (a tree, or a
// hybrid robot's module table).

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "hybrid_info.hpp"
#include "json_writer.hpp"
#include "model_source.hpp"
#include "text_table.hpp"

namespace spindle::cli {
namespace {

struct InfoArgs {
  ModelArgs model;
  bool json = false;
};

// Joint i moves body i; its parent link is the link whose frame is the parent body's frame
// (a link merged into that body through fixed joints is reported as the body's link).
const std::string& parentLink(const Model& m, int i) { return m.body_name[m.parent[i]]; }

bool hasAxis(const Model& m, int i) { return m.joint_type[i] != JointType::Floating; }

std::string axisText(const Model& m, int i) {
  if (!hasAxis(m, i)) return "-";
  const Vector3& a = m.axis[i];
  return formatShort(a.x(), 4) + " " + formatShort(a.y(), 4) + " " + formatShort(a.z(), 4);
}

std::string limitText(const Model& m, int i, double x) { return hasAxis(m, i) ? formatShort(x) : "-"; }

std::string mimicText(const Mimic& mm) {
  return mm.joint + " = " + formatShort(mm.multiplier) + " * " + mm.source + " + " + formatShort(mm.offset);
}

void printText(const Model& m, std::ostream& out) {
  out << "model           " << m.name << '\n'
      << "file            " << m.source_file << '\n'
      << "bodies          " << m.nbodies << " (body 0 is "
      << (m.floating_base ? "the world" : "the fixed root link '" + m.body_name[0] + "'") << ")\n"
      << "movable joints  " << m.nbodies - 1 << '\n'
      << "DOF             nq = " << m.nq << ", nv = " << m.nv << '\n'
      << "mass            " << formatShort(m.mass()) << " kg"
      << (m.floating_base ? "" : " (moving bodies; the fixed root link is not counted)") << '\n'
      << "frames          " << m.frames.size() << '\n';

  out << "joints:\n";
  TextTable joints({{"#", TextTable::Align::Right},
                    {"name"},
                    {"type"},
                    {"parent"},
                    {"child"},
                    {"axis"},
                    {"lower", TextTable::Align::Right},
                    {"upper", TextTable::Align::Right},
                    {"velocity", TextTable::Align::Right},
                    {"effort", TextTable::Align::Right}});
  for (int i = 1; i < m.nbodies; ++i) {
    const JointLimits& l = m.limits[i];
    joints.addRow({std::to_string(i), m.joint_name[i], jointTypeName(m.joint_type[i]), parentLink(m, i), m.body_name[i],
                   axisText(m, i), limitText(m, i, l.lower), limitText(m, i, l.upper), limitText(m, i, l.velocity),
                   limitText(m, i, l.effort)});
  }
  joints.print(out);

  out << "mimic tags:" << (m.mimics.empty() ? " none" : "") << '\n';
  for (const Mimic& mm : m.mimics) out << "  " << mimicText(mm) << '\n';
  out << "warnings:" << (m.warnings.empty() ? " none" : "") << '\n';
  for (const std::string& w : m.warnings) out << "  " << w << '\n';
}

void printJson(const Model& m, std::ostream& out) {
  JsonWriter j(out);
  j.beginObject();
  j.key("name").string(m.name);
  j.key("file").string(m.source_file);
  j.key("floating_base").boolean(m.floating_base);
  j.key("bodies").integer(m.nbodies);
  j.key("movable_joints").integer(m.nbodies - 1);
  j.key("nq").integer(m.nq);
  j.key("nv").integer(m.nv);
  j.key("mass").number(m.mass());
  j.key("frames").integer(static_cast<long long>(m.frames.size()));
  j.key("joints").beginArray();
  for (int i = 1; i < m.nbodies; ++i) {
    j.beginObject();
    j.key("name").string(m.joint_name[i]);
    j.key("type").string(jointTypeName(m.joint_type[i]));
    j.key("parent").string(parentLink(m, i));
    j.key("child").string(m.body_name[i]);
    j.key("idx_q").integer(m.idx_q[i]);
    j.key("idx_v").integer(m.idx_v[i]);
    j.key("nq").integer(m.joint_nq[i]);
    j.key("nv").integer(m.joint_nv[i]);
    if (hasAxis(m, i)) {
      j.key("axis").numbers(std::span<const double>(m.axis[i].data(), 3));
      // Absent limits are infinite and come out as null.
      const JointLimits& l = m.limits[i];
      j.key("limits").beginObject();
      j.key("lower").number(l.lower).key("upper").number(l.upper);
      j.key("velocity").number(l.velocity).key("effort").number(l.effort);
      j.endObject();
    } else {
      j.key("axis").null();
      j.key("limits").null();
    }
    j.endObject();
  }
  j.endArray();
  j.key("mimics").beginArray();
  for (const Mimic& mm : m.mimics) {
    j.beginObject();
    j.key("joint").string(mm.joint).key("source").string(mm.source);
    j.key("multiplier").number(mm.multiplier).key("offset").number(mm.offset);
    j.endObject();
  }
  j.endArray();
  j.key("warnings").strings(m.warnings);
  j.endObject();
  out << '\n';
}

}  // namespace

Command addInfoCommand(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "info",
      "Describe a model: DOF, mass, joints, limits, frames, warnings; for a hybrid robot its modules "
      "(book Table 18.1)");
  addModelArguments(*cmd, args->model, ModelForms::TreeOrHybrid);
  cmd->add_flag("--json", args->json, "Print one JSON object instead of tables");
  return {cmd, [args] {
            if (isHybrid(args->model)) {
              const HybridModel model = loadHybrid(args->model);
              if (args->json)
                printHybridInfoJson(model, std::cout);
              else
                printHybridInfoText(model, std::cout);
              return kOk;
            }
            const Model model = loadModel(args->model);
            if (args->json)
              printJson(model, std::cout);
            else
              printText(model, std::cout);
            return kOk;
          }};
}

}  // namespace spindle::cli
