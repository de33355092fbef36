"""The compiler's structure: an explicit statement table, all its state declared up
front, and the names its code uses all provided by the runtime."""

import ast
import builtins
import io
from pathlib import Path

import pytest
from conftest import REPO, SHARED

from retro.basic import Console, Run, model, names, parse_program
from retro.basic.compiler import ProgramCompiler
from retro.basic.handlers import HANDLERS
from retro.machine.clock import Clock
from retro.machine.computer import Machine

PROGRAMS = sorted([*REPO.glob("basic_src/*.BAS"), *REPO.glob("tests/corpus/*.bas"),
                   *(SHARED / "conformance").glob("*.bas")])


def _compile(path: Path, dialect: str):
    c = ProgramCompiler(parse_program(path.read_text(encoding="latin-1"), path.name), dialect)
    declared = set(vars(c))
    try:
        return c, declared, c.compile()
    except Exception:           # a BASCOM refusal: the state is still checked
        return c, declared, None


def test_every_statement_of_the_model_has_a_handler():
    statements = {cls for cls in vars(model).values()
                  if isinstance(cls, type) and issubclass(cls, model.Stmt)
                  and cls is not model.Stmt}
    assert statements - set(HANDLERS) == set()
    assert all(callable(h) for h in HANDLERS.values())


@pytest.mark.parametrize("dialect", ["bascom", "mbasic"])
def test_the_compiler_declares_all_its_state_in_init_and_its_code_names_exist(dialect):
    provided = set(Run(_compile(PROGRAMS[0], dialect)[2], dialect,
                       Console(out=io.StringIO(), lines=iter([])), machine=Machine()).ns)
    compiled_any = 0
    for path in PROGRAMS:
        c, declared, compiled = _compile(path, dialect)
        assert set(vars(c)) == declared, (path.name, set(vars(c)) - declared)
        if compiled is None:
            continue
        compiled_any += 1
        tree = ast.parse(compiled.source)
        defined = {n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)}
        defined |= {a.arg for n in ast.walk(tree) if isinstance(n, ast.arguments)
                    for a in n.args + n.kwonlyargs}
        defined |= {t.id for n in ast.walk(tree) if isinstance(n, (ast.Assign, ast.AugAssign))
                    for t in (n.targets if isinstance(n, ast.Assign) else [n.target])
                    if isinstance(t, ast.Name)}
        defined |= {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)
                    and isinstance(n.ctx, ast.Store)}
        defined |= {n.name for n in ast.walk(tree)      # except ... as _e (DEF FN's body)
                    if isinstance(n, ast.ExceptHandler) and n.name}
        program_names = (set(compiled.scalars) | set(compiled.arrays) | set(compiled.constants)
                         | {f.pyname for f in compiled.functions.values()}
                         | {n for fl in compiled.for_loops.values()
                            for n in (fl.get("id"), fl.get("lim"), fl.get("step"), fl.get("sgn"))
                            if n})
        used = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)
                and isinstance(n.ctx, ast.Load)}
        free = used - defined - program_names - set(dir(builtins))
        assert free <= provided, (path.name, sorted(free - provided))
    assert compiled_any >= 80


def test_the_shared_names():
    assert Clock.KEY == names.CLOCK
    assert names.builtin("LEFT$") == "F_LEFT_S"
    src = ProgramCompiler(parse_program("10 PRINT 1\n20 GOTO 10\n"), "bascom").compile().source
    assert f"{names.CLOCK} += " in src and f"if {names.CLOCK} > {names.BUDGET}: " in src
    assert f"{names.BLOCKS} = [{names.BLOCK}0" in src
