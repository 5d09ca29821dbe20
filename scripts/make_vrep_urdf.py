#!/usr/bin/env python3
"""Writes env/models/nao_h25_vrep.urdf: the NAO of the paper authors' V-REP scenes.

Starts from the datasheet URDF (env/models/nao_h25.urdf: same joints, axes and leg geometry, which
the V-REP robot shares) and replaces what the V-REP scenes (NAO.ttt, NAO_rampa.ttt) set
differently, as decoded in docs/facts/implementation-facts.md ("The simulated robot the
authors had"):
  - link masses, centres of mass and inertias (V-REP's dynamic values, hand-set and much larger
    than the real links'); principal moments are taken about the link axes, in x, y, z order
    (the facts give the moments, not their axes); the hand's inertia was not decoded, so the
    datasheet hand's tensor is scaled to the V-REP hand's mass;
  - the joint ranges V-REP gives (the others stay the datasheet's);
  - the soles: four 15 mm contact boxes per foot, each modelled by spheres at its four bottom
    corners (walkopt's contact model is spheres), instead of the datasheet sole's 4 corners.
The output is committed; tests/lint/urdf_regen_test.sh checks that this script still writes it
byte for byte. Usage: scripts/make_vrep_urdf.py [SOURCE_URDF [OUT_URDF]] (defaults inside the
repository).
"""
import os
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SRC = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "env/models/nao_h25.urdf")
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "env/models/nao_h25_vrep.urdf")

# Right side (mass kg, CoM in the link frame m, principal moments kg m^2); left = mirror in y.
BODY = {
    "torso": (1.0500, (0, 0, 0.0186), (5.25e-3, 5.04e-3, 1.68e-3)),
    "Neck": (0.0600, (0, 0, 0), (7.0e-5, 7.0e-5, 0.51e-5)),
    "Head": (0.6000, (0.0014, 0, 0.0515), (2.61e-3, 0.97e-3, 2.58e-3)),
    "Pelvis": (0.0712, (-0.0178, 0.0129, 0.0147), (1.99e-4, 1.99e-4, 1.99e-4)),
    "Hip": (0.1300, (-0.0093, 0, -0.0083), (1.95e-4, 3.90e-4, 3.85e-4)),
    "Thigh": (0.3897, (0.0034, -0.0040, -0.0520), (1.64e-3, 1.60e-3, 0.58e-3)),
    "Tibia": (0.2915, (0.0053, -0.0051, -0.0518), (1.18e-3, 1.19e-3, 0.44e-3)),
    "AnklePitch": (0.1340, (-0.0023, 0, 0.0134), (3.1e-4, 5.4e-4, 4.4e-4)),
    "ankle": (0.2000, (0.0201, -0.0022, -0.0377), (1.63e-3, 4.13e-3, 2.67e-3)),
    "Shoulder": (0.0750, (0, 0, 0), (8.4e-5, 1.4e-5, 8.6e-5)),
    "Bicep": (0.1580, (0.0375, -0.0069, 0), (1.1e-4, 3.7e-4, 3.5e-4)),
    "Elbow": (0.0648, (0, 0, 0), (0.56e-5, 7.5e-5, 7.6e-5)),
    "ForeArm": (0.0780, (0.0217, -0.0023, 0.0030), (2.5e-5, 8.9e-5, 8.9e-5)),
    "wrist": (0.1238, (0.049, 0, -0.002), None),
}
# V-REP's joint ranges (rad); left roll ranges mirror the right ones.
RANGES = {
    "LKneePitch": (-0.0923, 2.1125), "RKneePitch": (-0.0923, 2.1125),
    "LHipPitch": (-1.7738, 0.4311), "RHipPitch": (-1.7722, 0.4327),
    "LAnklePitch": (-1.1864, 0.9227), "RAnklePitch": (-1.1864, 0.9227),
    "RHipRoll": (-0.7383, 0.4148), "LHipRoll": (-0.4148, 0.7383),
    "RAnkleRoll": (-0.7859, 0.3886), "LAnkleRoll": (-0.3886, 0.7859),
}
# Right foot contact boxes relative to the ankle roll joint: (x0, x1, y0, y1), +y inward.
FOOT_BOXES = [(-0.0578, -0.0015, -0.0512, -0.0087), (0.0407, 0.0998, -0.0478, -0.0120),
              (-0.0595, -0.0010, 0.0037, 0.0345), (0.0394, 0.1010, 0.0077, 0.0385)]
