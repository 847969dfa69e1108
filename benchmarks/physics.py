"""How many grasps hold: the default scene per grasp type, and random placements, on each robot.

    .venv/bin/python benchmarks/physics.py [--robots panda,ur5_allegro] [--placements 200] [--seed 0]
    .venv/bin/python benchmarks/physics.py --compare-resume [--robots ...]
    .venv/bin/python benchmarks/physics.py --solvers [--robots ...]
    .venv/bin/python benchmarks/physics.py --carries [--robots ...]

Part 1, the default scene (the object 0.5 m in front, upright), every (object, grasp type)
pair of the affordance support, planned for a pick: how many are reached and collision-free
along every path (the planner with ``physics=False``), and how many also lift in MuJoCo
physics under the nominal model and every stress variant (the planner as ``lfo check-map``
runs it), per grasp type, and how many of those also pass the check's unrequired run with
MuJoCo's defaults throughout; and how many of the kinematic planner's plans lift in the nominal
model, and also under the stress variants (point contacts; soft point contacts with the stand-in
at 500 kg/m^3).

Part 2, ``--placements`` seeded random placements: a random object of the catalog (with a
random grasp type of its support) upright on the table at x in [0.35, 0.65] m, y in
[-0.25, 0.25] m, turned uniformly about z. For each: the kinematic planner's feasible
rate, the simulated success of what it calls feasible (nominal, and with the stress variants),
and the full planner's feasible rate.

``--compare-resume`` instead runs each stress variant of every default-scene plan that lifts in
the nominal model twice, from home and resumed where the physics check resumes it (just before
the first touch), and compares the verdicts, the lifts and the seconds.

``--solvers`` instead executes every plan the planner calls feasible in the default scene
again, from home, with MuJoCo's solver set otherwise than the check sets it (its default
friction: impratio 1, pyramidal cones; the robot without gravity compensation), and counts
the executions that pass the whole check and those whose object merely ends 8 cm up (rise
after the hold, as an outside check may judge).

``--carries`` instead plans every pair that lifts in the default scene for a bring and for a
place to the scene's default spot, and counts those that succeed in physics, those of them
whose carry was aimed for where the grasp left the object in the hand, and the median miss.

Seconds per pair are medians: planning without physics, one nominal simulation, and the whole
physics check of a plan (nominal, then the stress variants when it succeeds, then the run with
MuJoCo's defaults when they do).
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections import defaultdict
from dataclasses import replace

import numpy as np


def _setup(robot_name: str):
    """(the robot, its hand map, the catalog, the shipped affordance database)."""
    from grasp_map.catalog import default_catalog
    from grasp_map.hand_map import hand_map_for
    from lfo.affordance import AffordanceDB
    from robots.model import load_robot

    robot = load_robot(robot_name)
    return robot, hand_map_for(robot), default_catalog(), AffordanceDB.shipped()


def _pairs(db, catalog) -> list[tuple[str, str]]:
    """Every (object, grasp type) of the support whose object the catalog has, in the database's order."""
    return [(key, grasp) for key in db.keys() if key in catalog for grasp in db.entries[key].support]


def _check(robot, hand_map, obj, scene, plan, seconds: dict, failed_under: dict | None = None):
    """(lifted in the nominal model, the whole check's :class:`lfo.skill.simulate.Simulation`) for
    a kinematic ``plan``; the seconds of one nominal run and of the whole check go to ``seconds``,
    the name of the stress variant it first fails under to ``failed_under`` (a count)."""
    from lfo.skill.plan import _simulate, motions
    from lfo.skill.simulate import simulate_motions

    t = time.perf_counter()
    nominal = simulate_motions(robot, hand_map, obj, scene, motions(plan.steps), plan.hand_closed, plan.hand_efforts)
    seconds["simulate"].append(time.perf_counter() - t)
    t = time.perf_counter()
    verified = _simulate(robot, hand_map, obj, scene, plan.steps, plan.hand_closed, plan.hand_efforts)
    seconds["check"].append(time.perf_counter() - t)
    required = [v for v in verified.variants if v is not verified.solver_defaults]
    if failed_under is not None and required and not required[-1]["success"]:
        failed_under[required[-1]["name"]] += 1
    return nominal.success, verified


