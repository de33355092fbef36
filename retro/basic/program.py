"""What the compiler makes of a program: plain data, light to import.

Kept apart from the compiler so that a cached program (retro/basic/cache.py) is
unpickled without importing the parser, Lark or the compiler.
"""

from __future__ import annotations

from ..record import Record


class UserFunction(Record):
    _fields = ("pyname", "impl", "type", "param_types", "defined")

    def __init__(self, pyname: str, impl: str, type: str, param_types: list[str],
                 defined: bool = False):
        self.pyname = pyname              # the global the call sites use
        self.impl = impl                  # the Python function a DEF installs
        self.type = type
        self.param_types = param_types
        self.defined = defined


class CompiledProgram(Record):
    _fields = ("source", "pylines", "scalars", "arrays", "constants", "for_loops", "data",
               "calls", "start_label", "line_labels", "functions", "lines", "stmt_entries",
               "owners", "switches", "load_messages", "text_bytes", "literals", "code",
               "startup", "layout", "static_dims")

    def __init__(self, source: str, pylines: list[int], scalars: dict[str, str],
                 arrays: dict[str, tuple[str, str]], constants: dict[str, object],
                 for_loops: dict[str, dict], data: list[tuple[int, str]],
                 calls: list[tuple[str, int, int]], start_label: int,
                 line_labels: dict[int, int], functions: dict[str, UserFunction] | None = None,
                 lines: list[int] | None = None,
                 stmt_entries: list[tuple[int, int]] | None = None,
                 owners: dict[int, int | None] | None = None,
                 switches: frozenset = frozenset(), load_messages: list[str] | None = None,
                 text_bytes: int = 0, literals: frozenset = frozenset(), code: object = None,
                 startup: int = 0, layout: dict | None = None,
                 static_dims: dict | None = None):
        self.source = source
        self.pylines = pylines            # BASIC line of each line of ``source``
        self.scalars = scalars            # python name -> type
        self.arrays = arrays              # python name -> (BASIC name, type)
        self.constants = constants
        self.for_loops = for_loops
        self.data = data                  # (line, item text) in program order
        self.calls = calls                # (routine, argument count, line)
        self.start_label = start_label
        self.line_labels = line_labels
        self.functions = {} if functions is None else functions
        self.lines = [] if lines is None else lines      # every line number, in order
        # error trapping (programs with ON ERROR): each statement's block and line, and
        # the statement each block belongs to
        self.stmt_entries = [] if stmt_entries is None else stmt_entries
        self.owners = {} if owners is None else owners
        self.switches = switches
        self.load_messages = [] if load_messages is None else load_messages  # MBASIC's
        self.text_bytes = text_bytes      # MBASIC: the crunched program's bytes (memory.py)
        self.literals = literals          # string constants and DATA text: no string space
        self.code = code                  # the compiled ``source`` (a code object), once made
        self.startup = startup            # T-states before the first line (BASCOM: BRUN's)
        self.layout = layout              # BASCOM: the linked program's memory (codesize.py)
        # BASCOM: each DIMmed array's bounds; its compiler lays them out, the DIM line
        # makes no code (a DIM run again keeps the elements: tests/corpus/l6_dim_again)
        self.static_dims = {} if static_dims is None else static_dims

    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        state["code"] = None          # a code object does not pickle: it is made again
        return state
