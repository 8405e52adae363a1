#!/usr/bin/python3
"""The dependency fence tried on this build's own rules (RULES.json, written by tests/CMakeLists.txt):
its owner table and the folders CMake found for each of the six dependencies.

On made-up build trees, one object per target of the owner table: where every target touches
only what it owns the fence passes; where one target that does not own a dependency includes one
of its real headers, the fence fails naming that target and that dependency. Each of the six is
tried alone, then every target against every dependency it does not own at once. A dependency
whose folder CMake could not tell from /usr/include (so unfenced) fails here instead of passing.

Usage: dependency_fence_self_test.py RULES.json   (exits 1 naming each check that failed)
"""
import json
import os
import subprocess
import sys
import tempfile

FENCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "dependency_fence.py")

# A header of each dependency, looked up in the folders the rules give it; spdlog's formatting
# (fmt) has a folder of its own.
HEADERS = {"box2d": ["box2d.h"], "hdf5": ["hdf5.h"], "mpi": ["mpi.h"], "nlohmann": ["json.hpp"],
           "cli11": ["CLI.hpp"], "spdlog": ["spdlog.h", "format.h"]}
# A target that must not touch each one, for the one-at-a-time cases.
WRONG_TARGET = {"box2d": "stickslip_spec", "hdf5": "stickslip_exec", "mpi": "stickslip_store",
                "nlohmann": "stickslip_app", "cli11": "stickslip_app", "spdlog": "stickslip_store"}


def headers_of(rules):
    """dependency -> its real headers (HEADERS), each found in one of its folders."""
    found = {}
    for dep, names in HEADERS.items():
        folders = [d for d in rules["dependencies"].get(dep, []) if d]
        if not folders:
            raise SystemExit(f"dependency_fence_self_test: {dep} has no folder of its own: it is not fenced")
        found[dep] = []
        for name in names:
            paths = [os.path.join(d, name) for d in folders if os.path.isfile(os.path.join(d, name))]
            if not paths:
                raise SystemExit(f"dependency_fence_self_test: no {name} in {dep}'s folders {folders}")
            found[dep].append(paths[0])
    return found


def fabricated_tree(root, rules, includes):
    """A build tree under `root` with the rules' owner table: per target an object whose depfile
    lists the headers of what it owns, and one object more per (target, dependency, header) in
    `includes`. Paths under the tree are written relative to the compile directory, as ccache
    writes them. Returns the rules file for the fence."""
    src, build = os.path.join(root, "src"), os.path.join(root, "build")
    commands = []

    def add_object(target, name, headers):
        source = os.path.join(src, target, name + ".cpp")
        os.makedirs(os.path.dirname(source), exist_ok=True)
        open(source, "w").close()
        obj = f"CMakeFiles/{target}.dir/{name}.cpp.o"
        os.makedirs(os.path.join(build, os.path.dirname(obj)), exist_ok=True)
        commands.append({"directory": build, "file": source, "command": f"/usr/bin/c++ -o {obj} -c {source}"})
        lines = [f"{obj}: \\", f" {os.path.relpath(source, build)} /usr/include/stdc-predef.h \\"]
        lines += [f" {h} \\" for h in headers]
        lines += [" /usr/include/c++/12/vector", ""]
        lines += [f"{h}:\n" for h in headers]  # -MP's empty rules, one per header
        with open(os.path.join(build, obj + ".d"), "w") as f:
            f.write("\n".join(lines))

    real = headers_of(rules)
    for target, owned in rules["owners"].items():
        add_object(target, "own", [h for dep in owned for h in real[dep]])
    for target, dep, header in includes:
        add_object(target, f"wrong_{dep}_{os.path.basename(header).replace('.', '_')}", [header])
    with open(os.path.join(build, "compile_commands.json"), "w") as f:
        json.dump(commands, f)
    made = dict(rules, source_dir=src, build_dir=build)
    path = os.path.join(build, "rules.json")
    with open(path, "w") as f:
        json.dump(made, f)
    return path


def fence(rules_path):
    return subprocess.run([sys.executable, FENCE, rules_path], capture_output=True, text=True)


def expected_line(rules, target, dep, header):
    owners = sorted(t for t, deps in rules["owners"].items() if dep in deps)
    name = f"wrong_{dep}_{os.path.basename(header).replace('.', '_')}"
    return f"{target}: {target}/{name}.cpp includes {header}: {dep} belongs to {', '.join(owners)}"


def main():
    with open(sys.argv[1]) as f:
        rules = json.load(f)
    real = headers_of(rules)
    failures = []

    with tempfile.TemporaryDirectory() as root:
        result = fence(fabricated_tree(root, rules, []))
        if result.returncode != 0:
            failures.append("every target touching only what it owns: the fence failed\n" + result.stdout)

    for dep, target in WRONG_TARGET.items():
        if dep in rules["owners"].get(target, []):
            failures.append(f"{target} owns {dep}: pick another wrong target for it")
            continue
        for header in real[dep]:
            with tempfile.TemporaryDirectory() as root:
                result = fence(fabricated_tree(root, rules, [(target, dep, header)]))
            want = expected_line(rules, target, dep, header)
            if result.returncode != 1 or want not in result.stdout.splitlines():
                failures.append(f"{target} including {header}: expected exit 1 and\n  {want}\n"
                                f"got exit {result.returncode}:\n{result.stdout}")
            else:
                print(f"ok: {want}")

    wrong = [(t, dep, h) for t, owned in rules["owners"].items() for dep in HEADERS if dep not in owned
             for h in real[dep]]
    with tempfile.TemporaryDirectory() as root:
        result = fence(fabricated_tree(root, rules, wrong))
    lines = set(result.stdout.splitlines()[1:])
    want = {expected_line(rules, t, dep, h) for t, dep, h in wrong}
    if result.returncode != 1 or lines != want:
        failures.append(f"all {len(want)} wrong includes at once: exit {result.returncode}, "
                        f"missed {sorted(want - lines)}, unexpected {sorted(lines - want)}")
    else:
        print(f"ok: each of {len(rules['owners'])} targets against each dependency it does not own: "
              f"{len(want)} violations, each named")

    if failures:
        print("dependency_fence_self_test: " + "\n".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
