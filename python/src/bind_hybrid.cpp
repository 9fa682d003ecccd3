// Bindings of the hybrid layer: HybridModel with its modules, HybridData, and the algorithms of
// chapter 7 in independent (y), spanning-tree (q) and actuation (u) coordinates.

#include "bindings.hpp"
#include "spindle/error.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "spindle/hybrid/constraint_embedding.hpp"
#include "spindle/hybrid/forward_dynamics.hpp"
#include "spindle/hybrid/hybrid_model.hpp"

namespace spindle::python {
namespace {

using Ref = const Eigen::Ref<const VectorX>&;
constexpr auto kView = py::return_value_policy::reference_internal;

/// A module seen from Python: the model it belongs to (kept alive by the handle) and its index.
/// Modules are immutable and shared; their per-call state lives in HybridData.
struct ModuleHandle {
  const HybridModel* model;
  int index;
  const Submechanism& mod() const { return *model->modules[index]; }
};

ModuleHandle moduleArg(const HybridModel& hm, const py::object& module) {
  if (py::isinstance<py::str>(module)) return {&hm, hm.moduleIndex(module.cast<std::string>())};
  const int index = module.cast<int>();
  if (index < 0 || index >= hm.moduleCount())
    throw ModelError(hm.submechanism_file, "module " + std::to_string(index),
                     "no such module index (the model has " + std::to_string(hm.moduleCount()) + " modules)");
  return {&hm, index};
}

void checkSize(Ref v, Eigen::Index n, const char* what) {
  if (v.size() != n)
    throw Error(std::string(what) + " has " + std::to_string(v.size()) + " entries, expected " + std::to_string(n));
}

HybridOptions hybridOptions(bool strict, bool module_urdf_as_given) {
  HybridOptions o;
  o.strict = strict;
  o.module_urdf_as_given = module_urdf_as_given;
  return o;
}

VectorX zerosOr(const std::optional<VectorX>& v, int n) { return v ? *v : VectorX::Zero(n); }

}  // namespace

void bindHybrid(py::module_& m) {
  py::class_<ModuleHandle>(m, "Module", "One submechanism of a hybrid model (book §7.3).")
      .def_property_readonly("index", [](const ModuleHandle& h) { return h.index; })
      .def_property_readonly("name", [](const ModuleHandle& h) { return h.mod().spec().name; })
      .def_property_readonly("contextual_name", [](const ModuleHandle& h) { return h.mod().spec().contextual_name; })
      .def_property_readonly("label", [](const ModuleHandle& h) { return h.mod().spec().label(); })
      .def_property_readonly(
          "type", [](const ModuleHandle& h) { return h.mod().spec().type; },
          "the type as written in the submechanism file")
      .def_property_readonly("canonical_type", [](const ModuleHandle& h) { return h.mod().typeName(); })
      .def_property_readonly("file_path", [](const ModuleHandle& h) { return h.mod().spec().file_path; })
      .def_property_readonly("is_serial", [](const ModuleHandle& h) { return h.mod().isSerial(); })
      .def_property_readonly(
          "n", [](const ModuleHandle& h) { return h.mod().n(); }, "spanning-tree DOF")
      .def_property_readonly(
          "m", [](const ModuleHandle& h) { return h.mod().m(); }, "independent DOF")
      .def_property_readonly(
          "p", [](const ModuleHandle& h) { return h.mod().p(); }, "actuators")
      .def_property_readonly("nq", [](const ModuleHandle& h) { return h.mod().nq(); })
      .def_property_readonly("nqy", [](const ModuleHandle& h) { return h.mod().nqy(); })
      .def_property_readonly("loops", [](const ModuleHandle& h) { return h.mod().loops(); })
      .def_property_readonly(
          "joints", [](const ModuleHandle& h) { return h.mod().spec().spanning_tree; },
          "spanning-tree joints q_i in the module's order")
      .def_property_readonly("independent_joints", [](const ModuleHandle& h) { return h.mod().spec().independent; })
      .def_property_readonly("active_joints", [](const ModuleHandle& h) { return h.mod().spec().active; })
      .def_property_readonly(
          "active_index", [](const ModuleHandle& h) { return h.mod().activeIndex(); },
          "indices into the module's joints of the actuated ones (u_i = Q q_i)")
      .def_property_readonly("notes", [](const ModuleHandle& h) { return h.mod().notes(); })
      .def_property_readonly("q_offset", [](const ModuleHandle& h) { return h.model->q_offset[h.index]; })
      .def_property_readonly("v_offset", [](const ModuleHandle& h) { return h.model->v_offset[h.index]; })
      .def_property_readonly("y_offset", [](const ModuleHandle& h) { return h.model->y_offset[h.index]; })
      .def_property_readonly("yd_offset", [](const ModuleHandle& h) { return h.model->yd_offset[h.index]; })
      .def_property_readonly("u_offset", [](const ModuleHandle& h) { return h.model->u_offset[h.index]; })
      .def("__repr__", [](const ModuleHandle& h) {
        return "<spindle.Module " + h.mod().spec().label() + " " + h.mod().typeName() +
               " n=" + std::to_string(h.mod().n()) + " m=" + std::to_string(h.mod().m()) +
               " p=" + std::to_string(h.mod().p()) + ">";
      });

  py::class_<HybridModel>(m, "HybridModel", "A series-parallel hybrid robot: spanning tree and modules.")
      .def_property_readonly(
          "tree", [](const HybridModel& hm) -> const Model& { return hm.tree; }, kView)
      .def_property_readonly("n", &HybridModel::n, "spanning-tree DOF")
      .def_readonly("m", &HybridModel::m, "independent DOF")
      .def_readonly("p", &HybridModel::p, "actuators")
      .def_readonly("nqy", &HybridModel::nqy, "independent position coordinates")
      .def_readonly("loops", &HybridModel::loops, "independent closed loops")
      .def_readonly("y_names", &HybridModel::y_names)
      .def_readonly("u_names", &HybridModel::u_names)
      .def_readonly("urdf_file", &HybridModel::urdf_file)
      .def_readonly("submechanism_file", &HybridModel::submechanism_file)
      .def_readonly("warnings", &HybridModel::warnings)
      .def_property_readonly(
          "modules",
          [](const HybridModel& hm) {
            std::vector<ModuleHandle> out;
            for (int i = 0; i < hm.moduleCount(); ++i) out.push_back({&hm, i});
            return out;
          },
          py::keep_alive<0, 1>(), "the modules in file order")
      .def(
          "module", [](const HybridModel& hm, const py::object& which) { return moduleArg(hm, which); },
          py::arg("name_or_index"), py::keep_alive<0, 1>())
      .def("neutral_y", &HybridModel::neutralY, "every module at its reference configuration")
      .def("__repr__", [](const HybridModel& hm) {
        return "<spindle.HybridModel '" + hm.tree.name + "' n=" + std::to_string(hm.n()) +
               " m=" + std::to_string(hm.m) + " p=" + std::to_string(hm.p) +
               " modules=" + std::to_string(hm.moduleCount()) + ">";
      });

  py::class_<HybridData>(m, "HybridData", "Workspace and results of the hybrid algorithms (one per thread).")
      .def(py::init<const HybridModel&>(), py::arg("model"))
      .def_property_readonly(
          "tree", [](HybridData& d) -> Data& { return d.tree; }, kView)
      .def_property_readonly(
          "y", [](const HybridData& d) -> const VectorX& { return d.y; }, kView)
      .def_property_readonly(
          "yd", [](const HybridData& d) -> const VectorX& { return d.yd; }, kView)
      .def_property_readonly(
          "ydd", [](const HybridData& d) -> const VectorX& { return d.ydd; }, kView)
      .def_property_readonly(
          "q", [](const HybridData& d) -> const VectorX& { return d.q; }, kView)
      .def_property_readonly(
          "qd", [](const HybridData& d) -> const VectorX& { return d.qd; }, kView)
      .def_property_readonly(
          "qdd", [](const HybridData& d) -> const VectorX& { return d.qdd; }, kView)
      .def_property_readonly(
          "u", [](const HybridData& d) -> const VectorX& { return d.u; }, kView)
      .def_property_readonly(
          "ud", [](const HybridData& d) -> const VectorX& { return d.ud; }, kView)
      .def_property_readonly(
          "udd", [](const HybridData& d) -> const VectorX& { return d.udd; }, kView)
      .def_property_readonly(
          "tau", [](const HybridData& d) -> const VectorX& { return d.tau; }, kView, "spanning-tree forces [N m, N]")
      .def_property_readonly(
          "tau_y", [](const HybridData& d) -> const VectorX& { return d.tau_y; }, kView, "independent-joint forces")
      .def_property_readonly(
          "tau_u", [](const HybridData& d) -> const VectorX& { return d.tau_u; }, kView, "actuator forces [N, N m]")
      .def_property_readonly(
          "Hy", [](const HybridData& d) -> const MatrixX& { return d.Hy; }, kView)
      .def_property_readonly(
          "Hu", [](const HybridData& d) -> const MatrixX& { return d.Hu; }, kView)
      .def(
          "module_q", [](const HybridData& d, int i) -> const VectorX& { return d.modules.at(i).q; }, kView,
          py::arg("module"), "the module's spanning-tree positions from the last closure")
      .def(
          "module_G", [](const HybridData& d, int i) -> const MatrixX& { return d.modules.at(i).G; }, kView,
          py::arg("module"), "∂q_i/∂y_i (n_i x m_i) from the last closure")
      .def(
          "module_g", [](const HybridData& d, int i) -> const VectorX& { return d.modules.at(i).g; }, kView,
          py::arg("module"), "Ġ ẏ of the module (q̈_i = G ÿ_i + g_i)")
      .def(
          "module_Gu", [](const HybridData& d, int i) -> const MatrixX& { return d.modules.at(i).Gu; }, kView,
          py::arg("module"), "∂u_i/∂y_i (p_i x m_i): u̇_i = G_u ẏ_i");

  m.def(
      "load_hybrid",
      [](const std::string& urdf, const std::string& submechanisms, bool strict, bool as_given) {
        return loadHybridModel(urdf, submechanisms, hybridOptions(strict, as_given));
      },
      py::arg("urdf"), py::arg("submechanisms"), py::arg("strict") = false, py::arg("module_urdf_as_given") = false,
      "Loads a hybrid model from a spanning-tree URDF and a submechanism YAML file.");
  m.def(
      "load_smurf",
      [](const std::string& smurf, bool strict, bool as_given) {
        return loadSmurfModel(smurf, hybridOptions(strict, as_given));
      },
      py::arg("smurf"), py::arg("strict") = false, py::arg("module_urdf_as_given") = false);

  m.def(
      "module_closure",
      [](const HybridModel& hm, HybridData& hd, const py::object& module, Ref y, std::optional<VectorX> yd) {
        const ModuleHandle h = moduleArg(hm, module);
        checkSize(y, h.mod().nqy(), "y of the module");
        const VectorX ydv = zerosOr(yd, h.mod().m());
        checkSize(ydv, h.mod().m(), "yd of the module");
        h.mod().closure(y, ydv, hd.modules[h.index]);
      },
      py::arg("model"), py::arg("data"), py::arg("module"), py::arg("y"), py::arg("yd") = py::none(),
      "Closes one module's loops at its own y_i: data.module_q/G/g/Gu(i) afterwards.");
  m.def(
      "module_forward_kinematics",
      [](const HybridModel& hm, HybridData& hd, const py::object& module, Ref u) -> VectorX {
        const ModuleHandle h = moduleArg(hm, module);
        checkSize(u, h.mod().p(), "u of the module");
        h.mod().independentFromActuated(u, hd.modules[h.index]);
        return hd.modules[h.index].y;
      },
      py::arg("model"), py::arg("data"), py::arg("module"), py::arg("u"),
      "y_i of one module from its actuator positions u_i (the assembly mode continuous with the last state).");

  m.def(
      "system_state",
      [](const HybridModel& hm, HybridData& hd, Ref y, std::optional<VectorX> yd, std::optional<VectorX> ydd) {
        systemState(hm, hd, y, zerosOr(yd, hm.m), zerosOr(ydd, hm.m));
      },
      py::arg("model"), py::arg("data"), py::arg("y"), py::arg("yd") = py::none(), py::arg("ydd") = py::none(),
      "(y, ẏ, ÿ) → data.q/qd/qdd (tree) and data.u/ud/udd (actuators).");
  m.def(
      "forward_system_state",
      [](const HybridModel& hm, HybridData& hd, Ref u, std::optional<VectorX> ud, std::optional<VectorX> udd) {
        forwardSystemState(hm, hd, u, zerosOr(ud, hm.p), zerosOr(udd, hm.p));
      },
      py::arg("model"), py::arg("data"), py::arg("u"), py::arg("ud") = py::none(), py::arg("udd") = py::none(),
      "Actuator state → data.y/yd/ydd and the tree state.");
  m.def(
      "inverse_dynamics",
      [](const HybridModel& hm, HybridData& hd, Ref y, Ref yd, Ref ydd,
         const std::optional<MatrixX>& f_ext) -> const VectorX& {
        const auto f = externalForces(hm.tree, f_ext);
        inverseDynamics(hm, hd, y, yd, ydd, f ? &*f : nullptr);
        return hd.tau_u;
      },
      py::arg("model"), py::arg("data"), py::arg("y"), py::arg("yd"), py::arg("ydd"), py::arg("f_ext") = py::none(),
      py::return_value_policy::reference, py::keep_alive<0, 2>(),
      "Actuator forces τ_u [N, N m] (a view of data.tau_u); data.tau and data.tau_y are filled too.");
  m.def(
      "actuator_forces_from_independent",
      [](const HybridModel& hm, HybridData& hd, Ref tau_y) -> const VectorX& {
        actuatorForcesFromIndependent(hm, hd, tau_y);
        return hd.tau_u;
      },
      py::arg("model"), py::arg("data"), py::arg("tau_y"), py::return_value_policy::reference, py::keep_alive<0, 2>());
  m.attr("FORWARD_DYNAMICS_METHODS") = forwardDynamicsMethodNames();
  m.def(
      "automatic_forward_dynamics_method",
      [](const HybridModel& hm) { return forwardDynamicsMethodName(automaticForwardDynamicsMethod(hm)); },
      py::arg("model"), "the method method='auto' picks for this model");
  m.def(
      "forward_dynamics",
      [](const HybridModel& hm, HybridData& hd, Ref y, Ref yd, Ref tau_u, const std::optional<MatrixX>& f_ext,
         const std::string& method) -> const VectorX& {
        const auto f = externalForces(hm.tree, f_ext);
        forwardDynamics(hm, hd, y, yd, tau_u, parseForwardDynamicsMethod(method), f ? &*f : nullptr);
        return hd.ydd;
      },
      py::arg("model"), py::arg("data"), py::arg("y"), py::arg("yd"), py::arg("tau_u"), py::arg("f_ext") = py::none(),
      py::arg("method") = "auto", py::return_value_policy::reference, py::keep_alive<0, 2>(),
      "ÿ under actuator forces τ_u (a view of data.ydd); data.qdd and data.udd are filled too. method: 'auto', "
      "'direct' (eq. 7.36), 'embedding' (chapter 8, O(n)) or 'implicit' (cut-joint constraints, eq. 7.30).");
  m.def(
      "forward_dynamics_independent",
      [](const HybridModel& hm, HybridData& hd, Ref y, Ref yd, Ref tau_y, const std::optional<MatrixX>& f_ext,
         const std::string& method) -> const VectorX& {
        const auto f = externalForces(hm.tree, f_ext);
        forwardDynamicsIndependent(hm, hd, y, yd, tau_y, parseForwardDynamicsMethod(method), f ? &*f : nullptr);
        return hd.ydd;
      },
      py::arg("model"), py::arg("data"), py::arg("y"), py::arg("yd"), py::arg("tau_y"), py::arg("f_ext") = py::none(),
      py::arg("method") = "auto", py::return_value_policy::reference, py::keep_alive<0, 2>());
  m.def(
      "apply_inverse_independent_mass_matrix",
      [](const HybridModel& hm, HybridData& hd, Ref y, Ref v) {
        VectorX out(hm.m);
        applyInverseIndependentMassMatrix(hm, hd, y, v, out);
        return out;
      },
      py::arg("model"), py::arg("data"), py::arg("y"), py::arg("v"),
      "H_y⁻¹ v by the factorisation of the constraint-embedding recursion (eq. 8.26), without forming H_y.");
  m.def("independent_mass_matrix", &independentMassMatrix, py::arg("model"), py::arg("data"), py::arg("y"),
        py::return_value_policy::reference, py::keep_alive<0, 2>(), "H_y = Gᵀ M G (m x m); a view of data.Hy");
  m.def("actuation_mass_matrix", &actuationMassMatrix, py::arg("model"), py::arg("data"), py::arg("y"),
        py::return_value_policy::reference, py::keep_alive<0, 2>(), "H_u (m x m); a view of data.Hu");
  m.def(
      "frame_jacobian_independent",
      [](const HybridModel& hm, HybridData& hd, Ref y, const py::object& frame, ReferenceFrame ref) {
        systemState(hm, hd, y, VectorX::Zero(hm.m), VectorX::Zero(hm.m));
        Matrix6X J = Matrix6X::Zero(6, hm.m);
        frameJacobianIndependent(hm, hd, frameArg(hm.tree, frame), ref, J);
        return J;
      },
      py::arg("model"), py::arg("data"), py::arg("y"), py::arg("frame"), py::arg("ref") = ReferenceFrame::WorldAligned,
      "6 x m: twist (ω, v) of the frame = J_y ẏ, in the coordinates of ref.");
  m.def(
      "frame_jacobian_actuation",
      [](const HybridModel& hm, HybridData& hd, Ref y, const py::object& frame, ReferenceFrame ref) {
        systemState(hm, hd, y, VectorX::Zero(hm.m), VectorX::Zero(hm.m));
        Matrix6X J = Matrix6X::Zero(6, hm.m);
        frameJacobianActuation(hm, hd, frameArg(hm.tree, frame), ref, J);
        return J;
      },
      py::arg("model"), py::arg("data"), py::arg("y"), py::arg("frame"), py::arg("ref") = ReferenceFrame::WorldAligned,
      "6 x m: twist of the frame = J_u (base twist, u̇); free-flyer columns stay base twists.");
  m.def(
      "com_jacobian_independent",
      [](const HybridModel& hm, HybridData& hd, Ref y) {
        systemState(hm, hd, y, VectorX::Zero(hm.m), VectorX::Zero(hm.m));
        Eigen::Matrix<double, 3, Eigen::Dynamic> J = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, hm.m);
        comJacobianIndependent(hm, hd, J);
        return J;
      },
      py::arg("model"), py::arg("data"), py::arg("y"), "3 x m: ċom = J ẏ [m per rad or m]");
  m.def(
      "inverse_statics",
      [](const HybridModel& hm, HybridData& hd, Ref y, const std::optional<MatrixX>& f_ext) -> const VectorX& {
        const auto f = externalForces(hm.tree, f_ext);
        inverseStatics(hm, hd, y, f ? &*f : nullptr);
        return hd.tau_u;
      },
      py::arg("model"), py::arg("data"), py::arg("y"), py::arg("f_ext") = py::none(),
      py::return_value_policy::reference, py::keep_alive<0, 2>(),
      "Actuator forces holding the robot at y against gravity and f_ext [N, N m]; a view of data.tau_u.");
}

}  // namespace spindle::python
