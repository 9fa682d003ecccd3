"""Numerical analyses behind `spindle analyze`: workspace, module maps, joint swings, payload.

Everything here returns plain numpy arrays and dictionaries, so that tests can check the numbers
without drawing anything. Limits come from the URDF, optionally overridden by a HyRoDyn joint-limits
file (independent joints) — the URDF limits of many published models are placeholders (±π).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from . import _spindle as core

GRAVITY = 9.81


@dataclasses.dataclass
class Coordinate:
    """One independent joint or actuator with its limits."""

    name: str
    position: int  # index into y (or u)
    velocity: int  # index into ẏ (or u̇)
    module: int
    lower: float
    upper: float
    speed: float
    effort: float
    prismatic: bool

    @property
    def unit(self) -> str:
        return "m" if self.prismatic else "rad"

    @property
    def force_unit(self) -> str:
        return "N" if self.prismatic else "N m"


@dataclasses.dataclass
class EndEffector:
    """A point fixed in a body: a link's frame origin, or the body's centre of mass."""

    name: str  # the link (frame) it was chosen by
    body: int
    offset: np.ndarray  # the point in body coordinates [m]
    at_com: bool

    @property
    def label(self) -> str:
        return f"{self.name} (centre of mass)" if self.at_com else self.name


def read_joint_limits(path: str) -> dict[str, dict[str, float]]:
    """Position ranges from HyRoDyn's joint-limits YAML (limits.names, limits.elements with
    max.position / min.position). Its speed and effort entries are ignored: in the published files
    they are placeholders (0.1, 0.5 for every joint), while the URDF has the real values."""
    import yaml

    try:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except OSError as e:
        raise core.Error(f"{path}: cannot read the joint-limits file: {e.strerror}") from None
    except yaml.YAMLError as e:
        raise core.Error(f"{path}: malformed YAML: {str(e).splitlines()[0]}") from None
    try:
        names = doc["limits"]["names"]
        elements = doc["limits"]["elements"]
    except (KeyError, TypeError):
        raise core.Error(f"{path}: expected 'limits: {{names: [...], elements: [...]}}'") from None
    if len(names) != len(elements):
        raise core.Error(f"{path}: 'limits.names' has {len(names)} entries but 'limits.elements' {len(elements)}")
    out = {}
    for name, el in zip(names, elements):
        entry = {}
        try:
            if "max" in el and "position" in el["max"]:
                entry["upper"] = float(el["max"]["position"])
            if "min" in el and "position" in el["min"]:
                entry["lower"] = float(el["min"]["position"])
        except (TypeError, ValueError):
            raise core.Error(f"{path}: joint '{name}': limits must be numbers") from None
        if entry.get("lower", -math.inf) > entry.get("upper", math.inf):
            raise core.Error(f"{path}: joint '{name}': min.position is above max.position")
        out[str(name)] = entry
    return out


class Robot:
    """A hybrid model with its data, coordinates and limits, as the report needs them."""

    def __init__(self, model: core.HybridModel, joint_limits: dict | None = None):
        self.model = model
        self.data = core.HybridData(model)
        self.tree = model.tree
        self.tree_data = core.Data(self.tree)
        names = self.tree.velocity_names
        self._tree_index = {n: i for i, n in enumerate(names)}
        self.joint_limits = joint_limits or {}
        for name in self.joint_limits:
            if name not in self._tree_index:
                raise core.ModelError(f"joint-limits file: '{name}' is not a joint of model '{self.tree.name}'")
        self.independent = self._independent_coordinates()
        self.actuators = self._actuator_coordinates()
        self.y0 = self._reference_y()

    # -- coordinates ---------------------------------------------------------------------------

    def _limits_of(self, joint: str) -> tuple[float, float, float, float, bool]:
        t = self.tree
        i = self._tree_index.get(joint)
        if i is None:
            return -math.pi, math.pi, math.inf, math.inf, False
        lo, hi = float(t.lower_limits[i]), float(t.upper_limits[i])
        speed, effort = float(t.velocity_limits[i]), float(t.effort_limits[i])
        over = self.joint_limits.get(joint, {})
        lo, hi = over.get("lower", lo), over.get("upper", hi)
        body = self.tree.joint_names.index(joint)
        prismatic = self._is_prismatic(body)
        return lo, hi, speed, effort, prismatic

    def _is_prismatic(self, body: int) -> bool:
        # Moving a prismatic joint moves its body's origin; a revolute joint's body origin stays on
        # the axis. Probe with forward kinematics instead of exposing the joint type separately.
        q = self.tree.neutral()
        core.forward_kinematics(self.tree, self.tree_data, q)
        p0 = core.frame_placement(self.tree, self.tree_data, self.tree.body_names[body])[:3, 3].copy()
        v = np.zeros(self.tree.nv)
        v[self.tree.velocity_names.index(self.tree.joint_names[body])] = 0.1
        core.forward_kinematics(self.tree, self.tree_data, core.integrate(self.tree, q, v))
        p1 = core.frame_placement(self.tree, self.tree_data, self.tree.body_names[body])[:3, 3]
        return bool(np.linalg.norm(p1 - p0) > 1e-9)

    def _independent_coordinates(self) -> list[Coordinate]:
        out = []
        for mod in self.model.modules:
            if mod.canonical_type == "free-flyer":
                continue
            for k in range(mod.m):
                name = self.model.y_names[mod.yd_offset + k]
                lo, hi, speed, effort, prismatic = self._limits_of(name)
                out.append(Coordinate(name, mod.y_offset + k, mod.yd_offset + k, mod.index, lo, hi, speed, effort,
                                      prismatic))
        return out

    def _actuator_coordinates(self) -> list[Coordinate]:
        out = []
        for mod in self.model.modules:
            for k in range(mod.p):
                name = self.model.u_names[mod.u_offset + k]
                lo, hi, speed, effort, prismatic = self._limits_of(name)
                out.append(Coordinate(name, mod.u_offset + k, mod.u_offset + k, mod.index, lo, hi, speed, effort,
                                      prismatic))
        return out

    def _reference_y(self) -> np.ndarray:
        """The neutral configuration, each joint clamped into its range (0 may lie outside it)."""
        y = np.array(self.model.neutral_y(), dtype=float)
        for c in self.independent:
            if np.isfinite(c.lower) and np.isfinite(c.upper):
                y[c.position] = min(max(y[c.position], c.lower), c.upper)
        return y

    def y_ranges(self) -> tuple[np.ndarray, np.ndarray]:
        lo = np.array([c.lower for c in self.independent])
        hi = np.array([c.upper for c in self.independent])
        return np.maximum(lo, -math.pi), np.minimum(hi, math.pi)

    # -- end effectors -------------------------------------------------------------------------

    def default_end_effectors(self) -> list[str]:
        """Frames at the tips of the robot: bodies moved by an independent or serial joint with no
        such body below them (the loose ends of cut loops do not count), and on each the last
        frame attached to it in the URDF (a fixed child such as a foot sole, or the link itself)."""
        t = self.tree
        primary_joints = {c.name for c in self.independent}
        for mod in self.model.modules:
            if mod.is_serial:
                primary_joints.update(mod.joints)
        primary = [t.joint_names[b] in primary_joints for b in range(t.nbodies)]
        has_primary_below = [False] * t.nbodies
        for b in range(t.nbodies - 1, 0, -1):  # children come after their parents
            if primary[b] or has_primary_below[b]:
                has_primary_below[t.parent[b]] = True
        out = []
        for b in range(1, t.nbodies):
            if primary[b] and not has_primary_below[b]:
                on_body = [f for f, fb in zip(t.frame_names, t.frame_bodies) if fb == b]
                out.append(on_body[-1] if on_body else t.body_names[b])
        return out

    def _frame_bodies(self) -> dict[str, int]:
        return dict(zip(self.tree.frame_names, self.tree.frame_bodies))

    def check_end_effector(self, frame: str) -> str:
        if frame not in self.tree.frame_names:
            raise core.ModelError(f"end effector '{frame}' is not a link of model '{self.tree.name}' "
                                  f"(links: {', '.join(self.tree.frame_names[:8])}, ...)")
        return frame

    def end_effector(self, frame: str, at_com: bool) -> EndEffector:
        """The point analysed for a link: its frame origin, or (at_com) the centre of mass of the
        body it belongs to — the tip links of many models have their origin on the last joint
        axis, where it hardly moves."""
        t = self.tree
        body = self._frame_bodies()[frame]
        if at_com and t.body_masses[body] > 0:
            offset = np.array(t.body_centers_of_mass[body])
        else:
            core.forward_kinematics(t, self.tree_data, t.neutral())
            Tb = core.frame_placement(t, self.tree_data, t.body_names[body])
            Tf = core.frame_placement(t, self.tree_data, frame)
            offset = Tb[:3, :3].T @ (Tf[:3, 3] - Tb[:3, 3])
            at_com = False
        return EndEffector(frame, body, offset, at_com)

    def end_effector_at(self, frame: str, xyz) -> EndEffector:
        """The point xyz given in the frame of link `frame` [m]."""
        ee = self.end_effector(frame, at_com=False)
        t = self.tree
        core.forward_kinematics(t, self.tree_data, t.neutral())
        Tb = core.frame_placement(t, self.tree_data, t.body_names[ee.body])
        Tf = core.frame_placement(t, self.tree_data, frame)
        p = Tf[:3, :3] @ np.asarray(xyz, dtype=float) + Tf[:3, 3]
        return EndEffector(f"{frame}@{','.join(f'{v:g}' for v in xyz)}", ee.body, Tb[:3, :3].T @ (p - Tb[:3, 3]),
                           False)

    def point(self, ee: EndEffector) -> np.ndarray:
        """World position of the point [m], after forward kinematics of self.data.tree."""
        T = core.frame_placement(self.tree, self.data.tree, self.tree.body_names[ee.body])
        return T[:3, :3] @ ee.offset + T[:3, 3]

    def point_jacobian(self, ee: EndEffector, y: np.ndarray, actuation: bool) -> np.ndarray:
        """3 x m: the point's world velocity per ẏ (or per u̇ when actuation)."""
        f = core.frame_jacobian_actuation if actuation else core.frame_jacobian_independent
        J = f(self.model, self.data, y, self.tree.body_names[ee.body], core.ReferenceFrame.WORLD_ALIGNED)
        core.forward_kinematics(self.tree, self.data.tree, self.data.q)
        T = core.frame_placement(self.tree, self.data.tree, self.tree.body_names[ee.body])
        r = T[:3, :3] @ ee.offset
        skew = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
        return J[3:] - skew @ J[:3]

    # -- state ---------------------------------------------------------------------------------

    def close(self, y: np.ndarray) -> bool:
        """Closes every loop at y; False if some module cannot assemble there."""
        try:
            core.system_state(self.model, self.data, y)
            return True
        except core.NumericalError:
            return False

    def actuators_within_stroke(self) -> bool:
        u = self.data.u
        return all(c.lower - 1e-12 <= u[c.position] <= c.upper + 1e-12 for c in self.actuators)


