#!/usr/bin/env python3
"""The deterministic mutation run of `make test` (issue 13, item 2).

Every seed of tests/fuzz/seeds/ is mutated (bit flips, byte changes,
truncations, duplicated, deleted and spliced chunks, huge numbers, NaN and
infinite literals, deep nesting) with a fixed random seed, and each
mutant is run through the real `mdart check` (which parses the scene and
loads its meshes and pictures): a mutated mesh or picture is checked
through the use_*.mdart scene that loads it.  Every run must

  - exit with status 0 or 1 within the time limit (10 s),
  - print no exception name, "raised" or stack trace,
  - on status 1, print at least one line "...: error: ..." and only lines
    that are errors, warnings or their continuation ("  ..."),
  - leave no file behind in its folder (check writes nothing).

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


LOCAL = threading.local()


def work_folder():
    """This thread's folder, holding a copy of every seed."""
    if not hasattr(LOCAL, "work"):
        LOCAL.work = tempfile.mkdtemp(prefix="mdart-mut-")
        WORK_FOLDERS.append(LOCAL.work)
        for f in seed_files():
            shutil.copyfile(os.path.join(SEEDS, f),
                            os.path.join(LOCAL.work, f))
    return LOCAL.work


WORK_FOLDERS = []


def run_one(job):
    """Run one mutant; return (index, verdict, detail, target)."""
    index, mdart, target, scene, data = job
    work = work_folder()
    with open(os.path.join(work, target), "wb") as f:
        f.write(data)
    before = set(os.listdir(work))
    try:
        try:
            p = subprocess.run([mdart, "check", scene], cwd=work,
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
        if after != before:
            return index, "crash", "files left: %s" % sorted(after - before),\
                target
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
        shutil.copyfile(os.path.join(SEEDS, target),
                        os.path.join(work, target))


ALL_SEEDS = []
SEED_NAMES = []


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mdart")
    ap.add_argument("--count", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=13)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--keep", default="build/fuzz-failures")
    a = ap.parse_args()
    mdart = os.path.abspath(a.mdart)
    names = seed_files()
    SEED_NAMES.extend(names)
    started = time.time()
    seeds = {n: open(os.path.join(SEEDS, n), "rb").read() for n in names}
    ALL_SEEDS.extend(seeds.values())
    targets = [n for n in names if scene_for(n, names)]
    rng = random.Random(a.seed)
    jobs = []
    for i in range(a.count):
        target = targets[i % len(targets)]
        jobs.append((i, mdart, target, scene_for(target, names),
                     mutate(target, seeds[target], rng)))
    # The seeds themselves must be accepted.
    jobs += [(a.count + k, mdart, n, scene_for(n, names), seeds[n])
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
