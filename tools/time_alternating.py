#!/usr/bin/python3
"""Wall time of whole commands, run alternately, medians (docs/results.md, `fishsim run` end to end).

Each round runs every command once, in the order given, so that all of them see the same load
of the shared, noisy machine; the figure of a command is the median of its rounds (with the
lowest and highest), and the ratio of each command to the first is the median of the rounds'
ratios. The commands' own output is discarded.

Usage: tools/time_alternating.py [--rounds N] [--warmup N] -- 'COMMAND A' 'COMMAND B' ...
  e.g. tools/time_alternating.py --rounds 21 -- '/tmp/old/fishsim --version' \
         'build/release/tools/fishsim --version'
"""

import argparse
import os
import shlex
import statistics
import subprocess
import sys
import time


def run_once(argv):
    """(wall, cpu) seconds of one run of argv, cpu = user + system time (output discarded);
    exits on failure."""
    start = time.perf_counter()
    child = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    seconds = time.perf_counter() - start
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode != 0:
        sys.exit(f"time_alternating: '{shlex.join(argv)}' exited {child.returncode}")
    return seconds, usage.ru_utime + usage.ru_stime


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=11, help="rounds measured (default 11)")
    parser.add_argument("--warmup", type=int, default=1, help="rounds run first, not counted")
    parser.add_argument("commands", nargs="+", help="the commands, each one quoted string")
    args = parser.parse_args()
    argvs = [shlex.split(c) for c in args.commands]
    for _ in range(args.warmup):
        for argv in argvs:
            run_once(argv)
    times = [[] for _ in argvs]
    cpus = [[] for _ in argvs]
    for _ in range(args.rounds):
        for k, argv in enumerate(argvs):
            wall, cpu = run_once(argv)
            times[k].append(wall)
            cpus[k].append(cpu)
    print(f"{args.rounds} alternating rounds, wall time in ms: median (min - max), ratio to the "
          "first command (median of the rounds' ratios); CPU time (user + system) in ms: median")
    for k, command in enumerate(args.commands):
        t = times[k]
        ratio = statistics.median(a / b for a, b in zip(t, times[0]))
        print(f"  {1e3 * statistics.median(t):8.1f} ({1e3 * min(t):.1f} - {1e3 * max(t):.1f})"
              f"  x{ratio:.3f}  cpu {1e3 * statistics.median(cpus[k]):7.1f}  {command}")


if __name__ == "__main__":
    main()