def inverse_condition(J: np.ndarray) -> float:
    """1/κ = σ_min/σ_max of the non-zero columns (0 at a singularity, 1 isotropic)."""
    cols = np.abs(J).max(axis=0) > 1e-12
    if not cols.any():
        return 0.0
    s = np.linalg.svd(J[:, cols], compute_uv=False)
    return float(s[-1] / s[0]) if s[0] > 0 else 0.0


def sample_workspace(robot: Robot, ee: EndEffector, samples: int, rng: np.random.Generator, progress=None) -> dict:
    """Random independent configurations inside the joint limits; those that assemble and keep the
    actuators inside their strokes give a reachable point of `frame`, its 1/κ of the translational
    actuation-space Jacobian, and the largest payload the actuator forces hold there."""
    lo, hi = robot.y_ranges()
    m = robot.model
    pts, inv_cond, payload = [], [], []
    rejected = {"assembly": 0, "stroke": 0}
    for s in range(samples):
        y = robot.y0.copy()
        for c, a, b in zip(robot.independent, lo, hi):
            y[c.position] = rng.uniform(a, b)
        if not robot.close(y):
            rejected["assembly"] += 1
        elif not robot.actuators_within_stroke():
            rejected["stroke"] += 1
        else:
            try:
                Ju = robot.point_jacobian(ee, y, actuation=True)
            except core.Error:
                rejected["assembly"] += 1
                continue
            pts.append(robot.point(ee))
            inv_cond.append(inverse_condition(Ju))
            payload.append(max_payload(robot, y, ee))
        if progress:
            progress(s + 1, samples)
    return {
        "points": np.array(pts).reshape(-1, 3),
        "inverse_condition": np.array(inv_cond),
        "payload": np.array(payload),
        "rejected": rejected,
        "samples": samples,
    }


