"""Speed of stipple.sample from Python, against the C++ benchmark of the same work.

    PYTHONPATH=build/python python3 python/bench_sample.py [build/stipple_bench]

At 10^6 points: sample() on the ramp of bench/correction_bench.cpp (1024 x 1024,
0.01 + 0.99 x / 1024), table on, no relaxation, one thread, dots not styled
(radius=False), which is what BM_SampleCountCorrectedRamp/1000000 times (plus
the pyramid, the array check and the result array, which it leaves out).
The C++ benchmark runs in the same invocation, before and after, so that both
see the same machine load. Both are CPU times (time.process_time, the
benchmark's cpu_time): on this shared machine wall times follow the other
builds' load. At 10^3 points: the overhead of one call, the wall
time minus the library's own time (stipple._last_core_seconds()), with every
default. Medians of the repetitions.
"""
import json
import statistics
import subprocess
import sys
import time

import numpy as np
import stipple

REPETITIONS = 5


def ramp():
    x = np.arange(1024, dtype=np.float32)
    row = np.float32(0.01) + (np.float32(0.99) * x) / np.float32(1024)
    return np.ascontiguousarray(np.tile(row, (1024, 1)))


def median_seconds(call, repetitions=REPETITIONS):
    times = []
    for _ in range(repetitions):
        start = time.process_time()
        call()
        times.append(time.process_time() - start)
    return statistics.median(times)


def cpp_median_ms(bench):
    out = subprocess.run([bench, "--benchmark_filter=BM_SampleCountCorrectedRamp/1000000$",
                          f"--benchmark_repetitions={REPETITIONS}", "--benchmark_report_aggregates_only=true",
                          "--benchmark_format=json"], capture_output=True, text=True, check=True).stdout
    rows = json.loads(out)["benchmarks"]
    return next(r["cpu_time"] for r in rows if r.get("aggregate_name") == "median")


def main():
    bench = sys.argv[1] if len(sys.argv) > 1 else None
    values = ramp()
    before = cpp_median_ms(bench) if bench else None
    million = median_seconds(lambda: stipple.sample(values, n=10**6, relax=0, threads=1, radius=False))
    after = cpp_median_ms(bench) if bench else None
    print(f"python sample, 10^6 points (table, relax=0, 1 thread, radius=False): median {million * 1e3:.1f} ms CPU")
    if bench:
        cpp = (before + after) / 2
        print(f"C++ BM_SampleCountCorrectedRamp/1000000: median {before:.1f} ms CPU before, {after:.1f} ms after")
        print(f"python / C++: {million * 1e3 / cpp:.3f}")
    full = median_seconds(lambda: stipple.sample(values, n=10**6, threads=1))
    print(f"python sample, 10^6 points, every default but 1 thread (table, relax 5, radius): median {full * 1e3:.1f} ms")
    overheads, walls = [], []
    for _ in range(20):
        start = time.perf_counter()
        stipple.sample(values, n=1000)
        wall = time.perf_counter() - start
        walls.append(wall)
        overheads.append(wall - stipple._last_core_seconds())
    print(f"python sample, 10^3 points, every default: median {statistics.median(walls) * 1e3:.2f} ms a call, "
          f"of which {statistics.median(overheads) * 1e3:.2f} ms outside the library")


if __name__ == "__main__":
    main()
