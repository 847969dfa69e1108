"""Executing records in MuJoCo physics: a Panda lifts, places and lets go; failures say why;
and what the planner calls feasible is collision-free when checked again from the record."""

import json
import re
from dataclasses import replace

import numpy as np
import pytest

from grasp_map.catalog import default_catalog
from grasp_map.hand_map import hand_map_for
from lfo.affordance import AffordanceDB
from lfo.skill.plan import plan_skill, refusal_kind
from lfo.skill.record import Skill, record_object, record_scene, save_record
from lfo.skill.scene import default_scene
from lfo.skill.simulate import (
    LIFT,
    MUJOCO_SOLREF,
    NOMINAL,
    SOLREF,
    SOLVER_DEFAULTS,
    STRESS,
    Motion,
    PhysicsScene,
    _execute,
    _volume,
    simulate,
    simulate_motions,
    solver_settings,
)
from lfo.skill.teach import Teacher, summary_lines
from lfo.skill.world import SkillWorld, object_primitives
from robots.model import load_robot

from conftest import run_lfo


@pytest.fixture(scope="module")
def teacher():
    return Teacher(AffordanceDB.shipped())


def test_a_panda_pick_lifts_holds_and_lets_go(teacher):
    record = teacher.teach(None, "Pick up the apple", "panda", default_scene(), grasp_type="power_sphere").record
    assert record.feasible and record.verification.physics.success and record.verification.collision_free
    robot = load_robot("panda")
    result = simulate(record, robot, hand_map_for(robot), record_object(record), record_scene(record))
    assert result.success, result.reason
    pick = next(s for s in result.steps if s.skill == "PICK")
    assert pick.checks["lifted_m"] >= LIFT and pick.checks["moved_in_hand_m"] < 0.01
    assert result.grasp_quality["contacts"] >= 2 and set(result.grasp_quality["links"]) == {
        "panda_leftfinger",
        "panda_rightfinger",
    }
    assert result.max_penetration_m < 0.005 and not result.unexpected_contacts
    # the same record gives the same execution
    again = simulate(record, robot, hand_map_for(robot), record_object(record), record_scene(record))
    assert again.to_dict() == result.to_dict()


def test_the_allegro_hand_lifts_a_pear_with_its_finger_pads_and_thumb(teacher):
    record = teacher.teach(None, "Pick up the pear", "ur5_allegro", default_scene(), grasp_type="sphere_4_finger").record
    assert record.feasible, record.rejected_candidates[0].reason
    physics = record.verification.physics
    pick = next(s for s in physics.steps if s.skill is Skill.PICK)
    assert pick.checks["lifted_m"] >= LIFT
    links = set(physics.grasp_quality.links)
    distal = [{f"link_{n}.0", f"link_{n}.0_tip"} for n in (3, 7, 11)]  # the fingers' last phalanges
    assert "link_15.0_tip" in links and sum(bool(links & d) for d in distal) >= 2
    assert physics.grasp_quality.epsilon > 0, physics.grasp_quality


def test_the_panda_holds_a_mug_by_its_rim_in_a_sphere_grasp(teacher):
    """80 mm across, the mug is wider than the jaws open; its hollow stand-in's 5 mm wall is not."""
    record = teacher.teach(None, "Pick up the mug", "panda", default_scene(), grasp_type="precision_sphere").record
    assert record.feasible, record.rejected_candidates[0].reason
    assert record.skills[0].grip.startswith("rim") and record.skills[0].span_m == pytest.approx(0.005, abs=1e-6)
    pick = next(s for s in record.verification.physics.steps if s.skill is Skill.PICK)
    assert pick.checks["lifted_m"] >= LIFT and pick.checks["moved_in_hand_m"] < 0.01


