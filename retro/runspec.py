"""What a run is: the ``RunSpec``, its ``Result``, the errors of a spec, and the 1983
machine a spec describes (``build_machine``).

``retro.session`` runs a spec (``Session``); the engines it dispatches to (retro's
interpreter there, the real binaries in ``retro/realengine.py``) build their runs from
what is here, so this module imports nothing of them.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from .hardware import DEFAULT_CLOCK_HZ
from .record import Record

ENGINES = ("interp", "real")


class SessionError(Exception):
    """The spec cannot run: ``status`` is the exit status, ``report`` the stderr lines."""

    def __init__(self, message: str, status: int = 2, report: list[str] | None = None):
        super().__init__(message)
        self.status = status
        self.report = report if report is not None else [f"retro: {message}"]


class UsageError(SessionError, ValueError):
    """A spec that makes no sense (exit status 2)."""


class RunSpec(Record):
    """What to run, and on what.

    Parameters
    ----------
    program
        A ``Path`` to a ``.BAS`` file; a ``str``: BASIC source text if it holds a line
        end, else a file if one exists there, else one of the four listings by name
        (CONTROL, TEACH, SQBODE, TRIDENT2).
    dialect
        ``'bascom'`` (BASCOM 5.30a compiled, the default) or ``'mbasic'``.
    bascom_switches
        BASCOM's compiler switches, e.g. ``"/E/X"`` (``retro run --bascom-switches``).
    engine
        ``'interp'``: retro's own BASIC-80; ``'real'``: the real BASCOM 5.30a + L80 or
        MBASIC 5.21 from ``RETRO_BINARIES`` on retro's CP/M (``retro/realengine.py``),
        with the same machine, arm and recorders.
    machine
        ``'hle'`` (AXES and ADC08 in Python) or ``'lle'`` (AXES.MAC on the 8080 core).
    plant
        ``'dino'`` (the simulated arm on the valves and pots) or ``'none'``.
    plant_config, seed, arm
        The arm's constants (a TOML path; default ``plant/dino.toml``) and the seed of
        its sensor noise; or ``arm``, an already built ``plant.Arm``.
    pose
        Joint angles in degrees placed before the run, e.g. ``{"axis2": 107.4}``, or
        as ``retro run --pose`` writes them, ``"axis2=107.4,axis3=109.8"``.
    poses
        Teaching by hand (``retro/machine/byhand.py``): a ``Path`` to a poses file, the
        text of one, or a list of its lines.
    inputs
        The typed lines: a list (or any iterable) of lines, a ``Path`` to a file of
        them, or ``None`` for the console (``Session``'s ``stdin``).
    echo
        Echo typed lines after the prompt; ``None``: when they are scripted.
    source
        With ``plant='none'``, the A/D's bench source (``retro.machine.adc``); 0 V if
        ``None``.
    recorders
        Objects with ``start(session)`` and ``finish(session, result)``, e.g.
        ``EventsCSV(path)``, ``VCDFile(path)``, ``SamplesCSV(path)``, ``StripChart(path)``,
        ``HtmlPage(path)``; ``start`` comes after the machine and the run are built.
    sample_ms, tail_s
        Sample the arm every ``sample_ms`` virtual ms (``None``: not at all), and on for
        ``tail_s`` seconds past the end of the program.
    stamps
        Keep each piece of console output with the T-state it was printed at
        (``Result.stamps``).
    clock_hz
        The 8080 clock; ``None``: the calibrated 2.407 MHz (``retro/data/machine.csv``).
    max_virtual_seconds
        Stop the program after this much 8080 time.
    line_trace
        Record the T-state at which each BASIC line starts (``Result.line_starts``;
        ``retro run --line-trace``), as the oracle does for the real program.
    """

    _fields = ("program", "dialect", "bascom_switches", "engine", "machine", "plant",
               "plant_config", "seed", "arm", "pose", "poses", "inputs", "echo", "source",
               "recorders", "sample_ms", "tail_s", "stamps", "clock_hz",
               "max_virtual_seconds", "line_trace")

    def __init__(self, program: str | Path, dialect: str = "bascom", bascom_switches: str = "",
                 engine: str = "interp", machine: str = "hle", plant: str = "dino",
                 plant_config: Path | None = None, seed: int = 0, arm: object = None,
                 pose: dict | str | None = None, poses: Path | str | list | None = None,
                 inputs: Iterable[str] | Path | None = (), echo: bool | None = None,
                 source: object = None, recorders: list | None = None,
                 sample_ms: float | None = None, tail_s: float = 0.0, stamps: bool = False,
                 clock_hz: float | None = None, max_virtual_seconds: float = 3600.0,
                 line_trace: bool = False):
        self.program = program
        self.dialect = dialect
        self.bascom_switches = bascom_switches
        self.engine = engine
        self.machine = machine
        self.plant = plant
        self.plant_config = plant_config
        self.seed = seed
        self.arm = arm
        self.pose = pose
        self.poses = poses
        self.inputs = inputs
        self.echo = echo
        self.source = source
        self.recorders = [] if recorders is None else recorders
        self.sample_ms = sample_ms
        self.tail_s = tail_s
        self.stamps = stamps
        self.clock_hz = clock_hz
        self.max_virtual_seconds = max_virtual_seconds
        self.line_trace = line_trace

    @property
    def hz(self) -> float:
        return DEFAULT_CLOCK_HZ if self.clock_hz is None else self.clock_hz

    @property
    def name(self) -> str:
        """The program's name in messages: its path, or the listing's name."""
        p = self.program
        return "<program>" if isinstance(p, str) and "\n" in p else str(p)


class Result(Record):
    """What a run did."""

    _fields = ("stdout", "outcome", "tstates", "clock_hz", "samples", "line_events", "events",
               "arm", "run", "hand", "stamps", "budget_s", "line_starts")

    def __init__(self, stdout: str | None, outcome: object, tstates: int, clock_hz: float,
                 samples: list | None = None, line_events: list | None = None,
                 events: list | None = None, arm: object = None, run: object = None,
                 hand: object = None, stamps: list | None = None, budget_s: float = 0.0,
                 line_starts: list | None = None):
        self.stdout = stdout        # the console output (None if it went to a stream)
        self.outcome = outcome      # retro.basic.Outcome (how, line, message, status)
        self.tstates = tstates
        self.clock_hz = clock_hz
        self.samples = [] if samples is None else samples      # (t, arm.sample(t)) on the grid
        self.line_events = [] if line_events is None else line_events   # (t, line name, on)
        self.events = [] if events is None else events   # bus Events (tstates, kind, port, value)
        self.arm = arm
        self.run = run              # the retro.basic.Run (its namespace: run.ns)
        self.hand = hand            # retro.machine.byhand.Hand (its moves), with the arm
        self.stamps = [] if stamps is None else stamps   # (tstates, text): the console's output
        self.budget_s = budget_s    # the spec's max_virtual_seconds
        self.line_starts = [] if line_starts is None else line_starts   # spec.line_trace

    @property
    def seconds(self) -> float:
        return self.tstates / self.clock_hz

    @property
    def status(self) -> int:
        """The exit status ``retro run`` gives this ending (README's table)."""
        return self.outcome.status

    @property
    def notice(self) -> str | None:
        """What ``retro run`` says on stderr about this ending, if anything."""
        o = self.outcome
        said = getattr(o, "said", False)      # the real binaries' endings say their own
        if said is not False:
            return said
        if o.how == "input":
            return f"{o.message}; the run ends here ({self.seconds:.6f} virtual s)"
        if o.how == "budget":
            return f"{o.message}: stopped after {self.budget_s:g} virtual seconds"
        if o.how == "warmboot":
            return o.message
        if o.how == "unmodelled":
            return f"{o.message} (in line {o.line})"
        if o.how == "internal":
            return f"{o.message} (in line {o.line}); please report this"
        if o.how == "break":
            return f"{o.message}: interrupted after {self.seconds:.6f} virtual s"
        return None


def listing_text(name: str) -> str:
    """The transcribed listing ``name`` (CONTROL, TEACH, SQBODE, TRIDENT2), or a path."""
    path = Path(name)
    if path.suffix.upper() == ".BAS" and path.exists():
        return path.read_text(encoding="latin-1")
    from importlib import resources  # (zipfile, tempfile ...): only for a listing by name

    return resources.files("retro").joinpath("listings", f"{name.upper()}.BAS").read_text(
        encoding="latin-1")



def build_machine(spec: RunSpec):
    """The 1983 machine of ``spec``: (``Machine``, its ``PlantLink`` to the arm, the arm),
    the last two None with plant 'none'.  ``Session`` builds its machine so, for either
    engine; a CP/M program (``retro cpm``) runs on one built the same way.
    """
    from .machine.adc import ConstantSource
    from .machine.computer import Machine

    if spec.machine not in ("hle", "lle"):
        raise UsageError(f"unknown machine {spec.machine!r}: hle or lle")
    if not spec.hz > 0:
        raise UsageError(f"the clock rate must be above 0 Hz, not {spec.hz:g}")
    if spec.plant == "none":
        source = spec.source if spec.source is not None else ConstantSource()
        return Machine(clock_hz=spec.hz, source=source, kind=spec.machine), None, None
    if spec.plant != "dino":
        raise UsageError(f"unknown plant {spec.plant!r}: dino or none")
    if spec.source is not None:
        raise UsageError("a bench A/D source needs plant 'none'")
    from .machine.plantlink import LazyArm, PlantLink
    arm = spec.arm
    if arm is None and spec.plant_config is None and not spec.pose:
        seed = spec.seed                    # the default arm: built when first touched

        def build():
            from plant import Arm

            from .usercache import directory
            return Arm(seed=seed, cache_dir=directory())   # the pots' draws kept there
        arm = LazyArm(build)
    elif arm is None:
        from plant import Arm, PlantConfigError, load_config

        from .usercache import directory
        try:
            arm = Arm(load_config(spec.plant_config, cache_dir=directory()), seed=spec.seed,
                      cache_dir=directory())
        except (PlantConfigError, OSError) as exc:
            raise UsageError(f"plant: {exc}") from None
    if spec.pose:
        pose = parse_pose(spec.pose) if isinstance(spec.pose, str) else spec.pose
        arm.place(pose, 0.0)
    machine = Machine(clock_hz=spec.hz, source=arm, kind=spec.machine)
    link = PlantLink(machine, arm, spec.sample_ms / 1000 if spec.sample_ms else None)
    return machine, link, arm




def parse_pose(text: str) -> dict:
    """``"axis2=107.4,axis3=109.8"`` (``--pose``) as ``{"axis2": 107.4, "axis3": 109.8}``."""
    pose = {}
    for item in text.split(","):
        key, _, deg = item.strip().partition("=")
        if not key.startswith("axis") or key[4:] not in ("1", "2", "3", "4", "5"):
            raise UsageError(f"--pose {item}: expected axisN=DEGREES with N from 1 to 5")
        try:
            pose[key] = float(deg)
        except ValueError:
            raise UsageError(f"--pose {item}: {deg!r} is not a number of degrees") from None
    return pose


def finish_recording(owner, spec: RunSpec, result: Result, link) -> Result:
    """The arm recorded on to ``spec.tail_s`` past the end, then each recorder's
    ``finish(owner, result)``: how a ``Session`` (and ``retro cpm``) end a run."""
    if link is not None:
        link.finish(result.tstates, tail=spec.tail_s)
        result.samples, result.line_events = link.samples, link.line_events
    for recorder in spec.recorders:
        recorder.finish(owner, result)
    return result