def payload_wrench(robot: Robot, y: np.ndarray, ee: EndEffector, mass: float) -> np.ndarray:
    """External wrenches (nbodies × 6, body coordinates) of a point mass at the end effector
    under gravity."""
    m = robot.model
    core.system_state(m, robot.data, y)
    t = m.tree
    core.forward_kinematics(t, robot.data.tree, robot.data.q)
    R = core.frame_placement(t, robot.data.tree, t.body_names[ee.body])[:3, :3]
    f_body = R.T @ np.array([0.0, 0.0, -GRAVITY * mass])
    w = np.zeros((t.nbodies, 6))
    w[ee.body, :3] = np.cross(ee.offset, f_body)
    w[ee.body, 3:] = f_body
    return w


def max_payload(robot: Robot, y: np.ndarray, ee: EndEffector) -> float:
    """Largest mass at the end effector whose weight the actuators hold statically within their effort
    limits. τ_u is affine in the mass, so each actuator gives one bound."""
    m = robot.model
    tau0 = np.array(core.inverse_statics(m, robot.data, y))
    tau1 = np.array(core.inverse_statics(m, robot.data, y, payload_wrench(robot, y, ee, 1.0))) - tau0
    best = math.inf
    for c in robot.actuators:
        F = c.effort
        if not np.isfinite(F) or F <= 0:
            continue
        t0, t1 = tau0[c.position], tau1[c.position]
        if abs(t0) > F:
            return 0.0
        if t1 > 1e-12:
            best = min(best, (F - t0) / t1)
        elif t1 < -1e-12:
            best = min(best, (-F - t0) / t1)
    return float(best) if np.isfinite(best) else float("nan")