@pytest.mark.parametrize(
    "what, grasp, thickness",
    [("metal bowl", "extension_type", 0.004), ("wine glass", "precision_sphere", 0.003)],
)
def test_the_panda_lifts_a_bowl_and_a_wine_glass_by_the_rim_jaws_square_to_the_leaning_wall(teacher, what, grasp, thickness):
    """Level jaws on the bowl's wall (flaring 36 degrees) let it turn out of the grip as it
    rises; pads laid on it hold it. The wine glass's 89 mm bowl is wider than the jaws open."""
    record = teacher.teach(None, f"Pick up the {what}", "panda", default_scene(), grasp_type=grasp).record
    assert record.feasible, record.rejected_candidates[0].reason
    grasp_step = record.skills[0]
    assert grasp_step.grip.startswith("rim") and grasp_step.span_m == pytest.approx(thickness, abs=5e-4)
    pick = next(s for s in record.verification.physics.steps if s.skill is Skill.PICK)
    assert pick.checks["lifted_m"] >= LIFT and pick.checks["turned_in_hand_rad"] < 0.2  # the bowl settles 8 deg
    assert -0.99 < grasp_step.approach_direction[2] < -0.5  # down along the wall, not straight down


def test_a_heavy_pan_turning_out_of_the_jaws_is_refused_saying_so(teacher):
    """0.95 kg hanging 0.25 m from a round handle the jaws close across: the weight turns it.
    At the pads' contacts, as point contacts, holding its weight's 2.3 N m about the handle takes
    over 200 N of grip where the jaws give 40: the refusal says so, whatever the dynamics."""
    record = teacher.teach(None, "Pick up the skillet", "panda", default_scene(), grasp_type="small_diameter").record
    assert not record.feasible
    reason = record.rejected_candidates[0].reason
    assert reason.startswith("in physics, PICK: the object rose") and "deg in the hand" in reason
    needed, grip = map(float, re.search(r"its weight needs a grip of at least (\d+) N, the hand pressed with (\d+) N", reason).groups())
    assert needed > 200 and 36 <= grip <= 44, reason
    assert refusal_kind(reason) == "cannot hold its weight"


def test_the_pandas_second_finger_follows_the_first_as_its_urdf_mimic_says():
    """One motor drives both Franka fingers (the URDF's <mimic>, which MuJoCo's import makes a
    joint equality): aimed 2 cm apart, the jaws still move as one, so two jaws pressing at their
    effort limit cannot drift sideways together."""
    robot = load_robot("panda")
    physics = PhysicsScene(robot, hand_map_for(robot), default_catalog()["apple"], default_scene(), {})
    assert physics.model.neq == 1 and tuple(physics.model.eq_solref[0]) == (0.004, 1.0)
    q = robot.home.copy()
    physics.set_q(q)
    first, second = robot.hand_q
    q[first], q[second] = 0.01, 0.03
    physics.aim(q)
    physics.step(1.0)
    now = np.zeros_like(q)
    now[physics.q_of] = physics.data.qpos[physics.qpos_of]
    # 12 mm apart at MuJoCo's default equality softness (solref 0.02 s) against the two 20 N servos
    assert abs(now[first] - now[second]) < 0.002 and 0.012 < now[first] < 0.028, now[robot.hand_q]


def test_a_level_pinch_needs_a_grip_of_its_weight_and_the_jaws_press_with_their_effort():
    """Two jaws across the chip can's body: level contact normals and friction 1, so the least
    grip that holds it is its weight (0.205 kg: 2.01 N); each jaw presses with its 20 N."""
    robot = load_robot("panda")
    plan = plan_skill(robot, hand_map_for(robot), default_catalog()["chip_can"], default_scene(), "large_diameter", "pick")
    assert plan.feasible, plan.rejected
    quality = plan.simulation.grasp_quality
    assert quality["weight_grip_n"] == pytest.approx(0.205 * 9.81, rel=0.03) and quality["grip_n"] == pytest.approx(40.0, rel=0.05)


def test_fingertips_pressing_on_a_thin_handle_are_refused_saying_so(teacher):
    """The fork's handle is 6.5 mm high; the Allegro's 12 mm fingertip spheres reach its top,
    not its sides: they push it down and across, never up."""
    record = teacher.teach(None, "Pick up the fork", "ur5_allegro", default_scene(), grasp_type="prismatic_2_finger").record
    assert not record.feasible
    reason = record.rejected_candidates[0].reason
    assert reason.startswith("in physics, PICK: the object rose") and "press on it from above" in reason, reason


