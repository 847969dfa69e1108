"""How many grasps hold: the default scene per grasp type, and random placements, on each robot.

    .venv/bin/python benchmarks/physics.py [--robots panda,ur5_allegro] [--placements 200] [--seed 0]

Part 1, the default scene (the object 0.5 m in front, upright), every (object, grasp type)
pair of the affordance support, planned for a pick: how many are reached and collision-free
along every path (the planner with ``physics=False``), and how many also lift in MuJoCo
physics (the planner as ``lfo check-map`` runs it), per grasp type.

Part 2, ``--placements`` seeded random placements: a random object of the catalog (with a
random grasp type of its support) upright on the table at x in [0.35, 0.65] m, y in
[-0.25, 0.25] m, turned uniformly about z. For each: the kinematic planner's feasible
rate, the simulated success of what it calls feasible (the physics check, run on its
plans), and the full planner's feasible rate.

Seconds per pair are medians, for planning without physics and for one simulation.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections import defaultdict

import numpy as np


def default_scene_table(robot_name: str) -> tuple[list, dict]:
    from grasp_map.catalog import default_catalog
    from grasp_map.hand_map import hand_map_for
    from lfo.affordance import AffordanceDB
    from lfo.skill.plan import _simulate, plan_skill
    from lfo.skill.scene import default_scene
    from robots.model import load_robot

    robot = load_robot(robot_name)
    hand_map, catalog, db = hand_map_for(robot), default_catalog(), AffordanceDB.shipped()
    per_type = defaultdict(lambda: [0, 0, 0])
    seconds = {"plan": [], "simulate": []}
    for key in db.keys():
        if key not in catalog:
            continue
        for grasp in db.entries[key].support:
            t = time.perf_counter()
            kinematic = plan_skill(robot, hand_map, catalog[key], default_scene(), grasp, "pick", physics=False)
            seconds["plan"].append(time.perf_counter() - t)
            lifted = False
            if kinematic.feasible:
                t = time.perf_counter()
                sim = _simulate(
                    robot, hand_map, catalog[key], default_scene(), kinematic.steps, kinematic.hand_closed, kinematic.hand_efforts
                )
                seconds["simulate"].append(time.perf_counter() - t)
                lifted = sim.success or plan_skill(robot, hand_map, catalog[key], default_scene(), grasp, "pick").feasible
                # (the full planner simulates further candidates when the first one does not hold)
            counts = per_type[grasp]
            counts[0] += 1
            counts[1] += kinematic.feasible
            counts[2] += lifted
    rows = [(g, *c) for g, c in sorted(per_type.items())]
    return rows, seconds


def random_placements(robot_name: str, n: int, seed: int) -> dict:
    import pinocchio as pin

    from grasp_map.catalog import default_catalog
    from grasp_map.hand_map import hand_map_for
    from lfo.affordance import AffordanceDB
    from lfo.skill.plan import _simulate, plan_skill
    from lfo.skill.scene import Scene
    from lfo_base.poses import yaw
    from robots.model import load_robot

    robot = load_robot(robot_name)
    hand_map, catalog, db = hand_map_for(robot), default_catalog(), AffordanceDB.shipped()
    keys = [k for k in db.keys() if k in catalog]
    rng = np.random.default_rng(seed)
    kinematic_ok = simulated_ok = planner_ok = 0
    for _ in range(n):
        key = keys[rng.integers(len(keys))]
        grasp = db.entries[key].support[rng.integers(len(db.entries[key].support))]
        position = [rng.uniform(0.35, 0.65), rng.uniform(-0.25, 0.25), 0.0]
        scene = Scene(None, pin.SE3(yaw(rng.uniform(0, 2 * np.pi)), np.asarray(position)), 0.0)
        kinematic = plan_skill(robot, hand_map, catalog[key], scene, grasp, "pick", physics=False)
        if kinematic.feasible:
            kinematic_ok += 1
            sim = _simulate(robot, hand_map, catalog[key], scene, kinematic.steps, kinematic.hand_closed, kinematic.hand_efforts)
            simulated_ok += sim.success
        planner_ok += plan_skill(robot, hand_map, catalog[key], scene, grasp, "pick").feasible
    return {"placements": n, "kinematic": kinematic_ok, "lifted": simulated_ok, "planner": planner_ok}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robots", default="panda,ur5_allegro")
    parser.add_argument("--placements", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    for name in args.robots.split(","):
        rows, seconds = default_scene_table(name)
        print(f"\n{name}, default scene, pick: pairs, reached and collision-free, also lifted in physics")
        print(f"{'grasp type':20s} {'pairs':>5s} {'clear':>6s} {'lifted':>7s}")
        for grasp, pairs, clear, lifted in rows:
            print(f"{grasp:20s} {pairs:5d} {clear:6d} {lifted:7d}")
        total = [sum(r[i] for r in rows) for i in (1, 2, 3)]
        print(f"{'all':20s} {total[0]:5d} {total[1]:6d} {total[2]:7d}")
        plan_s = statistics.median(seconds["plan"])
        sim_s = statistics.median(seconds["simulate"]) if seconds["simulate"] else float("nan")
        print(f"median seconds per pair: planning (no physics) {plan_s:.3f}, one simulation {sim_s:.3f}")
        placed = random_placements(name, args.placements, args.seed)
        k, lifted, planner = placed["kinematic"], placed["lifted"], placed["planner"]
        print(
            f"{placed['placements']} random placements: {k} reached and collision-free, of which {lifted} lift in physics "
            f"({(lifted / k if k else float('nan')):.0%}); the planner with physics calls {planner} feasible"
        )


if __name__ == "__main__":
    main()
