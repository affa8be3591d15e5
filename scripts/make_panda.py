#!/usr/bin/env python3
"""Writes assets/robots/panda.urdf: a Franka Emika Panda (7 joints) with its parallel hand.

Run from the repository root:  python3 scripts/make_panda.py

Kinematics, joint limits, speed and torque limits are the published ones of Franka's ROS
description (franka_description, panda_arm / hand): link frames, joint origins and axes as
there, link names panda_link0 .. panda_link8, panda_hand, two fingers of which the second is a
mimic of the first (0 .. 4 cm each, 8 cm open). Masses and centres of mass of links 1-7: the
identified values of Gaz, Cognetti, Oliva, Robuffo Giordano and De Luca, "Dynamic
Identification of the Franka Emika Panda Robot With Retrieval of Feasible Parameters Using
Penalty-Based Optimization", IEEE RA-L 4(4), 2019; inertia tensors of solid cylinders of the
drawn shapes about those centres (our estimate). The shapes are cylinders and boxes made here
that enclose each link roughly as the real housings do; they are not Franka's meshes.
Sources: docs/robots.md.
"""
import math
import os

import make_robots as mr

PI2 = math.pi / 2
WHITE = "white"
DARK = "dark"

# (name, parent, child, xyz, rpy, (lower, upper), velocity rad/s, effort N m)
JOINTS = [
    ("panda_joint1", "panda_link0", "panda_link1", (0, 0, 0.333), (0, 0, 0), (-2.8973, 2.8973), 2.175, 87.0),
    ("panda_joint2", "panda_link1", "panda_link2", (0, 0, 0), (-PI2, 0, 0), (-1.7628, 1.7628), 2.175, 87.0),
    ("panda_joint3", "panda_link2", "panda_link3", (0, -0.316, 0), (PI2, 0, 0), (-2.8973, 2.8973), 2.175, 87.0),
    ("panda_joint4", "panda_link3", "panda_link4", (0.0825, 0, 0), (PI2, 0, 0), (-3.0718, -0.0698), 2.175, 87.0),
    ("panda_joint5", "panda_link4", "panda_link5", (-0.0825, 0.384, 0), (-PI2, 0, 0), (-2.8973, 2.8973), 2.61, 12.0),
    ("panda_joint6", "panda_link5", "panda_link6", (0, 0, 0), (PI2, 0, 0), (-0.0175, 3.7525), 2.61, 12.0),
    ("panda_joint7", "panda_link6", "panda_link7", (0.088, 0, 0), (PI2, 0, 0), (-2.8973, 2.8973), 2.61, 12.0),
]

# Gaz et al. 2019, Table of identified parameters: mass (kg) and centre of mass (link frame, m).
MASS_COM = {
    "panda_link1": (4.970684, (0.003875, 0.002081, -0.1750)),
    "panda_link2": (0.646926, (-0.003141, -0.02872, 0.003495)),
    "panda_link3": (3.228604, (0.027518, 0.039252, -0.066502)),
    "panda_link4": (3.587895, (-0.05317, 0.104419, 0.027454)),
    "panda_link5": (1.225946, (-0.011953, 0.041065, -0.038437)),
    "panda_link6": (1.666555, (0.060149, -0.014117, -0.010517)),
    "panda_link7": (0.735522, (0.010517, -0.004252, 0.061597)),
}

ALONG_Y = (PI2, 0, 0)  # a cylinder's axis (its z) turned onto the link's y axis
NONE = (0, 0, 0)

# Each link's shapes in its own frame: (kind, xyz, rpy, spec, material); a cylinder's spec is
# (radius, length) along its z.
SHAPES = {
    "panda_link0": [("cylinder", (0, 0, 0.095), NONE, (0.08, 0.19), WHITE),
                    ("box", (-0.08, 0, 0.05), NONE, (0.12, 0.12, 0.10), WHITE)],
    "panda_link1": [("cylinder", (0, 0, -0.095), NONE, (0.065, 0.19), WHITE),
                    ("cylinder", (0, 0, 0), ALONG_Y, (0.065, 0.13), WHITE)],
    "panda_link2": [("cylinder", (0, 0, 0), NONE, (0.065, 0.13), WHITE),
                    ("cylinder", (0, -0.155, 0), ALONG_Y, (0.06, 0.19), WHITE)],
    "panda_link3": [("cylinder", (0, 0, -0.045), NONE, (0.06, 0.09), WHITE),
                    ("box", (0.04, 0, -0.02), NONE, (0.08, 0.10, 0.08), WHITE),
                    ("cylinder", (0.0825, 0, 0), ALONG_Y, (0.06, 0.12), DARK)],
    "panda_link4": [("cylinder", (0, 0, 0), NONE, (0.06, 0.12), DARK),
                    ("box", (-0.04, 0.05, 0), NONE, (0.09, 0.09, 0.10), WHITE),
                    ("cylinder", (-0.0825, 0.13, 0), ALONG_Y, (0.055, 0.14), WHITE)],
    "panda_link5": [("cylinder", (0, 0, -0.107), NONE, (0.055, 0.154), WHITE),
                    ("cylinder", (0, 0, 0), ALONG_Y, (0.055, 0.11), WHITE)],
    "panda_link6": [("cylinder", (0, 0, 0), NONE, (0.05, 0.10), DARK),
                    ("box", (0.05, 0, 0), NONE, (0.08, 0.085, 0.085), WHITE)],
    "panda_link7": [("cylinder", (0, 0, 0.055), NONE, (0.045, 0.09), DARK)],
    "panda_hand": [("cylinder", (0, 0, 0.01), NONE, (0.04, 0.02), DARK),
                   ("box", (0, 0, 0.038), NONE, (0.06, 0.20, 0.04), WHITE)],
}