def test_contacts_push_up_only_from_below_or_the_sides():
    """:func:`can_push_up` on contacts set by hand: a pinch across an object (normals level)
    can lift it with friction 1; fingertips pressing down 50 deg from level cannot."""
    import lfo.skill.simulate as simulate_module

    def contacts(normals):
        out = []
        for n in map(np.asarray, normals):
            n = n / np.linalg.norm(n)
            t1, t2 = np.linalg.svd(np.atleast_2d(n))[2][1:]  # two unit vectors across the normal
            out.append(("tip", np.zeros(3), n, simulate_module._cone_edges(n, t1, t2, 8), 1.0))
        return out

    assert simulate_module.can_push_up(contacts([[0.0, 1.0, 0.0], [0.0, -1.0, 0.0]]))
    down = [[0.0, 0.64, -0.77], [0.0, -0.34, -0.94]]  # the fork's two fingertips, measured
    assert not simulate_module.can_push_up(contacts(down))
    assert not simulate_module.can_push_up(contacts([]))


@pytest.mark.parametrize(
    "what, grasp, squeeze",
    [("hammer", "small_diameter", 70.0), ("fork", "tripod", 2.0), ("spoon", "tripod", 5.0)],
)
def test_a_firmer_or_a_gentler_squeeze_is_kept_where_the_grasps_own_does_not_hold(what, grasp, squeeze):
    """At 20 N a jaw the hammer swings out of the jaws that hold its handle, under its head's
    weight, and the light handles of the fork and the spoon are pushed down (with soft
    contacts): the planner keeps the first of the map's effort scales that holds, 70, 2 and 5 N,
    records it, and the record executes as planned. The jaws press with their effort, however
    thin the handle (not with the servo's overshoot)."""
    teacher = Teacher(AffordanceDB.everyday())  # the hammer is an everyday object, not the paper's
    record = teacher.teach(None, f"Pick up the {what}", "panda", default_scene(), grasp_type=grasp).record
    assert record.feasible, [c.reason for c in record.rejected_candidates]
    grasp_step = record.skills[0]
    assert grasp_step.grasp_hand.efforts == [squeeze, squeeze] and grasp_step.max_contact_force_n == squeeze
    robot = load_robot("panda")
    assert simulate(record, robot, hand_map_for(robot), record_object(record), record_scene(record)).success
    hand_map = hand_map_for(robot).model_copy(update={"effort_scales": [1.0]})
    plan = plan_skill(robot, hand_map, default_catalog()[record.object.key], default_scene(), grasp, "pick")
    assert not plan.feasible and plan.hand_efforts == {"panda_finger_joint1": 20.0, "panda_finger_joint2": 20.0}
    assert plan.simulation.grasp_quality["grip_n"] == pytest.approx(2 * 20.0, rel=0.1)


def test_flat_things_on_the_table_a_sponge_lifted_across_its_width_a_spatula_refused_by_its_handle(teacher):
    """The jaws on the spatula's round handle, 45 mm from its centre of mass, cannot carry it up:
    with point contacts it pivots about the line between the pads and slides 13 mm down them."""
    spatula = teacher.teach(None, "Pick up the spatula", "panda", default_scene(), grasp_type="prismatic_4_finger").record
    assert not spatula.feasible
    reasons = [c.reason for c in spatula.rejected_candidates]
    lift_failed = r"in physics, (with [^:]+: )?PICK: the object (rose -?\d+ mm, not 80|(slipped \d+ mm|swung \d+ deg) in the hand|fell out of the hand)"
    assert reasons and all(re.match(lift_failed, r) for r in reasons), reasons
    assert any("slipped" in r or "swung" in r for r in reasons), reasons
    sponge = teacher.teach(None, "Pick up the sponge", "panda", default_scene(), grasp_type="prismatic_4_finger").record
    # the catalog's edge grip is 14 mm thick but the jaws close along the 114 mm sponge: turned, 72 mm
    assert sponge.feasible and sponge.skills[0].grip.startswith("edge across 72 mm"), sponge.skills[0].grip


