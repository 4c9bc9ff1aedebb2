#!/usr/bin/env python3
"""The generated Python modules carry the same fingerprints as the real stack, and encode/decode."""
import importlib
import sys

py_dir, table = sys.argv[1], sys.argv[2]
sys.path.insert(0, py_dir)
failures = 0
count = 0
for line in open(table):
    if line.startswith("#") or not line.strip():
        continue
    name, want = line.split()
    mod = importlib.import_module("mbot_lcm_msgs." + name)
    cls = getattr(mod, name)
    got = cls._get_packed_fingerprint()
    got = int.from_bytes(got, "big")
    count += 1
    if got != int(want, 16):
        print(f"FAIL {name}: {got:#018x} != {want}")
        failures += 1
    # A default-constructed message must survive encode/decode.
    msg = cls()
    again = cls.decode(msg.encode())
    if again.encode() != msg.encode():
        print(f"FAIL {name}: round trip changed the bytes")
        failures += 1
print(f"{count - failures} passed, {failures} failed")
sys.exit(1 if failures or count != 26 else 0)
