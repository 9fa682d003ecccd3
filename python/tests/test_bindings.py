"""The bindings return the C++ library's numbers: compared with the spindle CLI (same library,
another path through it), with identities between algorithms, and with finite differences."""

import numpy as np
import pytest

import spindle
from conftest import model_path, run_cli, vec

RNG = np.random.default_rng(7)


def rel(a, b):
    return np.max(np.abs(np.asarray(a) - np.asarray(b))) / max(1.0, np.max(np.abs(b)))


def test_inverse_dynamics_equals_cli(hybrid):
    name, hm, files, y = hybrid
    hd = spindle.HybridData(hm)
    yd, ydd = RNG.uniform(-1, 1, hm.m), RNG.uniform(-1, 1, hm.m)
    tau_u = np.array(spindle.inverse_dynamics(hm, hd, y, yd, ydd))
    ref = run_cli("idyn", *files, "--y", vec(y), "--yd", vec(yd), "--ydd", vec(ydd))
    assert rel(tau_u, ref["tau_u"]) < 1e-12
    assert rel(hd.tau_y, ref["tau_y"]) < 1e-12
    assert rel(hd.tau, ref["tau"]) < 1e-12
    assert list(hm.y_names) == ref["y_names"] and list(hm.u_names) == ref["u_names"]


def test_forward_dynamics_equals_cli_and_inverts_inverse_dynamics(hybrid):
    name, hm, files, y = hybrid
    hd = spindle.HybridData(hm)
    yd, tau_u = RNG.uniform(-1, 1, hm.m), RNG.uniform(-50, 50, hm.p)
    ydd = np.array(spindle.forward_dynamics(hm, hd, y, yd, tau_u))
    ref = run_cli("fdyn", *files, "--y", vec(y), "--yd", vec(yd), "--tau", vec(tau_u))
    assert rel(ydd, ref["ydd"]) < 1e-12
    back = spindle.inverse_dynamics(hm, hd, y, yd, ydd)
    assert rel(back, tau_u) < 1e-9


def test_system_state_equals_cli(hybrid):
    name, hm, files, y = hybrid
    hd = spindle.HybridData(hm)
    yd = RNG.uniform(-1, 1, hm.m)
    spindle.system_state(hm, hd, y, yd)
    ref = run_cli("state", *files, "--y", vec(y), "--yd", vec(yd))
    assert rel(hd.q, ref["q"]) < 1e-12 and rel(hd.qd, ref["qd"]) < 1e-12
    assert rel(hd.u, ref["u"]) < 1e-12 and rel(hd.ud, ref["ud"]) < 1e-12
    # Forward system state from the actuators returns the same y.
    hd2 = spindle.HybridData(hm)
    spindle.forward_system_state(hm, hd2, np.array(hd.u), np.array(hd.ud))
    assert rel(hd2.y, y) < 1e-9 and rel(hd2.yd, yd) < 1e-8


def test_mass_matrices_and_statics_are_consistent(hybrid):
    name, hm, files, y = hybrid
    hd = spindle.HybridData(hm)
    Hy = np.array(spindle.independent_mass_matrix(hm, hd, y))
    assert Hy.shape == (hm.m, hm.m) and np.allclose(Hy, Hy.T, atol=1e-12)
    # H_y column k is the ID response to a unit ÿ_k minus the bias.
    zero = np.zeros(hm.m)
    spindle.inverse_dynamics(hm, hd, y, zero, zero)
    bias = np.array(hd.tau_y)
    for k in range(hm.m):
        e = np.zeros(hm.m)
        e[k] = 1.0
        spindle.inverse_dynamics(hm, hd, y, zero, e)
        assert rel(np.array(hd.tau_y) - bias, Hy[:, k]) < 1e-10
    statics = np.array(spindle.inverse_statics(hm, hd, y))
    spindle.inverse_dynamics(hm, hd, y, zero, zero)
    assert rel(statics, hd.tau_u) < 1e-12
    # H_u = G_u⁻ᵀ H_y G_u⁻¹ with the block-diagonal G_u of the modules.
    Hu = np.array(spindle.actuation_mass_matrix(hm, hd, y))
    Gu = np.zeros((hm.m, hm.m))
    for mod in hm.modules:
        rows = slice(mod.u_offset, mod.u_offset + mod.p)
        cols = slice(mod.yd_offset, mod.yd_offset + mod.m)
        Gu[rows, cols] = hd.module_Gu(mod.index)
    Gu_inv = np.linalg.inv(Gu)
    assert rel(Hu, Gu_inv.T @ Hy @ Gu_inv) < 1e-10


