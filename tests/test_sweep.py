"""retro sweep: the names and specs, the measures' rows, resume, failures, the engines.

The runs are kept tiny: TEACH's saved routine with a budget of a few virtual seconds
covers its first fully extended stop (TEACH's 240/79 at position 1) and nothing more.
"""

import csv
import math
import os
import sys

import pytest
from conftest import REPO

from retro import cli
from retro.sweep import point as sweep_point
from retro.sweep.runner import make_plan, make_study, sweep
from retro.sweep.spec import SweepUsageError, resolve_name

TEACH = str(REPO / "basic_src" / "TEACH.BAS")
SAVED = ["YES", "NO", "1"]    # TEACH 506: the saved routine; 534: keep the control; 541: once
BUDGET = "3.2"                         # virtual s: past position 1's stop at 2.19 s


def _answers(tmp_path):
    p = tmp_path / "answers"
    p.write_text("\n".join(SAVED) + "\n")
    return p


def _rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _sweep(tmp_path, *extra, out="out"):
    args = ["sweep", TEACH, "--input", str(_answers(tmp_path)), "--out", str(tmp_path / out),
            "--max-virtual-seconds", BUDGET, "--no-progress", *extra]
    return cli.main(args)


# ------------------------------------------------------------------ usage errors
BAD = [
    (["--vary", "zeta"], "expected NAME=START:STOP:N"),
    (["--vary", "zeta=0.1:0.2"], "expected NAME=START:STOP:N"),
    (["--vary", "zeta=0.1:x:3"], "'x' is not a number"),
    (["--vary", "zeta=0.1:0.2:0"], "N must be a whole number >= 1"),
    (["--vary", "zeta=0.1:0.2:2.5"], "N must be a whole number >= 1"),
    (["--vary", "zeta=0.1:0.2:1"], "one value cannot span"),
    (["--vary", "zeta=0.1,0.1"], "listed twice"),
    (["--vary", "nosuch=1:2:3"], "not a field of dino.toml"),
    (["--vary", "t_open_s=0.1:0.2:2"], "ambiguous"),
    (["--vary", "dialect=bascom,fortran"], "'fortran' is not one of bascom, mbasic"),
    (["--vary", "dialect=0:1:2"], "takes words"),
    (["--vary", "noise_seed=0:1:3"], "takes whole numbers"),
    (["--vary", "pose.axis9=1:2:2"], "pose.axis1 ... pose.axis5"),
    (["--vary", "input.9=1:2:2"], "the input has only 3 lines"),
    (["--vary", "zeta=0.1:0.2:2", "--vary", "axis1.fully_extended.zeta=0.1,0.2"], "varied twice"),
    (["--sample", "zeta=gauss(0.1,0.01)", "--n", "3"], "expected NAME=normal(mu,sigma)"),
    (["--sample", "zeta=normal(0.1)", "--n", "3"], "normal takes two numbers"),
    (["--sample", "zeta=normal(0.1,-1)", "--n", "3"], "sigma must be > 0"),
    (["--sample", "zeta=uniform(0.2,0.1)", "--n", "3"], "needs b > a"),
    (["--sample", "dialect=uniform(0,1)", "--n", "3"], "does not take a number"),
    (["--sample", "zeta=uniform(0.1,0.2)"], "--sample needs --n K"),
    (["--vary", "zeta=0.1,0.2", "--n", "3"], "give a --sample too"),
    ([], "nothing to sweep"),
    (["--vary", "zeta=0.1:0.2:100000000000"], "more points than a sweep takes"),
    (["--vary", "zeta=0.1:0.2:1000", "--vary", "wn=7:9:1001"], "a sweep takes at most"),
    (["--sample", "zeta=uniform(0.1,0.2)", "--n", "2000000"], "a sweep takes at most"),
]


@pytest.mark.parametrize("extra,message", BAD, ids=[" ".join(b[0]) or "none" for b in BAD])
def test_a_bad_spec_is_a_usage_error_in_one_line(tmp_path, capsys, extra, message):
    status = _sweep(tmp_path, *extra)
    err = capsys.readouterr().err
    assert status == 2
    assert err.count("\n") == 1 and err.startswith("retro: "), err
    assert message in err
    assert not (tmp_path / "out").exists()          # refused before anything ran


