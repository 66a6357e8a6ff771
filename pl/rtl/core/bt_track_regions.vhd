-- SPDX-License-Identifier: MIT
-- bt_track_regions: finds labels that can no longer be assigned (thesis 3.4,
-- track-regions). The last-line RAM holds, per label, the row in which it was
-- last assigned; a round-robin queue holds every label in use. Each clock one
-- label is taken from the queue and checked: when two rows have begun since
-- its last row, it cannot reach the neighbourhood any more and goes to the
-- finished queue, otherwise back into the round robin. New labels enter the
-- round robin in the clock their first record is written.
-- Rows are counted by a running sequence number (modulo 2^YW) that also
-- advances by one at each frame end, so every label of a frame finishes once
-- the frame is over while the next frame already runs. At the end of a tracked
-- frame a marker (label 0) enters the round robin behind all of its labels and
-- reaches the finished queue behind all of them: bt_linked_labels turns it into
-- the frame-done strobe.
-- Doc: docs/pl/core.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_track_regions is
  generic (
    MAX_H_G  : positive := 1024;
    LABELS_G : positive := 512;
    FRAMES_G : positive := 4
  );
  port (
    Clk         : in  std_logic;
    Rst         : in  std_logic;
    In_Slot     : in  slot_t;  -- the slot whose record is written in this clock
    In_NextSlot : in  slot_t;  -- the slot that follows in the next clock
    Fin_Push    : out std_logic;
    Fin_Label   : out label_t;
    Rr_Level    : out unsigned(15 downto 0)
  );
end entity;

architecture rtl of bt_track_regions is
  constant LW_C : positive := bits_for(LABELS_G);
  constant YW_C : positive := maximum(bits_for(MAX_H_G), bits_for(LABELS_G)) + 3;

  signal y_seq     : unsigned(YW_C - 1 downto 0) := (others => '0');
  signal marker_p  : std_logic := '0';
  -- checker pipeline
  signal chk_v     : std_logic := '0';
  signal chk_lab   : label_t := (others => '0');
  signal chk_y     : unsigned(YW_C - 1 downto 0) := (others => '0');
  signal chk_ym1   : unsigned(YW_C - 1 downto 0) := (others => '1');
  signal ll_rd     : std_logic_vector(YW_C - 1 downto 0);
  signal ll_we     : std_logic;
  signal ll_waddr, ll_raddr : natural range 0 to LABELS_G;
  signal rr_push, rr_pop, rr_valid, rr_full : std_logic;
  signal rr_din, rr_dout : std_logic_vector(LW_C - 1 downto 0);
  signal chk_fin   : std_logic;
  signal pop_i     : std_logic;
  signal new_now, mark_now : std_logic;
begin
  ll_we    <= In_Slot.gvalid when In_Slot.lab /= 0 else '0';
  ll_waddr <= lab_addr(In_Slot.lab, LABELS_G);
  ll_raddr <= to_integer(unsigned(rr_dout));

  u_last_line : entity work.bt_ram_sdp
    generic map (WIDTH_G => YW_C, DEPTH_G => LABELS_G + 1)
    port map (Clk => Clk, Wr_En => ll_we, Wr_Addr => ll_waddr, Wr_Data => std_logic_vector(y_seq),
              Rd_Addr => ll_raddr, Rd_Data => ll_rd);

  u_round_robin : entity work.bt_fifo
    generic map (WIDTH_G => LW_C, DEPTH_G => LABELS_G + FRAMES_G)
    port map (Clk => Clk, Rst => Rst, In_Push => rr_push, In_Data => rr_din, In_Full => rr_full,
              Out_Valid => rr_valid, Out_Data => rr_dout, Out_Pop => rr_pop, Level => Rr_Level);

  -- checked label: finished when two rows have begun since its last row (the marker always is);
  -- (chk_y - last) mod 2^YW >= 2 written as two equalities, which need no carry chain behind the RAM
  chk_fin <= '1' when chk_v = '1' and (chk_lab = 0 or (unsigned(ll_rd) /= chk_y and unsigned(ll_rd) /= chk_ym1))
             else '0';

  -- one push per clock into the round robin: a new label, else the marker, else the checked label
  p_push : process (all)
  begin
    rr_push <= '0';
    rr_din  <= (others => '0');
    if In_Slot.gvalid = '1' and In_Slot.is_new = '1' then
      rr_push <= '1';
      rr_din  <= std_logic_vector(In_Slot.lab(LW_C - 1 downto 0));
    elsif marker_p = '1' then
      rr_push <= '1';
    elsif chk_v = '1' and chk_fin = '0' then
      rr_push <= '1';
      rr_din  <= std_logic_vector(chk_lab(LW_C - 1 downto 0));
    end if;
  end process;

  -- take a label only when its possible push-back in the next clock has the port
  new_now  <= In_Slot.gvalid and In_Slot.is_new;
  mark_now <= marker_p and not new_now;  -- the marker is pushed in this clock
  pop_i  <= '1' when rr_valid = '1' and not (In_NextSlot.gvalid = '1' and In_NextSlot.is_new = '1')
                     and not (In_Slot.fend = '1' and In_Slot.tracked = '1')
                     and not (marker_p = '1' and mark_now = '0') else '0';
  rr_pop <= pop_i;

  p_reg : process (Clk)
    variable y : unsigned(YW_C - 1 downto 0);
  begin
    if rising_edge(Clk) then
      y := y_seq;
      if In_Slot.lend = '1' then
        y := y + 1;
      end if;
      if In_Slot.fend = '1' then
        y := y + 1;
      end if;
      y_seq    <= y;
      marker_p <= (marker_p and not mark_now) or (In_Slot.fend and In_Slot.tracked);
      chk_v    <= pop_i;
      chk_lab  <= resize(unsigned(rr_dout), 16);
      chk_y    <= y_seq;
      chk_ym1  <= y_seq - 1;
      if Rst = '1' then
        y_seq    <= (others => '0');
        marker_p <= '0';
        chk_v    <= '0';
      end if;
    end if;
  end process;

  Fin_Push  <= chk_fin;
  Fin_Label <= chk_lab;
end architecture;
