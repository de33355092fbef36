"""The pots' noise kept in a cache (plant/noise.py): the same draws as numpy's streams,
in the same order, and a run that reads only pots never imports numpy."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

import plant.noise as noise
from plant import Arm

REPO = Path(__file__).resolve().parents[1]


def _numpy_draws(seed, index, n):
    return np.random.default_rng(np.random.SeedSequence(seed).spawn(5)[2 + index]) \
        .standard_normal(n).tolist()


def _drawn(pn, batches, n=1024):
    out = []
    for _ in range(batches):
        out += pn.batch(n)
    return out


def test_cached_draws_are_numpy_s_across_batches_and_a_longer_file(tmp_path, monkeypatch):
    monkeypatch.setattr(noise, "FIRST", 3000)          # the file grows within the test
    want = _numpy_draws(7, 1, 9 * 1024)
    first = noise.PotNoise(7, 1, tmp_path)
    assert _drawn(first, 9) == want                  # written at 3000, then 6000, then 12000
    files = list(tmp_path.iterdir())
    assert len(files) == 1

    def no_numpy(seed):
        raise AssertionError("the cache should have served these draws")
    monkeypatch.setattr(noise, "streams", no_numpy)
    assert _drawn(noise.PotNoise(7, 1, tmp_path), 9) == want
    assert noise.PotNoise(7, 1, tmp_path).batch(5) == want[:5]


def test_a_stale_or_corrupt_file_is_a_miss(tmp_path, monkeypatch):
    want = _numpy_draws(3, 0, 2048)
    assert _drawn(noise.PotNoise(3, 0, tmp_path), 2) == want
    (path,) = tmp_path.iterdir()
    real = noise._numpy_stamp()
    monkeypatch.setattr(noise, "_numpy_stamp", lambda: real + ";another numpy")
    assert _drawn(noise.PotNoise(3, 0, tmp_path), 2) == want          # rewritten for that key
    path.write_bytes(b"\x00not marshal")
    assert _drawn(noise.PotNoise(3, 0, tmp_path), 2) == want
    other = noise.PotNoise(4, 0, tmp_path).batch(10)                 # another seed, its own file
    assert other == _numpy_draws(4, 0, 10)


def test_no_cache_is_numpy_s_stream(tmp_path):
    assert _drawn(noise.PotNoise(0, 2, None), 3, 500) == _numpy_draws(0, 2, 1500)
    assert list(tmp_path.iterdir()) == []


def test_an_arm_reads_the_same_pots_and_hum_with_the_cache(tmp_path):
    def reads(arm):
        arm.set_enable(0.0, True)
        arm.set_drive(0.0, 1, 1)
        arm.set_drive(0.0, 2, 2)
        return [arm.voltage(c, 0.001 * k) for k in range(1, 1500) for c in (1, 2, 3)]
    plain = reads(Arm(seed=5))
    assert reads(Arm(seed=5, cache_dir=tmp_path)) == plain
    assert reads(Arm(seed=5, cache_dir=tmp_path)) == plain              # from the files
    tones = np.random.default_rng(np.random.SeedSequence(5).spawn(5)[0])
    phases = [tones.uniform(0, 2 * np.pi), tones.uniform(0, 2 * np.pi)]
    assert [ph for _, _, ph in Arm(seed=5, cache_dir=tmp_path).acc.tones] == phases


def test_an_arm_that_only_drives_and_reads_pots_never_imports_numpy(tmp_path):
    code = ("import sys; from plant import Arm\n"
            "def go():\n"
            "    arm = Arm(seed=0, cache_dir=sys.argv[1]); arm.set_enable(0.0, True)\n"
            "    arm.set_drive(0.0, 1, 1)\n"
            "    return sum(arm.voltage(c, 0.002 * k) for k in range(1, 600) for c in (1, 2, 3))\n"
            "print(repr(go()), 'numpy' in sys.modules)\n")
    env = dict(os.environ, PYTHONPATH=str(REPO))
    first = subprocess.run([sys.executable, "-c", code, str(tmp_path)], env=env,
                           capture_output=True, text=True, check=True).stdout.split()
    again = subprocess.run([sys.executable, "-c", code, str(tmp_path)], env=env,
                           capture_output=True, text=True, check=True).stdout.split()
    assert first == [again[0], "True"]               # the first run drew with numpy
    assert again[1] == "False"