def module_map(robot: Robot, module: int, points: int = 60) -> dict:
    """y ↔ u of one parallel module over its independent joints' ranges (a line for m = 1, a grid
    for m = 2; further joints stay at the reference), with the transmission quantities."""
    m = robot.model
    mod = m.modules[module]
    coords = [c for c in robot.independent if c.module == module]
    acts = [c for c in robot.actuators if c.module == module]
    y_ref = robot.y0[mod.y_offset: mod.y_offset + mod.nqy].copy()
    axes = []
    for c in coords[:2]:
        a, b = max(c.lower, -math.pi), min(c.upper, math.pi)
        axes.append(np.linspace(a, b, points if len(coords) > 1 else 4 * points))
    shape = tuple(len(a) for a in axes)
    u = np.full(shape + (mod.p,), np.nan)
    inv_cond = np.full(shape, np.nan)
    vmax = np.full(shape + (len(coords[:2]),), np.nan)
    tmax = np.full(shape + (len(coords[:2]),), np.nan)
    gu = np.full(shape + (mod.p, mod.m), np.nan)
    speeds = np.array([c.speed for c in acts])
    efforts = np.array([c.effort for c in acts])
    for idx in np.ndindex(*shape):
        y = y_ref.copy()
        for k, i in enumerate(idx):
            y[k] = axes[k][i]
        try:
            core.module_closure(m, robot.data, module, y)
        except core.NumericalError:
            continue
        q = robot.data.module_q(module)
        u[idx] = q[list(mod.active_index)]
        G = np.array(robot.data.module_Gu(module))
        gu[idx] = G
        inv_cond[idx] = inverse_condition(G) if mod.m > 1 else 1.0
        if mod.p == mod.m:
            try:
                Ginv_T = np.linalg.inv(G).T
            except np.linalg.LinAlgError:
                continue
            for j in range(len(coords[:2])):
                # ẏ = s e_j needs u̇ = G_u e_j s; τ_y = t e_j needs τ_u = G_u⁻ᵀ e_j t.
                with np.errstate(divide="ignore"):
                    vmax[idx + (j,)] = np.min(speeds / np.abs(G[:, j]))
                    tmax[idx + (j,)] = np.min(efforts / np.abs(Ginv_T[:, j]))
    return {"coords": coords[:2], "actuators": acts, "axes": axes, "u": u, "inverse_condition": inv_cond,
            "max_velocity": vmax, "max_torque": tmax, "Gu": gu}


