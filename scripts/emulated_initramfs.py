#!/usr/bin/env python3
"""Writes the initramfs that boots Debian's armmp kernel on QEMU's vexpress-a9 into an ext4 root on virtio.

Debian's armhf kernel has virtio-mmio, virtio-blk and ext4 as modules, and its own initramfs is made by a
maintainer script that cannot run in an unconfigured (extracted) armhf tree. This one holds busybox (static, from
the tree), those modules in dependency order (read from each module's .modinfo, as depmod would), and an /init
that loads them, mounts the disk that carries ROOT_MARKER and switches to the given program.

    emulated_initramfs.py --root TREE --kernel-release 6.1.0-N-armmp --init /covis-check --out initrd.gz
"""
import argparse
import gzip
import io
import os
import re
import stat
import sys

MODULES = ["virtio_mmio", "virtio_blk", "crc32c_generic", "ext4"]
ROOT_MARKER = ".covis-emulated-root"

INIT = """#!/bin/sh
# covis's emulated board: load the disk drivers, mount the root that carries the marker, start {init}.
/bin/busybox --install -s /bin
mkdir -p /proc /sys /dev /newroot
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
for m in {modules}; do
  insmod /modules/$m.ko || echo "initramfs: insmod $m failed"
done
root=""
tries=0
while [ -z "$root" ] && [ $tries -lt 60 ]; do
  for d in /dev/vda /dev/vdb /dev/vdc /dev/vdd; do
    [ -b $d ] || continue
    if mount -t ext4 -o ro $d /newroot 2>/dev/null; then
      if [ -f /newroot/{marker} ]; then root=$d; break; fi
      umount /newroot
    fi
  done
  [ -n "$root" ] || {{ sleep 1; tries=$((tries + 1)); }}
done
if [ -z "$root" ]; then
  echo "initramfs: no disk with /{marker} after 60 s"
  echo o > /proc/sysrq-trigger
fi
mount -o remount,rw /newroot
echo "$root" > /newroot/run-root-device
umount /proc /sys
mount --move /dev /newroot/dev
exec switch_root /newroot {init}
"""


def modinfo_depends(path):
    data = open(path, "rb").read()
    m = re.search(rb"\x00depends=([^\x00]*)\x00", data)
    if not m:
        return []
    return [d.replace("-", "_") for d in m.group(1).decode().split(",") if d]


def module_order(root, release, wanted):
    base = os.path.join(root, "lib/modules", release, "kernel")
    if not os.path.isdir(base):
        raise SystemExit(f"emulated_initramfs.py: {base} not found (is linux-image-armmp in the tree?)")
    index = {}
    for folder, _, files in os.walk(base):
        for name in files:
            if name.endswith(".ko"):
                index[name[:-3].replace("-", "_")] = os.path.join(folder, name)
    order = []

    def visit(name):
        if name in order:
            return
        if name not in index:
            raise SystemExit(f"emulated_initramfs.py: module {name} not in {base}")
        for dep in modinfo_depends(index[name]):
            visit(dep)
        order.append(name)

    for name in wanted:
        visit(name)
    return [(name, index[name]) for name in order]


class NewcArchive:
    """The cpio 'newc' format the kernel unpacks an initramfs from."""

    def __init__(self):
        self.out = io.BytesIO()
        self.ino = 1

    def _entry(self, name, mode, data=b"", target=None):
        body = target.encode() if target is not None else data
        header = "070701" + "".join(f"{v:08x}" for v in [
            self.ino, mode, 0, 0, 1, 0, len(body), 0, 0, 0, 0, len(name) + 1, 0])
        self.ino += 1
        self.out.write(header.encode() + name.encode() + b"\0")
        self.out.write(b"\0" * ((4 - self.out.tell() % 4) % 4))
        self.out.write(body)
        self.out.write(b"\0" * ((4 - self.out.tell() % 4) % 4))

    def folder(self, name):
        self._entry(name, stat.S_IFDIR | 0o755)

    def file(self, name, data, executable=False):
        self._entry(name, stat.S_IFREG | (0o755 if executable else 0o644), data)

    def link(self, name, target):
        self._entry(name, stat.S_IFLNK | 0o777, target=target)

    def finish(self):
        self._entry("TRAILER!!!", 0)
        return self.out.getvalue()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--root", required=True, help="the extracted armhf Debian tree (busybox-static, linux-image-armmp)")
    parser.add_argument("--kernel-release", required=True)
    parser.add_argument("--init", required=True, help="program in the root to switch to")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    busybox = os.path.join(args.root, "bin/busybox")
    if not os.path.isfile(busybox):
        raise SystemExit(f"emulated_initramfs.py: {busybox} not found (busybox-static in the tree)")
    modules = module_order(args.root, args.kernel_release, MODULES)
    cpio = NewcArchive()
    for folder in ["bin", "modules", "proc", "sys", "dev", "newroot"]:
        cpio.folder(folder)
    cpio.file("bin/busybox", open(busybox, "rb").read(), executable=True)
    cpio.link("bin/sh", "busybox")
    for name, path in modules:
        cpio.file(f"modules/{name}.ko", open(path, "rb").read())
    cpio.file("init", INIT.format(init=args.init, modules=" ".join(n for n, _ in modules), marker=ROOT_MARKER).encode(),
              executable=True)
    with open(args.out, "wb") as f:
        f.write(gzip.compress(cpio.finish(), 6))
    print(f"initramfs {args.out}: busybox, modules {' '.join(n for n, _ in modules)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
