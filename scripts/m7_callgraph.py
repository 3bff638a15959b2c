#!/usr/bin/env python3
"""m7_callgraph.py ELF MAP ENTRY OBJ...: per object, flash (.text + .rodata)
and RAM (.data + .bss) kept in the linked ELF (from the map file), and the
worst-case stack: a static walk of the call graph from each function, with
each function's frame from its .su file (gcc -fstack-usage, next to the .o)
and calls from the .o's relocations (R_ARM_THM_CALL / R_ARM_THM_JUMP24: bl and
tail calls). Library functions (newlib, built without -fstack-usage) get
their frame from the prologue in the ELF's disassembly (push, vpush, sub sp)
and their calls from its bl / b.w. Indirect calls (blx rN) are not followed:
they are listed, and their target's stack is not counted (the runtime's only
one is the caller's tg_qp_observer, NULL in flight). A cycle is an error.
Used by scripts/m7_footprint.sh."""
import os
import re
import subprocess
import sys

elf, mapfile, entry, objs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
here = os.path.dirname(os.path.abspath(__file__))
frame, calls, owner, indirect, dynamic = {}, {}, {}, {}, set()


def objdump(*args):
    return subprocess.run(["arm-none-eabi-objdump", *args], check=True, capture_output=True, text=True).stdout


for o in objs:
    name = os.path.basename(o)
    for line in open(o[:-2] + ".su"):
        fn, size, kind = line.rstrip("\n").split("\t")
        fn = fn.rsplit(":", 1)[1]
        frame[(name, fn)] = int(size)
        if kind != "static":
            dynamic.add((name, fn))
    cur = None
    for line in objdump("-dr", o).splitlines():
        m = re.match(r"^[0-9a-f]+ <(.+)>:$", line)
        if m:
            cur = (name, m.group(1))
            calls.setdefault(cur, set())
            continue
        m = re.search(r"R_ARM_THM_(?:CALL|JUMP24)\s+(\S+)", line)
        if m and cur:
            calls[cur].add(m.group(1))
        if cur and re.search(r"\tblx\tr\d+", line):
            indirect.setdefault(cur, 0)
            indirect[cur] += 1
    for (n, fn) in list(calls):
        if n == name:
            owner.setdefault(fn, []).append(name)

def registers(args):
    """Registers in a list such as {r4, r5-r7, lr} or {d8-d15}."""
    n = 0
    for r in args[args.index("{") + 1:args.index("}")].split(","):
        ends = re.findall(r"\d+", r)
        n += int(ends[1]) - int(ends[0]) + 1 if "-" in r and len(ends) == 2 else 1
    return n


# Library functions from the linked image.
lib_frame, lib_calls, cur, head = {}, {}, None, 0
for line in objdump("-d", elf).splitlines():
    m = re.match(r"^[0-9a-f]+ <(.+)>:$", line)
    if m:
        cur, head = m.group(1), 0
        lib_frame[cur], lib_calls[cur] = 0, set()
        continue
    if not cur or "\t" not in line:
        continue
    ins = line.split("\t")
    op, args = (ins[2].strip(), ins[3] if len(ins) > 3 else "") if len(ins) > 2 else ("", "")
    head += 1
    if head <= 8:  # the prologue
        if op.startswith("push") or (op.startswith("stmdb") and args.startswith("sp!")):
            lib_frame[cur] += 4 * registers(args)
        elif op.startswith("vpush"):
            lib_frame[cur] += (8 if "{d" in args else 4) * registers(args)
        elif op.startswith("sub") and args.startswith("sp, "):
            imm = re.search(r"#(\d+)", args)
            lib_frame[cur] += int(imm.group(1)) if imm else 0
    m = re.match(r"[0-9a-f]+ <([^+>]+)>", args)
    if m and (op.startswith("bl") or op in ("b.w", "b")) and m.group(1) != cur:
        lib_calls[cur].add(m.group(1))


def resolve(obj, callee):
    if (obj, callee) in frame:  # a static function of the same object first
        return (obj, callee)
    for o in owner.get(callee, []):
        return (o, callee)
    return ("lib", callee)


memo, stack_path, missing = {}, [], set()


def worst(node):
    if node in memo:
        return memo[node]
    if node in stack_path:
        sys.exit("m7_callgraph: recursion through %s" % node[1])
    stack_path.append(node)
    obj, fn = node
    if obj == "lib":
        own, callees = lib_frame.get(fn, 0), [("lib", c) for c in lib_calls.get(fn, ())]
    else:
        # .su names a clone "f.constprop", its symbol is "f.constprop.0"
        key = node if node in frame else (obj, re.sub(r"\.\d+$", "", fn))
        if key not in frame:
            missing.add(fn)
        own, callees = frame.get(key, 0), [resolve(obj, c) for c in calls.get(node, ())]
    deepest, via = 0, []
    for c in callees:
        w, p = worst(c)
        if w > deepest:
            deepest, via = w, p
    stack_path.pop()
    memo[node] = (own + deepest, [fn] + via)
    return memo[node]


sizes = {}
for o in objs:
    out = subprocess.run([sys.executable, os.path.join(here, "..", "bench", "cortex_m7", "map_sizes.py"), mapfile,
                          os.path.basename(o)], check=True, capture_output=True, text=True).stdout
    s = dict((k, int(v)) for k, v in re.findall(r"(\.\w+)\s+(\d+)", out))
    sizes[o] = s

print("| object | flash (.text + .rodata) | RAM (.data + .bss) | worst-case stack (callees included) | from |")
print("|---|---|---|---|---|")
tf = tr = 0
for o in objs:
    name = os.path.basename(o)
    s = sizes[o]
    flash, ram = s.get(".text", 0) + s.get(".rodata", 0), s.get(".data", 0) + s.get(".bss", 0)
    tf, tr = tf + flash, tr + ram
    best = max(((worst(n)[0], n[1]) for n in calls if n[0] == name), default=(0, "-"))
    print("| %s | %d | %d | %d | %s |" % (name, flash, ram, best[0], best[1]))
print("| all objects above | %d | %d | | |" % (tf, tr))
e = resolve(objs[0], entry) if entry not in owner else (owner[entry][0], entry)
w, path = worst(e)
print()
print("worst-case stack of %s: %d bytes, via %s" % (entry, w, " > ".join(path)))
lib_used = sorted(set(n[1] for n in memo if n[0] == "lib"))
print("library functions reached (frames from their prologues): %s" % " ".join(lib_used))
if missing:
    print("WARNING: no .su frame for %s (counted as 0)" % " ".join(sorted(missing)))
if dynamic:
    print("frames gcc calls dynamic or bounded: %s" % " ".join(sorted(f for _, f in dynamic)))
for (o, fn), k in sorted(indirect.items()):
    print("indirect calls, not followed: %s in %s (%d)" % (fn, o, k))
