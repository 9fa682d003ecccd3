#!/usr/bin/env python3
"""Writes models/spindle/book/: small robots of the book's orientational mechanisms (chapters 4 and 20)
with the printed dimensions, each a URDF of its spanning tree plus a submechanism file.

    scripts/make_book_models.py            # (re)writes the files
    scripts/make_book_models.py --check    # exits 1 if a file on disk differs

The files are checked in; this script is how they were made, so that a change of convention is
made once here and not by hand in three URDFs. Standard library only.

Conventions shared by all three (book ch. 4.2): the platform hangs on a universal joint at the
origin, roll θ about the base x axis first, then pitch φ about the rolled y axis
(R = Rot(X, θ) Rot(Y, φ)); at q = 0 the platform frame is the base frame. Each leg's spherical
joint at the base point s_i is two revolutes with a common origin whose frame has z along the
rod, then the actuated prismatic joint along z whose child link's origin is the rod end at q = 0.
The rod end is pinned to the platform (a cut joint, not in the tree).
"""
import argparse
import math
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "models" / "spindle" / "book"
MM = 1e-3


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def scale(a, k):
    return [x * k for x in a]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    return scale(a, 1.0 / norm(a))


def rod_frame_rpy(z):
    """URDF rpy of a frame whose z axis is `z` and whose x axis is ⊥ to the base y axis."""
    x = unit(cross([0.0, 1.0, 0.0], z))
    y = cross(z, x)
    # R = [x y z] (columns); URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
    return [math.atan2(y[2], z[2]), math.asin(-x[2]), math.atan2(x[1], x[0])]


def fmt(v):
    return " ".join(repr(round(c, 15) + 0.0) for c in v)


class Urdf:
    def __init__(self, name):
        self.lines = [f'<robot name="{name}">']

    def link(self, name, mass, com=(0.0, 0.0, 0.0), radius=0.02):
        # A solid sphere's inertia about its centre: the links of these mechanisms are small.
        i = 0.4 * mass * radius * radius
        self.lines.append(
            f'  <link name="{name}"><inertial><origin xyz="{fmt(com)}" rpy="0 0 0"/><mass value="{mass}"/>'
            f'<inertia ixx="{i:.6g}" ixy="0" ixz="0" iyy="{i:.6g}" iyz="0" izz="{i:.6g}"/></inertial></link>'
        )

    def joint(self, name, kind, parent, child, xyz, rpy, axis, lower, upper, effort=None, velocity=None):
        # Passive joints: effort = velocity = 0, as in DFKI's module URDFs (URDF requires both).
        drive = f' effort="{effort or 0:g}" velocity="{velocity or 0:g}"'
        self.lines.append(
            f'  <joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/><axis xyz="{fmt(axis)}"/>'
            f'<limit lower="{lower:.10g}" upper="{upper:.10g}"{drive}/></joint>'
        )

    def text(self):
        return "\n".join(self.lines + ["</robot>", ""])


