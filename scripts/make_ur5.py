#!/usr/bin/env python3
"""Writes assets/robots/ur5_description/: a UR5 description package laid out as ROS ones are.

Run from the repository root:  python3 scripts/make_ur5.py

- package.xml, urdf/ur5.urdf (the arm) and urdf/ur5_gripper.urdf (with a two-finger parallel
  gripper whose second finger is a mimic joint), mesh names as package://ur5_description/...
- meshes/visual/*.dae: COLLADA 1.4.1, Z_UP, unit metre, two materials per link (blue joint
  caps, light grey tubes), geometry under a translated node (the node hierarchy matters).
- meshes/collision/*.stl: binary STL of the same shapes in the link frame.

Kinematics: the published UR5 values (d1 0.089159, a2 0.425, a3 0.39225, d4 0.10915,
d5 0.09465, d6 0.0823; shoulder and elbow offsets 0.13585 and 0.1197) in the joint layout of
the ROS ur_description package; masses and limits from the UR5 data sheet. The meshes are
simple cylinders made here, not Universal Robots' meshes. Sources: docs/robots.md.
"""
import math
import os
import struct

import make_robots as mr

PKG = "ur5_description"
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets", "robots", PKG)
SEGMENTS = 24
BLUE = (0.36, 0.62, 0.80, 1.0)
GREY = (0.80, 0.81, 0.82, 1.0)
NODE_SHIFT = 0.05  # the DAE vertices sit this much below z = 0; their node lifts them back


def cylinder(axis, centre, radius, z0, z1):
    """Triangles of a closed cylinder along axis 'x', 'y' or 'z' through centre, from z0 to z1."""
    def place(u, v, w):
        if axis == "z":
            p = (u, v, w)
        elif axis == "y":
            p = (v, w, u)   # right-handed: (z, x, y) -> local (u, v, w)
        else:
            p = (w, u, v)
        return tuple(c + d for c, d in zip(centre, p))
    ring = [(radius * math.cos(2 * math.pi * k / SEGMENTS), radius * math.sin(2 * math.pi * k / SEGMENTS))
            for k in range(SEGMENTS)]
    tris = []
    for k in range(SEGMENTS):
        (u0, v0), (u1, v1) = ring[k], ring[(k + 1) % SEGMENTS]
        a, b = place(u0, v0, z0), place(u1, v1, z0)
        c, d = place(u1, v1, z1), place(u0, v0, z1)
        tris += [(a, b, c), (a, c, d)]
        tris.append((place(0, 0, z1), d, c))
        tris.append((place(0, 0, z0), b, a))
    return tris


# Each link: (name, [(colour, [cylinder args...])]) in the link's own frame.
def link_shapes():
    return {
        "base_link": [(GREY, [("z", (0, 0, 0), 0.075, 0.0, 0.082)]),
                      (BLUE, [("z", (0, 0, 0), 0.060, 0.082, 0.089)])],
        "shoulder_link": [(BLUE, [("z", (0, 0, 0), 0.060, -0.005, 0.075)]),
                          (GREY, [("y", (0, 0, 0), 0.060, 0.060, 0.105)])],
        "upper_arm_link": [(BLUE, [("y", (0, 0, 0), 0.060, -0.040, 0.030)]),
                           (GREY, [("z", (0, 0, 0), 0.045, 0.060, 0.365),
                                   ("y", (0, 0, 0.425), 0.050, -0.045, 0.000)])],
        "forearm_link": [(BLUE, [("y", (0, 0, 0), 0.050, 0.000, 0.045)]),
                         (GREY, [("z", (0, 0, 0), 0.038, 0.050, 0.340),
                                 ("y", (0, 0, 0.39225), 0.040, 0.000, 0.045)])],
        "wrist_1_link": [(BLUE, [("y", (0, 0, 0), 0.040, 0.045, 0.055)]),
                         (GREY, [("z", (0, 0.093, 0), 0.040, -0.040, 0.040)])],
        "wrist_2_link": [(BLUE, [("z", (0, 0, 0), 0.040, 0.040, 0.050)]),
                         (GREY, [("y", (0, 0, 0.09465), 0.040, -0.040, 0.040)])],
        "wrist_3_link": [(BLUE, [("y", (0, 0, 0), 0.040, 0.040, 0.050)]),
                         (GREY, [("y", (0, 0, 0), 0.032, 0.050, 0.0823)])],
    }


def triangles_of(groups):
    return [[t for args in cyls for t in cylinder(*args)] for _, cyls in groups]


def fmt(x):
    return "%.6g" % x


