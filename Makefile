# blobtrack -- top-level Makefile. `make demo` and `make test` work on a fresh Debian 12 machine.
SHELL := /bin/bash
VENV  := .venv
PY    := $(VENV)/bin/python
STAMP := build/.setup-stamp
APT_PACKAGES := ghdl-llvm yosys verilator qemu-system-arm gcc-arm-none-eabi libnewlib-arm-none-eabi \
                device-tree-compiler cppcheck valgrind make python3-venv python3-dev g++ \
                u-boot-tools bison flex bc mtools fdisk bmap-tools dpkg-dev libssl-dev libgnutls28-dev \
                python3-setuptools uuid-dev xxd gcc-arm-linux-gnueabihf iverilog
PYTEST_ARGS ?=
JOBS ?= 2

.PHONY: setup demo test lint clean campaign bench help synth regs firmware sdcard bitstream linux

help:
	@echo "make demo   - the whole system without a board: robots, camera, IP netlist, firmware, CAN (build/demo/report.html)"
	@echo "make test   - run the whole test suite"
	@echo "make firmware - the ZedBoard and QEMU ELFs (build/firmware/), with their section sizes"
	@echo "make sdcard - build/sdcard/zedboard.img (+ .bmap): U-Boot SPL, U-Boot, boot script, firmware (docs/flashing.md)"
	@echo "make linux  - libblobuio, blobtrackd (native and armhf) and the device-tree overlay (docs/linux.md)"
	@echo "make bitstream - the PL bitstream through openXC7 when it is installed (else: what is missing)"
	@echo "make lint   - ruff, cppcheck, C headers with -Werror, GHDL analysis with warnings as errors"
	@echo "make setup  - install Debian packages and the Python environment (idempotent)"

$(STAMP): host/pyproject.toml scripts/setup.sh Makefile
	@bash scripts/setup.sh "$(APT_PACKAGES)"
	@mkdir -p build && touch $@

setup: $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/blobtrack demo --html

test: lint
	$(PY) -m pytest -n $(JOBS) --dist loadgroup $(PYTEST_ARGS) tests

lint: $(STAMP)
	@bash scripts/lint.sh

clean:
	rm -rf build

synth: $(STAMP)
	$(PY) -m blobtrack.flows.synth

campaign: $(STAMP)
	$(VENV)/bin/blobtrack campaign --frames 100 --objects 20 --search 200 --structured 200
	$(PY) -m pytest -m campaign tests

bench: $(STAMP)
	$(VENV)/bin/blobtrack bench

firmware: $(STAMP)
	$(MAKE) -C ps_baremetal OUT=$(CURDIR)/build/firmware

linux: $(STAMP)
	$(MAKE) -C linux_driver OUT=$(CURDIR)/build/linux

sdcard: $(STAMP)
	$(PY) -m blobtrack.flows.sdcard

bitstream: $(STAMP)
	$(PY) -m blobtrack.flows.bitstream

regs: $(STAMP)
	$(PY) -m blobtrack.flows.regmap