def test_the_allegro_hand_wraps_a_can_across_its_finger_bases_thumb_opposed_to_three_fingers(teacher):
    record = teacher.teach(None, "Pick up the chip can", "ur5_allegro", default_scene(), grasp_type="large_diameter").record
    assert record.feasible, [c.reason for c in record.rejected_candidates]
    physics = record.verification.physics
    pick = next(s for s in physics.steps if s.skill is Skill.PICK)
    assert pick.checks["lifted_m"] >= LIFT and pick.checks["moved_in_hand_m"] < 0.01
    links = set(physics.grasp_quality.links)
    fingers = [{f"link_{n}.0", f"link_{n + 1}.0", f"link_{n + 2}.0", f"link_{n + 2}.0_tip"} for n in (1, 5, 9)]
    assert links & {"link_14.0", "link_15.0", "link_15.0_tip"} and all(links & f for f in fingers), links
    assert physics.grasp_quality.epsilon > 0


def test_the_allegro_hand_pinches_a_banana_off_the_table_fingertips_opposed_to_the_thumb(teacher):
    """Palm down, index and middle straight out of the palm, the thumb reaching to their height:
    the 12 mm fingertip spheres are the hand's lowest points and close across the banana."""
    record = teacher.teach(None, "Pick up the banana", "ur5_allegro", default_scene(), grasp_type="tripod").record
    assert record.feasible, record.rejected_candidates[0].reason
    physics = record.verification.physics
    assert {"link_15.0_tip", "link_3.0_tip"} <= set(physics.grasp_quality.links) and physics.grasp_quality.epsilon > 0
    pick = next(s for s in physics.steps if s.skill is Skill.PICK)
    assert pick.checks["lifted_m"] >= LIFT
    required = [(v.name, v.success) for v in physics.variants if v.required]
    assert required == [(v.name, True) for v in STRESS]


def test_a_feasible_plan_says_whether_it_also_holds_with_mujocos_defaults_without_requiring_it(teacher):
    """After the required variants the execution runs once more, through the lift, with MuJoCo's
    defaults throughout (pyramidal friction cones at impratio 1, soft point contacts, the stand-in
    at 500 kg/m^3). The Panda's jaws on the chip can's top lift it 8 cm there too. The Allegro's
    pinch of the banana stays on the table, its friction creeping. Both plans are feasible."""
    can = teacher.teach(None, "Pick up the chip can", "panda", default_scene(), grasp_type="sphere_4_finger")
    banana = teacher.teach(None, "Pick up the banana", "ur5_allegro", default_scene(), grasp_type="tripod")
    for taught, holds in ((can, True), (banana, False)):
        record = taught.record
        assert record.feasible
        said = "also held with" if holds else "not held with"
        assert any(f"{said} {SOLVER_DEFAULTS.name} (not required)" in line for line in summary_lines(taught))
        last = record.verification.physics.variants[-1]
        assert (last.name, last.required, last.success) == (SOLVER_DEFAULTS.name, False, holds), last
        assert (last.lifted_m >= LIFT) == holds, last.lifted_m
        assert [v.name for v in record.verification.physics.variants[:-1]] == [v.name for v in STRESS]


def test_a_grasp_that_holds_only_in_the_nominal_physics_is_refused_naming_the_variant(teacher):
    """The Allegro's fingertips meet the knife's 12 mm handle at its top edges: the 31 g knife
    is lifted between stiff soft-finger contacts, but point contacts let it turn or slip, and
    with soft ones the stand-in (12 g at 500 kg/m^3) stays."""
    record = teacher.teach(None, "Pick up the knife", "ur5_allegro", default_scene(), grasp_type="tripod").record
    assert not record.feasible
    reasons = {c.reason for c in record.rejected_candidates if c.reason.startswith("in physics")}
    named = [f"in physics, with {variant.name}: PICK: the object " for variant in STRESS]
    assert reasons and all(r.startswith(tuple(named)) for r in reasons), reasons
    assert any(r.startswith(named[1]) for r in reasons), reasons


