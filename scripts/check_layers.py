#!/usr/bin/env python3
"""Checks covis's one-way layer arrows: every #include of every source file against the rules of its layer.

    hls/      synthesizable kernels: hls/ and generated headers only; the C++ standard library
    drivers/  devices and drivers: drivers/ and the regtool-generated regs/ headers; the standard library, POSIX
              and Linux headers, libgpiod
    sim/      the Verilator twin, one implementation of the device interface: sim/, drivers/, hls/, regs/, the
              Verilated models, and sw/core/ (images and data paths for the cosimulation tools)
    sw/       the vision library: sw/; drivers/ only through the seam sw/accel/ (and sw/core/error.h, which
              re-exports the error types of the device layer) and in each kernel's accelerated engine
              sw/<k>/<k>_accel_engine.*, which may include its own driver drivers/<k>/; sim/ only in the seam and in
              the tools that exist to drive the twin (sw/cosim/, sw/cli/)
No layer below sw/ includes sw/ (but for sim's use of sw/core), and nothing but sim/, the seam, the twin tools and
tests includes sim/. Exit status 1 with one line per forbidden include; 0 when the tree is clean.

    scripts/check_layers.py [--root DIR]
"""
import argparse
import fnmatch
import os
import re
import sys

STD_HEADERS = set("""
algorithm any array atomic bit bitset cassert cctype cerrno cfloat charconv chrono cinttypes climits cmath
compare complex concepts condition_variable csetjmp csignal cstdarg cstddef cstdint cstdio cstdlib cstring ctime
deque exception execution filesystem fstream functional future initializer_list iomanip ios iosfwd iostream
istream iterator limits list locale map memory memory_resource mutex new numbers numeric optional ostream queue
random ranges ratio regex set shared_mutex source_location span sstream stack stdexcept streambuf string
string_view system_error thread tuple type_traits typeindex typeinfo unordered_map unordered_set utility valarray
variant vector version
""".split())
POSIX_HEADERS = {"fcntl.h", "unistd.h", "poll.h", "errno.h", "signal.h", "setjmp.h", "dirent.h", "pthread.h",
                 "time.h", "string.h", "stdlib.h", "stdio.h", "stdint.h", "gpiod.h"}

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
SOURCE_EXT = (".h", ".hpp", ".cc", ".cpp", ".svh")


# The vendor's HLS headers, which hls/common/hls_compat.h includes under Vitis in place of its own definitions.
VITIS_HEADERS = {"ap_int.h", "ap_fixed.h", "ap_axi_sdata.h", "hls_stream.h", "hls_math.h"}


def std_only(name):
    return name in STD_HEADERS or name in VITIS_HEADERS


def system_ok(name):
    return name in STD_HEADERS or name in POSIX_HEADERS or name.startswith(("sys/", "linux/", "asm/"))


def any_angle(name):
    return True


def engine_includes(path):
    """A kernel's accelerated engine sw/<k>/<k>_accel_engine.*: the vision library, the seam, its own driver."""
    return ("sw/", f"drivers/{path.split('/')[1]}/")


# (files, allowed quoted-include prefixes or a function of the path giving them, angle-include predicate). The first
# rule whose glob matches a file wins.
RULES = [
    # Vitis testbenches compare a kernel with OpenCV, as the vendor's own testbenches do.
    ("hls/*_tb.cc", ("hls/", "regs/", "orb_brief_rom.h"), lambda n: std_only(n) or n.startswith("opencv2/")),
    ("hls/util/testdata/*", None, None),  # deliberately bad input of check_synthesizable.py
    ("hls/*", ("hls/", "regs/", "orb_brief_rom.h"), std_only),
    ("drivers/*", ("drivers/", "regs/"), system_ok),
    ("sim/*", ("sim/", "drivers/", "hls/", "regs/", "sw/core/", "V", "verilated"), any_angle),
    ("sw/accel/*", ("sw/", "drivers/", "sim/device/", "sim/pl/twin_options.h", "sim/pl/pl_twin.h", "regs/"), any_angle),
    ("sw/core/error.h", ("drivers/device/errors.h",), any_angle),
    ("sw/cosim/*", ("sw/", "sim/", "hls/", "regs/"), any_angle),
    ("sw/cli/*", ("sw/", "sim/", "hls/", "regs/"), any_angle),
    ("sw/*/*_accel_engine.*", engine_includes, any_angle),
    ("sw/*", ("sw/",), any_angle),
]


def accel_engine_rule(path):
    """sw/<k>/<k>_accel_engine.*: the kernel's engine on its driver, drivers/<k>/ (and the seam, sw/accel/)."""
    parts = path.split("/")
    if len(parts) == 3 and parts[0] == "sw" and parts[2].startswith(parts[1] + "_accel_engine."):
        return ("sw/", "drivers/" + parts[1] + "/"), any_angle
    return None


def rule_for(path):
    engine = accel_engine_rule(path)
    if engine:
        return engine
    for pattern, quoted, angle in RULES:
        if fnmatch.fnmatch(path, pattern):
            return (quoted(path) if callable(quoted) else quoted), angle
    return None, None


def check_file(root, path):
    quoted, angle = rule_for(path)
    if quoted is None:
        return []
    problems = []
    with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            kind, name = m.groups()
            if kind == '"':
                ok = name.startswith(quoted) or "/" not in name and any(name.startswith(q) for q in quoted)
                # A bare name is a header of the same folder (e.g. "orb_brief_rom.h" generated beside the kernel).
                ok = ok or ("/" not in name and os.path.exists(os.path.join(root, os.path.dirname(path), name)))
            else:
                ok = angle(name)
            if not ok:
                layer = path.split("/")[0]
                problems.append(f"{path}:{number}: {layer}/ may not include {kind}{name}{'>' if kind == '<' else kind}")
    return problems


def sources(root):
    for top in ("hls", "drivers", "sim", "sw"):
        for folder, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if name.endswith(SOURCE_EXT):
                    yield os.path.relpath(os.path.join(folder, name), root).replace(os.sep, "/")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    args = parser.parse_args()
    problems = []
    count = 0
    for path in sources(args.root):
        count += 1
        problems += check_file(args.root, path)
    for p in problems:
        print(p)
    print(f"check_layers: {count} files, {len(problems)} forbidden include(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
