#!/usr/bin/env python3
"""A mutation fuzzer for hw/util/regtool.py, the one parser of covis written in Python (libFuzzer does not apply
and Debian bookworm packages no atheris). It starts from the real register descriptions hw/ip/*/data/*.regs.json,
mutates them structurally (values replaced by other JSON types, huge / negative / hex-string numbers, keys dropped,
duplicated or renamed, list items repeated or removed) and byte-wise (bit flips, cut, inserted and repeated bytes),
and runs regtool's main() on every mutant with all its outputs. The contract: exit status 0, or regtool's own
error (DescError, status 2, one line on stderr); a traceback is a finding, and its input is saved under --artifacts.
The run is reproducible: --seed and the number of executions (or the time budget) fix it."""

import argparse
import contextlib
import copy
import glob
import io
import json
import os
import random
import sys
import tempfile
import time
import traceback

ODD_VALUES = [None, True, False, 0, -1, 1, 2**31, 2**32, 2**32 - 1, 2**64, -2**63, 1.5, float("1e308"), "", "0x",
              "0xFFFFFFFF", "0x100000000", "-0x1", "1e3", "${NOPE}", "${", "x" * 300, "\u00e9", [], {}, [1, 2], {"a": 1}]


def mutate_value(value, rng, depth=0):
    """A structurally mutated copy of a JSON value."""
    if depth > 12 or rng.random() < 0.15:
        return copy.deepcopy(rng.choice(ODD_VALUES))
    if isinstance(value, dict) and value:
        out = dict(value)
        key = rng.choice(list(out))
        action = rng.randrange(5)
        if action == 0:
            del out[key]
        elif action == 1:
            out[key + rng.choice(["_", "x", ""])] = copy.deepcopy(out[key])
        elif action == 2:
            out[rng.choice(["name", "width", "dir", "reset", "offset", "bits", "lsb", "value", "default", "fields",
                            "access", "doc", "params", "constants"])] = copy.deepcopy(rng.choice(ODD_VALUES))
        else:
            out[key] = mutate_value(out[key], rng, depth + 1)
        return out
    if isinstance(value, list) and value:
        out = list(value)
        i = rng.randrange(len(out))
        action = rng.randrange(4)
        if action == 0:
            del out[i]
        elif action == 1:
            out.insert(rng.randrange(len(out) + 1), copy.deepcopy(out[i]))
        else:
            out[i] = mutate_value(out[i], rng, depth + 1)
        return out
    if isinstance(value, bool):
        return not value
    if isinstance(value, int):
        return rng.choice([value + 1, value - 1, -value, value * 2**rng.randrange(1, 40), value ^ (1 << rng.randrange(33)),
                           hex(value), str(value)])
    if isinstance(value, str):
        if value and rng.random() < 0.5:
            i = rng.randrange(len(value))
            return value[:i] + rng.choice(["", "_", "A", "0", "$", "{", "-", " ", "${WIDTH}"]) + value[i + 1:]
        return rng.choice([value.upper(), value + value, value[::-1], "${" + value + "}"])
    return copy.deepcopy(rng.choice(ODD_VALUES))


def mutate_bytes(data, rng):
    data = bytearray(data)
    for _ in range(rng.randrange(1, 5)):
        if not data:
            break
        i = rng.randrange(len(data))
        action = rng.randrange(4)
        if action == 0:
            data[i] ^= 1 << rng.randrange(8)
        elif action == 1:
            del data[i:i + rng.randrange(1, 16)]
        elif action == 2:
            data[i:i] = bytes(rng.choice(b'{}[]",:0123456789-eE.xn\\ ') for _ in range(rng.randrange(1, 6)))
        else:
            data[i:i] = data[i:i + rng.randrange(1, 64)]
    return bytes(data)


def mutant(seeds, rng):
    name, raw = rng.choice(seeds)
    if rng.random() < 0.75:
        obj = json.loads(raw)
        for _ in range(rng.randrange(1, 4)):
            obj = mutate_value(obj, rng)
        text = json.dumps(obj, indent=rng.choice([None, 2])).encode()
        return name, mutate_bytes(text, rng) if rng.random() < 0.1 else text
    return name, mutate_bytes(raw, rng)


def run_regtool(regtool, path, out_dir):
    """regtool's exit status on `path`; raises whatever regtool raises other than SystemExit."""
    sink = io.StringIO()
    with contextlib.redirect_stdout(sink), contextlib.redirect_stderr(sink):
        try:
            return regtool.main([path, "--sv-out", out_dir, "--header-out", out_dir, "--print-map"]), sink.getvalue()
        except SystemExit as e:
            return e.code, sink.getvalue()


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--source", default=os.environ.get("COVIS_SOURCE_DIR", "."), help="the covis source tree")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--runs", type=int, default=0, help="executions (0: until --seconds)")
    ap.add_argument("--seconds", type=float, default=30.0, help="time budget when --runs is 0")
    ap.add_argument("--artifacts", default=".", help="folder for the inputs of findings")
    args = ap.parse_args()

    sys.path.insert(0, os.path.join(args.source, "hw", "util"))
    import regtool  # noqa: E402 (the tool under test, from the given tree)

    seeds = [(os.path.basename(p), open(p, "rb").read())
             for p in sorted(glob.glob(os.path.join(args.source, "hw", "ip", "*", "data", "*.regs.json")))]
    if not seeds:
        print("regtool_fuzz: no hw/ip/*/data/*.regs.json under " + args.source, file=sys.stderr)
        return 1
    rng = random.Random(args.seed)
    statuses = {}
    start = time.monotonic()
    runs = 0
    with tempfile.TemporaryDirectory(prefix="covis-regtool-fuzz-") as tmp:
        path = os.path.join(tmp, "desc.regs.json")
        out_dir = os.path.join(tmp, "out")
        for name, raw in seeds:  # the real descriptions must generate cleanly
            with open(path, "wb") as f:
                f.write(raw)
            status, output = run_regtool(regtool, path, out_dir)
            if status != 0:
                print(f"regtool_fuzz: the real description {name} fails: {output}", file=sys.stderr)
                return 1
        while (runs < args.runs) if args.runs else (time.monotonic() - start < args.seconds):
            name, data = mutant(seeds, rng)
            with open(path, "wb") as f:
                f.write(data)
            runs += 1
            try:
                status, output = run_regtool(regtool, path, out_dir)
            except Exception:  # noqa: BLE001 (any escape is the finding)
                os.makedirs(args.artifacts, exist_ok=True)
                saved = os.path.join(args.artifacts, f"regtool-crash-{args.seed}-{runs}.json")
                with open(saved, "wb") as f:
                    f.write(data)
                print(f"regtool_fuzz: traceback on a mutant of {name} (run {runs}, saved as {saved}):", file=sys.stderr)
                traceback.print_exc()
                return 1
            if status not in (0, 2) or (status == 2 and not output.startswith("regtool: ")):
                print(f"regtool_fuzz: exit status {status} / output {output!r} on a mutant of {name}", file=sys.stderr)
                return 1
            statuses[status] = statuses.get(status, 0) + 1
    elapsed = time.monotonic() - start
    print(f"regtool_fuzz: {runs} executions in {elapsed:.1f} s (seed {args.seed}): {statuses.get(0, 0)} generated, "
          f"{statuses.get(2, 0)} refused with DescError, no traceback")
    return 0


if __name__ == "__main__":
    sys.exit(main())
