#!/usr/bin/env python3
"""Compiles every translation unit of a build with clang++ -fsyntax-only (no objects written).

The project builds with GCC; the fuzz stage of scripts/test builds part of it with clang, which
rejects some C++20 that GCC accepts (clang 14: lambdas capturing structured bindings). Run this
after a change to find such code in the files the fuzz build does not compile.
  scripts/clang_check.py [BUILD_DIR]   (default build/; needs its compile_commands.json)
Exits 1 and prints clang's errors when a file does not compile.
"""
import concurrent.futures
import json
import os
import shlex
import subprocess
import sys


def check(entry):
    args = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    flags, skip = [], False
    for a in args[1:]:
        if skip:
            skip = False
        elif a == "-o":
            skip = True  # no object file is written
        elif not a.startswith("-fsanitize"):
            flags.append(a)
    r = subprocess.run(["clang++", "-fsyntax-only", "-Wno-unknown-warning-option"] + flags,
                       cwd=entry["directory"], capture_output=True, text=True)
    return entry["file"], r.returncode, r.stderr


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build"
    with open(os.path.join(build, "compile_commands.json")) as f:
        entries = json.load(f)
    failed = 0
    with concurrent.futures.ThreadPoolExecutor(os.cpu_count() or 1) as pool:
        for path, rc, err in pool.map(check, entries):
            if rc != 0:
                failed += 1
                print(f"== {path}\n{err}")
    print(f"clang_check: {len(entries) - failed} of {len(entries)} files compile with clang++")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
