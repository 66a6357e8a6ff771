# ps_baremetal: the firmware for the Zynq-7000's Cortex-A9, built with Debian's arm-none-eabi-gcc
# and newlib. Two ELFs of the same application and drivers:
#   zed  - the ZedBoard: the BLOB IP at 0x43C00000 (ip_mmio.c), CAN0 through EMIO (can_xcan.c), the camera
#          sensor on I2C0 through EMIO (camera_i2c.c, cdns_i2c.c)
#   qemu - QEMU's xilinx-zynq-a9: the recorded IP (ip_replay.c), CAN frames on the console (can_log.c), no
#          camera bus (camera_none.c: QEMU has no model of the I2C controller)
# make -C ps_baremetal OUT=../build/firmware   (the top-level `make firmware` does this)
OUT     ?= ../build/firmware
CC      := arm-none-eabi-gcc
SIZE    := arm-none-eabi-size
ARCH    := -mthumb -march=armv7-a+simd -mtune=cortex-a9 -mfloat-abi=hard
CFLAGS  := -std=c11 -Wall -Wextra -Werror -Wpedantic -O2 -g -ffunction-sections -fdata-sections $(ARCH) \
           -Iinclude -Ilib/include -Iapp/include -Iplatform/zynq
ASFLAGS :=
LDFLAGS := $(ARCH) -T platform/zynq/link.ld -Wl,--gc-sections -nostartfiles -specs=nosys.specs
COMMON  := $(wildcard lib/source/*.c) $(wildcard app/source/*.c) \
           platform/zynq/main.c platform/zynq/gic.c platform/zynq/timer.c platform/zynq/uart.c \
           platform/zynq/mmu.c platform/zynq/l2c.c platform/zynq/irq.c platform/zynq/xcan.c platform/zynq/zynq_clk.c
ZED     := $(COMMON) platform/zynq/ip_mmio.c platform/zynq/can_xcan.c platform/zynq/cdns_i2c.c platform/zynq/zynq_gpio.c platform/zynq/camera_i2c.c
QEMU    := $(COMMON) platform/zynq/ip_replay.c platform/zynq/can_log.c platform/zynq/camera_none.c
HEADERS := $(wildcard include/*.h lib/include/*.h app/include/*.h platform/zynq/*.h)

.PHONY: all
all: $(OUT)/zed/blobtrack.elf $(OUT)/qemu/blobtrack.elf
	@$(SIZE) $^

$(OUT)/zed/blobtrack.elf: $(ZED) platform/zynq/start.S platform/zynq/link.ld $(HEADERS) Makefile
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(ASFLAGS) platform/zynq/start.S $(ZED) $(LDFLAGS) -lm -o $@

# QEMU's global timer runs at 100 MHz whatever its SLCR says (the ZedBoard build reads the SLCR)
$(OUT)/qemu/blobtrack.elf: $(QEMU) platform/zynq/start.S platform/zynq/link.ld $(HEADERS) Makefile
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -DBT_GTIMER_HZ=100000000u $(ASFLAGS) platform/zynq/start.S $(QEMU) $(LDFLAGS) -lm -o $@
