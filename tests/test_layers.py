"""Imports point one way: no cycle between modules, no import up the layers.

Every ``import`` in ``retro/`` and ``plant/`` counts, at the top of a module or inside a
function (a function-level import is still a dependency).  The layers, bottom up:

    retro.hardware  <-  retro.numbers  <-  retro.machine  <-  retro.basic
    plant (physics only: no retro, no subprocesses)
    retro.recorders, retro.shaping  <-  retro.runspec  <-  retro.realengine
    <-  retro.session  <-  retro.experiment
    <-  retro.ident (computes)  <-  retro.report (draws)  <-  retro.cli, retro.tools
"""

import ast
from pathlib import Path

from conftest import REPO

# What each part may import (besides itself and the standard library / third parties).
# leaves that import nothing of retro: cliargs (the options' checks, for every CLI),
# linetrace (the line traces' file format), record (plain records, no dataclasses) and
# usercache (where derived things are kept between runs)
LOW = {"retro.hardware", "retro.cliargs", "retro.linetrace", "retro.record", "retro.usercache"}
ALLOWED = {
    "retro": set(),
    "retro.hardware": set(),
    "retro.cliargs": set(),
    "retro.linetrace": set(),
    "retro.record": set(),
    "retro.usercache": set(),
    "retro.numbers": LOW,
    "retro.machine": LOW | {"retro.numbers"},
    "retro.basic": LOW | {"retro.numbers", "retro.machine"},
    "plant": set(),
    "retro.recorders": LOW | {"retro.machine"},
    "retro.shaping": LOW | {"retro.numbers", "retro.basic"},
    "retro.real": LOW | {"retro.machine"},
    "retro.oracle": LOW | {"retro.machine", "retro.real"},
    # what a run is (RunSpec, Result) and its machine; the real binaries' engine
    "retro.runspec": LOW | {"retro.machine", "plant"},
    "retro.realengine": LOW | {"retro.runspec", "retro.recorders", "retro.oracle",
                               "retro.real"},
    "retro.session": LOW | {"retro", "retro.numbers", "retro.machine", "retro.basic", "plant",
                            "retro.recorders", "retro.runspec", "retro.realengine"},
    "retro.experiment": LOW | {"retro.session"},
    "retro.ident": LOW | {"retro.numbers", "retro.shaping", "retro.session", "retro.experiment",
                          "plant"},
    "retro.sweep": LOW | {"retro.numbers", "retro.basic", "retro.shaping", "retro.session",
                          "retro.report",
                          "retro.experiment", "retro.ident", "retro.recorders", "plant"},
    "retro.report": LOW | {"retro", "retro.numbers", "retro.shaping", "retro.session",
                           "retro.experiment", "retro.ident", "retro.recorders", "plant"},
}
# may import anything
TOP = {"retro.cli", "retro.cpmcli", "retro.runargs", "retro.tools", "retro.__main__"}
# The machine must not pull in the interpreter, identification must not draw, and the
# plant must not run programs.
FORBIDDEN_THIRD_PARTY = {
    "retro.machine": {"lark"},
    "retro.numbers": {"lark"},
    "retro.ident": {"matplotlib"},
    "plant": {"subprocess", "matplotlib"},
}


