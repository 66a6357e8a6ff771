-- SPDX-License-Identifier: MIT
-- bt_basic_filter: suppresses finished regions outside the pixel-count bounds
-- or whose bounding box misses the region of interest (thesis 3.4, basic
-- filter), counts passed and suppressed regions per frame, and assembles the
-- frame status that goes out with the frame-done strobe. It takes the filter
-- configuration and the status flags of the oldest frame in flight from the
-- core's per-frame queues and releases them with the strobe.
-- Doc: docs/pl/core.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_basic_filter is
  port (
    Clk          : in  std_logic;
    Rst          : in  std_logic;
    In_Region    : in  std_logic;
    In_Frame     : in  std_logic;
    In_Feat      : in  feat_t;
    Frame_Cfg    : in  filter_cfg_t;   -- configuration of the frame being output
    Frame_Flags  : in  frame_flags_t;  -- its status flags (valid at its frame-done)
    Frame_Info   : in  frame_info_t;   -- its size and time stamps (valid at its frame-done)
    Frame_Pop    : out std_logic;      -- the frame is done: take the next frame's entries
    Lvl_Join     : in  unsigned(15 downto 0);
    Lvl_Fin      : in  unsigned(15 downto 0);
    Lvl_Rr       : in  unsigned(15 downto 0);
    Lvl_Labels   : in  unsigned(15 downto 0);
    Out_Valid    : out std_logic;      -- a region that passed the filter
    Out_Dropped  : out std_logic;      -- a region that the filter suppressed (same data)
    Out_Feat     : out feat_t;
    Out_FrameDone: out std_logic;
    Out_Status   : out frame_status_t
  );
end entity;

architecture rtl of bt_basic_filter is
  signal passed, dropped : unsigned(31 downto 0) := (others => '0');
  signal mj, mf, mr, ml  : unsigned(15 downto 0) := (others => '0');
  signal o_valid, o_drop, o_done : std_logic := '0';
  signal o_feat   : feat_t := FEAT_ZERO_C;
  signal o_status : frame_status_t;
  signal pass     : std_logic;

  function umax16(a, b : unsigned(15 downto 0)) return unsigned is
  begin
    if a > b then
      return a;
    end if;
    return b;
  end function;
begin
  pass <= '1' when In_Feat.count >= resize(Frame_Cfg.min_count, FW_C)
                   and In_Feat.count <= resize(Frame_Cfg.max_count, FW_C)
                   and In_Feat.max_x >= resize(Frame_Cfg.x0, FW_C) and In_Feat.min_x <= resize(Frame_Cfg.x1, FW_C)
                   and In_Feat.max_y >= resize(Frame_Cfg.y0, FW_C) and In_Feat.min_y <= resize(Frame_Cfg.y1, FW_C)
          else '0';
  Frame_Pop <= In_Frame;

  p_reg : process (Clk)
    variable p, d : unsigned(31 downto 0);
  begin
    if rising_edge(Clk) then
      p := passed;
      d := dropped;
      o_valid <= In_Region and pass;
      o_drop  <= In_Region and not pass;
      o_feat  <= In_Feat;
      if In_Region = '1' then
        if pass = '1' then p := p + 1; else d := d + 1; end if;
      end if;
      o_done <= In_Frame;
      if In_Frame = '1' then
        o_status.regions    <= p;
        o_status.dropped    <= d;
        o_status.flags      <= Frame_Flags;
        o_status.info       <= Frame_Info;
        o_status.max_join   <= umax16(mj, Lvl_Join);
        o_status.max_fin    <= umax16(mf, Lvl_Fin);
        o_status.max_rr     <= umax16(mr, Lvl_Rr);
        o_status.max_labels <= umax16(ml, Lvl_Labels);
        passed  <= (others => '0');
        dropped <= (others => '0');
        mj <= Lvl_Join; mf <= Lvl_Fin; mr <= Lvl_Rr; ml <= Lvl_Labels;
      else
        passed  <= p;
        dropped <= d;
        mj <= umax16(mj, Lvl_Join);
        mf <= umax16(mf, Lvl_Fin);
        mr <= umax16(mr, Lvl_Rr);
        ml <= umax16(ml, Lvl_Labels);
      end if;
      if Rst = '1' then
        passed <= (others => '0');
        dropped <= (others => '0');
        mj <= (others => '0'); mf <= (others => '0'); mr <= (others => '0'); ml <= (others => '0');
        o_valid <= '0'; o_drop <= '0'; o_done <= '0';
      end if;
    end if;
  end process;

  Out_Valid     <= o_valid;
  Out_Dropped   <= o_drop;
  Out_Feat      <= o_feat;
  Out_FrameDone <= o_done;
  Out_Status    <= o_status;
end architecture;
