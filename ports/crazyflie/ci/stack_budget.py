#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# The Crazyflie port's stack budget: from GCC's per-function stack usage and call graph
# (-fstack-usage -fcallgraph-info=su: one .ci file per object, VCG format), the deepest call
# chain from each task entry, against that task's stack.
#
# Indirect calls (__indirect_call edges) are resolved from their call site: GCC labels the edge
# with file:line:column of the call's '(' and the identifier before it is the method called. A
# virtual call may reach every override of every method of that name that any vtable of the
# linked object holds (objdump -r of the _ZTV* sections): conservative over all classes. A call
# through a plain function pointer is resolved through FUNCTION_POINTERS below (its possible
# targets, by name); an indirect call that resolves to nothing fails the check, so a new one
# cannot slip past. Recursion fails it too (no bound).
#
# Usage: stack_budget.py CI_DIR LINKED_OBJECT ENTRY=STACK_BYTES[:CALLER_BYTES] ...
#   ENTRY is part of a function's demangled signature, matching exactly one ("::oot_task(void*)");
#   CALLER_BYTES is the stack the firmware's frames above the entry take (0 for a task entry).
# Fails (exit 1) when chain + CALLER_BYTES + MARGIN exceeds STACK_BYTES.
import glob
import os
import re
import subprocess
import sys

MARGIN = 256  # ≥ the Cortex-M4 exception frame with FPU context (≈ 204 B) an interrupt pushes
# Calls through function pointers, by the pointer's name at the call site: the functions it
# can hold (the port's own; ports/crazyflie/src).
FUNCTION_POINTERS = {
    "clock_": ["::clock_us()"],  # LocoAlgorithm's clock: app_main.cpp clock_us
}
# Functions outside the objects (firmware, libc, libm): the stack their whole chain takes, B.
# From crazyflie-firmware 2a18fc29's own -fstack-usage (arm-none-eabi-gcc 12.2 -Os) summed along
# their call chain, plus 64 B wherever FreeRTOS is called (its queue/semaphore functions: not
# measured, an allowance); anything else: EXTERNAL_DEFAULT, an allowance.
EXTERNAL_DEFAULT = 128
EXTERNAL = {
    "memcpy": 16, "memset": 16, "memmove": 16, "memcmp": 16,
    "sqrtf": 16, "atan2f": 48, "asinf": 48, "acosf": 48, "atanf": 32, "sinf": 48, "cosf": 48,
    "expf": 48, "logf": 48, "powf": 64, "fabsf": 0, "floorf": 16, "ceilf": 16, "hypotf": 48,
    "fminf": 0, "fmaxf": 0,
    # crtpCommanderHighLevelGoTo 32 → go_to 40 → plan_go_to 112 → plan_go_to_from 160 →
    # piecewise_plan_7th_order_no_jerk 80, + the trajectory lock (FreeRTOS) 64 = 488.
    "crtpCommanderHighLevelGoTo": 512, "crtpCommanderHighLevelTakeoff": 512, "crtpCommanderHighLevelLand": 512,
    # eprintf 12 → evprintf 48 → itoa16 48 → consolePutchar 24 (+ FreeRTOS 64) = 196.
    "eprintf": 256,
    "logGetVarId": 96, "logGetFloat": 64, "usecTimestamp": 32, "supervisorIsFlying": 16,
    "estimatorEnqueue": 96, "estimatorDequeue": 96,  # 16 / 8 + the queue (FreeRTOS)
}
# libdw1000 (b2142a0): its largest frame on the port's calls is 32 B (dwGetReceiveTimestamp 24 →
# dwCorrectTimestamp 16); each reaches the SPI: dwSpiRead/Write 24 → locodeck.c spiRead/Write 32
# → spiExchange 16 → the bus semaphores (FreeRTOS) 64 = 136; 40 + 136 → 176, rounded up.
EXTERNAL_PREFIX = {"dw": 192}
# Where virtual methods are declared (a call to one that nothing overrides reaches nothing).
HERE = os.path.dirname(os.path.abspath(__file__))
VIRTUAL_DECLARATION_DIRS = [os.path.join(HERE, "..", "..", "..", "core"), os.path.join(HERE, "..", "src")]


def external_bytes(name):
    base = name.split("(")[0]
    if base in EXTERNAL:
        return EXTERNAL[base]
    for prefix, size in EXTERNAL_PREFIX.items():
        if base.startswith(prefix):
            return size
    return EXTERNAL_DEFAULT