def mechanism(name, title, s, f, r, rom, stroke, force, speed, masses, kind=None):
    """Returns (urdf, yml) for a 2-SPRR+1U (r > 0) or 2-SPU+1U (r = 0) with base points s_i,
    platform points f_i (mm), offset-link length r (mm), ROM (roll, pitch) in degrees, actuator
    stroke (mm), force (N) and speed (m/s)."""
    s = [scale(p, MM) for p in s]
    f = [scale(p, MM) for p in f]
    r *= MM
    n = [1.0, 0.0, 0.0]  # the offset-link R axis at f_i: the platform's x axis (book Table 4.1)
    u = Urdf(name)
    for link, mass in [("Base", masses["base"]), ("Cross", 0.05), ("Platform", masses["platform"])]:
        u.link(link, mass)
    roll, pitch = [math.radians(a) for a in rom[0]], [math.radians(a) for a in rom[1]]
    u.joint("Roll", "revolute", "Base", "Cross", [0, 0, 0], [0, 0, 0], [1, 0, 0], roll[0], roll[1])
    u.joint("Pitch", "revolute", "Cross", "Platform", [0, 0, 0], [0, 0, 0], [0, 1, 0], pitch[0], pitch[1])
    spanning = ["Roll", "Pitch"]
    legs = []
    lengths = []
    cuts = []
    for i in range(2):
        L = str(i + 1)
        if r > 0:
            # Eq. 4.3: the rod end is the point of the offset-link circle nearest to s_i.
            delta = sub(s[i], f[i])
            k = add(f[i], scale(unit(sub(delta, scale(n, dot(n, delta)))), r))
            u.link("Link" + L, 0.02)
            u.joint("E" + L, "revolute", "Platform", "Link" + L, f[i], [0, 0, 0], n, -math.pi, math.pi)
            spanning.append("E" + L)
        else:
            k = f[i]
        d0 = norm(sub(k, s[i]))
        lengths.append(d0)
        z = unit(sub(k, s[i]))
        for link, mass, com in [("Ball" + L, 0.02, [0, 0, 0]), ("Cylinder" + L, masses["cylinder"], [0, 0, 0.4 * d0]),
                                ("Rod" + L, masses["rod"], [0, 0, -0.3 * d0])]:
            u.link(link, mass, com)
        u.joint("S" + L + "1", "revolute", "Base", "Ball" + L, s[i], rod_frame_rpy(z), [1, 0, 0], -1.2, 1.2)
        u.joint("S" + L + "2", "revolute", "Ball" + L, "Cylinder" + L, [0, 0, 0], [0, 0, 0], [0, 1, 0], -1.2, 1.2)
        u.joint("Act" + L, "prismatic", "Cylinder" + L, "Rod" + L, [0, 0, d0], [0, 0, 0], [0, 0, 1],
                stroke[0] * MM - d0, stroke[1] * MM - d0, force, speed)
        legs.append(["S" + L + "1", "S" + L + "2", "Act" + L])
        axes = ["[0, 0, 0, 1, 0, 0]", "[0, 0, 0, 0, 1, 0]", "[0, 0, 0, 0, 0, 1]"]
        if r > 0:
            # A universal cut at the rod end: its axes are the rod and the tangent τ of the rod
            # end's circle; the rotation about τ × rod is constrained, here in the rod's frame
            # (the frame of Act_i's link: z along the rod, x ⊥ the base y axis).
            tau = unit(cross(n, sub(k, f[i])))
            a = unit(cross(tau, z))
            xr = unit(cross([0.0, 1.0, 0.0], z))
            yr = cross(z, xr)
            axes.append(f"[{dot(a, xr)!r}, {dot(a, yr)!r}, {dot(a, z)!r}, 0, 0, 0]")
        cuts.append(("Rod" + L, "Link" + L if r > 0 else "Platform", axes))
    spanning += legs[0] + legs[1]
    kind = kind or ("2SPRR+1U" if r > 0 else "2SPU+1U")
    yml = (f"# {title}\n"
           f"# Generated by scripts/make_book_models.py; spanning-tree URDF: {name}.urdf.\n"
           f"# Zero-pose actuator lengths: {lengths[0] / MM:.4f} mm, {lengths[1] / MM:.4f} mm; "
           f"the URDF's prismatic coordinates are strokes from these.\n"
           "submechanisms:\n"
           f'- name: "{name}"\n'
           f'  type: "{kind}"\n'
           f'  contextual_name: "{name}"\n'
           f'  file_path: "{name}.urdf"\n'
           '  jointnames_independent: ["Roll", "Pitch"]\n'
           f"  jointnames_spanningtree: [{', '.join(repr(j).replace(chr(39), chr(34)) for j in spanning)}]\n"
           '  jointnames_active: ["Act1", "Act2"]\n')
    names = ["loopTX", "loopTY", "loopTZ", "loopR"]
    twin = (f"# The NUMERICAL twin of {name}.yml: the same joints, closed by Newton's method on the cut\n"
            f"# joints at the rod ends ({'universal: three translations and one rotation' if r > 0 else 'spherical: three translations'}).\n"
            f"# Generated by scripts/make_book_models.py; spanning-tree URDF: {name}.urdf.\n"
            "submechanisms:\n"
            f'- name: "{name}"\n'
            '  type: "NUMERICAL"\n'
            f'  contextual_name: "{name}"\n'
            f'  file_path: "{name}.urdf"\n'
            '  jointnames_independent: ["Roll", "Pitch"]\n'
            f"  jointnames_spanningtree: [{', '.join(repr(j).replace(chr(39), chr(34)) for j in spanning)}]\n"
            '  jointnames_active: ["Act1", "Act2"]\n'
            "  loop_constraints:\n")
    for i, (pred, succ, axes) in enumerate(cuts):
        twin += (f"  - cut_joint: cut{i + 1}\n    predecessor_body: {pred}\n    successor_body: {succ}\n"
                 "    constraint_axes:\n")
        twin += "".join(f"    - {{name: {names[j]}, axis: {a}}}\n" for j, a in enumerate(axes))
    return u.text(), yml, twin


