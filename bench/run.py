#!/usr/bin/env python3
"""Run the M-DART bench (`make bench`): time M-DART, POV-Ray and Mitsuba 3
on the scenes of bench/generate.py and check the targets of issue 4.

For every scene: `mdart render SCENE --threads 1` and `--threads 2` (each
the best of --reps runs, fewer for slow runs), with the times of
`--stats FILE.json` when mdart has that option, else the render time of its
closing line and the whole-process wall time; the peak resident memory of
the process (what /usr/bin/time -v calls "Maximum resident set size", here
from wait4); then, where installed, POV-Ray (`povray +WT2`) and Mitsuba 3
(`scalar_rgb`, through its Python API in a subprocess of its own), timed
whole-process.  Prints the tables and PASS/FAIL/SKIP per target, and writes
them to build/bench/results.md and build/bench/results.json.

Exit status: 0 when every M-DART run finished, whatever the targets say;
1 when mdart crashed, failed or timed out on a bench scene; 2 for a bad
command line or a missing binary or scene.
"""

import argparse
import datetime
import json
import os
import platform
import re
import resource
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BENCH = os.path.join(ROOT, "build", "bench")
OUTDIR = os.path.join(BENCH, "out")
DEFAULT_MDART = os.path.join(ROOT, "build", "bin", "release", "mdart")

ORDER = ["disp_1e4", "disp_1e5", "disp_1e6", "bunny", "spheres_1e4"]
COMPARE_RES = (160, 120)       # the acceleration comparison's resolution
SLOW_RUN = 5.0                 # a run longer than this is not repeated

STATS_KEYS = ["parse_seconds", "load_seconds", "build_seconds",
              "mesh_build_seconds", "render_seconds", "write_seconds",
              "total_seconds", "camera_rays", "shadow_rays",
              "secondary_rays", "rays_per_second", "peak_memory_bytes",
              "threads"]

MITSUBA_SCRIPT = r"""
import json, sys, time
t0 = time.perf_counter()
import mitsuba as mi
mi.set_variant('scalar_rgb')
t1 = time.perf_counter()
scene = mi.load_file(sys.argv[1])
t2 = time.perf_counter()
image = mi.render(scene)
t3 = time.perf_counter()
mi.util.write_bitmap(sys.argv[2], image)
t4 = time.perf_counter()
print(json.dumps({"import_seconds": t1 - t0, "load_seconds": t2 - t1,
                  "render_seconds": t3 - t2, "write_seconds": t4 - t3,
                  "version": mi.__version__}))
"""


def log(msg):
    print(msg, flush=True)


# ------------------------------------------------------------ processes

def run_timed(cmd, timeout, cwd=None):
    """Run cmd; return wall seconds, exit code, peak RSS and its output."""
    out = tempfile.TemporaryFile()
    err = tempfile.TemporaryFile()
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=err,
                            stdin=subprocess.DEVNULL, start_new_session=True)
    killed = []

    def kill():
        killed.append(True)
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except OSError:
            pass

    timer = threading.Timer(timeout, kill)
    timer.start()
    try:
        _, status, usage = os.wait4(proc.pid, 0)
    finally:
        timer.cancel()
    wall = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    out.seek(0)
    err.seek(0)
    res = {"cmd": cmd, "wall_seconds": wall, "rc": proc.returncode,
           "timed_out": bool(killed),
           "max_rss_bytes": usage.ru_maxrss * 1024,
           "stdout": out.read().decode("utf-8", "replace"),
           "stderr": err.read().decode("utf-8", "replace")}
    out.close()
    err.close()
    return res


def cpu_seconds():
    """(CPU seconds of the whole machine, of this process and its children)."""
    machine = None
    try:
        with open("/proc/stat", encoding="ascii") as f:
            fields = [int(x) for x in f.readline().split()[1:]]
        # user nice system idle iowait irq softirq steal: all but idle, iowait
        busy = sum(fields[:8]) - fields[3] - fields[4]
        machine = busy / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError):
        pass
    own = 0.0
    for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN):
        u = resource.getrusage(who)
        own += u.ru_utime + u.ru_stime
    return machine, own


def ok(res):
    return res["rc"] == 0 and not res["timed_out"]


def failure_text(res):
    if res["timed_out"]:
        return "timed out"
    tail = res["stderr"].strip().splitlines()[-3:]
    return f"exit {res['rc']}: " + " | ".join(tail)


# ------------------------------------------------------------------ PNG

