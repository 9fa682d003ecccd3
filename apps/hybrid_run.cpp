#include "hybrid_run.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "commands.hpp"
#include "csv_table.hpp"
#include "hybrid_vectors.hpp"
#include "json_writer.hpp"
#include "spindle/error.hpp"
#include "text_table.hpp"
#include "vector_parse.hpp"

namespace spindle::cli {
namespace {

bool usesKey(const Variant& v, const std::string& key) {
  return std::any_of(v.inputs.begin(), v.inputs.end(), [&](const InputSpec& s) { return s.key == key; });
}

// The variant whose required inputs are all present and which uses every present input. CLI11's
// excludes already rejects options of two variants; columns of a CSV header are checked here.
// `name` says how an input is called where it is missing ("--y" or "y_* columns").
const Variant& selectVariant(const HybridCommand& cmd, const std::set<std::string>& present,
                             const std::function<std::string(const std::string&)>& name, const std::string& file,
                             const std::string& where) {
  std::vector<std::string> alternatives;
  for (const Variant& v : cmd.variants) {
    bool all_used = true, all_required = true;
    std::string missing;
    for (const std::string& k : present) all_used = all_used && usesKey(v, k);
    for (const InputSpec& s : v.inputs) {
      if (!s.required || present.count(s.key)) continue;
      all_required = false;
      missing += (missing.empty() ? "" : " and ") + name(s.key);
    }
    if (all_used && all_required) return v;
    if (all_used) alternatives.push_back(missing);
  }
  // "--y or --u"; "--y and --tau, or --y and --tau-y" when an alternative is itself a list.
  const bool lists = std::any_of(alternatives.begin(), alternatives.end(),
                                 [](const std::string& a) { return a.find(" and ") != std::string::npos; });
  std::string msg;
  for (const std::string& a : alternatives) msg += (msg.empty() ? "" : lists ? ", or " : " or ") + a;
  if (!msg.empty()) throw Error(file, where, "missing " + msg);
  std::string given;
  for (const std::string& k : present) given += (given.empty() ? "" : " and ") + name(k);
  throw Error(file, where, given + " do not go together; see --help");
}

VectorX toEigen(const std::vector<double>& x) {
  return Eigen::Map<const VectorX>(x.data(), static_cast<Eigen::Index>(x.size()));
}

// NaN must never reach the output unremarked: a result that is not finite is a numerical failure.
void checkFinite(const HybridNames& names, const HybridData& data, const std::vector<std::string>& outputs) {
  for (const std::string& key : outputs) {
    const VectorX& x = dataVector(data, key);
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (!std::isfinite(x[i]))
        throw NumericalError("", key + " (" + names.of(key)[static_cast<std::size_t>(i)] + ")",
                             "the result is not finite: the computation broke down at this state");
  }
}

std::string setTitle(CoordinateSet set) {
  switch (set) {
    case CoordinateSet::Independent: return "independent joints";
    case CoordinateSet::Tree: return "spanning tree";
    case CoordinateSet::Actuated: return "actuated joints";
  }
  return "";
}

// One table per coordinate set, a column per vector. A free flyer's positions (7 per 6 velocities)
// get a table of their own.
void printText(const HybridModel& hm, const HybridNames& names, const HybridData& data,
               const std::vector<std::string>& outputs, const std::vector<std::pair<std::string, std::string>>& facts,
               std::ostream& out) {
  out << "hybrid model '" << hm.tree.name << "' (" << hm.urdf_file << ", " << hm.submechanism_file
      << "): n = " << hm.n() << ", m = " << hm.m << ", p = " << hm.p << "\n";
  for (const auto& [key, value] : facts) out << key << ": " << value << "\n";
  out << "(6 significant digits; --json gives full precision)\n";
  std::vector<std::vector<std::string>> groups;  // keys printed in one table
  for (const std::string& key : outputs) {
    auto same = [&](const std::vector<std::string>& g) {
      return names.of(g.front()).size() == names.of(key).size() && vectorKind(g.front()).set == vectorKind(key).set;
    };
    auto it = std::find_if(groups.begin(), groups.end(), same);
    if (it == groups.end())
      groups.push_back({key});
    else
      it->push_back(key);
  }
  for (const auto& g : groups) {
    std::string keys;
    for (const std::string& key : g) keys += (keys.empty() ? "" : ", ") + key;
    out << setTitle(vectorKind(g.front()).set) << " (" << keys << "):\n";
    std::vector<TextTable::Column> columns{{"joint"}};
    for (const std::string& key : g) columns.push_back({key, TextTable::Align::Right});
    TextTable table(std::move(columns));
    const std::vector<std::string>& rows = names.of(g.front());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      std::vector<std::string> cells{rows[r]};
      for (const std::string& key : g)
        cells.push_back(formatShort(dataVector(data, key)[static_cast<Eigen::Index>(r)]));
      table.addRow(std::move(cells));
    }
    table.print(out);
  }
}

void printJson(const HybridNames& names, const HybridData& data, const std::vector<std::string>& outputs,
               const std::vector<std::pair<std::string, std::string>>& facts, std::ostream& out) {
  JsonWriter j(out);
  j.beginObject();
  for (const auto& [key, value] : facts) j.key(key).string(value);
  std::set<std::string> name_lists;
  for (const std::string& key : outputs) {
    const VectorX& x = dataVector(data, key);
    j.key(key).numbers(std::span<const double>(x.data(), static_cast<std::size_t>(x.size())));
    const VectorKind k = vectorKind(key);
    const char* list = k.set == CoordinateSet::Actuated      ? "u_names"
                       : k.set == CoordinateSet::Independent ? (k.position ? "y_position_names" : "y_names")
                                                             : (k.position ? "tree_position_names" : "tree_names");
    name_lists.insert(list);
  }
  // The names of every vector printed, so that the object describes itself.
  if (name_lists.count("y_position_names")) j.key("y_position_names").strings(names.y_position);
  if (name_lists.count("y_names")) j.key("y_names").strings(names.y);
  if (name_lists.count("tree_position_names")) j.key("tree_position_names").strings(names.tree_position);
  if (name_lists.count("tree_names")) j.key("tree_names").strings(names.tree);
  if (name_lists.count("u_names")) j.key("u_names").strings(names.u);
  j.endObject();
  out << '\n';
}

int runSingle(const HybridCommand& cmd, const HybridModel& hm, const HybridNames& names, std::ostream& out) {
  std::set<std::string> given;
  for (const auto& [key, text] : cmd.text)
    if (text) given.insert(key);
  const Variant& v = selectVariant(
      cmd, given, [&](const std::string& k) { return cmd.option.at(k); }, "", "");
  InputValues in;
  for (const InputSpec& s : v.inputs) {
    const std::size_t size = names.of(s.key).size();
    const std::optional<std::string>& text = cmd.text.at(s.key);
    const std::string& option = cmd.option.at(s.key);
    in[s.key] = text ? toEigen(parseVectorOption(option, *text, size, sizeReason(hm, s.key)))
                     : VectorX::Zero(static_cast<Eigen::Index>(size));
    if (s.key == "y") checkIndependentPositions(hm, names, in[s.key], option);
  }
  HybridData data(hm);
  v.compute(hm, data, in);
  checkFinite(names, data, v.outputs);
  const std::vector<std::pair<std::string, std::string>> facts =
      cmd.facts ? cmd.facts(hm) : std::vector<std::pair<std::string, std::string>>{};
  if (cmd.json)
    printJson(names, data, v.outputs, facts, out);
  else
    printText(hm, names, data, v.outputs, facts, out);
  return kOk;
}

// Column "<key>_<name>" -> (key, entry), for every input of every variant.
using ColumnMap = std::map<std::string, std::pair<std::string, std::size_t>>;

ColumnMap inputColumns(const HybridCommand& cmd, const HybridNames& names, std::set<std::string>& ambiguous) {
  ColumnMap columns;
  for (const Variant& v : cmd.variants)
    for (const InputSpec& s : v.inputs) {
      const auto& entries = names.of(s.key);
      for (std::size_t k = 0; k < entries.size(); ++k) {
        const auto [it, fresh] = columns.emplace(s.key + "_" + entries[k], std::make_pair(s.key, k));
        if (!fresh && it->second != std::make_pair(s.key, k)) ambiguous.insert(it->first);
      }
    }
  return columns;
}

int runCsv(const HybridCommand& cmd, const HybridModel& hm, const HybridNames& names, std::ostream& out) {
  const CsvTable table = readCsvFile(cmd.csv);
  const std::string header_where = "header (line " + std::to_string(table.header_line) + ")";
  std::set<std::string> ambiguous;
  const ColumnMap known = inputColumns(cmd, names, ambiguous);
  const std::string& first_input = cmd.variants.front().inputs.front().key;
  const std::string example = first_input + "_" + names.of(first_input).front();
  std::map<std::string, std::vector<int>> column_of;  // key -> CSV column per entry (-1: absent)
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    const std::string& h = table.header[c];
    const std::string where = header_where + ", column " + std::to_string(c + 1) + " '" + oneLine(h) + "'";
    const auto it = known.find(h);
    if (it == known.end())
      throw Error(cmd.csv, where,
                  "not an input of this command (columns are <vector>_<coordinate>, e.g. '" + example +
                      "'; see --help and 'spindle info')");
    if (ambiguous.count(h))
      throw Error(cmd.csv, where, "ambiguous for this model: two vectors have a column of this name");
    const auto& [key, entry] = it->second;
    auto& cols = column_of[key];
    cols.resize(names.of(key).size(), -1);
    cols[entry] = static_cast<int>(c);
  }
  std::set<std::string> present;
  for (const auto& [key, cols] : column_of) {
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (cols[k] < 0)
        throw Error(cmd.csv, header_where,
                    "column '" + key + "_" + names.of(key)[k] + "' is missing (" + key + " needs all " +
                        std::to_string(cols.size()) + " of its columns)");
    present.insert(key);
  }
  const Variant& v = selectVariant(
      cmd, present, [](const std::string& k) { return k + "_* columns"; }, cmd.csv, header_where);

