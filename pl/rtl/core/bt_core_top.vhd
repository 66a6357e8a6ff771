-- SPDX-License-Identifier: MIT
-- bt_core_top: bt_core without its testbench observation ports, the form that is
-- synthesized (utilisation reports, Verilator netlist, and the AXI wrapper).
-- Every input passes one register first (one clock of latency): no path from a
-- pin reaches the core's logic, and the Verilator model's input-driven
-- evaluation shrinks to these registers.
-- Doc: docs/pl/core.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_core_top is
  generic (
    MAX_W_G         : positive := 1023;
    MAX_H_G         : positive := 1024;
    LABELS_G        : positive := labels_for(MAX_W_G);  -- the worst-case bound, docs/pl/core.md
    JQ_DEPTH_G      : positive := join_for(MAX_W_G);  -- the worst-case bound
    FRAMES_G        : positive := FRAMES_DEFAULT_C;
    DS_RD_REG_G     : boolean  := true;
    ONE_COPY_G      : boolean  := true;  -- one copy of the feature record (bt_core)
    FEAT_COG_G      : boolean := true;
    FEAT_WEIGHTED_G : boolean := true;
    FEAT_OCTAGON_G  : boolean := true;
    FEAT_MOMENTS_G  : boolean := true;
    -- false only for builds below the worst-case bound (tests of the overflow flags)
    SIZE_CHECK_G    : boolean := true;
    MONITOR_G       : boolean := false  -- simulation builds: bt_core's checks on Mon_Hazard
  );
  port (
    Clk            : in  std_logic;
    Rst            : in  std_logic;
    In_FrameValid  : in  std_logic;
    In_LineValid   : in  std_logic;
    In_DataValid   : in  std_logic;
    In_Data        : in  std_logic_vector(23 downto 0);
    In_Keep        : in  std_logic_vector(2 downto 0);
    In_Cycle       : in  unsigned(31 downto 0);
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
    Out_Status     : out frame_status_t;
    Mon_Hazard     : out std_logic_vector(4 downto 0)  -- bt_core's (0 unless MONITOR_G)
  );
end entity;

architecture rtl of bt_core_top is
  signal rst_r : std_logic := '1';
  signal in_framevalid_r : std_logic := '0';
  signal in_linevalid_r : std_logic := '0';
  signal in_datavalid_r : std_logic := '0';
  signal in_data_r : std_logic_vector(23 downto 0) := (others => '0');
  signal in_keep_r : std_logic_vector(2 downto 0) := "111";
  signal in_cycle_r : unsigned(31 downto 0) := (others => '0');
  signal cfg_enable_r : std_logic := '0';
  signal cfg_threshold_r : unsigned(7 downto 0) := (others => '0');
  signal cfg_weightoffs_r : std_logic := '0';
  signal cfg_mincount_r : unsigned(31 downto 0) := (others => '0');
  signal cfg_maxcount_r : unsigned(31 downto 0) := (others => '0');
  signal cfg_roix0_r : unsigned(15 downto 0) := (others => '0');
  signal cfg_roiy0_r : unsigned(15 downto 0) := (others => '0');
  signal cfg_roix1_r : unsigned(15 downto 0) := (others => '0');
  signal cfg_roiy1_r : unsigned(15 downto 0) := (others => '0');
begin
  p_in : process (Clk)
  begin
    if rising_edge(Clk) then
      rst_r <= Rst;
      in_framevalid_r <= In_FrameValid;
      in_linevalid_r <= In_LineValid;
      in_datavalid_r <= In_DataValid;
      in_data_r <= In_Data;
      in_keep_r <= In_Keep;
      in_cycle_r <= In_Cycle;
      cfg_enable_r <= Cfg_Enable;
      cfg_threshold_r <= Cfg_Threshold;
      cfg_weightoffs_r <= Cfg_WeightOffs;
      cfg_mincount_r <= Cfg_MinCount;
      cfg_maxcount_r <= Cfg_MaxCount;
      cfg_roix0_r <= Cfg_RoiX0;
      cfg_roiy0_r <= Cfg_RoiY0;
      cfg_roix1_r <= Cfg_RoiX1;
      cfg_roiy1_r <= Cfg_RoiY1;
    end if;
  end process;

  u_core : entity work.bt_core
    generic map (MAX_W_G => MAX_W_G, MAX_H_G => MAX_H_G, LABELS_G => LABELS_G, JQ_DEPTH_G => JQ_DEPTH_G,
                 FRAMES_G => FRAMES_G, DS_RD_REG_G => DS_RD_REG_G, ONE_COPY_G => ONE_COPY_G,
                 FEAT_COG_G => FEAT_COG_G, FEAT_WEIGHTED_G => FEAT_WEIGHTED_G,
                 FEAT_OCTAGON_G => FEAT_OCTAGON_G, FEAT_MOMENTS_G => FEAT_MOMENTS_G, MONITOR_G => MONITOR_G,
                 SIZE_CHECK_G => SIZE_CHECK_G)
    port map (Clk => Clk, Rst => rst_r, In_FrameValid => in_framevalid_r, In_LineValid => in_linevalid_r,
              In_DataValid => in_datavalid_r, In_Data => in_data_r, In_Keep => in_keep_r, In_Cycle => in_cycle_r,
              Cfg_Enable => cfg_enable_r,
              Cfg_Threshold => cfg_threshold_r, Cfg_WeightOffs => cfg_weightoffs_r, Cfg_MinCount => cfg_mincount_r,
              Cfg_MaxCount => cfg_maxcount_r, Cfg_RoiX0 => cfg_roix0_r, Cfg_RoiY0 => cfg_roiy0_r, Cfg_RoiX1 => cfg_roix1_r,
              Cfg_RoiY1 => cfg_roiy1_r, Out_Valid => Out_Valid, Out_Dropped => Out_Dropped, Out_Feat => Out_Feat,
              Out_FrameDone => Out_FrameDone, Out_Status => Out_Status, Dbg_LL => open, Dbg_Slot => open,
              Dbg_QueueFull => open, Mon_Hazard => Mon_Hazard);
end architecture;
