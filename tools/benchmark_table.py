#!/usr/bin/env python3
"""Runs build/bin/ifd_benchmark one case per process (so that peak memory is
the case's own) and prints the performance tables of docs/performance.md in Markdown, with the machine, the command and the date: the
scaling of the default path, the solver comparison, the square Newton and the
direct problem, in that order, each to go under this command in that file.

  tools/benchmark_table.py                 # the scaling table + comparisons
  tools/benchmark_table.py --quick         # n <= 10001 only
  tools/benchmark_table.py --json out.json # also keep the raw results
"""
import argparse
import datetime
import json
import os
import platform
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BINARY = os.path.join(ROOT, "build", "bin", "ifd_benchmark")

SCALING = [61, 101, 1001, 10001, 100001]
COMPARISON_GRIDS = [61, 1001, 10001]
# The element-block Newton (src/solvers/newton_block.h) against the default, and
# the square Newton's other variants, up to the largest grid.
FAST_GRIDS = [61, 1001, 10001, 100001]
FAST = ["newton_block", "newton_block_coarsening_32",
        "newton_block_no_sequencing", "newton_lu_klu"]
FAST_MAX_N = {"newton_lu_klu": 10001}
COMPARISONS = [
    "default", "threads1", "node_blocks", "threads2", "dogleg", "no_sequencing", "sequencing_above_100",
    "coarsening_32",
    "sparse_schur_eigen", "sparse_schur_cxsparse",
    "normal_cholesky_suitesparse", "normal_cholesky_eigen",
    "normal_cholesky_cxsparse", "iterative_schur", "dense_schur", "dense_qr",
]


def run_case(config, n, extra=()):
    pattern = "^StraightRoll/%s/%d/" % (config, n)
    out = subprocess.run(
        [BINARY, "--benchmark_filter=" + pattern, "--benchmark_format=json"] +
        list(extra), capture_output=True, text=True)
    if out.returncode != 0:
        return {"error": ["exit %d" % out.returncode]}
    data = json.loads(out.stdout)
    runs = []
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            return {"error": [b.get("error_message", "error")[:60]]}
        if b.get("aggregate_name") == "median":
            return b
        if b.get("run_type") == "iteration":
            runs.append(b)
    if runs:  # a single repetition has no aggregates
        return runs[0]
    return {"error": ["no result"]}


def run_pair(config, n):
    """The configuration and the default in one process, interleaved."""
    if config == "default":
        r = run_case("default", n)
        return r, r
    pattern = "^StraightRoll/(default|%s)/%d/" % (config, n)
    out = subprocess.run(
        [BINARY, "--benchmark_filter=" + pattern, "--benchmark_format=json",
         "--benchmark_enable_random_interleaving=true"],
        capture_output=True, text=True)
    if out.returncode != 0:
        return {"error": ["exit %d" % out.returncode]}, {}
    found = {}
    for b in json.loads(out.stdout)["benchmarks"]:
        name = b["name"].split("/")[1]
        if b.get("error_occurred"):
            found[name] = {"error": [b.get("error_message", "error")[:60]]}
        elif b.get("aggregate_name") == "median":
            found[name] = b
        elif b.get("run_type") == "iteration" and name not in found:
            found[name] = b  # a single repetition has no aggregates
    return (found.get(config, {"error": ["no result"]}),
            found.get("default", {"error": ["no result"]}))


def machine():
    model = platform.processor()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return "%s, %d cores" % (model, os.cpu_count())


