#!/usr/bin/env python3
"""Compares two hernav checkpoints (or frame datasets, the same container) entry by entry: name,
dtype, shape and bytes. Prints how many entries there are and which differ; exits 1 when any
does. Two runs of the same config differ in their run ids (lineage.*) by design.

    scripts/checkpoint_diff.py A.ckpt B.ckpt [--ignore PREFIX ...]
"""
import struct, sys

def read(path):
    try:
        b = open(path, 'rb').read()
    except OSError as e:
        sys.exit(f"checkpoint_diff: {path}: {e.strerror}")
    if b[:8] != b'HERNAVCK':
        sys.exit(f"checkpoint_diff: {path}: not a hernav checkpoint (wrong magic number)")
    version, count, payload, crc = struct.unpack_from('<IIQI', b, 8)
    at, entries = 32, {}
    for _ in range(count):
        (n,) = struct.unpack_from('<I', b, at); at += 4
        name = b[at:at + n].decode(); at += n
        dtype, rank, _pad = struct.unpack_from('<BBH', b, at); at += 4
        shape = struct.unpack_from('<%dQ' % rank, b, at); at += 8 * rank
        (size,) = struct.unpack_from('<Q', b, at); at += 8
        entries[name] = (dtype, shape, b[at:at + size]); at += size
    return entries

a, b = read(sys.argv[1]), read(sys.argv[2])
ignore = [sys.argv[i + 1] for i, x in enumerate(sys.argv) if x == '--ignore']
differ = [k for k in sorted(set(a) | set(b)) if not any(k.startswith(p) for p in ignore) and a.get(k) != b.get(k)]
print(f"{len(set(a) | set(b))} entries, {len(differ)} differ" + (": " + ", ".join(differ) if differ else ""))
sys.exit(1 if differ else 0)