FOOT_BOTTOM = -0.04519  # box bottoms below the ankle roll joint
R_SPHERE = 0.003


def urdf_name(key, side):
    if key in ("torso", "Neck", "Head"):
        return key
    if key in ("ankle", "wrist"):
        return f"{side.lower()}_{key}"
    return side + key


def fmt(values):
    return " ".join(f"{v:.9g}" for v in values)


def set_inertial(link, mass, com, moments):
    inertial = link.find("inertial")
    inertial.find("origin").set("xyz", fmt(com))
    old_mass = float(inertial.find("mass").get("value"))
    inertial.find("mass").set("value", f"{mass:.9g}")
    tensor = inertial.find("inertia")
    if moments is None:  # not decoded: the datasheet tensor scaled to the new mass
        for k in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz"):
            tensor.set(k, f"{float(tensor.get(k)) * mass / old_mass:.9g}")
        return
    for k, v in zip(("ixx", "iyy", "izz"), moments):
        tensor.set(k, f"{v:.9g}")
    for k in ("ixy", "ixz", "iyz"):
        tensor.set(k, "0")


def foot_spheres(link, side):
    for c in [c for c in link.findall("collision") if "_sole_" in c.get("name")]:
        link.remove(c)
    mirror = 1 if side == "R" else -1
    z = FOOT_BOTTOM + R_SPHERE
    for b, (x0, x1, y0, y1) in enumerate(FOOT_BOXES):
        corners = [(x, y) for x in (x0 + R_SPHERE, x1 - R_SPHERE)
                   for y in (y0 + R_SPHERE, y1 - R_SPHERE)]
        for k, (x, y) in enumerate(corners):
            c = ET.SubElement(link, "collision", name=f"{side.lower()}_sole_box{b}_corner{k}")
            ET.SubElement(c, "origin", xyz=fmt((x, mirror * y, z)), rpy="0 0 0")
            ET.SubElement(ET.SubElement(c, "geometry"), "sphere", radius=f"{R_SPHERE:.9g}")


def main():
    tree = ET.parse(SRC)
    robot = tree.getroot()
    robot.set("name", "NaoH25_vrep_walkopt")
    links = {l.get("name"): l for l in robot.findall("link")}
    for key, (mass, com, moments) in BODY.items():
        for side, mirror in (("R", 1), ("L", -1)):
            name = urdf_name(key, side)
            set_inertial(links[name], mass, (com[0], mirror * com[1], com[2]), moments)
    for joint in robot.findall("joint"):
        if joint.get("name") in RANGES:
            lo, hi = RANGES[joint.get("name")]
            joint.find("limit").set("lower", f"{lo:.9g}")
            joint.find("limit").set("upper", f"{hi:.9g}")
    foot_spheres(links["l_ankle"], "L")
    foot_spheres(links["r_ankle"], "R")
    ET.indent(tree, "  ")
    with open(OUT, "w") as out:
        out.write('<?xml version="1.0"?>\n<!-- The NAO of the paper authors\' V-REP scenes, for '
                  'walkopt. Generated by scripts/make_vrep_urdf.py\n     from env/models/'
                  'nao_h25.urdf and the V-REP scene facts (masses, inertias, joint ranges,\n'
                  '     sole contact boxes as corner spheres). -->\n')
        tree.write(out, encoding="unicode")
        out.write("\n")
    print(f"wrote {OUT}")


main()
