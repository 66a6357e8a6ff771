# SPDX-License-Identifier: MIT
"""`make sdcard`: the ZedBoard image, its boot header read by our own reader, and a QEMU boot of the
card through U-Boot proper, its boot script and the firmware (docs/flashing.md)."""
import json
import shutil
import struct
import subprocess
import time

import pytest
from blobtrack.flows import bootbin, sdcard
from blobtrack.verify import qemu

PART = f"@@{sdcard.PART_START_SECTOR * 512}"


@pytest.fixture(scope="module")
def card():
    return sdcard.build_image()


def fat(card, *args, out=None):
    return subprocess.run([*args, "-i", f"{card['image']}{PART}", *([] if out is None else out)], check=True,
                          capture_output=True, text=True).stdout


def test_partition_table_and_files(card, tmp_path):
    table = json.loads(subprocess.run(["sfdisk", "-J", str(card["image"])], check=True, capture_output=True,
                                      text=True).stdout)["partitiontable"]
    (p,) = table["partitions"]
    assert table["label"] == "dos" and p["start"] == sdcard.PART_START_SECTOR and p["type"] == "c" and p["bootable"]
    names = fat(card, "mdir", "-b").split()
    assert {"::/BOOT.BIN", "::/U-BOOT.IMG", "::/BOOT.SCR", "::/BLOBTRACK.ELF", "::/README.TXT"} <= {n.upper() for n in names}
    subprocess.run(["mcopy", "-i", f"{card['image']}{PART}", "::README.TXT", str(tmp_path / "r.txt")], check=True)
    readme = (tmp_path / "r.txt").read_text()
    assert sdcard.UBOOT_VERSION in readme and "no system.bit" in readme
    bmap = card["bmap"].read_text()
    assert "<bmap version=" in bmap and f"<ImageSize> {64 * 1024 * 1024} </ImageSize>" in bmap
    # the script: programs the PL when the bitstream is there, says so when it is not, starts the ELF
    cmd = card["boot_cmd"].read_text()
    assert "fpga loadb" in cmd and "no bitstream" in cmd and "setenv autostart yes" in cmd and "bootelf" in cmd


def test_boot_bin_header(card, tmp_path):
    subprocess.run(["mcopy", "-i", f"{card['image']}{PART}", "::boot.bin", str(tmp_path / "boot.bin")], check=True)
    data = (tmp_path / "boot.bin").read_bytes()
    h = bootbin.parse(data)
    assert h.width_word == 0xAA995566 and h.ident == 0x584C4E58 and h.source_offset == 0x8C0
    assert h.length in (len(data), len(data) - h.source_offset) and h.total_length >= h.length - h.source_offset
    assert h.checksum == ~sum(struct.unpack_from("<10I", data, 0x20)) & 0xFFFFFFFF
    assert h.register_init == []  # the SPL initialises the PS7 in code; the BootROM table is empty
    for off, what in ((0x20, "width"), (0x24, "identification"), (0x30, "checksum"), (0x48, "checksum")):
        bad = bytearray(data)
        bad[off] ^= 0x01
        with pytest.raises(bootbin.BootImageError, match=what):
            bootbin.parse(bytes(bad))
    bad = bytearray(data)
    bad[0xA0:0x8A0] = b"\0" * 0x800  # no terminator
    bad[0x48:0x4C] = struct.pack("<I", bootbin.checksum(bytes(bad)))
    with pytest.raises(bootbin.BootImageError, match="terminator"):
        bootbin.parse(bytes(bad))
    assert bootbin.main([str(tmp_path / "boot.bin")]) == 0


def test_qemu_boots_the_card_to_the_firmware_console(card, tmp_path):
    """QEMU has no BootROM: U-Boot proper is loaded directly; it finds boot.scr on the card, reports
    the missing bitstream, loads and starts the firmware, which answers on UART1."""
    img = tmp_path / "sd.img"
    shutil.copy(card["image"], img)  # QEMU may write to the card
    extra = ["-drive", f"if=sd,format=raw,file={img}",
             "-device", f"loader,file={card['u-boot-dtb.bin']},addr=0x4000000,force-raw=on",
             "-device", "loader,addr=0x4000000,cpu-num=0"]
    with qemu.boot(None, icount=False, extra=extra) as ser:
        rx = qemu.Lines(ser)
        t0 = time.monotonic()
        log = rx.until(lambda s: s.startswith("blobtrack: CAN0"), timeout=120)
        assert any(ln.startswith("blobtrack: the PL is not configured") for ln in log)
        assert any("Model: Avnet ZedBoard board" in ln for ln in log)
        assert "Found U-Boot script /boot.scr" in log
        assert "blobtrack: no bitstream (system.bit) on the card: the PL is not programmed" in log
        assert any(ln.startswith("## Starting application at 0x001000") for ln in log)
        assert rx.command(b"version") == ["blobtrack 0.2.0", "OK"]
        assert rx.command(b"get threshold") == ["threshold 128", "OK"]
        assert time.monotonic() - t0 < 120


def test_make_bitstream_names_what_is_missing(tmp_path):
    import os
    import sys

    env = dict(os.environ, PATH="/usr/bin:/bin", PRJXRAY="", PRJXRAY_DB="")
    res = subprocess.run([sys.executable, "-m", "blobtrack.flows.bitstream"], check=False, capture_output=True, text=True,
                         env=env, cwd=tmp_path)
    assert res.returncode == 2
    for what in ("nextpnr-himbaechel", "fasm2frames.py", "PRJXRAY", "PRJXRAY_DB", "zynq7/xc7z020clg484-1/part.yaml",
                 "pl/vivado/build.tcl"):
        assert what in res.stderr, what


def test_a_bitstream_that_does_not_load_is_reported_as_failed(tmp_path):
    """BOOT-1: the boot script tests `fpga loadb`'s result: a system.bit that U-Boot cannot load (here:
    not a bitstream at all) is reported as a failure, not as "PL programmed", and the firmware, which
    checks PCFG_DONE itself (PL-1), starts and says that the PL is not configured."""
    bad = tmp_path / "system.bit"
    bad.write_bytes(b"this is not a Xilinx bitstream\n" * 64)
    card = sdcard.build_image(tmp_path / "card", bitstream=bad)
    assert "if fpga loadb" in card["boot_cmd"].read_text()
    extra = ["-drive", f"if=sd,format=raw,file={card['image']}",
             "-device", f"loader,file={card['u-boot-dtb.bin']},addr=0x4000000,force-raw=on",
             "-device", "loader,addr=0x4000000,cpu-num=0"]
    with qemu.boot(None, icount=False, extra=extra) as ser:
        rx = qemu.Lines(ser)
        log = rx.until(lambda s: s.startswith("blobtrack: CAN0"), timeout=120)
        assert any(ln.startswith("blobtrack: the PL is not configured") for ln in log)
        assert any("FAILED to program the PL from system.bit" in ln for ln in log)
        assert not any("PL programmed" in ln for ln in log)
        assert rx.command(b"version") == ["blobtrack 0.2.0", "OK"]
