"""Straight-line Python blocks with labels: the shape compiled BASIC takes.

Each block becomes one Python function that runs a run of statements and returns the
label of the next block; the runner loops ``b = blocks[b]()``.  Labels are small ints
that index the block table.  Every emitted Python line remembers its BASIC line, so
an error raised anywhere can be reported ``in <line>``.  Pending T-state costs are
added to the clock once per straight run, and before anything that looks at the clock.
"""

from __future__ import annotations

from .names import BLOCK, BLOCKS, BREAK, BUDGET, CLOCK, END


class Emitter:
    def __init__(self):
        self.blocks: list[list[tuple[str, int]]] = []   # label -> [(python line, basic line)]
        self.current: list[tuple[str, int]] | None = None
        self.indent = 1
        self.pending = 0            # T-states not yet added to the clock
        self.reachable = True
        self.basic_line = 0
        self.owner: int | None = None       # the statement being compiled (error trapping)
        self.owners: dict[int, int | None] = {}   # label -> the statement that placed it
        self.site = None            # the last by-value cost term emitted (exprsite.one_pass)

    # -- labels and blocks
    def new_label(self) -> int:
        self.blocks.append([])
        return len(self.blocks) - 1

    def place(self, label: int) -> None:
        """Start block ``label`` here; the running block falls through into it."""
        if self.indent != 1:
            raise RuntimeError("a label inside nested code")
        if self.current is not None and self.reachable:
            self.jump(label, check=False)
        self.current = self.blocks[label]
        self.owners[label] = self.owner
        self.reachable = True

    # -- code
    def emit(self, code: str) -> None:
        if self.current is None:
            return
        pad = "    " * self.indent
        for part in code.split("\n"):
            self.current.append((pad + part, self.basic_line))

    def mark_site(self, term: str) -> None:
        """The line just emitted is ``T += term``, a by-value cost exprsite may merge
        into the value's evaluation."""
        if self.current is not None:
            self.site = (self.current, len(self.current) - 1, self.indent, term)

    def cost(self, tstates: int) -> None:
        self.pending += tstates

    def flush(self) -> None:
        if self.pending:
            self.emit(f"{CLOCK} += {self.pending}")
            self.pending = 0

    def jump(self, label: int | str, check: bool = True) -> None:
        """Leave the block for ``label`` (an int, or Python text giving one)."""
        self.flush()
        if check:
            self.emit(f"if {CLOCK} > {BUDGET}: {BREAK}({self.basic_line})")
        self.emit(f"return {label}")
        if self.indent == 1:
            self.reachable = False

    def open(self, header: str) -> None:
        """``if ...:`` and friends: nested code follows until ``close``."""
        self.flush()
        self.emit(header)
        self.indent += 1

    def close(self) -> None:
        self.flush()
        if self.current is not None and self.current and self.current[-1][0].rstrip().endswith(":"):
            self.emit("pass")
        self.indent -= 1

    # -- output
    def source(self, global_names: list[str]) -> tuple[str, list[int]]:
        """Module text defining B0, B1, ... and the BASIC line of each Python line."""
        out: list[str] = []
        where: list[int] = []
        decl = f"    global {CLOCK}" + "".join(", " + n for n in global_names)
        for label, body in enumerate(self.blocks):
            out.append(f"def {BLOCK}{label}():")
            where.append(0)
            out.append(decl)
            where.append(0)
            if not body:
                body = [(f"    return {END}()", 0)]
            elif _loops_on_itself(body, label):
                # a block that jumps to its own start (an empty FOR's NEXT, a delay
                # loop) loops in place: ``return label`` -> ``continue``, without a
                # round trip through the runner per pass (the same code runs)
                out.append("    while True:")
                where.append(0)
                back = f"return {label}"
                body = [("    " + (text[:len(text) - len(back)] + "continue"
                                   if text.strip() == back else text), line)
                        for text, line in body]
            for text, line in body:
                out.append(text)
                where.append(line)
        out.append(f"{BLOCKS} = [" + ", ".join(f"{BLOCK}{i}" for i in range(len(self.blocks)))
                   + "]")
        where.append(0)
        return "\n".join(out) + "\n", where


def _loops_on_itself(body: list[tuple[str, int]], label: int) -> bool:
    """Whether block ``label`` has a ``return label`` and no Python loop of its own
    (inside one, ``continue`` would mean that loop)."""
    back = f"return {label}"
    found = False
    for text, _ in body:
        code = text.strip()
        if code == back:
            found = True
        elif code.startswith(("for ", "while ", "async ")):
            return False
    return found
