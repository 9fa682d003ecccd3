#!/usr/bin/env python3
"""Writes rus3_wrist.urdf: spindle's 3-RUS orientation mechanism (see README.md).

Run from this folder: python3 generate_rus3.py > rus3_wrist.urdf

The platform turns about a passive central spherical joint (in the tree three revolutes about x, y,
z of the moving frame with one origin). Leg i: the platform point k_i, the rod direction n_i (tilted
tangentially by beta_i from the vertical, so that the three rods also resist a turn about z), the
crank end c_i = k_i - L_i n_i, the crank axis w_i normal to the rod (radial, turned about n_i by
tilt_i) and the crank arm d_i = n_i x w_i normal to both, so that at q = 0 the crank pushes along
the rod (the best transmission). The U at c_i: first axis parallel to the crank axis, second axis
d_i; the rod is the z axis of the U frames.
"""
import math

CENTRE = (0.0, 0.0, 0.12)  # m, centre of the spherical joint above the base frame
# Per leg: azimuth [deg], platform radius [m], height of the platform point above the centre [m],
# rod tilt beta [deg], rod length [m], crank arm [m], crank-axis tilt about the rod [deg].
# Deliberately not symmetric (no two legs alike).
LEGS = [
    (0.0, 0.060, 0.000, 40.0, 0.100, 0.060, 0.0),
    (125.0, 0.055, -0.010, 35.0, 0.095, 0.065, 10.0),
    (235.0, 0.065, 0.008, 45.0, 0.105, 0.055, -8.0),
]


def unit(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def add(a, b, s=1.0):
    return tuple(a[j] + s * b[j] for j in range(3))


def rotate(v, axis, angle):
    """Rodrigues: v turned by angle about the unit axis."""
    c, s = math.cos(angle), math.sin(angle)
    k = cross(axis, v)
    d = sum(axis[j] * v[j] for j in range(3))
    return tuple(v[j] * c + k[j] * s + axis[j] * d * (1.0 - c) for j in range(3))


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
           '<!-- spindle\'s 3-RUS orientation mechanism, written by generate_rus3.py.\n'
           '     Spanning tree: the platform hangs from the base through the three revolutes of a\n'
           '     passive central spherical joint (x, y, z of the moving frame, one origin); each leg is\n'
           '     an actuated crank (revolute at the base), a U at the crank end, a rod of fixed length,\n'
           '     and a spherical cut joint (not in the tree) from the rod end (link leg<i>_rod_end) to\n'
           '     the platform. -->\n',
           '<robot name="rus3_wrist">\n']
    out.append(link("base", 2.0, (0, 0, -0.01), 0.006, 0.006, 0.011))
    chain = [("sphere_x", "1 0 0", "sphere_x_link"), ("sphere_y", "0 1 0", "sphere_y_link"),
             ("sphere_z", "0 0 1", "platform")]
    parent = "base"
    for i, (name, axis, child) in enumerate(chain):
        out.append(joint(name, "revolute", parent, child, CENTRE if i == 0 else (0, 0, 0), (0, 0, 0), axis,
                         ("-1.0", "1.0", "0", "5")))
        if child != "platform":
            out.append(link(child, 1e-4, (0, 0, 0), 1e-9, 1e-9, 1e-9))
        parent = child
    out.append(link("platform", 0.4, (0, 0, 0.01), 4e-4, 4e-4, 7e-4))
    for i, (az, rho, h, beta, length, crank, tilt) in enumerate(LEGS, start=1):
        L = f"leg{i}"
        phi, beta, tilt = math.radians(az), math.radians(beta), math.radians(tilt)
        radial = (math.cos(phi), math.sin(phi), 0.0)
        tangent = (-math.sin(phi), math.cos(phi), 0.0)
        k = add(CENTRE, (rho * radial[0], rho * radial[1], h))
        n = add((0.0, 0.0, math.cos(beta)), tangent, math.sin(beta))
        c = add(k, n, -length)
        w = unit(rotate(radial, n, tilt))
        d = cross(n, w)
        a = add(c, d, -crank)
        # Crank joint frame: x = the motor axis w, y = the crank arm d, z = the rod n (at q = 0).
        out.append(joint(f"{L}_crank", "revolute", "base", f"{L}_arm", a, rpy(w, d, n), "1 0 0",
                         ("-1.2", "1.2", "10", "5")))
        out.append(link(f"{L}_arm", 0.05, (0, crank / 2, 0), 3e-5, 2e-6, 3e-5))
        # The U frames have the crank frame's axes: U1 about x (parallel to the crank), U2 about y.
        out.append(joint(f"{L}_u1", "revolute", f"{L}_arm", f"{L}_cross", (0, crank, 0), (0, 0, 0), "1 0 0",
                         ("-1.2", "1.2", "0", "5")))
        out.append(link(f"{L}_cross", 0.01, (0, 0, 0), 1e-6, 1e-6, 1e-6))
        out.append(joint(f"{L}_u2", "revolute", f"{L}_cross", f"{L}_rod", (0, 0, 0), (0, 0, 0), "0 1 0",
                         ("-1.2", "1.2", "0", "5")))
        out.append(link(f"{L}_rod", 0.03, (0, 0, length / 2), 2.5e-5, 2.5e-5, 1e-6))
        out.append(joint(f"{L}_rod_end_joint", "fixed", f"{L}_rod", f"{L}_rod_end", (0, 0, length), (0, 0, 0)))
        out.append(link(f"{L}_rod_end", 0.005, (0, 0, 0), 1e-8, 1e-8, 1e-8))
    out.append("</robot>\n")
    print("".join(out), end="")


if __name__ == "__main__":
    main()