def test_jacobians_match_finite_differences(hybrid):
    name, hm, files, y = hybrid
    hd = spindle.HybridData(hm)
    frame = hm.tree.frame_names[-1]
    Jy = spindle.frame_jacobian_independent(hm, hd, y, frame, spindle.ReferenceFrame.WORLD_ALIGNED)
    assert Jy.shape == (6, hm.m) and Jy.dtype == np.float64

    def position(yy):
        spindle.system_state(hm, hd, yy)
        spindle.forward_kinematics(hm.tree, hd.tree, hd.q)
        return spindle.frame_placement(hm.tree, hd.tree, frame)[:3, 3].copy()

    h = 1e-6
    for k in range(hm.m):
        e = np.zeros(hm.m)
        e[k] = h
        fd = (position(y + e) - position(y - e)) / (2 * h)
        assert np.allclose(Jy[3:, k], fd, atol=1e-7), (name, k)
    # Actuation space: J_u = J_y G_u^-1 (module by module).
    Ju = spindle.frame_jacobian_actuation(hm, hd, y, frame)
    spindle.system_state(hm, hd, y)
    for mod in hm.modules:
        if mod.p == mod.m and mod.m > 0:
            cols = slice(mod.yd_offset, mod.yd_offset + mod.m)
            assert rel(Ju[:, cols] @ hd.module_Gu(mod.index), Jy[:, cols]) < 1e-10
    Jc = spindle.com_jacobian_independent(hm, hd, y)
    assert Jc.shape == (3, hm.m)


def test_tree_algorithms_against_each_other():
    t = spindle.load_urdf(model_path("arc-opt-wbc/models/kuka/urdf/kuka_iiwa.urdf"))
    d = spindle.Data(t)
    q, v, a = RNG.uniform(-1, 1, t.nq), RNG.uniform(-1, 1, t.nv), RNG.uniform(-1, 1, t.nv)
    M = np.array(spindle.crba(t, d, q))
    nle = np.array(spindle.nonlinear_effects(t, d, q, v))
    tau = np.array(spindle.rnea(t, d, q, v, a))
    assert rel(M @ a + nle, tau) < 1e-12
    assert rel(spindle.aba(t, d, q, v, tau), a) < 1e-10
    g = np.array(spindle.generalized_gravity(t, d, q))
    assert rel(spindle.rnea(t, d, q, np.zeros(t.nv), np.zeros(t.nv)), g) < 1e-12
    ref = run_cli("dynamics", model_path("arc-opt-wbc/models/kuka/urdf/kuka_iiwa.urdf"), "--q", vec(q), "--v", vec(v),
                  "--a", vec(a))
    assert rel(tau, ref["tau"]) < 1e-12 and rel(M, ref["M"]) < 1e-12
    # Kinetic energy is ½ vᵀ M v.
    assert abs(spindle.kinetic_energy(t, d, q, v) - 0.5 * v @ M @ v) < 1e-10
    # External wrenches: τ(W) = τ − Jᵀ W for a wrench on the last body, in its own frame.
    W = np.zeros((t.nbodies, 6))
    W[-1] = RNG.uniform(-5, 5, 6)
    tau_w = np.array(spindle.rnea(t, d, q, v, a, W))
    J = spindle.frame_jacobian(t, d, q, t.body_names[-1], spindle.ReferenceFrame.BODY)
    assert rel(tau_w, tau - J.T @ W[-1]) < 1e-10


