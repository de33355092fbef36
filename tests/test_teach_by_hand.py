"""Teaching TEACH by hand: the simulated arm pushed into poses while TEACH waits at INPUT
(retro/machine/byhand.py), then TEACH repeats the taught routine on the arm."""

import pytest
from conftest import REPO, run_basic

from retro.experiment import run_listing
from retro.machine.adc import volts_to_byte
from retro.machine.byhand import PoseError, parse_poses, teach_signed

TEACH = REPO / "basic_src" / "TEACH.BAS"
POSES = """\
# four fully extended positions; axis 1 moves at least 25 counts between each
p1: axis1=60 axis2=100 axis3=40
p2: base=100 shoulder=90 elbow=50      # the same joints by name
p3: axis1=75 axis2=107 axis3=110
p4: p2 axis1=110 axis2=95 axis3=70     # p2, overridden
"""
LOOP_S = 1.24e-3        # one empty FOR loop of TEACH at 2.407 MHz (BASCOM), about


def teach(removed: str, sample_ms=5.0):
    typed = ["NO", "4", "0", "0", "0", "0", removed, "1", "NO"]
    return run_listing(str(TEACH), typed, poses=POSES, sample_ms=sample_ms)


@pytest.fixture(scope="module")
def compensated():
    return teach("NO")


@pytest.fixture(scope="module")
def uncompensated():
    return teach("YES")


def axis1_intervals(result, t_from):
    """(direction, t_on, t_off) of axis 1's valve lines after t_from."""
    out, on = [], {}
    for t, name, level in result.line_events:
        if not name.startswith("axis1.") or t < t_from:
            continue
        if level:
            on[name] = t
        else:
            out.append((int(name[-1]), on.pop(name), t))
    return sorted(out, key=lambda r: r[1])


def arrivals(result, t_from):
    """When TEACH printed POSITION n: the bus falls quiet for its 1000-loop delay."""
    hz = result.clock_hz
    times = [e.tstates / hz for e in result.events if e.tstates / hz > t_from]
    ends = [a for a, b in zip(times, times[1:]) if b - a > 0.8]
    return ends + [times[-1]]


def test_the_taught_routine_stores_the_pots_of_the_placed_poses(compensated):
    r = compensated
    assert r.outcome.how == "input" and r.outcome.line == 552
    assert [ln for ln in r.stdout.splitlines() if ln.startswith("POSITION")] == \
        [f"POSITION  {i} " for i in range(1, 5)]
    moves = r.hand.moves
    assert [m.label for m in moves] == ["p1", "p2", "p3", "p4"]
    assert moves[3].pose["axis1"] == pytest.approx(110, abs=1e-6)
    assert moves[3].pose["axis3"] == pytest.approx(70, abs=1e-6)
    # line 1110-1130 read the pots: the bytes of the poses placed by hand
    # (m.bytes are the pots at rest without their 5 mV noise: a read near an A/D step
    # may land one step away)
    ns = r.run.ns
    hz = r.clock_hz
    for i, m in enumerate(moves, 1):
        stored = [ns[f"ai_{x}"].data[i] for x in "ABC"]     # converted by 2030-2050
        # ADC08's INs right after each push, at the push's end time
        ins = [e for e in r.events if e.kind == "IN" and e.tstates / hz >= m.t_end][:3]
        assert [e.port - 0x18 for e in ins] == [1, 2, 3]
        assert stored == [teach_signed(e.value) for e in ins], (i, stored, ins)
        assert all(abs(e.value - m.bytes[a]) <= 1 for e, a in zip(ins, (1, 2, 3))), (i, ins)
        assert ins[0].tstates / hz - m.t_end < 0.01     # the clock went on from the push


