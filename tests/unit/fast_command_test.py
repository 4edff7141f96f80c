#!/usr/bin/env python3
"""End-to-end checks of `covis fast` (sw/fast/fast_command.cc): exit codes, error messages, CSV and overlay output,
--force, the shared --accel option (and its --backend alias), and software == the FAST accelerator in the PL twin
(through the driver layer) on the same image, with the fallback of a too-wide image.

usage: fast_command_test.py [--twin|--no-twin] COVIS_BINARY [DATA_DIR]
--no-twin: a build without the twin (COVIS_WITH_TWIN=OFF), where --accel sim must be refused with a clear message.
Images are generated here (PNG written with zlib) plus graf1 from DATA_DIR when it exists. Exit 0 = all pass.
"""

import os
import random
import struct
import subprocess
import sys
import tempfile
import zlib

failures = []


def png(path, width, height, pixels, bit_depth=8):
    """Writes a grey PNG; pixels is a flat list of ints (row-major)."""
    raw = bytearray()
    bpp = 2 if bit_depth == 16 else 1
    for y in range(height):
        raw.append(0)
        for x in range(width):
            v = pixels[y * width + x]
            raw += struct.pack(">H", v) if bpp == 2 else bytes([v])

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, 0, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(bytes(raw))))
        f.write(chunk(b"IEND", b""))


