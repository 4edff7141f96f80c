#!/usr/bin/env python3
"""Writes the seed corpus of every fuzz target into OUT/<target>/: prefixes of the real data files (trajectories,
time stamps, frame lists, calibration, homographies, image headers, point clouds; read from the data folder, never
kept in the repository) and small synthetic inputs for what the data sets hold no file of (feature files, stream
records, command lines). Seeds are kept short: libFuzzer mutates small inputs fastest and the parsers' logic sits in
the first lines."""

import argparse
import os
import struct
import sys
from pathlib import Path

MAX_SEED = 8192


def head_lines(path, n):
    with open(path, "rb") as f:
        lines = []
        for _ in range(n):
            line = f.readline()
            if not line:
                break
            lines.append(line)
    return b"".join(lines)


def head_bytes(path, n):
    with open(path, "rb") as f:
        return f.read(n)


def lzf_decompress(data, size):
    out = bytearray()
    i = 0
    while i < len(data):
        ctrl = data[i]
        i += 1
        if ctrl < 32:
            out += data[i:i + ctrl + 1]
            i += ctrl + 1
        else:
            length = ctrl >> 5
            if length == 7:
                length += data[i]
                i += 1
            back = len(out) - ((ctrl & 0x1F) << 8) - data[i] - 1
            i += 1
            for _ in range(length + 2):
                out.append(out[back])
                back += 1
    if len(out) != size:
        raise ValueError("LZF block decompressed to %d bytes, expected %d" % (len(out), size))
    return bytes(out)


def lzf_literal(data):
    """LZF stream of literal runs only (valid input to any LZF decoder)."""
    out = bytearray()
    for i in range(0, len(data), 32):
        run = data[i:i + 32]
        out.append(len(run) - 1)
        out += run
    return bytes(out)


def read_pcd(path):
    """(header lines before DATA, field sizes, counts, points as rows of field bytes) of a binary_compressed PCD."""
    raw = Path(path).read_bytes()
    header, pos = [], 0
    while True:
        end = raw.index(b"\n", pos)
        line = raw[pos:end].decode()
        pos = end + 1
        if line.startswith("DATA"):
            kind = line.split()[1]
            break
        header.append(line)
    keys = {l.split()[0]: l.split()[1:] for l in header if l and not l.startswith("#")}
    sizes = [int(s) for s in keys["SIZE"]]
    counts = [int(c) for c in keys.get("COUNT", ["1"] * len(sizes))]
    n = int(keys["POINTS"][0])
    if kind != "binary_compressed":
        raise ValueError(path + ": expected binary_compressed")
    compressed, size = struct.unpack_from("<II", raw, pos)
    soa = lzf_decompress(raw[pos + 8:pos + 8 + compressed], size)
    columns, offset = [], 0
    for s, c in zip(sizes, counts):
        columns.append((soa, offset, s * c))
        offset += n * s * c
    points = []
    for i in range(n):
        points.append([col[o + i * w:o + (i + 1) * w] for col, o, w in columns])
    return header, keys, points


def pcd_seeds(path, count):
    header, keys, points = read_pcd(path)
    points = points[:count]
    types = keys["TYPE"]
    n = len(points)
    fixed = [l for l in header if not l.split()[:1] or l.split()[0] not in ("WIDTH", "HEIGHT", "POINTS")]
    head = "\n".join(fixed + ["WIDTH %d" % n, "HEIGHT 1", "POINTS %d" % n]) + "\n"
    seeds = {}
    rows = []
    for p in points:
        words = []
        for field, t in zip(p, types):
            if t == "F":
                words.append(repr(struct.unpack("<f", field)[0]))
            else:
                words.append(str(struct.unpack("<I", field)[0]))
        rows.append(" ".join(words))
    seeds["ascii"] = (head + "DATA ascii\n" + "\n".join(rows) + "\n").encode()
    seeds["binary"] = (head + "DATA binary\n").encode() + b"".join(b"".join(p) for p in points)
    soa = b"".join(b"".join(p[f] for p in points) for f in range(len(types)))
    block = lzf_literal(soa)
    seeds["compressed"] = (head + "DATA binary_compressed\n").encode() + struct.pack("<II", len(block), len(soa)) + block
    return seeds


def ply_seed(points):
    head = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n" % len(points))
    body = b"".join(struct.pack("<fffBBB", *p) for p in points)
    ascii_head = head.replace("binary_little_endian", "ascii")
    ascii_body = "".join("%g %g %g %d %d %d\n" % p for p in points)
    return (head.encode() + body), (ascii_head + ascii_body).encode()


