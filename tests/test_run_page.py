"""retro run --html: the run's page, opened in a real headless Chromium.

CONTROL moves the fully extended arm (axis 1) for about 2 s and stops it with TEACH's
coast/pulse; the page must run without a script error, draw the arm differently at
t = 0 and mid-move (and the side view the same: only axis 1 moves), move the trace
cursor when the slider is clicked, step to the valve events with the arrow keys, and
show the console as it stood at a given virtual time.  The times to check against come
from the run itself (``--events``), not from the page.

Skips, saying why, where Chromium is not installed (``.ci/run`` installs it).
"""

from __future__ import annotations

import csv
import json
import os
import re
import shutil
import struct
from pathlib import Path

import pytest
from cdp import Browser, find_chromium
from conftest import REPO, run_basic

CHROMIUM = find_chromium()
needs_chromium = pytest.mark.skipif(
    CHROMIUM is None, reason="Chromium is not installed (apt-get install chromium; .ci/run "
                             "installs it): the run page is tested in a real browser")
TYPED = ["1", "1667", "240", "79", "3750", "0"]      # move 2 s, TEACH's 240/79 stop, 4.5 s off


def page_json(text: str) -> dict:
    return json.loads(re.search(r"id='retro-data'>(.*?)</script>", text, re.S).group(1))


@pytest.fixture(scope="module")
def control_page(tmp_path_factory):
    d = tmp_path_factory.mktemp("page")
    answers = d / "answers.txt"
    answers.write_text("\n".join(TYPED) + "\n")
    status, out = run_basic(REPO / "basic_src" / "CONTROL.BAS", input_path=answers,
                            plant="dino", pose="axis2=107.4,axis3=109.8",
                            html=d / "control.html", events=d / "events.csv")
    assert status == 0
    # the times the PIO's lines changed, as the bus logged them
    changes, lines = [], ""
    with open(d / "events.csv") as f:
        for r in csv.DictReader(f):
            if r["kind"] == "OUT" and r["lines"] != lines:
                lines = r["lines"]
                changes.append((float(r["seconds"]), set(lines.split())))
    start = next(t for t, on in changes if "axis1.dir1" in on)
    stop = next(t for t, on in changes if t > start and "axis1.dir1" not in on)
    return {"path": d / "control.html", "stdout": out, "changes": [t for t, _ in changes],
            "move": (start, stop)}


def test_page_is_one_offline_file(control_page):
    text = control_page["path"].read_text(encoding="utf-8")
    assert not re.search(r"(src|href)\s*=\s*['\"]?(https?:)?//", text)
    assert "<link" not in text and "import(" not in text
    data = page_json(text)
    s = data["samples"]
    assert 0 < len(s["t"]) < s["grid"]                  # decimated, and not to nothing
    assert data["lines"]["edges"]["axis1.dir1"][0][1] == 1
    assert "".join(c[1] for c in data["console"]) == control_page["stdout"]


def test_decimation_is_within_tolerance():
    """Every dropped grid sample lies within its channel's tolerance of the kept line."""
    import numpy as np

    from retro.recorders.html import decimate
    t = np.linspace(0, 10, 5001)
    ys = np.array([np.exp(-0.3 * t) * np.sin(8 * t), np.where(t < 4, 0.0, t - 4)])
    tol = np.array([1e-3, 1e-3])
    idx = decimate(t, ys, tol)
    assert len(idx) < len(t) / 4
    for y, tl in zip(ys, tol):
        assert np.abs(np.interp(t, t[idx], y[idx]) - y).max() <= tl


@pytest.fixture(scope="module")
def browser(control_page):
    if CHROMIUM is None:
        pytest.skip("Chromium is not installed")
    b = Browser(CHROMIUM, width=1280, height=1000)
    try:
        b.open(control_page["path"].as_uri())
        yield b
    finally:
        b.close()