FINGER_OPEN = 0.04  # each finger's travel, m (8 cm between the pads fully open)


def cylinder_inertia(kind, spec, mass):
    """Principal moments about a body's centre for its largest drawn shape (rough, positive)."""
    if kind == "cylinder":
        r, length = spec
        side = mass * (3 * r * r + length * length) / 12
        return side, side, mass * r * r / 2
    a, b, c = spec
    return mass * (b * b + c * c) / 12, mass * (a * a + c * c) / 12, mass * (a * a + b * b) / 12


def link_body(name):
    shapes = SHAPES[name]
    body = ""
    if name in MASS_COM:
        mass, com = MASS_COM[name]
        kind, _, _, spec, _ = max(shapes, key=lambda s: s[3][1] if s[0] == "cylinder" else max(s[3]))
        body += mr.inertial(mass, com, *cylinder_inertia(kind, spec, mass))
    elif name == "panda_link0":
        body += mr.inertial(2.9, (-0.025, 0, 0.06), 0.01, 0.01, 0.009)
    elif name == "panda_hand":
        body += mr.inertial(0.73, (0, 0, 0.03), 0.0025, 0.0004, 0.0025)
    for kind, xyz, rpy, spec, material in shapes:
        body += mr.geom(kind, xyz, rpy, spec, material)
    return body


def arm():
    s = mr.link("panda_link0", link_body("panda_link0"))
    for name, parent, child, xyz, rpy, (lo, hi), vel, eff in JOINTS:
        s += mr.link(child, link_body(child))
        s += mr.joint(name, "revolute", parent, child, xyz, rpy, (0, 0, 1), (lo, hi, vel, eff))
    s += mr.link("panda_link8") + mr.joint("panda_joint8", "fixed", "panda_link7", "panda_link8", (0, 0, 0.107), NONE)
    return s


def hand():
    """The Franka hand on the flange, turned -45 deg; fingers slide along the hand's y."""
    s = mr.link("panda_hand", link_body("panda_hand"))
    s += mr.joint("panda_hand_joint", "fixed", "panda_link8", "panda_hand", (0, 0, 0), (0, 0, -math.pi / 4))
    for side, sign in (("left", 1), ("right", -1)):
        name = f"panda_{side}finger"
        body = mr.inertial(0.015, (0, sign * 0.01, 0.027), 4e-6, 4e-6, 1e-6)
        body += mr.geom("box", (0, sign * 0.01, 0.027), NONE, (0.02, 0.02, 0.054), DARK)
        s += mr.link(name, body)
        j = mr.joint(f"panda_finger_joint{1 if sign > 0 else 2}", "prismatic", "panda_hand", name,
                     (0, 0, 0.0584), NONE, (0, sign, 0), (0.0, FINGER_OPEN, 0.2, 20.0))
        if sign < 0:
            j = j.replace("  </joint>\n", '    <mimic joint="panda_finger_joint1" multiplier="1" offset="0"/>\n  </joint>\n')
        s += j
    # The tool centre point between the finger pads (franka_description's panda_hand_tcp).
    s += mr.link("panda_hand_tcp") + mr.joint("panda_hand_tcp_joint", "fixed", "panda_hand", "panda_hand_tcp",
                                              (0, 0, 0.1034), NONE)
    return s


def main():
    text = mr.header("panda", "Franka Emika Panda with its hand: franka_description kinematics and limits, "
                     "Gaz et al. 2019 masses; panda_finger_joint2 mimics panda_finger_joint1")
    text = text.replace("scripts/make_robots.py", "scripts/make_panda.py")
    text += mr.materials([(WHITE, (0.93, 0.93, 0.92, 1)), (DARK, (0.20, 0.21, 0.23, 1))])
    text += arm() + hand() + "</robot>\n"
    mr.write("panda.urdf", text)


if __name__ == "__main__":
    main()
