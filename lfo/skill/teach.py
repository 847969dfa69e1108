"""Teaching: one demonstration (image + instruction) to a skill record on a robot."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from grasp_map.catalog import GENERIC_SIZE, ObjectSpec, generic_object
from lfo.skill.record import (
    GraspSkill,
    HandPosture,
    IKRecord,
    PoseRecord,
    Skill,
    SkillRecord,
    WaypointRecord,
    sha256_of,
)
from lfo_base.errors import LfoError

if TYPE_CHECKING:
    from lfo.recognition.recognizer import ImageCheck


@dataclass
class Timings:
    """Seconds spent in each stage of one demonstration."""

    parse: float = 0.0
    cnn: float = 0.0
    fusion: float = 0.0
    planning: float = 0.0

    def as_dict(self) -> dict[str, float]:
        return {k: round(v, 6) for k, v in self.__dict__.items()}


@dataclass(frozen=True)
class Seen:
    """What a demonstration's image shows: calibrated p(g|i) (one per class), the hand (see
    :func:`lfo.recognition.recognize.assess_hands`; None without a laterality head), its
    reliability check (None: a model without a calibration), and the seconds the CNN took for it."""

    p: np.ndarray
    hand: dict | None
    check: ImageCheck | None
    seconds: float


@dataclass
class Teaching:
    record: SkillRecord
    grasp_type: str
    probability: float
    timings: Timings = field(default_factory=Timings)

    @property
    def feasible(self) -> bool:
        return self.record.feasible


class Teacher:
    """Holds what a batch of demonstrations shares: the database, the model, the robots."""

    def __init__(self, db, model_path: str | None = None, backend: str = "pinocchio"):
        from lfo.recognition.recognizer import Recognizer

        self.db = db
        self.recognizer = Recognizer.load(model_path)
        self.backend = backend

    def see(self, images: list[str], hand_box=None) -> list[Seen | LfoError]:
        """The evidence of many demonstration images in one forward pass (one more for left
        hands): per image its :class:`Seen`, or the one-line error loading it raised (a bad
        file fails alone). Each gets an equal share of the CNN's seconds."""
        from lfo.recognition.images import load_image
        from lfo.recognition.recognize import assess_hands

        start = time.perf_counter()
        out: list = [None] * len(images)
        loaded = []
        for i, image in enumerate(images):
            try:
                loaded.append((i, load_image(image, self.recognizer.input_size, hand_box)))
            except LfoError as err:
                out[i] = err
        if loaded:
            evidence, hands = assess_hands(self.recognizer, np.stack([im for _, im in loaded]))
            share = (time.perf_counter() - start) / len(loaded)
            for k, ((i, _), check) in enumerate(zip(loaded, evidence.checks(), strict=True)):
                out[i] = Seen(evidence.p[k], hands[k], check, share)
        return out

    def teach(
        self,
        image: str | None,
        instruction: str,
        robot_name: str,
        scene,
        *,
        kind: str = "varied",
        grasp_type: str | None = None,
        timings: bool = False,
        physics: bool = True,
        partial: bool = False,
        hand_box=None,
        seen: Seen | None = None,
    ) -> Teaching:
        """Parse, recognise (unless ``grasp_type`` is given), plan every clause and build the record.

        ``robot_name`` is a shipped robot's name or a robot file. With ``timings`` the record
        keeps the seconds of each stage and of every IK solve (they differ from run to run).
        Without ``physics`` a plan is feasible when it is reached and collision-free, without
        its execution in MuJoCo physics. With ``partial``, an instruction whose clauses cannot
        all be planned gets the longest feasible prefix of them (then a lift), flagged.
        ``hand_box`` (x0, y0, x1, y1 pixels) crops the image around the hand
        (:mod:`lfo.recognition.images`). ``seen``, where given, is the image's evidence
        already computed by :meth:`see` (a batch's images in one forward pass).
        """
        from grasp_map.hand_map import hand_map_for
        from lfo.parsing import parse_instruction
        from lfo.recognition.recognize import fuse_one, with_hand
        from lfo.skill.clauses import clause_goals
        from robots.model import load_robot

        clock = Timings()
        t = time.perf_counter()
        parsed = parse_instruction(instruction, self.db)
        clock.parse = time.perf_counter() - t
        object_name = scene.object or parsed.object
        flags = []
        check, hand = None, None  # the image's reliability check; the hand it shows
        if image is not None:
            if seen is None:
                seen = self.see([image], hand_box)[0]
                if not isinstance(seen, Seen):
                    raise seen
            p_model, hand, check, clock.cnn = seen.p, seen.hand, seen.check, seen.seconds
        else:
            p_model = np.full(len(self.recognizer.classes), 1.0 / len(self.recognizer.classes))
            flags.append("no image: p(g|i) uniform")
        t = time.perf_counter()
        result = with_hand(fuse_one(self.recognizer, p_model, self.db, object_name, kind, str(image), check), hand)
        clock.fusion = time.perf_counter() - t
        flags += _laterality_flags(hand, parsed.laterality)
        recognition = result.to_dict()
        recognition.pop("image")
        recognition.pop("object")
        chosen = result.grasp_type
        if grasp_type is not None:
            chosen = self.db.taxonomy.resolve(grasp_type)
            recognition["method"] = "given"
            flags.append(f"grasp type given on the command line: {chosen}")
        recognition["grasp_type"] = chosen
        obj = _object_for(result.match, object_name, scene, flags)
        if parsed.laterality == "left":
            flags.append("the instruction asks for the left hand; the sample robots have one (right) hand")
        goals, clauses, clause_flags = clause_goals(parsed, scene, self.db, obj.key)
        flags += clause_flags
        robot = load_robot(robot_name)
        hand_map = hand_map_for(robot)
        t = time.perf_counter()
        plan = _plan_clauses(robot, hand_map, obj, scene, chosen, goals, clauses, self.backend, physics, partial)
        clock.planning = time.perf_counter() - t
        plan.flags = flags + plan.flags
        record = build_record(
            instruction=instruction,
            parse=parsed.to_dict(),
            image=image,
            recognition=recognition,
            robot=robot,
            hand=hand_map.hand,
            plan=plan,
            obj=obj,
            scene=scene,
            taxonomy=self.db.taxonomy,
            clauses=clauses,
            hand_box=hand_box,
            timings=clock.as_dict() if timings else None,
        )
        return Teaching(record, chosen, float(result.posterior[chosen]), clock)


