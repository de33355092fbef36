"""Teaching by hand: back-driving the simulated arm while the program waits at an INPUT.

In 1983 TEACH's operator pushed DINO into each pose by hand, then pressed 0 and RETURN,
and the program read the three pots (CALL ADC08).  Here a *hand* does the pushing, in
joint degrees, through the plant: the joints follow a smooth push (raised-cosine speed
profile) at a hand speed, the flexible horizontal axis gets that joint motion as its
input and rings if pushed fast, and the arm is then left to settle.  Nothing is
written into the A/D: ADC08 reads whatever the pots give at the time of its IN.

**The clock.**  The run's single T-state counter stays the one clock.  A move starts
at the present virtual time of the machine's ``Clock``, and when it is done (push plus
settling) the harness advances that clock by its duration.  So the program's next statement
runs at the time the arm has reached, the bus events, the strip chart and the arm's
own clock agree, and nothing is charged to BASIC: this is time the person spent at
the keyboard while the program sat in INPUT.

**Pose syntax** (a line of a ``--poses`` file, or the rest of a ``!pose`` line); items
are separated by spaces or commas:

    axis1=80 axis2=107 axis3=110     joint angles in degrees (axis1..axis5)
    base=80 shoulder=107 elbow=110   the same by name (wrist=axis4, hand=axis5)
    pot1=91 pot2=101 pot3=-115       a pot reading: the A/D byte ADC08 gives (0..255),
                                     or TEACH's signed value (-127..127: byte - 255
                                     above 127); the joint goes to the middle of
                                     that byte's step
    speed=20                         hand speed, degrees per second (default 20)
    settle=2                         seconds to let the arm settle after (default 2)
    p1                               a pose named earlier; items after it override

A joint left out stays where it is.  In a poses file:

    # a comment (also after a pose: axis1=80   # the bin)
    p1: axis1=80 axis2=107 axis3=110   named p1, and the next pose to place
    p1                                 p1 again
    p1 axis3=100                       p1 with the elbow at 100 degrees

Each pose line of the file is placed once, in order, when the program waits at the
INPUT after printing ``PLACE ROBOT IN POSITION`` (TEACH line 1080) -- before the answer
(the zero key) is read, so the pots are in that pose when line 1110 reads them.  If
the file has run out, the arm stays where it is (a message says so).

**Harness commands**, typed at any INPUT (at a terminal, or as lines of ``--input``);
they are not given to BASIC, which goes on waiting at the same INPUT:

    !pose SPEC    push the arm to SPEC (the syntax above; names from --poses)
    !where        the joint angles and the three pot readings (volts, ADC08's byte)
    !wait S       let S virtual seconds pass (the arm settles)
    !help         this list

A pose outside a joint's range is refused with the joint's limits; the arm is not
moved.  Output of the hand goes to the console, each line starting with ``[hand]``.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

from ..hardware import byte_to_volts, volts_to_byte
from ..record import Record

DEFAULT_SPEED = 20.0          # deg/s: an unhurried push (assumed)
DEFAULT_SETTLE = 2.0          # s: about 2.7 time constants of the horizontal mode
# Bounds that keep a push, a settle and a wait finite work (a push at 1e-9 deg/s would
# take 3000 years of arm time and all the memory there is).
SPEED_RANGE = (0.1, 10_000.0)   # deg/s
MAX_WAIT_S = 600.0              # settle=, !wait: at most ten virtual minutes
PIECES = 24                   # constant-velocity pieces of the raised-cosine push
TRIGGER = "PLACE ROBOT IN POSITION"
PREFIX = "[hand] "
ALIASES = {"base": 1, "shoulder": 2, "elbow": 3, "wrist": 4, "hand": 5}
HELP = [
    "!pose SPEC   push the arm, e.g. !pose axis1=80 axis2=107 axis3=110",
    "             also base= shoulder= elbow= wrist= hand= (degrees),",
    "             potN=BYTE, speed=DEG/S, settle=S, a pose name",
    "!where       joint angles and pot readings (volts, the byte ADC08 gives)",
    "!wait S      let S virtual seconds pass",
    "!help        this list; the program keeps waiting at its INPUT",
]


class PoseError(ValueError):
    """A pose that cannot be parsed or is out of the arm's range."""