def ch20_points(v, unit_mm):
    """Base and platform points (mm, in the frame of the U joint) of the chapter-20 2UPS-1U from its
    parameter vector v = [a1, φ1, A1z, b1, ψ1, B1z, a2, φ2, A2z, b2, ψ2, B2z, t] (book §20.3.2, in
    the design's normalised length unit): A_i = (a cos φ, a sin φ, A_z) on the base, B_i = (b cos ψ,
    b sin ψ, B_z) on the platform about the U joint at height t, platform pose Trans_z(t) R_x R_y."""
    a1, f1, a1z, b1, p1, b1z, a2, f2, a2z, b2, p2, b2z, t = v
    s = [(a1 * math.cos(f1), a1 * math.sin(f1), a1z - t), (a2 * math.cos(f2), a2 * math.sin(f2), a2z - t)]
    f = [(b1 * math.cos(p1), b1 * math.sin(p1), b1z), (b2 * math.cos(p2), b2 * math.sin(p2), b2z)]
    return [scale(x, unit_mm) for x in s], [scale(x, unit_mm) for x in f]


# The GCI-optimal 2UPS-1U of book Table 20.4, one design unit = 100 mm.
CH20_GCI_BEST = [1.13, -1.02, -0.06, 1.47, -1.01, -0.05, 0.72, 0.44, -0.02, 1.52, 0.54, 0.02, 3.04]
CH20_S, CH20_F = ch20_points(CH20_GCI_BEST, 100.0)

MODELS = [
    dict(name="ankle_2sprr1u_table_4_1",
         title="The RH5 ankle of book Table 4.1 (2-SPRR+1U, offset link r = 30 mm; ROM and actuator of Table 4.3)",
         s=[(-22.30, 25, 291.27), (-22.30, -25, 291.27)], f=[(-70, 40, 0), (-70, -40, 0)], r=30,
         rom=((-57, 57), (-51.5, 45)), stroke=(221, 331), force=754, speed=0.081,
         masses=dict(base=1.0, platform=0.6, cylinder=0.3, rod=0.14)),
    dict(name="torso_2spu1u_table_4_4",
         title="The RH5 torso of book Table 4.4 (2-SPU+1U; ROM and actuator of Table 4.5)",
         s=[(-80.49, 20, -210), (-80.49, -20, -210)], f=[(-91.22, 76.81, 23), (-91.22, -76.81, 23)], r=0,
         rom=((-36, 36), (-25, 29)), stroke=(195, 284), force=2716, speed=0.291,
         masses=dict(base=2.0, platform=8.0, cylinder=0.5, rod=0.2)),
    dict(name="ankle_2spu1u_table_4_6",
         title="The comparison ankle of book §4.4.3 / Table 4.6 (2-SPU+1U on the Table 4.1 points, r = 0)",
         s=[(-22.30, 25, 291.27), (-22.30, -25, 291.27)], f=[(-70, 40, 0), (-70, -40, 0)], r=0,
         rom=((-57, 57), (-51.5, 45)), stroke=(221, 331), force=754, speed=0.081,
         masses=dict(base=1.0, platform=0.6, cylinder=0.3, rod=0.14)),
    # Table 20.3 asks for the roll/pitch disk of radius 1 rad; the stroke (spindle's choice) covers
    # it (leg lengths 182–433 mm there), wider than the book's optimised stroke-1.5 bracket
    # [254, 380] mm, which holds the most valid points rather than all. Force, speed and masses are
    # spindle's (chapter 20 gives none).
    dict(name="rcm_2ups1u_table_20_4",
         title="The GCI-optimal 2UPS-1U of book Table 20.4 (design unit 100 mm)",
         s=CH20_S, f=CH20_F, r=0, rom=((-60, 60), (-60, 60)), stroke=(180, 440), force=1000, speed=0.1,
         masses=dict(base=1.0, platform=1.0, cylinder=0.3, rod=0.14), kind="2UPS-1U"),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--check", action="store_true", help="compare with the files on disk, write nothing")
    args = parser.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    stale = []
    for m in MODELS:
        urdf, yml, twin = mechanism(**m)
        for path, text in [(OUT / (m["name"] + ".urdf"), urdf), (OUT / (m["name"] + ".yml"), yml),
                           (OUT / (m["name"] + "_numerical.yml"), twin)]:
            if args.check:
                if not path.exists() or path.read_text() != text:
                    stale.append(str(path.relative_to(ROOT)))
            else:
                path.write_text(text)
    if stale:
        print("out of date (run scripts/make_book_models.py):", *stale, sep="\n  ")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