def fmt(value, digits=3):
    return ("%." + str(digits) + "g") % value


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--json")
    args = parser.parse_args()
    if not os.path.exists(BINARY):
        sys.exit("build first: tools/setup.sh && cmake --build build "
                 "--target ifd_benchmark")
    scaling = [n for n in SCALING if not (args.quick and n > 10001)]
    results = {}
    print("Tables for docs/performance.md (sections 2-5).\n")
    print("Machine: %s. Date: %s. Command: `tools/benchmark_table.py%s`. "
          "Medians of 5 runs (3 at n = 10001, 1 at n = 100001), Release, "
          "straight roll, tolerance 1e-10.\n"
          % (machine(), datetime.date.today().isoformat(),
             " --quick" if args.quick else ""))
    print("| n | trims [s] | tentative [s] | coarse levels [s] | periodic "
          "solve [s] | total [s] | Newton iterations | Jacobian / iter [s] | "
          "linear solve / iter [s] | us / element / iter | same, 1 thread | "
          "peak RSS [MB] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for n in scaling:
        r = run_case("default", n)
        results["default/%d" % n] = r
        one = run_case("threads1", n)
        results["threads1/%d" % n] = one
        if "error" in r or "error" in one:
            print("| %d | error: %s |" % (n, r.get("error", one.get("error"))))
            continue
        print("| %d | %s | %s | %s | %s | %s | %d | %s | %s | %.1f | %.1f | %.0f |" % (
            n, fmt(r["trim_s"]), fmt(r["tentative_s"]), fmt(r["sequencing_s"]),
            fmt(r["solve_s"]), fmt(r["total_s"]), r["iterations"],
            fmt(r["jacobian_s_per_iter"]), fmt(r["linear_s_per_iter"]),
            r["us_per_element_iter"], one["us_per_element_iter"],
            r["peak_rss_mb"]))
    base = {n: results.get("default/%d" % n) for n in scaling}
    if 1001 in base and 100001 in base and "error" not in base[100001]:
        one = lambda n: results["threads1/%d" % n]["us_per_element_iter"]
        print("\nus/element/iter at 100001 over 1001: %.2f (2 threads), "
              "%.2f (1 thread)" % (
                  base[100001]["us_per_element_iter"] /
                  base[1001]["us_per_element_iter"],
                  one(100001) / one(1001)))
    print("\nSolver comparison: total time [s], its ratio to the default "
          "configuration measured in the same process (the two interleaved "
          "at random, medians of 5 runs, 3 at n = 10001), Newton "
          "iterations.\n")
    grids = [n for n in COMPARISON_GRIDS if not (args.quick and n > 1001)]
    print("| configuration | " + " | ".join("n = %d" % n for n in grids) + " |")
    print("|---|" + "---|" * len(grids))
    for config in COMPARISONS:
        cells = []
        for n in grids:
            r, b = run_pair(config, n)
            results["%s/%d" % (config, n)] = r
            results["pair-default-for-%s/%d" % (config, n)] = b
            if "error" in r:
                cells.append("n/a (%s)" % " ".join(r["error"])[:40])
            elif not r["converged"]:
                cells.append("not converged")
            else:
                cells.append("%s (%.2fx), %d it" % (
                    fmt(r["total_s"]), r["total_s"] / b["total_s"],
                    r["iterations"]))
        print("| %s | %s |" % (config, " | ".join(cells)))
    fast_grids = [n for n in FAST_GRIDS if not (args.quick and n > 10001)]
    print("\nThe square Newton (one thread): each configuration alone in its "
          "process (its own peak memory) and interleaved with the default in "
          "another (the ratio of total times). Medians of 5 runs (3 at n = "
          "10001, 1 at n = 100001).\n")
    print("| configuration | n | total [s] | vs default | Newton iterations | "
          "coarse levels [s] | Jacobian / iter [s] | linear solve / iter [s] | "
          "us / element / iter | final residual | peak RSS [MB] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for config in FAST:
        for n in fast_grids:
            if n > FAST_MAX_N.get(config, 1 << 30):
                continue
            r = run_case(config, n)
            p, b = run_pair(config, n)
            results["%s/%d" % (config, n)] = r
            results["pair-%s/%d" % (config, n)] = p
            results["pair-default-for-%s/%d" % (config, n)] = b
            if "error" in r:
                print("| %s | %d | n/a (%s) |" % (config, n, " ".join(r["error"])[:40]))
                continue
            ratio = ("%.2fx" % (p["total_s"] / b["total_s"])
                     if "error" not in p and "error" not in b else "n/a")
            print("| %s | %d | %s | %s | %s | %s | %s | %s | %.1f | %.2g | %.0f |" % (
                config, n, fmt(r["total_s"]), ratio,
                "%d" % r["iterations"] if r["converged"] else "not converged",
                fmt(r["sequencing_s"]), fmt(r["jacobian_s_per_iter"]),
                fmt(r["linear_s_per_iter"]), r["us_per_element_iter"],
                r["final_residual"], r["peak_rss_mb"]))
    print("\nDirect problem (aileron doublet from the level trim, 6 s): "
          "element-by-element march against one assembled problem, "
          "interleaved in one process, medians of 5 runs.\n")
    out = subprocess.run(
        [BINARY, "--benchmark_filter=^Direct/", "--benchmark_format=json",
         "--benchmark_enable_random_interleaving=true"],
        capture_output=True, text=True)
    direct = {}
    if out.returncode == 0:
        for b in json.loads(out.stdout)["benchmarks"]:
            if b.get("aggregate_name") == "median":
                _, method, n = b["name"].split("/")[:3]
                direct[(method, int(n))] = b
    print("| n | march [ms] (Newton iterations) | assembled [ms] (Newton "
          "iterations) | assembled / march |")
    print("|---|---|---|---|")
    for n in sorted({n for _, n in direct}):
        m, a = direct.get(("march", n)), direct.get(("assembled", n))
        if m and a:
            print("| %d | %.3g (%d) | %.3g (%d) | %.2f |" % (
                n, m["real_time"], m["newton_iterations"], a["real_time"],
                a["newton_iterations"], a["real_time"] / m["real_time"]))
    results["direct"] = {"%s/%d" % k: v for k, v in direct.items()}
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