class Pose(Record):
    _fields = ("joints", "speed", "settle", "label")

    def __init__(self, joints: dict, speed: float = DEFAULT_SPEED,
                 settle: float = DEFAULT_SETTLE, label: str = ""):
        self.joints = joints              # axis number -> degrees
        self.speed = speed
        self.settle = settle
        self.label = label


class Move(Record):
    """What one push did: when, where to, and what the pots read after."""
    _fields = ("t_start", "t_end", "pose", "bytes", "label")

    def __init__(self, t_start: float, t_end: float, pose: dict, bytes: dict,
                 label: str = ""):
        self.t_start = t_start
        self.t_end = t_end
        self.pose = pose                  # axisN -> degrees reached
        self.bytes = bytes                # axis -> the A/D byte of its pot at rest (no noise)
        self.label = label


def teach_signed(b: int) -> int:
    """TEACH 2030-2050 and 3110: ``IF X% > 127 THEN X% = X% - 255``."""
    return b - 255 if b > 127 else b


def _number(text: str, what: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise PoseError(f"{what}: {text!r} is not a number") from None
    if not math.isfinite(value):
        raise PoseError(f"{what}: {text!r} is not a number")
    return value


def parse_pose(text: str, arm, names: dict | None = None) -> Pose:
    """A pose spec (see the module docstring), checked against ``arm``'s joint ranges."""
    names = names or {}
    pose = Pose({})
    for item in (s for s in re.split(r"[\s,]+", text.strip()) if s):
        key, eq, value = item.partition("=")
        key = key.lower()
        if not eq:
            if item not in names:
                raise PoseError(f"{item!r}: not a pose name defined earlier, nor KEY=VALUE")
            base = names[item]
            pose.joints.update(base.joints)
            pose.speed, pose.settle = base.speed, base.settle
            continue
        if key == "speed":
            pose.speed = _number(value, item)
            lo, hi = SPEED_RANGE
            if not lo <= pose.speed <= hi:
                raise PoseError(f"{item}: the speed must be {lo:g} to {hi:g} deg/s")
        elif key == "settle":
            pose.settle = _number(value, item)
            if not 0 <= pose.settle <= MAX_WAIT_S:
                raise PoseError(f"{item}: the settling time must be 0 to {MAX_WAIT_S:g} s")
        elif re.fullmatch(r"pot[123]", key):
            a = int(key[3])
            b = int(_number(value, item)) if float(_number(value, item)).is_integer() else None
            if b is None or not -127 <= b <= 255:
                raise PoseError(f"{item}: a pot reading is an A/D byte, 0..255, or TEACH's "
                                "signed value -127..127")
            if b < 0:
                b += 255                               # TEACH's X% - 255, undone
            pose.joints[a] = arm.pot_angle_deg(a, byte_to_volts(b))   # the step's middle
        else:
            a = ALIASES.get(key)
            if a is None and re.fullmatch(r"axis[1-5]", key):
                a = int(key[4])
            if a is None:
                raise PoseError(f"{item}: expected axis1..axis5 (or base, shoulder, elbow, "
                                "wrist, hand), potN, speed or settle")
            pose.joints[a] = _number(value, item)
    check_range(arm, pose.joints)
    return pose


def check_range(arm, joints: dict) -> None:
    for a, deg in sorted(joints.items()):
        lo, hi = arm.joint_range(a)
        if not lo - 1e-9 <= deg <= hi + 1e-9:
            raise PoseError(f"axis{a}: {deg:g} deg is outside the joint's range "
                            f"{lo:.1f}..{hi:.1f} deg")


def parse_poses(text: str, arm, source: str = "poses") -> tuple[list[Pose], dict]:
    """The poses of a poses file, in order, and the names it defines."""
    poses, names = [], {}
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        label = ""
        m = re.match(r"([A-Za-z_][\w.-]*)\s*:(.*)$", line)
        if m:
            label, line = m.group(1), m.group(2)
            if re.fullmatch(r"axis[1-5]|pot[123]|speed|settle", label.lower()) or \
                    label.lower() in ALIASES:
                raise PoseError(f"{source} line {n}: {label!r} cannot be a pose name")
        try:
            pose = parse_pose(line, arm, names)
        except PoseError as exc:
            raise PoseError(f"{source} line {n}: {exc}") from None
        if not pose.joints:
            raise PoseError(f"{source} line {n}: no joint given")
        first = re.split(r"[\s,]+", line.strip())[0]
        pose.label = label or (first if first in names else f"line {n}")
        if label:
            names[label] = pose
        poses.append(pose)
    return poses, names


class Hand(Record):
    """The harness at INPUT: a person's hand on the simulated arm (see the module doc).

    ``Hand(link, poses=..., names=...).attach(run)`` sets ``run.harness``."""
    _fields = ("link", "poses", "names", "trigger", "moves", "_seen", "_next_pose")

    def __init__(self, link, poses: list | None = None, names: dict | None = None,
                 trigger: str = TRIGGER, moves: list | None = None, _seen: str = "",
                 _next_pose: int = 0):
        self.link = link                  # retro.machine.plantlink.PlantLink
        self.poses = [] if poses is None else poses   # Pose, placed at each TRIGGER prompt
        self.names = {} if names is None else names
        self.trigger = trigger
        self.moves = [] if moves is None else moves   # Move, one per push
        self._seen = _seen
        self._next_pose = _next_pose

    @classmethod
    def from_file(cls, link, path: Path | None) -> Hand:
        if path is None:
            return cls(link)
        poses, names = parse_poses(Path(path).read_text(encoding="latin-1"), link.arm,
                                   str(path))
        return cls(link, poses, names)

    @property
    def arm(self):
        return self.link.arm

    def attach(self, run) -> Hand:
        run.harness = self
        before = run.con.on_output

        def seen(text: str) -> None:
            self._seen = (self._seen + text)[-400:]
            if before is not None:
                before(text)
        run.con.on_output = seen
        return self

    # ------------------------------------------------------------------ the hook
    def before_input(self, run) -> None:
        run.con.flush()
        if self.trigger in self._seen:
            if self._next_pose < len(self.poses):
                pose = self.poses[self._next_pose]
                self._next_pose += 1
                self._say(run, f"placing pose {self._next_pose} ({pose.label})")
                self._push(run, pose)
            elif self.poses:
                self._say(run, "no pose left in --poses: the arm stays where it is")
        self._seen = ""

    def take(self, text: str, run) -> bool:
        line = text.strip()
        if not line.startswith("!"):
            return False
        cmd, _, rest = line[1:].strip().partition(" ")
        cmd = cmd.lower()
        try:
            if cmd == "pose":
                self._push(run, parse_pose(rest, self.arm, self.names))
            elif cmd == "where":
                self._where(run)
            elif cmd == "wait":
                s = _number(rest.strip(), "!wait")
                if not 0 <= s <= MAX_WAIT_S:
                    raise PoseError(f"!wait: the time must be 0 to {MAX_WAIT_S:g} s")
                self._advance(run, self._ticks(run) + round(s * self.hz))
                self._where(run)
            elif cmd in ("help", "?", ""):
                for h in HELP:
                    self._say(run, h)
            else:
                self._say(run, f"unknown command !{cmd}; !help lists them")
        except PoseError as exc:
            self._say(run, f"refused: {exc}")
            self._say(run, "the arm was not moved")
        self._seen = ""
        return True

    # ------------------------------------------------------------------ moving
    @property
    def clock(self):
        return self.link.machine.clock

    @property
    def hz(self) -> float:
        return self.clock.hz

    def _ticks(self, run) -> int:
        return self.clock.tstates

    def _advance(self, run, ticks: int) -> None:
        """The arm (and the recorder's grid) on to T-state ``ticks``; the clock too."""
        self.link.sample_to(ticks)
        self.arm.sync(ticks / self.hz)
        self.clock.tstates = ticks

    def move(self, run, pose: Pose) -> Move:
        """Push the arm into ``pose`` through the plant; see the module docstring."""
        arm = self.arm
        check_range(arm, pose.joints)
        t_start = self._ticks(run)
        self._advance(run, t_start)
        for a in pose.joints:
            if arm.valve_open(a):
                raise PoseError(f"axis{a}'s valve is open (the program drives it)")
        # oil still flowing after a valve shut (the off-lag): the push starts after it
        busy = [t for t in (arm.flow_ends(a) for a in pose.joints) if t is not None]
        if busy:
            self._advance(run, max(t_start, math.ceil(max(busy) * self.hz) + 1))
        x0 = {a: arm.piston(a) for a in pose.joints}
        x1 = {a: arm.piston_for(a, deg) for a, deg in pose.joints.items()}
        swing = max((abs(deg - arm.joint_deg(a, x0[a])) for a, deg in pose.joints.items()),
                    default=0.0)
        T0 = self._ticks(run)
        duration = swing / pose.speed
        if duration > 0:
            marks = [T0 + round(duration * self.hz * k / PIECES) for k in range(PIECES + 1)]
            frac = [(1 - math.cos(math.pi * k / PIECES)) / 2 for k in range(PIECES + 1)]
            for k in range(PIECES):
                if k:
                    self._advance(run, marks[k])
                dt = (marks[k + 1] - marks[k]) / self.hz
                for a in pose.joints:
                    xa = x0[a] + (x1[a] - x0[a]) * frac[k]
                    va = (x1[a] - x0[a]) * (frac[k + 1] - frac[k]) / dt if dt > 0 else 0.0
                    arm.back_drive(a, xa, va)
            self._advance(run, marks[-1])
            for a in pose.joints:
                arm.back_drive(a, x1[a], 0.0)
        self._advance(run, self._ticks(run) + round(pose.settle * self.hz))
        t_end = self._ticks(run)
        reached = arm.pose(t_end / self.hz)
        return Move(t_start / self.hz, t_end / self.hz, reached, self.pot_bytes(run),
                    pose.label)

    def pot_bytes(self, run) -> dict:
        t = self._ticks(run) / self.hz
        arm = self.arm
        return {a: volts_to_byte(arm.pot_volts(a, t)) for a in (1, 2, 3)}

    # ------------------------------------------------------------------ talking
    def _say(self, run, text: str) -> None:
        con = run.con
        con.newline_if_needed()
        con.write(PREFIX + text)
        con.newline()
        con.flush()

    def _push(self, run, pose: Pose) -> None:
        m = self.move(run, pose)
        self.moves.append(m)
        self._say(run, f"pushed to {_fmt(pose.joints)}")
        self._say(run, f"  at {pose.speed:g} deg/s, then {pose.settle:g} s to settle: "
                       f"{m.t_end - m.t_start:.2f} virtual s")
        self._where(run)

    def _where(self, run) -> None:
        t = self._ticks(run) / self.hz
        arm = self.arm
        pose = arm.pose(t)
        self._say(run, f"t = {t:.3f} s, region {arm.region(t)}")
        for a in (1, 2, 3):
            v = arm.pot_volts(a, t)
            b = volts_to_byte(v)
            self._say(run, f"  axis{a} {pose[f'axis{a}']:7.2f} deg  pot {v:+7.3f} V  "
                           f"ADC08 byte {b:3d} ({b:02X}H), TEACH {teach_signed(b):+4d}")


def _fmt(joints: dict) -> str:
    return " ".join(f"axis{a}={deg:.1f}" for a, deg in sorted(joints.items()))
