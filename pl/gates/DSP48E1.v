// SPDX-License-Identifier: MIT
// DSP48E1 for the gate-level simulation (Verilator): the 7-series DSP slice
// (UG479) as far as synth_xilinx uses it for multiplies and multiply-adds:
// A (30 bits, 25 into the multiplier) and B (18) with 0, 1 or 2 input
// registers, C (48) with 0 or 1, the 25x18 signed multiplier with its
// optional M register, the X/Y/Z multiplexers of OPMODE, the adder and
// subtracters of ALUMODE 0000 and 0011 with CARRYIN, and the optional P
// register; OPMODE/ALUMODE/INMODE/CARRYIN registers 0 or 1; PCOUT = P,
// ACOUT/BCOUT as the cascade registers select. Not modelled, and stopped at
// start if a netlist asks for them: the pre-adder (USE_DPORT), SIMD, pattern
// detect, cascaded inputs, logic ALUMODEs, inverted pins. Every parameter set
// a netlist uses is checked against Xilinx's unisim DSP48E1 on random stimuli
// (python -m blobtrack.rtl.cellcheck).
module DSP48E1 #(
    parameter integer ACASCREG = 1, parameter integer ADREG = 1, parameter integer ALUMODEREG = 1,
    parameter integer AREG = 1, parameter AUTORESET_PATDET = "NO_RESET", parameter A_INPUT = "DIRECT",
    parameter integer BCASCREG = 1, parameter integer BREG = 1, parameter B_INPUT = "DIRECT",
    parameter integer CARRYINREG = 1, parameter integer CARRYINSELREG = 1, parameter integer CREG = 1,
    parameter integer DREG = 1, parameter integer INMODEREG = 1, parameter integer MREG = 1,
    parameter integer OPMODEREG = 1, parameter integer PREG = 1, parameter SEL_MASK = "MASK",
    parameter SEL_PATTERN = "PATTERN", parameter USE_DPORT = "FALSE", parameter USE_MULT = "MULTIPLY",
    parameter USE_PATTERN_DETECT = "NO_PATDET", parameter USE_SIMD = "ONE48",
    parameter [47:0] MASK = 48'h3FFFFFFFFFFF, parameter [47:0] PATTERN = 48'h000000000000,
    parameter [3:0] IS_ALUMODE_INVERTED = 4'b0, parameter [0:0] IS_CARRYIN_INVERTED = 1'b0,
    parameter [0:0] IS_CLK_INVERTED = 1'b0, parameter [4:0] IS_INMODE_INVERTED = 5'b0,
    parameter [6:0] IS_OPMODE_INVERTED = 7'b0
) (
    output [29:0] ACOUT, output [17:0] BCOUT, output CARRYCASCOUT, output [3:0] CARRYOUT, output MULTSIGNOUT,
    output OVERFLOW, output [47:0] P, output PATTERNBDETECT, output PATTERNDETECT, output [47:0] PCOUT,
    output UNDERFLOW,
    input [29:0] A, input [29:0] ACIN, input [3:0] ALUMODE, input [17:0] B, input [17:0] BCIN, input [47:0] C,
    input CARRYCASCIN, input CARRYIN, input [2:0] CARRYINSEL, input CEA1, input CEA2, input CEAD,
    input CEALUMODE, input CEB1, input CEB2, input CEC, input CECARRYIN, input CECTRL, input CED,
    input CEINMODE, input CEM, input CEP, input CLK, input [24:0] D, input [4:0] INMODE, input MULTSIGNIN,
    input [6:0] OPMODE, input [47:0] PCIN, input RSTA, input RSTALLCARRYIN, input RSTALUMODE, input RSTB,
    input RSTC, input RSTCTRL, input RSTD, input RSTINMODE, input RSTM, input RSTP
);
    initial begin
        if (USE_DPORT != "FALSE") $fatal(1, "DSP48E1 model: the pre-adder is not modelled");
        if (USE_SIMD != "ONE48") $fatal(1, "DSP48E1 model: SIMD is not modelled");
        if (A_INPUT != "DIRECT" || B_INPUT != "DIRECT") $fatal(1, "DSP48E1 model: cascaded inputs");
        if (USE_PATTERN_DETECT != "NO_PATDET") $fatal(1, "DSP48E1 model: pattern detect is not modelled");
        if (IS_ALUMODE_INVERTED != 0 || IS_CARRYIN_INVERTED != 0 || IS_CLK_INVERTED != 0 ||
            IS_INMODE_INVERTED != 0 || IS_OPMODE_INVERTED != 0) $fatal(1, "DSP48E1 model: inverted pins");
        if (AREG > 2 || BREG > 2 || CREG > 1 || MREG > 1 || PREG > 1) $fatal(1, "DSP48E1 model: register count");
    end

    // input registers: with 2, A1 then A2; with 1, only A2 (UG479, table 2-4)
    reg [29:0] a1 = 0, a2 = 0;
    reg [17:0] b1 = 0, b2 = 0;
    reg [47:0] c_r = 0;
    reg [6:0] opmode_r = 0;
    reg [3:0] alumode_r = 0;
    reg [4:0] inmode_r = 0;
    reg carryin_r = 0;
    reg [2:0] carryinsel_r = 0;
    always @(posedge CLK) begin
        if (RSTA) begin a1 <= 0; a2 <= 0; end
        else begin
            if (CEA1) a1 <= A;
            if (CEA2) a2 <= (AREG == 2) ? a1 : A;
        end
        if (RSTB) begin b1 <= 0; b2 <= 0; end
        else begin
            if (CEB1) b1 <= B;
            if (CEB2) b2 <= (BREG == 2) ? b1 : B;
        end
        if (RSTC) c_r <= 0; else if (CEC) c_r <= C;
        if (RSTCTRL) begin opmode_r <= 0; carryinsel_r <= 0; end
        else if (CECTRL) begin opmode_r <= OPMODE; carryinsel_r <= CARRYINSEL; end
        if (RSTALUMODE) alumode_r <= 0; else if (CEALUMODE) alumode_r <= ALUMODE;
        if (RSTINMODE) inmode_r <= 0; else if (CEINMODE) inmode_r <= INMODE;
        if (RSTALLCARRYIN) carryin_r <= 0; else if (CECARRYIN) carryin_r <= CARRYIN;
    end
    wire [29:0] a_q = (AREG == 0) ? A : a2;
    wire [17:0] b_q = (BREG == 0) ? B : b2;
    wire [47:0] c_q = (CREG == 0) ? C : c_r;
    wire [6:0] opm = (OPMODEREG == 0) ? OPMODE : opmode_r;
    wire [3:0] alu = (ALUMODEREG == 0) ? ALUMODE : alumode_r;
    wire [4:0] inm = (INMODEREG == 0) ? INMODE : inmode_r;
    wire cin = (CARRYINREG == 0) ? CARRYIN : carryin_r;
    wire [2:0] cinsel = (CARRYINSELREG == 0) ? CARRYINSEL : carryinsel_r;

    // INMODE[0] picks A1 over A2, INMODE[1] zeroes A, INMODE[4] picks B1 over B2 (without a D port)
    wire [29:0] a_sel = inm[0] ? ((AREG == 0) ? A : a1) : a_q;
    wire [24:0] a_mul = inm[1] ? 25'b0 : a_sel[24:0];
    wire [17:0] b_mul = inm[4] ? ((BREG == 0) ? B : b1) : b_q;
    wire signed [42:0] m_comb = $signed(a_mul) * $signed(b_mul);
    reg signed [42:0] m_r = 0;
    always @(posedge CLK) if (RSTM) m_r <= 0; else if (CEM) m_r <= m_comb;
    wire signed [42:0] m_q = (MREG == 0) ? m_comb : m_r;
    wire [47:0] m48 = {{5{m_q[42]}}, m_q};

    reg [47:0] p_r = 0;
    reg [47:0] x, y, z, p_comb;
    reg cy;
    always @* begin
        case (opm[1:0])  // X
            2'b00: x = 48'b0;
            2'b01: x = m48;
            2'b10: x = p_r;
            default: x = {a_q, b_q};
        endcase
        case (opm[3:2])  // Y (with X = M, the multiplier's two partial products are X + Y = M)
            2'b00: y = 48'b0;
            2'b01: y = 48'b0;
            2'b10: y = {48{1'b1}};
            default: y = c_q;
        endcase
        case (opm[6:4])  // Z
            3'b000: z = 48'b0;
            3'b001: z = PCIN;
            3'b010: z = p_r;
            3'b011: z = c_q;
            3'b100: z = p_r;
            3'b101: z = {{17{PCIN[47]}}, PCIN[47:17]};
            3'b110: z = {{17{p_r[47]}}, p_r[47:17]};
            default: z = 48'bx;
        endcase
        cy = (cinsel == 3'b000) ? cin : 1'b0;
        case (alu)
            4'b0000: p_comb = z + x + y + {47'b0, cy};
            4'b0011: p_comb = z - (x + y + {47'b0, cy});
            default: p_comb = 48'bx;
        endcase
    end
    always @(posedge CLK) if (RSTP) p_r <= 0; else if (CEP) p_r <= p_comb;
    assign P = (PREG == 0) ? p_comb : p_r;
    assign PCOUT = P;
    assign ACOUT = (ACASCREG == 1 && AREG == 2) ? a1 : a_q;
    assign BCOUT = (BCASCREG == 1 && BREG == 2) ? b1 : b_q;
    assign CARRYCASCOUT = 1'b0;
    assign CARRYOUT = 4'b0;
    assign MULTSIGNOUT = 1'b0;
    assign OVERFLOW = 1'b0;
    assign UNDERFLOW = 1'b0;
    assign PATTERNBDETECT = 1'b0;
    assign PATTERNDETECT = 1'b0;
endmodule
