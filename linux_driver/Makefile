# linux_driver: libblobuio, blobtrackd and the device-tree overlay, native and for armhf
# (Debian's gcc-arm-linux-gnueabihf: the Zynq's Cortex-A9 under a Debian or Ubuntu armhf image).
# make -C linux_driver OUT=../build/linux   (the top-level `make linux` does this)
OUT    ?= ../build/linux
INC    := -I../ps_baremetal/include -I../ps_baremetal/lib/include -I../ps_baremetal/app/include -Ilib/include
CFLAGS := -std=c11 -Wall -Wextra -Werror -Wpedantic -O2 -g $(INC)
SRC    := lib/source/blobuio.c lib/source/bt_i2cdev.c daemon/blobtrackd.c ../ps_baremetal/app/source/bt_app.c \
          $(wildcard ../ps_baremetal/lib/source/*.c)
HDR    := $(wildcard lib/include/*.h ../ps_baremetal/include/*.h ../ps_baremetal/lib/include/*.h ../ps_baremetal/app/include/*.h)

.PHONY: all
all: $(OUT)/native/blobtrackd $(OUT)/armhf/blobtrackd $(OUT)/blobtrack-overlay.dtbo

$(OUT)/native/blobtrackd: $(SRC) $(HDR) Makefile
	@mkdir -p $(@D)
	gcc $(CFLAGS) $(SRC) -lm -o $@

$(OUT)/armhf/blobtrackd: $(SRC) $(HDR) Makefile
	@mkdir -p $(@D)
	arm-linux-gnueabihf-gcc $(CFLAGS) -march=armv7-a -mfpu=neon -mfloat-abi=hard $(SRC) -lm -o $@

# the node has no interrupt-parent of its own: it inherits /axi's (the GIC) when applied
$(OUT)/blobtrack-overlay.dtbo: dts/blobtrack-overlay.dtso
	@mkdir -p $(@D)
	dtc -@ -W no-interrupts_property -I dts -O dtb -o $@ $<
