#include "hybrid_info.hpp"

#include "hybrid_vectors.hpp"
#include "json_writer.hpp"
#include "text_table.hpp"

namespace spindle::cli {
namespace {

std::string joinNames(const std::vector<std::string>& names) {
  if (names.empty()) return "-";
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string orDash(const std::string& s) { return s.empty() ? "-" : s; }

}  // namespace

void printHybridInfoText(const HybridModel& hm, std::ostream& out) {
  out << "hybrid model    " << hm.tree.name << '\n'
      << "spanning tree   " << hm.urdf_file << '\n'
      << "submechanisms   " << hm.submechanism_file << '\n'
      << "DOF             n = " << hm.n() << ", m = " << hm.m << ", p = " << hm.p << ", loops = " << hm.loops
      << " (positions: nq = " << hm.tree.nq << ", nqy = " << hm.nqy << ")\n"
      << "mass            " << formatShort(hm.tree.mass()) << " kg\n";

  // Book Table 18.1: one row per module, its sizes, and the column sums.
  out << "modules:\n";
  using A = TextTable::Align;
  TextTable modules({{"#", A::Right},
                     {"contextual name"},
                     {"name"},
                     {"type"},
                     {"canonical type"},
                     {"n", A::Right},
                     {"m", A::Right},
                     {"p", A::Right},
                     {"loops", A::Right}});
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    const ModuleSpec& s = mod.spec();
    modules.addRow({std::to_string(i + 1), orDash(s.contextual_name), orDash(s.name), orDash(s.type), mod.typeName(),
                    std::to_string(mod.n()), std::to_string(mod.m()), std::to_string(mod.p()),
                    std::to_string(mod.loops())});
  }
  modules.addRow({"", "total", "", "", "", std::to_string(hm.n()), std::to_string(hm.m), std::to_string(hm.p),
                  std::to_string(hm.loops)});
  modules.print(out);

  out << "module joints:\n";
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const ModuleSpec& s = hm.modules[i]->spec();
    out << "  " << i + 1 << " " << s.label() << '\n'
        << "      spanning tree  " << joinNames(s.spanning_tree) << '\n'
        << "      independent    " << joinNames(s.independent) << '\n'
        << "      active         " << joinNames(s.active) << '\n';
  }
  const HybridNames names(hm);
  out << "y (positions)   " << joinNames(names.y_position) << '\n' << "u (actuators)   " << joinNames(names.u) << '\n';
  out << "warnings:" << (hm.warnings.empty() ? " none" : "") << '\n';
  for (const std::string& w : hm.warnings) out << "  " << oneLine(w) << '\n';
}

void printHybridInfoJson(const HybridModel& hm, std::ostream& out) {
  const HybridNames names(hm);
  JsonWriter j(out);
  j.beginObject();
  j.key("name").string(hm.tree.name);
  j.key("urdf").string(hm.urdf_file);
  j.key("submechanisms").string(hm.submechanism_file);
  j.key("n").integer(hm.n());
  j.key("m").integer(hm.m);
  j.key("p").integer(hm.p);
  j.key("loops").integer(hm.loops);
  j.key("nq").integer(hm.tree.nq);
  j.key("nqy").integer(hm.nqy);
  j.key("mass").number(hm.tree.mass());
  j.key("modules").beginArray();
  for (const SubmechanismPtr& mod : hm.modules) {
    const ModuleSpec& s = mod->spec();
    j.beginObject();
    j.key("name").string(s.name);
    j.key("contextual_name").string(s.contextual_name);
    j.key("type").string(s.type);
    j.key("canonical_type").string(mod->typeName());
    j.key("n").integer(mod->n());
    j.key("m").integer(mod->m());
    j.key("p").integer(mod->p());
    j.key("loops").integer(mod->loops());
    j.key("spanning_tree").strings(s.spanning_tree);
    j.key("independent").strings(s.independent);
    j.key("active").strings(s.active);
    j.endObject();
  }
  j.endArray();
  j.key("y_names").strings(names.y);
  j.key("y_position_names").strings(names.y_position);
  j.key("u_names").strings(names.u);
  j.key("tree_names").strings(names.tree);
  j.key("warnings").strings(hm.warnings);
  j.endObject();
  out << '\n';
}

}  // namespace spindle::cli