def run(covis, *args):
    p = subprocess.run([covis, "fast", *args], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout + p.stderr


def expect(name, cond, detail=""):
    print(("PASS " if cond else "FAIL ") + name + ("" if cond else ": " + detail))
    if not cond:
        failures.append(name)


def expect_error(covis, name, args, needle, code=2):
    rc, out = run(covis, *args)
    expect(name, rc == code and needle in out, "exit %d, output: %s" % (rc, out.strip()))


def read_csv(path):
    with open(path) as f:
        lines = f.read().splitlines()
    return lines


def main():
    argv = sys.argv[1:]
    twin = True
    if argv and argv[0] in ("--twin", "--no-twin"):
        twin = argv.pop(0) == "--twin"
    covis = argv[0]
    data_dir = argv[1] if len(argv) > 1 else ""
    with tempfile.TemporaryDirectory(prefix="covis_fast_cli_") as tmp:
        rng = random.Random(11)
        noise = os.path.join(tmp, "noise.png")
        png(noise, 160, 120, [rng.randrange(256) for _ in range(160 * 120)])
        wide = os.path.join(tmp, "wide.png")
        png(wide, 4100, 8, [rng.randrange(256) for _ in range(4100 * 8)])
        deep = os.path.join(tmp, "deep.png")
        png(deep, 16, 16, [rng.randrange(65536) for _ in range(256)], bit_depth=16)
        text = os.path.join(tmp, "text.png")
        with open(text, "w") as f:
            f.write("this is not an image\n")
        empty = os.path.join(tmp, "empty.png")
        open(empty, "wb").close()

        rc, out = run(covis, "--help")
        expect("help", rc == 0 and "usage: covis fast" in out and "--accel auto|board|sim|off" in out, out)
        expect_error(covis, "missing --image", [], "missing required option --image")
        expect_error(covis, "missing file", ["--image", os.path.join(tmp, "nope.png")], "not found")
        expect_error(covis, "not an image", ["--image", text], "image")
        expect_error(covis, "empty file", ["--image", empty], "image")
        expect_error(covis, "16-bit image", ["--image", deep], "8-bit")
        expect_error(covis, "threshold 256", ["--image", noise, "--threshold", "256"], "0..255")
        expect_error(covis, "threshold not a number", ["--image", noise, "--threshold", "x"], "integer")
        expect_error(covis, "bad backend", ["--image", noise, "--backend", "gpu"], "gpu")
        expect_error(covis, "unknown option", ["--image", noise, "--bogus"], "unknown option --bogus")
        expect_error(covis, "kernel-level backend moved to cosim", ["--image", noise, "--backend", "hls"], "covis cosim")
        expect_error(covis, "--accel and --backend disagree", ["--image", noise, "--accel", "sim", "--backend", "sw"],
                     "disagree")
        rc, out = run(covis, "--image", wide, "--accel", "off")
        expect("too wide is fine in software", rc == 0 and "ran on software" in out, out)
        if twin:
            rc, out = run(covis, "--image", wide, "--accel", "sim")
            expect("too wide for the twin is an error under sim",
                   rc == 1 and "exceeds the IP's limits" in out and "does not fall back" in out, out)
            rc, out = run(covis, "--image", wide, "--accel", "sim", "--on-fault", "fallback")
            expect("too wide for the twin falls back with a warning when set to",
                   rc == 0 and "exceeds the IP's limits" in out and "ran on software" in out, out)
        else:
            for sim_args in (["--accel", "sim"], ["--backend=sim"]):
                expect_error(covis, "twin-less build refuses " + " ".join(sim_args), ["--image", noise, *sim_args],
                             "built without the Verilator twin")
        rc, out = run(covis, "--image", noise)
        expect("auto without a board runs in software and says so", rc == 0 and "FAST ran in software" in out, out)

        csv = {}
        backends = [("off", ["--accel", "off"]), ("sw alias", ["--backend", "sw"])]
        if twin:
            backends += [("sim", ["--accel", "sim"]), ("sim alias", ["--backend=sim"])]
        for name, args in backends:
            path = os.path.join(tmp, "noise_%s.csv" % name.replace(" ", "_"))
            rc, out = run(covis, "--image", noise, "--threshold", "30", *args, "--csv", path)
            expect("noise " + name + " runs", rc == 0 and os.path.exists(path), out)
            if rc == 0:
                lines = read_csv(path)
                csv[name] = lines
                expect("noise %s csv header" % name, lines[0] == "x,y,score", lines[0])
                expect("noise %s count in summary" % name, (" %d corners" % (len(lines) - 1)) in out, out)
                if name.startswith("sim"):
                    expect("noise %s ran on the twin with cycles" % name,
                           "ran on sim" in out and "simulated fabric cycles" in out, out)
        expect("noise has corners", len(csv.get("off", [])) > 10, str(len(csv.get("off", []))))
        for name in ("sw alias", "sim", "sim alias"):
            if name in csv:
                expect("noise off == " + name, csv[name] == csv["off"])

        overlay = os.path.join(tmp, "overlay.png")
        rc, out = run(covis, "--image", noise, "--out", overlay)
        magic = b""
        if os.path.exists(overlay):
            with open(overlay, "rb") as f:
                magic = f.read(8)
        expect("overlay written as PNG", rc == 0 and magic == b"\x89PNG\r\n\x1a\n", out)
        expect_error(covis, "no overwrite without --force", ["--image", noise, "--out", overlay], "--force")
        rc, out = run(covis, "--image", noise, "--out", overlay, "--force")
        expect("overwrite with --force", rc == 0, out)
        expect_error(covis, "existing csv refused", ["--image", noise, "--csv", os.path.join(tmp, "noise_off.csv")],
                     "exists")
        expect_error(covis, "bad overlay extension", ["--image", noise, "--out", os.path.join(tmp, "x.txt")],
                     "extension")
        expect_error(covis, "missing output folder", ["--image", noise, "--csv", os.path.join(tmp, "no", "x.csv")],
                     "does not exist")

        graf = os.path.join(data_dir, "oxford-graf", "graf1.png") if data_dir else ""
        if graf and os.path.exists(graf) and twin:
            a, b = os.path.join(tmp, "g_sw.csv"), os.path.join(tmp, "g_sim.csv")
            rc1, out1 = run(covis, "--image", graf, "--accel", "off", "--csv", a)
            rc2, out2 = run(covis, "--image", graf, "--accel", "sim", "--csv", b)
            expect("graf1 software == twin", rc1 == 0 and rc2 == 0 and "ran on sim" in out2 and
                   read_csv(a) == read_csv(b), out1 + out2)
        elif twin:
            print("SKIP graf1: real data not found under " + (data_dir or "(no data dir given)"))

    print("fast_command_test: %d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
