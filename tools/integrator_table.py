#!/usr/bin/env python3
"""The integrator table of docs/results.md ("The implicit-midpoint integrator"): runs shipped
scenarios with Tu's scheme at the reference dt (62.5 us) and at 0.5 ms, as shipped (their own
integrator and dt), and with another integrator at other dts, and prints each gait figure of
summary.json with its relative change from the reference, the turn's achieved angle and the wall
time per simulated second (one thread; the machine is shared, so compare walls within one run).
With --largest, one row per scenario instead: each run's largest relative change among the
figures (which one) and its turn's change in degrees.

  tools/integrator_table.py [--fishsim build/test/tools/fishsim] [--integrator implicit-midpoint]
      [--dts 0.0005,0.001,0.002,0.004] [--out /tmp/integrator_table] [--largest] SCENARIO.yaml...

Each run is `fishsim run SCENARIO --set simulation.integrator=I --set simulation.dt=DT
--set output.every=N --threads 1 --quiet --out DIR` (N: a row every 50 ms); runs one at a time.
"""

import argparse
import json
import os
import subprocess

FIGURES = [
    ("mean_speed_bl_per_s", "speed"),
    ("tail_beat_frequency_hz", "freq"),
    ("tail_beat_amplitude_bl", "ampl"),
    ("stride_length_bl", "stride"),
    ("strouhal_world", "St_world"),
]


_runs = {}


def run(fishsim, scenario, integrator, dt, out):
    """summary.json of the scenario at this integrator and dt (each run once per invocation)."""
    key = (scenario, integrator, dt)
    if key not in _runs:
        _runs[key] = run_once(fishsim, scenario, integrator, dt, out)
    return _runs[key]


def run_once(fishsim, scenario, integrator, dt, out):
    name = os.path.splitext(os.path.basename(scenario))[0]
    folder = os.path.join(out, f"{name}_{integrator}_{dt:g}")
    every = max(1, round(0.05 / dt))
    cmd = [fishsim, "run", scenario, "--set", f"simulation.integrator={integrator}",
           "--set", f"simulation.dt={dt}", "--set", f"output.every={every}", "--threads", "1",
           "--quiet", "--out", folder]
    subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)


def turn(summary):
    turns = summary.get("turns") or []
    return turns[0].get("achieved_deg") if turns else None


def cells(summary, ref):
    row = []
    for key, _ in FIGURES:
        v, r = summary.get(key), ref.get(key)
        if v is None or r is None:
            row.append("-")
        elif r == 0:
            row.append(f"{v:.4g} ({v - r:+.3g})")
        else:
            row.append(f"{v:.4g} ({100 * (v - r) / r:+.2f} %)")
    t, rt = turn(summary), turn(ref)
    row.append("-" if t is None else f"{t:.2f} ({t - rt:+.2f})")
    wall = summary["wall_s"] / summary["sim_time_s"]
    row.append(f"{1000 * wall:.1f}")
    return row


def largest(summary, ref):
    """The largest relative change among FIGURES (percent, its name) and the turn's (degrees)."""
    worst = None
    for key, name in FIGURES:
        v, r = summary.get(key), ref.get(key)
        if v is None or not r:
            continue
        change = 100 * (v - r) / r
        if worst is None or abs(change) > abs(worst[0]):
            worst = (change, name)
    text = "-" if worst is None else f"{worst[0]:+.2f} % ({worst[1]})"
    t, rt = turn(summary), turn(ref)
    if t is not None and rt is not None:
        text += f", turn {t - rt:+.2f} deg"
    return text if summary.get("complete") else "failed"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenarios", nargs="+")
    ap.add_argument("--fishsim", default="build/test/tools/fishsim")
    ap.add_argument("--integrator", default="implicit-midpoint")
    ap.add_argument("--dts", default="0.0005,0.001,0.002,0.004")
    ap.add_argument("--reference-dt", type=float, default=0.0000625)
    ap.add_argument("--out", default="/tmp/integrator_table")
    ap.add_argument("--largest", action="store_true")
    a = ap.parse_args()
    dts = [float(x) for x in a.dts.split(",")]
    if a.largest:
        head = ["scenario", "speed at 62.5 us (BL/s)", "semi-implicit 0.5 ms", "as shipped"] + [
            f"{a.integrator} {1000 * dt:g} ms" for dt in dts]
    else:
        head = ["scenario", "integrator", "dt (ms)"] + [n for _, n in FIGURES] + [
            "turn (deg)", "wall ms / sim s"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for scenario in a.scenarios:
        name = os.path.splitext(os.path.basename(scenario))[0]
        ref = run(a.fishsim, scenario, "semi-implicit", a.reference_dt, a.out)
        tu = run(a.fishsim, scenario, "semi-implicit", 0.0005, a.out)
        integrator, dt = shipped(scenario, a)
        rows = [("semi-implicit", a.reference_dt, ref), ("semi-implicit", 0.0005, tu),
                (integrator + " (shipped)", dt, run(a.fishsim, scenario, integrator, dt, a.out))]
        for dt in dts:
            rows.append((a.integrator, dt, run(a.fishsim, scenario, a.integrator, dt, a.out)))
        if a.largest:
            speed = ref.get("mean_speed_bl_per_s")
            print(f"| {name} | {speed:.4f} | " + " | ".join(largest(s, ref) for _, _, s in rows[1:])
                  + " |", flush=True)
            continue
        for integrator, dt, s in rows:
            status = "" if s.get("complete") else " (failed)"
            print(f"| {name} | {integrator}{status} | {1000 * dt:g} | " +
                  " | ".join(cells(s, ref)) + " |", flush=True)


def shipped(scenario, a):
    """The scenario's own integrator and dt, from `fishsim info --json`."""
    r = subprocess.run([a.fishsim, "info", scenario, "--json"], capture_output=True, text=True,
                       check=True)
    info = json.loads(r.stdout)
    return info["integrator"], float(info["dt_s"])


if __name__ == "__main__":
    main()
