#!/usr/bin/env python3
"""Compares two TUM trajectories pose by pose: the same stamps, and every translation and quaternion component
within TOLERANCE. Prints the largest differences; exit status 0 when within, 1 otherwise, 2 on unreadable input.

    compare_tum.py A.tum B.tum [TOLERANCE]
"""
import sys


def read(path):
    poses = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            fields = line.split()
            if len(fields) != 8:
                raise ValueError(f"{path}:{number}: expected 8 fields, found {len(fields)}")
            poses.append([float(x) for x in fields])
    return poses


def main():
    if len(sys.argv) not in (3, 4):
        print(__doc__, file=sys.stderr)
        return 2
    tolerance = float(sys.argv[3]) if len(sys.argv) == 4 else 0.0
    try:
        a, b = read(sys.argv[1]), read(sys.argv[2])
    except (OSError, ValueError) as e:
        print(f"compare_tum.py: {e}", file=sys.stderr)
        return 2
    if [p[0] for p in a] != [p[0] for p in b]:
        print(f"compare_tum.py: different frames ({len(a)} and {len(b)} poses, or other stamps)")
        return 1
    dt = max((max(abs(x - y) for x, y in zip(p[1:4], q[1:4])) for p, q in zip(a, b)), default=0.0)
    dq = max((max(abs(x - y) for x, y in zip(p[4:], q[4:])) for p, q in zip(a, b)), default=0.0)
    identical = all(p == q for p, q in zip(a, b))
    print(f"compare_tum.py: {len(a)} poses, {'identical' if identical else 'not identical'}; largest difference "
          f"{dt:.3g} m in translation, {dq:.3g} in the quaternion")
    return 0 if dt <= tolerance and dq <= tolerance else 1


if __name__ == "__main__":
    sys.exit(main())
