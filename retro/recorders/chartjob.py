"""The strip chart drawn by a second process, started when the run starts.

Importing matplotlib took 1.25 s here, longer than TEACH's whole run (0.8 s); drawing
took 1 s more.  ``retro run --chart`` starts this process at the start of the run, so
matplotlib is imported on the other core while the program runs; at the end the run
sends it ``chart.chart_data`` (plain values, through marshal) and waits for the picture.
The picture is ``chart.draw``'s, the same function the in-process chart uses, on the
same values: the same file, byte for byte (tests/test_plant_chart.py).

    python -m retro.recorders.chartjob      # reads one marshal blob on stdin, draws it

The process ignores ^C (a run's ^C still writes every recording, the chart with it) and
ends quietly if its stdin closes without data (the run failed before it ended).
"""

from __future__ import annotations

import marshal
import subprocess
import sys
from pathlib import Path


class ChartJob:
    """The drawing process of one chart: ``ChartJob()`` starts it (and its matplotlib
    import); ``draw(data, path)`` hands it the values and waits until the file is
    written (RuntimeError, with its message, if it could not be)."""

    def __init__(self):
        # this retro, not another one: its folder goes on the path if it is not there
        # (an installed retro's site-packages is, and stays behind the standard library)
        here = str(Path(__file__).resolve().parents[2])
        code = (f"import sys\nif {here!r} not in sys.path: sys.path.insert(0, {here!r})\n"
                "from retro.recorders.chartjob import main\nsys.exit(main())")
        self.proc = subprocess.Popen(
            [sys.executable, "-c", code], stdin=subprocess.PIPE,
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
            start_new_session=True)           # not in the terminal's ^C

    def draw(self, data: dict, path) -> None:
        try:
            out, err = self.proc.communicate(marshal.dumps((data, str(path))))
        except BrokenPipeError:              # it died before reading
            out, err = self.proc.communicate()
        if self.proc.returncode != 0:
            text = err.decode("utf-8", "replace").strip().splitlines()
            raise RuntimeError(f"the chart {path} was not drawn: "
                               f"{text[-1] if text else 'status %d' % self.proc.returncode}")
        if err:
            sys.stderr.write(err.decode("utf-8", "replace"))   # matplotlib's own warnings

    def close(self) -> None:
        """The run ended without a chart: the process is stopped (it draws nothing)."""
        if self.proc.poll() is None:
            self.proc.kill()
        self.proc.communicate()


def main() -> int:
    import signal
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # the imports the drawing needs, done while the run goes on
    from matplotlib import figure  # noqa: F401
    from matplotlib.backends import backend_agg  # noqa: F401

    from retro.recorders.chart import draw

    blob = sys.stdin.buffer.read()
    if not blob:
        return 0
    data, path = marshal.loads(blob)
    draw(data, path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
