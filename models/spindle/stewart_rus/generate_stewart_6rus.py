#!/usr/bin/env python3
"""Writes stewart_6rus.urdf: spindle's symmetric 6-RUS Stewart-Gough platform (see README.md).

Run from this folder: python3 generate_stewart_6rus.py > stewart_6rus.urdf
"""
import math

R_BASE, R_PLATFORM, HEIGHT = 0.15, 0.10, 0.20  # m
HALF_BASE, HALF_PLATFORM = 20.0, 10.0  # deg: pairs at 120 k +- these angles
CRANK = 0.12  # m, crank arm length


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def rpy(x, y, z):
    """URDF rpy of the frame with axes x, y, z (R = Rz Ry Rx)."""
    R = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
    return (math.atan2(R[2][1], R[2][2]), math.asin(-R[2][0]), math.atan2(R[1][0], R[0][0]))


def f(v):
    return " ".join(repr(round(c, 15) + 0.0) for c in v)


def link(name, mass, com, ixx, iyy, izz):
    return (f'  <link name="{name}">\n    <inertial>\n      <origin xyz="{f(com)}" rpy="0 0 0"/>\n'
            f'      <mass value="{mass}"/>\n'
            f'      <inertia ixx="{ixx}" ixy="0" ixz="0" iyy="{iyy}" iyz="0" izz="{izz}"/>\n'
            f'    </inertial>\n  </link>\n')


def joint(name, kind, parent, child, xyz, rpy_, axis=None, lim=None):
    s = f'  <joint name="{name}" type="{kind}">\n    <origin xyz="{f(xyz)}" rpy="{f(rpy_)}"/>\n'
    if axis:
        s += f'    <axis xyz="{axis}"/>\n'
    s += f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
    if lim:
        s += f'    <limit lower="{lim[0]}" upper="{lim[1]}" effort="{lim[2]}" velocity="{lim[3]}"/>\n'
    return s + '  </joint>\n'


def main():
    out = ['<?xml version="1.0"?>\n',
           '<!-- spindle\'s symmetric 6-RUS Stewart-Gough platform, written by generate_stewart_6rus.py.\n'
           '     Spanning tree: the platform hangs from the base through six passive virtual joints\n'
           '     (x, y, z, then roll, pitch, yaw about the moving axes); each leg is an actuated crank\n'
           '     (revolute at the base), a U at the crank end, a rod of fixed length, and a spherical\n'
           '     cut joint (not in the tree) from the rod end (link leg<i>_rod_end) to the platform. -->\n',
           '<robot name="stewart_6rus">\n']
    out.append(link("base", 3.0, (0, 0, -0.01), 0.017, 0.017, 0.034))
    virtual = ["platform_x_link", "platform_y_link", "platform_z_link", "platform_roll_link", "platform_pitch_link"]
    chain = [("platform_x", "prismatic", "1 0 0"), ("platform_y", "prismatic", "0 1 0"),
             ("platform_z", "prismatic", "0 0 1"), ("platform_roll", "revolute", "1 0 0"),
             ("platform_pitch", "revolute", "0 1 0"), ("platform_yaw", "revolute", "0 0 1")]
    parent = "base"
    for i, (name, kind, axis) in enumerate(chain):
        child = virtual[i] if i < 5 else "platform"
        lim = ("-0.1", "0.1", "0", "1") if kind == "prismatic" else ("-0.6", "0.6", "0", "1")
        out.append(joint(name, kind, parent, child, (0, 0, HEIGHT) if i == 0 else (0, 0, 0), (0, 0, 0), axis, lim))
        if i < 5:
            out.append(link(child, 1e-4, (0, 0, 0), 1e-9, 1e-9, 1e-9))
        parent = child
    out.append(link("platform", 1.5, (0, 0, 0.005), 0.00541, 0.00541, 0.0108))
    i = 0
    for k in range(3):
        for s in (-1.0, 1.0):
            i += 1
            L = f"leg{i}"
            tb = math.radians(120.0 * k + s * HALF_BASE)
            tp = math.radians(120.0 * k + s * HALF_PLATFORM)
            a = (R_BASE * math.cos(tb), R_BASE * math.sin(tb), 0.0)
            radial = (math.cos(tb), math.sin(tb), 0.0)
            tangent = (-math.sin(tb) * s, math.cos(tb) * s, 0.0)
            # Crank joint frame: x = the motor axis (radial), y = the crank arm (tangential), z up.
            zc = cross(radial, tangent)
            out.append(joint(f"{L}_crank", "revolute", "base", f"{L}_arm", a, rpy(radial, tangent, zc), "1 0 0",
                             ("-1.0", "1.0", "20", "5")))
            out.append(link(f"{L}_arm", 0.08, (0, CRANK / 2, 0), 1e-4, 5e-6, 1e-4))
            c = tuple(a[j] + CRANK * tangent[j] for j in range(3))
            p = (R_PLATFORM * math.cos(tp), R_PLATFORM * math.sin(tp), HEIGHT)
            d = tuple(p[j] - c[j] for j in range(3))
            length = math.sqrt(sum(x * x for x in d))
            z = unit(d)
            x = unit(cross(z, radial))  # U's first axis: normal to the rod and to the motor axis
            y = cross(z, x)
            # The U frame in the crank link frame (the crank link is rotated by rpy(radial, tangent, zc)).
            Rc = [radial, tangent, zc]  # rows: the crank frame's axes in the base frame
            xl = tuple(sum(Rc[r][j] * x[j] for j in range(3)) for r in range(3))
            yl = tuple(sum(Rc[r][j] * y[j] for j in range(3)) for r in range(3))
            zl = tuple(sum(Rc[r][j] * z[j] for j in range(3)) for r in range(3))
            out.append(joint(f"{L}_u1", "revolute", f"{L}_arm", f"{L}_cross", (0, CRANK, 0), rpy(xl, yl, zl), "1 0 0",
                             ("-1.2", "1.2", "0", "5")))
            out.append(link(f"{L}_cross", 0.02, (0, 0, 0), 2e-6, 2e-6, 2e-6))
            out.append(joint(f"{L}_u2", "revolute", f"{L}_cross", f"{L}_rod", (0, 0, 0), (0, 0, 0), "0 1 0",
                             ("-1.2", "1.2", "0", "5")))
            out.append(link(f"{L}_rod", 0.12, (0, 0, length / 2), 6.2e-4, 6.2e-4, 6e-6))
            out.append(joint(f"{L}_rod_end_joint", "fixed", f"{L}_rod", f"{L}_rod_end", (0, 0, length), (0, 0, 0)))
            out.append(link(f"{L}_rod_end", 0.01, (0, 0, 0), 1e-7, 1e-7, 1e-7))
    out.append("</robot>\n")
    print("".join(out), end="")


if __name__ == "__main__":
    main()
