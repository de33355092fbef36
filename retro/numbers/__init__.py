"""Microsoft Binary Format numbers, as MBASIC 5.21 and the BASCOM 5.30a runtime compute them.

All number code of the project lives here, apart from tokenising, parsing and running.

Value representation (the contract every other package relies on):

* integer  -- Python ``int`` in -32768..32767.
* single   -- Python ``float`` that is exactly an MBF single value (24-bit mantissa,
              exponent byte 1..255 with bias 128, i.e. magnitudes 2**-128 .. <2**127);
              zero is ``0.0``.  Never -0.0, inf or nan.
* double   -- ``fractions.Fraction`` whose value is exactly an MBF double (56-bit
              mantissa, same exponent range); zero is ``Fraction(0)``.  Fractions
              compare and hash by value (also against int and float), so ``==``, ``<``
              and dict keys work; do arithmetic only through ``mbf.dadd`` etc.

A value's Python type is its BASIC type: int -> integer, float -> single,
Fraction -> double (``fout.str_num`` prints any of them).

Modules:
    errors  -- Overflow / DivisionByZero raised by the arithmetic
    mbf     -- +, -, *, /, conversions, rounding, integer ops, memory bytes (public API)
    sng     -- single-precision FADD/FMULT/FDIV (fast paths + bit-level emulation)
    dbl     -- double-precision DADD/DMULT/DDIV, DMUL10/DDIV10, bytes
    fout    -- numbers to text, as PRINT and STR$ show them
    fin     -- text to numbers: program constants, VAL, INPUT
    mathfn  -- SQR SIN COS TAN ATN EXP LOG, ^, RND
    mathb   -- BASCOM's own single-precision math routines
    dblb    -- BASCOM's double + - * / and the extension byte they share
    dmathb  -- BASCOM's math functions of double arguments; dmath: the exact-rounded rest
"""
