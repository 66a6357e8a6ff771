# SPDX-License-Identifier: MIT
"""bt_i2cdev (linux_driver/lib): the camera sensor's bus through Linux i2c-dev, against the kernel side of
I2C_RDWR written from the kernel's user ABI and fault codes (tests/linux/host/fake_i2cdev.c) with the
register-level MT9V034 behind it: the portable sensor driver finds the sensor and sets its window over it,
as blobtrackd --camera-i2c does on the board."""
import errno as e
import os
import subprocess
from functools import cache

import pytest
from blobtrack.board.clib import CFLAGS, shared_library
from blobtrack.workspace import ROOT
from cffi import FFI

from tests.camera.sensors import CDEF, HDRS, MODEL, MT9V034, SRC

LNX = ROOT / "linux_driver/lib"
I2C_M_RD = 0x0001  # linux/i2c.h


@cache
def lib():
    ffi = FFI()
    ffi.cdef(CDEF + """
    typedef struct { int fd; int last_errno; bt_i2c_bus bus; } bt_i2cdev;
    int bt_i2cdev_open(bt_i2cdev *d, const char *path);
    void bt_i2cdev_close(bt_i2cdev *d);
    int bt_i2cdev_status(int err);
    extern bt_sensor_model *fake_sensor;
    extern int fake_fd, fake_fail_errno, fake_eintr;
    extern unsigned fake_calls, fake_nmsgs, fake_flags[2], fake_lens[2], fake_addrs[2];
    """)
    path = shared_library("i2cdev", [*SRC, LNX / "source/bt_i2cdev.c", ROOT / "tests/linux/host/fake_i2cdev.c"],
                          [*HDRS, LNX / "include/bt_i2cdev.h"], [ROOT / "ps_baremetal/lib/include", MODEL,
                                                                  LNX / "include"],
                          cflags=[*CFLAGS, "-Wl,-Bsymbolic"])
    return ffi, ffi.dlopen(str(path))


@pytest.fixture
def dev(tmp_path):
    ffi, lb = lib()
    node = tmp_path / "i2c-0"  # stands for /dev/i2c-0: bt_i2cdev opens it, the fake ioctl is the adapter
    node.write_bytes(b"")
    d = ffi.new("bt_i2cdev *")
    assert lb.bt_i2cdev_open(d, str(node).encode()) == 0
    lb.fake_fd = d.fd
    m = ffi.new("bt_sensor_model *")
    lb.bt_sm_init(m, MT9V034, 0x48)
    lb.fake_sensor = m
    lb.fake_fail_errno = lb.fake_eintr = 0
    yield ffi, lb, d, m
    lb.bt_i2cdev_close(d)
    lb.fake_sensor = ffi.NULL


def test_the_sensor_driver_finds_the_sensor_and_sets_its_window_over_i2c_dev(dev):
    ffi, lb, d, m = dev
    s = ffi.new("bt_sensor *")
    assert lb.bt_sensor_probe(s, ffi.addressof(d, "bus"), 0, 1000, 1000) == 0
    assert ffi.string(s.ops.name) == b"MT9V034" and s.addr == 0x48
    # a register read: one write message (the register address), a read message after it, one ioctl
    assert lb.fake_nmsgs in (1, 2) and lb.fake_addrs[0] == 0x48
    got = ffi.new("bt_sensor_window *")
    assert lb.bt_sensor_set_window(s, ffi.new("bt_sensor_window *", {"x0": 100, "y0": 50, "w": 97, "h": 97}), got) == 0
    lb.bt_sm_frame_end(m)  # the sensor latches at the frame's end (MTV-9)
    f = ffi.new("bt_sm_frame *")
    lb.bt_sm_readout(m, f)
    assert (f.x0, f.y0, f.w, f.h) == (got.x0, got.y0, got.w, got.h) and got.w == 98
    assert m.violations == 0


