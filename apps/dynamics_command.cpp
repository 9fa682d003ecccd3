// `spindle dynamics MODEL --q ...`: inverse dynamics, mass matrix, bias and gravity at one state.

#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "json_writer.hpp"
#include "model_source.hpp"
#include "spindle/algorithms/crba.hpp"
#include "spindle/algorithms/rnea.hpp"
#include "spindle/error.hpp"
#include "text_table.hpp"
#include "vector_parse.hpp"

namespace spindle::cli {
namespace {

struct DynamicsArgs {
  ModelArgs model;
  std::string q;
  std::optional<std::string> v, a;
  bool json = false;
};

struct DynamicsResult {
  std::vector<std::string> names;  // velocity coordinates
  VectorX tau, bias, gravity;
  MatrixX M;
};

VectorX toEigen(const std::vector<double>& x) {
  return Eigen::Map<const VectorX>(x.data(), static_cast<Eigen::Index>(x.size()));
}

VectorX parseState(const Model& m, const char* option, const std::string& text, int size, const char* size_name) {
  const std::string reason = "model '" + m.name + "' has " + size_name + " = " + std::to_string(size);
  return toEigen(parseVectorOption(option, text, static_cast<std::size_t>(size), reason));
}

VectorX parseTangent(const Model& m, const char* option, const std::optional<std::string>& text) {
  if (!text) return VectorX::Zero(m.nv);
  VectorX x = parseState(m, option, *text, m.nv, "nv");
  checkTangent(m, x, option);
  return x;
}

DynamicsResult compute(const Model& m, const DynamicsArgs& args) {
  const VectorX q = parseState(m, "--q", args.q, m.nq, "nq");
  try {
    checkConfiguration(m, q);  // unit quaternion of a free flyer
  } catch (const Error& e) {
    throw Error("", "--q", e.what());
  }
  const VectorX v = parseTangent(m, "--v", args.v);
  const VectorX a = parseTangent(m, "--a", args.a);

  Data data(m);
  DynamicsResult r;
  r.names = m.velocityNames();
  r.tau = rnea(m, data, q, v, a);
  r.M = crba(m, data, q);
  r.bias = nonLinearEffects(m, data, q, v);
  r.gravity = generalizedGravity(m, data, q);
  return r;
}

void printJson(const DynamicsResult& r, std::ostream& out) {
  auto span = [](const VectorX& x) { return std::span<const double>(x.data(), static_cast<std::size_t>(x.size())); };
  JsonWriter j(out);
  j.beginObject();
  j.key("joints").strings(r.names);
  j.key("tau").numbers(span(r.tau));
  j.key("M").beginArray();
  for (Eigen::Index i = 0; i < r.M.rows(); ++i) {
    const VectorX row = r.M.row(i).transpose();
    j.numbers(span(row));
  }
  j.endArray();
  j.key("bias").numbers(span(r.bias));
  j.key("gravity").numbers(span(r.gravity));
  j.endObject();
  out << '\n';
}

void printText(const Model& m, const DynamicsResult& r, std::ostream& out) {
  out << "model '" << m.name << "' (" << m.source_file << "), nq = " << m.nq << ", nv = " << m.nv << '\n';
  out << "generalized forces [N m or N] (6 significant digits; --json gives full precision):\n";
  TextTable forces({{"joint"},
                    {"tau", TextTable::Align::Right},
                    {"bias", TextTable::Align::Right},
                    {"gravity", TextTable::Align::Right}});
  for (std::size_t k = 0; k < r.names.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    forces.addRow({r.names[k], formatShort(r.tau[i]), formatShort(r.bias[i]), formatShort(r.gravity[i])});
  }
  forces.print(out);

  out << "joint-space inertia M [kg m^2, kg m or kg] (row and column k = joint k):\n";
  std::vector<TextTable::Column> columns{{"joint"}};
  for (std::size_t k = 0; k < r.names.size(); ++k) columns.push_back({std::to_string(k), TextTable::Align::Right});
  TextTable mass(std::move(columns));
  for (std::size_t k = 0; k < r.names.size(); ++k) {
    std::vector<std::string> row{std::to_string(k) + " " + r.names[k]};
    for (Eigen::Index c = 0; c < r.M.cols(); ++c) row.push_back(formatShort(r.M(static_cast<Eigen::Index>(k), c)));
    mass.addRow(std::move(row));
  }
  mass.print(out);
}

}  // namespace

Command addDynamicsCommand(CLI::App& app) {
  auto args = std::make_shared<DynamicsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "dynamics", "Inverse dynamics tau = rnea(q, v, a), mass matrix M(q), bias C(q,v)v + g(q) and gravity g(q)");
  addModelArguments(*cmd, args->model);
  const char* format = "; numbers separated by commas or (quoted) spaces";
  cmd->add_option("--q", args->q, std::string("Configuration, nq values") + format)->required();
  cmd->add_option("--v", args->v, std::string("Velocity, nv values (default: zeros)") + format);
  cmd->add_option("--a", args->a, std::string("Acceleration, nv values (default: zeros)") + format);
  cmd->add_flag("--json", args->json,
                "Print one JSON object {joints, tau, M, bias, gravity} with full-precision numbers");
  return {cmd, [args] {
            const Model model = loadModel(args->model);
            const DynamicsResult r = compute(model, *args);
            if (args->json)
              printJson(r, std::cout);
            else
              printText(model, r, std::cout);
            return kOk;
          }};
}

}  // namespace spindle::cli
