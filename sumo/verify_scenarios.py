#!/usr/bin/env python3
"""Quick self-check of the SUMO scenarios with libsumo (about 2 s on 2 cores).

Usage: <venv>/bin/python sumo/verify_scenarios.py
Needs the packages of python/requirements.txt. Prints one line per check and
a closing 'N passed, N failed' line; exit code 1 if any check failed.
"""

import math
import os
import sys

import libsumo as ls
from libsumo import constants as tc

HERE = os.path.dirname(os.path.abspath(__file__))
CFGS = {
    "default/sparse": 0.0, "default/normal": 0.0, "default/dense": 0.0,
    "rotated/sparse": 30.0, "rotated/normal": 30.0, "rotated/dense": 30.0,
}
SPEED_MODE_ALL_CHECKS_OFF = 32
results = []


def check(name, ok, detail=""):
    results.append(ok)
    print("%s %s %s" % ("PASS" if ok else "FAIL", name, detail))


def start(cfg, *extra):
    # libsumo does not schema-validate with the default xml-validation=local; force it here
    ls.start(["sumo", "-c", os.path.join(HERE, cfg + ".sumocfg"), "--no-warnings", "true",
              "--xml-validation", "auto"] + list(extra))


def run_blind(cfg, speed, seed=None):
    """EV driven blindly at constant speed; returns (crossings used, collisions, ev steps, cam mismatches)."""
    start(cfg, *(["--seed", str(seed)] if seed is not None else []))
    cams = ls.poi.getIDList()
    rng = {c: float(ls.poi.getParameter(c, "range")) for c in cams}
    pos = {c: ls.poi.getPosition(c) for c in cams}
    for c in cams:
        ls.poi.subscribeContext(c, tc.CMD_GET_PERSON_VARIABLE, rng[c], [tc.VAR_POSITION, tc.VAR_SPEED])
    crossings = set()
    collisions = set()
    ev_steps = 0
    ev_seen = False
    cam_mismatch = 0
    while ls.simulation.getTime() < ls.simulation.getEndTime():
        ls.simulationStep()
        for c in ls.simulation.getCollisions():
            collisions.add((c.collider, c.victim, c.type))
        seen = set()
        for c in cams:
            seen.update(ls.poi.getContextSubscriptionResults(c))
        truth = set()
        for p in ls.person.getIDList():
            if ls.person.getRoadID(p).endswith("_c0"):
                crossings.add(ls.person.getRoadID(p))
            x, y = ls.person.getPosition(p)
            if any(math.hypot(x - pos[c][0], y - pos[c][1]) <= rng[c] for c in cams):
                truth.add(p)
        cam_mismatch += seen != truth
        if "ev" in ls.vehicle.getIDList():
            if not ev_seen:
                ls.vehicle.setSpeedMode("ev", SPEED_MODE_ALL_CHECKS_OFF)
                ev_seen = True
            ev_steps += 1  # steps after which the EV is in the network
            ls.vehicle.setSpeed("ev", speed)
    ls.close()
    return crossings, collisions, ev_steps, cam_mismatch


def main():
    for cfg in CFGS:
        try:
            crossings, collisions, ev_steps, mism = run_blind(cfg, 5.0)
        except Exception as e:  # libsumo.TraCIException on load errors
            check(cfg + " loads", False, repr(e))
            continue
        check(cfg + " loads and runs to t=300", True)
        check(cfg + " both zebras used", {":n090_c0", ":n150_c0"} <= crossings, "crossings used: " + " ".join(sorted(crossings)))
        check(cfg + " EV at 5 m/s is in the network for 50 steps (x 0 -> 245, then arrives)", ev_steps == 50, "steps=%d" % ev_steps)
        check(cfg + " camera context subscription == disc ground truth", mism == 0, "mismatching steps=%d" % mism)
    # unmarked crossings are used (dense, a few seeds)
    used = set()
    for seed in (1, 2, 3):
        used |= run_blind("default/dense", 5.0, seed)[0]
    unmarked = {c for c in used if c not in (":n090_c0", ":n150_c0")}
    check("unmarked crossings used (dense, 3 seeds)", len(unmarked) >= 3, str(sorted(unmarked)))
    # blind driving hits pedestrians and SUMO reports it
    hits = set()
    for seed in (1, 2, 3):
        hits |= {(seed,) + c for c in run_blind("default/dense", 5.0, seed)[1]}
    check("blind EV at 5 m/s collides and getCollisions reports it", any(h[3] == "crossing" for h in hits),
          "%d unique collisions" % len(hits))
    # exact speed changes within one step
    start("default/sparse")
    while "ev" not in ls.vehicle.getIDList():
        ls.simulationStep()
    ls.vehicle.setSpeedMode("ev", SPEED_MODE_ALL_CHECKS_OFF)
    got = []
    for v in (0.0, 1.0, 5.0, 0.0, 5.0, 1.0):
        ls.vehicle.setSpeed("ev", v)
        ls.simulationStep()
        got.append(ls.vehicle.getSpeed("ev"))
    ls.close()
    check("EV speed follows setSpeed 0/1/5 within one step", got == [0.0, 1.0, 5.0, 0.0, 5.0, 1.0], str(got))
    n_ok = sum(results)
    print("%d passed, %d failed" % (n_ok, len(results) - n_ok))
    return 0 if n_ok == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
