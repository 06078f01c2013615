#!/usr/bin/env python3
"""The worked example of docs/python.md: sweeps the cruise's phase lag through fishsim.run and
plots the steady speed and the tail-beat amplitude against it (docs/images/phase_lag_speed.png).

  PYTHONPATH=build/main/python tools/python_sweep.py [OUT.png]

Runs from the source tree's root; the runs go on two Python threads (fishsim.run releases the
GIL). Prints the table it plots."""

import sys
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt

import fishsim

SCENARIO = "config/scenarios/lighthill_cruise.yaml"
LAGS = list(range(30, 181, 15))  # degrees


def speed_at(lag):
    r = fishsim.run(SCENARIO, {"controller.phase_lag_deg": lag})
    s = r.summary
    return lag, s["mean_speed_bl_per_s"], s["tail_beat_amplitude_bl"], s["steady"]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "docs/images/phase_lag_speed.png"
    with ThreadPoolExecutor(max_workers=2) as pool:
        rows = list(pool.map(speed_at, LAGS))
    print("| phase lag deg | speed BL/s | tail amplitude BL | steady |")
    print("|---|---|---|---|")
    for lag, speed, amp, steady in rows:
        print(f"| {lag} | {speed:.3f} | {amp:.4f} | {'yes' if steady else 'no'} |")

    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=100)
    ax.plot([r[0] for r in rows], [r[1] for r in rows], "o-", color="tab:blue")
    ax.set_xlabel("controller.phase_lag_deg (degrees)")
    ax.set_ylabel("steady speed (body lengths / s)", color="tab:blue")
    ax2 = ax.twinx()
    ax2.plot([r[0] for r in rows], [r[2] for r in rows], "s--", color="tab:orange")
    ax2.set_ylabel("tail-beat amplitude (body lengths)", color="tab:orange")
    ax.set_title("lighthill_cruise.yaml at speed command 0.6: speed against phase lag")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out)
    print("wrote", out)


if __name__ == "__main__":
    main()
