#!/usr/bin/env python3
"""Assembles the board bundle of an armhf covis build (scripts/deploy --bundle calls it).

The bundle is one folder a Zynq-7000 board's Debian (or PYNQ / PetaLinux) system runs covis from:
  bin/covis                  the armhf binary
  lib/                       every shared library it needs from the armhf tree it was linked against, but the C
                             library's own (libc, libm, ld-linux: the board's loader must match them)
  covis                      launcher: runs bin/covis with lib/ first on the library path
  covis-pl.dtbo              the device-tree overlay (hw/top/deploy/covis-pl.dtso, compiled)
  firmware/                  the bitstream slot: covis_pl.bit.bin when given, else a note on how to make it
  covis-pl-load              loads the drivers and applies the overlay (programs the bitstream)
  covis-pl.service           systemd unit running covis-pl-load at boot
  install.sh                 installs the bundle into a root (/ on the board, or a folder)
  README.md                  what the board needs
  SHA256SUMS                 of every file above
"""
import argparse
import hashlib
import os
import re
import shutil
import stat
import subprocess
import sys

# The C library's parts: they come with the board's loader and must not be mixed with another copy.
SYSTEM_LIBS = re.compile(r"^(libc|libm|libdl|libpthread|librt|libresolv|libutil|ld-linux-armhf)\.so")
LIB_DIRS = ["lib/arm-linux-gnueabihf", "usr/lib/arm-linux-gnueabihf", "lib", "usr/lib",
            "usr/lib/arm-linux-gnueabihf/blas", "usr/lib/arm-linux-gnueabihf/lapack"]


class BundleError(Exception):
    pass


def needed(readelf, path):
    out = subprocess.run([readelf, "-d", path], capture_output=True, text=True, check=True).stdout
    return re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out)


def library_closure(readelf, sysroot, binary):
    """Every shared library `binary` needs, transitively, as {soname: real path in the sysroot}."""
    found, todo = {}, [binary]
    while todo:
        for name in needed(readelf, todo.pop()):
            if name in found:
                continue
            path = next((os.path.join(sysroot, d, name) for d in LIB_DIRS
                         if os.path.exists(os.path.join(sysroot, d, name))), None)
            if path is None:
                raise BundleError(f"{name} (needed by the covis binary) is not in the armhf tree {sysroot}")
            found[name] = os.path.realpath(path)
            todo.append(found[name])
    return found


LAUNCHER = """#!/bin/sh
# covis from this bundle: its own libraries first, the board's C library.
here=$(dirname "$(readlink -f "$0")")
LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" exec "$here/bin/covis" "$@"
"""

SERVICE = """[Unit]
Description=covis programmable logic: bitstream, UIO and DMA buffer nodes
After=systemd-modules-load.service

[Service]
Type=oneshot
RemainAfterExit=yes
ExecStart={dest}/covis-pl-load

[Install]
WantedBy=multi-user.target
"""

INSTALL = """#!/bin/sh
# Installs this bundle into ROOT (default /): the bundle into ROOT{dest}, the overlay (and the bitstream when the
# bundle has one) into ROOT/lib/firmware, the systemd unit into ROOT/etc/systemd/system, and /usr/local/bin/covis.
#   install.sh [ROOT]
set -eu
here=$(dirname "$(readlink -f "$0")")
root=${{1:-/}}
dest="$root{dest}"
mkdir -p "$dest" "$root/lib/firmware" "$root/etc/systemd/system" "$root/usr/local/bin"
cp -a "$here/." "$dest/"
cp "$here/covis-pl.dtbo" "$root/lib/firmware/covis-pl.dtbo"
if [ -f "$here/firmware/covis_pl.bit.bin" ]; then cp "$here/firmware/covis_pl.bit.bin" "$root/lib/firmware/"; fi
cp "$here/covis-pl.service" "$root/etc/systemd/system/covis-pl.service"
ln -sf "{dest}/covis" "$root/usr/local/bin/covis"
if [ "$root" = / ] && command -v systemctl >/dev/null 2>&1 && [ -f /lib/firmware/covis_pl.bit.bin ]; then
  systemctl daemon-reload && systemctl enable covis-pl.service
fi
echo "covis installed in $dest"
"""

README = """# covis board bundle

covis {version} for a Zynq-7000 board with an xc7z020 (PYNQ-Z2, Zybo Z7-20, ZedBoard class): armhf (ARMv7-A,
Cortex-A9, NEON, hard float), built by `scripts/deploy --bundle`.

    sudo ./install.sh          # into /opt/covis, /lib/firmware, /etc/systemd/system, /usr/local/bin/covis
    covis info                 # lists the PL's accelerators, or says none is present
    sudo /opt/covis/covis-pl-load   # or: systemctl start covis-pl (once the bitstream is in /lib/firmware)

Without the PL (no bitstream loaded, or a kernel without the drivers below) every command runs in software under
`--accel auto`, and `--accel board` is an error naming the missing device.

## What the board's kernel needs

Debian's own armhf kernel (linux-image-armmp) does not have these, so the board runs a vendor (Xilinx / PYNQ) or
custom kernel with:
- the Zynq FPGA manager and an FPGA region (`CONFIG_FPGA_MGR_ZYNQ_FPGA`, `CONFIG_FPGA_REGION`, `CONFIG_OF_FPGA_REGION`);
- device-tree overlays through configfs (`CONFIG_OF_OVERLAY` and the configfs overlay interface, as in the Xilinx
  and PYNQ kernels);
- `CONFIG_UIO_PDRV_GENIRQ` (module, loaded with `of_id=generic-uio`);
- the u-dma-buf module (github.com/ikwzm/udmabuf) for the DMA buffers;
- the Zynq clock driver that honours the overlay's FCLK0 rate (150 MHz).

## The bitstream

`firmware/covis_pl.bit.bin` is the bitstream in the FPGA manager's .bit.bin form, made by Vivado from
hw/top/deploy/covis_bd.tcl (`write_cfgmem` at its end). {bitstream_note}

## Libraries

`lib/` holds every shared library the binary needs from the Debian bookworm armhf tree it was linked against, but
the C library's own: the board's glibc must be 2.36 (bookworm) or newer. On a Debian bookworm armhf board the same
libraries come from the armhf packages of `scripts/cross` (libopencv-dev, libpcl-dev, libceres-dev, liboctomap-dev,
libgpiod-dev and what they pull in; their runtime packages suffice), and `bin/covis` then runs without `lib/`.
"""


