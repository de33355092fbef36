"""Shared test fixtures: where ../shared is, and running a program in-process."""

import os
import re
import sys
import tempfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"
# compiled programs are cached per user (retro/basic/cache.py): the tests keep their own
os.environ.setdefault("RETRO_CACHE_DIR", tempfile.mkdtemp(prefix="retro-test-cache-"))


def run_basic(program: Path, dialect: str = "bascom", input_path: Path | None = None,
              max_virtual_seconds: float = 3600.0, *, plant: str = "none",
              adc: dict | None = None, events: Path | None = None, chart: Path | None = None,
              csv: Path | None = None, html: Path | None = None, sample_ms: float = 5.0,
              tail_s: float = 2.0, **spec):
    """(exit status, stdout text) of ``retro run`` in this process, through the Session.

    ``adc``: bench volts by channel (``--adc``); ``events``, ``chart``, ``csv``, ``html``:
    the files of ``--events``, ``--chart``, ``--csv`` and ``--html``; the rest are
    ``RunSpec`` fields.  The
    messages ``retro run`` prints on stderr are printed there too.
    """
    from retro.machine.adc import ConstantSource
    from retro.session import (
        EventsCSV,
        HtmlPage,
        RunSpec,
        SamplesCSV,
        Session,
        SessionError,
        StripChart,
    )

    recorders = [EventsCSV(events)] if events is not None else []
    arm_records = plant != "none" and any(p is not None for p in (chart, csv, html))
    if arm_records and csv is not None:
        recorders.append(SamplesCSV(csv))
    if arm_records and chart is not None:
        recorders.append(StripChart(chart))
    if html is not None:
        recorders.append(HtmlPage(html, title=Path(program).name))
    source = ConstantSource(adc) if plant == "none" else None
    try:
        session = Session(RunSpec(
            Path(program), dialect, plant=plant, source=source, recorders=recorders,
            inputs=Path(input_path) if input_path is not None else [],
            sample_ms=sample_ms if arm_records else None, tail_s=tail_s if arm_records else 0,
            max_virtual_seconds=max_virtual_seconds, **spec))
    except SessionError as exc:
        print("\n".join(exc.report), file=sys.stderr)
        return exc.status, ""
    result = session.run()
    if result.notice is not None:
        print(f"retro: {result.notice}", file=sys.stderr)
    return result.status, result.stdout


# what the runtimes print when an error ends a run (STOP's Break is no error)
BASCOM_ERROR = re.compile(r"^[A-Z?].* at (address [0-9A-F]{4}|line \d+)$", re.M)
MBASIC_ERROR = re.compile(r"^[A-Z].* in \d+$", re.M)


def expected_status(text: str, dialect: str) -> int:
    """The exit status ``retro run`` owes a real binary's console output ``text``: 1 when
    the run ended with an error message, else 0."""
    if dialect == "bascom":          # the message may wrap (WIDTH): join the lines
        hits = len(re.findall(r" at (address [0-9A-F]{4}|line \d+)| - No Line Number",
                              text.replace("\n", "")))
        stops = len(re.findall(r"^STOP at (address|line)", text, re.M))
        return 1 if hits > stops else 0
    if any(not m.group(0).startswith("Break in") for m in MBASIC_ERROR.finditer(text)):
        return 1
    # under a small WIDTH the message wraps: its lines joined end with it
    from retro.basic.errors import MESSAGES
    joined = text.replace("\n", "")
    if any(re.search(re.escape(msg) + r" in \d+$", joined) for _n, msg in MESSAGES.values()):
        return 1
    # an error with no line (CHAIN to a line the new program lacks: in direct mode);
    # MBASIC's Overflow and Division by zero are warnings, the run goes on
    last = text.rstrip("\n").rsplit("\n", 1)[-1]
    return 1 if any(last == msg for _n, msg in MESSAGES.values()
                    if msg not in ("Overflow", "Division by zero")) else 0


_ADDRESS = re.compile("".join(c + "\n?" for c in " at address ") + "([0-9A-F]\n?){4}")


def normalise_address(text: str) -> str:
    """BASCOM's ``at address hhhh`` (ours is our own layout's) made comparable.  The
    message may wrap (WIDTH), so line ends may fall inside it."""
    return _ADDRESS.sub(lambda m: re.sub("[0-9A-F]", "X", m.group(0)), text)


@pytest.fixture
def shared() -> Path:
    if not SHARED.is_dir():
        pytest.fail(f"../shared is missing next to the repository ({SHARED})")
    return SHARED
