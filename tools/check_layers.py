#!/usr/bin/env python3
"""The layering of the library, checked (docs/architecture.md).

Every folder of the library has a rank in LAYERS, lowest first. A file may
include headers of its own folder and of folders of lower rank, never of a
higher one. Library folders hold at most MAX_FILES files, and no source file
lies directly in src/. Prints each violation as FILE:LINE: message and exits
1 if there is any.

  tools/check_layers.py [REPO]
"""
import os
import re
import sys

# Lowest first: a folder includes only folders above it in this list.
LAYERS = [
    ("src/core", "notation, rotations, state types, limits, shared helpers"),
    ("src/io", "CSV, YAML, files and the output folder"),
    ("residuals/dynamics", "the element and trim equations"),
    ("residuals/constraints", "the constraint residuals"),
    ("residuals/soft", "weighting and regularization of the soft form"),
    ("src/testing", "the contract check of residuals (GoogleTest)"),
    ("src/model", "aircraft data, the model interface, force laws"),
    ("src/element", "the time element and its Jacobian"),
    ("src/solvers", "Ceres settings, the stop, the square and KKT Newtons"),
    ("maneuvers/constraints", "the constraint seam and its table"),
    ("maneuvers", "the maneuver interface and the code maneuvers"),
    ("maneuvers/files", "maneuvers and records read from files"),
    ("src/trim", "trims and the tentative solution"),
    ("src/direct", "the direct problem and validation"),
    ("src/periodic", "the assembled periodic problem and its layouts"),
    ("src/inverse", "solving it: the solvers, limits, mesh sequencing"),
    ("src/baselines", "the marching methods"),
    ("src/report", "output files, summaries and plots"),
    ("src/study", "sweeps"),
    ("src/app", "the command line's problems"),
]
MAX_FILES = 16
INCLUDE = re.compile(r'^\s*#\s*include\s+"ifd/([^"]+)"')


def folder_of_include(path):
    """The repository folder of an `ifd/...` include path."""
    top = path.split("/")[0]
    folder = os.path.dirname(path)
    if top in ("residuals", "maneuvers"):
        return folder
    return "src/" + folder


def main():
    repo = sys.argv[1] if len(sys.argv) > 1 else "."
    rank = {folder: k for k, (folder, _) in enumerate(LAYERS)}
    problems = []
    for name in sorted(os.listdir(os.path.join(repo, "src"))):
        if os.path.isfile(os.path.join(repo, "src", name)) and \
                name != "CMakeLists.txt":
            problems.append(f"src/{name}: a file directly in src/ "
                            "(each belongs to a layer's folder)")
    for folder, _ in LAYERS:
        directory = os.path.join(repo, folder)
        if not os.path.isdir(directory):
            problems.append(f"{folder}: listed in LAYERS but missing")
            continue
        files = [f for f in sorted(os.listdir(directory))
                 if os.path.isfile(os.path.join(directory, f))]
        if len(files) > MAX_FILES:
            problems.append(f"{folder}: {len(files)} files, more than "
                            f"{MAX_FILES}: split it by concern")
        for f in files:
            if not f.endswith((".h", ".cc")):
                continue
            path = os.path.join(folder, f)
            with open(os.path.join(repo, path), encoding="utf-8") as text:
                for number, line in enumerate(text, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    target = folder_of_include(m.group(1))
                    if target not in rank:
                        problems.append(f"{path}:{number}: includes "
                                        f"{m.group(1)}, of no layer")
                    elif rank[target] > rank[folder]:
                        problems.append(
                            f"{path}:{number}: includes {m.group(1)}: "
                            f"{folder} may not include {target}, a higher "
                            "layer")
    for folder in sorted(_library_folders(repo)):
        if folder not in rank:
            problems.append(f"{folder}: a library folder of no layer "
                            "(add it to LAYERS in tools/check_layers.py)")
    for p in problems:
        print(p)
    print(f"check_layers: {len(LAYERS)} layers, "
          f"{len(problems)} problem(s)")
    return 1 if problems else 0


def _library_folders(repo):
    for top in ("src", "residuals", "maneuvers"):
        for directory, _, files in os.walk(os.path.join(repo, top)):
            if any(f.endswith((".h", ".cc")) for f in files):
                yield os.path.relpath(directory, repo)


if __name__ == "__main__":
    sys.exit(main())