def write(path, text, executable=False):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    if executable:
        os.chmod(path, os.stat(path).st_mode | stat.S_IXUSR | stat.S_IXGRP | stat.S_IXOTH)


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def make_bundle(args):
    if not os.access(args.binary, os.X_OK):
        raise BundleError(f"--binary {args.binary} is not an executable file")
    if not os.path.isdir(os.path.join(args.sysroot, "usr/lib/arm-linux-gnueabihf")):
        raise BundleError(f"--sysroot {args.sysroot} is not an armhf tree")
    if not os.path.isfile(args.pl_load):
        raise BundleError(f"--pl-load {args.pl_load} not found")
    if args.bitstream and not os.path.isfile(args.bitstream):
        raise BundleError(f"--bitstream {args.bitstream} not found")
    out = os.path.abspath(args.out)
    if os.path.exists(out) and not os.path.isfile(os.path.join(out, "SHA256SUMS")):
        if os.listdir(out):
            raise BundleError(f"--out {args.out} exists and is not a covis bundle; choose another folder")
    staging = out + ".partial-" + str(os.getpid())
    shutil.rmtree(staging, ignore_errors=True)
    os.makedirs(os.path.join(staging, "bin"))
    os.makedirs(os.path.join(staging, "lib"))
    os.makedirs(os.path.join(staging, "firmware"))
    shutil.copy2(args.binary, os.path.join(staging, "bin", "covis"))
    libs = library_closure(args.readelf, args.sysroot, args.binary)
    bundled = {n: p for n, p in libs.items() if not SYSTEM_LIBS.match(n)}
    for name, path in sorted(bundled.items()):
        shutil.copy2(path, os.path.join(staging, "lib", name))
    subprocess.run([args.dtc, "-@", "-q", "-I", "dts", "-O", "dtb", "-o", os.path.join(staging, "covis-pl.dtbo"),
                    args.overlay], check=True)
    if args.bitstream:
        shutil.copy2(args.bitstream, os.path.join(staging, "firmware", "covis_pl.bit.bin"))
        note = "This bundle holds it."
    else:
        note = ("This bundle was made without one (no Vivado here): put it in firmware/ before install.sh, or into "
                "/lib/firmware on the board.")
        write(os.path.join(staging, "firmware", "README"), "Put covis_pl.bit.bin here (README.md, 'The bitstream').\n")
    write(os.path.join(staging, "covis"), LAUNCHER, executable=True)
    shutil.copy2(args.pl_load, os.path.join(staging, "covis-pl-load"))
    write(os.path.join(staging, "covis-pl.service"), SERVICE.format(dest=args.dest))
    write(os.path.join(staging, "install.sh"), INSTALL.format(dest=args.dest), executable=True)
    write(os.path.join(staging, "README.md"), README.format(version=args.version, bitstream_note=note))
    sums = []
    for folder, _, files in os.walk(staging):
        for name in files:
            path = os.path.join(folder, name)
            sums.append(f"{sha256(path)}  {os.path.relpath(path, staging)}\n")
    write(os.path.join(staging, "SHA256SUMS"), "".join(sorted(sums, key=lambda line: line[66:])))
    # Complete: put it in place of the old bundle.
    if os.path.exists(out):
        shutil.rmtree(out)
    os.rename(staging, out)
    size = sum(os.path.getsize(os.path.join(f, n)) for f, _, ns in os.walk(out) for n in ns)
    print(f"bundle {args.out}: covis + {len(bundled)} libraries, {size / 1e6:.0f} MB"
          f"{', bitstream included' if args.bitstream else ', no bitstream'}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", required=True, help="the armhf covis")
    parser.add_argument("--sysroot", required=True, help="the armhf tree it was linked against")
    parser.add_argument("--overlay", required=True, help="hw/top/deploy/covis-pl.dtso")
    parser.add_argument("--pl-load", required=True, help="hw/top/deploy/covis-pl-load")
    parser.add_argument("--out", required=True, help="bundle folder (replaced when it holds a bundle)")
    parser.add_argument("--bitstream", help="covis_pl.bit.bin, when there is one")
    parser.add_argument("--dest", default="/opt/covis", help="where install.sh puts it on the board")
    parser.add_argument("--version", default="", help="shown in README.md")
    parser.add_argument("--readelf", default="arm-linux-gnueabihf-readelf")
    parser.add_argument("--dtc", default="dtc")
    args = parser.parse_args()
    try:
        make_bundle(args)
    except (BundleError, subprocess.CalledProcessError, OSError) as e:
        print(f"scripts/bundle.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