def cursor_x(b) -> list[int]:
    """Columns of the traces canvas where the cursor's colour is, on a row of the valve lanes."""
    return b.evaluate("""(() => {
        const c = document.getElementById('traces'), x = c.getContext('2d');
        const hex = retroPage.cursor, want = [1, 3, 5].map(i => parseInt(hex.substr(i, 2), 16));
        const row = x.getImageData(0, 12, c.width, 1).data, hits = [];
        for (let i = 0; i < c.width; i++) {
            const p = row.subarray(4 * i, 4 * i + 3);
            let d = 0;
            for (let k = 0; k < 3; k++) d += Math.abs(p[k] - want[k]);
            if (d < 30) hits.push(i);
        }
        return hits; })()""")


@needs_chromium
def test_no_script_errors(browser):
    assert browser.evaluate("typeof retroPage") == "object"
    browser.evaluate("retroPage.seek(1.0); retroPage.play(); new Promise(r => setTimeout(r, 300))")
    browser.evaluate("retroPage.pause()")
    played = browser.evaluate("retroPage.now()")
    assert played > 1.0                      # playing moved virtual time on
    assert browser.evaluate("new Promise(r => setTimeout(() => r(retroPage.now()), 100))") == played
    assert browser.errors() == []


@needs_chromium
def test_arm_moves_between_t0_and_mid_move(browser, control_page):
    mid = sum(control_page["move"]) / 2          # halfway through the 2 s move
    shots = {}
    for t in (0.0, mid):
        browser.evaluate(f"retroPage.seek({t})")
        shots[t] = [browser.evaluate(f"document.getElementById('{c}').toDataURL()")
                    for c in ("top", "side")]
    assert shots[0.0][0] != shots[mid][0], "the view from above did not change"
    assert shots[0.0][1] == shots[mid][1], "the side view changed, but only axis 1 moves"
    assert browser.errors() == []


@needs_chromium
def test_slider_moves_the_trace_cursor(browser):
    rect = browser.evaluate("(() => { const r = document.getElementById('slider')"
                            ".getBoundingClientRect(); "
                            "return [r.left, r.top, r.width, r.height]; })()")
    left, top, width, height = rect
    xs, nows = [], []
    for frac in (0.25, 0.75):
        browser.mouse_click(left + frac * width, top + height / 2)
        nows.append(browser.evaluate("retroPage.now()"))
        xs.append(cursor_x(browser))
    t_end = browser.evaluate("retroPage.span()[1]")
    assert 0 < nows[0] < nows[1] < t_end
    assert xs[0] and xs[1] and min(xs[1]) > max(xs[0])
    w = browser.evaluate("document.getElementById('traces').width")
    lo, hi = browser.evaluate("[retroPage.left, retroPage.right]")
    for x, now in zip(xs, nows):       # where the page's own time axis puts that time
        assert abs(sum(x) / len(x) - (lo + now / t_end * (w - lo - hi))) <= 2


@needs_chromium
def test_speed_and_space(browser):
    """×10 plays ten times as fast as ×1 (rAF's wall clock, so load does not matter much);
    the space bar starts and stops the playing."""
    def advance(speed):
        browser.evaluate(f"(() => {{ const s = document.getElementById('speed'); "
                         f"s.value = '{speed}'; s.dispatchEvent(new Event('change')); "
                         "retroPage.seek(0.5); })()")
        browser.key(" ", "Space", 32)
        t = browser.evaluate("new Promise(r => setTimeout(() => r(retroPage.now()), 400))")
        browser.key(" ", "Space", 32)
        stopped = browser.evaluate("retroPage.now()")
        assert browser.evaluate("new Promise(r => setTimeout(() => r(retroPage.now()), 100))") \
            == stopped
        return t - 0.5
    slow, fast = advance(1), advance(10)
    assert 0 < slow and fast > 3 * slow


