"""The hand-agnostic grasp strategy: candidates, approaches, pre-grasp standoff."""

import numpy as np
import pinocchio as pin
import pytest

from grasp_map.catalog import default_catalog
from grasp_map.hand_map import shipped_hand_map
from grasp_map.strategy import STANDOFF, grasp_candidates

CAT = default_catalog()
POSITION = np.array([0.5, 0.05, 0.0])


def _candidates(obj, grasp, hand="allegro_right", rotation=None):
    hmap = shipped_hand_map(hand)
    rotation = np.eye(3) if rotation is None else rotation
    return grasp_candidates(CAT[obj], hmap[grasp], hmap.frame, pin.SE3(rotation, POSITION), table_height=0.0)


@pytest.mark.parametrize(
    "obj, grasp",
    [
        ("chip_can", "large_diameter"),
        ("apple", "power_sphere"),
        ("fork", "tripod"),
        ("plate", "extension_type"),
        ("mug", "precision_sphere"),
    ],
)
def test_pregrasp_is_the_standoff_back_along_the_approach(obj, grasp):
    for c in _candidates(obj, grasp):
        np.testing.assert_allclose(c.pose.translation - c.pregrasp.translation, STANDOFF * c.approach, atol=1e-12)
        np.testing.assert_array_equal(c.pose.rotation, c.pregrasp.rotation)
        assert abs(np.linalg.norm(c.approach) - 1.0) < 1e-12
        assert np.allclose(c.pose.rotation @ c.pose.rotation.T, np.eye(3), atol=1e-12)


def test_approach_directions_follow_the_grasp_type():
    wrap = [c for c in _candidates("chip_can", "large_diameter") if not c.rejected][0]
    assert abs(wrap.approach[2]) < 1e-9  # from the side, across the long (upright) axis
    sphere = [c for c in _candidates("apple", "power_sphere") if not c.rejected][0]
    np.testing.assert_allclose(sphere.approach, [0, 0, -1], atol=1e-9)  # top-down on a small object
    pinch = [c for c in _candidates("fork", "prismatic_2_finger") if not c.rejected][0]
    assert pinch.approach[2] < -0.99  # top-down on a thin tool
    rim = [c for c in _candidates("plate", "extension_type") if not c.rejected][0]
    assert rim.grip == "rim" and abs(rim.approach[2]) < 1e-9  # at the rim, toward the plate's centre


def test_best_candidate_comes_from_the_robots_side():
    best = [c for c in _candidates("chip_can", "large_diameter") if not c.rejected][0]
    toward = POSITION[:2] / np.linalg.norm(POSITION[:2])
    assert best.approach[:2] @ toward > 0.9


def test_infeasible_candidates_say_why():
    upside_down = np.diag([1.0, -1.0, -1.0])
    under = _candidates("apple", "power_sphere", rotation=upside_down)
    assert any(c.rejected == "approach from below the object's support" for c in under)
    big = _candidates("mug", "large_diameter", hand="panda_gripper")
    assert all(c.rejected and "does not fit the hand's aperture" in c.rejected for c in big)
    ranks = [c.rank for c in _candidates("mug", "large_diameter")]
    assert ranks == list(range(len(ranks)))


def test_spans_come_from_the_stand_in_and_a_grip_wider_than_the_jaws_is_held_across_a_side_that_fits():
    # the catalog gives the gelatin box's top grip the human's 85 mm span; the jaws close across
    # its 28 mm side, as measured on the stand-in
    top = [c for c in _candidates("gelatin_box", "power_disk", hand="panda_gripper") if not c.rejected]
    assert top and all(c.grip == "top" and c.span == pytest.approx(0.028, abs=0.001) for c in top)
    # the sponge's 14 mm edge grip would close along its 114 mm length: turned a quarter, across 72 mm
    edge = [c for c in _candidates("abrasive_sponge", "prismatic_4_finger", hand="panda_gripper") if not c.rejected]
    assert edge and all(c.grip == "edge across 72 mm" and c.span == pytest.approx(0.072, abs=0.001) for c in edge)
    # the potted meat can's side grip closes across its 82 mm height; from the adjacent side across
    # 50 mm, its pads at the centre of the 97 mm deep can or 2 cm inside the face they come to
    side = [c for c in _candidates("potted_meat_can", "medium_wrap", hand="panda_gripper") if not c.rejected]
    assert side and {c.grip for c in side} == {"body across 50 mm", "body across 50 mm near face"}
    for tcp in (c for c in side if c.tilt_deg == 0):
        behind = (POSITION[1] - tcp.pose.translation[1]) * np.sign(tcp.approach[1])  # pads before the centre, m
        assert abs(tcp.approach[1]) > 0.99
        assert behind == pytest.approx(0.0485 - 0.02 if tcp.grip.endswith("near face") else 0.0, abs=1e-6)
    # a grip that fits the hand is not held any other way
    assert {c.grip for c in _candidates("chip_can", "large_diameter", hand="panda_gripper")} == {"body"}


@pytest.mark.parametrize("obj, lean_deg, wall", [("metal_bowl", 35.7, 0.004), ("wine_glass", 18.8, 0.003), ("mug", 0.0, 0.005)])
def test_a_rim_is_pinched_square_to_its_wall(obj, lean_deg, wall):
    """The approach runs down the wall (the bowl's flares out, the glass's leans in near its
    rim), so the jaws close across its thickness; a straight cup wall is pinched from above."""
    rims = [c for c in _candidates(obj, "prismatic_2_finger", hand="panda_gripper") if c.grip == "rim" and not c.rejected]
    assert rims
    for c in rims:
        assert np.degrees(np.arccos(-c.approach[2])) == pytest.approx(lean_deg, abs=1.5)
        assert c.span == pytest.approx(wall, abs=6e-4)  # the thickness, measured square to the wall
    plate = [c for c in _candidates("plate", "extension_type", hand="panda_gripper") if c.grip == "rim"]
    assert all(abs(c.approach[2]) < 1e-9 for c in plate)  # a plate's rim is held from the side, as stated


def test_a_wrap_too_wide_for_the_jaws_at_the_body_falls_back_to_the_neck():
    """The glass cleaner is 80 mm across its body: the Panda's medium wrap takes its 30 mm neck."""
    candidates = _candidates("glass_cleaner", "medium_wrap", hand="panda_gripper")
    assert all(c.rejected and "does not fit" in c.rejected for c in candidates if c.grip.startswith("body"))
    assert [c for c in candidates if c.grip == "neck" and not c.rejected][0].span == pytest.approx(0.030, abs=1e-3)
