#!/usr/bin/env python3
"""The integrator table of docs/results.md ("The implicit-midpoint integrator"): runs shipped
scenarios with Tu's scheme at the reference dt (62.5 us) and at its shipped dt, and with another
integrator at larger dts, and prints each gait figure of summary.json with its relative change
from the reference, the turn's achieved angle and the wall time per simulated second (one
thread; the machine is shared, so compare walls within one run).

  tools/integrator_table.py [--fishsim build/test/tools/fishsim] [--integrator implicit-midpoint]
      [--dts 0.0005,0.001,0.002,0.004] [--out /tmp/integrator_table] SCENARIO.yaml...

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


def run(fishsim, scenario, integrator, dt, out):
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


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scenarios", nargs="+")
    ap.add_argument("--fishsim", default="build/test/tools/fishsim")
    ap.add_argument("--integrator", default="implicit-midpoint")
    ap.add_argument("--dts", default="0.0005,0.001,0.002,0.004")
    ap.add_argument("--reference-dt", type=float, default=0.0000625)
    ap.add_argument("--out", default="/tmp/integrator_table")
    a = ap.parse_args()
    dts = [float(x) for x in a.dts.split(",")]
    head = ["scenario", "integrator", "dt (ms)"] + [n for _, n in FIGURES] + [
        "turn (deg)", "wall ms / sim s"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for scenario in a.scenarios:
        name = os.path.splitext(os.path.basename(scenario))[0]
        ref = run(a.fishsim, scenario, "semi-implicit", a.reference_dt, a.out)
        shipped = run(a.fishsim, scenario, "semi-implicit", ref_shipped_dt(scenario, a), a.out)
        rows = [("semi-implicit", a.reference_dt, ref), ("semi-implicit", shipped["dt"], shipped)]
        for dt in dts:
            rows.append((a.integrator, dt, run(a.fishsim, scenario, a.integrator, dt, a.out)))
        for integrator, dt, s in rows:
            status = "" if s.get("complete") else " (failed)"
            print(f"| {name} | {integrator}{status} | {1000 * dt:g} | " +
                  " | ".join(cells(s, ref)) + " |", flush=True)


def ref_shipped_dt(scenario, a):
    """The scenario's own dt, from `fishsim info` (falls back to 0.5 ms)."""
    r = subprocess.run([a.fishsim, "info", scenario, "--json"], capture_output=True, text=True)
    try:
        return float(json.loads(r.stdout)["dt_s"])
    except (ValueError, KeyError):
        return 0.0005


if __name__ == "__main__":
    main()
