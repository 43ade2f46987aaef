#!/usr/bin/env python3
"""Reads sphlua checkpoint files (engine/io/checkpoint.hpp) record by record.

  ckpt_records.py A.ckpt            lists the records and their sizes
  ckpt_records.py A.ckpt B.ckpt     names the records that differ (exit 1 if any)
"""
import struct
import sys


def records(path):
    data = open(path, "rb").read()
    if data[:8] != b"SPHLUACK":
        raise SystemExit(f"{path}: not a sphlua checkpoint")
    fmt, size, _sum = struct.unpack_from("<IQQ", data, 8)
    at, out = 28, {}
    while at < len(data):
        (n,) = struct.unpack_from("<I", data, at)
        name = data[at + 4:at + 4 + n].decode()
        at += 4 + n
        (m,) = struct.unpack_from("<Q", data, at)
        at += 8
        out[name] = data[at:at + m]
        at += m
    return out


def main(argv):
    a = records(argv[1])
    if len(argv) == 2:
        for k, v in a.items():
            print(f"{k:24s} {len(v)}")
        return 0
    b = records(argv[2])
    diff = [k for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k)]
    for k in diff:
        print("differs:", k)
    return 1 if diff else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
