"""The one-pass single add and POLY (retro/basic/sngfast.py) give the value
the core's arithmetic gives and the T-states sngcost's two-step forms charge, on random
singles chosen to reach every path (NORMAL's whole bytes and byte-wise finish, the
rounding carried through whole bytes, cancellation, exponents 25 or more apart)."""

import random

from retro.basic import sngcost as sc
from retro.basic import sngfast
from retro.basic import sngfn as sfn
from retro.numbers import mathb, mathfn, mbf


def _single(r: random.Random) -> float:
    k = r.random()
    if k < .4:
        return mbf.s_from_float(r.choice((1, -1)) * r.uniform(.5, 1) * 2.0 ** r.randint(-40, 40))
    if k < .8:
        bits = {r.randrange(24) for _ in range(r.randint(0, 3))}
        m = (1 << 23) | sum(1 << b for b in bits) if r.random() < .5 else \
            0xFFFFFF ^ sum(1 << b for b in bits - {23})
        return r.choice((1, -1)) * 2.0 ** r.randint(-44, 20) * m
    if k < .9:
        return r.choice((0.0, 1.0, -1.0, .5, 2.0 ** -120, -2.0 ** 110, mbf.MAX_S))
    return mbf.s_from_float(r.uniform(-1, 1) * 2.0 ** r.randint(-127, 126))



def test_the_one_pass_add_is_the_two_steps():
    r = random.Random(23)
    hits = 0
    for k in range(30000):
        reg, fac = _single(r), _single(r)
        if k % 13 == 0:
            reg = -fac
        elif k % 7 == 0 and abs(fac) < 1e30:    # near-cancellation: a few ulps apart
            reg = -mbf.sadd(fac, mbf.s_from_float(fac * 2.0 ** -r.randint(20, 23)))
        sub = bool(k & 1)
        got = sngfast.add(reg, fac, sub)
        if got is None:
            continue
        hits += 1
        value = mbf.sadd(fac, reg)
        assert got[0] == value and str(got[0]) == str(value), (reg, fac)
        assert got[1] == sc._add_fast(reg, fac, sub, value), (reg, fac, sub)
    assert hits > 20000


def _reference_poly(x, coeffs):
    """sngcost's costed POLY without the one pass."""
    run = sfn._Costed()
    saved = sfn._fast_poly
    sfn._fast_poly = lambda x, c: None
    try:
        value = run.poly(x, coeffs)
    finally:
        sfn._fast_poly = saved
    return value, run.t + 2 * (len(coeffs) - 1) * sc.LINE2, run.fault


def test_the_one_pass_poly_is_the_two_steps():
    r = random.Random(29)
    tables = (mathfn._SINCON, mathfn._EXPBCN, mathfn._ATNCON, mathfn._LOGP, mathfn._LOGQ,
              mathb._LOG2P, mathb._ATNP)
    hits = 0
    for k in range(6000):
        coeffs = tables[k % len(tables)]
        x = _single(r) if k % 3 else mbf.s_from_float(r.uniform(-1, 1))
        got = sngfast.poly(x, coeffs)
        if got is None:
            continue
        hits += 1
        value, t, fault = _reference_poly(x, coeffs)
        assert not fault
        assert got == (value, t), (x, coeffs)
    assert hits > 4000


def test_a_cancellation_and_far_exponents_leave_the_one_pass():
    assert sngfast.add(-1.5, 1.5) is None                 # the result is 0
    assert sngfast.add(0.0, 1.5) is None                  # an operand 0
    assert sngfast.add(2.0 ** -110, 1.0) is None          # near the range's end
    assert sngfast.poly(0.0, mathfn._SINCON) is None
    # floats of more than 24 bits (no single holds them) take the two steps too
    assert sngfast.add(1.0 + 2.0 ** -30, 1.0) is None
    assert sngfast.poly(1.0 + 2.0 ** -30, mathfn._SINCON) is None


def _generic(name: str, x: float):
    """fn_value_cost's run of ``name`` under sngfn._Costed (no one-pass routine)."""
    saved = sfn._FAST_FN
    sfn._FAST_FN = {}
    try:
        return sfn.fn_value_cost.__wrapped__(name, x)
    finally:
        sfn._FAST_FN = saved


def test_the_one_pass_sin_cos_exp_atn_are_the_costed_runs():
    """SIN, COS, EXP and ATN in one pass (sngfn._sin_fast, _exp_fast, _atn_fast) give
    the value and the T-states of the routine run operation by operation
    (sngfn._Costed); each way off their common path (a zero, SIN's tiny arguments,
    EXP's ends, a whole turn, far exponents) runs the routine under _Costed, the same
    as before."""
    r = random.Random(31)
    odd = [0.0, 1e-30, -1e-30, 1e30, 88.0, 88.7, -88.7, 87.9, -90.0, 127.0, 0.25, 0.5,
           1.0, -1.0, 1e-7, 3e-7, 1e-8, 6.2831853, 1e6, 12345.678, 2.0 ** -24, -2.0 ** -25]
    hits = 0
    for k in range(8000):
        name = ("SIN", "COS", "EXP", "ATN")[k % 4]
        x = (odd[k // 4] if k // 4 < len(odd) else
             r.uniform(-10, 10) if k % 2 else r.uniform(-1, 1) * 10 ** r.uniform(-12, 3))
        x = mbf.s_from_float(x) if x == x else x
        fast = sfn._FAST_FN[name](x)
        want = _generic(name, x)
        if fast is not None:
            hits += 1
            assert fast == want, (name, x)
        assert sfn.fn_value_cost.__wrapped__(name, x) == want, (name, x)
    assert hits > 5500
