-- SPDX-License-Identifier: MIT
-- bt_join_features: adds the features of each group to its label's record
-- (thesis 3.4, join-features). A new label overwrites whatever its record held
-- (labels are reused); otherwise the record is read, combined and written back,
-- pipelined over three clocks (read, RAM output into a register, combine and
-- write). A read does not see the writes of its own clock and the next one: the
-- record combined in those clocks for the same label comes from one of two
-- bypass registers instead. Consecutive groups of one label (a run across several
-- beats) are combined in the bypass and their record is written once, in the
-- clock of the last of them: a bar's row takes one write of the record, not one
-- a beat, which leaves the other clocks to the merge side (ONE_COPY_G).
-- It owns a simple dual-port copy of the feature RAM (one read, one write per
-- clock) and mirrors every write to the core's true dual-port feature RAM,
-- whose other port belongs to bt_merge_features. The merge side only ever
-- touches labels that are finished, this side only labels still growing, so the
-- two copies agree on every label this side may read.
-- With ONE_COPY_G there is no copy: this side reads the core's feature RAM
-- through port A (Rd_Addr, Rd_Data one clock later) and writes it through port
-- B, which bt_merge_deferred has in the clocks without a write. Rd_Addr rests
-- on entry 0 (never written) when the record would not be used: no group, a
-- new label, or a label written in this clock or the next, whose record the
-- bypass supplies (port B may be writing it now).
-- Doc: docs/pl/core.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_join_features is
  generic (
    LABELS_G : positive := 512;
    WIDTHS_G : feat_widths_t;
    ONE_COPY_G : boolean := false  -- read the core's feature RAM instead of an own copy
  );
  port (
    Clk      : in  std_logic;
    Rst      : in  std_logic;
    In_Slot  : in  slot_t;
    In_Feat  : in  feat_t;
    -- write to the merge side's copy
    Wr_En    : out std_logic;
    Wr_Addr  : out natural range 0 to LABELS_G;
    Wr_Data  : out std_logic_vector(feat_bits(WIDTHS_G) - 1 downto 0);
    -- ONE_COPY_G: the read of the core's feature RAM (data in the next clock)
    Rd_Addr  : out natural range 0 to LABELS_G;
    Rd_Data  : in  std_logic_vector(feat_bits(WIDTHS_G) - 1 downto 0) := (others => '0');
    -- the slot, in the clock its record is written, and the slot of the clock after
    Out_Slot     : out slot_t;
    Out_NextSlot : out slot_t
  );
end entity;

architecture rtl of bt_join_features is
  constant FB_C : positive := feat_bits(WIDTHS_G);
  signal q_slot, r_slot : slot_t := SLOT_NONE_C;  -- RAM output stage, combine-and-write stage
  signal q_feat, r_feat : feat_t := FEAT_ZERO_C;
  -- the writes of the last two clocks (1: newest)
  signal w1_v, w2_v     : std_logic := '0';
  signal w1_lab, w2_lab : label_t := (others => '0');
  signal w1_data, w2_data, rd_q : std_logic_vector(feat_bits(WIDTHS_G) - 1 downto 0) := (others => '0');
  -- the bypass choice, compared one clock ahead (the select drives every bit of the record)
  signal sel1, sel2     : std_logic := '0';
  -- the copy has a power-of-two depth: labels 1..LABELS_G in 2^CB_C entries, label 2^CB_C sharing
  -- entry 0 with label 0, which is never stored (512 entries, not 513, at 1024²: the copy fits
  -- 72-bit-wide block RAMs, 4 RAMB36 instead of 7 for the thesis' feature set)
  constant CB_C : natural := bits_for(LABELS_G - 1);
  signal wr_addr_i : natural range 0 to LABELS_G;
  signal c_raddr, c_waddr : natural range 0 to 2 ** CB_C - 1;
  signal ram_rd, wr_data_i : std_logic_vector(FB_C - 1 downto 0);
  -- r_slot holds a group (its record is combined in this clock; the bypasses take it from here)
  signal rv : std_logic := '0';
  -- r_slot's record is written: a group whose label the next group does not carry (write coalescing: a
  -- run of groups of one label, a bar's row, writes its record once, at its end; a register, since
  -- bt_merge_deferred decides on it)
  signal we : std_logic := '0';
begin
  c_raddr <= lab_addr(In_Slot.lab, 2 ** CB_C - 1);

  g_copy : if not ONE_COPY_G generate
    u_ram : entity work.bt_ram_sdp
      generic map (WIDTH_G => FB_C, DEPTH_G => 2 ** CB_C)
      port map (Clk => Clk, Wr_En => we, Wr_Addr => c_waddr, Wr_Data => wr_data_i,
                Rd_Addr => c_raddr, Rd_Data => ram_rd);
    Rd_Addr <= 0;
  else generate
    ram_rd <= Rd_Data;
    -- the record is needed unless the bypass supplies it (sel1 / sel2 of the clock after next)
    Rd_Addr <= lab_addr(In_Slot.lab, LABELS_G)
               when In_Slot.gvalid = '1' and In_Slot.is_new = '0'
                    and not (q_slot.gvalid = '1' and q_slot.lab = In_Slot.lab)
                    and not (rv = '1' and r_slot.lab = In_Slot.lab) else 0;
  end generate;

  p_comb : process (all)
    variable base : std_logic_vector(FB_C - 1 downto 0);
    variable res  : feat_t;
  begin
    if sel1 = '1' then
      base := w1_data;
    elsif sel2 = '1' then
      base := w2_data;
    else
      base := rd_q;
    end if;
    if r_slot.is_new = '1' or r_slot.gvalid = '0' then
      res := r_feat;
    else
      res := feat_merge(feat_unpack(base, WIDTHS_G), r_feat);
    end if;
    wr_addr_i <= lab_addr(r_slot.lab, LABELS_G);
    c_waddr   <= lab_addr(r_slot.lab, 2 ** CB_C - 1);
    wr_data_i <= feat_pack(res, WIDTHS_G)(FB_C - 1 downto 0);
  end process;

  p_reg : process (Clk)
  begin
    if rising_edge(Clk) then
      q_slot  <= In_Slot;
      q_feat  <= In_Feat;
      rd_q    <= ram_rd;
      r_slot  <= q_slot;
      r_feat  <= q_feat;
      rv      <= '1' when q_slot.gvalid = '1' and q_slot.lab /= 0 else '0';
      we      <= '1' when q_slot.gvalid = '1' and q_slot.lab /= 0
                          and not (In_Slot.gvalid = '1' and In_Slot.lab = q_slot.lab) else '0';
      w1_v    <= rv;
      w1_lab  <= r_slot.lab;
      w1_data <= wr_data_i;
      w2_v    <= w1_v;
      w2_lab  <= w1_lab;
      w2_data <= w1_data;
      -- in the next clock, w1 is this clock's write and w2 the last one
      sel1 <= '1' when rv = '1' and r_slot.lab = q_slot.lab else '0';
      sel2 <= '1' when w1_v = '1' and w1_lab = q_slot.lab else '0';
      if Rst = '1' then
        q_slot <= SLOT_NONE_C;
        r_slot <= SLOT_NONE_C;
        rv     <= '0';
        we     <= '0';
        w1_v   <= '0';
        w2_v   <= '0';
        sel1   <= '0';
        sel2   <= '0';
      end if;
    end if;
  end process;

  Wr_En    <= we;
  Wr_Addr  <= wr_addr_i;
  Wr_Data  <= wr_data_i;
  Out_Slot     <= r_slot;
  Out_NextSlot <= q_slot;
end architecture;