@needs_chromium
def test_dragging_on_the_traces(browser):
    rect = browser.evaluate("(() => { const r = document.getElementById('traces')"
                            ".getBoundingClientRect(); return [r.left, r.top, r.width]; })()")
    left, top, width = rect
    lo, hi = browser.evaluate("[retroPage.left, retroPage.right]")
    t_end = browser.evaluate("retroPage.span()[1]")
    x0, x1 = left + lo + 0.2 * (width - lo - hi), left + lo + 0.6 * (width - lo - hi)
    browser.call("Input.dispatchMouseEvent", {"type": "mousePressed", "x": x0, "y": top + 40,
                                              "button": "left", "clickCount": 1})
    at_press = browser.evaluate("retroPage.now()")
    browser.call("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x1, "y": top + 40,
                                              "button": "left"})
    browser.call("Input.dispatchMouseEvent", {"type": "mouseReleased", "x": x1, "y": top + 40,
                                              "button": "left", "clickCount": 1})
    assert at_press == pytest.approx(0.2 * t_end, rel=0.02)
    assert browser.evaluate("retroPage.now()") == pytest.approx(0.6 * t_end, rel=0.02)


@needs_chromium
def test_arrow_keys_step_to_valve_events(browser, control_page):
    browser.evaluate("retroPage.seek(0)")
    edges = sorted(set(browser.evaluate("retroPage.events")))
    seen = []
    for _ in range(3):
        browser.key("ArrowRight", "ArrowRight", 39)
        seen.append(browser.evaluate("retroPage.now()"))
    assert seen == edges[:3]
    assert seen == pytest.approx(control_page["changes"][:3], abs=1e-6)
    browser.key("ArrowLeft", "ArrowLeft", 37)
    assert browser.evaluate("retroPage.now()") == seen[1]


@needs_chromium
def test_transcript_at_a_given_time(browser, control_page):
    out = control_page["stdout"]
    last = control_page["changes"][-1]     # the stop's last valve edge; then CONTROL asks again
    first = out[:out.index("ENTER DIRECTION", 1)]
    assert first.count("? ") == 6
    browser.evaluate(f"retroPage.seek({last - 0.001})")
    shown = browser.evaluate("document.getElementById('console').textContent")
    assert shown == first              # the six answers, not yet the next prompt
    browser.evaluate("retroPage.seek(1e9)")
    assert browser.evaluate("document.getElementById('console').textContent") == out
    browser.evaluate("retroPage.seek(0)")
    assert browser.evaluate("document.getElementById('console').textContent") == ""


@pytest.fixture(scope="module")
def teach_page(tmp_path_factory):
    """TEACH's saved routine (about 100 virtual seconds, 18 positions) with --html."""
    d = tmp_path_factory.mktemp("teach")
    answers = d / "answers.txt"
    answers.write_text("YES\nNO\n1\n")
    status, out = run_basic(REPO / "basic_src" / "TEACH.BAS", input_path=answers,
                            plant="dino", html=d / "teach.html", events=d / "events.csv",
                            csv=d / "samples.csv")
    assert status == 0 and "POSITION  18" in out
    reads = {}                  # A/D channel -> [(seconds, signed byte)] as the bus logged them
    with open(d / "events.csv") as f:
        for r in csv.DictReader(f):
            port = int(r["port"], 16)
            if r["kind"] == "IN" and 0x19 <= port <= 0x1F:
                b = int(r["value"], 16)
                reads.setdefault(port - 0x18, []).append((float(r["seconds"]), b - 256 * (b > 127)))
    return {"path": d / "teach.html", "stdout": out, "reads": reads, "csv": d / "samples.csv"}


def test_teach_page_is_small(teach_page):
    size = teach_page["path"].stat().st_size
    assert size < 5_000_000, f"{size} bytes"
    data = page_json(teach_page["path"].read_text(encoding="utf-8"))
    assert data["t_end"] > 100
    assert sorted(data["pots"]) == ["1", "2", "3"]


def test_teach_page_draws_within_tolerance_of_every_sample(teach_page):
    """The page's kept samples, joined by straight lines as it draws them, stay within each
    channel's tolerance (and the rounding) of every sample of the recorder's grid."""
    import numpy as np

    from retro.recorders.html import CHANNELS, _decimals
    s = page_json(teach_page["path"].read_text(encoding="utf-8"))["samples"]
    with open(teach_page["csv"]) as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["t"]) for r in rows])
    assert len(t) == s["grid"]
    for key, name, absolute, relative in CHANNELS:
        y = np.array([float(r[key]) for r in rows])
        tol = max(absolute, relative * np.abs(y).max())
        rounding = 0.5 * 10.0 ** -_decimals(tol)
        drawn = np.interp(t, s["t"], s[name])
        assert np.abs(drawn - y).max() <= tol + rounding + 1e-9, name