  // Buffered, so that an error in a later row leaves stdout empty rather than half written.
  std::ostringstream buffer;
  bool first = true;
  for (const std::string& key : v.outputs)
    for (const std::string& n : names.of(key)) {
      buffer << (first ? "" : ",") << key << '_' << n;
      first = false;
    }
  buffer << '\n';
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    InputValues in;
    for (const InputSpec& s : v.inputs) {
      const auto size = static_cast<Eigen::Index>(names.of(s.key).size());
      VectorX x = VectorX::Zero(size);
      if (present.count(s.key))
        for (Eigen::Index k = 0; k < size; ++k) x[k] = table.number(r, static_cast<std::size_t>(column_of[s.key][k]));
      in[s.key] = std::move(x);
    }
    // A fresh workspace per row: each row is solved from the reference configuration, as a single
    // call is, so results do not depend on the order of the rows.
    HybridData data(hm);
    try {
      if (present.count("y")) checkIndependentPositions(hm, names, in["y"], "y");
      v.compute(hm, data, in);
      checkFinite(names, data, v.outputs);
    } catch (const Error& e) {
      throw Error(table.where(r), "", e.what());
    }
    first = true;
    for (const std::string& key : v.outputs) {
      const VectorX& x = dataVector(data, key);
      for (Eigen::Index k = 0; k < x.size(); ++k) {
        buffer << (first ? "" : ",") << formatExact(x[k]);
        first = false;
      }
    }
    buffer << '\n';
  }
  out << buffer.str();
  return kOk;
}

}  // namespace

