"""The robot analysis report of `spindle analyze`: a PDF a designer reads page by page.

Each page is one matplotlib figure with a title and a caption that says what is plotted, in which
coordinates and units, and where the limits came from.
"""

from __future__ import annotations

import datetime
import math
import textwrap

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.backends.backend_pdf import PdfPages  # noqa: E402

from . import _spindle as core  # noqa: E402
from . import analysis  # noqa: E402

A4 = (8.27, 11.69)
A4_LANDSCAPE = (11.69, 8.27)


def _caption(fig, text: str) -> None:
    fig.text(0.06, 0.015, "\n".join(textwrap.wrap(text, 150 if fig.get_figwidth() > 10 else 105)),
             fontsize=7.5, va="bottom", ha="left", color="0.25")


def _title(fig, text: str) -> None:
    fig.suptitle(text, fontsize=13, fontweight="bold", x=0.06, ha="left")


def _fmt(x: float, digits: int = 4) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    if isinstance(x, float) and math.isinf(x):
        return "∞" if x > 0 else "−∞"
    return f"{x:.{digits}g}"


class Report:
    """Collects pages in a PdfPages file; `sections` records each page's section for the tests."""

    def __init__(self, robot: analysis.Robot, path: str, sources: list[str], end_effectors: list[str],
                 samples: int, seed: int, progress, limits_file: str | None):
        self.robot = robot
        self.path = path
        self.sources = sources
        self.end_effectors = end_effectors
        self.samples = samples
        self.seed = seed
        self.progress = progress
        self.limits_file = limits_file
        self.sections: list[str] = []

    # -- driver --------------------------------------------------------------------------------

    def build(self) -> list[str]:
        with PdfPages(self.path) as pdf:
            self.pdf = pdf
            self.page_summary()
            self.page_module_graph()
            self.page_limits()
            rng = np.random.default_rng(self.seed)
            for ee in self.end_effectors:
                ws = analysis.sample_workspace(self.robot, ee, self.samples, rng,
                                               lambda i, n: self.progress(f"workspace of {ee.name}", i, n))
                self.page_workspace(ee, ws)
                self.page_payload(ee, ws)
            parallel = [mod for mod in self.robot.model.modules if not mod.is_serial and mod.m > 0]
            for k, mod in enumerate(parallel):
                self.progress("parallel modules", k, len(parallel))
                self.page_module(mod.index)
            self.progress("parallel modules", len(parallel), len(parallel))
            for k, c in enumerate(self.robot.independent):
                self.progress("joint swings", k, len(self.robot.independent))
                self.page_joint_swing(c)
            self.progress("joint swings", len(self.robot.independent), len(self.robot.independent))
            for k, a in enumerate(self.robot.actuators):
                self.progress("actuator swings", k, len(self.robot.actuators))
                self.page_actuator_swing(a)
            self.progress("actuator swings", len(self.robot.actuators), len(self.robot.actuators))
            # A point moves along a straight line only with three independent joints or more.
            task = self.end_effectors if len(self.robot.independent) >= 3 else []
            for k, ee in enumerate(task):
                self.progress("task-space swings", k, len(task))
                self.page_task_swing(ee)
            self.progress("task-space swings", len(task), len(task))
            info = pdf.infodict()
            info["Title"] = f"spindle analysis of {self.robot.tree.name}"
            info["Subject"] = ", ".join(self.sources)
            info["Creator"] = f"spindle {core.__version__}"
            info["Keywords"] = "; ".join(dict.fromkeys(self.sections))
        return self.sections

    def _save(self, fig, section: str) -> None:
        self.pdf.savefig(fig)
        plt.close(fig)
        self.sections.append(section)

    # -- pages ---------------------------------------------------------------------------------

    def page_summary(self) -> None:
        r, hm, t = self.robot, self.robot.model, self.robot.tree
        fig = plt.figure(figsize=A4)
        _title(fig, f"Robot analysis: {t.name}")
        lines = [
            f"Model files: {', '.join(self.sources)}",
            f"Joint limits: {self.limits_file or 'URDF <limit> tags'}",
            f"Generated {datetime.datetime.now().strftime('%Y-%m-%d %H:%M')} by spindle {core.__version__}",
            "",
            f"Spanning tree: n = {hm.n} DOF, {t.nbodies - 1} bodies, total mass {t.mass():.3f} kg"
            + (", floating base" if t.floating_base else ", fixed base"),
            f"Independent joints m = {hm.m}, actuators p = {hm.p}, independent closed loops = {hm.loops}",
            f"End effectors analysed: {', '.join(ee.label for ee in self.end_effectors) or 'none'}",
        ]
        if len(r.independent) < 3:
            lines.append("No task-space swings: moving a point along a line needs three independent joints or more.")
        if hm.warnings:
            lines += ["", f"Loader warnings ({len(hm.warnings)}):"]
            lines += ["  " + w for w in hm.warnings[:6]]
            if len(hm.warnings) > 6:
                lines.append(f"  ... and {len(hm.warnings) - 6} more")
        fig.text(0.06, 0.93, "\n".join(textwrap.fill(l, 110, subsequent_indent="    ") for l in lines),
                 va="top", fontsize=8.5, family="monospace")
        ax = fig.add_axes([0.06, 0.08, 0.88, 0.5])
        ax.axis("off")
        rows = [[str(mod.index), mod.label, mod.type, mod.canonical_type, str(mod.n), str(mod.m), str(mod.p),
                 str(mod.loops)] for mod in hm.modules]
        table = ax.table(cellText=rows, colLabels=["#", "module", "type (file)", "type", "n", "m", "p", "loops"],
                         loc="upper left", cellLoc="left", colWidths=[0.04, 0.4, 0.14, 0.14, 0.06, 0.06, 0.06, 0.07])
        table.auto_set_font_size(False)
        table.set_fontsize(7.5)
        ax.set_title("Modules (n tree DOF, m independent DOF, p actuators, loops)", fontsize=10, loc="left")
        _caption(fig, "Summary of the model as loaded by spindle. Modules appear in the order of the submechanism "
                      "file, which is also the order of the coordinates q, y and u in the rest of this report.")
        self._save(fig, "summary")

    def _module_parents(self) -> list[int]:
        """Parent module of each module: the module owning the parent body of its first body."""
        t, hm = self.robot.tree, self.robot.model
        owner = {}
        for mod in hm.modules:
            for j in mod.joints:
                owner[j] = mod.index
        if hm.modules and hm.modules[0].canonical_type == "free-flyer":
            owner[t.joint_names[1]] = hm.modules[0].index
        body_module = [-1] * t.nbodies
        for b in range(1, t.nbodies):
            body_module[b] = owner.get(t.joint_names[b], -1)
        parents = []
        for mod in hm.modules:
            bodies = [b for b in range(1, t.nbodies) if body_module[b] == mod.index]
            parent = -1
            for b in bodies:
                pb = t.parent[b]
                if pb > 0 and body_module[pb] != mod.index:
                    parent = body_module[pb]
                    break
            parents.append(parent)
        return parents

    def page_module_graph(self) -> None:
        hm = self.robot.model
        parents = self._module_parents()
        children = {i: [] for i in range(-1, len(hm.modules))}
        for i, p in enumerate(parents):
            children[p].append(i)
        pos = {}
        next_x = [0]

        def place(node, depth):
            kids = children.get(node, [])
            if not kids:
                pos[node] = (next_x[0], -depth)
                next_x[0] += 1
            else:
                for k in kids:
                    place(k, depth + 1)
                pos[node] = (np.mean([pos[k][0] for k in kids]), -depth)

        place(-1, 0)
        fig = plt.figure(figsize=A4_LANDSCAPE)
        _title(fig, "Topology of the modules")
        ax = fig.add_axes([0.03, 0.1, 0.94, 0.8])
        ax.axis("off")
        colours = {"serial": "#cfe2f3", "free-flyer": "#d9ead3"}
        for i, p in enumerate(parents):
            (x0, y0), (x1, y1) = pos[p], pos[i]
            ax.plot([x0, x1], [y0, y1], color="0.4", lw=1, zorder=1)
        for node, (x, y) in pos.items():
            if node == -1:
                label, colour = "world", "white"
            else:
                mod = hm.modules[node]
                label = f"{mod.label}\n{mod.canonical_type}  (n={mod.n}, m={mod.m}, p={mod.p})"
                colour = colours.get(mod.canonical_type, "#f4cccc")
            ax.text(x, y, label, ha="center", va="center", fontsize=7 if len(hm.modules) > 12 else 8.5, zorder=2,
                    bbox=dict(boxstyle="round,pad=0.4", fc=colour, ec="0.3"))
        xs = [p[0] for p in pos.values()]
        ys = [p[1] for p in pos.values()]
        ax.set_xlim(min(xs) - 0.7, max(xs) + 0.7)
        ax.set_ylim(min(ys) - 0.6, max(ys) + 0.4)
        _caption(fig, "Each box is a module of the submechanism file: blue serial chains, green the free flyer, red "
                      "parallel mechanisms (closed loops). A line joins a module to the module carrying it in the "
                      "spanning tree (compare Fig. 7.12 of the book).")
        self._save(fig, "module graph")

    def page_limits(self) -> None:
        r = self.robot
        fig = plt.figure(figsize=A4)
        _title(fig, "Joint and actuator limits")
        for k, (coords, title) in enumerate([(r.independent, "Independent joints y"), (r.actuators, "Actuators u")]):
            ax = fig.add_axes([0.06, 0.52 - 0.44 * k, 0.88, 0.38])
            ax.axis("off")
            rows = [[c.name, c.unit, _fmt(c.lower), _fmt(c.upper), _fmt(c.speed), _fmt(c.effort), c.force_unit]
                    for c in coords]
            tab = ax.table(cellText=rows or [["–"] * 7], colLabels=["joint", "unit", "lower", "upper", "speed [/s]",
                                                                      "effort", "effort unit"],
                           loc="upper left", cellLoc="left", colWidths=[0.34, 0.07, 0.12, 0.12, 0.12, 0.12, 0.11])
            tab.auto_set_font_size(False)
            tab.set_fontsize(7.5)
            ax.set_title(title, fontsize=10, loc="left")
        _caption(fig, f"Position ranges, speed and effort limits used by every analysis in this report; source: "
                      f"{self.limits_file + ' (positions of the independent joints), the URDF (the rest)' if self.limits_file else 'the URDF <limit> tags'}. "
                      "Ranges wider than ±π are clipped to ±π for sampling.")
        self._save(fig, "limits")

    def _projections(self, frame: str, ws: dict, values: np.ndarray, label: str, cmap: str, title: str,
                     section: str, caption: str) -> None:
        fig, axes = plt.subplots(2, 2, figsize=A4_LANDSCAPE)
        _title(fig, title)
        pts = ws["points"]
        pairs = [(0, 2, "x", "z"), (1, 2, "y", "z"), (0, 1, "x", "y")]
        sc = None
        for ax, (i, j, a, b) in zip(axes.flat, pairs):
            if len(pts):
                finite = np.isfinite(values)
                sc = ax.scatter(pts[finite, i], pts[finite, j], c=values[finite], s=4, cmap=cmap)
                if (~finite).any():
                    ax.scatter(pts[~finite, i], pts[~finite, j], s=4, c="0.7", label="unbounded")
            ax.set_xlabel(f"{a} [m]")
            ax.set_ylabel(f"{b} [m]")
            ax.set_aspect("equal", adjustable="datalim")
            ax.grid(alpha=0.3)
            ax.set_title(f"{a}–{b} projection (world frame)", fontsize=9)
        ax = axes.flat[3]
        if len(values) and np.isfinite(values).any():
            ax.hist(values[np.isfinite(values)], bins=40, color="#3d85c6")
        ax.set_xlabel(label)
        ax.set_ylabel("samples")
        ax.set_title("distribution over the reachable samples", fontsize=9)
        fig.subplots_adjust(left=0.07, right=0.88, top=0.9, bottom=0.14, wspace=0.3, hspace=0.35)
        if sc is not None:
            fig.colorbar(sc, cax=fig.add_axes([0.91, 0.5, 0.015, 0.38]), label=label)
        _caption(fig, caption)
        self._save(fig, section)

    def page_workspace(self, ee, ws: dict) -> None:
        frame = ee.label
        rej = ws["rejected"]
        n = len(ws["points"])
        self._projections(
            frame, ws, ws["inverse_condition"], "1/κ of the actuation-space Jacobian (translation)", "viridis",
            f"Reachable workspace of {frame}", "workspace",
            f"Positions of {frame} in the world frame for {n} of {ws['samples']} random configurations "
            f"uniform in the independent joints' ranges ({rej['assembly']} did not assemble, {rej['stroke']} needed an "
            "actuator outside its stroke). Colour: inverse condition number σ_min/σ_max of the translational rows of "
            "J_u (the point's linear velocity per actuator speed): 1 isotropic, 0 singular (compare Fig. 18.19).")

    def page_payload(self, ee, ws: dict) -> None:
        frame = ee.label
        p = ws["payload"]
        finite = p[np.isfinite(p)]
        summary = (f"median {np.median(finite):.3g} kg, minimum {finite.min():.3g} kg" if len(finite) else "no finite bound")
        self._projections(
            frame, ws, p, "payload [kg]", "plasma", f"Static payload capacity at {frame}", "payload",
            f"Largest point mass at {frame} whose weight the actuators hold statically within their effort limits, "
            f"together with the robot's own weight ({summary}). The actuator forces are affine in the mass, so each "
            "actuator gives one bound and the smallest applies; 0 means the robot alone already exceeds a limit.")

    def page_module(self, index: int) -> None:
        r = self.robot
        mod = r.model.modules[index]
        mm = analysis.module_map(r, index)
        coords, acts = mm["coords"], mm["actuators"]
        if len(coords) == 1:
            self._module_line(mod, mm)
        elif len(coords) >= 2:
            self._module_grid(mod, mm)

    def _module_line(self, mod, mm) -> None:
        c = mm["coords"][0]
        y = mm["axes"][0]
        fig, axes = plt.subplots(2, 2, figsize=A4_LANDSCAPE)
        _title(fig, f"Module {mod.label}: {mod.canonical_type}")
        for k, a in enumerate(mm["actuators"]):
            axes[0, 0].plot(y, mm["u"][:, k], label=a.name)
            axes[0, 1].plot(y, mm["Gu"][:, k, 0], label=a.name)
        axes[0, 0].set_ylabel(f"actuator position u [{mm['actuators'][0].unit if mm['actuators'] else ''}]")
        axes[0, 1].set_ylabel("∂u/∂y (transmission)")
        axes[1, 0].plot(y, mm["max_velocity"][:, 0], color="#6aa84f")
        axes[1, 0].set_ylabel(f"max joint velocity [{c.unit}/s]")
        axes[1, 1].plot(y, mm["max_torque"][:, 0], color="#cc0000")
        axes[1, 1].set_ylabel(f"max joint effort [{c.force_unit}]")
        for ax in axes.flat:
            ax.set_xlabel(f"{c.name} [{c.unit}]")
            ax.grid(alpha=0.3)
        axes[0, 0].legend(fontsize=8)
        infeasible = int(np.isnan(mm["u"][:, 0]).sum()) if mm["actuators"] else 0
        _caption(fig, f"Inverse map y → u of the module over the range of {c.name} ({infeasible} of {len(y)} points do "
                      "not assemble), its derivative G_u = ∂u/∂y, and what the actuator limits give at the joint: the "
                      "largest joint velocity (actuator speed limit / |G_u|) and joint effort (actuator force limit × "
                      "|G_u|). A zero of G_u is a singularity: the actuator cannot move the joint there.")
        self._save(fig, "parallel module")

    def _module_grid(self, mod, mm) -> None:
        c0, c1 = mm["coords"][:2]
        Y0, Y1 = np.meshgrid(mm["axes"][0], mm["axes"][1], indexing="ij")
        acts = mm["actuators"]
        fig, axes = plt.subplots(2, 4, figsize=A4_LANDSCAPE)
        _title(fig, f"Module {mod.label}: {mod.canonical_type}")
        panels = [(mm["u"][..., k], f"u: {a.name} [{a.unit}]", "viridis") for k, a in enumerate(acts[:2])]
        panels.append((mm["inverse_condition"], "1/κ(G_u)", "magma"))
        panels += [(mm["max_velocity"][..., j], f"max velocity of {c.name} [{c.unit}/s]", "Greens")
                   for j, c in enumerate((c0, c1))]
        panels += [(mm["max_torque"][..., j], f"max effort of {c.name} [{c.force_unit}]", "Reds") for j, c in
                   enumerate((c0, c1))]
        infeasible = np.isnan(mm["inverse_condition"])
        for ax, (Z, label, cmap) in zip(axes.flat, panels):
            if np.isfinite(Z).any():
                cs = ax.contourf(Y0, Y1, Z, levels=20, cmap=cmap)
                cb = fig.colorbar(cs, ax=ax, shrink=0.85, format="%.3g")
                cb.locator = matplotlib.ticker.MaxNLocator(5)
                cb.update_ticks()
                cb.ax.tick_params(labelsize=6.5)
                if np.isfinite(mm["inverse_condition"]).any() and np.nanmin(mm["inverse_condition"]) < 0.05:
                    ax.contour(Y0, Y1, mm["inverse_condition"], levels=[0.05], colors="k", linewidths=1.2)
            if infeasible.any():
                ax.contourf(Y0, Y1, infeasible.astype(float), levels=[0.5, 1.5], colors="none", hatches=["////"])
            ax.set_xlabel(f"{c0.name} [{c0.unit}]", fontsize=8)
            ax.set_ylabel(f"{c1.name} [{c1.unit}]", fontsize=8)
            ax.set_title(label, fontsize=8.5)
        for ax in list(axes.flat)[len(panels):]:
            ax.axis("off")
        fig.subplots_adjust(left=0.06, right=0.97, top=0.9, bottom=0.16, wspace=0.45, hspace=0.4)
        ic = mm["inverse_condition"]
        worst = f"{np.nanmin(ic):.3g}" if np.isfinite(ic).any() else "–"
        _caption(fig, f"Actuator positions u over the independent joints ({c0.name}, {c1.name}) of the module, the "
                      f"inverse condition number of its actuator Jacobian G_u (minimum {worst}; a black line marks "
                      "1/κ = 0.05 where it occurs: near-singular), and the largest joint velocity and effort the actuator "
                      "speed and force limits allow for motion of one joint alone (the other at rest / unloaded). "
                      "Hatched: configurations where the mechanism does not assemble.")
        self._save(fig, "parallel module")

    def _limit_lines(self, ax, values, unit: str) -> None:
        """Dotted limit lines where they are within reach of the data; a note where they are far
        off (drawing them would squash the curves into a flat line)."""
        lines = ax.get_lines()
        data = [np.nanmax(np.abs(l.get_ydata())) for l in lines if np.isfinite(l.get_ydata()).any()]
        peak = max(data) if data else 0.0
        far = []
        for v in sorted({v for v in values if np.isfinite(v) and v > 0}):
            if v <= 3.0 * peak:
                ax.axhline(v, color="0.5", ls=":", lw=0.8)
                ax.axhline(-v, color="0.5", ls=":", lw=0.8)
            else:
                far.append(f"±{v:.4g}")
        if far:
            ax.text(0.02, 0.97, f"limit {', '.join(far)} {unit} (off scale, {max(values) / max(peak, 1e-300):.0f}× the peak)"
                    if peak > 0 else f"limit {', '.join(far)} {unit}", transform=ax.transAxes, fontsize=7, va="top",
                    color="0.35")

    def page_joint_swing(self, c) -> None:
        r = self.robot
        sw = analysis.joint_swing(r, c)
        fig, axes = plt.subplots(2, 2, figsize=A4_LANDSCAPE)
        _title(fig, f"Joint swing: {c.name} between its limits")
        t = sw["t"]
        axes[0, 0].plot(t, sw["y"], color="k")
        axes[0, 0].set_ylabel(f"{c.name} [{c.unit}]")
        moving = [k for k, a in enumerate(r.actuators)
                  if np.nanmax(np.abs(sw["ud"][:, k]), initial=0.0) > 1e-9]
        for k in moving:
            a = r.actuators[k]
            axes[0, 1].plot(t, sw["u"][:, k] - sw["u"][0, k], label=a.name)
            axes[1, 0].plot(t, sw["ud"][:, k], label=a.name)
            line, = axes[1, 1].plot(t, sw["tau"][:, k], label=a.name)
            axes[1, 1].plot(t, sw["tau_static"][:, k], ls="--", color=line.get_color())
        units = sorted({r.actuators[k].unit for k in moving}) or [""]
        funits = sorted({r.actuators[k].force_unit for k in moving}) or [""]
        self._limit_lines(axes[1, 0], [r.actuators[k].speed for k in moving], ", ".join(units) + "/s")
        self._limit_lines(axes[1, 1], [r.actuators[k].effort for k in moving], ", ".join(funits))
        axes[0, 1].set_ylabel(f"actuator displacement u − u(0) [{', '.join(units)}]")
        axes[1, 0].set_ylabel(f"actuator velocity [{', '.join(units)}/s]")
        axes[1, 1].set_ylabel(f"actuator force [{', '.join(funits)}]")
        for ax in axes.flat:
            ax.set_xlabel("time [s]")
            ax.grid(alpha=0.3)
        if moving:
            axes[0, 1].legend(fontsize=7)
        failed = int(np.isnan(sw["tau"][:, 0]).sum()) if r.actuators else 0
        _caption(fig, f"{c.name} follows a rest-to-rest cycloid from {_fmt(c.lower)} to {_fmt(c.upper)} {c.unit} in "
                      f"{t[-1]:g} s; every other independent joint stays at the reference. Actuators that move are shown: "
                      "displacement, velocity and force (solid: inverse dynamics with gravity; dashed: gravity only). "
                      f"Dotted lines: the actuators' speed and force limits. {failed} of {len(t)} points did not assemble.")
        self._save(fig, "joint swing")

    def page_actuator_swing(self, a) -> None:
        r = self.robot
        sw = analysis.actuator_swing(r, a)
        fig, axes = plt.subplots(1, 3, figsize=A4_LANDSCAPE)
        _title(fig, f"Actuator swing: {a.name}")
        t = sw["t"]
        axes[0].plot(t, sw["u"], color="k")
        axes[0].set_ylabel(f"{a.name} [{a.unit}]")
        mods = {a.module}
        for k, c in enumerate(r.independent):
            if c.module in mods:
                axes[1].plot(t, sw["y"][:, k], label=c.name)
        axes[1].set_ylabel("independent joints [rad or m]")
        axes[1].legend(fontsize=7)
        for k, other in enumerate(r.actuators):
            if other.module in mods:
                axes[2].plot(t, sw["tau"][:, k], label=other.name)
        axes[2].set_ylabel("actuator forces [N or N m]")
        axes[2].legend(fontsize=7)
        for ax in axes:
            ax.set_xlabel("time [s]")
            ax.grid(alpha=0.3)
        failed = int(np.isnan(sw["tau"][:, 0]).sum()) if r.actuators else 0
        _caption(fig, f"Actuator {a.name} follows a cycloid over 80 % of the stroke it covers within its module's joint "
                      "ranges, the other actuators held at their reference position. The independent joints follow by "
                      "the mechanism's forward kinematics; the forces are the module's actuator forces by inverse "
                      f"dynamics with gravity. {failed} of {len(t)} points are outside the workspace.")
        self._save(fig, "actuator swing")

    def page_task_swing(self, ee) -> None:
        r = self.robot
        frame = ee.label
        fig, axes = plt.subplots(3, 2, figsize=A4)
        _title(fig, f"Task-space swing of {frame}")
        for i, name in enumerate("xyz"):
            sw = analysis.task_swing(r, ee, i)
            s = sw["s"]
            for k, c in enumerate(r.independent):
                axes[i, 0].plot(s, sw["y"][:, k], label=c.name, lw=1)
            for k, a in enumerate(r.actuators):
                axes[i, 1].plot(s, sw["tau"][:, k], label=a.name, lw=1)
            axes[i, 0].set_ylabel("joints [rad or m]", fontsize=8)
            axes[i, 1].set_ylabel("actuator force [N or N m]", fontsize=8)
            for ax in axes[i]:
                ax.set_xlabel(f"displacement along world {name} [m] ({int(sw['reached'].sum())}/{len(s)} reached)",
                              fontsize=8)
                ax.grid(alpha=0.3)
        axes[0, 0].legend(fontsize=6, ncol=2)
        axes[0, 1].legend(fontsize=6, ncol=2)
        _caption(fig, f"{frame} moved along each world axis by ±0.1 m from where it is with every independent "
                      "joint at the middle of its range (orientation free), solved by damped least squares on the "
                      "independent-space Jacobian J_y within the joint ranges: the independent joints along the path "
                      "(left) and the actuator forces that hold it against gravity (right). The path ends where it "
                      "leaves the joint ranges or the workspace.")
        self._save(fig, "task swing")