def default_scene_table(robot_name: str) -> tuple[list, dict, list, dict]:
    from lfo.skill.plan import plan_skill
    from lfo.skill.scene import default_scene

    robot, hand_map, catalog, db = _setup(robot_name)
    per_type = defaultdict(lambda: [0, 0, 0, 0])
    seconds = {"plan": [], "simulate": [], "check": []}
    first = [0, 0]  # of the kinematic plans: lifted in the nominal model, also under the stress variants
    failed_under = defaultdict(int)  # of those lifted in the nominal model: the variant each first fails under
    for key, grasp in _pairs(db, catalog):
        t = time.perf_counter()
        kinematic = plan_skill(robot, hand_map, catalog[key], default_scene(), grasp, "pick", physics=False)
        seconds["plan"].append(time.perf_counter() - t)
        kept = None  # the successful physics check of the plan the full planner keeps
        if kinematic.feasible:
            nominal, verified = _check(robot, hand_map, catalog[key], default_scene(), kinematic, seconds, failed_under)
            first[0] += nominal
            first[1] += verified.success
            kept = verified if verified.success else None
            if kept is None:  # the full planner simulates further candidates and squeezes when the first does not hold
                full = plan_skill(robot, hand_map, catalog[key], default_scene(), grasp, "pick")
                kept = full.simulation if full.feasible else None
        counts = per_type[grasp]
        counts[0] += 1
        counts[1] += kinematic.feasible
        counts[2] += kept is not None
        counts[3] += kept is not None and (kept.solver_defaults or {}).get("success", False)
    rows = [(g, *c) for g, c in sorted(per_type.items())]
    return rows, seconds, first, dict(failed_under)


def random_placements(robot_name: str, n: int, seed: int) -> dict:
    import pinocchio as pin

    from lfo.skill.plan import plan_skill
    from lfo.skill.scene import Scene
    from lfo_base.poses import yaw

    robot, hand_map, catalog, db = _setup(robot_name)
    keys = [k for k in db.keys() if k in catalog]
    rng = np.random.default_rng(seed)
    kinematic_ok = nominal_ok = verified_ok = planner_ok = 0
    seconds = {"simulate": [], "check": []}
    failed_under = defaultdict(int)
    for _ in range(n):
        key = keys[rng.integers(len(keys))]
        grasp = db.entries[key].support[rng.integers(len(db.entries[key].support))]
        position = [rng.uniform(0.35, 0.65), rng.uniform(-0.25, 0.25), 0.0]
        scene = Scene(None, pin.SE3(yaw(rng.uniform(0, 2 * np.pi)), np.asarray(position)), 0.0)
        kinematic = plan_skill(robot, hand_map, catalog[key], scene, grasp, "pick", physics=False)
        if kinematic.feasible:
            kinematic_ok += 1
            nominal, verified = _check(robot, hand_map, catalog[key], scene, kinematic, seconds, failed_under)
            nominal_ok += nominal
            verified_ok += verified.success
        planner_ok += plan_skill(robot, hand_map, catalog[key], scene, grasp, "pick").feasible
    return {
        "placements": n,
        "kinematic": kinematic_ok,
        "nominal": nominal_ok,
        "lifted": verified_ok,
        "planner": planner_ok,
        "failed_under": dict(failed_under),
    }


def compare_resume(robot_name: str) -> None:
    from lfo.skill.plan import motions, plan_skill
    from lfo.skill.scene import default_scene
    from lfo.skill.simulate import NOMINAL, STRESS, _execute

    robot, hand_map, catalog, db = _setup(robot_name)
    same, swapped, lift_gap, seconds = 0, [], 0.0, {"from home": 0.0, "resumed": 0.0}
    for key, grasp in _pairs(db, catalog):
        plan = plan_skill(robot, hand_map, catalog[key], default_scene(), grasp, "pick", physics=False)
        if not plan.feasible:
            continue
        args = (robot, hand_map, catalog[key], default_scene(), motions(plan.steps), plan.hand_closed, plan.hand_efforts)
        nominal, resume = _execute(*args, NOMINAL, None)
        if not nominal.success:
            continue
        for variant in STRESS:
            runs = {}
            for how, start in (("from home", None), ("resumed", resume)):
                t = time.perf_counter()
                runs[how] = _execute(*args, variant, None, start)[0]
                seconds[how] += time.perf_counter() - t
            lifts = [r.lifted_m or 0.0 for r in runs.values()]
            lift_gap = max(lift_gap, abs(lifts[0] - lifts[1]))
            if runs["from home"].success == runs["resumed"].success:
                same += 1
            else:
                swapped.append(f"{key} {grasp} ({variant.name})")
    print(f"\n{robot_name}: variant runs with the same verdict from home and resumed: {same} of {same + len(swapped)}")
    for pair in swapped:
        print(f"  verdict differs: {pair}")
    print(f"largest difference of the lift: {lift_gap * 1e3:.1f} mm; seconds from home {seconds['from home']:.1f}, resumed {seconds['resumed']:.1f}")


