#!/usr/bin/env python3
"""The deterministic mutation run of `make test` (issue 13, item 2).

Every seed of tests/fuzz/seeds/ is mutated (bit flips, byte changes,
truncations, duplicated, deleted and spliced chunks, huge numbers, NaN and
infinite literals, deep nesting) with a fixed random seed, and each
mutant is run through the real `mdart check` (which parses the scene and
loads its meshes and pictures): a mutated mesh or picture is checked
through the use_*.mdart scene that loads it.  The files of the renders
go through the commands that read them: a partial render through
`mdart merge` (with the other tile), a render state through
`mdart render --resume` and a radiosity solution through
`mdart render --load-radiosity`, on tiny scenes; their base files (the
state and the solution carry hashes of the scene that only the renderer
computes) are made by the tool when the run starts (make_bases).  Every
run must

  - exit with status 0 or 1 within the time limit (10 s),
  - print no exception name, "raised" or stack trace,
  - on status 1, print at least one line "...: error: ..." and only lines
    that are errors, warnings or their continuation ("  ..."),
  - leave no file behind in its folder (check writes nothing; merge and
    render write their picture only when they exit with 0, and remove
    nothing else than the state file they completed).

usage: mutate.py MDART [--count N] [--seed S] [--jobs J] [--keep DIR]
The figures (inputs tried, rejected cleanly, accepted, crashes, hangs) are
printed; the exit status is 1 if any run failed a rule (the failing
inputs are copied to --keep, default build/fuzz-failures/).
"""
import argparse
import concurrent.futures
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SEEDS = os.path.join(HERE, "seeds")
TIME_LIMIT = 10.0
BAD_WORDS = re.compile(r"raised|exception|_ERROR|Traceback|stack trace|"
                       r"0x[0-9a-f]{6,}|SIGSEGV|Segmentation", re.IGNORECASE)
ERROR_LINE = re.compile(r"^\S.*: error: \S")
OK_LINE = re.compile(r"^(\S.*: (error|warning|note): \S|\s+\S)")

TEXT_KINDS = (".mdart", ".obj", ".mtl", ".ppm")
INTERESTING = [b"1e308", b"-1e308", b"1e999", b"nan", b"NaN", b"inf",
               b"-inf", b"1e-320", b"0", b"-0", b"4294967296",
               b"99999999999999999999", b"2147483647", b"-2147483648",
               b"65535", b"-1", b".", b"..", b"(", b")", b"{", b"}", b"[",
               b"]", b",", b'"', b"/*", b"//", b"\n", b"\x00", b"\xff"]


def mutate_bytes(data, rng):
    """One random mutation of data (bytes): any file kind."""
    n = len(data)
    kind = rng.randrange(9)
    if n == 0:
        return bytes(rng.randrange(256) for _ in range(8))
    if kind == 0:                      # bit flips
        b = bytearray(data)
        for _ in range(rng.randint(1, 4)):
            i = rng.randrange(n)
            b[i] ^= 1 << rng.randrange(8)
        return bytes(b)
    if kind == 1:                      # interesting bytes
        b = bytearray(data)
        for _ in range(rng.randint(1, 3)):
            b[rng.randrange(n)] = rng.choice([0, 1, 0x7F, 0x80, 0xFF, 0xFE])
        return bytes(b)
    if kind == 2:                      # truncation
        return data[:rng.randrange(n)]
    if kind == 3:                      # duplicated chunk
        i = rng.randrange(n)
        j = min(n, i + rng.randint(1, 64))
        k = rng.randrange(n + 1)
        return data[:k] + data[i:j] * rng.randint(1, 8) + data[k:]
    if kind == 4:                      # deleted chunk
        i = rng.randrange(n)
        return data[:i] + data[i + rng.randint(1, 32):]
    if kind == 5:                      # spliced with another seed
        other = rng.choice(ALL_SEEDS)
        i, j = rng.randrange(n + 1), rng.randrange(len(other) + 1)
        return data[:i] + other[j:j + rng.randint(1, 200)] + data[i:]
    if kind == 6:                      # 32-bit field overwritten
        i = rng.randrange(n)
        v = rng.choice([0xFFFFFFFF, 0x7FFFFFFF, 0x80000000, 0, 1, 0xFFFF])
        order = rng.choice(["<", ">"])
        import struct
        return data[:i] + struct.pack(order + "I", v) + data[i + 4:]
    if kind == 7:                      # random bytes inserted
        i = rng.randrange(n + 1)
        return data[:i] + bytes(rng.randrange(256)
                                for _ in range(rng.randint(1, 16))) + data[i:]
    return mutate_text(data, rng)


