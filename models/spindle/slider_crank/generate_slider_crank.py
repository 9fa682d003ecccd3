#!/usr/bin/env python3
"""Writes spindle's 3D slider-crank URDFs (SU and SS variants); see README.md.

python3 generate_slider_crank.py   # writes slider_crank_su.urdf and slider_crank_ss.urdf
"""
import math

YC, ZC = 0.03, 0.04  # crank axis: parallel to x through (0, YC, ZC) [m]
R = 0.05  # crank radius [m]
L = 0.2  # rod length, pin to slider ball [m]
P0 = (0.0, YC, ZC + R)  # crank pin at phi = 0
D0 = math.sqrt(L * L - P0[1] ** 2 - P0[2] ** 2)  # slider ball on the x axis at q = 0
B0 = (D0, 0.0, 0.0)


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def unit(a):
    n = math.sqrt(sum(x * x for x in a))
    return tuple(x / n for x in a)


def fmt(v):
    return " ".join(repr(float(x)) for x in v)


ROD = sub(B0, P0)
AX = unit(ROD)  # third ball axis: along the rod
AZ = unit(cross((1.0, 0.0, 0.0), ROD))  # first axis: normal to the crank axis and the rod
AY = cross(AZ, AX)


def inertial(mass, com, inertia):
    ixx, iyy, izz, ixy, ixz, iyz = inertia
    return f"""    <inertial>
      <origin xyz="{fmt(com)}" rpy="0 0 0"/>
      <mass value="{mass}"/>
      <inertia ixx="{ixx!r}" ixy="{ixy!r}" ixz="{ixz!r}" iyy="{iyy!r}" iyz="{iyz!r}" izz="{izz!r}"/>
    </inertial>"""


def rod_inertia(mass):
    # slender rod: m L^2 / 12 about axes normal to it, 1e-6 kg m^2 about its own axis
    ip, ia = mass * L * L / 12.0, 1e-6
    d = AX
    m = [[ia * d[i] * d[j] + ip * ((1.0 if i == j else 0.0) - d[i] * d[j]) for j in range(3)] for i in range(3)]
    return (m[0][0], m[1][1], m[2][2], m[0][1], m[0][2], m[1][2])


def link(name, body):
    return f'  <link name="{name}">\n{body}\n  </link>\n'


def joint(name, kind, parent, child, xyz, axis, lower, upper):
    return f"""  <joint name="{name}" type="{kind}">
    <origin xyz="{fmt(xyz)}" rpy="0 0 0"/>
    <axis xyz="{fmt(axis)}"/>
    <parent link="{parent}"/>
    <child link="{child}"/>
    <limit lower="{lower}" upper="{upper}" effort="10" velocity="20"/>
  </joint>
"""


SMALL = inertial(0.01, (0, 0, 0), (1e-7, 1e-7, 1e-7, 0, 0, 0))


def urdf(ss):
    name = "slider_crank_ss" if ss else "slider_crank_su"
    kind = "SS (ball ZYX at the pin, spherical cut at the slider)" if ss else "SU (universal at the pin, spherical cut at the slider)"
    out = f"""<?xml version="1.0"?>
<!-- spindle's 3D slider-crank (book section 7.1.5), {kind}; written by
     generate_slider_crank.py (edit the script, not this file). Dimensions are spindle's, see
     README.md. The rod end (origin of the slider link) is pinned to the rod by a spherical cut
     joint that is not in the tree. -->
<robot name="{name}">
"""
    out += link("ground", inertial(2.0, (0, 0, 0), (0.01, 0.01, 0.01, 0, 0, 0)))
    out += joint("crank", "revolute", "ground", "crank_link", (0.0, YC, ZC), (1, 0, 0), -100, 100)
    out += link("crank_link", inertial(0.5, (0, 0, R / 2), (4e-4, 4e-4, 5e-5, 0, 0, 0)))
    out += joint("rod_b1", "revolute", "crank_link", "rod_b1_link", (0.0, 0.0, R), AZ, -3.1, 3.1)
    out += link("rod_b1_link", SMALL)
    last = "rod_link"
    if ss:
        out += joint("rod_b2", "revolute", "rod_b1_link", "rod_b2_link", (0, 0, 0), AY, -3.1, 3.1)
        out += link("rod_b2_link", SMALL)
        out += joint("rod_spin", "revolute", "rod_b2_link", last, (0, 0, 0), AX, -3.1, 3.1)
    else:
        out += joint("rod_b2", "revolute", "rod_b1_link", last, (0, 0, 0), AY, -3.1, 3.1)
    out += link(last, inertial(0.3, tuple(x / 2 for x in ROD), rod_inertia(0.3)))
    out += joint("slider", "prismatic", "ground", "slider_link", B0, (1, 0, 0), -0.5, 0.5)
    out += link("slider_link", inertial(1.0, (0, 0, 0), (1e-3, 1e-3, 1e-3, 0, 0, 0)))
    out += "</robot>\n"
    return name, out


for ss in (False, True):
    name, text = urdf(ss)
    with open(name + ".urdf", "w") as f:
        f.write(text)
print("d0 =", D0, "rod axis", AX)
