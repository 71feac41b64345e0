#!/usr/bin/env bash
# Runs every benchmark and prints the tables of docs/performance.md (Markdown).
# Usage: bench/run.sh [BUILD_DIR] > results.md
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build}
T=$(mktemp -d)
for b in bench_kernels bench_newton bench_runs; do
  "$B/bench/$b" --benchmark_format=json --benchmark_out="$T/$b.json" --benchmark_out_format=json > /dev/null 2> "$T/$b.err" || {
    cat "$T/$b.err" >&2; exit 1; }
done
/usr/bin/python3 - "$T" <<'PY'
import json, sys, platform, subprocess
d = sys.argv[1]
def load(n):
    return json.load(open(f"{d}/{n}.json"))
k, n, r = load("bench_kernels"), load("bench_newton"), load("bench_runs")
cpu = subprocess.run(["sh", "-c", "lscpu | sed -n 's/^Model name: *//p' | head -1"], capture_output=True, text=True).stdout.strip()
print(f"Machine: {cpu}, {k['context']['num_cpus']} CPUs at {k['context']['mhz_per_cpu']} MHz (reported), "
      f"{platform.system()} {platform.release()}; library build type {k['context'].get('library_build_type', '?')}.\n")
print("| kernel | time per call | per element |\n|---|---|---|")
for b in k["benchmarks"]:
    if "ns_per_element" in b:
        print(f"| {b['name']} | {b['real_time']/1e3:.1f} µs | {b['ns_per_element']*1e9:.1f} ns |")
for b in k["benchmarks"]:
    if "ns_per_element" not in b:
        print(f"| {b['name']} {b.get('label','')} | {b['real_time']:.1f} {b['time_unit']} | |")
print("\n| Newton iteration | elements | unknowns | nnz(A) | nnz(L+U) | time | per 1000 elements |\n|---|---|---|---|---|---|---|")
for b in n["benchmarks"]:
    if b["name"].startswith("BM_Linear"):
        continue
    if "elements" in b:
        print(f"| {b['name'].split('/')[0]} | {int(b['elements'])} | {int(b.get('unknowns', 0)) or ''} | {int(b.get('nnz_A', 0)) or ''} | "
              f"{int(b.get('nnz_LU', 0)) or ''} | {b['real_time']:.0f} µs | {b['us_per_1000_elements']*1e6:.0f} µs |")
    else:
        print(f"| {b['name']} | | | | | {b['real_time']:.1f} µs | |")
print("\n| linear solver (one solve / one numeric factorization) | model | elements | unknowns | solver | factor entries | time |\n|---|---|---|---|---|---|---|")
for b in n["benchmarks"]:
    if b["name"].startswith("BM_Linear"):
        name, el, kind, model = b["name"].split("/")[:4]
        print(f"| {name} | {('spaghetti (sliding beam)', 'cantilever (BeamGE2D)')[int(model)]} | {el} | {int(b['unknowns'])} | "
              f"{('KLU', 'bordered blocks')[int(kind)]} | {int(b['nnz_LU'])} | {b['real_time']:.1f} µs |")
print("\n| run | solver time | steps | Newton/step | Jacobian updates | µs/step |\n|---|---|---|---|---|---|")
for b in r["benchmarks"]:
    if "steps" not in b and not b.get("error_occurred"):
        continue  # not a run of steps (the topology event below)
    if b.get("error_occurred"):
        print(f"| {b['name']} | ERROR: {b.get('error_message')} | | | | |")
        continue
    label = f" ({b['label']})" if b.get("label") else ""
    print(f"| {b['name'].replace('/iterations:1','').replace('/iterations:3','').replace('/manual_time','')}{label} | "
          f"{b['real_time']:.1f} ms | {int(b['steps'])} | {b['newton_per_step']:.2f} | {int(b['jacobians'])} | {b['us_per_step']:.1f} |")
ev = [b for b in r["benchmarks"] if "adapt_ms" in b]
if ev:
    print("\n| topology event | elements | restart projects (T-34a) | violation removed | adapt | restart | one step | event in steps |\n|---|---|---|---|---|---|---|---|")
    for b in ev:
        proj = "yes" if b["name"].split("/")[2] == "1" else "no"
        print(f"| {b['name'].split('/')[0]} | {int(b['elements'])} | {proj} | {b['projected_m']:.2g} m | {b['adapt_ms']:.1f} ms | {b['restart_ms']:.1f} ms | "
              f"{b['step_ms']:.2f} ms | {b['event_in_steps']:.1f} |")
sp = [b for b in r["benchmarks"] if b["name"].startswith("BM_SpaghettiTimePerStep")]
if len(sp) >= 2:
    import math
    x = [math.log(b["elements"]) for b in sp]; y = [math.log(b["us_per_step"]) for b in sp]
    m = sum(x)/len(x); my = sum(y)/len(y)
    slope = sum((a-m)*(c-my) for a, c in zip(x, y)) / sum((a-m)**2 for a in x)
    print(f"\nFitted exponent of time per step against element count ({int(sp[0]['elements'])}..{int(sp[-1]['elements'])}): {slope:.3f}")
rod = {b["name"].split("/")[0] + "/" + b["name"].split("/")[1]: b for b in r["benchmarks"] if "AxialRod" in b["name"]}
for nn in ("8", "256", "4096"):
    s, g = rod.get(f"BM_AxialRodSBF/{nn}"), rod.get(f"BM_AxialRodGEBT/{nn}")
    if s and g:
        print(f"SBF/GEBT solver-time ratio, axial rod n = {nn}: {s['real_time']/g['real_time']:.2f} "
              f"(Newton/step {s['newton_per_step']:.2f} vs {g['newton_per_step']:.2f})")
PY
rm -rf "$T"

echo; echo "== How fast a kept iteration matrix goes stale (docs/performance.md, Session 17) =="
"$B/bench/matrix_drift" models/paper/axially_moving_beam.xml v0=0
"$B/bench/matrix_drift" models/benchmarks/axially_moving_beam_gebt.xml