NUMBER = re.compile(rb"-?\d+(\.\d+)?(e-?\d+)?")


def mutate_text(data, rng):
    """A mutation that keeps the text mostly well-formed."""
    kind = rng.randrange(6)
    numbers = list(NUMBER.finditer(data))
    if kind <= 2 and numbers:          # a number replaced
        m = rng.choice(numbers)
        return data[:m.start()] + rng.choice(INTERESTING) + data[m.end():]
    if kind == 3:                      # a token inserted
        i = rng.randrange(len(data) + 1)
        return data[:i] + rng.choice(INTERESTING) + b" " + data[i:]
    if kind == 4:                      # deep nesting
        depth = rng.choice([50, 500, 5000, 100000])
        i = rng.randrange(len(data) + 1)
        opener = rng.choice([b"(", b"{", b"[", b"-", b"union { ",
                             b"group { ", b"for i in 0 .. 1 { "])
        closer = {b"(": b")", b"{": b"}", b"[": b"]", b"-": b"1",
                  b"union { ": b"}", b"group { ": b"}",
                  b"for i in 0 .. 1 { ": b"}"}[opener]
        body = opener * depth + (b"1" if opener in (b"(", b"[") else b"")
        return data[:i] + body + closer * rng.choice([depth, depth // 2])\
            + data[i:]
    lines = data.split(b"\n")       # a line duplicated, deleted or moved
    if len(lines) > 1:
        i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
        op = rng.randrange(3)
        if op == 0:
            lines.insert(j, lines[i])
        elif op == 1:
            del lines[i]
        else:
            lines[i], lines[j] = lines[j], lines[i]
    return b"\n".join(lines)


def mutate(name, data, rng):
    steps = rng.choice([1, 1, 1, 2, 3])
    for _ in range(steps):
        if name.endswith(TEXT_KINDS) and rng.random() < 0.6:
            data = mutate_text(data, rng)
        else:
            data = mutate_bytes(data, rng)
    return data


def seed_files():
    return sorted(f for f in os.listdir(SEEDS)
                  if os.path.isfile(os.path.join(SEEDS, f)))


def scene_for(name, names):
    """The scene that loads the file name (itself for a scene)."""
    if name.endswith(".mdart"):
        return name
    if name in ("die.obj", "die.mtl"):
        return "use_obj.mdart"
    if name == "inc.mdart":
        return "use_include.mdart"
    use = "use_" + name.replace(".", "_") + ".mdart"
    return use if use in names else None


LIVE_SCENE = b"""// The render of the state base (mutate.py)
settings { resolution 4 3 samples 4000 integrator path max_depth 2 }
camera perspective { position (0, 0, 4) look_at (0, 0, 0) }
sphere { radius 1 material matte { color (0.7, 0.5, 0.3) } }
light point { position (2, 3, 4) }
"""
LIVE_PASSES = "2000"
STATE = "live.pfm.mdstate"
SOLUTION = "live.mdrad"
AFL_ONLY = ("state.mdstate", "radiosity.mdrad")
#  Seeds of the AFL harnesses only: their key and hash are not the tool's
#  (make_bases makes the ones the tool reads).


def command_for(name, names):
    """(arguments of mdart, files it may write on success, file it may
    remove on success) to run the input name, or None."""
    if name.endswith(".mdpart"):
        parts = ([name] if name == "part_region.mdpart"
                 else ["part_top.mdpart", "part_bottom.mdpart"])
        return ["merge"] + parts + ["-o", "merged.pfm"], {"merged.pfm"}, \
            set()
    if name == STATE:
        return ["render", "live.mdart", "-o", "live.pfm", "--passes",
                LIVE_PASSES, "--resume", "-q", "--threads", "1"], \
            {"live.pfm"}, {STATE}
    if name == SOLUTION:
        return ["render", "radiosity.mdart", "--load-radiosity", SOLUTION,
                "-o", "rad.pfm", "-q", "--threads", "1"], {"rad.pfm"}, set()
    if name in AFL_ONLY:
        return None
    scene = scene_for(name, names)
    return (["check", scene], set(), set()) if scene else None


def make_bases(mdart):
    """The state file and the radiosity solution the tool accepts, made by
    the tool itself, with deterministic contents: {name: bytes}."""
    import signal
    import struct
    bases = {"live.mdart": LIVE_SCENE}
    with tempfile.TemporaryDirectory(prefix="mdart-mut-base-") as tmp:
        with open(os.path.join(tmp, "live.mdart"), "wb") as f:
            f.write(LIVE_SCENE)
        # An interrupted render leaves its state; its key is all we keep.
        p = subprocess.Popen([mdart, "render", "live.mdart", "-o", "live.pfm",
                              "--passes", LIVE_PASSES, "--checkpoint", "0.01",
                              "-q", "--threads", "1"], cwd=tmp,
                             stdin=subprocess.DEVNULL,
                             stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        state = os.path.join(tmp, STATE)
        limit = time.time() + 60
        while not os.path.exists(state) and time.time() < limit \
                and p.poll() is None:
            time.sleep(0.02)
        p.send_signal(signal.SIGINT)
        p.wait()
        if not os.path.exists(state):
            sys.exit("mutate: no state file from the interrupted render of"
                     " live.mdart (exit status %d): cannot make the base of"
                     " the state mutations" % p.returncode)
        with open(state, "rb") as f:
            data = f.read()
        head = 14 + 64 + 1                    # magic line, key line
        w, h, per_pass = struct.unpack("<3I", data[head:head + 12])
        passes = int(LIVE_PASSES) - 2         # two passes left to render
        body = struct.pack("<3I", w, h, per_pass)
        body += struct.pack("<3d", 0.5, 0.0, 0.001)
        body += struct.pack("<%dI" % (w * h), *[passes] * (w * h))
        weight = float(passes * per_pass)
        for i in range(w * h):
            c = 0.1 + 0.05 * (i % 7)
            body += struct.pack("<8d", c * weight, c * weight, c * weight,
                                c * weight, c * weight, c * weight, weight,
                                0.01 * weight)
        bases[STATE] = data[:head] + body
        subprocess.run([mdart, "render", os.path.join(SEEDS,
                                                      "radiosity.mdart"),
                        "-q", "-o", os.path.join(tmp, "r.pfm"),
                        "--save-radiosity", os.path.join(tmp, SOLUTION)],
                       check=True, stdin=subprocess.DEVNULL,
                       capture_output=True)
        with open(os.path.join(tmp, SOLUTION), "rb") as f:
            data = f.read()
        # the solve's time (after the magic line, the hash, the patch
        # count and 6 values) set to 0: the same base every run
        at = 19 + 8 + 8 + 6 * 8
        bases[SOLUTION] = data[:at] + struct.pack("<d", 0.0) + data[at + 8:]
    return bases


BASES = {}


LOCAL = threading.local()


def work_folder():
    """This thread's folder, holding a copy of every seed."""
    if not hasattr(LOCAL, "work"):
        LOCAL.work = tempfile.mkdtemp(prefix="mdart-mut-")
        WORK_FOLDERS.append(LOCAL.work)
        for f in seed_files():
            shutil.copyfile(os.path.join(SEEDS, f),
                            os.path.join(LOCAL.work, f))
        for f, data in BASES.items():
            with open(os.path.join(LOCAL.work, f), "wb") as out:
                out.write(data)
    return LOCAL.work


WORK_FOLDERS = []


def run_one(job):
    """Run one mutant; return (index, verdict, detail, target)."""
    index, mdart, target, (arguments, outputs, removable), data = job
    work = work_folder()
    with open(os.path.join(work, target), "wb") as f:
        f.write(data)
    before = set(os.listdir(work))
    try:
        try:
            p = subprocess.run([mdart] + arguments, cwd=work,
                               stdin=subprocess.DEVNULL,
                               capture_output=True, timeout=TIME_LIMIT)
        except subprocess.TimeoutExpired:
            return index, "hang", "no exit within %g s" % TIME_LIMIT, target
        err = p.stderr.decode("utf-8", "replace")
        out = p.stdout.decode("utf-8", "replace")
        after = set(os.listdir(work))
        if p.returncode not in (0, 1):
            return index, "crash", "exit status %d: %s" % (
                p.returncode, err.strip()[-300:]), target
        if BAD_WORDS.search(err) or BAD_WORDS.search(out):
            return index, "crash", "exception text: " + err.strip()[-300:], \
                target
        if p.returncode != 0:
            outputs, removable = set(), set()
        if not after - before <= outputs or not before - after <= removable:
            return index, "crash", "files left: %s, removed: %s" % (
                sorted(after - before - outputs),
                sorted(before - after - removable)), target
        if p.returncode == 1:
            lines = [l for l in err.split("\n") if l.strip()]
            if not any(ERROR_LINE.match(l) for l in lines):
                return index, "crash", "no 'FILE:...: error:' line: " + \
                    err.strip()[-300:], target
            bad = [l for l in lines if not OK_LINE.match(l)]
            if bad:
                return index, "crash", "stray line: " + bad[0][:200], target
            return index, "rejected", "", target
        return index, "accepted", "", target
    finally:
        for f in set(os.listdir(work)) - set(SEED_NAMES):
            path = os.path.join(work, f)
            if os.path.isdir(path):
                shutil.rmtree(path, ignore_errors=True)
            else:
                os.remove(path)
        for f in set(SEED_NAMES) - set(os.listdir(work)):
            # a file the tool removed (a completed state)
            with open(os.path.join(work, f), "wb") as out:
                out.write(ALL_FILES[f])
        with open(os.path.join(work, target), "wb") as out:
            out.write(ALL_FILES[target])


ALL_SEEDS = []
SEED_NAMES = []
ALL_FILES = {}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mdart")
    ap.add_argument("--count", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=13)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--keep", default="build/fuzz-failures")
    a = ap.parse_args()
    mdart = os.path.abspath(a.mdart)
    started = time.time()
    BASES.update(make_bases(mdart))
    names = sorted(seed_files() + list(BASES))
    SEED_NAMES.extend(names)
    seeds = {n: open(os.path.join(SEEDS, n), "rb").read()
             for n in seed_files()}
    seeds.update(BASES)
    ALL_FILES.update(seeds)
    ALL_SEEDS.extend(seeds.values())
    targets = [n for n in names if command_for(n, names)]
    rng = random.Random(a.seed)
    jobs = []
    for i in range(a.count):
        target = targets[i % len(targets)]
        jobs.append((i, mdart, target, command_for(target, names),
                     mutate(target, seeds[target], rng)))
    # The seeds themselves must be accepted.
    jobs += [(a.count + k, mdart, n, command_for(n, names), seeds[n])
             for k, n in enumerate(targets)]
    counts = {"accepted": 0, "rejected": 0, "crash": 0, "hang": 0}
    failures = []
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        for index, verdict, detail, target in pool.map(run_one, jobs):
            counts[verdict] += 1
            if index >= a.count and verdict != "accepted":
                verdict = "seed rejected"
            if verdict not in ("accepted", "rejected"):
                failures.append((index, verdict, detail, target))
    for w in WORK_FOLDERS:
        shutil.rmtree(w, ignore_errors=True)
    for index, verdict, detail, target in failures[:20]:
        print("mutate: input %d (%s): %s: %s" % (index, target, verdict,
                                                 detail))
        os.makedirs(a.keep, exist_ok=True)
        with open(os.path.join(a.keep, "%d_%s" % (index, target)), "wb") as f:
            f.write(jobs[index][4])
    print("mutate: %d inputs tried (%d seeds), %d rejected cleanly, "
          "%d accepted, %d crashes, %d hangs (%.0f s)"
          % (len(jobs), len(targets), counts["rejected"], counts["accepted"],
             counts["crash"], counts["hang"], time.time() - started))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
