"""Runs in threads against the same runs one after the other (vibwalk.run, GIL released).

    PYTHONPATH=build/python /usr/bin/python3 bench/python/bench_threads.py [ROUNDS] [SECONDS]

Each round times N runs of the default scenario (N = the cores, duration SECONDS, no
output folder) one after the other and then in N threads, alternating which goes first;
prints every round and the median speed-up. Never run it beside another benchmark.
"""

import os
import statistics
import sys
import time
import warnings
from concurrent.futures import ThreadPoolExecutor

import vibwalk

SCENARIO = os.path.join(os.path.dirname(__file__), "..", "..", "models", "scenarios", "default.xml")


def one(amplitude, duration):
    return vibwalk.run(SCENARIO, duration=duration, overrides={"platform.amplitude": amplitude,
                                                              "snapshots.times": ""})


def main():
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    duration = float(sys.argv[2]) if len(sys.argv) > 2 else 5.0
    n = os.cpu_count() or 1
    amps = [0.005 + 0.001 * i for i in range(n)]
    warnings.simplefilter("ignore", UserWarning)
    speedups = []
    for k in range(rounds):
        times = {}
        order = ["serial", "threads"] if k % 2 == 0 else ["threads", "serial"]
        for how in order:
            t = time.perf_counter()
            if how == "serial":
                for a in amps:
                    one(a, duration)
            else:
                with ThreadPoolExecutor(max_workers=n) as pool:
                    list(pool.map(lambda a: one(a, duration), amps))
            times[how] = time.perf_counter() - t
        speedups.append(times["serial"] / times["threads"])
        print(f"round {k + 1}: {n} runs of {duration:g} s: one after the other "
              f"{times['serial']:.2f} s, in {n} threads {times['threads']:.2f} s, "
              f"speed-up {speedups[-1]:.2f}", flush=True)
    print(f"median speed-up {statistics.median(speedups):.2f} on {n} cores "
          f"(load average {os.getloadavg()[0]:.1f})")


if __name__ == "__main__":
    main()
