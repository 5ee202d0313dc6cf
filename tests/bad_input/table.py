#!/usr/bin/env python3
"""Prints the Markdown table of docs/robustness.md from cases.cmake and the messages of the
last `ctest -L bad_input` run in BUILD (BUILD/bad_input/<case>.log/stderr).
Usage: tests/bad_input/table.py BUILD > table.md"""
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
build = sys.argv[1]
text = open(os.path.join(here, "cases.cmake")).read()
group = ""
rows = []
macros = {"${_scan}": "--set rocks.shape=scan --set rocks.count=1"}
for block in re.split(r"\n(?=sphdem_bad_input\(|# ---)", text):
    m = re.match(r"# --- (.*?) -+", block)
    if m:
        group = m.group(1)
    body = "\n".join(l for l in block.splitlines() if not l.startswith("#"))
    c = re.search(r"sphdem_bad_input\(NAME (\S+) DRIVER (\S+)(.*?)\)\s*$", body, re.S)
    if not c:
        continue
    name, driver, rest = c.groups()
    args = re.search(r"ARGS (.*)", rest, re.S).group(1).strip()
    for k, v in macros.items():
        args = args.replace(k, v)
    args = args.replace("@IN@/", "").replace("@IN@", "inputs/").replace('"', "")
    opts = " ".join(o for o in ("FSIZE_KB 16",) if o in rest)
    err = os.path.join(build, "bad_input", name + ".log", "stderr")
    msg = ""
    if os.path.exists(err):
        lines = [l for l in open(err).read().splitlines() if l and not l.startswith("note:")]
        msg = lines[-1] if lines else ""
    msg = re.sub(r"/\S*/(tests/bad_input/inputs|build/[^/ ]*)/", "", msg)
    msg = re.sub(r"/\S*/bad_input/", "", msg)
    example = f"`{driver} {args}`" + (" (file size limit 16 KiB)" if opts else "")
    rows.append((group, name, example, msg.replace("|", "\\|")))
print("| input class | case | example | the message |")
print("|---|---|---|---|")
last = None
for g, n, e, m in rows:
    print(f"| {g if g != last else ''} | {n} | {e} | {m} |")
    last = g
