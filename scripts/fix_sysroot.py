#!/usr/bin/env python3
"""Makes an extracted armhf Debian tree usable as a cross-compilation sysroot (scripts/cross).

An extracted tree (mmdebstrap --variant=extract) ran no maintainer scripts, and some of its files name host paths:
  * absolute symbolic links (/usr/... ) would resolve on the build machine: they become relative to the tree;
  * the alternatives for BLAS and LAPACK (libblas.so.3, liblapack.so.3) were never made: they are linked to the
    reference implementations the tree holds;
  * a few CMake package files (flann, zstd, Ceres, ...) list libraries by absolute path in their link interfaces:
    those paths are re-rooted at ${CMAKE_SYSROOT}.

    scripts/fix_sysroot.py TREE
"""
import os
import re
import sys

MULTIARCH = "usr/lib/arm-linux-gnueabihf"
LINK_PATH = re.compile(r'(["; ])/usr/lib/arm-linux-gnueabihf/')


def relative_symlinks(tree):
    fixed = 0
    for folder, dirs, files in os.walk(tree):
        for name in dirs + files:
            path = os.path.join(folder, name)
            if not os.path.islink(path):
                continue
            target = os.readlink(path)
            if not target.startswith("/"):
                continue
            new = os.path.relpath(os.path.join(tree, target.lstrip("/")), folder)
            os.unlink(path)
            os.symlink(new, path)
            fixed += 1
    return fixed


def blas_lapack_alternatives(tree):
    made = 0
    for lib in ("blas", "lapack"):
        for soname in (f"lib{lib}.so.3", f"lib{lib}.so"):
            impl = os.path.join(tree, MULTIARCH, lib, soname)
            link = os.path.join(tree, MULTIARCH, soname)
            if os.path.exists(impl) and not os.path.lexists(link):
                os.symlink(os.path.join(lib, soname), link)
                made += 1
    return made


def reroot_cmake_link_paths(tree):
    fixed = 0
    roots = ["usr/lib/cmake", os.path.join(MULTIARCH, "cmake"), "usr/share/cmake"]
    for root in roots:
        for folder, _, files in os.walk(os.path.join(tree, root)):
            for name in files:
                if not name.endswith(".cmake"):
                    continue
                path = os.path.join(folder, name)
                with open(path, encoding="utf-8", errors="surrogateescape") as f:
                    lines = f.readlines()
                changed = False
                for i, line in enumerate(lines):
                    if "LINK_INTERFACE_LIBRARIES" in line or "INTERFACE_LINK_LIBRARIES" in line:
                        new = LINK_PATH.sub(r"\1${CMAKE_SYSROOT}/usr/lib/arm-linux-gnueabihf/", line)
                        if new != line:
                            lines[i] = new
                            changed = True
                if changed:
                    with open(path, "w", encoding="utf-8", errors="surrogateescape") as f:
                        f.writelines(lines)
                    fixed += 1
    return fixed


def main():
    if len(sys.argv) != 2 or not os.path.isdir(os.path.join(sys.argv[1], "usr", "include")):
        sys.exit("usage: fix_sysroot.py TREE   (an extracted armhf Debian tree)")
    tree = os.path.abspath(sys.argv[1])
    print(f"fix_sysroot: {relative_symlinks(tree)} absolute links made relative, "
          f"{blas_lapack_alternatives(tree)} BLAS/LAPACK links, "
          f"{reroot_cmake_link_paths(tree)} CMake package files re-rooted")


if __name__ == "__main__":
    main()
