#!/usr/bin/env python3
"""Engine throughput against LIGGGHTS, one run of each on this machine: data/reference/bench.json.

    python3 data/reference/make_bench.py [--build build] [--work out/bench] [--no-scaling]

Runs, --repeat times in turn, `conepen bench` (the reference scene of
data/scenes/bench_reference.toml, 1 and 2 threads, from one settled bed) and
tests/liggghts/bench_liggghts.sh (the same scene in the Debian LIGGGHTS 3.8 on one rank), so
that both engines see the same load on a shared machine, and writes the medians of their
particle-steps per second, the ratio of the medians, the median of the paired 2-thread
speed-ups (`conepen bench` also runs one push in alternating 1- and 2-thread segments) and
conepen's bytes per grain, and the figures of `conepen bench --scaling` (the wall time per
particle-step at 1e4, 1e5 and 1e6 grains on 1 and 2 threads) into
data/reference/bench.json, the `bench` object of every study report. Run it on an otherwise
idle machine: the figures are absolute.
"""

import argparse
import json
import pathlib
import re
import statistics
import subprocess
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def run(cmd):
    print("+", " ".join(cmd), flush=True)
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    sys.stdout.write(out.stdout)
    if out.returncode != 0:
        sys.exit(f"{cmd[0]} exited {out.returncode}")
    return out.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--work", default=str(ROOT / "out" / "bench"))
    ap.add_argument("--repeat", type=int, default=3,
                    help="runs of each engine, in turn; medians are kept")
    ap.add_argument("--no-scaling", dest="scaling", action="store_false",
                    help="skip `conepen bench --scaling` (about 4 minutes)")
    a = ap.parse_args()
    work = pathlib.Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    conepen = str(pathlib.Path(a.build) / "conepen")

    samples = {1: [], 2: []}
    paired = []  # the paired speed-up of each `conepen bench` (its alternating segments)
    pair_ratios = []  # the ratio of every pair of neighbouring segments, over all runs
    lig_samples = []
    sizes = {}
    (work / "liggghts").mkdir(parents=True, exist_ok=True)
    for _ in range(max(1, a.repeat)):
        text = run([conepen, "bench", "--bed-cache", str(work / "beds")])
        for t, r in re.findall(
                r"threads (\d+): \d+ steps in [0-9.]+ s = ([0-9.e+]+) particle-steps/s", text):
            samples.setdefault(int(t), []).append(float(r))
        sizes.update({int(t): float(b)
                      for t, b in re.findall(r"threads (\d+):.*?; (\d+) bytes/grain", text)})
        m = re.search(r"paired speed-up ([0-9.]+)x "
                      r"\((\d+) pairs: ([0-9.]+) to ([0-9.]+), median ([0-9.]+)\)",
                      text)
        if not m:
            sys.exit("could not read the paired speed-up from conepen bench")
        paired.append(float(m.group(1)))
        pair_ratios.append([float(m.group(3)), float(m.group(5)), float(m.group(4))])
        lig = run([str(ROOT / "tests" / "liggghts" / "bench_liggghts.sh"), a.build,
                   str(work / "liggghts"), "1"])
        m = re.search(r"LIGGGHTS penetration: .* = ([0-9.e+]+) particle-steps/s", lig)
        if not m:
            sys.exit("could not read the LIGGGHTS throughput")
        lig_samples.append(float(m.group(1)))
    if not samples[1] or not samples[2]:
        sys.exit("could not read the 1- and 2-thread throughputs from conepen bench")
    scaling = {}
    if a.scaling:
        # Wall time per particle-step at about 1e4, 1e5 and 1e6 grains (tiles of the reference
        # bed), one and two threads in turn on the same tiled bed.
        text = run([conepen, "bench", "--scaling", "--sizes", "1e4", "1e5", "1e6", "--steps",
                    "300", "--bed-cache", str(work / "beds")])
        for n, t, cost in re.findall(r"N = +(\d+) .*?, (\d) thread\(s\): [0-9.]+ s, ([0-9.e+-]+) s "
                                     r"per particle-step", text):
            scaling.setdefault(n, {})[f"s_per_particle_step_{t}t"] = float(cost)
        sizes_n = sorted(scaling, key=int)
        if len(sizes_n) < 2:
            sys.exit("could not read conepen bench --scaling")
        small, large = sizes_n[0], sizes_n[-1]
        scaling = {
            "grains": [int(n) for n in sizes_n],
            "s_per_particle_step_1t": [scaling[n]["s_per_particle_step_1t"] for n in sizes_n],
            "s_per_particle_step_2t": [scaling[n]["s_per_particle_step_2t"] for n in sizes_n],
            "speedup_2t": [scaling[n]["s_per_particle_step_1t"]
                           / scaling[n]["s_per_particle_step_2t"] for n in sizes_n],
            # Per-thread cost at the largest size over that at the smallest (goal: <= 1.15).
            "cost_ratio_1t_largest_over_smallest":
                scaling[large]["s_per_particle_step_1t"] / scaling[small]["s_per_particle_step_1t"],
            "steps": 300,
        }
    rates = {t: statistics.median(v) for t, v in samples.items() if v}
    lig_rate = statistics.median(lig_samples)
    bench = {
        "particle_steps_per_s_1t": rates[1],
        "particle_steps_per_s_2t": rates[2],
        "liggghts_particle_steps_per_s": lig_rate,
        "bytes_per_grain": sizes.get(1),
        "ratio_1t_vs_liggghts": rates[1] / lig_rate,
        "samples_1t": samples[1],
        "samples_2t": samples[2],
        "samples_liggghts": lig_samples,
        "speedup_2t": rates[2] / rates[1],
        # One push in alternating 2000-step segments on 1 and 2 threads (cmd_bench.cpp,
        # paired_speedup): the estimate that the machine's drift from one push to the next
        # does not move. Per run: the summed rates' ratio; [lowest, median, highest] of its
        # neighbouring segment pairs.
        "speedup_2t_paired": statistics.median(paired),
        "samples_speedup_2t_paired": paired,
        "segment_pair_ratios": pair_ratios,
        "scaling": scaling,
        "scene": "data/scenes/bench_reference.toml",
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        # The command as run: its --repeat decides how many samples the medians are of.
        "command": "python3 data/reference/make_bench.py"
                   + ("" if a.repeat == 3 else f" --repeat {a.repeat}")
                   + ("" if a.scaling else " --no-scaling"),
    }
    (HERE / "bench.json").write_text(json.dumps(bench, indent=1) + "\n")
    print(f"conepen 1 thread {rates[1]:.3g}, 2 threads {rates[2]:.3g} ({rates[2] / rates[1]:.2f}x; "
          f"paired {statistics.median(paired):.2f}x); "
          f"LIGGGHTS {lig_rate:.3g}; ratio {rates[1] / lig_rate:.2f}x; {sizes.get(1)} bytes/grain")


if __name__ == "__main__":
    main()
