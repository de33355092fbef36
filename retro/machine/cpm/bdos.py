"""The BDOS of our CP/M 2.2, in Python: the function in C, the parameter in DE (or E).

Results go where CP/M 2.2 puts them: A = L, B = H (HL holds 16-bit answers).  Console
output (functions 2 and 9) keeps CP/M's column count and expands TAB to the next
multiple of 8; console input (1, 10) echoes what it reads, as the real BDOS does.
File functions work on drive A:, a host folder (``drive.HostDrive``).  A function we
do not provide stops the run with :class:`Unprovided`, naming it and the caller.
"""

from __future__ import annotations

from .drive import EXTENT_RECORDS, RECORD, NameRefused, Pattern, check, name11

CR, LF, TAB, BS, DEL = 0x0D, 0x0A, 0x09, 0x08, 0x7F
CTRL_C, CTRL_E, CTRL_U, CTRL_X, CTRL_R, CTRL_P = 0x03, 0x05, 0x15, 0x18, 0x12, 0x10
DIRECTORY_CODE = 0            # the entry found sits at DMA+0
FAILED = 0xFF

NAMES = {
    0: "System Reset", 1: "Console Input", 2: "Console Output", 3: "Reader Input",
    4: "Punch Output", 5: "List Output", 6: "Direct Console I/O", 7: "Get I/O Byte",
    8: "Set I/O Byte", 9: "Print String", 10: "Read Console Buffer", 11: "Get Console Status",
    12: "Return Version Number", 13: "Reset Disk System", 14: "Select Disk", 15: "Open File",
    16: "Close File", 17: "Search for First", 18: "Search for Next", 19: "Delete File",
    20: "Read Sequential", 21: "Write Sequential", 22: "Make File", 23: "Rename File",
    24: "Return Login Vector", 25: "Return Current Disk", 26: "Set DMA Address",
    27: "Get Addr(Alloc)", 28: "Write Protect Disk", 29: "Get R/O Vector",
    30: "Set File Attributes", 31: "Get Addr(DPB)", 32: "Set/Get User Code",
    33: "Read Random", 34: "Write Random", 35: "Compute File Size",
    36: "Set Random Record", 37: "Reset Drive", 40: "Write Random with Zero Fill",
}


class Unprovided(RuntimeError):
    """A BDOS or BIOS function our CP/M does not provide."""


class InputEnded(Exception):
    """The console's scripted input ran out while a program waited for a key."""