def _plan_clauses(robot, hand_map, obj, scene, grasp_type, goals, clauses, backend, physics, partial):
    """The plan of every goal; when it fails, the clauses say why, and with ``partial`` the longest
    prefix of the goals that plans (then a lift) is taken instead, flagged."""
    from lfo.skill.plan import Goal, furthest_reason, plan_skill

    def plan(these):
        return plan_skill(robot, hand_map, obj, scene, grasp_type, these, backend=backend, physics=physics)

    full = plan(goals)
    if full.feasible:
        return full
    why = furthest_reason(full.rejected)
    planned = [c for c in clauses if c.planned]
    notes = [c.reason for c in planned]  # an unknown verb's note, say
    for c in planned:
        c.planned, c.reason = False, f"the plan failed: {why}"
    if not partial:
        return full
    for keep in range(len(goals) - 1, -1, -1):
        prefix = plan(goals[:keep] + [Goal("pick")])
        if prefix.feasible:
            done = _clauses_in(goals[:keep], planned)
            for c, note in zip(planned[:done], notes, strict=False):
                c.planned, c.reason = True, note
            prefix.flags.append(
                f"partial: only the feasible prefix was planned ({done} of {len(planned)} clauses, then a lift); "
                f"the whole instruction failed: {why}"
            )
            return prefix
    return full


def _clauses_in(goals, planned) -> int:
    """How many of the planned clauses the goals cover (a pour into a place is two goals)."""
    count, i = 0, 0
    for clause in planned:
        need = 2 if clause.task == "pour" and clause.destination_m is not None else 1
        if i + need > len(goals):
            break
        count, i = count + 1, i + need
    return count


def _laterality_flags(hand: dict | None, asked: str | None) -> list[str]:
    """What the plan says about the demonstrating hand: a left hand (mirrored, then planned with
    the robot's hand, which performs the same grasp type) and an image at odds with the words."""
    flags = []
    seen = hand["hand"] if hand is not None else None
    if seen == "left":
        flags.append(
            f"the image shows a left hand (p {hand['p_left']:.2f}): mirrored for recognition; "
            "planned as a left-hand demonstration with the robot's hand, which performs the same grasp type"
        )
    if asked is not None and seen in ("left", "right") and seen != asked:
        flags.append(f"laterality_disagrees: the instruction says the {asked} hand, the image shows the {seen} hand")
    return flags


def _object_for(match, object_name: str | None, scene, flags: list[str]) -> ObjectSpec:
    """The catalog object the instruction names (stretched as the scene says), or a flagged stand-in."""
    from grasp_map.catalog import default_catalog

    catalog = default_catalog()
    key = match.key if match is not None and match.found else None
    if key is not None and key in catalog:
        return catalog[key].scaled(scene.size_scale)
    label = key or (object_name or "object").strip().replace(" ", "_") or "object"
    what = f"object {object_name!r} is not in the object catalog" if object_name else "no object was named"
    flags.append(f"{what}: planned on a {GENERIC_SIZE * 100:.0f} cm box stand-in")
    return generic_object(label, scene.size_scale)


