"""retro's CP/M 2.2: every BDOS function it provides, driven by our own 8080 program.

tests/cpm/BDOSTEST.MAC (ours) is assembled by our M80 and run under the CP/M of
retro.machine.cpm on a host folder as drive A:.  No Microsoft binary is needed.
"""

from pathlib import Path

import pytest

from retro.machine.asm80 import assemble
from retro.machine.cpm import Session, parse_fcb, run_com, text_for_cpm

HERE = Path(__file__).resolve().parent
EXPECTED = (
    " V=22 D=00 U=00"                            # 12 version, 13/14/25 disk, 32 user
    " M=00 W=00 W=00 W=00 C=00"                  # 22 make, 21 write x3, 16 close
    " O=00 R=00 B=00 R=00 B=01 R=00 B=02 R=01"   # 15 open, 20 read x3 then end of file
    " S=03"                                      # 35 size: 3 records
    " r=00 B=01 B=01 N=02"                       # 33 random read 1; 20 reads 1 again; 36
    " w=00 S=06 r=01"                            # 34 write record 5: 6 records; 9 unwritten
    " n=00 O=FF"                                 # 23 rename; the old name is gone
    " F=00NEW     DAT X=FF"                      # 17 search first, 18 next: no more
    " E=00 O=FF"                                 # 19 delete; open fails
    "\r\nKEY? Y K=59"                            # 9 string, 1 key with echo
    "hello there\r L=0B"                         # 10 line: echoed, CR, 11 characters
    " T=00 I=00!"                                # 11 status, 6 input (none), 6 output
    " DONE"                                      # 2 TAB to column 16, 9, then 0 ends
)


@pytest.fixture(scope="module")
def bdostest():
    return assemble((HERE / "cpm" / "BDOSTEST.MAC").read_text(), filename="BDOSTEST.MAC").image


def test_every_bdos_function(tmp_path, bdostest):
    result = run_com(bdostest, drive=tmp_path, lines=["Yhello there"])
    assert result.reason == "exit", result.message
    assert result.output.decode("latin-1") == EXPECTED
    assert list(tmp_path.iterdir()) == []           # NEW.DAT was deleted at the end


def test_the_file_on_the_host(tmp_path, bdostest):
    """Stop before the rename: TEST.DAT on the host holds what was written."""
    image = bytearray(bdostest)
    result = run_com(image, drive=tmp_path, lines=["Yx"], max_tstates=20_000)
    assert result.reason == "budget"
    data = (tmp_path / "TEST.DAT").read_bytes()
    assert data[:384] == bytes([0]) * 128 + bytes([1]) * 128 + bytes([2]) * 128


def test_input_that_runs_out(tmp_path, bdostest):
    result = run_com(bdostest, drive=tmp_path, lines=[])
    assert result.reason == "input"
    assert result.output.endswith(b"KEY? ")


def _com(body):
    return assemble("        ASEG\n        ORG 100H\nBDOS EQU 5\n" + body + "        END\n").image


def test_a_name_that_would_leave_the_folder_is_refused(tmp_path):
    prog = _com("""
        MVI     C,22
        LXI     D,FCB
        CALL    BDOS
        RET
FCB:    DB      0,'../ETC  PAS',0,0,0,0
        DS      20
""")
    result = run_com(prog, drive=tmp_path)
    assert result.reason == "error"
    assert "refused" in result.message and "../ETC  PAS" in result.message
    assert list(tmp_path.iterdir()) == [] and not (tmp_path.parent / "ETC.PAS").exists()


def test_an_unprovided_bios_routine_names_itself_and_the_caller(tmp_path):
    prog = _com("""
        LHLD    1               ; WBOOT's vector
        LXI     D,15            ; +15: PUNCH
        DAD     D
        PCHL
""")
    result = run_com(prog)
    assert result.reason == "error"
    assert result.message.startswith("BIOS PUNCH (vector 6, E612H) is not provided")


def test_the_printer_takes_bytes_and_is_always_ready():
    """LPRINT's way out: BDOS 5 and BIOS LIST write to the printer, LISTST says ready;
    nothing reaches the console."""
    prog = _com("""
        MVI     C,5
        MVI     E,'P'
        CALL    BDOS
        LHLD    1               ; WBOOT's vector
        LXI     D,42            ; +42: LISTST
        DAD     D
        CALL    GO
        CPI     0FFH
        RNZ
        MVI     C,2
        MVI     E,'K'
        JMP     BDOS
GO:     PCHL
""")
    result = run_com(prog)
    assert result.reason == "exit" and result.output == b"K"