def test_the_routine_revisits_the_poses_in_order_with_the_compensated_stop(compensated):
    r = compensated
    taught = r.hand.moves[-1].t_end
    expected = [m.bytes for m in r.hand.moves]
    samples = dict((round(t, 3), s) for t, s in r.samples)
    when = arrivals(r, taught)
    assert len(when) == 4
    for t, want in zip(when, expected):
        s = samples[round(round(t / 0.005) * 0.005, 3)]
        got = {a: teach_signed(volts_to_byte(s[f"pot{a}_v"])) for a in (1, 2, 3)}
        assert abs(got[1] - teach_signed(want[1])) < 15 + 3, (got, want)   # TEACH's bands
        assert abs(got[2] - teach_signed(want[2])) < 5 + 2, (got, want)
        assert abs(got[3] - teach_signed(want[3])) < 5 + 2, (got, want)
    # axis 1, every position: drive, coast 240 loops, the same direction 79 loops
    iv = axis1_intervals(r, taught)
    assert len(iv) == 8
    for (d1, on1, off1), (d2, on2, off2) in zip(iv[::2], iv[1::2]):
        assert d1 == d2
        assert off1 - on1 > 1.0                                 # the move
        assert on2 - off1 == pytest.approx(240 * LOOP_S, rel=0.05)   # the coast
        assert off2 - on2 == pytest.approx(79 * LOOP_S, rel=0.08)    # the pulse
    # directions follow the taught order of A%: 4 -> 1 -> 2 -> 3 -> 4
    a = [teach_signed(m.bytes[1]) for m in r.hand.moves]
    want = [1 if b > c else 2 for c, b in zip([a[3]] + a[:3], a)]   # dir 1 raises the reading
    assert [d for d, _, _ in iv[::2]] == want


def test_horizontal_control_removed_has_no_coast_and_pulse(compensated, uncompensated):
    r = uncompensated
    assert [ln for ln in r.stdout.splitlines() if ln.startswith("POSITION")] == \
        [f"POSITION  {i} " for i in range(1, 5)]
    assert [m.bytes for m in r.hand.moves] == [m.bytes for m in compensated.hand.moves]
    iv = axis1_intervals(r, r.hand.moves[-1].t_end)
    assert len(iv) == 4                                         # one drive per position
    assert all(off - on > 1.0 for _, on, off in iv)             # no 79-loop pulse
    assert [d for d, _, _ in iv] == \
        [d for d, _, _ in axis1_intervals(compensated, compensated.hand.moves[-1].t_end)[::2]]


def test_scripted_run_writes_the_chart_and_the_transcript(tmp_path):
    poses = tmp_path / "poses.txt"
    poses.write_text(POSES)
    for removed in ("NO", "YES"):
        answers = tmp_path / f"answers_{removed}.txt"
        answers.write_text(f"NO\n4\n0\n0\n0\n0\n{removed}\n1\nNO\n")
        chart = tmp_path / f"teach_{removed}.png"
        status, out = run_basic(TEACH, "bascom", answers, plant="dino", poses=poses,
                                chart=chart, sample_ms=20.0)
        assert status == 0
        assert out.count("[hand] placing pose") == 4
        assert "[hand] placing pose 4 (p4)" in out
        assert [ln for ln in out.splitlines() if ln.startswith("POSITION")] == \
            [f"POSITION  {i} " for i in range(1, 5)]
        assert chart.stat().st_size > 10000


def test_the_taught_run_s_chart_draws_its_samples_and_valve_lines(tmp_path):
    """The strip chart of a run taught by hand plots the run's own samples (the hand's
    velocity, each joint) and each valve line's edges where the run switched it."""
    import numpy as np

    from retro.session import RunSpec, Session, StripChart

    chart = StripChart(tmp_path / "teach.png")
    typed = ["NO", "4", "0", "0", "0", "0", "NO", "1", "NO"]
    result = Session(RunSpec(str(TEACH), inputs=typed, poses=POSES, recorders=[chart],
                             sample_ms=20.0)).run()
    assert result.status == 0 and (tmp_path / "teach.png").is_file()
    *traces, lines = chart.figure.axes
    t = [s for s, _ in result.samples]
    drawn = traces[0].get_lines()[0].get_xydata()
    assert traces[0].get_ylabel().startswith("hand velocity")
    assert np.array_equal(drawn[:, 0], t)
    assert np.array_equal(drawn[:, 1], [row["hand_velocity"] for _, row in result.samples])
    angles = {ax.get_ylabel(): ax.get_lines()[0].get_ydata() for ax in traces}
    axis1 = next(y for label, y in angles.items() if "axis 1" in label or "axis1" in label)
    assert np.array_equal(axis1, [row["axis1_deg"] for _, row in result.samples])
    for deg in (60, 75, 110):                       # the hand's poses of axis 1 are drawn
        assert np.min(np.abs(axis1 - deg)) < 1.0, deg
    names = sorted(tick.get_text() for tick in lines.get_yticklabels())
    assert names == sorted({name for _t, name, _on in result.line_events})
    for k, name in enumerate(names):                # top to bottom, 2 units apart
        xy = lines.get_lines()[2 * k].get_xydata()
        base = (len(names) - 1 - k) * 2.0
        edges = [(x, y - base) for (x, y), (_x0, y0) in zip(xy[1:], xy[:-1]) if y != y0]
        assert edges == [(te, 1.0 if on else 0.0) for te, n, on in result.line_events
                         if n == name], name


