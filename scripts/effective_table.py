#!/usr/bin/env python3
"""Runs and tabulates the effective-communication measurements of docs/results.md.

Each run is one `goalcom sumo` (single EV, or a fleet with --fleet) into its own folder under
OUT/<label>/; a run whose summary.csv already exists is not run again, so a stopped script
resumes. The table pools each (scenario, step, policy) over its seeds: mean travel time, mean
bytes per simulated second (each run's tx_bytes over its travel time, or its controlled seconds if it did not arrive;
travel time is the mean over the runs that arrived), sums of true violations
(all, in camera range, and the in-range ones classed unavoidable: the trace's `unavoidable`
column is not kept, so those come from the traces, see `classify`), SUMO EV-person collisions
(all, in range) and runs arrived.

Usage (from the repository root, after `cargo build --release`):

    python3 scripts/effective_table.py run   OUT --steps 1,0.1 --seeds 1-5 [--jobs 2]
    python3 scripts/effective_table.py table OUT

`run` also trains the learned pair (`goalcom train grid --seed 1`, the paper's values) into
OUT/grid/policy.json unless it is there. The policies: optimal, full, cpm, periodic, effective
(each with the Table 1 vehicle) and learned (the grid pair); any other name runs the pair
OUT/<name>/policy.json (e.g. a copy of policies/sumo-10hz.json in OUT/sumo10hz/). All runs use the tracking receiver
(`--tracking`), so every city is compared with the same receiver; `--memoryless` runs the
paper's receiver instead (label the folder accordingly). The scenarios `straightfleet` and
`cityfleet` are the fleet configs with 20 connected vehicles (`--ev-type fleetType`): their
line is the fleet's row (bytes/s: the city's air bytes over the fleet's seconds; travel time:
the mean over the vehicles; violations and collisions: summed over them).

Runs with `--vehicle-model` (e.g. `--goalcom-args "--vehicle-model extended" --tag ext`)
have their true violations classed by the judge: the column "in range, not unavoidable" is
`true_violations_in_range - true_unavoidable_in_range` of their summaries, and "unavoidable
(reasons)" counts the in-range ones of each reason from the traces' `unavoidable` column
(`–` for runs without the classification).
"""

import argparse
import csv
import os
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

GOALCOM = os.environ.get("GOALCOM", "target/release/goalcom")
SCENARIOS = {
    "straight": "sumo/default/dense.sumocfg",
    "city": "sumo/city/dense.sumocfg",
    # 20 connected vehicles (`--ev-type fleetType`, docs/fleets.md)
    "straightfleet": "sumo/default/fleet_dense.sumocfg",
    "cityfleet": "sumo/city/fleet_dense.sumocfg",
}
POLICIES = ["optimal", "full", "cpm", "periodic", "effective", "learned"]


def seeds_of(text):
    if "-" in text:
        a, b = text.split("-")
        return list(range(int(a), int(b) + 1))
    return [int(s) for s in text.split(",")]


def label(scenario, step, policy, seed, extra):
    tag = f"_{extra}" if extra else ""
    return f"{scenario}_{step}_{policy}{tag}_{seed}"


def one(out, scenario, step, policy, seed, extra_args, extra):
    folder = os.path.join(out, label(scenario, step, policy, seed, extra))
    if os.path.exists(os.path.join(folder, "summary.csv")):
        return folder
    grid = os.path.join(out, "grid", "policy.json")
    named = POLICIES + ["silent"]
    # learned: the grid pair; another name: the pair in OUT/<name>/policy.json
    pol = grid if policy == "learned" else policy
    if policy not in named:
        pol = os.path.join(out, policy, "policy.json")
    cmd = [
        GOALCOM, "sumo", "-c", SCENARIOS[scenario], "--policy", pol,
        "--seed", str(seed), "--out", folder + ".tmp",
    ] + extra_args + ["--", "--step-length", str(step)]
    if scenario.endswith("fleet"):
        cmd = cmd[:2] + ["--ev-type", "fleetType"] + cmd[2:]
    subprocess.run(["rm", "-rf", folder + ".tmp"], check=True)
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(f"FAILED {' '.join(cmd)}\n{r.stderr[-2000:]}\n")
        return None
    os.rename(folder + ".tmp", folder)
    return folder


def run(args):
    os.makedirs(args.out, exist_ok=True)
    grid = os.path.join(args.out, "grid")
    if not os.path.exists(os.path.join(grid, "policy.json")):
        subprocess.run([GOALCOM, "train", "grid", "--seed", "1", "--out", grid], check=True)
    jobs = []
    for scenario in args.scenarios.split(","):
        for step in args.steps.split(","):
            for policy in args.policies.split(","):
                for seed in seeds_of(args.seeds):
                    jobs.append((scenario, step, policy, seed))
    extra_args = args.goalcom_args.split() if args.goalcom_args else []
    if not args.memoryless:
        extra_args = ["--tracking"] + extra_args
    with ThreadPoolExecutor(args.jobs) as pool:
        done = pool.map(
            lambda j: one(args.out, *j, extra_args, args.tag), jobs
        )
        for k, folder in enumerate(done):
            print(f"[{k + 1}/{len(jobs)}] {folder}", file=sys.stderr)


def classify(trace):
    if not os.path.exists(trace):
        return None  # a fleet row (its vehicles' traces are beside it)
    return classify_trace(trace)


