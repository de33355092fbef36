"""The recorders a ``RunSpec`` takes: each ``start(session)`` once the machine and the
run are built, and ``finish(session, result)`` after the run (``retro/session.py``).

Any object with those two methods will do; these write what ``retro run``'s options ask
for (``--events``, ``--vcd``, ``--csv``, ``--chart``, ``--html``).  A ``start`` that
cannot begin raises ValueError (the Session reports it as a usage error).
"""

from __future__ import annotations

from pathlib import Path

from ..record import Record


class _PathRecorder(Record):
    _fields = ("path",)

    def __init__(self, path: Path):
        self.path = path


class EventsCSV(_PathRecorder):
    """Every IN and OUT of the run as CSV (``retro/recorders/events.py``)."""

    def start(self, session) -> None:
        from .events import EventRecorder
        self._rec = EventRecorder(session.machine)

    def finish(self, session, result) -> None:
        self._rec.write_csv(self.path)


class LineTraceCSV(_PathRecorder):
    """The T-state at which each BASIC line started, as the oracle's ``.lines.csv``
    (``tstates,line``; ``retro/linetrace.py``); needs ``RunSpec(line_trace=True)``."""

    def start(self, session) -> None:
        pass

    def finish(self, session, result) -> None:
        from ..linetrace import write_lines
        write_lines(self.path, result.line_starts)


class VCDFile(_PathRecorder):
    """A Value Change Dump of the 8255's lines (``retro/recorders/vcd.py``)."""

    def start(self, session) -> None:
        from .vcd import VCDRecorder
        self._rec = VCDRecorder(session.machine)

    def finish(self, session, result) -> None:
        self._rec.write(self.path)


class SamplesCSV(_PathRecorder):
    """The arm's samples (the spec's ``sample_ms`` grid) as CSV."""

    def start(self, session) -> None:
        pass

    def finish(self, session, result) -> None:
        from .chart import write_samples_csv
        write_samples_csv(result.samples, self.path)


class StripChart(Record):
    """A strip chart of the arm over the valve lines (``retro/recorders/chart.py``);
    ``figure``, once written, is the matplotlib ``Figure`` (what it plotted).

    ``background=True`` (``retro run --chart``) draws it in a second process started
    with the run (``retro/recorders/chartjob.py``), which imports matplotlib while the
    program runs: the same picture, but ``figure`` stays None."""
    _fields = ("path", "title")           # figure, background: neither shown nor compared

    def __init__(self, path: Path, title: str | None = None, figure: object = None,
                 background: bool = False):
        self.path = path
        self.title = title
        self.figure = figure
        self.background = background
        self._job = None

    def start(self, session) -> None:
        if self.background:
            from .chartjob import ChartJob
            self._job = ChartJob()

    def finish(self, session, result) -> None:
        import marshal

        from .chart import chart_data, draw
        data = chart_data(result.samples, result.line_events, self.title)
        job, self._job = self._job, None
        if job is not None:
            try:
                marshal.dumps(data)
            except ValueError:            # values marshal cannot carry: drawn here
                job.close()
            else:
                job.draw(data, self.path)
                return
        self.figure = draw(data, self.path)


class HtmlPage(Record):
    """One offline page of the run (``retro/recorders/html.py``); samples with the arm."""
    _fields = ("path", "title")

    def __init__(self, path: Path, title: str = ""):
        self.path = path
        self.title = title

    def start(self, session) -> None:
        from .html import HtmlRecorder, unwritable
        why = unwritable(self.path)
        if why:                           # found now, not after the whole run
            raise ValueError(f"--html {self.path}: {why}")
        self._rec = HtmlRecorder(session.machine, session.link, title=self.title)
        run = getattr(session, "basic_run", None)     # retro cpm's console calls output()
        if run is not None:
            self._rec.attach(run)

    def output(self, tstates: int, text: str) -> None:
        """Console output of a program that is not BASIC's, at ``tstates``."""
        self._rec.output(tstates, text)

    def finish(self, session, result) -> None:
        self._rec.title = self.title
        self._rec.write(self.path)