def test_bios_targets_are_real_jumps_to_bodies():
    """MBASIC and BRUN read each vector's JMP target and call it directly."""
    prog = _com("""
        LHLD    1               ; WBOOT's vector: E603H
        INX     H
        INX     H
        INX     H               ; CONST's vector: a JMP
        MOV     A,M
        CPI     0C3H
        RNZ
        INX     H
        MOV     E,M
        INX     H
        MOV     D,M
        XCHG
        LXI     D,6             ; CONOUT's body: two 3-byte bodies further
        DAD     D
        MVI     C,'Z'
        PCHL                    ; the body RETs to the CCP
""")
    result = run_com(prog)
    assert result.reason == "exit" and result.output == b"Z"


def test_command_tail_and_default_fcbs(tmp_path):
    """The CCP's work: tail at 0080H, two FCBs at 005CH/006CH, warm boot at 0000H."""
    echo = _com("""
        LXI     H,80H
        MOV     B,M
LOOP:   INX     H
        MOV     E,M
        MVI     C,2
        PUSH    B
        PUSH    H
        CALL    BDOS
        POP     H
        POP     B
        DCR     B
        JNZ     LOOP
        MVI     A,'$'
        STA     5CH+12
        STA     6CH+12
        MVI     C,9
        LXI     D,5CH
        CALL    BDOS
        MVI     C,9
        LXI     D,6CH
        CALL    BDOS
        JMP     0
""")
    (tmp_path / "echo.com").write_bytes(echo)         # found ignoring case
    session = Session(tmp_path)
    cmd = session.run("echo b:one.txt two*")
    assert cmd.ok and cmd.stop.kind == "boot"
    assert cmd.output == b" B:ONE.TXT TWO*\x02ONE     TXT\x00TWO?????   "
    assert session.run("nothing").stop.kind == "error"


def test_parse_fcb_is_the_ccps():
    assert parse_fcb("P.BAS", 0) == (b"\0P       BAS\0\0\0\0", 5)
    assert parse_fcb(" =P", 0)[0][1:12] == b" " * 11


def test_text_files_are_given_as_crlf_and_ctrl_z():
    assert text_for_cpm("10 PRINT 1\n20 END\n") == b"10 PRINT 1\r\n20 END\r\n\x1a"


def test_open_and_make_clear_the_module_number(tmp_path):
    """CP/M 2.2 zeroes S2 before open (15) and make (22); BASCOM's KILL opens an FCB whose
    S2 byte is whatever its stack held (0CH was seen), and the real KILL finds the file."""
    (tmp_path / "REC.DAT").write_bytes(bytes(128))
    prog = _com("""
        MVI     C,15
        LXI     D,FCB
        CALL    BDOS
        INR     A               ; 0FFH (not found) -> 0
        MVI     E,'N'
        JZ      SAY
        LDA     FCB+14          ; S2 as the open left it
        ADI     'A'
        MOV     E,A
SAY:    MVI     C,2
        CALL    BDOS
        RET
FCB:    DB      0,'REC     DAT',0,0,0CH,0D0H
        DS      20
""")
    result = run_com(prog, drive=tmp_path)
    assert result.reason == "exit", result.message
    assert result.output == b"A"          # found, and S2 is 0 again


def test_a_gap_left_by_a_random_write_reads_as_formatted_disk(tmp_path):
    """Records never written before a random write hold E5H, as on a formatted floppy."""
    prog = _com("""
        MVI     C,22
        LXI     D,FCB
        CALL    BDOS
        LXI     H,2
        SHLD    FCB+33          ; random record 2
        MVI     C,34
        LXI     D,FCB
        CALL    BDOS
        MVI     C,16
        LXI     D,FCB
        CALL    BDOS
        RET
FCB:    DB      0,'GAP     DAT',0,0,0,0
        DS      24
""")
    result = run_com(prog, drive=tmp_path)
    assert result.reason == "exit", result.message
    data = (tmp_path / "GAP.DAT").read_bytes()
    assert len(data) == 3 * 128 and data[:256] == b"\xe5" * 256


def test_a_name_no_file_can_have_is_not_found(tmp_path):
    """Open, search and delete of such a name find nothing (FFH), as CP/M would: the
    program goes on; only a make of it is refused."""
    prog = _com("""
        MVI     C,15
        LXI     D,FCB
        CALL    BDOS
        CPI     0FFH
        RNZ
        MVI     C,19
        LXI     D,FCB
        CALL    BDOS
        CPI     0FFH
        RNZ
        MVI     C,2
        MVI     E,'N'
        JMP     BDOS
FCB:    DB      0,0,0,0,0,0,0,0,0,0,0,0
        DS      24
""")
    result = run_com(prog, drive=tmp_path)
    assert result.reason == "exit" and result.output == b"N"
    assert list(tmp_path.iterdir()) == []