def read_png(path):
    """(width, height, bytes RGB 8-bit) of a non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, ihdr, palette = 8, [], None, None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            palette = body
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    w, h, depth, ctype, _, _, interlace = ihdr
    if interlace or depth not in (8, 16) or ctype not in (0, 2, 3, 4, 6):
        raise ValueError(f"{path}: unsupported PNG (depth {depth}, type {ctype},"
                         f" interlace {interlace})")
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[ctype]
    bpp = channels * depth // 8
    stride = w * bpp
    raw = zlib.decompress(b"".join(idat))
    rows, prev = [], bytearray(stride)
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if ft == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif ft == 2:
            line = bytearray((a + b) & 255 for a, b in zip(line, prev))
        elif ft == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 255
        elif ft == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pr) & 255
        rows.append(bytes(line))
        prev = line
    px = b"".join(rows)
    if depth == 16:
        px = px[0::2]
    rgb = bytearray()
    if ctype == 2:
        rgb = px
    elif ctype == 6:
        rgb = bytearray(len(px) // 4 * 3)
        rgb[0::3], rgb[1::3], rgb[2::3] = px[0::4], px[1::4], px[2::4]
    elif ctype in (0, 4):
        g = px[0::channels]
        rgb = bytearray(len(g) * 3)
        rgb[0::3] = rgb[1::3] = rgb[2::3] = g
    elif ctype == 3:
        rgb = bytearray()
        for i in px:
            rgb += palette[3 * i:3 * i + 3]
    return w, h, bytes(rgb)


def image_difference(a_path, b_path):
    """Mean absolute difference (0-255) and share of pixels off by > 32."""
    wa, ha, a = read_png(a_path)
    wb, hb, b = read_png(b_path)
    if (wa, ha) != (wb, hb):
        return {"error": f"sizes differ: {wa}x{ha} and {wb}x{hb}"}
    total = sum(abs(x - y) for x, y in zip(a, b))
    off = 0
    for i in range(0, len(a), 3):
        if max(abs(a[i] - b[i]), abs(a[i + 1] - b[i + 1]),
               abs(a[i + 2] - b[i + 2])) > 32:
            off += 1
    return {"mean_abs": total / len(a), "pixels_off": off / (wa * ha)}


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    tokens, pos = [], 0
    while len(tokens) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            while data[pos:pos + 1] not in (b"\n", b""):
                pos += 1
            continue
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        tokens.append(data[start:pos])
    if tokens[0] != b"P6":
        raise ValueError(f"{path}: not a binary PPM")
    w, h = int(tokens[1]), int(tokens[2])
    return w, h, data[pos + 1:pos + 1 + 3 * w * h]


# -------------------------------------------------------------- M-DART

def mdart_features(mdart):
    res = run_timed([mdart, "render", "--help"], 30)
    text = res["stdout"] + res["stderr"]
    feats = {"stats": "--stats" in text, "acceleration": {}}
    for kind in ("bvh", "grid", "none"):
        scene = os.path.join(BENCH, f"disp_1e4-{kind}.mdart")
        r = run_timed([mdart, "check", scene], 60)
        feats["acceleration"][kind] = ok(r)
        if not ok(r):
            line = (r["stderr"].strip().splitlines() or ["?"])[-1]
            # "FILE:L:C: error: what" -> "what", the same for the three files
            feats.setdefault("acceleration_errors", {})[kind] = \
                re.sub(r"^.*?: error: ", "", line)
    v = run_timed([mdart, "--version"], 30)
    feats["version"] = (v["stdout"] + v["stderr"]).strip().splitlines()[0] \
        if ok(v) and (v["stdout"] + v["stderr"]).strip() else "?"
    return feats


SUMMARY = re.compile(r"([0-9]+) camera rays in\s+([0-9.eE+-]+) s on\s+([0-9]+) threads")


def mdart_once(mdart, scene, threads, feats, timeout, extra=(), out_ext=".png",
               tag=""):
    name = os.path.splitext(os.path.basename(scene))[0] + tag
    out = os.path.join(OUTDIR, f"{name}-mdart-t{threads}{out_ext}")
    cmd = [mdart, "render", scene, "-o", out, "--threads", str(threads)]
    stats_file = None
    if feats["stats"]:
        stats_file = os.path.join(OUTDIR, f"{name}-mdart-t{threads}.json")
        if os.path.exists(stats_file):
            os.remove(stats_file)
        cmd += ["--stats", stats_file]
    cmd += list(extra)
    res = run_timed(cmd, timeout, cwd=BENCH)
    res["output"] = out
    res["stats"] = None
    if ok(res) and stats_file:
        try:
            with open(stats_file, encoding="utf-8") as f:
                res["stats"] = json.load(f)
        except (OSError, ValueError) as e:
            res["stats_error"] = str(e)
    m = SUMMARY.search(res["stderr"])
    if m:
        res["summary"] = {"camera_rays": int(m.group(1)),
                          "render_seconds": float(m.group(2)),
                          "threads": int(m.group(3))}
    return res


def mdart_pair(mdart, scene, feats, timeout, extra=()):
    """Two 1-thread renders of scene started together: their render times.

    Nothing is shared between the two processes, so their slow-down against
    a render alone is the machine's (two vCPUs sharing a core or a clock,
    memory bandwidth), not M-DART's: 2 x alone / together is the best
    2-thread speed-up any renderer can reach here."""
    import threading
    runs = [None, None]

    def one(k):
        runs[k] = mdart_once(mdart, scene, 1, feats, timeout, extra=extra,
                             tag=f"-pair{k}")
    workers = [threading.Thread(target=one, args=(k,)) for k in (0, 1)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    if not all(r is not None and ok(r) for r in runs):
        return None
    times = [times_of(r).get("render_seconds") for r in runs]
    return times if all(times) else None


def mdart_best(mdart, scene, threads, feats, reps, timeout):
    """The run with the least wall time of up to reps runs."""
    best = None
    for _ in range(reps):
        r = mdart_once(mdart, scene, threads, feats, timeout)
        if not ok(r):
            return r
        if best is None or r["wall_seconds"] < best["wall_seconds"]:
            best = r
        if r["wall_seconds"] > SLOW_RUN:
            break
    return best


def times_of(run):
    """parse, load, build, render seconds, rays and their source."""
    s = run.get("stats")
    t = {"wall": run["wall_seconds"], "rss": run["max_rss_bytes"]}
    if s:
        for k in STATS_KEYS:
            t[k] = s.get(k)
        rays = sum(s.get(k) or 0 for k in ("camera_rays", "shadow_rays",
                                            "secondary_rays"))
        t["rays"] = rays or None
        if t.get("rays_per_second") is None and rays and s.get("render_seconds"):
            t["rays_per_second"] = rays / s["render_seconds"]
        t["source"] = "stats"
        t["all_stats"] = s
        # The time before rendering that is not the build: whatever mdart
        # counts in parse and load (they may overlap), derived from the total
        # when it has one.
        if s.get("total_seconds") is not None and s.get("render_seconds") is not None:
            t["load_total"] = max(0.0, s["total_seconds"] - s["render_seconds"]
                                  - (s.get("build_seconds") or 0)
                                  - (s.get("write_seconds") or 0))
        else:
            t["load_total"] = (s.get("parse_seconds") or 0) + (s.get("load_seconds") or 0)
    elif run.get("summary"):
        sm = run["summary"]
        t["render_seconds"] = sm["render_seconds"]
        t["camera_rays"] = sm["camera_rays"]
        t["rays"] = sm["camera_rays"]
        t["rays_per_second"] = sm["camera_rays"] / max(sm["render_seconds"], 1e-9)
        t["load_build_seconds"] = run["wall_seconds"] - sm["render_seconds"]
        t["source"] = "summary line (camera rays only)"
    else:
        t["render_seconds"] = run["wall_seconds"]
        t["source"] = "wall time"
    return t


# --------------------------------------------------------------- peers

def find_povray(allow_install):
    path = shutil.which("povray")
    if path or not allow_install:
        return path, None
    if os.geteuid() != 0:
        return None, "povray is not on PATH (install it with apt-get install povray)"
    log("bench: povray is not on PATH: trying apt-get install -y povray (once)")
    cmd = "apt-get install -y -q povray || (apt-get update -q && apt-get install -y -q povray)"
    r = run_timed(["sh", "-c", cmd], 600)
    path = shutil.which("povray")
    if not path:
        return None, "apt-get install povray failed: " + failure_text(r)
    return path, None


def povray_version(povray):
    r = run_timed([povray, "--version"], 30)
    for line in (r["stdout"] + r["stderr"]).splitlines():
        if line.startswith("POV-Ray"):
            return line.strip()
    return "?"


def find_mitsuba(allow_install):
    probe = [sys.executable, "-c", "import mitsuba; print(mitsuba.__version__)"]
    r = run_timed(probe, 120)
    if ok(r):
        return r["stdout"].strip(), None
    if not allow_install:
        return None, "mitsuba is not importable"
    log("bench: mitsuba is not importable: trying pip install mitsuba (once)")
    inst = run_timed([sys.executable, "-m", "pip", "install", "-q", "mitsuba"], 900)
    r = run_timed(probe, 120)
    if ok(r):
        return r["stdout"].strip(), None
    return None, "pip install mitsuba failed: " + failure_text(inst)


POV_TIME = re.compile(r"(Parse|Bounding|Photon|Radiosity|Trace|Render) Time:.*?\(\s*([0-9.]+) seconds\)")


def povray_run(povray, name, reps, timeout):
    out = os.path.join(OUTDIR, f"{name}-povray.png")
    cmd = [povray, f"+I{name}.pov", f"+O{out}", "+W640", "+H480", "-D", "+WT2",
           "-A", "+FN8"]
    best = None
    for _ in range(reps):
        r = run_timed(cmd, timeout, cwd=BENCH)
        if not ok(r) or not os.path.isfile(out):
            r["rc"] = r["rc"] or 1
            return r
        if best is None or r["wall_seconds"] < best["wall_seconds"]:
            best = r
        if r["wall_seconds"] > SLOW_RUN:
            break
    best["output"] = out
    best["phases"] = {k.lower(): float(v) for k, v in POV_TIME.findall(best["stderr"])}
    return best


def mitsuba_run(name, reps, timeout):
    out = os.path.join(OUTDIR, f"{name}-mitsuba.png")
    cmd = [sys.executable, "-c", MITSUBA_SCRIPT, os.path.join(BENCH, f"{name}.xml"), out]
    best = None
    for _ in range(reps):
        r = run_timed(cmd, timeout, cwd=BENCH)
        if not ok(r):
            return r
        if best is None or r["wall_seconds"] < best["wall_seconds"]:
            best = r
        if r["wall_seconds"] > SLOW_RUN:
            break
    best["output"] = out
    try:
        best["phases"] = json.loads(best["stdout"].strip().splitlines()[-1])
    except (ValueError, IndexError):
        best["phases"] = {}
    return best


# ------------------------------------------------------------ reporting

def fmt(x, digits=3, unit=""):
    if x is None:
        return "–"
    if isinstance(x, str):
        return x
    if abs(x) >= 100:
        return f"{x:.0f}{unit}"
    if abs(x) >= 10:
        return f"{x:.1f}{unit}"
    return f"{x:.{digits - 1}f}{unit}" if abs(x) >= 1 else f"{x:.{digits}f}{unit}"


def md_table(header, rows, left=1):
    """A Markdown table; the first `left` columns left-aligned, the rest right."""
    lines = ["| " + " | ".join(header) + " |",
             "|" + "|".join("---" if i < left else "---:" for i in range(len(header))) + "|"]
    for r in rows:
        lines.append("| " + " | ".join(r) + " |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description="M-DART bench: see bench/README.md")
    ap.add_argument("--mdart", default=os.environ.get("MDART", DEFAULT_MDART),
                    help="the mdart binary (default build/bin/release/mdart, or $MDART)")
    ap.add_argument("--reps", type=int, default=3,
                    help="runs per measurement, the best kept (runs over 5 s: one)")
    ap.add_argument("--timeout", type=float, default=300,
                    help="seconds before a run is stopped")
    ap.add_argument("--scenes", default=",".join(ORDER),
                    help="comma-separated subset of " + ",".join(ORDER))
    ap.add_argument("--scaling-spp", type=int, default=32,
                    help="samples per pixel of the renders that measure the 2-thread"
                         " speed-up (long enough to time: 1 spp lasts 0.1-0.3 s)")
    ap.add_argument("--no-peers", action="store_true", help="do not run POV-Ray nor Mitsuba")
    ap.add_argument("--no-install", action="store_true",
                    help="do not try to install POV-Ray or Mitsuba")
    args = ap.parse_args()

    mdart = os.path.abspath(args.mdart)
    if not os.access(mdart, os.X_OK):
        print(f"bench: {mdart} not found: run `make build` first", file=sys.stderr)
        return 2
    manifest_path = os.path.join(BENCH, "scenes.json")
    if not os.path.isfile(manifest_path):
        print("bench: build/bench/scenes.json not found: run bench/generate.py first",
              file=sys.stderr)
        return 2
    with open(manifest_path, encoding="utf-8") as f:
        manifest = json.load(f)
    known = {s["name"]: s for s in manifest["scenes"]}
    wanted = [n.strip() for n in args.scenes.split(",") if n.strip()]
    for n in wanted:
        if n not in ORDER:
            print(f"bench: unknown scene {n}", file=sys.stderr)
            return 2
    if "bunny" in wanted and "bunny" not in known:
        log("bench: the Stanford bunny (../shared/assets/meshes/stanford-bunny.obj)"
            " is absent: its scene is skipped")
    scenes = [known[n] for n in wanted if n in known]
    os.makedirs(OUTDIR, exist_ok=True)
    started = time.time()
    errors = []

    load_start = os.getloadavg()
    cpu_start = cpu_seconds()
    feats = mdart_features(mdart)
    log(f"bench: {feats['version']}; --stats: {'yes' if feats['stats'] else 'no'}"
        f"; acceleration grid/none: "
        + ", ".join(f"{k} {'yes' if v else 'no'}" for k, v in feats["acceleration"].items()))
    if not feats["stats"]:
        log("bench: mdart render has no --stats yet: render time from its closing line"
            " (camera rays only), load + build as wall time minus render time")

    # Baseline memory: the floor and the light, no geometry.
    base = mdart_once(mdart, os.path.join(BENCH, "baseline.mdart"), 2, feats, args.timeout)
    baseline_rss = base["max_rss_bytes"] if ok(base) else None
    if not ok(base):
        errors.append(f"baseline: {failure_text(base)}")

    # M-DART on every scene, 1 and 2 threads.
    results = {}
    for sc in scenes:
        name = sc["name"]
        results[name] = {"scene": sc, "mdart": {}}
        for threads in (1, 2):
            log(f"bench: mdart {name} --threads {threads}")
            r = mdart_best(mdart, os.path.join(BENCH, f"{name}.mdart"), threads,
                           feats, args.reps, args.timeout)
            if not ok(r):
                errors.append(f"mdart {name} --threads {threads}: {failure_text(r)}")
                log(f"bench: FAILED: {errors[-1]}")
                results[name]["mdart"][threads] = {"error": failure_text(r),
                                                   "wall": r["wall_seconds"]}
                continue
            t = times_of(r)
            t["output"] = r["output"]
            results[name]["mdart"][threads] = t
            log(f"bench:   {fmt(t['wall'])} s wall, render {fmt(t.get('render_seconds'))} s,"
                f" {t['rss'] / 2**20:.0f} MiB peak")

    # Scaling: the 2-thread speed-up of the render time, measured on renders
    # of --scaling-spp samples per pixel (at 1 spp a render lasts 0.1-0.3 s and
    # the ratio moves by +-0.15 between runs of one binary).  1 and 2 threads
    # alternate, the fastest render of each kept.
    for sc in scenes:
        name = sc["name"]
        best = {1: None, 2: None}
        for _ in range(max(args.reps, 1)):
            for threads in (1, 2):
                r = mdart_once(mdart, os.path.join(BENCH, f"{name}.mdart"), threads,
                               feats, args.timeout, extra=("--spp", str(args.scaling_spp)))
                if not ok(r):
                    errors.append(f"mdart {name} --threads {threads} --spp"
                                  f" {args.scaling_spp}: {failure_text(r)}")
                    break
                rs = times_of(r).get("render_seconds")
                if rs and (best[threads] is None or rs < best[threads]):
                    best[threads] = rs
        # The machine's own ceiling: two independent 1-thread renders at once.
        pair_best = None
        for _ in range(max(args.reps, 1)):
            pair = mdart_pair(mdart, os.path.join(BENCH, f"{name}.mdart"), feats,
                              args.timeout, extra=("--spp", str(args.scaling_spp)))
            if pair and (pair_best is None or max(pair) < pair_best):
                pair_best = max(pair)
        results[name]["scaling"] = {"spp": args.scaling_spp, "render_1": best[1],
                                    "render_2": best[2], "pair_1": pair_best}
        if best[1] and best[2]:
            log(f"bench: scaling {name} at {args.scaling_spp} spp: {best[1]:.3f} s /"
                f" {best[2]:.3f} s = {best[1] / best[2]:.2f}"
                + (f"; two 1-thread renders at once take {pair_best:.3f} s each:"
                   f" machine ceiling {2 * best[1] / pair_best:.2f}" if pair_best else ""))

    # The peers.
    peers = {"povray": None, "mitsuba": None}
    peer_notes = {}
    if args.no_peers:
        peer_notes["povray"] = peer_notes["mitsuba"] = "not run (--no-peers)"
    else:
        pov, why = find_povray(not args.no_install)
        if pov:
            peers["povray"] = povray_version(pov)
        else:
            peer_notes["povray"] = why or "povray is not on PATH"
        mit, why = find_mitsuba(not args.no_install)
        if mit:
            peers["mitsuba"] = "Mitsuba " + mit + " scalar_rgb"
        else:
            peer_notes["mitsuba"] = why or "mitsuba is not importable"
        for k, v in peer_notes.items():
            log(f"bench: {k}: {v}: it is left out")
        for sc in scenes:
            name = sc["name"]
            if peers["povray"]:
                log(f"bench: povray {name}")
                r = povray_run(pov, name, args.reps, args.timeout)
                results[name]["povray"] = (
                    {"wall": r["wall_seconds"], "rss": r["max_rss_bytes"],
                     "phases": r.get("phases", {}), "output": r["output"]}
                    if ok(r) else {"error": failure_text(r)})
            if peers["mitsuba"]:
                log(f"bench: mitsuba {name}")
                r = mitsuba_run(name, args.reps, args.timeout)
                results[name]["mitsuba"] = (
                    {"wall": r["wall_seconds"], "rss": r["max_rss_bytes"],
                     "phases": r.get("phases", {}), "output": r["output"]}
                    if ok(r) else {"error": failure_text(r)})

    # Do the peers draw the same picture?  (A check of the scene files.)
    for name, res in results.items():
        m2 = res["mdart"].get(2, {})
        for peer in ("povray", "mitsuba"):
            p = res.get(peer)
            if p and "output" in p and "output" in m2:
                try:
                    p["image_difference"] = image_difference(m2["output"], p["output"])
                except (OSError, ValueError, zlib.error) as e:
                    p["image_difference"] = {"error": str(e)}

    # acceleration bvh / grid / none on the small scenes.
    accel = {"resolution": f"{COMPARE_RES[0]}x{COMPARE_RES[1]}", "scenes": {}}
    missing = [k for k in ("grid", "none") if not feats["acceleration"].get(k)]
    if missing or not feats["acceleration"].get("bvh"):
        accel["skipped"] = ("mdart does not read settings { acceleration "
                            + "|".join(missing or ["bvh"]) + " } yet: "
                            + "; ".join(sorted(set(feats.get("acceleration_errors",
                                                             {}).values()))))
        log(f"bench: image comparison skipped: {accel['skipped']}")
    else:
        for name in manifest.get("small", []):
            if name not in known or name not in wanted:
                continue
            images, row = {}, {}
            for kind in ("bvh", "grid", "none"):
                log(f"bench: mdart {name} acceleration {kind} at {accel['resolution']}")
                r = mdart_once(mdart, os.path.join(BENCH, f"{name}-{kind}.mdart"), 2,
                               feats, args.timeout,
                               extra=["--resolution", accel["resolution"]],
                               out_ext=".ppm")
                if not ok(r):
                    errors.append(f"mdart {name}-{kind}: {failure_text(r)}")
                    row[kind] = {"error": failure_text(r)}
                    continue
                images[kind] = read_ppm(r["output"])[2]
                row[kind] = {"wall": r["wall_seconds"],
                             "render_seconds": times_of(r).get("render_seconds")}
            for kind in ("grid", "none"):
                if "bvh" in images and kind in images:
                    a, b = images["bvh"], images[kind]
                    diff = sum(1 for i in range(0, len(a), 3) if a[i:i + 3] != b[i:i + 3])
                    row[kind]["pixels_differing"] = diff
            accel["scenes"][name] = row

    # Targets.
    targets = []

    def target(label, status, detail):
        targets.append({"target": label, "status": status, "detail": detail})

    def m(name, threads):
        return results.get(name, {}).get("mdart", {}).get(threads, {})

    big, small = m("disp_1e6", 2), m("disp_1e4", 2)
    for peer, factor, label in (("mitsuba", 1.0, "end to end 10^6 mesh ≤ Mitsuba 3 (2 threads)"),
                                ("povray", 0.5, "end to end 10^6 mesh ≤ ½ POV-Ray (2 threads)")):
        p = results.get("disp_1e6", {}).get(peer)
        if "wall" not in big:
            target(label, "SKIP", "no M-DART time for disp_1e6")
        elif not p or "wall" not in p:
            target(label, "SKIP", f"{peer} not run: " + (peer_notes.get(peer) or
                                                         (p or {}).get("error", "no result")))
        else:
            ratio = big["wall"] / p["wall"]
            target(label, "PASS" if big["wall"] <= factor * p["wall"] else "FAIL",
                   f"M-DART {big['wall']:.2f} s, {peer} {p['wall']:.2f} s: ratio {ratio:.2f}"
                   f" (target ≤ {factor:g})")
    if big.get("render_seconds") and small.get("render_seconds"):
        g = big["render_seconds"] / small["render_seconds"]
        target("growth: render 10^6 ≤ 2 × render 10^4 (2 threads)",
               "PASS" if g <= 2.0 else "FAIL",
               f"{big['render_seconds']:.3f} s / {small['render_seconds']:.3f} s = {g:.2f}"
               f" (render time from {big['source']})")
    else:
        target("growth: render 10^6 ≤ 2 × render 10^4 (2 threads)", "SKIP", "no render times")
    if big.get("build_seconds") is not None and big["build_seconds"] < 0.001 \
            and (big.get("load_total") or 0) > 0.05:
        # No BVH of 10^6 triangles is built in a millisecond: the mesh's
        # build is counted elsewhere (in the load).
        target("BVH build of 10^6 triangles < 1.0 s (2 threads)", "SKIP",
               f"mdart reports build_seconds {big['build_seconds']:.2g} for 10^6"
               " triangles: the mesh's BVH build is not timed apart from the load"
               f" ({big['load_total']:.2f} s, which holds it)")
    elif big.get("build_seconds") is not None:
        mesh_part = (f" (the mesh's own BVH {big['mesh_build_seconds']:.3f} s)"
                     if big.get("mesh_build_seconds") is not None else "")
        target("BVH build of 10^6 triangles < 1.0 s (2 threads)",
               "PASS" if big["build_seconds"] < 1.0 else "FAIL",
               f"{big['build_seconds']:.3f} s{mesh_part}")
    else:
        target("BVH build of 10^6 triangles < 1.0 s (2 threads)", "SKIP",
               "no build time (mdart render --stats not there yet)")
    speedups, worst, ceilings = [], None, []
    for name in results:
        sc = results[name].get("scaling", {})
        if sc.get("render_1") and sc.get("render_2"):
            s = sc["render_1"] / sc["render_2"]
            speedups.append(f"{name} {s:.2f}")
            worst = s if worst is None else min(worst, s)
            if sc.get("pair_1"):
                ceilings.append(f"{name} {2 * sc['render_1'] / sc['pair_1']:.2f}")
    if worst is None:
        target("2 threads ≥ 1.85 × 1 thread, every scene (render time)", "SKIP", "no times")
    else:
        target("2 threads ≥ 1.85 × 1 thread, every scene (render time)",
               "PASS" if worst >= 1.85 and len(speedups) == len(results) else "FAIL",
               ", ".join(speedups) + f" (renders of {args.scaling_spp} spp, best of"
               f" {max(args.reps, 1)})"
               + ("; the machine's ceiling (2 × one 1-thread render alone / two"
                  " 1-thread renders at once): " + ", ".join(ceilings)
                  if ceilings else ""))
    if "rss" in big:
        tri = results["disp_1e6"]["scene"]["triangles"]
        bpt = big["rss"] / tri
        net = f"; {(big['rss'] - baseline_rss) / tri:.0f} above the process without geometry" \
            if baseline_rss else ""
        target("memory of the 10^6 mesh < 120 bytes/triangle (peak RSS)",
               "PASS" if bpt < 120 else "FAIL",
               f"{big['rss'] / 2**20:.0f} MiB peak: {bpt:.0f} bytes/triangle{net}")
    else:
        target("memory of the 10^6 mesh < 120 bytes/triangle (peak RSS)", "SKIP", "no run")
    if "skipped" in accel:
        target("acceleration none and grid give the bvh image (small scenes)", "SKIP",
               accel["skipped"])
    elif not accel["scenes"]:
        target("acceleration none and grid give the bvh image (small scenes)", "SKIP",
               "no small scene in this run")
    else:
        parts, good = [], True
        for name, row in accel["scenes"].items():
            for kind in ("grid", "none"):
                d = row.get(kind, {}).get("pixels_differing")
                if d is None:
                    good = False
                    parts.append(f"{name} {kind}: no image")
                else:
                    good = good and d == 0
                    parts.append(f"{name} {kind}: {'identical' if d == 0 else f'{d} pixels differ'}")
        target("acceleration none and grid give the bvh image (small scenes)",
               "PASS" if good else "FAIL", f"at {accel['resolution']}: " + "; ".join(parts))

    # Tables.
    rows1 = []
    for name, res in results.items():
        sc = res["scene"]
        a, b = res["mdart"].get(1, {}), res["mdart"].get(2, {})
        prims = f"{sc['triangles']} tri" if sc["triangles"] else f"{sc['primitives']} spheres"
        if "error" in b or "error" in a:
            rows1.append([name, prims] + ["error"] * 12)
            continue
        if b.get("source") == "stats":
            load = b.get("load_total")
            build = b.get("build_seconds")
        else:
            load, build = b.get("load_build_seconds"), None
        scl = res.get("scaling", {})
        sp = scl["render_1"] / scl["render_2"] if scl.get("render_1") and \
            scl.get("render_2") else None
        ceil = 2 * scl["render_1"] / scl["pair_1"] if scl.get("render_1") and \
            scl.get("pair_1") else None
        spw = a["wall"] / b["wall"]
        bpt = b["rss"] / sc["triangles"] if sc["triangles"] else None
        net = (b["rss"] - baseline_rss) / sc["triangles"] \
            if sc["triangles"] and baseline_rss else None
        rows1.append([
            name, prims, fmt(load), fmt(build), fmt(a.get("render_seconds")),
            fmt(b.get("render_seconds")),
            fmt(a["rays_per_second"] / 1e6 if a.get("rays_per_second") else None),
            fmt(b["rays_per_second"] / 1e6 if b.get("rays_per_second") else None),
            fmt(sp, 2) + "×" if sp else "–",
            fmt(ceil, 2) + "×" if ceil else "–", fmt(spw, 2) + "×",
            fmt(b["rss"] / 2**20, 3), fmt(bpt, 3) if bpt else "–",
            fmt(net, 3) if net is not None else "–"])
    load_head = "load s" if feats["stats"] else "load+build s"
    table1 = md_table(["scene", "size", load_head, "build s", "render 1T s", "render 2T s",
                       "Mrays/s 1T", "Mrays/s 2T",
                       f"speed-up render ({args.scaling_spp} spp)",
                       "machine ceiling", "speed-up wall",
                       "peak MiB", "bytes/tri", "net bytes/tri"], rows1)
    rows2 = []
    for name, res in results.items():
        a, b = res["mdart"].get(1, {}), res["mdart"].get(2, {})
        row = [name, fmt(a.get("wall")), fmt(b.get("wall"))]
        for peer in ("povray", "mitsuba"):
            p = res.get(peer)
            if not p:
                row += ["–", "–", "–"]
            elif "error" in p:
                row += ["error", "–", "–"]
            else:
                d = p.get("image_difference", {})
                row += [fmt(p["wall"]),
                        fmt(b["wall"] / p["wall"], 2) if "wall" in b else "–",
                        fmt(d.get("mean_abs"), 2) if "mean_abs" in d else "–"]
        rows2.append(row)
    table2 = md_table(["scene", "M-DART 1T s", "M-DART 2T s", "POV-Ray s", "M-DART/POV-Ray",
                       "Δ image POV", "Mitsuba s", "M-DART/Mitsuba", "Δ image Mitsuba"], rows2)
    table3 = md_table(["target", "status", "measured"],
                      [[t["target"], t["status"], t["detail"]] for t in targets], left=3)

    accel_text = ""
    if accel["scenes"]:
        rows = []
        for name, row in accel["scenes"].items():
            for kind in ("bvh", "grid", "none"):
                r = row.get(kind, {})
                rows.append([name, kind, fmt(r.get("render_seconds")), fmt(r.get("wall")),
                             "reference" if kind == "bvh" else
                             (str(r.get("pixels_differing")) if "pixels_differing" in r
                              else r.get("error", "–"))])
        accel_text = (f"\n\nAcceleration structures at {accel['resolution']}, 2 threads:\n\n"
                      + md_table(["scene", "acceleration", "render s", "wall s",
                                  "pixels differing from bvh"], rows, left=2))

    notes = []
    if not feats["stats"]:
        notes.append("mdart render has no --stats yet: render times come from its closing"
                     " line, Mrays/s count camera rays only, load and build are not"
                     " separated (wall time minus render time).")
    if "skipped" in accel:
        notes.append("Image comparison of the acceleration structures skipped: "
                     + accel["skipped"])
    for k, v in peer_notes.items():
        notes.append(f"{k}: {v}.")
    for name, row in accel["scenes"].items():
        ref = row.get("bvh", {}).get("render_seconds")
        others_t = [row.get(k, {}).get("render_seconds") for k in ("grid", "none")]
        if ref and all(others_t) and all(abs(t - ref) <= 0.15 * ref for t in others_t):
            notes.append(f"{name}: grid and none rendered within 15 % of the time of bvh"
                         f" ({ref:.3f} s; {others_t[0]:.3f} s, {others_t[1]:.3f} s): the"
                         " setting may not change the structure used yet, and then the"
                         " identical images prove nothing.")
    if baseline_rss:
        notes.append(f"The process without geometry (floor and light, 640×480) peaks at"
                     f" {baseline_rss / 2**20:.0f} MiB.")
    # The CPU time other processes took while the bench ran: the machine's
    # busy time less that of the bench and its children.
    cpu_end = cpu_seconds()
    elapsed = time.time() - started
    others = None
    if cpu_start[0] is not None and cpu_end[0] is not None:
        others = max(0.0, (cpu_end[0] - cpu_start[0]) - (cpu_end[1] - cpu_start[1]))
        if others / elapsed > 0.1:
            notes.insert(0, f"The machine was busy: other processes took {others:.0f} CPU"
                         f" seconds during the {elapsed:.0f} s of the bench (on average"
                         f" {others / elapsed:.2f} of the {os.cpu_count()} cores), so the"
                         " 2-thread speed-ups and the absolute times are unreliable; the"
                         " ratios of the second table less so. Run it again on an idle"
                         " machine.")
    load_text = (f"other processes' CPU {others / elapsed:.2f} cores on average"
                 if others is not None else f"load average {load_start[0]:.2f} at the start")
    mach = (f"{platform.node()}, {os.cpu_count()} cores, Python {platform.python_version()},"
            f" {load_text}")
    renderers = [feats["version"]] + [v for v in peers.values() if v]
    report = (f"# M-DART bench, {datetime.datetime.now().strftime('%Y-%m-%d %H:%M')}\n\n"
              f"{mach}; {'; '.join(renderers)}. 640×480, 1 sample per pixel, one point light"
              f" with shadows; best of {args.reps} runs (one for runs over {SLOW_RUN:g} s).\n\n"
              "M-DART (1T, 2T: `--threads 1`, `--threads 2`; peak MiB and bytes/tri: peak"
              " resident memory of the 2-thread process; net: less that of the process"
              " without geometry):\n\n" + table1 +
              "\n\nWhole-process wall time (2 threads for the peers: POV-Ray +WT2, Mitsuba on"
              " every core); ratios: M-DART 2T / peer; Δ image: mean absolute difference of"
              " the peer's PNG from M-DART's, 0–255:\n\n" + table2 + accel_text +
              "\n\nTargets (issue 4):\n\n" + table3 + "\n")
    if notes:
        report += "\nNotes:\n\n" + "".join(f"- {n}\n" for n in notes)
    if errors:
        report += "\nErrors:\n\n" + "".join(f"- {e}\n" for e in errors)
    report += f"\nThe bench took {time.time() - started:.0f} s.\n"
    print()
    print(report)
    with open(os.path.join(BENCH, "results.md"), "w", encoding="utf-8") as f:
        f.write(report)
    with open(os.path.join(BENCH, "results.json"), "w", encoding="utf-8") as f:
        json.dump({"date": datetime.datetime.now().isoformat(timespec="seconds"),
                   "machine": mach, "mdart": feats, "peers": peers,
                   "peer_notes": peer_notes, "reps": args.reps,
                   "load_average_at_start": load_start,
                   "other_processes_cpu_seconds": others,
                   "baseline_rss_bytes": baseline_rss, "scenes": results,
                   "acceleration": accel, "targets": targets, "errors": errors,
                   "seconds": time.time() - started}, f, indent=1, default=str)
    log(f"bench: wrote {os.path.relpath(os.path.join(BENCH, 'results.md'), ROOT)}"
        f" and results.json")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