def test_the_stress_variants_change_the_contacts_and_the_mass_as_they_say():
    robot = load_robot("panda")
    obj = default_catalog()["knife"]
    volume = sum(_volume(p) for p in object_primitives(obj))
    assert volume * 500.0 == pytest.approx(0.0118, abs=1e-4)  # against the knife's 31 g
    for variant in (NOMINAL, *STRESS):
        model = PhysicsScene(robot, hand_map_for(robot), obj, default_scene(), {}, variant).model
        geoms = [g for g in range(model.ngeom) if model.geom_bodyid[g] == model.body("object").id]
        assert {int(model.geom_condim[g]) for g in geoms} == {4 if variant.torsional_friction else 3}
        solref = MUJOCO_SOLREF if variant.soft_contacts else SOLREF
        assert all(np.allclose(model.geom_solref[g], solref) for g in geoms), variant.name
        mass = obj.mass_kg if variant.density is None else variant.density * volume
        assert model.body("object").mass[0] == pytest.approx(mass, rel=1e-9), variant.name
    assert [v.soft_contacts for v in STRESS] == [False, True] and STRESS[1].through_lift


def test_the_solver_settings_are_the_models_and_the_record_keeps_them(teacher):
    """What a record says it was checked with is what the compiled model runs; a variant may
    set MuJoCo's default friction (pyramidal cones, impratio 1) and leave the robot to gravity."""
    import mujoco

    robot, obj = load_robot("panda"), default_catalog()["apple"]
    nominal = PhysicsScene(robot, hand_map_for(robot), obj, default_scene(), {}).model
    settings = solver_settings()
    assert nominal.opt.timestep == settings["timestep_s"] and nominal.opt.impratio == settings["impratio"] == 10.0
    assert nominal.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC and settings["cone"] == "elliptic"
    assert nominal.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    robot_bodies = [b for b in range(1, nominal.nbody) if b != nominal.body("object").id]
    assert all(nominal.body_gravcomp[b] == 1.0 for b in robot_bodies) and nominal.body_gravcomp[nominal.body("object").id] == 0.0
    defaults = replace(NOMINAL, name="defaults", cone="pyramidal", impratio=1.0, robot_gravity_compensated=False)
    model = PhysicsScene(robot, hand_map_for(robot), obj, default_scene(), {}, defaults).model
    assert model.opt.cone == mujoco.mjtCone.mjCONE_PYRAMIDAL and model.opt.impratio == 1.0
    assert not model.body_gravcomp.any()
    record = teacher.teach(None, "Pick up the apple", "panda", default_scene(), grasp_type="power_sphere").record
    assert record.verification.physics.solver.model_dump() == {
        **settings,
        "friction": tuple(settings["friction"]),
        "object_solref": tuple(settings["object_solref"]),
        "object_solimp": tuple(settings["object_solimp"]),
        "mimic_solref": tuple(settings["mimic_solref"]),
    }
    assert settings["prismatic_fingers_press_with_effort"] and settings["mimic_solref"] == [0.004, 1.0]
    assert nominal.neq == 1 and nominal.eq_type[0] == mujoco.mjtEq.mjEQ_JOINT


def test_a_variant_resumed_before_the_first_touch_runs_as_one_from_home():
    """The variants start from the nominal run's state 0.3 s before the hand first touches the
    object (until then only the robot moves, and the variants change the object alone)."""
    robot = load_robot("panda")
    hand_map, apple = hand_map_for(robot), default_catalog()["apple"]
    plan = plan_skill(robot, hand_map, apple, default_scene(), "power_sphere", "pick", physics=False)
    motions = [Motion(s.skill, s.times, np.asarray(s.path)) for s in plan.steps]
    args = (robot, hand_map, apple, default_scene(), motions, plan.hand_closed, plan.hand_efforts)
    nominal, resume = _execute(*args, NOMINAL, None)
    assert nominal.success and resume is not None and resume.step == 0 and resume.time > 1.0  # the approach is skipped
    for variant in STRESS:
        whole, resumed = simulate_motions(*args, variant=variant), _execute(*args, variant, None, resume)[0]
        assert resumed.success == whole.success and [s.skill for s in resumed.steps] == [s.skill for s in whole.steps]
        lifts = [next(s.checks["lifted_m"] for s in r.steps if s.skill == "PICK") for r in (whole, resumed)]
        assert lifts[0] == pytest.approx(lifts[1], abs=0.002), variant.name


def test_a_place_ends_at_the_destination(teacher):
    record = teacher.teach(None, "Put the apple on the plate", "panda", default_scene(), grasp_type="power_sphere").record
    assert record.feasible, record.rejected_candidates[0].reason
    place = next(s for s in record.verification.physics.steps if s.skill is Skill.PLACE)
    assert place.ok and place.checks["destination_error_m"] <= 0.02


