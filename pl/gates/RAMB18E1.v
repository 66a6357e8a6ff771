// SPDX-License-Identifier: MIT
// RAMB18E1 for the gate-level simulation (Verilator): the ports and parameters
// of the 7-series 18 Kb block RAM primitive (UG473, UG953) as Yosys's
// synth_xilinx instantiates them, on the shared behaviour of bt_bram_core
// (512 rows; simple dual port is 36 bits wide). Every parameter set a netlist
// uses is checked against Xilinx's unisim RAMB18E1 (blobtrack.rtl.cellcheck).
module RAMB18E1 #(
    parameter integer DOA_REG = 0, parameter integer DOB_REG = 0,
    parameter [17:0] INIT_A = 18'h0, parameter [17:0] INIT_B = 18'h0, parameter INIT_FILE = "NONE",
    // the contents: 256 data bits a word (INIT_00 first), 256 parity bits a word (INITP_00 first)
    parameter [255:0] INIT_00 = 256'h0, parameter [255:0] INIT_01 = 256'h0, parameter [255:0] INIT_02 = 256'h0, parameter [255:0] INIT_03 = 256'h0,
    parameter [255:0] INIT_04 = 256'h0, parameter [255:0] INIT_05 = 256'h0, parameter [255:0] INIT_06 = 256'h0, parameter [255:0] INIT_07 = 256'h0,
    parameter [255:0] INIT_08 = 256'h0, parameter [255:0] INIT_09 = 256'h0, parameter [255:0] INIT_0A = 256'h0, parameter [255:0] INIT_0B = 256'h0,
    parameter [255:0] INIT_0C = 256'h0, parameter [255:0] INIT_0D = 256'h0, parameter [255:0] INIT_0E = 256'h0, parameter [255:0] INIT_0F = 256'h0,
    parameter [255:0] INIT_10 = 256'h0, parameter [255:0] INIT_11 = 256'h0, parameter [255:0] INIT_12 = 256'h0, parameter [255:0] INIT_13 = 256'h0,
    parameter [255:0] INIT_14 = 256'h0, parameter [255:0] INIT_15 = 256'h0, parameter [255:0] INIT_16 = 256'h0, parameter [255:0] INIT_17 = 256'h0,
    parameter [255:0] INIT_18 = 256'h0, parameter [255:0] INIT_19 = 256'h0, parameter [255:0] INIT_1A = 256'h0, parameter [255:0] INIT_1B = 256'h0,
    parameter [255:0] INIT_1C = 256'h0, parameter [255:0] INIT_1D = 256'h0, parameter [255:0] INIT_1E = 256'h0, parameter [255:0] INIT_1F = 256'h0,
    parameter [255:0] INIT_20 = 256'h0, parameter [255:0] INIT_21 = 256'h0, parameter [255:0] INIT_22 = 256'h0, parameter [255:0] INIT_23 = 256'h0,
    parameter [255:0] INIT_24 = 256'h0, parameter [255:0] INIT_25 = 256'h0, parameter [255:0] INIT_26 = 256'h0, parameter [255:0] INIT_27 = 256'h0,
    parameter [255:0] INIT_28 = 256'h0, parameter [255:0] INIT_29 = 256'h0, parameter [255:0] INIT_2A = 256'h0, parameter [255:0] INIT_2B = 256'h0,
    parameter [255:0] INIT_2C = 256'h0, parameter [255:0] INIT_2D = 256'h0, parameter [255:0] INIT_2E = 256'h0, parameter [255:0] INIT_2F = 256'h0,
    parameter [255:0] INIT_30 = 256'h0, parameter [255:0] INIT_31 = 256'h0, parameter [255:0] INIT_32 = 256'h0, parameter [255:0] INIT_33 = 256'h0,
    parameter [255:0] INIT_34 = 256'h0, parameter [255:0] INIT_35 = 256'h0, parameter [255:0] INIT_36 = 256'h0, parameter [255:0] INIT_37 = 256'h0,
    parameter [255:0] INIT_38 = 256'h0, parameter [255:0] INIT_39 = 256'h0, parameter [255:0] INIT_3A = 256'h0, parameter [255:0] INIT_3B = 256'h0,
    parameter [255:0] INIT_3C = 256'h0, parameter [255:0] INIT_3D = 256'h0, parameter [255:0] INIT_3E = 256'h0, parameter [255:0] INIT_3F = 256'h0,
    parameter [255:0] INITP_00 = 256'h0, parameter [255:0] INITP_01 = 256'h0, parameter [255:0] INITP_02 = 256'h0, parameter [255:0] INITP_03 = 256'h0,
    parameter [255:0] INITP_04 = 256'h0, parameter [255:0] INITP_05 = 256'h0, parameter [255:0] INITP_06 = 256'h0, parameter [255:0] INITP_07 = 256'h0,
    parameter RAM_MODE = "TDP", parameter RDADDR_COLLISION_HWCONFIG = "DELAYED_WRITE",
    parameter integer READ_WIDTH_A = 0, parameter integer READ_WIDTH_B = 0,
    parameter RSTREG_PRIORITY_A = "RSTREG", parameter RSTREG_PRIORITY_B = "RSTREG",
    parameter SIM_COLLISION_CHECK = "ALL", parameter SIM_DEVICE = "7SERIES",
    parameter [17:0] SRVAL_A = 18'h0, parameter [17:0] SRVAL_B = 18'h0,
    parameter WRITE_MODE_A = "WRITE_FIRST", parameter WRITE_MODE_B = "WRITE_FIRST",
    parameter integer WRITE_WIDTH_A = 0, parameter integer WRITE_WIDTH_B = 0,
    parameter [0:0] IS_CLKARDCLK_INVERTED = 1'b0, parameter [0:0] IS_CLKBWRCLK_INVERTED = 1'b0,
    parameter [0:0] IS_ENARDEN_INVERTED = 1'b0, parameter [0:0] IS_ENBWREN_INVERTED = 1'b0,
    parameter [0:0] IS_RSTRAMARSTRAM_INVERTED = 1'b0, parameter [0:0] IS_RSTRAMB_INVERTED = 1'b0,
    parameter [0:0] IS_RSTREGARSTREG_INVERTED = 1'b0, parameter [0:0] IS_RSTREGB_INVERTED = 1'b0
) (
    input CLKARDCLK, input CLKBWRCLK, input ENARDEN, input ENBWREN, input REGCEAREGCE, input REGCEB,
    input RSTRAMARSTRAM, input RSTRAMB, input RSTREGARSTREG, input RSTREGB,
    input [13:0] ADDRARDADDR, input [13:0] ADDRBWRADDR,
    input [15:0] DIADI, input [15:0] DIBDI, input [1:0] DIPADIP, input [1:0] DIPBDIP,
    input [1:0] WEA, input [3:0] WEBWE,
    output [15:0] DOADO, output [15:0] DOBDO, output [1:0] DOPADOP, output [1:0] DOPBDOP
);
    localparam SDP = (RAM_MODE == "SDP");
    initial begin
        if (IS_CLKARDCLK_INVERTED || IS_CLKBWRCLK_INVERTED || IS_ENARDEN_INVERTED || IS_ENBWREN_INVERTED ||
            IS_RSTRAMARSTRAM_INVERTED || IS_RSTRAMB_INVERTED || IS_RSTREGARSTREG_INVERTED || IS_RSTREGB_INVERTED)
            $fatal(1, "RAMB18E1 model: inverted pins are not modelled");
        if (RSTREG_PRIORITY_A != "RSTREG" || RSTREG_PRIORITY_B != "RSTREG")
            $fatal(1, "RAMB18E1 model: RSTREG_PRIORITY REGCE is not modelled");
    end
    // the core's word: 32 data bits, then 4 parity bits; SDP joins port A (low) and port B (high)
    localparam [35:0] IA = SDP ? {INIT_B[17:16], INIT_A[17:16], INIT_B[15:0], INIT_A[15:0]}
                               : {2'b0, INIT_A[17:16], 16'b0, INIT_A[15:0]};
    localparam [35:0] IB = {2'b0, INIT_B[17:16], 16'b0, INIT_B[15:0]};
    localparam [35:0] SA = SDP ? {SRVAL_B[17:16], SRVAL_A[17:16], SRVAL_B[15:0], SRVAL_A[15:0]}
                               : {2'b0, SRVAL_A[17:16], 16'b0, SRVAL_A[15:0]};
    localparam [35:0] SB = {2'b0, SRVAL_B[17:16], 16'b0, SRVAL_B[15:0]};
    wire [31:0] doa, dob;
    wire [3:0] dopa, dopb;
    bt_bram_core #(.ROWS(512), .AW(14), .DW(32), .RAM_MODE(RAM_MODE),
        .READ_WIDTH_A(READ_WIDTH_A), .READ_WIDTH_B(READ_WIDTH_B),
        .WRITE_WIDTH_A(WRITE_WIDTH_A), .WRITE_WIDTH_B(WRITE_WIDTH_B),
        .WRITE_MODE_A(WRITE_MODE_A), .WRITE_MODE_B(WRITE_MODE_B), .DOA_REG(DOA_REG), .DOB_REG(DOB_REG),
        .INIT_A(IA), .INIT_B(IB), .SRVAL_A(SA), .SRVAL_B(SB),
        .INIT_DATA({INIT_3F, INIT_3E, INIT_3D, INIT_3C, INIT_3B, INIT_3A, INIT_39, INIT_38, INIT_37, INIT_36, INIT_35, INIT_34,
        INIT_33, INIT_32, INIT_31, INIT_30, INIT_2F, INIT_2E, INIT_2D, INIT_2C, INIT_2B, INIT_2A, INIT_29, INIT_28,
        INIT_27, INIT_26, INIT_25, INIT_24, INIT_23, INIT_22, INIT_21, INIT_20, INIT_1F, INIT_1E, INIT_1D, INIT_1C,
        INIT_1B, INIT_1A, INIT_19, INIT_18, INIT_17, INIT_16, INIT_15, INIT_14, INIT_13, INIT_12, INIT_11, INIT_10,
        INIT_0F, INIT_0E, INIT_0D, INIT_0C, INIT_0B, INIT_0A, INIT_09, INIT_08, INIT_07, INIT_06, INIT_05, INIT_04,
        INIT_03, INIT_02, INIT_01, INIT_00}),
        .INIT_PAR({INITP_07, INITP_06, INITP_05, INITP_04, INITP_03, INITP_02, INITP_01, INITP_00})) u_core (
        .clka(CLKARDCLK), .ena(ENARDEN), .regcea(REGCEAREGCE), .rstrama(RSTRAMARSTRAM), .rstrega(RSTREGARSTREG),
        .addra(ADDRARDADDR), .dia({16'b0, DIADI}), .dipa({2'b0, DIPADIP}), .wea({2'b0, WEA}),
        .doa(doa), .dopa(dopa),
        .clkb(CLKBWRCLK), .enb(ENBWREN), .regceb(REGCEB), .rstramb(RSTRAMB), .rstregb(RSTREGB),
        .addrb(ADDRBWRADDR), .dib(SDP ? {DIBDI, DIADI} : {16'b0, DIBDI}),
        .dipb(SDP ? {DIPBDIP, DIPADIP} : {2'b0, DIPBDIP}), .web(SDP ? WEBWE : {2'b0, WEBWE[1:0]}),
        .dob(dob), .dopb(dopb));
    assign DOADO = doa[15:0];
    assign DOPADOP = dopa[1:0];
    assign DOBDO = SDP ? doa[31:16] : dob[15:0];
    assign DOPBDOP = SDP ? dopa[3:2] : dopb[1:0];
endmodule