def _rounded(values) -> tuple[float, ...]:
    return tuple(round(float(v), 7) for v in values)


def _waypoint(wp, timings: bool) -> WaypointRecord:
    ik = wp.ik
    return WaypointRecord(
        name=wp.name,
        pose=PoseRecord.of(wp.pose),
        hand=wp.hand,
        q=list(_rounded(wp.q)),
        ik=IKRecord(
            converged=bool(ik.converged),
            position_error_m=round(float(ik.position_error), 12),
            rotation_error_rad=round(float(ik.rotation_error), 12),
            iterations=int(ik.iterations),
            restarts=int(ik.restarts),
            backend=ik.backend,
            reason=ik.reason,
            seconds=round(float(ik.seconds), 6) if timings else None,
        ),
    )


def _trajectory(step) -> dict:
    """The step's timed path (:mod:`lfo.skill.timing`)."""
    return {
        "times": [round(float(t), 4) for t in step.times],
        "positions": [list(_rounded(q)) for q in step.path],
        "velocities": [[round(float(v), 5) for v in row] for row in step.velocities],
    }


def _contact_force(robot, efforts: dict[str, float]) -> float:
    """The largest jaw force (N) of the hand's prismatic joints; 0 for a hand of revolute joints."""
    forces = [e for joint, e in efforts.items() if robot.is_prismatic(joint)]
    return round(float(max(forces, default=0.0)), 6)


def _grasp_step(step, plan, robot, taxonomy, waypoints) -> GraspSkill:
    grasp_type, candidate = taxonomy[plan.grasp_type], plan.candidate
    hand_joints = list(robot.spec.hand_joints)
    return GraspSkill(
        skill=Skill.GRASP,
        grasp_type=grasp_type.id,
        feix=grasp_type.feix,
        coarse_class=grasp_type.lfo_class,
        grasp_class=grasp_type.grasp_class,
        approximated=plan.approximated,
        grip=candidate.label,
        span_m=round(candidate.span, 6),
        approach_direction=_rounded(candidate.approach),
        standoff_m=step.params["standoff_m"],
        pregrasp_pose=PoseRecord.of(candidate.pregrasp),
        grasp_pose=PoseRecord.of(candidate.pose),
        start_pose=PoseRecord.of(robot.fk(step.path[0])),
        max_contact_force_n=_contact_force(robot, plan.hand_efforts),
        pregrasp_hand=HandPosture(joint_names=hand_joints, positions=list(_rounded(plan.hand_open[j] for j in hand_joints))),
        grasp_hand=HandPosture(
            joint_names=hand_joints,
            positions=list(_rounded(plan.hand_closed[j] for j in hand_joints)),
            efforts=list(_rounded(plan.hand_efforts.get(j, 0.0) for j in hand_joints)),
        ),
        waypoints=waypoints,
    )


def _verification(plan) -> dict | None:
    """What the plan was checked with: collisions always, physics when it was simulated."""
    if not plan.feasible:
        return None
    clearance = None if plan.clearance is None else round(float(min(plan.clearance, 0.02)), 6)
    physics = None
    if plan.simulation is not None:
        physics = {k: v for k, v in plan.simulation.to_dict().items()}
        physics["steps"] = [
            {"skill": s.skill, "ok": s.ok, "problem": s.problem, "checks": s.checks} for s in plan.simulation.steps
        ]
    return {"collision_free": True, "clearance_m": clearance, "physics": physics}


def _rounded_probabilities(recognition: dict) -> dict:
    """The recognition with its distributions to 1e-6, so that the last bits of a CNN forward
    (which vary with the machine's threads and BLAS) do not change the record."""
    out = dict(recognition)
    for name in ("p_image", "affordance", "posterior"):
        if out.get(name) is not None:
            out[name] = {g: round(float(p), 6) for g, p in out[name].items()}
    return out


