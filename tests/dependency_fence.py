#!/usr/bin/python3
"""The dependency fence: no target's code touches a header of a dependency it does not own.

Reads what the compiler saw, not what the include path allows: every object of the build has a
GCC dependency file beside it (OBJECT.o.d, from CMake's -MD) listing each header the compile
opened, through any include path, directly or through another header. The rules file (written
by tests/CMakeLists.txt at configure time) says where each dependency's headers live, taken
from what find_package found, and which dependencies each target owns. A target not named
there owns none.

Usage: dependency_fence.py RULES.json   (after a full build; exits 1 listing each violation)
"""
import json
import os
import shlex
import sys


def objects_of_build(build_dir):
    """(target, object path, compile directory) for every compile of the build, from
    compile_commands.json, so objects left behind by a file since moved or deleted are not read."""
    with open(os.path.join(build_dir, "compile_commands.json")) as f:
        commands = json.load(f)
    objects = []
    for c in commands:
        words = shlex.split(c["command"])
        output = os.path.normpath(os.path.join(c["directory"], words[words.index("-o") + 1]))
        parts = output.split(os.sep)
        dirs = [p for p in parts if p.endswith(".dir")]
        if "CMakeFiles" not in parts or not dirs:
            raise SystemExit(f"dependency_fence: cannot tell the target of {output}")
        objects.append((dirs[-1][: -len(".dir")], output, c["directory"]))
    return objects


def read_depfile(path, directory):
    """The source and the headers of one GCC dependency file, in the order the compile met them.
    A relative path is relative to the compile's directory (ccache's CCACHE_BASEDIR writes them
    so), not to where the fence runs."""
    with open(path) as f:
        text = f.read().replace("\\\n", " ")
    rule = text.split("\n\n")[0]  # later rules are -MP's empty ones, one per header
    _, _, prerequisites = rule.partition(": ")
    words = [w.replace("\\ ", " ") for w in prerequisites.replace("\\ ", "\0").split()]
    words = [os.path.normpath(os.path.join(directory, w.replace("\0", " "))) for w in words]
    return words[0], words[1:]


def owner_of(header, folders):
    """The dependency whose folder holds `header`, or None. Both sides are real paths, so a
    symlinked include folder (/usr/include/x86_64-linux-gnu/openmpi, say) is the same one."""
    real = os.path.realpath(header)
    for dependency, dirs in folders.items():
        if any(real.startswith(d + os.sep) for d in dirs):
            return dependency
    return None


def violations(rules):
    folders = {dep: [os.path.realpath(d) for d in dirs] for dep, dirs in rules["dependencies"].items()}
    owns = rules["owners"]
    found, unbuilt, seen = [], [], set()
    for target, obj, directory in objects_of_build(rules["build_dir"]):
        depfile = obj + ".d"
        if not os.path.exists(depfile):
            unbuilt.append(obj)
            continue
        seen.add(target)
        source, headers = read_depfile(depfile, directory)
        touched = {}
        for h in headers:
            dep = owner_of(h, folders)
            if dep and dep not in owns.get(target, []):
                touched.setdefault(dep, []).append(h)
        for dep, hs in touched.items():
            owners = sorted(t for t, deps in owns.items() if dep in deps)
            found.append(f"{target}: {os.path.relpath(source, rules['source_dir'])} includes {hs[0]}"
                         + (f" (+{len(hs) - 1} more)" if len(hs) > 1 else "")
                         + f": {dep} belongs to {', '.join(owners) or 'no target'}")
    return found, unbuilt, seen


def main():
    with open(sys.argv[1]) as f:
        rules = json.load(f)
    found, unbuilt, seen = violations(rules)
    if unbuilt:
        print(f"dependency_fence: {len(unbuilt)} objects not built (build everything first), e.g. {unbuilt[0]}")
        if os.path.exists(os.path.join(rules["build_dir"], "build.ninja")):
            print("dependency_fence: Ninja reads each depfile into .ninja_deps and deletes it; "
                  "this fence reads the Makefile generator's build trees (.ci/setup)")
        return 1
    # A rule for a target that compiled nothing means the map from objects to targets is wrong.
    missing = sorted(t for t, deps in rules["owners"].items() if deps and t not in seen)
    if missing:
        print("dependency_fence: owners with no compiled object: " + ", ".join(missing))
        return 1
    if found:
        print(f"dependency_fence: {len(found)} violations (target: source includes header: owner)")
        print("\n".join(found))
        return 1
    print(f"dependency_fence: {len(seen)} targets, each touches only the dependencies it owns")
    return 0


if __name__ == "__main__":
    sys.exit(main())