@pytest.fixture(scope="module")
def teach_browser(teach_page):
    if CHROMIUM is None:
        pytest.skip("Chromium is not installed")
    b = Browser(CHROMIUM, width=1280, height=1100)
    try:
        b.open(teach_page["path"].as_uri())
        yield b
    finally:
        b.close()


@needs_chromium
def test_teach_page_shows_the_pot_bytes_read(teach_browser, teach_page):
    """At a given time each A/D lane shows the byte of the program's last IN before it."""
    for t in (20.0, 55.5, 90.25):
        teach_browser.evaluate(f"retroPage.seek({t})")
        shown = teach_browser.evaluate("retroPage.values()")
        for ch, reads in teach_page["reads"].items():
            last = [b for s, b in reads if s <= t][-1]
            assert shown[f"A/D ch {ch} byte"] == str(last), (t, ch)
    assert teach_browser.errors() == []


@needs_chromium
def test_screenshot(teach_browser, tmp_path):
    """The README's picture (TEACH going to position 14, close-coupled); to docs/ on request."""
    browser = teach_browser
    # the time of the console chunk that completes "POSITION  14": PRINT "POSITION";I
    # may be two chunks, the number written later (its conversion costs T-states)
    t14 = browser.evaluate("(() => { const d = JSON.parse(document.getElementById('retro-data')"
                           ".textContent); let s = ''; "
                           "for (const c of d.console) { s += c[1]; "
                           "if (s.includes('POSITION  14')) return c[0]; } })()")
    assert isinstance(t14, (int, float))
    browser.evaluate(f"retroPage.seek({t14 + 4.0})")      # the close-coupled dither
    h = browser.evaluate("document.body.scrollHeight")
    png = tmp_path / "run-page.png"
    browser.screenshot(png, {"x": 0, "y": 0, "width": 1280, "height": min(h, 1000)})
    head = png.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    assert struct.unpack(">II", head[16:24]) == (1280, min(h, 1000))
    target = os.environ.get("RETRO_PAGE_SCREENSHOT")
    if target:                 # the README's copy: 64 colours keep it small
        try:
            from PIL import Image
            Image.open(png).quantize(colors=64).save(target, optimize=True)
        except ImportError:
            shutil.copy(png, Path(target))


def test_strip_chart_figures_link_their_run_pages(tmp_path):
    """retro figures: each strip chart of ch. 6.2 gets the page of its run, linked."""
    from plant.scenarios import FE_POSE
    from retro.report import figures_ch6
    from retro.report.common import FigureOut
    from retro.report.page import write_html, write_markdown

    run = figures_ch6.control_stop(FE_POSE, 1, None, sample_ms=10)
    files = figures_ch6._chart(tmp_path, "png", "6.2.1", run, "Fig. 6.2.1  test", t0=0.5)
    assert files[-1] == "fig_6_2_1.html"
    data = page_json((tmp_path / "fig_6_2_1.html").read_text(encoding="utf-8"))
    assert data["start"] == 0.5 and data["title"] == "Fig. 6.2.1  test"
    assert "".join(c[1] for c in data["console"]) == run["result"].stdout
    figs = [FigureOut("6.2.1", "No compensation, fully extended", files)]
    write_html(tmp_path / "index.html", figs, 1.0, "retro figures")
    write_markdown(tmp_path / "REPORT.md", figs, 1.0, "retro figures")
    index = (tmp_path / "index.html").read_text()
    assert "<a href='fig_6_2_1.html'>" in index and "<img src='fig_6_2_1.html'" not in index
    assert "[fig_6_2_1.html](fig_6_2_1.html)" in (tmp_path / "REPORT.md").read_text()


