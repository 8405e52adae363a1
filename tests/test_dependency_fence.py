"""Unit tests of tests/dependency_fence.py on a made-up build tree: two targets, their compile
commands and dependency files, and a dependency folder reached through a symlink."""

import json
import os
import subprocess
import sys

FENCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "dependency_fence.py")


def build_tree(tmp_path, headers_of):
    """A build tree whose objects (target -> headers their compile opened) have depfiles."""
    src, build, dep = tmp_path / "src", tmp_path / "build", tmp_path / "usr" / "include" / "box2d"
    for d in (src, build, dep):
        d.mkdir(parents=True)
    (dep / "box2d.h").write_text("")
    os.symlink(dep, tmp_path / "box2d_link")  # another include path to the same folder
    commands = []
    for target, headers in headers_of.items():
        source = src / f"{target}.cpp"
        source.write_text("")
        obj = f"CMakeFiles/{target}.dir/{target}.cpp.o"
        commands.append({"directory": str(build), "file": str(source),
                         "command": f"/usr/bin/c++ -MD -MT {obj} -MF {obj}.d -o {obj} -c {source}"})
        if headers is not None:
            (build / f"CMakeFiles/{target}.dir").mkdir(parents=True)
            lines = [f"{obj}: \\", f" {source} /usr/include/stdc-predef.h \\"]
            lines += [f" {tmp_path / h} \\" for h in headers]
            (build / f"{obj}.d").write_text("\n".join(lines) + "\n /usr/include/c++/12/vector\n")
    (build / "compile_commands.json").write_text(json.dumps(commands))
    rules = {"source_dir": str(src), "build_dir": str(build),
             "dependencies": {"box2d": [str(dep)]}, "owners": {"core": ["box2d"], "analysis": []}}
    (build / "rules.json").write_text(json.dumps(rules))
    return build / "rules.json"


def fence(rules):
    return subprocess.run([sys.executable, FENCE, str(rules)], capture_output=True, text=True)


def test_owner_may_include_its_dependency(tmp_path):
    result = fence(build_tree(tmp_path, {"core": ["usr/include/box2d/box2d.h"], "analysis": []}))
    assert result.returncode == 0, result.stdout
    assert "2 targets" in result.stdout


def test_other_target_including_it_fails_naming_target_source_and_header(tmp_path):
    result = fence(build_tree(tmp_path, {"core": [], "analysis": ["usr/include/box2d/box2d.h"]}))
    assert result.returncode == 1
    assert "analysis: analysis.cpp includes" in result.stdout
    assert "box2d/box2d.h: box2d belongs to core" in result.stdout


def test_a_symlinked_include_path_is_no_way_around(tmp_path):
    result = fence(build_tree(tmp_path, {"core": [], "analysis": ["box2d_link/box2d.h"]}))
    assert result.returncode == 1
    assert "box2d belongs to core" in result.stdout


def test_a_target_without_rules_owns_nothing(tmp_path):
    result = fence(build_tree(tmp_path, {"core": [], "newcomer": ["usr/include/box2d/box2d.h"]}))
    assert result.returncode == 1
    assert "newcomer: newcomer.cpp includes" in result.stdout


def test_an_unbuilt_tree_fails_instead_of_passing(tmp_path):
    result = fence(build_tree(tmp_path, {"core": None, "analysis": []}))
    assert result.returncode == 1
    assert "not built" in result.stdout
