"""What the compiler makes of a program: plain data, light to import.

Kept apart from the compiler so that a cached program (retro/basic/cache.py) is
unpickled without importing the parser, Lark or the compiler.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class UserFunction:
    pyname: str               # the global the call sites use
    impl: str                 # the Python function a DEF installs
    type: str
    param_types: list[str]
    defined: bool = False


@dataclass
class CompiledProgram:
    source: str
    pylines: list[int]            # BASIC line of each line of ``source``
    scalars: dict[str, str]       # python name -> type
    arrays: dict[str, tuple[str, str]]   # python name -> (BASIC name, type)
    constants: dict[str, object]
    for_loops: dict[str, dict]
    data: list[tuple[int, str]]   # (line, item text) in program order
    calls: list[tuple[str, int, int]] # (routine, argument count, line)
    start_label: int
    line_labels: dict[int, int]
    functions: dict[str, UserFunction] = field(default_factory=dict)
    lines: list[int] = field(default_factory=list)   # every line number, in order
    # error trapping (programs with ON ERROR): each statement's block and line, and the
    # statement each block belongs to
    stmt_entries: list[tuple[int, int]] = field(default_factory=list)
    owners: dict[int, int | None] = field(default_factory=dict)
    switches: frozenset = frozenset()
    load_messages: list[str] = field(default_factory=list)   # MBASIC's, at LOAD
    text_bytes: int = 0           # MBASIC: the crunched program's bytes (memory.py)
    literals: frozenset = frozenset()   # string constants and DATA text: no string space
    code: object = None           # the compiled ``source`` (a code object), once made
    startup: int = 0              # T-states before the first line (BASCOM: BRUN's)

    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        state["code"] = None          # a code object does not pickle: it is made again
        return state