def solver_sensitivity(robot_name: str) -> None:
    from lfo.skill.plan import motions, plan_skill
    from lfo.skill.scene import default_scene
    from lfo.skill.simulate import LIFT, NOMINAL, STRESS, simulate_motions

    soft = STRESS[1]
    solvers = {
        "impratio 1": replace(NOMINAL, name="impratio 1", impratio=1.0),
        "impratio 1, pyramidal cones": replace(NOMINAL, name="pyramidal", impratio=1.0, cone="pyramidal"),
        f"those and {soft.name}": replace(soft, impratio=1.0, cone="pyramidal"),
        "robot not gravity-compensated": replace(NOMINAL, name="no gravcomp", robot_gravity_compensated=False),
    }
    robot, hand_map, catalog, db = _setup(robot_name)
    feasible, passed, rose = 0, defaultdict(int), defaultdict(int)
    for key, grasp in _pairs(db, catalog):
        plan = plan_skill(robot, hand_map, catalog[key], default_scene(), grasp, "pick")
        if not plan.feasible:
            continue
        feasible += 1
        planned = motions(plan.steps)
        for label, variant in solvers.items():
            run = simulate_motions(
                robot, hand_map, catalog[key], default_scene(), planned, plan.hand_closed, plan.hand_efforts, variant=variant
            )
            passed[label] += run.success
            rose[label] += (run.lifted_m or 0.0) >= LIFT
    print(f"\n{robot_name}: the {feasible} feasible plans of the default scene, executed with the solver set otherwise")
    print(f"{'solver':60s} {'pass the check':>14s} {'end 8 cm up':>11s}")
    for label in solvers:
        print(f"{label:60s} {passed[label]:14d} {rose[label]:11d}")


def carries(robot_name: str) -> None:
    """Every pair the planner lifts in the default scene, planned for a bring and a place to the
    scene's default spot: how many succeed in physics, and how many of those needed the carry
    aimed for where the grasp left the object in the hand."""
    from lfo.skill.plan import plan_skill
    from lfo.skill.scene import default_scene

    robot, hand_map, catalog, db = _setup(robot_name)
    lifted, done, aimed, errors = 0, defaultdict(int), defaultdict(int), defaultdict(list)
    for key, grasp in _pairs(db, catalog):
        if not plan_skill(robot, hand_map, catalog[key], default_scene(), grasp, "pick").feasible:
            continue
        lifted += 1
        for task in ("bring", "place"):
            plan = plan_skill(robot, hand_map, catalog[key], default_scene(), grasp, task)
            if not plan.feasible:
                continue
            done[task] += 1
            aimed[task] += plan.carry_aimed_m is not None
            errors[task].append(plan.simulation.destination_error_m)
    print(f"\n{robot_name}: the {lifted} pairs lifted in the default scene, carried to the default spot")
    print(f"{'task':6s} {'succeed':>7s} {'of them aimed where the grasp left the object':>48s} {'median miss mm':>14s}")
    for task in ("bring", "place"):
        miss = statistics.median(errors[task]) * 1e3 if errors[task] else float("nan")
        print(f"{task:6s} {done[task]:7d} {aimed[task]:48d} {miss:14.1f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", default="panda,ur5_allegro")
    parser.add_argument("--placements", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--compare-resume", action="store_true", help="compare variants resumed and run from home")
    parser.add_argument("--solvers", action="store_true", help="execute the feasible plans with other solver settings")
    parser.add_argument("--carries", action="store_true", help="plan a bring and a place of every pair that lifts")
    args = parser.parse_args()
    if args.carries:
        for name in args.robots.split(","):
            carries(name)
        return
    if args.solvers:
        for name in args.robots.split(","):
            solver_sensitivity(name)
        return
    if args.compare_resume:
        for name in args.robots.split(","):
            compare_resume(name)
        return
    for name in args.robots.split(","):
        rows, seconds, first, failed_under = default_scene_table(name)
        print(
            f"\n{name}, default scene, pick: pairs, reached and collision-free, also lifted in physics (every required "
            "variant), of those also passing with MuJoCo's defaults throughout (not required)"
        )
        print(f"{'grasp type':20s} {'pairs':>5s} {'clear':>6s} {'lifted':>7s} {'defaults':>9s}")
        for grasp, pairs, clear, lifted, defaults in rows:
            print(f"{grasp:20s} {pairs:5d} {clear:6d} {lifted:7d} {defaults:9d}")
        total = [sum(r[i] for r in rows) for i in (1, 2, 3, 4)]
        print(f"{'all':20s} {total[0]:5d} {total[1]:6d} {total[2]:7d} {total[3]:9d}")
        print(f"the kinematic planner's {total[1]} plans: {first[0]} lift in the nominal model, {first[1]} also under the stress variants")
        for variant, count in failed_under.items():
            print(f"  {count} of them fail first with {variant}")
        plan_s = statistics.median(seconds["plan"])
        sim_s, check_s = (statistics.median(seconds[k]) if seconds[k] else float("nan") for k in ("simulate", "check"))
        print(f"median seconds per pair: planning (no physics) {plan_s:.3f}, one simulation {sim_s:.3f}, the physics check {check_s:.3f}")
        placed = random_placements(name, args.placements, args.seed)
        k, nominal, lifted, planner = (placed[key] for key in ("kinematic", "nominal", "lifted", "planner"))
        share = lifted / k if k else float("nan")
        print(
            f"{placed['placements']} random placements: {k} reached and collision-free, of which {nominal} lift in the nominal "
            f"model and {lifted} ({share:.0%}) also under the stress variants; the planner with physics calls {planner} feasible"
        )
        for variant, count in placed["failed_under"].items():
            print(f"  {count} of them fail first with {variant}")


if __name__ == "__main__":
    main()
