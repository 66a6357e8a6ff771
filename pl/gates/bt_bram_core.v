// SPDX-License-Identifier: MIT
// bt_bram_core: the behaviour of one 7-series block RAM (UG473, "Block RAM
// Resources"), shared by this folder's RAMB18E1 and RAMB36E1: ROWS rows of 32
// data and 4 parity bits (RAMB36E1: 1024, RAMB18E1: 512); each port reads and
// writes a word of its width at an address whose low bits pick the word within
// a row (widths 1, 2, 4, 9, 18, 36, and 72 for the simple dual-port mode; a
// width of 9 and more carries parity); byte-wide write enables; the write
// modes READ_FIRST, WRITE_FIRST and NO_CHANGE; an output latch (INIT, SRVAL
// on RSTRAM) and the optional output register (DO*_REG, REGCE, RSTREG).
// Simple dual port (RAM_MODE "SDP"): port A reads, port B writes, each a
// double-width word (the caller joins the two ports' data buses).
// Written for Verilator and Icarus; checked against Xilinx's unisim models by
// `python -m blobtrack.rtl.cellcheck` (docs/pl/gates.md). Not for synthesis.
module bt_bram_core #(
    parameter integer ROWS = 1024,
    parameter integer AW = 16,          // address bus width (RAMB36E1 16, RAMB18E1 14)
    parameter integer DW = 64,          // widest data bus of a port (SDP)
    parameter RAM_MODE = "TDP",
    parameter integer READ_WIDTH_A = 0, parameter integer READ_WIDTH_B = 0,
    parameter integer WRITE_WIDTH_A = 0, parameter integer WRITE_WIDTH_B = 0,
    parameter WRITE_MODE_A = "WRITE_FIRST", parameter WRITE_MODE_B = "WRITE_FIRST",
    parameter integer DOA_REG = 0, parameter integer DOB_REG = 0,
    parameter [DW+DW/8-1:0] INIT_A = 0, parameter [DW+DW/8-1:0] INIT_B = 0,
    parameter [DW+DW/8-1:0] SRVAL_A = 0, parameter [DW+DW/8-1:0] SRVAL_B = 0,
    parameter [ROWS*32-1:0] INIT_DATA = 0,  // the contents, row 0 in the lowest bits (INIT_00 ...)
    parameter [ROWS*4-1:0] INIT_PAR = 0     // the parity bits, row 0 lowest (INITP_00 ...)
) (
    input clka, input ena, input regcea, input rstrama, input rstrega,
    input [AW-1:0] addra, input [DW-1:0] dia, input [DW/8-1:0] dipa, input [DW/8-1:0] wea,
    output [DW-1:0] doa, output [DW/8-1:0] dopa,
    input clkb, input enb, input regceb, input rstramb, input rstregb,
    input [AW-1:0] addrb, input [DW-1:0] dib, input [DW/8-1:0] dipb, input [DW/8-1:0] web,
    output [DW-1:0] dob, output [DW/8-1:0] dopb
);
    localparam SDP = (RAM_MODE == "SDP");
    reg [31:0] mem [0:ROWS-1];
    reg [3:0]  par [0:ROWS-1];
    integer i;
    initial begin
        for (i = 0; i < ROWS; i = i + 1) begin mem[i] = INIT_DATA[32 * i +: 32]; par[i] = INIT_PAR[4 * i +: 4]; end
        if (RAM_MODE != "TDP" && RAM_MODE != "SDP") $fatal(1, "bt_bram_core: RAM_MODE %s", RAM_MODE);
    end

    // data bits of a width (without parity), parity bits of a width
    function automatic integer dbits(input integer w);
        dbits = (w >= 9) ? (w / 9) * 8 : w;
    endfunction
    function automatic integer pbits(input integer w);
        pbits = (w >= 9) ? w / 9 : 0;
    endfunction
    // the word index of an address for a width: the address bits above log2 of the data bits
    function automatic integer windex(input [AW-1:0] a, input integer w);
        integer d, sh;
        begin
            d = dbits(w);
            sh = (d >= 64) ? 6 : (d >= 32) ? 5 : (d >= 16) ? 4 : (d >= 8) ? 3 : (d >= 4) ? 2 : (d >= 2) ? 1 : 0;
            windex = (a & ((ROWS * 32) - 1)) >> sh;
        end
    endfunction

    // read a word of width w (data and parity bits joined: parity above data)
    function automatic [DW+DW/8-1:0] rd(input integer idx, input integer w);
        integer d, p, per, row, k, b;
        reg [DW+DW/8-1:0] v;
        begin
            v = 0;
            d = dbits(w);
            p = pbits(w);
            if (d >= 64) begin
                v[31:0] = mem[2 * idx]; v[63:32] = mem[2 * idx + 1];
                v[DW+3:DW] = par[2 * idx]; v[DW+7:DW+4] = par[2 * idx + 1];
            end else begin
                per = 32 / d;
                row = idx / per;
                k = idx % per;
                for (b = 0; b < d; b = b + 1) v[b] = mem[row][k * d + b];
                for (b = 0; b < p; b = b + 1) v[DW + b] = par[row][k * p + b];
            end
            rd = v;
        end
    endfunction

    // write a word of width w with byte enables (a width below 9 uses enable 0)
    task automatic wr(input integer idx, input integer w, input [DW-1:0] data, input [DW/8-1:0] pdata,
            input [DW/8-1:0] we);
        integer d, p, per, row, k, b;
        begin
            d = dbits(w);
            p = pbits(w);
            if (d >= 64) begin
                for (b = 0; b < 64; b = b + 1) if (we[b / 8]) mem[2 * idx + b / 32][b % 32] = data[b];
                for (b = 0; b < 8; b = b + 1) if (we[b]) par[2 * idx + b / 4][b % 4] = pdata[b];
            end else begin
                per = 32 / d;
                row = idx / per;
                k = idx % per;
                for (b = 0; b < d; b = b + 1) if (we[(d >= 8) ? b / 8 : 0]) mem[row][k * d + b] = data[b];
                for (b = 0; b < p; b = b + 1) if (we[b]) par[row][k * p + b] = pdata[b];
            end
        end
    endtask

    localparam integer RWA = READ_WIDTH_A, RWB = SDP ? 0 : READ_WIDTH_B;
    localparam integer WWA = SDP ? 0 : WRITE_WIDTH_A, WWB = WRITE_WIDTH_B;
    reg [DW+DW/8-1:0] lat_a = INIT_A, lat_b = INIT_B, reg_a = INIT_A, reg_b = INIT_B;
    reg [DW+DW/8-1:0] old_a, old_b;
    wire [DW/8-1:0] wea_eff = (WWA != 0 && WWA < 9) ? {{(DW/8-1){1'b0}}, wea[0]} : wea;
    wire [DW/8-1:0] web_eff = (WWB != 0 && WWB < 9) ? {{(DW/8-1){1'b0}}, web[0]} : web;

    // port A (SDP: the read port)
    always @(posedge clka) begin
        if (ena) begin
            if (rstrama) lat_a <= SRVAL_A;
            else begin
                old_a = (RWA != 0) ? rd(windex(addra, RWA), RWA) : 0;
                if (WWA != 0 && |wea_eff) begin
                    wr(windex(addra, WWA), WWA, dia, dipa, wea_eff);
                    if (WRITE_MODE_A == "WRITE_FIRST" && RWA != 0) lat_a <= rd(windex(addra, RWA), RWA);
                    else if (WRITE_MODE_A == "READ_FIRST") lat_a <= old_a;
                end else if (RWA != 0) lat_a <= old_a;
            end
        end
        if (rstrega) reg_a <= SRVAL_A;
        else if (regcea) reg_a <= lat_a;
    end

    // port B (SDP: the write port)
    always @(posedge clkb) begin
        if (enb) begin
            if (rstramb && !SDP) lat_b <= SRVAL_B;
            else begin
                old_b = (RWB != 0) ? rd(windex(addrb, RWB), RWB) : 0;
                if (WWB != 0 && |web_eff) begin
                    wr(windex(addrb, WWB), WWB, dib, dipb, web_eff);
                    if (WRITE_MODE_B == "WRITE_FIRST" && RWB != 0) lat_b <= rd(windex(addrb, RWB), RWB);
                    else if (WRITE_MODE_B == "READ_FIRST") lat_b <= old_b;
                end else if (RWB != 0) lat_b <= old_b;
            end
        end
        if (rstregb) reg_b <= SRVAL_B;
        else if (regceb) reg_b <= lat_b;
    end

    wire [DW+DW/8-1:0] out_a = DOA_REG ? reg_a : lat_a;
    wire [DW+DW/8-1:0] out_b = DOB_REG ? reg_b : lat_b;
    assign doa = out_a[DW-1:0];
    assign dopa = out_a[DW+DW/8-1:DW];
    assign dob = out_b[DW-1:0];
    assign dopb = out_b[DW+DW/8-1:DW];
endmodule