def synthetic_features():
    kps = ", ".join("%d., %d., 31., %d., 0., 0, -1" % (10 + i, 20 + i, 90 * i) for i in range(3))
    data = ", ".join(str((i * 37) % 256) for i in range(3 * 32))
    return ("%%YAML:1.0\n---\nkeypoints: [ %s ]\ndescriptors: !!opencv-matrix\n   rows: 3\n   cols: 32\n   dt: u\n"
            "   data: [ %s ]\n" % (kps, data)).encode()


def fast_record(x, y, score):
    return struct.pack("<IB", (score << 24) | (y << 12) | x, 0)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--data", required=True,
                        help="the real data folder; the environment variable COVIS_DATA_DIR overrides it")
    parser.add_argument("--out", required=True, help="folder to write OUT/<target>/ seeds into")
    parser.add_argument("--corpus", help="folder of the working corpora: CORPUS/<target>/ are created")
    parser.add_argument("--artifacts", help="folder libFuzzer writes crashing inputs into (created)")
    args = parser.parse_args()
    data, out = Path(os.environ.get("COVIS_DATA_DIR") or args.data), Path(args.out)
    seeds = {}
    missing = []

    def add(target, name, content):
        seeds.setdefault(target, {})[name] = content[:MAX_SEED]

    def real(target, name, make):
        try:
            add(target, name, make())
        except OSError:
            missing.append(name)

    # Trajectories (and a KITTI pose file with its times after a NUL byte).
    for f in ("gt_fr1_desk.txt", "rgbdslam_fr1_xyz.txt", "gt_fr1_360.txt"):
        real("trajectory", f, lambda f=f: head_lines(data / "tum-eval" / f, 30))
    real("trajectory", "7scenes-groundtruth", lambda: head_lines(data / "7scenes-redkitchen/groundtruth.txt", 30))
    real("trajectory", "kitti-poses+times",
         lambda: head_lines(data / "kitti07-mini/poses.txt", 12) + b"\0" + head_lines(data / "kitti07-mini/times.txt", 12))
    add("trajectory", "tum-comma", b"# t tx ty tz qx qy qz qw\n1.0,0,0,0,0,0,0,1\n2.0\t1 2 3 0 0 0.7071 0.7071\r\n")

    # Frame lists: associations, rgb.txt + depth.txt, times.
    real("frame_lists", "7scenes-associations", lambda: head_lines(data / "7scenes-redkitchen/associations.txt", 3))
    real("frame_lists", "7scenes-rgb+depth",
         lambda: head_lines(data / "7scenes-redkitchen/rgb.txt", 6) + b"\0" + head_lines(data / "7scenes-redkitchen/depth.txt", 6))
    real("frame_lists", "kitti-times", lambda: head_lines(data / "kitti07-mini/times.txt", 2))
    add("frame_lists", "depth-first", b"1.0 d.png 1.01 c.png\n2.0 d.png 2.0 c.png\n")
    add("frame_lists", "pair", b"# rgb\n1.0 c.png\n1.5 c.png\n\0# depth\n1.01 d.png\n1.49 d.png\n")

    # Calibration: KITTI calib.txt, OpenCV YAML/XML, intrinsics options, homographies.
    real("calibration", "kitti-calib", lambda: head_lines(data / "kitti07-mini/calib.txt", 5))
    real("calibration", "7scenes-intrinsics", lambda: head_lines(data / "7scenes-redkitchen/intrinsics.txt", 10))
    real("calibration", "strecha-K", lambda: head_lines(data / "strecha-entry-P10/images/K.txt", 5))
    real("calibration", "graf-H1to3p", lambda: head_lines(data / "oxford-graf/H1to3p", 5))
    add("calibration", "opencv-yaml",
        b"%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n"
        b"   dt: d\n   data: [ 525., 0., 319.5, 0., 525., 239.5, 0., 0., 1. ]\ndistortion_coefficients: !!opencv-matrix\n"
        b"   rows: 1\n   cols: 5\n   dt: d\n   data: [ 0.1, -0.2, 0., 0., 0.01 ]\n")
    add("calibration", "opencv-xml",
        b'<?xml version="1.0"?>\n<opencv_storage>\n<camera_matrix type_id="opencv-matrix"><rows>3</rows><cols>3</cols>'
        b"<dt>f</dt><data>500 0 320 0 500 240 0 0 1</data></camera_matrix>\n</opencv_storage>\n")
    add("calibration", "intrinsics-option", b"520.9,521.0,325.1,249.7,640,480\n")

    # Feature files of `covis orb --save`.
    add("features", "orb-yaml", synthetic_features())
    add("features", "orb-json", b'{"keypoints": [1.0, 2.0, 31.0, 0.0, 0.0, 0, -1], "descriptors": {"type_id": '
        b'"opencv-matrix", "rows": 1, "cols": 4, "dt": "u", "data": [1, 2, 3, 4]}}\n')

    # Point clouds: the PCL milk model's first points re-encoded as ascii / binary / binary_compressed PCD and PLY.
    try:
        for kind, content in pcd_seeds(data / "pcl/milk_color.pcd", 40).items():
            add("cloud", "milk-color-" + kind, b"\0" + content)
        for kind, content in pcd_seeds(data / "pcl/milk.pcd", 40).items():
            add("cloud", "milk-" + kind, b"\0" + content)
        add("cloud", "clorox-header", b"\0" + head_bytes(data / "pcl/milk_cartoon_all_small_clorox.pcd", 2048))
        _, _, points = read_pcd(data / "pcl/milk.pcd")
        xyz = [struct.unpack("<fff", b"".join(p)[:12]) + (200, 100, 50) for p in points[:40]]
        binary, ascii_ply = ply_seed(xyz)
        add("cloud", "milk-ply-binary", b"\1" + binary)
        add("cloud", "milk-ply-ascii", b"\1" + ascii_ply)
    except OSError:
        missing.append("pcl")

    # Image headers: the start of real PNG / JPEG files, synthetic BMP and PGM headers.
    real("image_header", "graf1.png", lambda: head_bytes(data / "oxford-graf/graf1.png", 64))
    real("image_header", "kitti.png", lambda: head_bytes(sorted((data / "kitti07-mini/image_0").iterdir())[0], 64))
    real("image_header", "7scenes.jpg", lambda: head_bytes(data / "7scenes-redkitchen/rgb/000000.jpg", 1024))
    add("image_header", "bmp", b"BM" + bytes(16) + struct.pack("<ii", 640, -480) + bytes(8))
    add("image_header", "pgm", b"P5\n# comment\n640 480\n255\n")

    # Text files: real lines of several kinds (the first two bytes are the limits).
    real("text_file", "kitti-calib", lambda: b"\x40\xff" + head_lines(data / "kitti07-mini/calib.txt", 2))
    real("text_file", "tum", lambda: b"\x20\x10" + head_lines(data / "tum-eval/gt_fr1_desk.txt", 8))
    add("text_file", "crlf-bin", b"\x10\x40line one\r\nBIN\nABCDEFGHtail\n\n")

    # Command lines (words split at NUL).
    add("cli_args", "options", b"--threads\0" b"4\0--ratio=0.75\0--size\0" b"640x480\0--force\0in.png")
    add("cli_args", "gpio", b"--gpio=0,17\0--accel\0sim\0--seed\0" b"42\0--cross-check")

    # Stream records.
    add("fast_records", "corners", struct.pack("<HH", 64, 48) + fast_record(3, 3, 9) + fast_record(10, 3, 40) +
        fast_record(5, 20, 1) + struct.pack("<IB", 0x00FFFFFF, 1))
    add("orb_records", "level", struct.pack("<HHB", 100, 80, 16) + struct.pack("<III", (5 << 24) | (16 << 12) | 16,
        (9 << 24) | (16 << 12) | 40, (1 << 24) | (30 << 12) | 20) + struct.pack("<iiB7x", 120, -7, 13) + bytes(range(32)))
    add("match_records", "hamming", bytes([0, 32 + 16, 0, 3, 2]) + bytes(range(4 * 32)) +
        b"".join(struct.pack("<II", t, d) for t, d in ((0, 5), (1, 9), (1, 3), (0, 12), (0, 4), (1, 6), (1, 2), (0, 7))))
    add("match_records", "l2", bytes([1, 16 + 40, 0, 2, 1]) + bytes((i * 7) % 256 for i in range(3 * 40)) +
        bytes(8 * 8))

    for target, files in seeds.items():
        folder = out / target
        folder.mkdir(parents=True, exist_ok=True)
        for name, content in files.items():
            (folder / name).write_bytes(content)
        if args.corpus:
            (Path(args.corpus) / target).mkdir(parents=True, exist_ok=True)
    if args.artifacts:
        Path(args.artifacts).mkdir(parents=True, exist_ok=True)
    if missing:
        print("make_seeds: real data missing for %s (synthetic seeds only there)" % ", ".join(missing), file=sys.stderr)
    print("make_seeds: %d seeds for %d targets in %s" % (sum(len(f) for f in seeds.values()), len(seeds), out))


if __name__ == "__main__":
    main()