class BDOS:
    """The BDOS functions, bound to one CP/M system (memory, CPU, console, drive)."""

    def __init__(self, system):
        self.sys = system
        self.dma = 0x0080
        self.user = 0
        self.column = 0
        self._found: list[bytes] = []       # what search first left for search next
        self.calls: dict[int, int] = {}     # function -> how often it was called
        self.table = {
            0: self._reset, 1: self._conin, 2: self._conout, 5: self._list, 6: self._direct,
            7: self._iobyte, 8: self._set_iobyte, 9: self._print, 10: self._readline,
            11: self._status,
            12: self._version, 13: self._reset_disks, 14: self._select, 15: self._open,
            16: self._close, 17: self._search_first, 18: self._search_next, 19: self._delete,
            20: self._read_seq, 21: self._write_seq, 22: self._make, 23: self._rename,
            24: self._login, 25: self._disk, 26: self._set_dma, 29: self._ro_vector,
            30: self._attributes, 32: self._user, 33: self._read_random,
            34: self._write_random, 35: self._size, 36: self._set_random, 37: self._reset_drive,
            40: self._write_random,
        }

    # ---- the entry --------------------------------------------------------
    def call(self) -> str | None:
        """Run the function in C; return a stop kind ('boot') or None to go on."""
        cpu = self.sys.cpu
        fn = cpu.r[1]
        self.calls[fn] = self.calls.get(fn, 0) + 1
        handler = self.table.get(fn)
        if handler is None:
            name = NAMES.get(fn, "no such function")
            raise Unprovided(f"BDOS function {fn} ({name}) is not provided by retro's CP/M "
                             f"(called from {self.sys.caller():04X}H)")
        result = handler(cpu.r[2] << 8 | cpu.r[3])
        if result == "boot":
            return "boot"
        if result is not None:
            r = cpu.r
            r[5] = result & 0xFF          # L, and A = L
            r[4] = result >> 8 & 0xFF     # H, and B = H
            r[7], r[0] = r[5], r[4]
        return None

    # ---- console ----------------------------------------------------------
    def out(self, ch: int) -> None:
        """One character through the BDOS: TAB expanded, the column counted."""
        if ch == TAB:
            while True:
                self._put(0x20)
                if self.column & 7 == 0:
                    return
        self._put(ch)

    def _put(self, ch: int) -> None:
        self.sys.console.write(ch)
        if ch == CR:
            self.column = 0
        elif ch == BS:
            self.column = max(0, self.column - 1)
        elif ch >= 0x20 and ch != DEL:
            self.column += 1

    def _echo(self, ch: int) -> None:
        """CP/M echoes graphics and CR, LF, TAB, BS; other control keys as ^X."""
        if ch >= 0x20 or ch in (CR, LF, TAB, BS):
            self.out(ch)
        else:
            self.out(ord("^"))
            self.out(ch + 0x40)

    def _key(self) -> int:
        return self.sys.console.read()

    def _reset(self, de):
        return "boot"

    def _conin(self, de):
        ch = self._key()
        self._echo(ch)
        return ch

    def _conout(self, de):
        self.out(de & 0xFF)

    def _list(self, de):
        self.sys.printer.append(de & 0xFF)

    def _direct(self, de):
        e = de & 0xFF
        if e == 0xFF:
            return self._key() if self.sys.console.ready() else 0
        self.sys.console.write(e)
        return None

    def _iobyte(self, de):
        return self.sys.mem[3]

    def _set_iobyte(self, de):
        self.sys.mem[3] = de & 0xFF

    def _print(self, de):
        mem = self.sys.mem
        for i in range(0x10000):
            ch = mem[(de + i) & 0xFFFF]
            if ch == 0x24:                      # '$'
                return None
            self.out(ch)
        raise Unprovided(f"BDOS function 9: no '$' after the string at {de:04X}H")

    def _readline(self, de):
        """Function 10: a line into the buffer at DE (max length, count, text)."""
        mem = self.sys.mem
        size = mem[de]
        text: list[int] = []
        start = self.column
        while len(text) < size:
            ch = self._key()
            if ch in (CR, LF):
                break
            if ch in (BS, DEL):
                if text:
                    text.pop()
                    for c in (BS, 0x20, BS):
                        self._put(c)
                continue
            if ch in (CTRL_U, CTRL_X):
                text.clear()
                self.out(ord("#"))
                self.out(CR)
                self.out(LF)
                while self.column < start:
                    self.out(0x20)
                continue
            if ch == CTRL_C and not text:
                return "boot"
            if ch in (CTRL_E, CTRL_P, CTRL_R):
                continue
            text.append(ch)
            self._echo(ch)
        mem[de + 1] = len(text)
        for i, ch in enumerate(text):
            mem[de + 2 + i] = ch
        self.out(CR)
        return None

    def _status(self, de):
        return 0xFF if self.sys.console.ready() else 0

    def _version(self, de):
        return 0x0022

    # ---- disks ------------------------------------------------------------
    def _reset_disks(self, de):
        self.dma = 0x0080
        self.sys.mem[4] = 0
        return 0

    def _select(self, de):
        if de & 0xFF:
            raise Unprovided(f"drive {chr(ord('A') + (de & 0x0F))}: (BDOS function 14 from "
                             f"{self.sys.caller():04X}H): retro's CP/M has only drive A:")
        return 0

    def _login(self, de):
        return 0x0001

    def _disk(self, de):
        return 0

    def _set_dma(self, de):
        self.dma = de

    def _ro_vector(self, de):
        return 0

    def _reset_drive(self, de):
        return 0

    def _user(self, de):
        if de & 0xFF == 0xFF:
            return self.user
        self.user = de & 0x0F
        return None

    # ---- files ------------------------------------------------------------
    def _pattern(self, fcb: int) -> Pattern:
        mem = self.sys.mem
        if mem[fcb] not in (0, 1, 0x3F):
            raise Unprovided(f"drive {chr(0x40 + (mem[fcb] & 0x1F))}: in the FCB at {fcb:04X}H "
                             f"(BDOS call from {self.sys.caller():04X}H): retro's CP/M has "
                             "only drive A:")
        raw = name11(mem, fcb)
        if mem[fcb] == 0x3F:
            raw = b"?" * 11
        if b"?" not in raw:
            check(raw, self.sys.caller())
        return Pattern(raw)

    def _lookup(self, fcb: int) -> Pattern | None:
        """The pattern of a name looked for (open, search, delete), or None for a name
        no file of the folder can have (blanks inside, control characters, nothing at
        all): CP/M finds no such entry (BASCOM's KILL "" deletes an FCB of NULs; measured
        in tests/corpus/x8_bad_filename).  Only a make of such a name is refused."""
        try:
            return self._pattern(fcb)
        except NameRefused:
            return None

    def _file(self, fcb: int):
        """The host file an FCB names (no wildcards), or None."""
        pattern = self._pattern(fcb)
        if pattern.wild:
            found = self.sys.drive.glob(pattern)
            return found[0][1] if found else None
        return self.sys.drive.find(pattern.raw)

    def _entry(self, raw: bytes, extent: int, records: int) -> bytes:
        """A 32-byte directory entry for one extent of a file."""
        in_extent = max(0, min(EXTENT_RECORDS, records - extent * EXTENT_RECORDS))
        blocks = (in_extent * RECORD + 1023) // 1024
        alloc = bytes(range(1 + extent * 16, 1 + extent * 16 + blocks)).ljust(16, b"\0")
        return (bytes([self.user]) + raw + bytes([extent & 0x1F, 0, extent >> 5, in_extent])
                + alloc)

    @staticmethod
    def _extent(mem, fcb: int) -> int:
        return (mem[fcb + 14] & 0x3F) << 5 | (mem[fcb + 12] & 0x1F)

    def _set_position(self, fcb: int, record: int, records: int) -> None:
        """Point the FCB's EX/S2/CR at ``record``; RC is that extent's count."""
        mem = self.sys.mem
        extent, cr = divmod(record, EXTENT_RECORDS)
        mem[fcb + 12] = extent & 0x1F
        mem[fcb + 14] = extent >> 5 & 0x3F
        mem[fcb + 15] = max(0, min(EXTENT_RECORDS, records - extent * EXTENT_RECORDS))
        mem[fcb + 32] = cr

    def _position(self, fcb: int) -> int:
        mem = self.sys.mem
        return self._extent(mem, fcb) * EXTENT_RECORDS + (mem[fcb + 32] & 0x7F) + (
            EXTENT_RECORDS if mem[fcb + 32] >= EXTENT_RECORDS else 0)

    def _open(self, fcb):
        # CP/M 2.2 clears the module number (S2) before an open or a make: BASCOM's KILL
        # opens an FCB whose S2 byte is left over from its stack.
        self.sys.mem[fcb + 14] = 0
        pattern = self._lookup(fcb)
        if pattern is None:
            return FAILED
        found = self.sys.drive.glob(pattern) if pattern.wild else [
            (pattern.raw, p) for p in [self.sys.drive.find(pattern.raw)] if p is not None]
        if not found:
            return FAILED
        raw, path = found[0]
        mem = self.sys.mem
        extent = self._extent(mem, fcb)
        records = self.sys.drive.records(path)
        if extent and extent * EXTENT_RECORDS >= records:
            return FAILED                                   # no such extent
        entry = self._entry(raw, extent, records)
        mem[fcb + 1:fcb + 32] = entry[1:32]
        return DIRECTORY_CODE

    def _close(self, fcb):
        return DIRECTORY_CODE if self._file(fcb) is not None else FAILED

    def _matches(self, fcb: int) -> list[bytes]:
        mem = self.sys.mem
        pattern = self._lookup(fcb)
        if pattern is None:
            return []
        every_extent = mem[fcb] == 0x3F or mem[fcb + 12] == 0x3F
        out = []
        for raw, path in self.sys.drive.glob(pattern):
            records = self.sys.drive.records(path)
            extents = range(max(1, -(-records // EXTENT_RECORDS)))
            for extent in extents if every_extent else [self._extent(mem, fcb)]:
                if extent in extents:
                    out.append(self._entry(raw, extent, records))
        return out

    def _search_first(self, fcb):
        self._found = self._matches(fcb)
        return self._search_next(fcb)

    def _search_next(self, fcb):
        if not self._found:
            return FAILED
        entry = self._found.pop(0)
        mem = self.sys.mem
        mem[self.dma:self.dma + RECORD] = entry + b"\xe5" * (RECORD - 32)
        return DIRECTORY_CODE

    def _delete(self, fcb):
        pattern = self._lookup(fcb)
        found = self.sys.drive.glob(pattern) if pattern is not None else []
        for _raw, path in found:
            path.unlink()
        return DIRECTORY_CODE if found else FAILED

    def _make(self, fcb):
        self.sys.mem[fcb + 14] = 0          # S2 cleared, as for an open
        pattern = self._pattern(fcb)
        if pattern.wild:
            return FAILED
        mem = self.sys.mem
        path = self.sys.drive.find(pattern.raw)
        if path is None or self._extent(mem, fcb) == 0:
            path = path or self.sys.drive.new_path(pattern.raw)
            path.write_bytes(b"")
        mem[fcb + 13] = 0
        mem[fcb + 15] = 0
        mem[fcb + 16:fcb + 32] = bytes(16)
        return DIRECTORY_CODE

    def _rename(self, fcb):
        # DRI's rename (function 23) renames every directory entry of the old name and
        # checks nothing about the new one; two entries may then share a name, which a
        # host folder cannot hold, so an existing new name is replaced here.  MBASIC's
        # and BRUN's NAME open the new name first (function 15, traced under DRI's
        # BDOS) and say File already exists themselves, so they never get here so.
        old = self._file(fcb)
        mem = self.sys.mem
        new = name11(mem, fcb + 16)
        check(new, self.sys.caller())
        if old is None:
            return FAILED
        target = self.sys.drive.find(new)
        if target is not None and target != old:
            target.unlink()
        old.rename(self.sys.drive.new_path(new))
        return DIRECTORY_CODE

    def _attributes(self, fcb):
        return DIRECTORY_CODE if self._file(fcb) is not None else FAILED

    def _read_at(self, fcb: int, record: int) -> int:
        path = self._file(fcb)
        if path is None:
            return 1
        data = self.sys.drive.read(path, record)
        if data is None:
            return 1                                    # end of file
        self.sys.mem[self.dma:self.dma + RECORD] = data
        return 0

    def _write_at(self, fcb: int, record: int) -> int:
        path = self._file(fcb)
        if path is None:
            return 1                                    # never made: no directory space
        self.sys.drive.write(path, record, bytes(self.sys.mem[self.dma:self.dma + RECORD]))
        return 0

    def _read_seq(self, fcb):
        record = self._position(fcb)
        status = self._read_at(fcb, record)
        if status == 0:
            self._set_position(fcb, record + 1, self._records(fcb))
        return status

    def _write_seq(self, fcb):
        record = self._position(fcb)
        status = self._write_at(fcb, record)
        if status == 0:
            self._set_position(fcb, record + 1, self._records(fcb))
        return status

    def _records(self, fcb: int) -> int:
        path = self._file(fcb)
        return 0 if path is None else self.sys.drive.records(path)

    def _random(self, fcb: int) -> int | None:
        mem = self.sys.mem
        if mem[fcb + 35]:
            return None
        return mem[fcb + 33] | mem[fcb + 34] << 8

    def _read_random(self, fcb):
        record = self._random(fcb)
        if record is None:
            return 6                                    # past the end of the disk
        status = self._read_at(fcb, record)
        if status == 0:
            self._set_position(fcb, record, self._records(fcb))
        return status

    def _write_random(self, fcb):
        record = self._random(fcb)
        if record is None:
            return 6
        status = self._write_at(fcb, record)
        if status == 0:
            self._set_position(fcb, record, self._records(fcb))
        return status

    def _size(self, fcb):
        path = self._file(fcb)
        n = 0 if path is None else self.sys.drive.records(path)
        mem = self.sys.mem
        mem[fcb + 33], mem[fcb + 34], mem[fcb + 35] = n & 0xFF, n >> 8 & 0xFF, n >> 16
        return DIRECTORY_CODE if path is not None else FAILED

    def _set_random(self, fcb):
        n = self._position(fcb)
        mem = self.sys.mem
        mem[fcb + 33], mem[fcb + 34], mem[fcb + 35] = n & 0xFF, n >> 8 & 0xFF, n >> 16


__all__ = ["BDOS", "InputEnded", "NameRefused", "Unprovided", "NAMES"]
