-- SPDX-License-Identifier: MIT
-- bt_merge_features: the second port of the feature RAM (thesis 3.4,
-- merge-features). Commands from bt_linked_labels, each with a label:
--   STORE_A  read the label's record into buffer A (in the next clock)
--   STORE_B  read the label's record; it is buffer B in the next clock
--   MERGE    (right after STORE_B) write A merged with B to the label, in the
--            next clock; the clock after a MERGE carries no command that reads
--            (bt_linked_labels never issues one there; simulation checks it)
--   MERGE_SEND  send A merged with B out as a finished region
--   SEND     send the label's record out
--   FRAME    send the frame-done marker out
-- The RAM's output goes into a register before it is combined. Every output
-- appears two clocks after its command, so outputs keep the order of their
-- commands. The x-y bias is removed at the output.
-- Doc: docs/pl/core.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_merge_features is
  generic (
    MAX_H_G  : positive := 1024;
    LABELS_G : positive := 512;
    WIDTHS_G : feat_widths_t;
    MONITOR_G : boolean := false  -- the simulation-only checks below as logic on Mon_Hazard
  );
  port (
    Clk        : in  std_logic;
    Rst        : in  std_logic;
    Mc_Cmd     : in  mcmd_t;
    Mc_Label   : in  label_t;
    Ram_Addr   : out natural range 0 to LABELS_G;
    Ram_We     : out std_logic;
    Ram_Wr     : out std_logic_vector(feat_bits(WIDTHS_G) - 1 downto 0);
    Ram_Rd     : in  std_logic_vector(feat_bits(WIDTHS_G) - 1 downto 0);
    Out_Region : out std_logic;
    Out_Frame  : out std_logic;
    Out_Feat   : out feat_t;
    -- MONITOR_G: bit 0 a command in the clock of a MERGE's write, bit 1 a command's label above
    -- LABELS_G (each in the clock after); 0 in the synthesized build
    Mon_Hazard : out std_logic_vector(1 downto 0) := "00"
  );
end entity;

architecture rtl of bt_merge_features is
  type kind_t is (K_NONE, K_SEND, K_DATA, K_FRAME);
  signal last_cmd  : mcmd_t := MC_NONE_S;
  signal buf_a     : feat_t := FEAT_ZERO_C;
  signal s0_kind   : kind_t := K_NONE;
  signal rd_q      : feat_t := FEAT_ZERO_C;   -- the RAM's output of the last clock
  signal wr_pend   : std_logic := '0';        -- the MERGE of the last clock writes now
  signal wr_lab    : label_t := (others => '0');
  signal s1_region : std_logic := '0';
  signal s1_frame  : std_logic := '0';
  signal s1_feat   : feat_t := FEAT_ZERO_C;
  signal merged    : feat_t;
  signal rd_feat   : feat_t;
begin
  rd_feat <= feat_unpack(Ram_Rd, WIDTHS_G);
  merged  <= feat_trim(feat_merge(buf_a, rd_q), WIDTHS_G);

  Ram_Addr <= lab_addr(wr_lab, LABELS_G) when wr_pend = '1' else lab_addr(Mc_Label, LABELS_G);
  Ram_We   <= wr_pend;
  Ram_Wr   <= feat_pack(merged, WIDTHS_G)(feat_bits(WIDTHS_G) - 1 downto 0);

  g_monitor : if MONITOR_G generate
    p_monitor : process (Clk)
    begin
      if rising_edge(Clk) then
        Mon_Hazard <= "00";
        if wr_pend = '1' and Mc_Cmd /= MC_NONE_S and Mc_Cmd /= MC_FRAME_S then
          Mon_Hazard(0) <= '1';
        end if;
        if Mc_Cmd /= MC_NONE_S and Mc_Cmd /= MC_FRAME_S and Mc_Label > LABELS_G then
          Mon_Hazard(1) <= '1';
        end if;
      end if;
    end process;
  else generate
    Mon_Hazard <= "00";
  end generate;

  -- pragma translate_off
  p_check : process (Clk)
  begin
    if rising_edge(Clk) then
      assert not (wr_pend = '1' and Mc_Cmd /= MC_NONE_S and Mc_Cmd /= MC_FRAME_S)
        report "bt_merge_features: a command needs the RAM in the clock of a MERGE's write" severity failure;
    end if;
  end process;
  -- pragma translate_on

  p_reg : process (Clk)
    variable f    : feat_t;
  begin
    if rising_edge(Clk) then
      last_cmd <= Mc_Cmd;
      rd_q     <= rd_feat;
      wr_pend  <= '1' when Mc_Cmd = MC_MERGE_S else '0';
      wr_lab   <= Mc_Label;
      if last_cmd = MC_STORE_A_S then
        buf_a <= rd_feat;
      end if;
      -- stage 0: what the command will send
      -- (an if-chain: GHDL 2.0 writes a case on an enumeration without a default, a latch for Yosys)
      if Mc_Cmd = MC_SEND_S then
        s0_kind <= K_SEND;
      elsif Mc_Cmd = MC_MERGE_SEND_S then
        s0_kind <= K_DATA;
      elsif Mc_Cmd = MC_FRAME_S then
        s0_kind <= K_FRAME;
      else
        s0_kind <= K_NONE;
      end if;
      -- stage 1: the output
      if s0_kind = K_SEND then
        f := rd_feat;  -- read in the clock of the SEND
      else
        f := merged;
      end if;
      s1_feat   <= feat_output(f, WIDTHS_G, MAX_H_G);  -- without the x-y bias
      s1_region <= '1' when s0_kind = K_SEND or s0_kind = K_DATA else '0';
      s1_frame  <= '1' when s0_kind = K_FRAME else '0';
      if Rst = '1' then
        last_cmd  <= MC_NONE_S;
        wr_pend   <= '0';
        s0_kind   <= K_NONE;
        s1_region <= '0';
        s1_frame  <= '0';
      end if;
    end if;
  end process;

  Out_Region <= s1_region;
  Out_Frame  <= s1_frame;
  Out_Feat   <= s1_feat;
end architecture;
