#!/usr/bin/env python3
"""Writes stewart_6ups.urdf: spindle's symmetric 6-UPS Stewart-Gough platform (see README.md).

Run from this folder: python3 generate_stewart_6ups.py > stewart_6ups.urdf
"""
import math

R_BASE, R_PLATFORM, HEIGHT = 0.15, 0.10, 0.25  # m
HALF_BASE, HALF_PLATFORM = 10.0, 50.0  # deg: pairs at 120 k +- these angles


def points():
    """Base points b_i and platform points p_i (platform frame), legs paired as in the README."""
    legs = []
    for k in range(3):
        for s in (-1.0, 1.0):
            tb = math.radians(120.0 * k + s * HALF_BASE)
            tp = math.radians(120.0 * k + s * HALF_PLATFORM)
            legs.append(((R_BASE * math.cos(tb), R_BASE * math.sin(tb), 0.0),
                         (R_PLATFORM * math.cos(tp), R_PLATFORM * math.sin(tp), 0.0)))
    return legs


def rpy(R):
    """URDF rpy (R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation matrix given as rows."""
    return (math.atan2(R[2][1], R[2][2]), math.asin(-R[2][0]), math.atan2(R[1][0], R[0][0]))


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def f(v):
    return " ".join(repr(round(c, 15) + 0.0) for c in v)


def link(name, mass, com, ixx, iyy, izz):
    return (f'  <link name="{name}">\n    <inertial>\n      <origin xyz="{f(com)}" rpy="0 0 0"/>\n'
            f'      <mass value="{mass}"/>\n'
            f'      <inertia ixx="{ixx}" ixy="0" ixz="0" iyy="{iyy}" iyz="0" izz="{izz}"/>\n'
            f'    </inertial>\n  </link>\n')


def joint(name, kind, parent, child, xyz, rpy_, axis, lower, upper, effort, velocity):
    return (f'  <joint name="{name}" type="{kind}">\n    <origin xyz="{f(xyz)}" rpy="{f(rpy_)}"/>\n'
            f'    <axis xyz="{axis}"/>\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
            f'    <limit lower="{lower}" upper="{upper}" effort="{effort}" velocity="{velocity}"/>\n'
            f'  </joint>\n')


def main():
    out = ['<?xml version="1.0"?>\n',
           '<!-- spindle\'s symmetric 6-UPS Stewart-Gough platform, written by generate_stewart_6ups.py.\n'
           '     Spanning tree: the platform hangs from the base through six passive virtual joints\n'
           '     (x, y, z, then roll, pitch, yaw about the moving axes); each leg is a U (two revolutes\n'
           '     at the base point), an actuated prismatic rod, and a spherical cut joint (not in the\n'
           '     tree) from the rod end (origin of leg<i>_rod) to the platform. See README.md. -->\n',
           '<robot name="stewart_6ups">\n']
    out.append(link("base", 3.0, (0, 0, -0.01), 0.017, 0.017, 0.034))
    virtual = ["platform_x_link", "platform_y_link", "platform_z_link", "platform_roll_link",
               "platform_pitch_link"]
    chain = [("platform_x", "prismatic", "1 0 0"), ("platform_y", "prismatic", "0 1 0"),
             ("platform_z", "prismatic", "0 0 1"), ("platform_roll", "revolute", "1 0 0"),
             ("platform_pitch", "revolute", "0 1 0"), ("platform_yaw", "revolute", "0 0 1")]
    parent = "base"
    for i, (name, kind, axis) in enumerate(chain):
        child = virtual[i] if i < 5 else "platform"
        xyz = (0, 0, HEIGHT) if i == 0 else (0, 0, 0)
        lim = ("-0.1", "0.1") if kind == "prismatic" else ("-0.6", "0.6")
        out.append(joint(name, kind, parent, child, xyz, (0, 0, 0), axis, lim[0], lim[1], "0", "1"))
        if i < 5:
            # Virtual links of the 6-DOF chain: no body in reality, a negligible mass for the loader.
            out.append(link(child, 1e-4, (0, 0, 0), 1e-9, 1e-9, 1e-9))
        parent = child
    out.append(link("platform", 1.5, (0, 0, 0.005), 0.00541, 0.00541, 0.0108))
    for i, (b, p) in enumerate(points(), start=1):
        k = (p[0], p[1], p[2] + HEIGHT)
        d = tuple(k[c] - b[c] for c in range(3))
        length = math.sqrt(sum(c * c for c in d))
        z = unit(d)
        x = unit(cross((0.0, 0.0, 1.0), z))
        y = cross(z, x)
        R = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
        L = f"leg{i}"
        out.append(joint(f"{L}_u1", "revolute", "base", f"{L}_cross", b, rpy(R), "1 0 0", "-1.2", "1.2", "0", "3"))
        out.append(link(f"{L}_cross", 0.02, (0, 0, 0), 2e-6, 2e-6, 2e-6))
        out.append(joint(f"{L}_u2", "revolute", f"{L}_cross", f"{L}_cylinder", (0, 0, 0), (0, 0, 0), "0 1 0",
                         "-1.2", "1.2", "0", "3"))
        out.append(link(f"{L}_cylinder", 0.35, (0, 0, 0.08), 7.8e-4, 7.8e-4, 7e-5))
        out.append(joint(f"{L}_act", "prismatic", f"{L}_cylinder", f"{L}_rod", (0, 0, length), (0, 0, 0), "0 0 1",
                         "-0.08", "0.08", "400", "0.2"))
        out.append(link(f"{L}_rod", 0.15, (0, 0, -0.06), 1.84e-4, 1.84e-4, 7.5e-6))
    out.append("</robot>\n")
    print("".join(out), end="")


if __name__ == "__main__":
    main()