def test_a_carry_is_aimed_for_where_the_grasp_pushed_the_object(teacher, monkeypatch):
    """The apple ends the Allegro's lift a few centimetres from where the plan put it in the hand
    (moved as the fingers close and it settles between them): planned as if it stayed put, the
    place misses; planned again from where the physics left it in the hand, it lands there,
    the record flags what it relies on, and the record executes."""
    import lfo.skill.plan as plan

    instruction, scene = "Put the apple on the plate", default_scene()
    result = teacher.teach(None, instruction, "ur5_allegro", scene, grasp_type="power_sphere")
    record = result.record
    assert record.feasible, record.rejected_candidates[0].reason
    aimed = [f for f in record.flags if f.startswith("carry aimed for the object")]
    moved = int(re.search(r"object (\d+) mm from where it stood", aimed[0]).group(1))
    assert 10 <= moved <= 60
    place = next(s for s in record.verification.physics.steps if s.skill is Skill.PLACE)
    assert place.checks["destination_error_m"] <= 0.02
    robot = load_robot("ur5_allegro")
    again = simulate(record, robot, hand_map_for(robot), record_object(record), record_scene(record))
    assert again.success, again.reason
    monkeypatch.setattr(plan, "_pushed_in_hand", lambda *args: None)  # planned as if the object stood still
    unaimed = teacher.teach(None, instruction, "ur5_allegro", scene, grasp_type="power_sphere").record
    assert not unaimed.feasible
    assert any(re.search(r"PLACE: the object ended \d+ mm from the destination$", c.reason) for c in unaimed.rejected_candidates)


def test_an_object_that_leaves_the_hand_is_said_to_have_fallen_out_not_slipped(teacher):
    """The Panda's jaws tip the peach to pour it into the bowl and it drops out of them: the
    reason says it fell out of the hand, not that it slipped metres in it."""
    from lfo.skill.scene import parse_scene

    scene = parse_scene({"pose": [0.5, 0.05, 0.0], "objects": [{"name": "bowl", "object": "metal_bowl", "pose": [0.35, 0.25, 0.0]}]}, "s")
    record = teacher.teach(None, "Pour the peach into the bowl", "panda", scene, grasp_type="power_sphere").record
    assert not record.feasible
    reasons = [c.reason for c in record.rejected_candidates if c.reason.startswith("in physics")]
    assert "in physics, ROTATE: the object fell out of the hand" in reasons, reasons
    assert not any("slipped" in r and re.search(r"slipped \d{4,} mm", r) for r in reasons), reasons


def test_a_grasp_that_does_not_hold_is_refused_with_the_physics_reason(teacher):
    """The Allegro's power sphere around the peach: its motions are clear and its fingers close
    onto the peach where it stands, but closing they shove it out of the hand: only physics
    sees it."""
    record = teacher.teach(None, "Pick up the peach", "ur5_allegro", default_scene(), grasp_type="power_sphere").record
    assert not record.feasible
    physics = [c.reason for c in record.rejected_candidates if c.reason.startswith("in physics")]
    assert physics and physics[0] == "in physics, GRASP: the hand closed without touching the object"
    kinematic = teacher.teach(
        None, "Pick up the peach", "ur5_allegro", default_scene(), grasp_type="power_sphere", physics=False
    ).record
    assert kinematic.feasible and kinematic.verification.physics is None


def test_fingers_that_close_short_of_the_object_are_refused_before_physics(teacher):
    """The Allegro's extension grasp of the plate's rim: the motions are clear, but its fingers,
    closed to the map's command, stay centimetres from the 24 mm plate lying on the table: said
    by the kinematic check, not left to the physics."""
    for physics in (True, False):
        record = teacher.teach(
            None, "Pick up the plate", "ur5_allegro", default_scene(), grasp_type="extension_type", physics=physics
        ).record
        assert not record.feasible
        missed = [c for c in record.rejected_candidates if "its fingers close without reaching the object" in c.reason]
        assert missed and not any(c.reason.startswith("in physics") for c in record.rejected_candidates)
        nearest = float(re.search(r"the nearest ([\d.]+) mm from it", missed[0].reason).group(1))
        assert nearest > 5.0 and missed[0].q is not None