def test_results_are_read_only_views_of_the_data():
    t = spindle.load_urdf(model_path("arc-opt-wbc/models/kuka/urdf/kuka_iiwa.urdf"))
    d = spindle.Data(t)
    q = np.zeros(t.nq)
    tau = spindle.rnea(t, d, q, q, q)
    assert not tau.flags.writeable
    assert np.shares_memory(tau, d.tau), "rnea returns a view of data.tau, not a copy"
    M = spindle.crba(t, d, q)
    assert M.shape == (7, 7) and M.dtype == np.float64 and np.shares_memory(M, d.M)
    with pytest.raises(ValueError):
        tau[0] = 1.0
    # Inputs of another dtype or a list are converted.
    g = np.array(spindle.generalized_gravity(t, d, np.zeros(7)))
    assert rel(spindle.rnea(t, d, [0] * 7, [0] * 7, [0] * 7), g) < 1e-14


def test_modules_are_described(hybrid):
    name, hm, files, y = hybrid
    mods = hm.modules
    assert sum(m.n for m in mods) == hm.n and sum(m.m for m in mods) == hm.m and sum(m.p for m in mods) == hm.p
    lam = [m for m in mods if m.canonical_type == "1-RRPR"]
    assert lam, "both models have a lambda module"
    hd = spindle.HybridData(hm)
    mod = lam[-1]
    spindle.module_closure(hm, hd, mod.index, [0.6])
    G, Gu = hd.module_G(mod.index), hd.module_Gu(mod.index)
    assert G.shape == (mod.n, mod.m) and Gu.shape == (mod.p, mod.m)
    u = hd.module_q(mod.index)[mod.active_index[0]]
    assert abs(spindle.module_forward_kinematics(hm, hd, mod.index, [u])[0] - 0.6) < 1e-10
    assert hm.module(mod.label if not mod.contextual_name else mod.contextual_name).index == mod.index


def test_errors_become_python_exceptions_with_the_same_messages(tmp_path):
    with pytest.raises(spindle.ParseError) as e:
        spindle.load_urdf(str(tmp_path / "missing.urdf"))
    assert "missing.urdf" in str(e.value) and e.value.file.endswith("missing.urdf")
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='r'><link name='a'/><joint name='j' type='revolute'><parent link='a'/>"
                   "<child link='nowhere'/></joint></robot>")
    with pytest.raises(spindle.Error) as e:
        spindle.load_urdf(str(bad))
    assert "nowhere" in str(e.value) and e.value.element
    hm = spindle.load_hybrid(model_path("arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf"),
                             model_path("spindle/rh5_knee_lambda.yml"))
    hd = spindle.HybridData(hm)
    with pytest.raises(spindle.ModelError, match="no_such_link"):
        spindle.frame_jacobian_independent(hm, hd, [0.5], "no_such_link")
    with pytest.raises(spindle.NumericalError) as e:
        spindle.forward_system_state(hm, hd, [10.0])  # a 10 m actuator cannot close the knee
    assert "knee" in str(e.value)
    with pytest.raises(spindle.Error, match="f_ext"):
        spindle.inverse_statics(hm, hd, [0.5], np.zeros((2, 6)))
    assert issubclass(spindle.NumericalError, spindle.Error) and issubclass(spindle.Error, RuntimeError)


def test_forward_dynamics_methods_agree(hybrid):
    name, hm, files, y = hybrid
    hd = spindle.HybridData(hm)
    yd, tau_u = RNG.uniform(-1, 1, hm.m), RNG.uniform(-50, 50, hm.p)
    results = {m: np.array(spindle.forward_dynamics(hm, hd, y, yd, tau_u, method=m))
               for m in spindle.FORWARD_DYNAMICS_METHODS}
    for m, ydd in results.items():
        assert rel(ydd, results["direct"]) < 1e-9, m
    with pytest.raises(spindle.Error, match="direct"):
        spindle.forward_dynamics(hm, hd, y, yd, tau_u, method="fastest")
    assert spindle.automatic_forward_dynamics_method(hm) in spindle.FORWARD_DYNAMICS_METHODS
    # The factorised inverse applied to H_y's columns gives the identity.
    Hy = np.array(spindle.independent_mass_matrix(hm, hd, y))
    X = np.column_stack([spindle.apply_inverse_independent_mass_matrix(hm, hd, y, Hy[:, k]) for k in range(hm.m)])
    assert np.abs(X - np.eye(hm.m)).max() < 1e-10