void addHybridModel(CLI::App& app, HybridCommand& cmd) { addModelArguments(app, cmd.model, ModelForms::Hybrid); }

void addVectorOption(CLI::App& app, HybridCommand& cmd, const std::string& key, const std::string& option,
                     const std::string& help) {
  cmd.option[key] = option;
  cmd.parsed[key] = app.add_option(option, cmd.text[key], help);
}

void addIndependentStateOptions(CLI::App& app, HybridCommand& cmd, bool accelerations) {
  const std::string format = kVectorFormat;
  addVectorOption(app, cmd, "y", "--y", "Independent positions, nqy values (a free flyer: x y z qx qy qz qw)" + format);
  addVectorOption(
      app, cmd, "yd", "--yd",
      "Independent velocities, m values (default: zeros; a free flyer: body twist wx wy wz vx vy vz)" + format);
  if (accelerations)
    addVectorOption(app, cmd, "ydd", "--ydd", "Independent accelerations, m values (default: zeros)" + format);
}

void finishHybridCommand(CLI::App& app, HybridCommand& cmd) {
  CLI::Option* csv = app.add_option("--csv", cmd.csv, csvHelp(cmd))->check(CLI::ExistingFile);
  app.add_flag("--json", cmd.json, "Print one JSON object (full-precision numbers and the coordinate names)");
  for (const auto& [a, opt_a] : cmd.parsed) {
    csv->excludes(opt_a);
    for (const auto& [b, opt_b] : cmd.parsed) {
      if (a >= b) continue;
      const bool together = std::any_of(cmd.variants.begin(), cmd.variants.end(),
                                        [&](const Variant& v) { return usesKey(v, a) && usesKey(v, b); });
      if (!together) opt_a->excludes(opt_b);
    }
  }
  csv->excludes(app.get_option("--json"));  // CSV in, CSV out
}

std::string csvHelp(const HybridCommand& cmd) {
  std::set<std::string> keys;
  for (const Variant& v : cmd.variants)
    for (const InputSpec& s : v.inputs) keys.insert(s.key);
  std::string list;
  for (const Variant& v : cmd.variants)
    for (const InputSpec& s : v.inputs)
      if (keys.erase(s.key)) list += (list.empty() ? "" : ", ") + s.key + "_<name> (" + cmd.option.at(s.key) + ")";
  return "Run once per row of a CSV file instead of the vector options. The first line names the columns "
         "<vector>_<coordinate>: " +
         list +
         ", with the coordinate names of 'spindle info' (a free flyer's positions: <joint>_x _y _z _qx _qy _qz _qw). "
         "Columns may come in any order; a vector is given by all of its columns or by none (then zeros, where "
         "optional). Prints a CSV line per row, with a header of the same scheme.";
}

int runHybridCommand(const HybridCommand& cmd, std::ostream& out) {
  const HybridModel hm = loadHybrid(cmd.model);
  const HybridNames names(hm);
  return cmd.csv.empty() ? runSingle(cmd, hm, names, out) : runCsv(cmd, hm, names, out);
}

}  // namespace spindle::cli