def write_dae(path, groups):
    effects, materials, geometries, instances = "", "", "", ""
    for i, ((r, g, b, a), _) in enumerate(groups):
        effects += (f'    <effect id="effect{i}"><profile_COMMON><technique sid="common"><phong>'
                    f'<diffuse><color>{fmt(r)} {fmt(g)} {fmt(b)} {fmt(a)}</color></diffuse>'
                    f'</phong></technique></profile_COMMON></effect>\n')
        materials += f'    <material id="material{i}" name="material{i}"><instance_effect url="#effect{i}"/></material>\n'
    for i, tris in enumerate(triangles_of(groups)):
        pts = [p for t in tris for p in t]
        pos = " ".join(f"{fmt(x)} {fmt(y)} {fmt(z - NODE_SHIFT)}" for x, y, z in pts)
        idx = " ".join(str(k) for k in range(len(pts)))
        geometries += (f'    <geometry id="mesh{i}"><mesh>\n'
                       f'      <source id="mesh{i}-pos"><float_array id="mesh{i}-arr" count="{3 * len(pts)}">{pos}</float_array>\n'
                       f'        <technique_common><accessor source="#mesh{i}-arr" count="{len(pts)}" stride="3">'
                       f'<param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>'
                       f'</accessor></technique_common></source>\n'
                       f'      <vertices id="mesh{i}-vtx"><input semantic="POSITION" source="#mesh{i}-pos"/></vertices>\n'
                       f'      <triangles material="m{i}" count="{len(tris)}"><input semantic="VERTEX" source="#mesh{i}-vtx" offset="0"/>'
                       f'<p>{idx}</p></triangles>\n'
                       f'    </mesh></geometry>\n')
        instances += (f'        <instance_geometry url="#mesh{i}"><bind_material><technique_common>'
                      f'<instance_material symbol="m{i}" target="#material{i}"/></technique_common></bind_material>'
                      f'</instance_geometry>\n')
    text = ('<?xml version="1.0" encoding="utf-8"?>\n'
            '<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">\n'
            '  <asset><contributor><authoring_tool>scripts/make_ur5.py</authoring_tool></contributor>'
            '<unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>\n'
            f'  <library_effects>\n{effects}  </library_effects>\n'
            f'  <library_materials>\n{materials}  </library_materials>\n'
            f'  <library_geometries>\n{geometries}  </library_geometries>\n'
            '  <library_visual_scenes><visual_scene id="scene">\n'
            f'      <node id="body"><translate>0 0 {fmt(NODE_SHIFT)}</translate>\n{instances}      </node>\n'
            '  </visual_scene></library_visual_scenes>\n'
            '  <scene><instance_visual_scene url="#scene"/></scene>\n</COLLADA>\n')
    with open(path, "w") as fh:
        fh.write(text)


def write_stl(path, groups):
    tris = [t for g in triangles_of(groups) for t in g]
    with open(path, "wb") as fh:
        fh.write(b"scripts/make_ur5.py".ljust(80, b" "))
        fh.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            u = [b[i] - a[i] for i in range(3)]
            v = [c[i] - a[i] for i in range(3)]
            n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
            norm = math.sqrt(sum(x * x for x in n)) or 1.0
            fh.write(struct.pack("<12fH", *(x / norm for x in n), *a, *b, *c, 0))


# (joint, type, parent, child, xyz, rpy, axis, (lower, upper, velocity, effort))
TWO_PI = 2 * math.pi
JOINTS = [
    ("shoulder_pan_joint", "base_link", "shoulder_link", (0, 0, 0.089159), (0, 0, 0), (0, 0, 1), 150.0, 3.15),
    ("shoulder_lift_joint", "shoulder_link", "upper_arm_link", (0, 0.13585, 0), (0, math.pi / 2, 0), (0, 1, 0), 150.0, 3.15),
    ("elbow_joint", "upper_arm_link", "forearm_link", (0, -0.1197, 0.425), (0, 0, 0), (0, 1, 0), 150.0, 3.15),
    ("wrist_1_joint", "forearm_link", "wrist_1_link", (0, 0, 0.39225), (0, math.pi / 2, 0), (0, 1, 0), 28.0, 3.2),
    ("wrist_2_joint", "wrist_1_link", "wrist_2_link", (0, 0.093, 0), (0, 0, 0), (0, 0, 1), 28.0, 3.2),
    ("wrist_3_joint", "wrist_2_link", "wrist_3_link", (0, 0, 0.09465), (0, 0, 0), (0, 1, 0), 28.0, 3.2),
]
# UR5 data sheet masses (kg), centres of mass along each link, inertia of a solid cylinder.
MASSES = {"base_link": (4.0, (0, 0, 0.04), 0.075, 0.08), "shoulder_link": (3.7, (0, 0, 0), 0.06, 0.15),
          "upper_arm_link": (8.393, (0, 0, 0.28), 0.06, 0.425), "forearm_link": (2.275, (0, 0, 0.25), 0.05, 0.392),
          "wrist_1_link": (1.219, (0, 0, 0), 0.04, 0.12), "wrist_2_link": (1.219, (0, 0, 0), 0.04, 0.12),
          "wrist_3_link": (0.1879, (0, 0.0713, 0), 0.0375, 0.0345)}


