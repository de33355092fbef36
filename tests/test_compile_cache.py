"""The compiled-program cache: a hit runs the same, without the parser or Lark."""

import subprocess
import sys

from conftest import REPO

PROBE = ("import sys; from retro import cli; status = cli.main(['run', sys.argv[1], '--plant', "
         "'none']); print('LARK' if 'lark' in sys.modules else 'NOLARK', "
         "'MODEL' if 'retro.basic.model' in sys.modules else 'NOMODEL', status)")


def _run(prog, cache_dir):
    env = {"RETRO_CACHE_DIR": str(cache_dir), "PATH": "/usr/bin:/bin", "PYTHONPATH": str(REPO)}
    r = subprocess.run([sys.executable, "-c", PROBE, str(prog)], capture_output=True, text=True,
                       cwd=REPO, env=env, timeout=120)
    return r.stdout, r.stderr


def test_the_second_run_comes_from_the_cache(tmp_path):
    prog = tmp_path / "p.bas"
    prog.write_text('10 DEF FNA(X)=X*2\n20 FOR I=1 TO 3: PRINT FNA(I);: NEXT\n30 PRINT "OK"\n')
    first, _ = _run(prog, tmp_path / "cache")
    second, _ = _run(prog, tmp_path / "cache")
    assert first.endswith("\nLARK MODEL 0\n")
    # a hit makes none of model's dataclasses either (the cost modules read it lazily)
    assert second.endswith("\nNOLARK NOMODEL 0\n")
    assert first.replace("LARK MODEL", "") == second.replace("NOLARK NOMODEL", "")
    assert " 2  4  6 OK\n" in second
    # one compiled program (16 hex digits); the timing costs are kept beside it
    assert len(list((tmp_path / "cache").glob("?" * 16 + ".marshal"))) == 1


def test_a_changed_program_or_dialect_is_compiled_afresh(tmp_path, monkeypatch):
    from retro.basic import cache, compile_program, parse_program

    monkeypatch.setenv("RETRO_CACHE_DIR", str(tmp_path))
    text = "10 PRINT 1\n"
    assert cache.load(text, "bascom") is None
    compiled = compile_program(parse_program(text), "bascom")
    cache.store(text, "bascom", "", compiled)
    assert cache.load(text, "bascom").source == compiled.source
    assert cache.load(text, "mbasic") is None
    assert cache.load(text + "20 END\n", "bascom") is None
    assert cache.load(text, "bascom", "/E") is None
    for p in tmp_path.iterdir():
        p.write_bytes(b"not a marshal blob")          # a corrupt entry is only a miss
    assert cache.load(text, "bascom") is None
    monkeypatch.setenv("RETRO_CACHE_DIR", "off")
    cache.store(text, "bascom", "", compiled)
    assert cache.load(text, "bascom") is None


def test_compile_errors_are_never_cached(tmp_path):
    prog = tmp_path / "bad.bas"
    prog.write_text("10 GOTO 99\n")
    out1, err1 = _run(prog, tmp_path / "c")
    out2, err2 = _run(prog, tmp_path / "c")
    assert err1 == err2 and "Fatal Error" in err1
    assert not list((tmp_path / "c").glob("?" * 16 + ".marshal"))   # no program kept


def test_a_checksum_collision_is_only_a_miss(tmp_path, monkeypatch):
    from retro.basic import cache, compile_program, parse_program

    monkeypatch.setenv("RETRO_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(cache, "_path", lambda key: tmp_path / "same.marshal")
    a, b = "10 PRINT 1\n", "10 PRINT 2\n"
    cache.store(a, "bascom", "", compile_program(parse_program(a), "bascom"))
    assert cache.load(a, "bascom") is not None
    assert cache.load(b, "bascom") is None          # same file, another key


def test_a_compiled_program_pickles_after_it_ran():
    import pickle

    from retro.basic import Console, Run, compile_program, parse_program

    compiled = compile_program(parse_program("10 PRINT 1\n"), "bascom")
    Run(compiled, "bascom", Console(lines=iter(())))
    assert compiled.code is not None
    again = pickle.loads(pickle.dumps(compiled))
    assert again.code is None and again.source == compiled.source


def test_the_8080_handlers_are_kept_in_the_user_cache_not_the_package(tmp_path, monkeypatch):
    """An installed wheel's package folder may not be writable (or shared): the core's
    generated handlers go to RETRO_CACHE_DIR, and nowhere when it is off."""
    import retro.machine as machine
    from retro.machine import i8080  # noqa: F401  (declares every opcode)
    from retro.machine.i8080_room import ROOM
    from retro.machine.i8080_template import handlers_code

    package = REPO / "retro" / "machine"
    before = sorted(p.name for p in package.rglob("*.marshal"))
    entries = ROOM.entries
    monkeypatch.setenv("RETRO_CACHE_DIR", str(tmp_path / "c"))
    first = handlers_code(entries)
    kept = list((tmp_path / "c").glob("i8080-handlers-*.marshal"))
    assert len(kept) == 1
    assert handlers_code(entries) == first                 # read back: the same code
    monkeypatch.setenv("RETRO_CACHE_DIR", "off")
    assert handlers_code(entries) == first                 # compiled afresh, kept nowhere
    assert list((tmp_path / "c").iterdir()) == kept
    assert sorted(p.name for p in package.rglob("*.marshal")) == before
    assert machine.__file__.startswith(str(REPO))


def test_the_timing_costs_are_kept_in_the_user_cache_and_match_the_csv(tmp_path, monkeypatch):
    """timing.load reads retro/data/timing.csv once, then the user cache's copy (keyed by
    the CSV's size and mtime); either way every profile's costs are the CSV's, in order."""
    from retro.basic import timing
    from retro.hardware import data_rows

    want: dict = {}
    for row in data_rows("timing.csv"):
        want.setdefault(row["profile"], {})[row["construct"]] = int(row["tstates"])

    def fresh():
        timing._table.cache_clear()
        timing.load.cache_clear()
        return {p: timing.load(p).costs for p in want}

    try:
        monkeypatch.setenv("RETRO_CACHE_DIR", str(tmp_path / "c"))
        first = fresh()
        kept = list((tmp_path / "c").glob("timing-*.marshal"))
        assert len(kept) == 1
        again = fresh()                                  # read back from the cache
        kept[0].write_bytes(b"not marshal")              # a corrupt entry is a miss
        third = fresh()
        monkeypatch.setenv("RETRO_CACHE_DIR", "off")
        off = fresh()
        for got in (first, again, third, off):
            assert got == want and all(list(got[p]) == list(want[p]) for p in want)
        src = {r["construct"]: r["source"] for r in data_rows("timing.csv")
               if r["profile"] == "bascom-5.30a"}
        assert timing.load("bascom").sources == src
    finally:
        timing._table.cache_clear()
        timing.load.cache_clear()
