"""Every clause of an instruction planned, or refused with its reason; destinations from the scene."""

import numpy as np
import pytest

from lfo.affordance import AffordanceDB
from lfo.skill.record import Skill
from lfo.skill.scene import default_scene, parse_scene
from lfo.skill.teach import Teacher
from lfo_base.errors import ValidationError

SCENE = {
    "pose": [0.5, 0.05, 0.0],
    "objects": [
        {"name": "plate", "pose": [0.40, -0.33, 0.0]},
        {"name": "bowl", "object": "metal_bowl", "pose": [0.35, 0.25, 0.0]},
    ],
}
PLATE_TOP = 0.0245  # m: the plate stand-in's highest point


@pytest.fixture(scope="module")
def teacher():
    return Teacher(AffordanceDB.shipped())


@pytest.fixture(scope="module")
def scene():
    return parse_scene(SCENE, "scene.yaml")


def teach(teacher, text, scene, robot="panda", grasp_type="power_sphere", **kwargs):
    kwargs.setdefault("physics", False)
    return teacher.teach(None, text, robot, scene, grasp_type=grasp_type, **kwargs).record


def test_pick_and_put_on_the_plate_is_one_plan_that_sets_the_apple_on_the_plate_in_physics(teacher, scene):
    record = teach(teacher, "Pick up the apple and put it on the plate", scene, physics=True)
    assert record.feasible and [s.skill for s in record.skills] == [Skill.GRASP, Skill.PICK, Skill.PLACE, Skill.RELEASE]
    assert [(c.task, c.planned, c.destination) for c in record.clauses] == [("pick", True, None), ("place", True, "plate")]
    place = record.first(Skill.PLACE)
    np.testing.assert_allclose(place.destination_m, [0.40, -0.33, PLATE_TOP], atol=1e-6)
    assert record.clauses[1].destination_from == "scene object"
    steps = {s.skill: s for s in record.verification.physics.steps}
    assert steps[Skill.PLACE].ok and steps[Skill.PLACE].checks["destination_error_m"] < 0.02
    assert [o.name for o in record.scene_objects] == ["plate", "bowl"]
    assert not [f for f in record.flags if f.startswith(("clause", "destination"))]


def test_a_destination_the_scene_does_not_hold_is_flagged_and_goes_to_the_default_spot(teacher):
    record = teach(teacher, "Could you put the apple in the bowl?", default_scene())
    spot = default_scene().destination_or_default()
    assert record.feasible and record.first(Skill.PLACE).destination_m == pytest.approx(list(spot))
    assert record.clauses[0].destination_from == "default spot" and record.clauses[0].destination == "bowl"
    assert any(f.startswith("destination_unknown: 'bowl' is not in the scene") for f in record.flags)
    record = teach(teacher, "Bring the apple over", default_scene())
    assert any(f.startswith("destination_default: no destination named") for f in record.flags)


def test_the_bowl_of_the_scene_is_found_by_its_name_and_a_pour_goes_above_it_first(teacher, scene):
    record = teach(teacher, "Pour the apple into the bowl", scene)
    assert [s.skill for s in record.skills] == [Skill.GRASP, Skill.PICK, Skill.BRING, Skill.ROTATE, Skill.RELEASE]
    bowl_top = scene.find("bowl").top()
    assert record.first(Skill.BRING).destination_m == pytest.approx(list(bowl_top))
    rotate = record.first(Skill.ROTATE)
    assert rotate.pour and rotate.rotation_center_m[:2] == pytest.approx(list(bowl_top[:2]), abs=1e-6)


@pytest.mark.parametrize(
    "text, reason",
    [
        ("Pick up the apple and then grab the mug", "names another object (mug; the record grasps apple)"),
        ("Put the apple on the plate and pick it up", "after the object is let go"),
        ("Pick up the apple. Then frobnicate it.", "unknown verb 'frobnicate'"),
        ("Pick up the apple and frobnicate it", "not understood"),
        ("Pick up the apple and the banana", "another object (banana): a record grasps one object"),
    ],
)
def test_a_clause_that_cannot_be_part_of_the_plan_is_flagged_not_dropped(teacher, scene, text, reason):
    record = teach(teacher, text, scene)
    assert record.feasible and len(record.clauses) == 2
    first, second = record.clauses
    assert first.planned and not second.planned and reason in second.reason
    assert any(f.startswith("clause_not_planned") and reason in f for f in record.flags)


def test_a_failed_main_clause_says_why_and_partial_keeps_the_feasible_prefix(teacher, scene):
    # The cracker box slips a few centimetres in the Allegro's fingertips as it is carried, so a
    # place on the plate misses it in physics, aimed for where the grasp left it or not; a
    # plain pick holds.
    text = "Put the cracker box on the plate"
    whole = teach(teacher, text, scene, "ur5_allegro", "sphere_4_finger", physics=True)
    assert not whole.feasible and whole.skills == []
    assert not whole.clauses[0].planned and whole.clauses[0].reason.startswith("the plan failed: in physics, PLACE")
    assert "aimed again for the object" in whole.clauses[0].reason
    prefix = teach(teacher, text, scene, "ur5_allegro", "sphere_4_finger", physics=True, partial=True)
    assert prefix.feasible and [s.skill for s in prefix.skills] == [Skill.GRASP, Skill.PICK, Skill.RELEASE]
    assert not prefix.clauses[0].planned
    assert any(f.startswith("partial: only the feasible prefix was planned (0 of 1 clauses") for f in prefix.flags)


def test_scene_objects_are_checked(scene):
    assert scene.find("the plate") is None and scene.find("plate").key == "plate"
    assert scene.find("dish", "metal_bowl").name == "bowl"  # another word for it, by its catalog object
    with pytest.raises(ValidationError, match=r"objects\[0\].object': 'vase' is not in the object catalog"):
        parse_scene({"pose": [0.5, 0, 0], "objects": [{"name": "vase", "pose": [0.4, 0.2, 0]}]}, "s.yaml")
    with pytest.raises(ValidationError, match="names the table or the grasped object"):
        parse_scene({"pose": [0.5, 0, 0], "objects": [{"name": "table", "object": "plate", "pose": [0.4, 0.2, 0]}]}, "s.yaml")
    with pytest.raises(ValidationError, match=r"field 'objects\[0\].colour': is not a field here"):
        parse_scene({"pose": [0.5, 0, 0], "objects": [{"name": "plate", "pose": [0.4, 0.2, 0], "colour": 1}]}, "s.yaml")
