-- SPDX-License-Identifier: MIT
-- bt_track_regions: finds labels that can no longer be assigned (thesis 3.4,
-- track-regions). The last-line RAM holds, per label, the row in which it was
-- last assigned; a round-robin queue holds every label in use. Each clock one
-- label is taken from the queue and checked: when two rows have begun since
-- its last row, it cannot reach the neighbourhood any more and goes to the
-- finished queue, otherwise back into the round robin. New labels enter the
-- round robin in the clock their first record is written.
-- The check is two clocks long (the last-line RAM's output goes into a register
-- first), and the groups are taken one clock behind bt_join_features, so that a
-- label is only popped when the port for its push-back two clocks later is
-- known to be free.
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
    In_Slot     : in  slot_t;  -- the slot whose features are written in this clock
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
  signal cur       : slot_t := SLOT_NONE_C;  -- the slot whose last-line record is written now
  -- checker pipeline: read (chk), compare (chk2)
  signal chk_v, chk2_v     : std_logic := '0';
  signal chk_lab, chk2_lab : label_t := (others => '0');
  signal chk_y, chk2_y     : unsigned(YW_C - 1 downto 0) := (others => '0');
  signal chk_ym1, chk2_ym1 : unsigned(YW_C - 1 downto 0) := (others => '1');
  signal ll_rd, ll_q       : std_logic_vector(YW_C - 1 downto 0);
  signal ll_we     : std_logic;
  signal ll_waddr, ll_raddr : natural range 0 to LABELS_G;
  signal rr_push, rr_pop, rr_valid, rr_full : std_logic;
  signal rr_din, rr_dout : std_logic_vector(LW_C - 1 downto 0);
  signal chk_fin   : std_logic;
  signal pop_i     : std_logic;
  signal new_now, mark_now : std_logic;
begin
  ll_we    <= cur.gvalid when cur.lab /= 0 else '0';
  ll_waddr <= lab_addr(cur.lab, LABELS_G);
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
  chk_fin <= '1' when chk2_v = '1' and (chk2_lab = 0 or (unsigned(ll_q) /= chk2_y and unsigned(ll_q) /= chk2_ym1))
             else '0';

  -- one push per clock into the round robin: a new label, else the marker, else the checked label
  p_push : process (all)
  begin
    rr_push <= '0';
    rr_din  <= (others => '0');
    if cur.gvalid = '1' and cur.is_new = '1' then
      rr_push <= '1';
      rr_din  <= std_logic_vector(cur.lab(LW_C - 1 downto 0));
    elsif marker_p = '1' then
      rr_push <= '1';
    elsif chk2_v = '1' and chk_fin = '0' then
      rr_push <= '1';
      rr_din  <= std_logic_vector(chk2_lab(LW_C - 1 downto 0));
    end if;
  end process;

  -- take a label only when its possible push-back two clocks later has the port: no new label
  -- then (In_NextSlot is that clock's slot) and no marker pending or on its way
  new_now  <= cur.gvalid and cur.is_new;
  mark_now <= marker_p and not new_now;  -- the marker is pushed in this clock
  pop_i  <= '1' when rr_valid = '1' and not (In_NextSlot.gvalid = '1' and In_NextSlot.is_new = '1')
                     and not (In_Slot.fend = '1' and In_Slot.tracked = '1')
                     and not (cur.fend = '1' and cur.tracked = '1')
                     and marker_p = '0' else '0';
  rr_pop <= pop_i;

  p_reg : process (Clk)
    variable y : unsigned(YW_C - 1 downto 0);
  begin
    if rising_edge(Clk) then
      y := y_seq;
      if cur.lend = '1' then
        y := y + 1;
      end if;
      if cur.fend = '1' then
        y := y + 1;
      end if;
      cur      <= In_Slot;
      y_seq    <= y;
      marker_p <= (marker_p and not mark_now) or (cur.fend and cur.tracked);
      chk_v    <= pop_i;
      chk_lab  <= resize(unsigned(rr_dout), 16);
      chk_y    <= y_seq;
      chk_ym1  <= y_seq - 1;
      chk2_v   <= chk_v;
      chk2_lab <= chk_lab;
      chk2_y   <= chk_y;
      chk2_ym1 <= chk_ym1;
      ll_q     <= ll_rd;
      if Rst = '1' then
        cur      <= SLOT_NONE_C;
        y_seq    <= (others => '0');
        marker_p <= '0';
        chk_v    <= '0';
        chk2_v   <= '0';
      end if;
    end if;
  end process;

  Fin_Push  <= chk_fin;
  Fin_Label <= chk2_lab;
end architecture;