def classify_trace(trace):
    """In-range true violations of a trace by what the EV did: (standing, clearing, other).

    standing: the EV stood (speed 0) and a person's predicted disc touched its body;
    clearing: the policy said idle but the EV moved (the keep-clear rule on a crossing or
    junction); other: the policy's own move."""
    st = cl = ot = 0
    reasons = {}
    with open(trace) as f:
        for r in csv.DictReader(f):
            if r["true_violation"] != "true" or r["in_city_range"] != "true":
                continue
            if r.get("unavoidable"):
                reasons[r["unavoidable"]] = reasons.get(r["unavoidable"], 0) + 1
            if float(r["speed"]) == 0.0:
                st += 1
            elif r["action"] == "idle":
                cl += 1
            else:
                ot += 1
    return st, cl, ot, reasons


def unavoidable_cells(rs, cls):
    """The "in range, not unavoidable" and "unavoidable (reasons)" cells of a group."""
    if not all("true_unavoidable_in_range" in r for r, _ in rs):
        return "–", "–"
    avoidable = sum(
        int(r["true_violations_in_range"]) - int(r["true_unavoidable_in_range"]) for r, _ in rs
    )
    total = sum(int(r["true_unavoidable_in_range"]) for r, _ in rs)
    reasons = {}
    for c in cls:
        for k, n in (c[3] if c else {}).items():
            reasons[k] = reasons.get(k, 0) + n
    named = ", ".join(f"{k} {n}" for k, n in sorted(reasons.items()))
    return str(avoidable), f"{total} ({named})" if named else str(total)


def rows_of(out):
    for name in sorted(os.listdir(out)):
        path = os.path.join(out, name, "summary.csv")
        if not os.path.exists(path):
            continue
        parts = name.split("_")
        scenario, step, policy = parts[0], parts[1], "_".join(parts[2:-1])
        with open(path) as f:
            for row in csv.DictReader(f):
                if row.get("vehicle") and row["vehicle"] != "fleet":
                    continue  # a fleet's vehicle rows: its fleet row sums them
                trace = os.path.join(out, name, row["trace"])
                yield (scenario, step, policy), row, trace


def ci95(xs):
    if len(xs) < 2:
        return 0.0
    return 1.96 * statistics.stdev(xs) / len(xs) ** 0.5


def table(args):
    groups = {}
    for key, row, trace in rows_of(args.out):
        groups.setdefault(key, []).append((row, trace))
    print(
        "| scenario | step (s) | city | runs | bytes/s (± 95 %) | travel time (s, ± 95 %) "
        "| true violations | in range | in range: standing / clearing / policy's move "
        "| in range, not unavoidable | unavoidable in range (reasons) "
        "| SUMO EV–person collisions (in range) | arrived |"
    )
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    order = {p: k for k, p in enumerate(POLICIES)}
    for key in sorted(groups, key=lambda k: (k[0], -float(k[1]), order.get(k[2], 99), k[2])):
        rs = groups[key]
        # a run that did not arrive: its controlled seconds (steps × step length)
        dur = [float(r["travel_time"] or int(r["steps"]) * float(key[1])) for r, _ in rs]
        tt = [float(r["travel_time"]) for r, _ in rs if r["travel_time"]] or [float("nan")]
        # a fleet: the bytes the city put on the air per second of the fleet's run
        bps = [
            float(r["air_bytes"]) / float(r["air_seconds"])
            if r.get("vehicle") == "fleet"
            else float(r["tx_bytes"]) / d
            for (r, _), d in zip(rs, dur)
        ]
        tv = sum(int(r["true_violations"]) for r, _ in rs)
        tvr = sum(int(r["true_violations_in_range"]) for r, _ in rs)
        cls = [classify(t) for _, t in rs]
        split = (
            " / ".join(str(sum(c[i] for c in cls)) for i in range(3))
            if all(cls)
            else "–"
        )
        avoidable, unavoidable = unavoidable_cells(rs, cls)
        sc = sum(int(r["sumo_collisions"]) for r, _ in rs)
        scr = sum(int(r["sumo_collisions_in_range"]) for r, _ in rs)
        arr = sum(r["arrived"] == "true" for r, _ in rs)
        print(
            f"| {key[0]} | {key[1]} | {key[2]} | {len(rs)} "
            f"| {statistics.mean(bps):.1f} ± {ci95(bps):.1f} "
            f"| {statistics.mean(tt):.1f} ± {ci95(tt):.1f} | {tv} | {tvr} | {split} "
            f"| {avoidable} | {unavoidable} "
            f"| {sc} ({scr}) | {arr}/{len(rs)} |"
        )


def main():
    p = argparse.ArgumentParser()
    sub = p.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("out")
    r.add_argument("--steps", default="1,0.1")
    r.add_argument("--seeds", default="1-5")
    r.add_argument("--scenarios", default="straight,city")
    r.add_argument("--policies", default=",".join(POLICIES))
    r.add_argument("--jobs", type=int, default=2)
    r.add_argument("--goalcom-args", default="", help="more goalcom sumo flags")
    r.add_argument("--tag", default="", help="a label part for runs with --goalcom-args")
    r.add_argument("--memoryless", action="store_true", help="the paper's receiver, not tracking")
    t = sub.add_parser("table")
    t.add_argument("out")
    a = p.parse_args()
    run(a) if a.cmd == "run" else table(a)


if __name__ == "__main__":
    main()
