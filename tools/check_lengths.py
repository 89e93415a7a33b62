#!/usr/bin/env python3
"""The lengths of the code, checked (docs/architecture.md section 4).

No function of the C++ sources is over MAX_FUNCTION lines and no source
file over MAX_FILE lines, in the library, the tools, the tests, the
examples and the fuzz targets. Function extents come from pmccabe (Debian's
package of the same name, installed by tools/check.sh), fed each file with
GCC attributes removed (pmccabe does not parse them). Prints each violation
as FILE:LINE: message and exits 1 if there is any.

  tools/check_lengths.py [REPO]
"""
import os
import re
import shutil
import subprocess
import sys

MAX_FUNCTION = 100
MAX_FILE = 600
FOLDERS = ["src", "residuals", "maneuvers", "tools", "tests", "examples",
           "fuzz"]
ATTRIBUTE = re.compile(r"__attribute__\(\([^)]*\)\)")


def sources(repo):
    for top in FOLDERS:
        for directory, _, files in os.walk(os.path.join(repo, top)):
            for name in sorted(files):
                if name.endswith((".h", ".cc")):
                    yield os.path.relpath(os.path.join(directory, name), repo)


def functions(path, text):
    """(first line, lines, name) of each function pmccabe finds."""
    out = subprocess.run(["pmccabe"], input=ATTRIBUTE.sub("", text),
                         capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        fields = line.split("\t")
        if len(fields) < 6:
            continue
        first, lines = int(fields[3]), int(fields[4])
        name = fields[5].split(": ", 1)[-1]
        yield first, lines, name


def main():
    repo = sys.argv[1] if len(sys.argv) > 1 else "."
    if shutil.which("pmccabe") is None:
        print("check_lengths: pmccabe is not installed (tools/setup.sh)")
        return 1
    problems = []
    longest = (0, "")
    count = 0
    for path in sources(repo):
        with open(os.path.join(repo, path), encoding="utf-8") as f:
            text = f.read()
        count += 1
        lines = text.count("\n")
        if lines > MAX_FILE:
            problems.append(f"{path}:1: {lines} lines, more than {MAX_FILE}: "
                            "split it by concern")
        for first, length, name in functions(path, text):
            longest = max(longest, (length, f"{path}:{first} {name}"))
            if length > MAX_FUNCTION:
                problems.append(f"{path}:{first}: {name} has {length} lines, "
                                f"more than {MAX_FUNCTION}: make it a list "
                                "of named steps")
    for p in problems:
        print(p)
    print(f"check_lengths: {count} files, longest function {longest[0]} "
          f"lines ({longest[1]}), {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