def test_feasible_plans_are_collision_free_sample_by_sample_when_checked_again(teacher):
    """The record's own trajectories, checked with a fresh collision world as an outside tool would:
    no penetration of the table or of the robot itself, nothing but the contact links on the object."""
    robot = load_robot("panda")
    hand_map = hand_map_for(robot)
    for key, grasp in [("apple", "power_sphere"), ("banana", "medium_wrap"), ("potted_meat_can", "sphere_4_finger")]:
        name = key.replace("_", " ")
        record = teacher.teach(None, f"Pick up the {name}", "panda", default_scene(), grasp_type=grasp).record
        assert record.feasible, (key, record.rejected_candidates[0].reason)
        world = SkillWorld(robot, hand_map, record_object(record), record_scene(record))
        approach = record.grasp.trajectory.positions
        for q in approach[:-2]:  # the open hand on its way: nothing may touch anything
            clearance = world.free(np.asarray(q))
            assert clearance.distance >= 0, (key, clearance.describe())
        at_grasp = world.touching(np.asarray(approach[-2]))  # the open hand arrived: its contact links may touch
        assert at_grasp.distance >= 0, (key, at_grasp.describe())


def test_cli_simulate_reports_exits_and_writes_frames_or_a_video(teacher, tmp_path):
    record = teacher.teach(None, "Pick up the apple", "panda", default_scene(), grasp_type="power_sphere").record
    path = save_record(record, tmp_path / "apple.yaml")
    r = run_lfo("simulate", str(path), "--json", "-o", str(tmp_path / "result.json"), "--frames", str(tmp_path / "f"))
    assert r.returncode == 0, r.stderr
    result = json.loads(r.stdout)
    assert result["success"] and json.loads((tmp_path / "result.json").read_text()) == result
    assert len(list((tmp_path / "f").glob("frame_*.png"))) >= 50
    # the same trajectories against another scene: where the apple was recorded they hold it, 12 cm aside they miss it
    same, moved = tmp_path / "same.yaml", tmp_path / "moved.yaml"
    (x, y, z), turn = record.object.pose.position, list(record.object.pose.quaternion_wxyz)
    same.write_text(f"pose: {[x, y, z, *turn]}\ntable_height: {record.object.table_height_m}\n")
    moved.write_text(f"pose: {[x, y + 0.12, z, *turn]}\ntable_height: {record.object.table_height_m}\n")
    r = run_lfo("simulate", str(path), "--scene", str(same), "--video", str(tmp_path / "apple.mp4"))
    assert r.returncode == 0 and "under point contacts: ok" in r.stdout, r.stdout + r.stderr
    assert "implicitfast, 2 ms steps, elliptic friction cones, impratio 10" in r.stdout, r.stdout
    import av

    with av.open(str(tmp_path / "apple.mp4")) as video:
        stream = video.streams.video[0]
        pictures = [f.to_ndarray(format="rgb24") for f in video.decode(stream)]
    assert stream.codec_context.name == "h264" and len(pictures) == len(list((tmp_path / "f").glob("frame_*.png")))
    assert pictures[0].shape == (320, 320, 3) and pictures[0].std() > 10  # a picture, not a blank
    r = run_lfo("simulate", str(path), "--video", str(tmp_path / "apple.avi"))
    assert r.returncode == 2 and "expected a file name ending in .mp4" in r.stderr and not (tmp_path / "apple.avi").exists()
    r = run_lfo("simulate", str(path), "--scene", str(moved))
    assert r.returncode == 6 and "FAILED: GRASP: the hand closed without touching the object" in r.stdout, r.stdout
    failed = teacher.teach(None, "Pick up the plate", "ur5_allegro", default_scene(), grasp_type="extension_type").record
    path = save_record(failed, tmp_path / "failed.yaml")
    r = run_lfo("simulate", str(path))
    assert r.returncode == 6 and "FAILED: the record has no trajectory to execute" in r.stdout
    r = run_lfo("simulate", str(tmp_path / "missing.yaml"))
    assert r.returncode == 3 and "file does not exist" in r.stderr
