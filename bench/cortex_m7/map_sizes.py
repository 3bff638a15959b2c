#!/usr/bin/env python3
"""map_sizes.py MAP OBJECT_SUBSTRING: bytes per output section kind (.text,
.rodata, .data, .bss) that the object contributes to a GNU ld map file
(-Wl,-Map), kept sections only (after "Linker script and memory map")."""
import re
import sys

path, obj = sys.argv[1], sys.argv[2]
sizes, pending = {}, None
live = False
for line in open(path):
    if line.startswith("Linker script and memory map"):
        live = True
        continue
    if not live:
        continue
    m = re.match(r"^ (\.[\w.$]+)\s*$", line)  # a long input section name alone on its line
    if m:
        pending = m.group(1)
        continue
    m = re.match(r"^ (\.[\w.$]+)?\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+)", line)
    if m and (m.group(1) or pending):
        name = m.group(1) or pending
        if obj in m.group(4):
            kind = "." + name.split(".")[1]
            sizes[kind] = sizes.get(kind, 0) + int(m.group(3), 16)
    pending = None
for kind in (".text", ".rodata", ".data", ".bss"):
    print(f"  {kind:8s} {sizes.get(kind, 0):8d}")
