"""``model``, imported on first use.

A run from the compile cache needs the cost modules' run-time functions only
(``bascomcost.cina``, ``exprcost.SC``, ...); importing ``model`` with them would make
its sixty dataclasses, a third of ``retro run``'s start-up, for nothing.  The cost
modules' compile-time code reads ``model`` through this stand-in instead.
"""

from __future__ import annotations


class _Model:
    def __getattr__(self, name):
        from . import model
        return getattr(model, name)


model = _Model()
