#!/usr/bin/env python3
"""Start-up time of the bfsi executable as whole processes (issue #15): median wall time and peak RSS.

Usage: benchmarks/startup.py [--runs 20] BFSI_EXECUTABLE
Times `bfsi --version`, `bfsi check` of a quasi-steady case and a whole quasi-steady run, each
`--runs` times in a row after one warm-up run, from the top of the source tree."""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time


def measure(command, runs):
    """Median wall time, minimum wall time, median CPU time (user + system, s) and the largest peak
    RSS (MiB) of `runs` runs of `command`."""
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # warm-up
    walls, cpus, rss = [], [], 0.0
    for _ in range(runs):
        pid = os.fork()
        if pid == 0:  # the child execs the command with its output discarded
            null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(null, 1)
            os.dup2(null, 2)
            os.execv(command[0], command)
        start = time.perf_counter()
        _, status, usage = os.wait4(pid, 0)
        walls.append(time.perf_counter() - start)
        if os.waitstatus_to_exitcode(status) != 0:
            sys.exit(f"{' '.join(command)} failed")
        cpus.append(usage.ru_utime + usage.ru_stime)
        rss = max(rss, usage.ru_maxrss / 1024.0)
    return statistics.median(walls), min(walls), statistics.median(cpus), rss


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bfsi")
    parser.add_argument("--runs", type=int, default=20)
    args = parser.parse_args()
    bfsi = os.path.abspath(args.bfsi)
    out = tempfile.mkdtemp(prefix="bfsi_startup_")
    case = "cases/capsule/body_alone.toml"
    commands = {
        "bfsi --version": [bfsi, "--version"],
        f"bfsi check {case}": [bfsi, "check", case],
        f"bfsi -q run {case}": [bfsi, "-q", "run", case, "--out", out, "--force"],
    }
    print("| command | median wall (ms) | min wall (ms) | median CPU (ms) | peak RSS (MiB) |\n|---|---|---|---|---|")
    for name, command in commands.items():
        median, least, cpu, rss = measure(command, args.runs)
        print(f"| `{name}` | {median * 1e3:.1f} | {least * 1e3:.1f} | {cpu * 1e3:.1f} | {rss:.1f} |")


if __name__ == "__main__":
    main()
