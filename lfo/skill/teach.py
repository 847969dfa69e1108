"""Teaching: one demonstration (image + instruction) to a skill record on a robot."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from grasp_map.catalog import ObjectSpec

GENERIC_SIZE = 0.06  # m, the box that stands in for an object the catalog does not know


def generic_object(key: str, scale=(1.0, 1.0, 1.0)) -> ObjectSpec:
    """A 6 cm box with every grip kind, for objects the catalog does not know."""
    h = GENERIC_SIZE / 2
    side = {"center": (0.0, 0.0, h), "axis": (0.0, 0.0, 1.0), "approach": (1.0, 0.0, 0.0), "span": GENERIC_SIZE}
    top = {"center": (0.0, 0.0, 2 * h - 0.01), "axis": (0.0, 1.0, 0.0), "approach": (0.0, 0.0, -1.0)}
    grips = {kind: side for kind in ("body", "handle", "neck", "stem")}
    grips.update({kind: {**top, "span": GENERIC_SIZE, "depth": 0.02} for kind in ("top", "edge", "rim")})
    spec = ObjectSpec.model_validate(
        {"shape": "box", "size": [GENERIC_SIZE] * 3, "parts": [{"role": "body", "box": [h, h, h], "pos": [0, 0, h]}], "grips": grips}
    )
    return spec.model_copy(update={"key": key}).scaled(scale)


@dataclass
class Timings:
    parse: float = 0.0
    cnn: float = 0.0
    fusion: float = 0.0
    planning: float = 0.0
    writing: float = 0.0

    def as_dict(self) -> dict:
        return {k: round(v, 6) for k, v in self.__dict__.items()}


@dataclass
class Teaching:
    record: dict
    grasp_type: str
    probability: float
    feasible: bool
    approach: list[float] | None
    flags: list[str]
    timings: Timings = field(default_factory=Timings)


class Teacher:
    """Holds what a batch of demonstrations shares: the database, the model, the robots."""

    def __init__(self, db, model_path: str | None = None, backend: str = "pinocchio"):
        from lfo.recognition.recognizer import Recognizer

        self.db = db
        self.recognizer = Recognizer.load(model_path)
        self.backend = backend

    def teach(
        self,
        image: str,
        instruction: str,
        robot_name: str,
        scene,
        *,
        kind: str = "varied",
        grasp_type: str | None = None,
    ) -> Teaching:
        """Parse, recognise (unless ``grasp_type`` is given), plan and build the record."""
        from grasp_map.catalog import default_catalog
        from grasp_map.hand_map import hand_map_for
        from lfo.parsing import parse_instruction
        from lfo.recognition.images import load_image
        from lfo.recognition.recognize import fuse_one
        from lfo.skill.plan import plan_skill
        from lfo.skill.record import build_record
        from robots.model import load_robot

        timings = Timings()
        t = time.perf_counter()
        parsed = parse_instruction(instruction, self.db)
        timings.parse = time.perf_counter() - t
        object_name = scene.object or parsed.object
        flags = []
        t = time.perf_counter()
        if image is not None:
            p_model = self.recognizer.probabilities(load_image(image, self.recognizer.input_size))[0]
        else:
            p_model = np.full(len(self.recognizer.classes), 1.0 / len(self.recognizer.classes))
            flags.append("no image: p(g|i) uniform")
        timings.cnn = time.perf_counter() - t
        t = time.perf_counter()
        result = fuse_one(self.recognizer, p_model, self.db, object_name, kind, str(image))
        timings.fusion = time.perf_counter() - t
        recognition = result.to_dict()
        recognition.pop("image")
        recognition.pop("object")
        chosen = result.grasp_type
        if grasp_type is not None:
            chosen = self.db.taxonomy.resolve(grasp_type)
            recognition["method"] = "given"
            flags.append(f"grasp type given on the command line: {chosen}")
        recognition["grasp_type"] = chosen
        catalog = default_catalog()
        key = result.match.key if result.match is not None and result.match.found else None
        if key is not None and key in catalog:
            obj = catalog[key].scaled(scene.size_scale)
        else:
            label = key or (object_name or "object").strip().replace(" ", "_") or "object"
            obj = generic_object(label, scene.size_scale)
            what = f"object {object_name!r} is not in the object catalog" if object_name else "no object was named"
            flags.append(f"{what}: planned on a {GENERIC_SIZE * 100:.0f} cm box stand-in")
        if parsed.laterality == "left":
            flags.append("the instruction asks for the left hand; the sample robots have one (right) hand")
        robot = load_robot(robot_name)
        hand_map = hand_map_for(robot)
        t = time.perf_counter()
        plan = plan_skill(robot, hand_map, obj, scene, chosen, parsed.task, backend=self.backend)
        timings.planning = time.perf_counter() - t
        plan.flags = flags + plan.flags
        record = build_record(
            instruction=instruction,
            parse=parsed.to_dict(),
            image=image,
            pose_source=scene.source,
            recognition=recognition,
            robot=robot,
            plan=plan,
            obj=obj,
            scene=scene,
            taxonomy=self.db.taxonomy,
        )
        return Teaching(
            record,
            chosen,
            float(result.posterior[chosen]),
            plan.feasible,
            plan.candidate.approach.tolist() if plan.candidate is not None else None,
            record["flags"],
            timings,
        )


def summary_lines(t: Teaching) -> list[str]:
    rec = t.record
    grasp = next((s for s in rec["skills"] if s["skill"] == "GRASP"), None)
    lines = [
        f"instruction: {rec['demonstration']['instruction']!r} -> task {rec['demonstration']['parse']['task']}, "
        f"object {rec['object']['key']}",
        f"grasp type: {t.grasp_type} (p = {t.probability:.2f}; {rec['recognition']['method']})",
    ]
    top = sorted(rec["recognition"]["posterior"].items(), key=lambda kv: -kv[1])[:3]
    lines.append("  top: " + ", ".join(f"{g} {p:.2f}" for g, p in top))
    if grasp is not None:
        lines.append(
            f"robot {rec['robot']['name']}: feasible; grip {grasp['grip']}, approach "
            f"{[round(v, 2) for v in grasp['approach_direction']]}, standoff {grasp['standoff_m']} m; "
            f"skills {' -> '.join(s['skill'] for s in rec['skills'])}"
        )
    else:
        reasons = rec.get("rejected_candidates", [])
        lines.append(
            f"robot {rec['robot']['name']}: NOT feasible"
            + (f" (last reason: {reasons[-1]['reason']})" if reasons else "")
        )
    for flag in rec["flags"]:
        lines.append(f"  flag: {flag}")
    return lines
