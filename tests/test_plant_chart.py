"""The strip chart and the CSV of a plant run."""

import csv

import numpy as np

from plant import Arm
from plant.scenarios import FE_POSE, teach_fe_stop
from retro.recorders.chart import write_chart, write_samples_csv


def run():
    arm = Arm(seed=0)
    arm.place({**FE_POSE, "axis1": 50.0}, 0.0)
    arm.set_enable(0.0, True)
    cmds = [(0.2, 1, 1)] + teach_fe_stop(2.2, 1, arm.loop_seconds)
    events, samples, i = [(0.0, "enable", True)], [], 0
    state = 0
    for t in np.arange(0.0, 5.0, 0.005):
        while i < len(cmds) and cmds[i][0] <= t:
            tc, a, d = cmds[i]
            arm.set_drive(tc, a, d)
            if state:
                events.append((tc, f"axis1.dir{state}", False))
            if d:
                events.append((tc, f"axis1.dir{d}", True))
            state = d
            i += 1
        samples.append((float(t), arm.sample(float(t))))
    return samples, events


def test_chart_and_csv(tmp_path):
    samples, events = run()
    png = tmp_path / "stop.png"
    fig = write_chart(samples, events, png, title="TEACH stop, fully extended")
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
    # what the chart draws: each channel's samples, and the valve lines as steps
    *traces, lines = fig.axes
    labels = [ax.get_ylabel() for ax in traces]
    assert labels[0].startswith("hand velocity") and "valve lines" == lines.get_ylabel()
    t = [s[0] for s in samples]
    drawn = traces[0].get_lines()[0].get_xydata()
    assert np.array_equal(drawn[:, 0], t)
    assert np.array_equal(drawn[:, 1], [s[1]["hand_velocity"] for s in samples])
    assert fig.axes[0].get_title(loc="left") == "TEACH stop, fully extended"
    names = [tick.get_text() for tick in lines.get_yticklabels()]
    assert sorted(names) == sorted({n for _t, n, _on in events}) == ["axis1.dir1", "enable"]
    for k, name in enumerate(sorted(names)):            # top to bottom, 2 units apart
        xy = lines.get_lines()[2 * k].get_xydata()
        base = (len(names) - 1 - k) * 2.0
        edges = [(x, y - base) for (x, y), (_x0, y0) in zip(xy[1:], xy[:-1]) if y != y0]
        wanted = [(te, 1.0 if on else 0.0) for te, n, on in events if n == name]
        assert edges == wanted, name
    out = tmp_path / "stop.csv"
    write_samples_csv(samples, out)
    rows = list(csv.reader(open(out)))
    assert rows[0][0] == "t" and "hand_velocity" in rows[0] and "region" in rows[0]
    assert len(rows) == len(samples) + 1
    col = rows[0].index("region")
    assert rows[1][col] == "fully extended"


def test_chart_with_only_acceleration(tmp_path):
    samples = [(t, {"hand_acceleration": np.sin(t)}) for t in np.linspace(0, 3, 50)]
    fig = write_chart(samples, [], tmp_path / "a.png")
    assert (tmp_path / "a.png").stat().st_size > 5000
    (ax,) = fig.axes                                   # no valve lines: one trace only
    assert ax.get_ylabel().startswith("hand accel.")
    assert np.allclose(ax.get_lines()[0].get_ydata(), np.sin(np.linspace(0, 3, 50)))


def test_the_chart_drawn_in_its_own_process_is_the_same_file(tmp_path):
    """``retro run --chart`` draws in a process started with the run (chartjob.py), which
    imports matplotlib while the program runs: the same bytes as drawn here."""
    from retro.recorders.chart import chart_data, draw
    from retro.recorders.chartjob import ChartJob

    samples, events = run()
    job = ChartJob()                                  # started first, as with a run
    data = chart_data(samples, events, "TEACH stop, fully extended")
    job.draw(data, tmp_path / "there.png")
    draw(data, tmp_path / "here.png")
    assert (tmp_path / "there.png").read_bytes() == (tmp_path / "here.png").read_bytes()
    idle = ChartJob()                                 # a run that ended without a chart
    idle.close()
    assert idle.proc.returncode is not None