def cycloid(a: float, b: float, T: float, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rest-to-rest cycloidal motion from a to b in time T: position, velocity, acceleration."""
    s = t / T
    d = b - a
    pos = a + d * (s - np.sin(2 * np.pi * s) / (2 * np.pi))
    vel = d / T * (1 - np.cos(2 * np.pi * s))
    acc = d / T**2 * 2 * np.pi * np.sin(2 * np.pi * s)
    return pos, vel, acc


def joint_swing(robot: Robot, coord: Coordinate, duration: float = 2.0, points: int = 101) -> dict:
    """One independent joint moved between its limits along a cycloid (the others at the
    reference); actuator positions, velocities and forces with dynamics and gravity only."""
    m = robot.model
    t = np.linspace(0.0, duration, points)
    a, b = max(coord.lower, -math.pi), min(coord.upper, math.pi)
    pos, vel, acc = cycloid(a, b, duration, t)
    u = np.full((points, m.p), np.nan)
    ud, tau, tau_static = u.copy(), u.copy(), u.copy()
    for k in range(points):
        y = robot.y0.copy()
        yd = np.zeros(m.m)
        ydd = np.zeros(m.m)
        y[coord.position], yd[coord.velocity], ydd[coord.velocity] = pos[k], vel[k], acc[k]
        try:
            tau[k] = core.inverse_dynamics(m, robot.data, y, yd, ydd)
            u[k], ud[k] = robot.data.u, robot.data.ud
            tau_static[k] = core.inverse_statics(m, robot.data, y)
        except core.NumericalError:
            continue
    return {"t": t, "y": pos, "yd": vel, "u": u, "ud": ud, "tau": tau, "tau_static": tau_static}


def actuator_swing(robot: Robot, actuator: Coordinate, duration: float = 2.0, points: int = 101) -> dict:
    """One actuator moved along a cycloid over the stroke it covers in the independent joints'
    ranges (the others held at the reference); the independent joints follow by the forward
    kinematics of the mechanism."""
    m = robot.model
    robot.close(robot.y0)
    u_ref = np.array(robot.data.u)
    # The stroke this actuator covers when its module's independent joints sweep their ranges.
    mm = module_map(robot, actuator.module, points=21)
    col = actuator.position - m.modules[actuator.module].u_offset
    reach = mm["u"][..., col]
    lo, hi = np.nanmin(reach), np.nanmax(reach)
    lo, hi = max(lo, actuator.lower), min(hi, actuator.upper)
    # Stay inside: the corners of the joint box are often outside other actuators' reach.
    mid, half = 0.5 * (lo + hi), 0.4 * (hi - lo)
    t = np.linspace(0.0, duration, points)
    pos, vel, acc = cycloid(mid - half, mid + half, duration, t)
    y = np.full((points, m.m), np.nan)
    tau = np.full((points, m.p), np.nan)
    robot.close(robot.y0)
    for k in range(points):
        u, ud, udd = u_ref.copy(), np.zeros(m.p), np.zeros(m.p)
        u[actuator.position], ud[actuator.position], udd[actuator.position] = pos[k], vel[k], acc[k]
        try:
            core.forward_system_state(m, robot.data, u, ud, udd)
            yk = np.array(robot.data.y)
            tau[k] = core.inverse_dynamics(m, robot.data, yk, robot.data.yd, robot.data.ydd)
            y[k] = [yk[c.position] for c in robot.independent] + [np.nan] * (m.m - len(robot.independent))
        except core.NumericalError:
            continue
    robot.close(robot.y0)
    return {"t": t, "u": pos, "ud": vel, "y": y[:, : len(robot.independent)], "tau": tau}


def task_swing(robot: Robot, ee: EndEffector, axis: int, distance: float = 0.1, points: int = 61) -> dict:
    """The end effector moved along a world axis by ±distance, its orientation free, starting from
    the middle of every independent joint's range (away from the stretched singular poses that
    neutral configurations often are). Each point is solved by damped least squares on the
    independent-space Jacobian, warm-started from its neighbour, marching outwards from the
    middle; the path stops where it leaves the joint ranges or the workspace."""
    m = robot.model
    idx = [c.position for c in robot.independent]
    vel = [c.velocity for c in robot.independent]
    lo, hi = robot.y_ranges()
    y_mid = robot.y0.copy()
    y_mid[idx] = 0.5 * (lo + hi)
    s = np.linspace(-distance, distance, points)
    ys = np.full((points, len(idx)), np.nan)
    us = np.full((points, m.p), np.nan)
    taus = np.full((points, m.p), np.nan)
    reached = np.zeros(points, dtype=bool)
    if not robot.close(y_mid):
        return {"s": s, "y": ys, "u": us, "tau": taus, "reached": reached, "start": y_mid}
    core.forward_kinematics(m.tree, robot.data.tree, robot.data.q)
    p0 = robot.point(ee)
    centre = points // 2
    for order in (range(centre, points), range(centre, -1, -1)):
        y = y_mid.copy()
        for k in order:
            target = p0.copy()
            target[axis] += s[k]
            ok = False
            for _ in range(100):
                if not robot.close(y):
                    break
                core.forward_kinematics(m.tree, robot.data.tree, robot.data.q)
                err = target - robot.point(ee)
                if np.linalg.norm(err) < 1e-8:
                    ok = True
                    break
                J = robot.point_jacobian(ee, y, actuation=False)[:, vel]
                dy = J.T @ np.linalg.solve(J @ J.T + 1e-6 * np.eye(3), err)
                y[idx] = np.clip(y[idx] + dy, lo, hi)
            if not (ok and robot.close(y) and robot.actuators_within_stroke()):
                break  # beyond here the path is outside the workspace
            reached[k] = True
            ys[k] = y[idx]
            us[k] = robot.data.u
            taus[k] = core.inverse_statics(m, robot.data, y)
    robot.close(robot.y0)
    return {"s": s, "y": ys, "u": us, "tau": taus, "reached": reached, "start": y_mid}