def test_bang_commands_at_input_and_the_range_message():
    typed = ["NO", "1", "!help", "!where", "!pose axis2=200", "!pose axis1=95 axis3=60",
             "!frobnicate", "0", "YES", "1", "NO"]
    r = run_listing(str(TEACH), typed, sample_ms=None)
    out = r.stdout
    assert "!wait S" in out
    assert "refused: axis2: 200 deg is outside the joint's range 38.7..111.8 deg" in out
    assert "unknown command !frobnicate" in out
    assert len(r.hand.moves) == 1                   # the refused pose did not move the arm
    m = r.hand.moves[0]
    assert m.pose["axis1"] == pytest.approx(95) and m.pose["axis3"] == pytest.approx(60)
    # the ! lines were not BASIC's: INPUT Y got "0", and A%(1) holds the pushed pose
    assert r.run.ns["ai_A"].data[1] == teach_signed(m.bytes[1])
    assert "?Redo" not in out
    assert out.count("PLACE ROBOT IN POSITION") == 1


def test_a_fast_push_rings_the_arm_and_a_slow_one_does_not():
    def residual(speed):
        r = run_listing(str(TEACH), [f"!pose axis1=100 speed={speed} settle=1.5"],
                        sample_ms=5)
        m = r.hand.moves[0]
        v = [s["hand_velocity"] for t, s in r.samples if m.t_end - 1.5 <= t <= m.t_end]
        return max(abs(x) for x in v)
    fast, slow = residual(400), residual(10)
    assert fast > 0.02                              # m/s: it rings
    assert slow < fast / 10


def test_poses_file_syntax_and_errors(tmp_path):
    from plant import Arm
    arm = Arm()
    poses, names = parse_poses(POSES + "p1\np3 pot1=91 speed=5 settle=0\n", arm)
    assert [p.label for p in poses] == ["p1", "p2", "p3", "p4", "p1", "p3"]
    assert poses[4].joints == poses[0].joints
    assert poses[3].joints == {1: 110.0, 2: 95.0, 3: 70.0}
    last = poses[5]
    assert (last.speed, last.settle) == (5.0, 0.0)
    assert volts_to_byte(arm.pots[1].volts(__import__("math").radians(last.joints[1]))) == 91
    elbow, = parse_poses("pot3=-19", arm)[0]
    deg = elbow.joints[3]
    assert teach_signed(volts_to_byte(arm.pots[3].volts(__import__("math").radians(deg)))) == -19
    with pytest.raises(PoseError, match=r"line 2: axis3: 140 deg is outside the joint's "
                                        r"range 15\.6\.\.112\.7 deg"):
        parse_poses("# x\naxis3=140\n", arm, "poses.txt")
    with pytest.raises(PoseError, match="line 1: 'nowhere'"):
        parse_poses("nowhere\n", arm)
    bad = tmp_path / "bad.txt"
    bad.write_text("axis1=10\n")
    answers = tmp_path / "a.txt"
    answers.write_text("NO\n")
    status, _ = run_basic(TEACH, "bascom", answers, plant="dino", poses=bad)
    assert status == 2
    status, _ = run_basic(TEACH, "bascom", answers, plant="none", poses=bad)
    assert status == 2


def test_arm_place_names_the_limits():
    from plant import Arm
    with pytest.raises(ValueError, match=r"axis1: 10 deg is outside the joint's range "
                                         r"36\.3\.\.121\.9 deg"):
        Arm().place({"axis1": 10}, 0.0)
