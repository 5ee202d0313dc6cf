#!/usr/bin/env python3
"""Writes the damaged checkpoints of the bad-input cases (ck_*/checkpoint.bin), in the format of
include/sphdem/io/checkpoint.hpp. Run from this folder; the files are committed."""
import os
import struct


def fnv1a(data):
    h = 1469598103934665603
    for b in data:
        h ^= b
        h = (h * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def section(name, data):
    n = name.encode()
    return struct.pack("<I", len(n)) + n + struct.pack("<IQ", 1, len(data)) + data


def checkpoint(sections, version=1):
    payload = b"".join(section(k, v.encode()) for k, v in sections)
    return b"SPHDEMCK" + struct.pack("<IIQ", version, 0x01020304, len(payload)) + payload + struct.pack("<Q", fnv1a(payload))


def put(folder, data):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "checkpoint.bin"), "wb") as f:
        f.write(data)


run = [("run.scene_file", ""), ("run.scene_text", ""), ("run.sets", ""), ("run.fingerprint", "0000000000000000")]
good = checkpoint([("meta.driver", "column_collapse")] + run)
put("ck_garbage", b"this is not a checkpoint\n")
put("ck_truncated", good[: len(good) // 2])
corrupt = bytearray(good)
corrupt[40] ^= 0xFF
put("ck_corrupt", bytes(corrupt))
put("ck_version", checkpoint([("meta.driver", "column_collapse")] + run, version=99))
put("ck_other_driver", checkpoint([("meta.driver", "rock_impact")] + run))
put("ck_other_build", good)  # fingerprint 0: a built-in scene other than this build's
