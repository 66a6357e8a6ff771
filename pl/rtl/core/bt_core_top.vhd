-- SPDX-License-Identifier: MIT
-- bt_core_top: bt_core without its testbench observation ports, the form that is
-- synthesized (utilisation reports, Verilator netlist, and the AXI wrapper).
-- Doc: docs/pl/core.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_core_top is
  generic (
    MAX_W_G         : positive := 1023;
    MAX_H_G         : positive := 1024;
    LABELS_G        : positive := 512;
    JQ_DEPTH_G      : positive := 128;
    FRAMES_G        : positive := 16;
    FEAT_COG_G      : boolean := true;
    FEAT_WEIGHTED_G : boolean := true;
    FEAT_OCTAGON_G  : boolean := true;
    FEAT_MOMENTS_G  : boolean := true
  );
  port (
    Clk            : in  std_logic;
    Rst            : in  std_logic;
    In_FrameValid  : in  std_logic;
    In_LineValid   : in  std_logic;
    In_DataValid   : in  std_logic;
    In_Data        : in  std_logic_vector(23 downto 0);
    In_Keep        : in  std_logic_vector(2 downto 0);
    Cfg_Enable     : in  std_logic;
    Cfg_Threshold  : in  unsigned(7 downto 0);
    Cfg_WeightOffs : in  std_logic;
    Cfg_MinCount   : in  unsigned(31 downto 0);
    Cfg_MaxCount   : in  unsigned(31 downto 0);
    Cfg_RoiX0      : in  unsigned(15 downto 0);
    Cfg_RoiY0      : in  unsigned(15 downto 0);
    Cfg_RoiX1      : in  unsigned(15 downto 0);
    Cfg_RoiY1      : in  unsigned(15 downto 0);
    Out_Valid      : out std_logic;
    Out_Dropped    : out std_logic;
    Out_Feat       : out feat_t;
    Out_FrameDone  : out std_logic;
    Out_Status     : out frame_status_t
  );
end entity;

architecture rtl of bt_core_top is
begin
  u_core : entity work.bt_core
    generic map (MAX_W_G => MAX_W_G, MAX_H_G => MAX_H_G, LABELS_G => LABELS_G, JQ_DEPTH_G => JQ_DEPTH_G,
                 FRAMES_G => FRAMES_G, FEAT_COG_G => FEAT_COG_G, FEAT_WEIGHTED_G => FEAT_WEIGHTED_G,
                 FEAT_OCTAGON_G => FEAT_OCTAGON_G, FEAT_MOMENTS_G => FEAT_MOMENTS_G)
    port map (Clk => Clk, Rst => Rst, In_FrameValid => In_FrameValid, In_LineValid => In_LineValid,
              In_DataValid => In_DataValid, In_Data => In_Data, In_Keep => In_Keep, Cfg_Enable => Cfg_Enable,
              Cfg_Threshold => Cfg_Threshold, Cfg_WeightOffs => Cfg_WeightOffs, Cfg_MinCount => Cfg_MinCount,
              Cfg_MaxCount => Cfg_MaxCount, Cfg_RoiX0 => Cfg_RoiX0, Cfg_RoiY0 => Cfg_RoiY0, Cfg_RoiX1 => Cfg_RoiX1,
              Cfg_RoiY1 => Cfg_RoiY1, Out_Valid => Out_Valid, Out_Dropped => Out_Dropped, Out_Feat => Out_Feat,
              Out_FrameDone => Out_FrameDone, Out_Status => Out_Status, Dbg_LL => open, Dbg_Slot => open,
              Dbg_QueueFull => open);
end architecture;
