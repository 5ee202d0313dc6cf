#!/usr/bin/env python3
"""Summarise a sphdem_core_bench JSON file (--benchmark_format=json with
--benchmark_repetitions=R) as the Markdown table of docs/performance.md.

Takes the minimum wall time over the repetitions (the least-disturbed run on a
shared machine) and gives ns per particle and the speed-up over Serial; also the
minimum process CPU time, whose ratio Serial / backend is the parallel
efficiency (1 = no work added by going parallel), which a loaded machine does
not distort the way it distorts wall time. Kernel rows use thread CPU time.
Usage: summarize.py run.json [more.json ...]   (minimum over all files)
"""
import collections
import json
import sys

times = collections.defaultdict(list)
cpu = collections.defaultdict(list)
info = {}
for path in sys.argv[1:]:
    data = json.load(open(path))
    ctx = data["context"]
    print(f"<!-- {path}: {ctx.get('date')} cpus={ctx.get('num_cpus')} load_avg={ctx.get('load_avg')} -->")
    for b in data["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b["time_unit"]]
        times[b["run_name"]].append(b["real_time"] * scale)
        cpu[b["run_name"]].append(b["cpu_time"] * scale)
        info[b["run_name"]] = b

kern = sorted(k for k in times if k.startswith("kernel_"))
if kern:
    print("| kernel (3D) | value ns/eval | grad_factor ns/eval |\n| --- | --- | --- |")
    for k in kern:
        if k.startswith("kernel_value/"):
            name = k.split("/", 1)[1]
            g = "kernel_grad/" + name
            per = lambda key: min(cpu[key]) * 1e6 / 4096
            print(f"| {name} | {per(k):.2f} | {per(g):.2f} |" if g in times else f"| {name} | {per(k):.2f} | |")

rows = collections.OrderedDict()
for name in times:
    parts = name.split("/")
    if parts[0] not in ("grid_build", "density_sweep"):
        continue
    what, backend = parts[0], parts[1]
    n = int(parts[2].split(":")[1])
    shuffled = parts[3].split(":")[1] == "1"
    rows[(what, n, shuffled, backend)] = name


def best(what, n, shuffled, backend, table=times):
    name = rows.get((what, n, shuffled, backend))
    return None if name is None else min(table[name])


print("\n| step | n | ids | backend | wall ms (min) | ns/particle | speed-up vs serial | CPU ms (min) | CPU efficiency | mean neighbours |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for what in ("grid_build", "density_sweep"):
    for n in sorted({k[1] for k in rows}):
        for shuffled in (False, True):
            ref = best(what, n, shuffled, "serial")
            ref_cpu = best(what, n, shuffled, "serial", cpu)
            for backend in ("serial", "tbb", "thrust-tbb"):
                t = best(what, n, shuffled, backend)
                if t is None:
                    continue
                b = info[rows[(what, n, shuffled, backend)]]
                npart = b.get("n") or (97336 if n == 100000 else n)
                nb = b.get("neighbours")
                sp = f"{ref / t:.2f}" if ref else ""
                c = best(what, n, shuffled, backend, cpu)
                eff = f"{ref_cpu / c:.2f}" if ref_cpu else ""
                nbs = f"{nb:.1f}" if nb else ""
                print(f"| {what} | {n:.0e} | {'shuffled' if shuffled else 'lattice'} | {backend} | {t:.2f} | "
                      f"{t * 1e6 / npart:.1f} | {sp} | {c:.1f} | {eff} | {nbs} |")
