"""A strip chart of a run, drawn like the 1983 chart recorder of report §6.2 (figs. 6.2.1-6.2.4).

``write_chart(samples, events, path)``: the hand's velocity and/or acceleration, the
axis-1 joint angle, and the valve lines as steps under them, against virtual seconds,
in ink on gridded chart paper (matplotlib, Agg backend; PNG, PDF or SVG by the name).

* ``samples``: a list of ``(t, dict)`` as ``plant.Arm.sample`` gives them; the channels
  drawn are those present among ``hand_velocity``, ``hand_acceleration``
  (or ``accelerometer_v``), ``integrator_velocity_v``, ``axis1_deg``.
* ``events``: a list of ``(t, line_name, on)``, e.g. ``(0.5, "axis1.dir1", True)``;
  each line gets its own step trace, high while on.

``write_samples_csv(samples, path)``: one row per sample, ``t`` first, then every key.
"""

from __future__ import annotations

import csv

PAPER = "#fbf8ec"
GRID_MAJOR = "#d9a6a0"
GRID_MINOR = "#efd6d2"
INKS = ["#1b2a8a", "#8a1b1b", "#1b6a2a", "#5a2a7a"]

CHANNELS = [
    ("hand_velocity", "hand velocity\n(m/s)"),
    ("hand_acceleration", "hand accel.\n(m/s²)"),
    ("accelerometer_v", "accelerometer\n(V)"),
    ("integrator_velocity_v", "velocity integr.\n(V)"),
    ("axis1_deg", "axis 1 joint\n(deg)"),
]


def _channels(samples):
    keys = set()
    for _, d in samples:
        keys.update(d)
    chosen = [c for c in CHANNELS if c[0] in keys]
    if any(c[0] == "hand_acceleration" for c in chosen):
        chosen = [c for c in chosen if c[0] != "accelerometer_v"]
    return chosen


def _steps(events, t_end):
    """{line: ([t...], [level...])} as step traces from 0 to t_end."""
    lines: dict[str, list] = {}
    for t, name, on in sorted(events, key=lambda e: e[0]):
        lines.setdefault(name, []).append((t, 1.0 if on else 0.0))
    out = {}
    for name, pts in lines.items():
        ts, ys = [min(0.0, pts[0][0])], [0.0]
        for t, y in pts:
            ts += [t, t]
            ys += [ys[-1], y]
        ts.append(max(t_end, ts[-1]))
        ys.append(ys[-1])
        out[name] = (ts, ys)
    return out


def _paper(ax):
    ax.set_facecolor(PAPER)
    ax.minorticks_on()
    ax.grid(which="major", color=GRID_MAJOR, linewidth=0.8)
    ax.grid(which="minor", color=GRID_MINOR, linewidth=0.4)
    for s in ax.spines.values():
        s.set_color(GRID_MAJOR)
    ax.tick_params(colors="#5a4a40", labelsize=8)


def write_chart(samples, events, path, title: str | None = None):
    """Draw the strip chart of ``samples`` over the valve lines of ``events`` into
    ``path``; the matplotlib ``Figure`` is returned (its axes hold what was plotted)."""
    return draw(chart_data(samples, events, title), path)


def chart_data(samples, events, title: str | None = None) -> dict:
    """What the chart draws, as plain values (no matplotlib): each channel's samples,
    the valve lines' steps, the time span; ``draw`` makes the picture of it (here, or in
    the process ``ChartJob`` started, which gets it through marshal)."""
    samples = sorted(samples, key=lambda s: s[0])
    t_end = max([s[0] for s in samples] + [e[0] for e in events] + [0.0])
    chans = _channels(samples)
    nan = float("nan")
    return {"ts": [s[0] for s in samples], "t_end": t_end, "title": title,
            "channels": [(key, label, [s[1].get(key, nan) for s in samples])
                         for key, label in chans],
            "steps": _steps(events, t_end)}


def draw(data: dict, path):
    """The strip chart of ``chart_data``'s ``data`` drawn into ``path``; the ``Figure``."""
    ts, t_end, title, chans, steps = (data["ts"], data["t_end"], data["title"],
                                      data["channels"], data["steps"])
    n_lines = len(steps)
    heights = [3.0] * len(chans) + ([0.7 * n_lines + 0.5] if n_lines else [])
    if not heights:
        heights = [1.0]
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    # the object API (no pyplot state) and fixed margins: one drawing pass, not two
    height = 1.2 + 1.35 * sum(heights) / 3
    fig = Figure(figsize=(11, height))
    FigureCanvasAgg(fig)
    fig.subplots_adjust(left=0.11, right=0.98, bottom=0.45 / height,
                        top=1 - (0.45 if title else 0.15) / height)
    axes = fig.subplots(len(heights), 1, sharex=True,
                        gridspec_kw={"height_ratios": heights, "hspace": 0.08})
    axes = list(axes) if len(heights) > 1 else [axes]
    fig.patch.set_facecolor(PAPER)
    for i, (_key, label, ys) in enumerate(chans):
        ax = axes[i]
        _paper(ax)
        ax.plot(ts, ys, color=INKS[i % len(INKS)], linewidth=1.0)
        ax.axhline(0.0, color="#7a6a60", linewidth=0.6)
        ax.set_ylabel(label, fontsize=9, color="#3a2a20")
    if n_lines:
        ax = axes[-1]
        _paper(ax)
        ax.grid(which="minor", visible=False)
        names = sorted(steps)
        for k, name in enumerate(names):
            base = (n_lines - 1 - k) * 2.0
            st, sy = steps[name]
            ax.plot(st, [base + y for y in sy], color="#1a1a1a", linewidth=1.1)
            ax.axhline(base, color=GRID_MAJOR, linewidth=0.5, linestyle=":")
        ax.set_yticks([(n_lines - 1 - k) * 2.0 + 0.5 for k in range(n_lines)], names, fontsize=8)
        ax.set_ylim(-0.5, (n_lines - 1) * 2.0 + 1.5)
        ax.set_ylabel("valve lines", fontsize=9, color="#3a2a20")
    axes[-1].set_xlabel("virtual seconds", fontsize=9, color="#3a2a20")
    axes[0].set_xlim(min(ts + [0.0]) if ts else 0.0, t_end if t_end > 0 else 1.0)
    if title:
        axes[0].set_title(title, fontsize=11, color="#3a2a20", loc="left")
    fig.savefig(path, dpi=120, facecolor=PAPER)
    return fig


def write_samples_csv(samples, path) -> None:
    keys: list[str] = []
    for _, d in samples:
        for k in d:
            if k not in keys and k != "t":
                keys.append(k)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["t"] + keys)
        for t, d in sorted(samples, key=lambda s: s[0]):
            w.writerow([f"{t:.9f}"] + [_fmt(d.get(k, "")) for k in keys])


def _fmt(v):
    if isinstance(v, float):
        return f"{v:.9g}"
    return v
