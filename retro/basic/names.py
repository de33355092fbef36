"""The names compiled BASIC and its runtime share.

The compiler writes Python that refers to the run's namespace by name; the runtime
(``runtime.py``) fills that namespace.  The names both sides build on are here, once:

* ``CLOCK`` (``T``): 8080 T-states so far, a global the blocks add their costs to
  (``T += 37``); the machine's ``Clock`` (``retro/machine/clock.py``, whose ``KEY``
  this is) is attached to it;
* ``BUDGET`` (``TLIM``) and ``BREAK`` (``BRK``): past the budget a block calls
  ``BRK(line)``, which stops the run;
* ``STACK`` (``S``): the control stack, GOSUB return labels and FOR entries together;
* ``BLOCKS`` and ``BLOCK``: the block functions ``B0, B1, ...`` and their table, which
  the run loop steps through (``b = BLOCKS[b]()``); ``END()`` ends the program;
* ``builtin(name)``: the global of BASIC's function ``name`` (``F_LEFT_S`` for LEFT$);
* ``TYPE_TAG`` / ``TAG_TYPE``: a variable's type and the letter its global carries
  (``vs_X`` a single scalar, ``at_A`` a string array).

Every other global the compiled code calls (``INPUT``, ``CALL``, ``SADD`` ...) is put
in the namespace by ``Run``; ``tests/test_compiler.py`` compiles programs and checks
that each free name of their code is one the runtime provides.
"""

from ..machine.clock import KEY

CLOCK = KEY         # the machine's Clock keeps its count under this name
BUDGET = "TLIM"
BREAK = "BRK"
STACK = "S"
BLOCKS = "BLOCKS"
BLOCK = "B"
END = "END"
TYPE_TAG = {"int": "i", "sng": "s", "dbl": "d", "str": "t"}
TAG_TYPE = {tag: t for t, tag in TYPE_TAG.items()}


def builtin(name: str) -> str:
    """The namespace's name for BASIC's built-in function ``name``."""
    return "F_" + name.replace("$", "_S")
