#!/usr/bin/env python3
"""Fails when a source file includes a header from a layer above its own.

The core's folders are ordered in core/layers.txt, lowest first: a file under core/FOLDER/ may
include "core/F/..." only for F at or below FOLDER. core/ includes nothing from ui/ or app/, and
ui/ nothing from app/. ui/session/ (the explorer's GL-free core) includes only core/ and
ui/session/ headers, and no ImGui, GLFW or OpenGL header. A .h/.cpp file directly in core/, or in a folder layers.txt does not name,
is an error too, so a new folder has to take its place in the order before it is used.

Usage: check_layers.py ROOT          check the tree at ROOT (prints each violation)
       check_layers.py --self-test   check that a planted violation of each kind is found
"""
import pathlib
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.MULTILINE)
SYSTEM_INCLUDE = re.compile(r'^\s*#\s*include\s*<([^>]+)>', re.MULTILINE)
# Headers of the window toolkit, which the GL-free parts must not see.
UI_TOOLKIT = re.compile(r'^(imgui|GLFW/|GL/|glad|backends/)')
SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc"}


def read_layers(root):
    lines = (root / "core" / "layers.txt").read_text().splitlines()
    names = [l.strip() for l in lines if l.strip() and not l.lstrip().startswith("#")]
    return {name: rank for rank, name in enumerate(names)}


def violations(root):
    root = pathlib.Path(root)
    layers = read_layers(root)
    found = []
    for path in sorted(root.rglob("*")):
        if path.suffix not in SOURCE_SUFFIXES or not path.is_file():
            continue
        rel = path.relative_to(root)
        top = rel.parts[0]
        if top not in ("core", "ui", "app"):
            continue
        own_rank = None
        if top == "core":
            folder = rel.parts[1] if len(rel.parts) > 2 else None
            if folder not in layers:
                found.append(f"{rel}: not in a folder that core/layers.txt orders")
                continue
            own_rank = layers[folder]
        text = path.read_text(errors="replace")
        gl_free = top == "core" or rel.parts[:2] == ("ui", "session")
        for target in SYSTEM_INCLUDE.findall(text) + INCLUDE.findall(text):
            if gl_free and UI_TOOLKIT.match(target):
                found.append(f"{rel}: includes {target}: {'/'.join(rel.parts[:2 if top == 'ui' else 1])}/ needs no window toolkit")
        for target in INCLUDE.findall(text):
            parts = target.split("/")
            if top == "ui" and rel.parts[1] == "session" and not (
                    parts[0] == "core" or parts[:2] == ["ui", "session"] or len(parts) == 1):
                found.append(f"{rel}: includes {target}: ui/session/ sees only core/ and ui/session/")
            elif top == "core" and parts[0] in ("ui", "app"):
                found.append(f"{rel}: includes {target}: core/ knows nothing of {parts[0]}/")
            elif top == "ui" and parts[0] == "app":
                found.append(f"{rel}: includes {target}: ui/ knows nothing of app/")
            elif top == "core" and parts[0] == "core" and len(parts) > 2:
                other = parts[1]
                if other not in layers:
                    found.append(f"{rel}: includes {target} from an unordered folder")
                elif layers[other] > own_rank:
                    found.append(f"{rel}: includes {target}: {other}/ is above {rel.parts[1]}/")
    return found


def self_test():
    planted = {
        "core/low/a.h": '#include "core/high/b.h"\n',      # a lower layer reaching up
        "core/high/b.h": '#include "core/low/ok.h"\n',     # fine
        "core/low/ok.h": "\n",
        "core/stray.h": "\n",                               # not in any folder
        "core/low/c.cpp": '#include "ui/gl.h"\n',           # core seeing the UI
        "ui/d.cpp": '#include "app/main.h"\n',              # the UI seeing an executable
        "ui/session/e.cpp": '#include "ui/panes.h"\n',     # the GL-free core seeing the UI
        "ui/session/f.h": '#include <imgui.h>\n',          # ... or the window toolkit
        "ui/session/ok.cpp": '#include "ok.h"\n#include "ui/session/f.h"\n#include "core/low/ok.h"\n',
        "core/high/g.cpp": '#include <GLFW/glfw3.h>\n',    # core seeing the toolkit
        "ui/h.cpp": '#include <imgui.h>\n#include "ui/session/f.h"\n',  # fine for the UI
    }
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        (root / "core").mkdir()
        (root / "core" / "layers.txt").write_text("# order\nlow\nhigh\n")
        for name, text in planted.items():
            (root / name).parent.mkdir(parents=True, exist_ok=True)
            (root / name).write_text(text)
        found = violations(root)
    expected = ["core/low/a.h", "core/stray.h", "core/low/c.cpp", "ui/d.cpp", "ui/session/e.cpp",
                "ui/session/f.h", "core/high/g.cpp"]
    missing = [e for e in expected if not any(f.startswith(e + ":") for f in found)]
    if missing or len(found) != len(expected):
        print("self-test: expected violations in", expected, "found", found)
        return 1
    print(f"self-test: all {len(expected)} planted violations found")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2:
        print(__doc__)
        return 2
    found = violations(argv[1])
    for line in found:
        print(line)
    print(f"layers: {len(found)} violation(s)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