def cylinder_inertial(mass, com, r, length):
    ia = mass * r * r / 2
    it = mass * (3 * r * r + length * length) / 12
    return mr.inertial(mass, com, it, it, ia)


def mesh_link(name):
    uri = f"package://{PKG}/meshes"
    m, com, r, length = MASSES[name]
    body = cylinder_inertial(m, com, r, length)
    body += (f'    <visual>\n      <origin xyz="0 0 0" rpy="0 0 0"/>\n'
             f'      <geometry><mesh filename="{uri}/visual/{name}.dae"/></geometry>\n    </visual>\n'
             f'    <collision>\n      <origin xyz="0 0 0" rpy="0 0 0"/>\n'
             f'      <geometry><mesh filename="{uri}/collision/{name}.stl"/></geometry>\n    </collision>\n')
    return mr.link(name, body)


def arm():
    s = ""
    for name in ["base_link"] + [j[2] for j in JOINTS]:
        s += mesh_link(name)
    for name, parent, child, xyz, rpy, axis, effort, velocity in JOINTS:
        s += mr.joint(name, "revolute", parent, child, xyz, rpy, axis, (-TWO_PI, TWO_PI, velocity, effort))
    # tool0: the flange, z out of it (ROS-Industrial convention); ee_link as in ur_description.
    s += mr.link("tool0") + mr.joint("wrist_3_link-tool0_fixed_joint", "fixed", "wrist_3_link", "tool0",
                                     (0, 0.0823, 0), (-math.pi / 2, 0, 0))
    s += mr.link("ee_link") + mr.joint("ee_fixed_joint", "fixed", "wrist_3_link", "ee_link",
                                       (0, 0.0823, 0), (0, 0, math.pi / 2))
    return s


def gripper():
    """A parallel gripper on tool0: two fingers sliding in x; finger 2 mimics finger 1."""
    s = mr.link("gripper_base", mr.inertial(0.4, (0, 0, 0.02), 3e-4, 3e-4, 4e-4) +
                mr.geom("box", (0, 0, 0.02), (0, 0, 0), (0.10, 0.05, 0.04), "dark"))
    s += mr.joint("gripper_mount", "fixed", "tool0", "gripper_base", (0, 0, 0), (0, 0, 0))
    for i, sign in ((1, 1), (2, -1)):
        name = f"finger_{i}"
        s += mr.link(name, mr.inertial(0.05, (0, 0, 0.03), 2e-5, 2e-5, 5e-6) +
                     mr.geom("box", (sign * 0.0075, 0, 0.03), (0, 0, 0), (0.015, 0.03, 0.06), "finger"))
        j = mr.joint(f"finger_joint{i}", "prismatic", "gripper_base", name, (0, 0, 0.04), (0, 0, 0), (sign, 0, 0),
                     (0.0, 0.045, 0.1, 40.0))
        if i == 2:
            j = j.replace("  </joint>\n", '    <mimic joint="finger_joint1" multiplier="1" offset="0"/>\n  </joint>\n')
        s += j
    s += mr.link("tool") + mr.joint("tool_point", "fixed", "gripper_base", "tool", (0, 0, 0.085), (0, 0, 0))
    return s


def urdf(name, body, note):
    mats = mr.materials([("dark", (0.20, 0.21, 0.23, 1)), ("finger", (0.55, 0.57, 0.60, 1))])
    return mr.header(name, note) + mats + body + "</robot>\n"


def main():
    for sub in ("urdf", "meshes/visual", "meshes/collision"):
        os.makedirs(os.path.join(OUT, sub), exist_ok=True)
    for name, groups in link_shapes().items():
        write_dae(os.path.join(OUT, "meshes", "visual", name + ".dae"), groups)
        write_stl(os.path.join(OUT, "meshes", "collision", name + ".stl"), groups)
    with open(os.path.join(OUT, "package.xml"), "w") as fh:
        fh.write('<?xml version="1.0"?>\n<!-- Generated by scripts/make_ur5.py -->\n<package format="2">\n'
                 f'  <name>{PKG}</name>\n  <version>0.1.0</version>\n'
                 '  <description>A UR5 laid out as a ROS description package (TaskAnim test asset).</description>\n'
                 '  <maintainer email="taskanim@localhost">TaskAnim</maintainer>\n  <license>BSD</license>\n'
                 '</package>\n')
    with open(os.path.join(OUT, "urdf", "ur5.urdf"), "w") as fh:
        fh.write(urdf("ur5", arm(), "UR5: COLLADA visuals, STL collisions, package:// names"))
    with open(os.path.join(OUT, "urdf", "ur5_gripper.urdf"), "w") as fh:
        fh.write(urdf("ur5_gripper", arm() + gripper(), "UR5 with a parallel gripper; finger_joint2 mimics finger_joint1"))


if __name__ == "__main__":
    main()
