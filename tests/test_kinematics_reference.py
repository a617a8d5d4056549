"""models/fetch/fetch.sdf agrees with its reference, models/fetch/KINEMATICS.md, number by number.

Reads the reference's Joints and Links tables and the SDF file as XML (no Drake needed), so a
number changed in one of the two files and not in the other fails here.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

MODEL_DIR = Path(__file__).resolve().parents[1] / "models" / "fetch"
DRAKE_NS = "{http://drake.mit.edu}"
FINGER_MESH_OFFSET_Y = {"r_gripper_finger_link": 0.101425, "l_gripper_finger_link": -0.101425}
"""The finger mesh's y in the finger link frame (KINEMATICS.md, Fingers)."""


def markdown_table(text: str, heading: str) -> list[list[str]]:
    """The rows (cells stripped, backticks removed) of the first table after `## heading`."""
    section = text.split(f"\n## {heading}\n", 1)[1]
    rows = []
    for line in section.splitlines():
        if line.startswith("|"):
            rows.append([c.strip().strip("`") for c in line.strip().strip("|").split("|")])
        elif rows:
            break
    return rows[2:]  # after the header and the |---| line


def numbers(cell: str) -> list[float]:
    return [float(x) for x in cell.split()]


REFERENCE = (MODEL_DIR / "KINEMATICS.md").read_text(encoding="utf-8")
JOINTS = {row[0]: row for row in markdown_table(REFERENCE, "Joints")}
LINKS = {row[0]: row for row in markdown_table(REFERENCE, "Links")}
MODEL = ET.parse(MODEL_DIR / "fetch.sdf").getroot().find("model")
SDF_JOINTS = {j.get("name"): j for j in MODEL.findall("joint")}
SDF_LINKS = {link.get("name"): link for link in MODEL.findall("link")}


def limit(joint, tag):
    element = joint.find(f"axis/limit/{tag}")
    return None if element is None else float(element.text)


def test_the_reference_tables_were_read():
    assert len(JOINTS) == 15 and len(LINKS) == 17
    assert all(len(row) == 11 for row in JOINTS.values())
    assert all(len(row) == 7 for row in LINKS.values())


@pytest.mark.parametrize("name", sorted(JOINTS))
def test_joint_agrees(name):
    _, _, sdf_type, parent_child, origin, axis, lower, upper, velocity, moveit, effort = JOINTS[name]
    joint = SDF_JOINTS[name]
    parent, child = (s.strip() for s in parent_child.split("→"))
    assert (joint.get("type"), joint.find("parent").text, joint.find("child").text) == (sdf_type, parent, child)
    pose = SDF_LINKS[child].find("pose")
    assert pose.get("relative_to") == parent
    np.testing.assert_array_equal(numbers(pose.text), numbers(origin) + [0.0, 0.0, 0.0])
    if sdf_type == "fixed":
        assert joint.find("axis") is None
        return
    np.testing.assert_array_equal(numbers(joint.find("axis/xyz").text), numbers(axis))
    assert (limit(joint, "lower"), limit(joint, "upper")) == (
        (None, None) if lower == "-" else (float(lower), float(upper))
    )
    assert limit(joint, "velocity") == float(velocity)
    assert limit(joint, "effort") == float(effort)
    acceleration = limit(joint, f"{DRAKE_NS}acceleration")
    assert acceleration == (None if moveit == "-" else float(moveit.split("/")[1]))


@pytest.mark.parametrize("name", sorted(LINKS))
def test_link_agrees(name):
    _, mass, com, inertia, box_min, box_max, sdf_box = LINKS[name]
    if sdf_box == "not modelled":
        assert name not in SDF_LINKS
        return
    link = SDF_LINKS[name]
    inertial = link.find("inertial")
    assert float(inertial.find("mass").text) == float(mass)
    np.testing.assert_array_equal(numbers(inertial.find("pose").text), numbers(com) + [0.0] * 3)
    sdf_inertia = [float(inertial.find(f"inertia/{k}").text) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")]
    low, high = np.array(numbers(box_min)), np.array(numbers(box_max))
    low[1] += FINGER_MESH_OFFSET_Y.get(name, 0.0)
    high[1] += FINGER_MESH_OFFSET_Y.get(name, 0.0)
    size = high - low
    if name in FINGER_MESH_OFFSET_Y:  # a solid box of the collision box's size (KINEMATICS.md)
        a, b, c = size
        solid = float(mass) / 12 * np.array([b * b + c * c, 0, 0, a * a + c * c, 0, a * a + b * b])
        np.testing.assert_allclose(sdf_inertia, solid, rtol=1e-5)
    else:
        np.testing.assert_array_equal(sdf_inertia, numbers(inertia))
    centre_text, size_text = sdf_box.split("/")
    np.testing.assert_allclose(numbers(centre_text), (low + high) / 2, atol=1e-9)
    np.testing.assert_allclose(numbers(size_text), size, atol=1e-9)
    # The collision box is the reference's; the visual shapes only draw (models/fetch/README.md).
    collisions = link.findall("collision")
    assert len(collisions) == 1
    np.testing.assert_allclose(numbers(collisions[0].find("pose").text), list((low + high) / 2) + [0.0] * 3, atol=1e-9)
    np.testing.assert_allclose(numbers(collisions[0].find("geometry/box/size").text), size, atol=1e-9)


def test_the_finger_inertia_the_reference_states_is_the_solid_box():
    stated = re.search(r"Ixx ([\d.e-]+),\s+Iyy ([\d.e-]+), Izz ([\d.e-]+) kg", REFERENCE)
    sdf = SDF_LINKS["r_gripper_finger_link"].find("inertial/inertia")
    assert [float(x) for x in stated.groups()] == [float(sdf.find(k).text) for k in ("ixx", "iyy", "izz")]
