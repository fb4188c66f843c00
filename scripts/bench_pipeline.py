#!/usr/bin/env python3
"""The whole command over a size ladder: wall, CPU, peak RSS and --stats stage times.

    scripts/bench_pipeline.py --bin BUILD/hatch [--bin OTHER/hatch ...] [--reps 3]
        [--threads 1,2] [--rows REGEX] [--ladder DIR] [--data DIR]

Runs `hatch MODEL -o X.svg --stats` for every row, thread count and binary, alternating
(row by row, each repetition cycling through the binaries and thread counts), and prints
medians. Wall is measured around the process, CPU (user + system) and peak RSS from its
rusage; the stage columns are --stats "seconds" (wall) and "cpu_seconds" (all threads).
Generated models (midpoint subdivisions) are written to --ladder once.
Where `blender` is installed (never needed to build or test hatch), each repetition of a row without
extra arguments also runs Blender Freestyle drawing outlines only (scripts/freestyle_svg.py) on the
same model, and its row gives wall, CPU and peak RSS, with hatch's two-thread wall and RSS as ratios.
Standard library only.
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
STAGES = ["load", "index", "seed", "topology", "view", "field", "illustrate", "paths"]


def ladder(data, gen):
    """(name, model path, extra args, how to make it if missing)."""
    def sub(src, levels, ext="obj"):
        base = os.path.splitext(os.path.basename(src))[0]
        return os.path.join(gen, f"{base}-x{levels}.{ext}"), (src, levels)
    cow, elephant, fandisk = (os.path.join(data, m) for m in ("cow.off", "elephant.off", "fandisk.off"))
    rows = [("cow 5.8k", cow, [], None)]
    for name, (path, make) in [("elephant x1 22k", sub(elephant, 1)), ("fandisk x1 52k", sub(fandisk, 1)),
                               ("fandisk x2 207k", sub(fandisk, 2)), ("fandisk x3 829k", sub(fandisk, 3)),
                               ("fandisk x3 829k ply", sub(fandisk, 3, "ply")),
                               ("fandisk x3 829k stl", sub(fandisk, 3, "stl"))]:
        rows.append((name, path, [], make))
    x1 = sub(fandisk, 1)
    rows.append(("fandisk x1 52k, 100k particles", x1[0], ["--particles", "100000"], x1[1]))
    rows.append(("fandisk x1 52k, 1M particles", x1[0], ["--particles", "1000000"], x1[1]))
    return rows


def ensure(path, make):
    if make is None or os.path.exists(path):
        return
    os.makedirs(os.path.dirname(path), exist_ok=True)
    src, levels = make
    tmp = path + ".tmp" + os.path.splitext(path)[1]
    subprocess.run([sys.executable, os.path.join(HERE, "subdivide.py"), src, tmp, str(levels)], check=True)
    os.replace(tmp, path)


def run_once(binary, model, extra, threads, out):
    cmd = [binary, model, "-o", out, "--stats", "--threads", str(threads)] + extra
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    stdout = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    if status != 0:
        sys.exit(f"bench: {' '.join(cmd)} failed (status {status})")
    stats = json.loads(stdout)
    return {"wall": wall, "cpu": usage.ru_utime + usage.ru_stime, "rss": usage.ru_maxrss / 1024.0,
            "faces": stats["input"]["faces"], "particles": stats["particles"], **stats["seconds"],
            **{"cpu " + k: v for k, v in stats.get("cpu_seconds", {}).items()}}


def run_freestyle(model, out):
    """Blender Freestyle, outlines only, on MODEL: wall, CPU, peak RSS of the whole process."""
    cmd = ["blender", "-b", "--factory-startup", "-noaudio", "-P", os.path.join(HERE, "freestyle_svg.py"), "--",
           model, out]
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    if status != 0 or not os.path.exists(out):
        sys.exit(f"bench: {' '.join(cmd)} failed (status {status})")
    os.remove(out)
    return {"wall": wall, "cpu": usage.ru_utime + usage.ru_stime, "rss": usage.ru_maxrss / 1024.0}


def print_freestyle(name, runs, hatch):
    """The Freestyle row of NAME and hatch's medians (two threads where run) as fractions of it."""
    med = {k: statistics.median(r[k] for r in runs) for k in runs[0]}
    mine = hatch.get((0, max(t for _, t in hatch)))
    mw = statistics.median(r["wall"] for r in mine)
    mr = statistics.median(r["rss"] for r in mine)
    print(f"{name + ' / Freestyle':32s} {'-':>3s} {'-':>3s} {'':7s} {'':7s} {med['wall']:7.3f} {med['cpu']:7.3f} "
          f"{med['rss']:7.1f}  hatch/Freestyle: wall {mw / med['wall']:.3f}, RSS {mr / med['rss']:.3f}", flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", action="append", required=True)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--rows", default="")
    ap.add_argument("--ladder", required=True)
    ap.add_argument("--data", default=os.path.join(HERE, "..", "..", "shared", "data"))
    a = ap.parse_args()
    rows = [r for r in ladder(os.path.abspath(a.data), a.ladder) if re.search(a.rows, r[0])]
    for _, path, _, make in rows:
        if not os.path.exists(path) and make and not os.path.exists(make[0]):
            sys.exit(f"bench: {make[0]} not found (--data DIR: the folder of cow.off, elephant.off, fandisk.off)")
        ensure(path, make)
    threads = [int(t) for t in a.threads.split(",")]
    print(f"# {os.uname().nodename}, {os.cpu_count()} CPUs, load average at start "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}; medians of {a.reps}, alternating "
          f"{len(a.bin)} binar{'y' if len(a.bin) == 1 else 'ies'} x threads {a.threads}")
    freestyle = shutil.which("blender") is not None
    if not freestyle:
        print("# blender is not installed: the Freestyle peer was not run")
    for i, b in enumerate(a.bin):
        print(f"# bin {i}: {b}")
    head = (f"{'row':32s} {'bin':>3s} {'thr':>3s} {'faces':>7s} {'partic':>7s} {'wall s':>7s} {'cpu s':>7s} "
            f"{'RSS MB':>7s} ")
    print(head + " ".join(f"{s[:7]:>7s}" for s in STAGES) + "  | CPU: " + " ".join(f"{s[:7]:>7s}" for s in STAGES))
    out = os.path.join(tempfile.mkdtemp(prefix="hatch-bench-"), "out.svg")
    for name, path, extra, _ in rows:
        runs, peer = {}, []
        for _ in range(a.reps):
            for t in threads:
                for i, b in enumerate(a.bin):
                    runs.setdefault((i, t), []).append(run_once(b, path, extra, t, out))
            if freestyle and not extra:
                peer.append(run_freestyle(path, out))
        for (i, t), rs in sorted(runs.items(), key=lambda kv: (kv[0][1], kv[0][0])):
            med = {k: statistics.median(r[k] for r in rs) for k in rs[0]}
            cells = " ".join(f"{med.get(s, float('nan')):7.3f}" for s in STAGES) + "  |      " + \
                " ".join(f"{med.get('cpu ' + s, float('nan')):7.3f}" for s in STAGES)
            print(f"{name:32s} {i:3d} {t:3d} {int(med['faces']):7d} {int(med['particles']):7d} {med['wall']:7.3f} "
                  f"{med['cpu']:7.3f} {med['rss']:7.1f} {cells}", flush=True)
        if peer:
            print_freestyle(name, peer, runs)
    print(f"# load average at end {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
