// Bindings of the spanning-tree layer: Model, Data, the URDF loader and the tree algorithms.
// Results that live in Data are returned as read-only numpy views of it (no copy): they change on
// the next call with the same Data, so keep a .copy() if a value must survive.

#include <random>

#include "bindings.hpp"
#include "spindle/algorithms/aba.hpp"
#include "spindle/algorithms/center_of_mass.hpp"
#include "spindle/algorithms/configuration.hpp"
#include "spindle/algorithms/crba.hpp"
#include "spindle/algorithms/energy.hpp"
#include "spindle/algorithms/jacobian.hpp"
#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"

namespace spindle::python {
namespace {

using Ref = const Eigen::Ref<const VectorX>&;
constexpr auto kView = py::return_value_policy::reference_internal;

Eigen::Matrix4d homogeneous(const SE3& T) {
  Eigen::Matrix4d H = Eigen::Matrix4d::Identity();
  H.topLeftCorner<3, 3>() = T.R;
  H.topRightCorner<3, 1>() = T.p;
  return H;
}

/// One entry per velocity coordinate; a free flyer's six are unlimited (±inf).
VectorX limitsPerDof(const Model& model, double JointLimits::*field) {
  VectorX out = VectorX::Constant(model.nv, field == &JointLimits::lower ? -INFINITY : INFINITY);
  for (int i = 1; i < model.nbodies; ++i)
    if (model.joint_nv[i] == 1) out[model.idx_v[i]] = model.limits[i].*field;
  return out;
}

UrdfOptions urdfOptions(bool floating_base, bool strict, const std::vector<std::string>& joint_order) {
  UrdfOptions o;
  o.floating_base = floating_base;
  o.strict = strict;
  o.joint_order = joint_order;
  return o;
}

}  // namespace

void bindTree(py::module_& m) {
  py::enum_<ReferenceFrame>(m, "ReferenceFrame",
                            "Coordinates of a twist or Jacobian: BODY (the frame's own axes), SPACE (world axes, "
                            "velocity of the point at the world origin), WORLD_ALIGNED (world axes, velocity of "
                            "the frame origin).")
      .value("BODY", ReferenceFrame::Body)
      .value("SPACE", ReferenceFrame::Space)
      .value("WORLD_ALIGNED", ReferenceFrame::WorldAligned);

  py::class_<Model>(m, "Model", "A kinematic tree (the spanning tree of a hybrid robot). Body 0 is the world.")
      .def_readonly("name", &Model::name)
      .def_readonly("source_file", &Model::source_file)
      .def_readonly("nq", &Model::nq, "number of position coordinates")
      .def_readonly("nv", &Model::nv, "number of velocity coordinates (DOF)")
      .def_readonly("nbodies", &Model::nbodies, "bodies including the world (body 0)")
      .def_readonly("floating_base", &Model::floating_base)
      .def_readonly("warnings", &Model::warnings, "implausible data accepted at load")
      .def_readonly("parent", &Model::parent, "parent body of each body (-1 for the world)")
      .def_readonly("body_names", &Model::body_name)
      .def_readonly("joint_names", &Model::joint_name, "joint of each body ('' for the world)")
      .def_readwrite("gravity", &Model::gravity, "gravity in the world frame [m/s^2]")
      .def_readwrite("armature", &Model::armature, "rotor inertia added to the diagonal of M [kg m^2, kg]")
      .def_property_readonly("frame_names",
                             [](const Model& mo) {
                               std::vector<std::string> names;
                               for (const Frame& f : mo.frames) names.push_back(f.name);
                               return names;
                             })
      .def_property_readonly(
          "frame_bodies",
          [](const Model& mo) {
            std::vector<int> bodies;
            for (const Frame& f : mo.frames) bodies.push_back(f.body);
            return bodies;
          },
          "body each frame is attached to (frames are the URDF links, fixed ones included)")
      .def_property_readonly("velocity_names", &Model::velocityNames, "one name per velocity coordinate")
      .def_property_readonly(
          "lower_limits", [](const Model& mo) { return limitsPerDof(mo, &JointLimits::lower); },
          "URDF lower position limit per velocity coordinate [rad or m]")
      .def_property_readonly(
          "upper_limits", [](const Model& mo) { return limitsPerDof(mo, &JointLimits::upper); },
          "URDF upper position limit per velocity coordinate [rad or m]")
      .def_property_readonly(
          "velocity_limits", [](const Model& mo) { return limitsPerDof(mo, &JointLimits::velocity); },
          "URDF velocity limit per velocity coordinate [rad/s or m/s]")
      .def_property_readonly(
          "effort_limits", [](const Model& mo) { return limitsPerDof(mo, &JointLimits::effort); },
          "URDF effort limit per velocity coordinate [N m or N]")
      .def_property_readonly(
          "body_masses",
          [](const Model& mo) {
            VectorX out(mo.nbodies);
            for (int i = 0; i < mo.nbodies; ++i) out[i] = mo.inertia[i].mass();
            return out;
          },
          "mass of each body with its fixed children folded in [kg]")
      .def_property_readonly(
          "body_centers_of_mass",
          [](const Model& mo) {
            MatrixX out(mo.nbodies, 3);
            for (int i = 0; i < mo.nbodies; ++i) out.row(i) = mo.inertia[i].com().transpose();
            return out;
          },
          "centre of mass of each body in its body frame [m] (nbodies x 3; zeros if massless)")
      .def("mass", &Model::mass, "total mass [kg]")
      .def("neutral", &Model::neutral, "the zero configuration (identity quaternion for a free flyer)")
      .def("body_index", &Model::bodyIndex, py::arg("link"))
      .def("joint_index", &Model::jointIndex, py::arg("joint"))
      .def("frame_index", &Model::frameIndex, py::arg("frame"))
      .def("__repr__", [](const Model& mo) {
        return "<spindle.Model '" + mo.name + "' nq=" + std::to_string(mo.nq) + " nv=" + std::to_string(mo.nv) + ">";
      });

  py::class_<Data>(m, "Data", "Workspace and results of the tree algorithms for one Model (one per thread).")
      .def(py::init<const Model&>(), py::arg("model"))
      .def_property_readonly(
          "tau", [](const Data& d) -> const VectorX& { return d.tau; }, kView)
      .def_property_readonly(
          "M", [](const Data& d) -> const MatrixX& { return d.M; }, kView)
      .def_property_readonly(
          "nle", [](const Data& d) -> const VectorX& { return d.nle; }, kView)
      .def_property_readonly(
          "g", [](const Data& d) -> const VectorX& { return d.g; }, kView)
      .def_property_readonly(
          "ddq", [](const Data& d) -> const VectorX& { return d.ddq; }, kView)
      .def_property_readonly(
          "com", [](const Data& d) -> const Vector3& { return d.com; }, kView)
      .def_property_readonly(
          "Jcom", [](const Data& d) -> const Eigen::Matrix<double, 3, Eigen::Dynamic>& { return d.Jcom; }, kView);

  m.def(
      "load_urdf",
      [](const std::string& path, bool floating_base, bool strict, const std::vector<std::string>& joint_order) {
        return loadUrdf(path, urdfOptions(floating_base, strict, joint_order));
      },
      py::arg("path"), py::arg("floating_base") = false, py::arg("strict") = false,
      py::arg("joint_order") = std::vector<std::string>{},
      "Loads a URDF as a tree. floating_base adds a free flyer (q: x y z qx qy qz qw, v: body twist).");
  m.def(
      "load_urdf_string",
      [](const std::string& xml, const std::string& source_name, bool floating_base, bool strict) {
        return loadUrdfString(xml, source_name, urdfOptions(floating_base, strict, {}));
      },
      py::arg("xml"), py::arg("source_name") = "<string>", py::arg("floating_base") = false, py::arg("strict") = false);

  m.def(
      "integrate", [](const Model& mo, Ref q, Ref v, double dt) { return integrate(mo, q, v, dt); }, py::arg("model"),
      py::arg("q"), py::arg("v"), py::arg("dt") = 1.0, "q ⊕ v dt on the configuration space");
  m.def("difference", &difference, py::arg("model"), py::arg("q0"), py::arg("q1"), "v with q0 ⊕ v = q1");
  m.def(
      "random_configuration",
      [](const Model& mo, unsigned seed) {
        std::mt19937 rng(seed);
        return randomConfiguration(mo, rng);
      },
      py::arg("model"), py::arg("seed") = 0u);

  m.def(
      "forward_kinematics",
      [](const Model& mo, Data& d, Ref q, std::optional<VectorX> v, std::optional<VectorX> a) {
        if (a && !v) throw Error("forward_kinematics: a needs v");
        if (a)
          forwardKinematics(mo, d, q, *v, *a);
        else if (v)
          forwardKinematics(mo, d, q, *v);
        else
          forwardKinematics(mo, d, q);
        updateFramePlacements(mo, d);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v") = py::none(), py::arg("a") = py::none(),
      "Body poses (and twists, accelerations) and every frame's placement at q.");
  m.def(
      "frame_placement",
      [](const Model& mo, const Data& d, const py::object& frame) {
        return homogeneous(framePlacement(mo, d, frameArg(mo, frame)));
      },
      py::arg("model"), py::arg("data"), py::arg("frame"),
      "4x4 pose of a frame in the world [m], after forward_kinematics.");
  m.def(
      "frame_velocity",
      [](const Model& mo, const Data& d, const py::object& frame, ReferenceFrame ref) {
        return frameVelocity(mo, d, frameArg(mo, frame), ref).toVector();
      },
      py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("ref") = ReferenceFrame::WorldAligned,
      "Twist (ω [rad/s], v [m/s]) of a frame, after forward_kinematics with v.");
  m.def(
      "frame_jacobian",
      [](const Model& mo, Data& d, Ref q, const py::object& frame, ReferenceFrame ref) {
        forwardKinematics(mo, d, q);
        Matrix6X J = Matrix6X::Zero(6, mo.nv);
        frameJacobian(mo, d, frameArg(mo, frame), ref, J);
        return J;
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"), py::arg("ref") = ReferenceFrame::WorldAligned,
      "6 x nv Jacobian: twist (ω, v) of the frame = J v, in the coordinates of ref.");

  m.def(
      "rnea",
      [](const Model& mo, Data& d, Ref q, Ref v, Ref a, const std::optional<MatrixX>& f_ext) -> const VectorX& {
        const auto f = externalForces(mo, f_ext);
        return rnea(mo, d, q, v, a, f ? &*f : nullptr);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("a"), py::arg("f_ext") = py::none(),
      py::return_value_policy::reference, py::keep_alive<0, 2>(),
      "Inverse dynamics τ = M a + C v + g − Σ Jᵀ W_ext [N m, N]; a view of data.tau. f_ext: (nbodies, 6) wrenches "
      "(n, f) on each body in its own frame.");
  m.def("nonlinear_effects", &nonLinearEffects, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"),
        py::return_value_policy::reference, py::keep_alive<0, 2>(), "C(q, v) v + g(q); a view of data.nle");
  m.def("generalized_gravity", &generalizedGravity, py::arg("model"), py::arg("data"), py::arg("q"),
        py::return_value_policy::reference, py::keep_alive<0, 2>(), "g(q) [N m, N]; a view of data.g");
  m.def("crba", &crba, py::arg("model"), py::arg("data"), py::arg("q"), py::return_value_policy::reference,
        py::keep_alive<0, 2>(), "Joint-space inertia M(q) (symmetric, nv x nv); a view of data.M");
  m.def(
      "aba",
      [](const Model& mo, Data& d, Ref q, Ref v, Ref tau, const std::optional<MatrixX>& f_ext) -> const VectorX& {
        const auto f = externalForces(mo, f_ext);
        return aba(mo, d, q, v, tau, f ? &*f : nullptr);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("tau"), py::arg("f_ext") = py::none(),
      py::return_value_policy::reference, py::keep_alive<0, 2>(),
      "Forward dynamics by the articulated-body algorithm; a view of data.ddq.");
  m.def(
      "center_of_mass", [](const Model& mo, Data& d, Ref q) -> Vector3 { return centerOfMass(mo, d, q); },
      py::arg("model"), py::arg("data"), py::arg("q"), "centre of mass in the world [m]");
  m.def("jacobian_center_of_mass", &jacobianCenterOfMass, py::arg("model"), py::arg("data"), py::arg("q"),
        py::return_value_policy::reference, py::keep_alive<0, 2>(), "3 x nv: ċom = J v; a view of data.Jcom");
  m.def("kinetic_energy", &kineticEnergy, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "[J]");
  m.def("potential_energy", &potentialEnergy, py::arg("model"), py::arg("data"), py::arg("q"),
        "gravitational potential energy relative to the world origin [J]");
}

}  // namespace spindle::python