def build_record(
    *, instruction, parse, image, recognition, robot, hand, plan, obj, scene, taxonomy, clauses=(), hand_box=None, timings=None
) -> SkillRecord:
    """The typed record of one planned demonstration; ``timings`` (s per stage) only when asked for."""
    from lfo.skill.record import validate

    skills = []
    for step in plan.steps:
        waypoints = [_waypoint(wp, timings is not None) for wp in step.waypoints]
        if step.skill == Skill.GRASP:
            entry = _grasp_step(step, plan, robot, taxonomy, waypoints).model_dump()
        else:
            params = {k: (_rounded(v) if isinstance(v, list) else v) for k, v in step.params.items()}
            entry = {"skill": step.skill, **params, "waypoints": waypoints}
        skills.append({**entry, "trajectory": _trajectory(step)})
    spec = robot.spec
    data = {
        "frame": robot.base_link,
        "demonstration": {
            "instruction": instruction,
            "parse": parse,
            "image": {"path": str(image), "sha256": sha256_of(image), "hand_box": hand_box} if image else None,
            "object_pose_source": scene.source,
        },
        "recognition": _rounded_probabilities(recognition),
        "robot": {
            "name": robot.name,
            "hand": str(hand),
            "tool_frame": spec.tool_frame,
            "base_link": robot.base_link,
            "ee_parent_link": spec.ee_parent_link,
            "tool_in_ee_parent": PoseRecord.of(robot.tool_in_ee_parent),
            "joint_names": robot.joint_names,
            "laterality": parse.get("laterality") or "right",
            "file": None if spec.file is None else str(spec.file),
            "digest": robot.digest,
        },
        "object": {
            "key": obj.key,
            "shape": obj.shape,
            "size_m": _rounded(obj.size),
            "pose": PoseRecord.of(scene.pose),
            "table_height_m": float(scene.table_height),
        },
        "scene_objects": [{"name": o.name, "key": o.key, "pose": PoseRecord.of(o.pose)} for o in scene.objects],
        "clauses": [c.to_dict() for c in clauses],
        "feasible": bool(plan.feasible),
        "flags": list(plan.flags) + list(recognition.get("flags", [])),
        "rejected_candidates": plan.rejected,
        "skills": skills,
        "verification": _verification(plan),
        "timings": timings,
    }
    return validate(data, "the new skill record")


def _verified_line(verification, grasp) -> str:
    """How the feasible plan was checked, in one line: collisions, and the physics (with the
    squeeze it verified) and its variants."""
    clearance = "" if verification.clearance_m is None else f" (clearance {verification.clearance_m * 1e3:.1f} mm)"
    physics = verification.physics
    if physics is None:
        return f"checked: collision-free{clearance}; physics not simulated (--no-physics)"
    pick = next((s for s in physics.steps if s.skill is Skill.PICK), None)
    lifted = "" if pick is None or "lifted_m" not in pick.checks else f", lifted {pick.checks['lifted_m']:.3f} m"
    squeeze = ""
    if grasp.max_contact_force_n:
        squeeze = f", squeezing {grasp.max_contact_force_n:g} N a jaw"
    elif grasp.grasp_hand.efforts:
        squeeze = f", flexing at up to {max(grasp.grasp_hand.efforts):g} N m a joint"
    quality = physics.grasp_quality
    required = [v.name for v in physics.variants if v.required]
    variants = f"; held under the stress variants too ({'; '.join(required)})" if required else ""
    variants += "".join(f"; {_unrequired_words(v)}" for v in physics.variants if not v.required)
    weight = f", {quality.grip_words()}" if quality.grip_words() else ""
    return (
        f"checked: collision-free{clearance}; executed in physics{lifted}{squeeze}, {quality.contacts} contact points, "
        f"epsilon {quality.epsilon:.3f}{weight}{variants}"
    )


def _unrequired_words(variant) -> str:
    """How the grasp fared under a variant the planner does not require, for people."""
    if variant.success:
        return f"also held with {variant.name} (not required)"
    return f"not held with {variant.name} (not required): {variant.reason}"


def summary_lines(t: Teaching) -> list[str]:
    rec = t.record
    grasp = rec.grasp
    lines = [
        f"instruction: {rec.demonstration.instruction!r} -> task {rec.demonstration.parse.task}, object {rec.object.key}",
        f"grasp type: {t.grasp_type} (p = {t.probability:.2f}; {rec.recognition.method})",
    ]
    top = sorted(rec.recognition.posterior.items(), key=lambda kv: -kv[1])[:3]
    lines.append("  top: " + ", ".join(f"{g} {p:.2f}" for g, p in top))
    evidence = rec.recognition.image_evidence
    if evidence is not None and not evidence.reliable:
        from lfo.recognition.recognizer import ImageCheck

        why = ImageCheck(evidence.score, evidence.threshold, evidence.p_no_hand).why_unreliable()
        lines.append(f"  image evidence UNRELIABLE: {why}; the object's affordance alone answered")
    if grasp is not None:
        lines.append(
            f"robot {rec.robot.name}: feasible; grip {grasp.grip}, approach "
            f"{[round(v, 2) for v in grasp.approach_direction]}, standoff {grasp.standoff_m} m; "
            f"skills {' -> '.join(s.skill.value for s in rec.skills)}"
        )
        lines.append("  " + _verified_line(rec.verification, grasp))
    else:
        from lfo.skill.plan import furthest_reason

        reasons = [c.model_dump() for c in rec.rejected_candidates]
        lines.append(f"robot {rec.robot.name}: NOT feasible" + (f" ({furthest_reason(reasons)})" if reasons else ""))
    for flag in rec.flags:
        lines.append(f"  flag: {flag}")
    return lines