def test_html_into_a_missing_folder_is_a_usage_error(tmp_path, capsys):
    prog = tmp_path / "hi.bas"
    prog.write_text('10 PRINT "HI"\n20 END\n')
    status, out = run_basic(prog, html=tmp_path / "nowhere" / "page.html")
    assert status == 2 and out == ""
    where = tmp_path / "nowhere" / "page.html"
    assert capsys.readouterr().err.startswith(f"retro: --html {where}: there is no folder")


@needs_chromium
def test_page_without_the_arm(tmp_path):
    """--plant none: no arm to draw, but the valve lines and the console are there."""
    prog = tmp_path / "blink.bas"
    prog.write_text("5 A% = 2: D% = 1: Z% = 0\n10 CALL PORTS\n20 CALL ENABLE(D%)\n"
                    "30 CALL AXIS(A%, D%)\n40 FOR I = 1 TO 200: NEXT I\n50 PRINT \"OFF\"\n"
                    "60 CALL AXIS(A%, Z%)\n70 END\n")
    status, out = run_basic(prog, plant="none", html=tmp_path / "blink.html")
    assert status == 0 and out.startswith("OFF")
    data = page_json((tmp_path / "blink.html").read_text(encoding="utf-8"))
    assert data["samples"] is None
    assert [e[1] for e in data["lines"]["edges"]["axis2.dir1"]] == [1, 0]
    b = Browser(CHROMIUM)
    try:
        b.open((tmp_path / "blink.html").as_uri())
        b.evaluate("retroPage.seek(1e9)")
        assert b.evaluate("document.getElementById('console').textContent") == out
        assert b.evaluate("retroPage.values()")["axis2.dir1"] == "off"
        assert b.errors() == []
    finally:
        b.close()


VALVES_COM = """        ASEG
        ORG 100H
        MVI     A,80H           ; the 8255: every port an output
        OUT     0E7H
        MVI     A,1
        OUT     0E6H            ; the drive enable
        OUT     0E5H            ; axis 1, direction 1
        MVI     C,9
        LXI     D,ON
        CALL    5
        LXI     H,0
WAIT:   DCX     H               ; about 0.2 s
        MOV     A,H
        ORA     L
        JNZ     WAIT
        XRA     A
        OUT     0E5H
        MVI     C,9
        LXI     D,OFF
        CALL    5
        RET
ON:     DB      'ON',0DH,0AH,'$'
OFF:    DB      'OFF',0DH,0AH,'$'
        END
"""


def test_retro_cpm_html(tmp_path, capsys):
    """retro cpm --html: a CP/M program's page, its console stamped in the 8080's T-states."""
    from retro.cli import main
    from retro.machine.asm80 import assemble

    (tmp_path / "VALVES.COM").write_bytes(assemble(VALVES_COM).image)
    page = tmp_path / "valves.html"
    status = main(["cpm", str(tmp_path / "VALVES.COM"), "--html", str(page),
                   "--pose", "axis1=60"])
    out = capsys.readouterr().out
    assert status == 0 and out == "ON\nOFF\n"
    data = page_json(page.read_text(encoding="utf-8"))
    assert data["title"].startswith("A>VALVES")
    on, off = data["lines"]["edges"]["axis1.dir1"]
    assert on[1] == 1 and off[1] == 0 and off[0] - on[0] > 0.1
    printed = {text: t for t, text in data["console"]}
    assert on[0] < printed["ON\n"] < off[0] < printed["OFF\n"]
    assert data["samples"]["axis1"][-1] > data["samples"]["axis1"][0]      # the arm moved
    if CHROMIUM is None:
        return
    b = Browser(CHROMIUM)
    try:
        b.open(page.as_uri())
        between = (printed["ON\n"] + off[0]) / 2
        b.evaluate(f"retroPage.seek({between})")
        assert b.evaluate("document.getElementById('console').textContent") == "ON\n"
        assert b.evaluate("retroPage.values()")["axis1.dir1"] == "on"
        assert b.errors() == []
    finally:
        b.close()