node_re = re.compile(r'node: \{ title: "([^"]+)" label: "((?:[^"\\]|\\.)*)"')
edge_re = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"(?: label: "([^"]*)")?')


def demangle(names):
    if not names:
        return {}
    out = subprocess.run(["arm-none-eabi-c++filt"], input="\n".join(names), capture_output=True, text=True, check=True)
    return dict(zip(names, out.stdout.splitlines()))


def method_name(demangled):
    # "ns::Class::name(args) const" → "name"
    base = demangled.split("(")[0]
    return base.split("::")[-1]


def call_identifiers(site, source_cache):
    """The names called on the call site's line: GCC's column is not always the call's own '('
    (inlined or nested calls), so every `name(` of the line counts (conservative)."""
    m = re.match(r"(.*):(\d+):(\d+)$", site)
    if not m:
        return []
    path, line = m.group(1), int(m.group(2))
    if path not in source_cache:
        try:
            with open(path, encoding="utf-8") as f:
                source_cache[path] = f.read().splitlines()
        except OSError:
            source_cache[path] = []
    lines = source_cache[path]
    if line > len(lines):
        return []
    return re.findall(r"([A-Za-z_][A-Za-z0-9_]*)\s*(?:<[^<>()]*>)?\s*\(", lines[line - 1])


def main():
    if len(sys.argv) < 4:
        print(__doc__ or "usage: stack_budget.py CI_DIR OBJECT ENTRY=BYTES ...", file=sys.stderr)
        return 2
    ci_dir, obj = sys.argv[1], sys.argv[2]
    frames, labels, edges = {}, {}, {}
    dynamic = set()
    def plain(title):
        # GCC titles file-local symbols (and some template instances) "path:symbol"; one name per
        # symbol across the objects (same-named locals of two files merge: the larger frame).
        return title.rsplit(":", 1)[-1] if ":" in title else title

    for ci in sorted(glob.glob(os.path.join(ci_dir, "*.ci"))):
        with open(ci, encoding="utf-8") as f:
            text = f.read()
        for title, label in node_re.findall(text):
            title = plain(title)
            if title == "__indirect_call":
                continue
            m = re.search(r"(\d+) bytes \(([a-z,]+)\)", label)
            if not m:
                continue  # an external function, declared only
            size = int(m.group(1))
            if "dynamic" in m.group(2) and "bounded" not in m.group(2):
                dynamic.add(title)
            frames[title] = max(frames.get(title, 0), size)  # inline/template copies: the largest
            labels[title] = label.split("\\n")[0]
        for src, dst, site in edge_re.findall(text):
            edges.setdefault(plain(src), set()).add((plain(dst), site))
    all_titles = sorted(set(frames) | {d for e in edges.values() for d, _ in e})
    dem = demangle(sorted({plain(t) for t in all_titles}))
    names = {t: dem.get(plain(t), t) for t in all_titles}
    for t, label in labels.items():
        names[t] = label  # GCC's own demangled signature, e.g. "void ns::{anonymous}::f(void*)"
    # Every function a vtable holds, by method name.
    reloc = subprocess.run(["arm-none-eabi-objdump", "-r", obj], capture_output=True, text=True, check=True).stdout
    virtuals = {}
    section = None
    for line in reloc.splitlines():
        m = re.match(r"RELOCATION RECORDS FOR \[(.*)\]:", line)
        if m:
            section = m.group(1)
            continue
        if section and "_ZTV" in section:
            parts = line.split()
            if len(parts) == 3 and parts[1].startswith("R_ARM_ABS32") and parts[2].startswith("_Z"):
                virtuals.setdefault(None, set()).add(parts[2])
    vnames = demangle(sorted(virtuals.get(None, set())))
    by_method = {}
    for mangled, dem in vnames.items():
        by_method.setdefault(method_name(dem), set()).add(mangled)
    # Virtual methods no class in the object overrides (a pure virtual whose implementers the
    # port never links, e.g. uwb::MessageListener): a call through one reaches nothing here.
    declared_virtual = set()
    for path in VIRTUAL_DECLARATION_DIRS:
        for header in glob.glob(os.path.join(path, "**", "*.hpp"), recursive=True):
            with open(header, encoding="utf-8") as f:
                declared_virtual.update(re.findall(r"\bvirtual\b[^;{(]*?\b([A-Za-z_][A-Za-z0-9_]*)\s*\(", f.read()))
    source_cache = {}
    problems = []

    def targets(src):
        for dst, site in edges.get(src, ()):
            if dst != "__indirect_call":
                yield dst
                continue
            idents = call_identifiers(site, source_cache)
            resolved = False
            for ident in idents:
                if ident in by_method:
                    resolved = True
                    yield from by_method[ident]
                elif ident in declared_virtual:
                    resolved = True  # declared virtual, overridden by nothing the port links
                if ident in FUNCTION_POINTERS:
                    for d in FUNCTION_POINTERS[ident]:
                        hits = [t for t, n in names.items() if d in n and t in frames]
                        if not hits:
                            problems.append(f"function pointer {ident} at {site}: {d} not found")
                        resolved = resolved or bool(hits)
                        yield from hits
            if not resolved:
                problems.append(f"unresolved indirect call ({', '.join(idents) or '?'}) in {names.get(src, src)} at {site}")

    memo = {}
    on_path = set()

    def deepest(f):
        if f in memo:
            return memo[f]
        if f in on_path:
            problems.append(f"recursion through {names.get(f, f)}: no bound")
            return 0, [f]
        if f in dynamic:
            problems.append(f"{names.get(f, f)} has a dynamic (unbounded) frame")
        on_path.add(f)
        own = frames.get(f)
        if own is None:
            own = external_bytes(names.get(f, f))
        best, chain = 0, []
        for t in sorted(set(targets(f))):
            d, c = deepest(t)
            if d > best:
                best, chain = d, c
        on_path.discard(f)
        memo[f] = (own + best, [f] + chain)
        return memo[f]

    failed = False
    for spec in sys.argv[3:]:
        entry, budget = spec.rsplit("=", 1)
        stack, _, caller = budget.partition(":")
        stack, caller = int(stack), int(caller or 0)
        found = [m for m, d in names.items() if entry in d and m in frames]
        if len(found) != 1:
            print(f"FAIL: entry {entry!r}: {len(found)} functions match")
            failed = True
            continue
        depth, chain = deepest(found[0])
        need = depth + caller + MARGIN
        ok = need <= stack
        failed = failed or not ok
        print(f"{'ok  ' if ok else 'FAIL'} {entry}: chain {depth} B + caller {caller} B + margin {MARGIN} B = {need} B "
              f"of {stack} B ({stack - need:+d} B)")
        for f in chain:
            own = frames[f] if f in frames else external_bytes(names.get(f, f))
            print(f"       {own:5d} B  {names.get(f, f)[:150]}")
    for p in sorted(set(problems)):
        print(f"FAIL: {p}")
    return 1 if failed or problems else 0


if __name__ == "__main__":
    sys.exit(main())