def test_names_resolve_to_fields_and_the_extras():
    from plant import load_config
    cfg = load_config()
    assert resolve_name("zeta", cfg).target == "axis1.fully_extended.zeta"
    assert resolve_name("fully_extended.wn", cfg).target == "axis1.fully_extended.wn"
    assert resolve_name("axis2.valve.t_open_s", cfg).target == "axis2.valve.t_open_s"
    assert resolve_name("payload", cfg).target == "axis1.payload.mass_kg"
    assert resolve_name("pose.axis2", cfg).kind == "pose"
    assert resolve_name("input.3", cfg).target == 3
    with pytest.raises(SweepUsageError, match="axis1.valve.t_open_s, axis2.valve.t_open_s"):
        resolve_name("t_open_s", cfg)


def test_keys_follow_the_inputs():
    study = make_study(TEACH, SAVED)
    a = make_plan(study, {"zeta": "0.12:0.22:3", "wn": [7, 8]})
    assert [p["zeta"] for p in a.points] == [0.12, 0.12, 0.17, 0.17, 0.22, 0.22]
    assert len(set(a.keys)) == 6
    assert make_plan(study, {"zeta": "0.12:0.22:3", "wn": [7, 8]}).keys == a.keys
    other = make_study(TEACH, ["YES", "YES", "1"])         # another typed line: other keys
    assert not set(make_plan(other, {"zeta": "0.12:0.22:3", "wn": [7, 8]}).keys) & set(a.keys)
    s = make_plan(study, {"wn": [7, 8]}, {"zeta": "normal(0.16,0.01)"}, n=4, seed=3)
    assert len(s.points) == 8
    draws = [p["zeta"] for p in s.points]
    assert draws[:4] == draws[4:]                           # the same draws at each grid point
    again = make_plan(study, {"wn": [7, 8]}, {"zeta": "normal(0.16,0.01)"}, n=4, seed=3)
    assert draws == [p["zeta"] for p in again.points]


# ------------------------------------------------------------------ running
def test_the_issue_command_writes_9_rows(tmp_path, capsys):
    status = _sweep(tmp_path, "--vary", "zeta=0.12:0.22:3", "--vary", "wn=7:9:3",
                    "--engine", "serial")
    assert status == 0, capsys.readouterr().err
    rows = _rows(tmp_path / "out" / "results.csv")
    assert len(rows) == 9
    assert list(rows[0])[:3] == ["key", "zeta", "wn"]
    assert {(float(r["zeta"]), float(r["wn"])) for r in rows} == {
        (z, w) for z in (0.12, 0.17, 0.22) for w in (7.0, 8.0, 9.0)}
    assert all(r["error"] == "" and r["stops"] == "1" for r in rows)
    res = {(float(r["zeta"]), float(r["wn"])): float(r["residual_fe_m_s"]) for r in rows}
    # TEACH's 240/79 was fitted to the arm of dino.toml (zeta 0.162, wn 8.236): the
    # grid point nearest it rings least, the far corners most
    assert min(res, key=res.get) == (0.17, 8.0)
    assert res[(0.12, 9.0)] > 3 * res[(0.17, 8.0)]
    readme = (tmp_path / "out" / "README.md").read_text()
    assert "9 points" in readme and "axis1.fully_extended.zeta" in readme
    assert (tmp_path / "out" / "heatmap_zeta__wn.png").stat().st_size > 10000


def test_a_point_that_raises_is_recorded_and_the_sweep_goes_on(tmp_path, capsys):
    status = _sweep(tmp_path, "--vary", "zeta=1.5,0.16", "--vary", "pose.axis2=200,100",
                    "--engine", "serial")
    out = capsys.readouterr().out
    assert status == 0
    rows = {(r["zeta"], r["pose.axis2"]): r for r in _rows(tmp_path / "out" / "results.csv")}
    assert rows[("1.5", "100.0")]["error"].startswith(
        "PlantConfigError: axis1.fully_extended.zeta: 1.5 is impossible")
    assert rows[("0.16", "200.0")]["error"].startswith(
        "ValueError: axis2: 200 deg is outside the joint's range")
    ok = rows[("0.16", "100.0")]
    assert ok["error"] == "" and float(ok["residual_m_s"]) > 0
    assert rows[("1.5", "100.0")]["residual_m_s"] == "nan"
    assert "3 failed" in out
    assert "## Failed points" in (tmp_path / "out" / "README.md").read_text()


