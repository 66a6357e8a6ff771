# SPDX-License-Identifier: MIT
# The ZedBoard bitstream with Vivado (the free edition covers the XC7Z020), non-project batch mode:
#   vivado -mode batch -source pl/vivado/build.tcl [-tclargs OUT_DIR]
# from the repository root or anywhere. Reads the VHDL-2008 sources in the order of pl/rtl/sources.txt
# (the list every build uses), the pins (zedboard_pins.xdc) and the timing constraints
# (zedboard_timing.xdc), builds bt_zed_top (the PS7 primitive with its DDR/MIO pins as ports), and
# stops with an error when a timing constraint is not met. Writes OUT_DIR/system.bit (default
# build/vivado/), the file `make sdcard` puts on the card, and the reports beside it.
# NOT RUN HERE: no Vivado on the machines this project is built on (docs/flashing.md).

set root [file normalize [file join [file dirname [info script]] .. ..]]
set out [expr {$argc > 0 ? [file normalize [lindex $argv 0]] : [file join $root build vivado]}]
file mkdir $out
set part xc7z020clg484-1

# sources: every non-comment, non-group line of pl/rtl/sources.txt (pl/sim/ is never read)
set fh [open [file join $root pl rtl sources.txt] r]
foreach line [split [read $fh] "\n"] {
    set line [string trim $line]
    if {$line eq "" || [string index $line 0] eq "#" || [string index $line 0] eq "\["} { continue }
    read_vhdl -vhdl2008 [file join $root $line]
}
close $fh
read_xdc [file join $root pl constraints zedboard_pins.xdc]
read_xdc [file join $root pl constraints zedboard_timing.xdc]

synth_design -top bt_zed_top -part $part -generic MAX_W_G=1023 -generic MAX_H_G=1024
report_utilization -file [file join $out utilization_synth.rpt]
opt_design
place_design
phys_opt_design
route_design
report_timing_summary -max_paths 20 -file [file join $out timing_summary.rpt]
report_clock_interaction -file [file join $out clock_interaction.rpt]
report_cdc -file [file join $out cdc.rpt]
report_utilization -file [file join $out utilization.rpt]
report_drc -file [file join $out drc.rpt]

# every clock met (setup and hold), or no bitstream
set setup [get_timing_paths -delay_type max -max_paths 1]
set hold [get_timing_paths -delay_type min -max_paths 1]
if {[get_property SLACK $setup] < 0 || [get_property SLACK $hold] < 0} {
    puts "ERROR: timing not met (setup slack [get_property SLACK $setup] ns, hold slack [get_property SLACK $hold] ns):\
          see [file join $out timing_summary.rpt]"
    exit 1
}
write_bitstream -force [file join $out system.bit]
puts "[file join $out system.bit]: copy it to build/bitstream/system.bit, then `make sdcard`"