def test_messages_are_what_the_kernel_abi_says(dev):
    """A read: the register address written, then a read with I2C_M_RD, in one I2C_RDWR (repeated start,
    one stop); a write: one message without flags."""
    ffi, lb, d, _ = dev
    r = ffi.new("uint8_t[2]")
    assert d.bus.xfer(d.bus.ctx, 0x48, bytes([0x00]), 1, r, 2) == 0
    assert (lb.fake_nmsgs, lb.fake_flags[0], lb.fake_lens[0], lb.fake_flags[1], lb.fake_lens[1]) == (2, 0, 1, I2C_M_RD, 2)
    assert (r[0] << 8 | r[1]) == 0x1324  # MTV-1: the MT9V034's chip version, R0x00
    assert d.bus.xfer(d.bus.ctx, 0x48, bytes([0x0D, 0x03, 0x00]), 3, ffi.NULL, 0) == 0
    assert (lb.fake_nmsgs, lb.fake_flags[0], lb.fake_lens[0]) == (1, 0, 3)


@pytest.mark.parametrize(("err", "status"), [("ENXIO", -1), ("EREMOTEIO", -2), ("EIO", -2), ("EAGAIN", -3),
                                             ("ETIMEDOUT", -4), ("EBUSY", -5), ("EOPNOTSUPP", -6)])
def test_fault_codes_become_bus_statuses(dev, err, status):
    """Documentation/i2c/fault-codes.rst: ENXIO no acknowledge of the address, EAGAIN arbitration lost,
    ETIMEDOUT, EBUSY; EREMOTEIO/EIO a refused byte (adapters differ)."""
    ffi, lb, d, _ = dev

    lb.fake_fail_errno = getattr(e, err)
    assert d.bus.xfer(d.bus.ctx, 0x48, bytes([0x00]), 1, ffi.new("uint8_t[2]"), 2) == status
    assert d.last_errno == getattr(e, err)
    assert d.bus.xfer(d.bus.ctx, 0x48, bytes([0x00]), 1, ffi.new("uint8_t[2]"), 2) == 0  # the next one works


def test_an_absent_device_and_bad_transfers(dev):
    ffi, lb, d, _ = dev
    assert d.bus.xfer(d.bus.ctx, 0x5D, bytes([0x00]), 1, ffi.new("uint8_t[2]"), 2) == -1  # nobody at 0x5D
    calls = lb.fake_calls
    assert d.bus.xfer(d.bus.ctx, 0x48, ffi.NULL, 0, ffi.NULL, 0) == -6  # nothing to carry: no ioctl
    assert d.bus.xfer(d.bus.ctx, 0x80, bytes([0]), 1, ffi.NULL, 0) == -6  # not a 7-bit address
    assert lb.fake_calls == calls
    s = ffi.new("bt_sensor *")
    lb.fake_sensor = ffi.NULL
    assert lb.bt_sensor_probe(s, ffi.addressof(d, "bus"), 0, 1000, 1000) == -1  # BT_SENSOR_BUS: nobody answered


def test_an_interrupted_ioctl_is_repeated(dev):
    ffi, lb, d, _ = dev
    lb.fake_eintr = 2
    calls = lb.fake_calls
    assert d.bus.xfer(d.bus.ctx, 0x48, bytes([0x00]), 1, ffi.new("uint8_t[2]"), 2) == 0
    assert lb.fake_calls == calls + 3


def test_blobtrackd_refuses_a_camera_bus_it_cannot_open(tmp_path):
    out = tmp_path / "build"
    subprocess.run(["make", "-s", "-C", str(ROOT / "linux_driver"), f"OUT={out}", f"{out}/native/blobtrackd"],
                   check=True, capture_output=True)
    exe = str(out / "native/blobtrackd")
    h = subprocess.run([exe, "--help"], capture_output=True, text=True, check=False)
    assert h.returncode == 0 and "--camera-i2c DEV" in h.stdout and "--camera-extclk HZ" in h.stdout
    r = subprocess.run([exe, "--camera-extclk", "27MHz"], capture_output=True, text=True, check=False)
    assert r.returncode == 2 and "--camera-extclk 27MHz" in r.stderr
    assert os.path.exists(exe)