def test_resume_runs_no_finished_point_again(tmp_path, monkeypatch, capsys):
    assert _sweep(tmp_path, "--vary", "wn=7.5,8.5", "--engine", "serial") == 0
    first = _rows(tmp_path / "out" / "results.csv")
    # without --resume an existing sweep is not overwritten
    assert _sweep(tmp_path, "--vary", "wn=7.5,8.5", "--engine", "serial") == 2
    assert "--resume" in capsys.readouterr().err
    ran = []
    real = sweep_point.evaluate

    def counting(study, names, values, key):
        ran.append(values["wn"])
        return real(study, names, values, key)
    monkeypatch.setattr(sweep_point, "evaluate", counting)
    assert _sweep(tmp_path, "--vary", "wn=7.5,8.5,9.5", "--engine", "serial", "--resume") == 0
    assert ran == [9.5]
    again = _rows(tmp_path / "out" / "results.csv")
    assert again[:2] == first and again[2]["wn"] == "9.5"
    assert "1 run, 2 already done" in capsys.readouterr().out
    ran.clear()
    assert _sweep(tmp_path, "--vary", "wn=7.5,8.5,9.5", "--engine", "serial", "--resume") == 0
    assert ran == []
    # another set of names cannot resume this file
    assert _sweep(tmp_path, "--vary", "zeta=0.1,0.2", "--engine", "serial", "--resume") == 2
    assert "are not this sweep's" in capsys.readouterr().err


def test_two_dask_workers_give_exactly_the_serial_rows(tmp_path, capsys):
    pytest.importorskip("distributed", reason="dask.distributed: pip install '.[cluster]'")
    spec = ["--vary", "zeta=0.14,0.19,1.2", "--vary", "payload=0,0.8"]
    assert _sweep(tmp_path, *spec, "--engine", "serial", out="serial") == 0
    assert _sweep(tmp_path, *spec, "--engine", "dask", "--workers", "2", out="dask") == 0
    out = capsys.readouterr().out
    assert "LocalCluster of 2 worker processes" in out
    serial = (tmp_path / "serial" / "results.csv").read_text()
    assert (tmp_path / "dask" / "results.csv").read_text() == serial
    rows = _rows(tmp_path / "serial" / "results.csv")
    assert len(rows) == 6 and sum(bool(r["error"]) for r in rows) == 2     # zeta 1.2 twice


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="workers are forked on Linux")
def test_local_workers_are_forked_frozen_and_without_dasks_profiler(monkeypatch):
    pytest.importorskip("distributed", reason="dask.distributed: pip install '.[cluster]'")
    real = sweep_point.evaluate

    def seen(study, names, values, key):      # runs in a worker only if it was forked
        import gc
        import os

        from distributed import get_worker
        row = real(study, names, values, key)
        callbacks = get_worker().periodic_callbacks
        row["error"] = (f"pid {os.getpid()} profile {'profile' in callbacks} "
                        f"frozen {gc.get_freeze_count() > 0}")
        return row
    monkeypatch.setattr(sweep_point, "evaluate", seen)
    rows = sweep(TEACH, vary={"wn": [7.8, 8.6]}, inputs=SAVED, engine="dask", workers=2,
                 max_virtual_seconds=0.5)
    assert len(rows) == 2
    for r in rows:
        assert r["error"].startswith("pid "), f"not a forked worker: {r['error']!r}"
        pid, profile, frozen = r["error"].split()[1::2]
        assert int(pid) != os.getpid() and profile == "False" and frozen == "True", r["error"]


def test_an_existing_cluster_by_its_scheduler_address(tmp_path, capsys):
    distributed = pytest.importorskip("distributed", reason="pip install '.[cluster]'")
    spec = ["--vary", "wn=7.8,8.6"]
    assert _sweep(tmp_path, *spec, "--engine", "serial", out="serial") == 0
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        address = cluster.scheduler_address
        assert _sweep(tmp_path, *spec, "--scheduler", address, out="remote") == 0
    assert f"the cluster at {address}" in capsys.readouterr().out
    assert ((tmp_path / "remote" / "results.csv").read_text()
            == (tmp_path / "serial" / "results.csv").read_text())


def test_without_dask_it_says_how_and_runs_serially(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "dask.distributed", None)    # import fails
    assert _sweep(tmp_path, "--vary", "wn=8,8.5") == 0
    captured = capsys.readouterr()
    assert "pip install 'retro[cluster]'" in captured.err and "running serially" in captured.err
    assert "on this process" in captured.out
    assert len(_rows(tmp_path / "out" / "results.csv")) == 2