def _modules() -> dict[str, Path]:
    out = {}
    for pkg in ("retro", "plant"):
        for p in (REPO / pkg).rglob("*.py"):
            parts = list(p.relative_to(REPO).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts = parts[:-1]
            out[".".join(parts)] = p
    return out


MODULES = _modules()


def _imports(name: str, path: Path) -> list[tuple[str, int]]:
    """(module imported, line) for every import in the module, resolved to our modules."""
    is_pkg = path.name == "__init__.py"
    found = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [(a.name, node.lineno) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = name.split(".") if is_pkg else name.split(".")[:-1]
                base = base[:len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            subs = [f"{target}.{a.name}" for a in node.names if f"{target}.{a.name}" in MODULES]
            found += [(t, node.lineno) for t in subs] or [(target, node.lineno)]
    return found


def _part(module: str) -> str:
    parts = module.split(".")
    if parts[0] == "plant":
        return "plant"
    return ".".join(parts[:2])


def _edges():
    for name, path in sorted(MODULES.items()):
        for target, line in _imports(name, path):
            yield name, target, line


def _leaves() -> set[str]:
    """Parts that import nothing of retro or plant: any part of retro may use them."""
    importing = {_part(name) for name, target, _line in _edges()
                 if target.split(".")[0] in ("retro", "plant") and _part(target) != _part(name)}
    return {_part(name) for name in MODULES} - importing - {"plant", "retro"}


def test_no_module_imports_up_the_layers():
    wrong = []
    leaves = _leaves()
    for name, target, line in _edges():
        src, dst = _part(name), _part(target)
        if target.split(".")[0] not in ("retro", "plant") or src == dst or src in TOP:
            continue
        if dst in leaves and src != "plant":
            continue
        if src not in ALLOWED or dst not in ALLOWED[src]:
            wrong.append(f"{MODULES[name].relative_to(REPO)}:{line} imports {target}")
    assert not wrong, "\n".join(wrong)


def test_no_forbidden_library_below_its_layer():
    wrong = [f"{MODULES[name].relative_to(REPO)}:{line} imports {target}"
             for name, target, line in _edges()
             if target.split(".")[0] in FORBIDDEN_THIRD_PARTY.get(_part(name), ())]
    assert not wrong, "\n".join(wrong)


def test_nothing_imports_the_command_line():
    wrong = [f"{MODULES[name].relative_to(REPO)}:{line}" for name, target, line in _edges()
             if target == "retro.cli" and _part(name) not in TOP]
    assert not wrong, "\n".join(wrong)


def test_no_import_cycle():
    graph: dict[str, set[str]] = {name: set() for name in MODULES}
    for name, target, _line in _edges():
        if target in MODULES and target != name and not name.startswith(target + "."):
            graph[name].add(target)          # a module's own package is not a cycle
    cycles = _strongly_connected(graph)
    assert not cycles, "\n".join(" <-> ".join(c) for c in cycles)


def _strongly_connected(graph: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's components of more than one module (iterative)."""
    index, low, on, stack, out = {}, {}, set(), [], []
    counter = 0
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(graph[w]))))
                    break
                if w in on:
                    low[v] = min(low[v], index[w])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on.discard(w)
                        comp.append(w)
                        if w == v:
                            break
                    if len(comp) > 1:
                        out.append(sorted(comp))
    return out


def test_the_checker_sees_a_cycle_and_an_upward_import():
    assert _strongly_connected({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": set()}) == [
        ["a", "b", "c"]]
    assert "retro.basic" not in ALLOWED["retro.machine"]
    assert any(t == "retro.numbers.mbf" for t, _ in _imports(
        "retro.basic.compiler", MODULES["retro.basic.compiler"]))


def test_the_plant_reads_its_pots_with_the_machine_s_a_d_coding():
    import numpy as np

    from plant import sensors
    from retro import hardware

    assert (sensors.ADC_FULL_SCALE, sensors.ADC_STEPS) == (hardware.ADC_FULL_SCALE,
                                                            hardware.ADC_STEPS)
    volts = np.concatenate([np.linspace(-11, 11, 20001),
                            (np.arange(-130, 131) + 0.5) * hardware.ADC_LSB])   # the ties
    assert [sensors.adc_byte(v) for v in volts] == [hardware.volts_to_byte(v) for v in volts]


def test_the_hand_uses_only_the_plant_s_public_api():
    """byhand.py moves the arm through ``Arm.sync``, ``back_drive`` and friends: no private
    attribute of another object, none of the arm's insides (axes, pots, start, anchor)."""
    tree = ast.parse(MODULES["retro.machine.byhand"].read_text(encoding="utf-8"))
    wrong = sorted({f"line {n.lineno}: .{n.attr}" for n in ast.walk(tree)
                    if isinstance(n, ast.Attribute)
                    and ((n.attr.startswith("_") and not n.attr.startswith("__")
                          and not (isinstance(n.value, ast.Name) and n.value.id in ("self", "cls")))
                         or n.attr in ("axes", "pots", "start", "anchor", "cmd", "enabled"))})
    assert not wrong, "\n".join(wrong)


def test_importing_a_layer_loads_nothing_above_it():
    """In a fresh interpreter: the machine loads neither the interpreter nor Lark, and the
    plant loads nothing of retro."""
    import subprocess
    import sys

    code = ("import sys, importlib; importlib.import_module(sys.argv[1]); "
            "print(' '.join(sorted(m for m in sys.modules if m.split('.')[0] in "
            "('retro', 'plant', 'lark'))))")
    for module, forbidden in (("retro.machine.computer", ("retro.basic", "lark", "plant")),
                              ("retro.machine.byhand", ("retro.basic", "lark")),
                              ("plant", ("retro",)),
                              ("retro.numbers.values", ("retro.basic", "retro.machine"))):
        loaded = subprocess.run([sys.executable, "-c", code, module], capture_output=True,
                                text=True, cwd=REPO, check=True).stdout.split()
        assert not [m for m in loaded if m.split(".")[0] in forbidden
                    or any(m == f or m.startswith(f + ".") for f in forbidden)], (module, loaded)


def test_no_pyplot_anywhere():
    """matplotlib's object API only: pyplot's global state is never imported."""
    wrong = [f"{MODULES[name].relative_to(REPO)}:{line}" for name, target, line in _edges()
             if target == "matplotlib.pyplot" or target.startswith("matplotlib.pyplot.")]
    assert not wrong, "\n".join(wrong)