def test_from_python_a_table(tmp_path):
    from retro.sweep import as_array
    rows = sweep(TEACH, {"wn": [7.5, 8.5]}, {"zeta": "uniform(0.14,0.18)"}, n=2, seed=1,
                 inputs=SAVED, max_virtual_seconds=float(BUDGET), out=tmp_path / "py")
    assert len(rows) == 4 and all(r["error"] == "" for r in rows)
    assert isinstance(rows[0]["residual_m_s"], float) and rows[0]["stops"] == 1
    assert rows[0]["outcome"] == "budget" and rows[0]["positions"] == 0
    arr = as_array(rows)
    assert arr.shape == (4,) and arr["wn"].tolist() == [7.5, 7.5, 8.5, 8.5]
    assert (tmp_path / "py" / "distributions.png").exists()
    back = _rows(tmp_path / "py" / "results.csv")
    assert [float(r["residual_m_s"]) for r in back] == [r["residual_m_s"] for r in rows]


def test_measures_of_a_plain_and_a_compensated_stop():
    """The measures on CONTROL's fully extended stop: plain (valve closed) against
    TEACH's 240/79, both through plant.metrics."""
    from plant.scenarios import FE_POSE
    from retro.experiment import run_listing
    got = {}
    for name, typed in (("plain", ["1", "1667", "2500", "0", "0", "0"]),
                        ("teach", ["1", "1667", "240", "79", "2500", "0"])):
        r = run_listing(str(REPO / "basic_src" / "CONTROL.BAS"), typed,
                        pose={**FE_POSE, "axis1": 50.0}, sample_ms=10, tail_s=2.5)
        got[name] = sweep_point.measures(r)
    p, t = got["plain"], got["teach"]
    assert p["stops"] == t["stops"] == 1
    assert t["residual_fe_m_s"] < 0.1 * p["residual_fe_m_s"]      # fig. 6.2.2: nearly deadbeat
    assert p["overshoot_fe_pct"] > 50 > t["overshoot_fe_pct"]
    assert math.isinf(p["settling_fe_s"]) and t["settling_fe_s"] < 1.5
    assert p["positions"] == 0 and p["axes_errors"] == 0 and p["outcome"] == "input"


def test_the_worked_study_on_a_small_grid(tmp_path, monkeypatch):
    """retro.sweep.study: TEACH's stop as a % of the plain stop on the same arm."""
    from retro.sweep import study
    monkeypatch.setitem(study.ERRORS_PCT, "quick", (0.0, 20.0))
    monkeypatch.setitem(study.PAYLOADS_KG, "quick", (0.0,))
    f = study.study_figure(tmp_path, "png")
    pct = f.numbers["pct"][0.0]                 # [wn error][zeta error]
    assert f.numbers["failed"] == 0
    assert pct[0][0] < 10                       # the fitted arm: nearly deadbeat (fig. 6.2.2)
    assert pct[1][0] > 2 * pct[0][0]            # wn 20 % off rings more, as fig. 5.5
    assert all(p < 100 for row in pct for p in row)
    assert f.claims[0].holds
    rows = _rows(tmp_path / "fig_sweep_teach.csv")
    assert len(rows) == 4
    assert float(rows[0]["residual_pct_of_plain"]) == pytest.approx(pct[0][0], rel=1e-5)
    assert len(_rows(tmp_path / "sweep_teach" / "results.csv")) == 8     # 4 arms x 2 stops


def test_out_onto_a_file_is_a_usage_error(tmp_path, capsys):
    (tmp_path / "afile").write_text("")
    status = _sweep(tmp_path, "--vary", "zeta=0.1,0.2", out="afile")
    err = capsys.readouterr().err
    assert status == 2 and err.startswith("retro: ") and err.count("\n") == 1
    assert "not a folder" in err


def test_an_unreachable_scheduler_is_one_line_and_leaves_no_results(tmp_path, capsys):
    pytest.importorskip("dask.distributed", reason="dask[distributed] is not installed")
    status = _sweep(tmp_path, "--vary", "zeta=0.1,0.2", "--scheduler", "tcp://127.0.0.1:1")
    err = capsys.readouterr().err
    assert status == 2 and "cannot reach a dask scheduler" in err
    assert err.strip().count("\n") == 0, err
    assert not (tmp_path / "out" / "results.csv").exists()   # the same command can run again
