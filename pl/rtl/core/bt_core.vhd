-- SPDX-License-Identifier: MIT
-- bt_core: single-pass streaming BLOB extraction, three pixels per clock.
-- Camera stream in (frame/line/data valid, 3 x 8-bit pixels, no back-pressure),
-- one finished region per strobe out as soon as it can no longer grow, and a
-- frame-done strobe with the frame's status after its last region.
--   bt_preproc -> bt_first_pass -> bt_calc_features -> bt_join_features
--        (line cache)     | join queue                      | records
--                         v                                 v
--   bt_track_regions -> finished queue -> bt_linked_labels -> bt_merge_deferred -> bt_basic_filter
-- (one feature RAM: the merge side's commands queued for the clocks without a join-side write;
-- ONE_COPY_G = false: the join side's own copy and bt_merge_features)
-- Sizes follow thesis equations 3.25-3.27 by default; the finished and
-- round-robin queues hold every label, so they cannot overflow. A frame whose
-- join queue or label pool ran out carries an overflow flag; no state is left
-- behind for the next frame.
-- Doc: docs/pl/core.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_core is
  generic (
    MAX_W_G    : positive := 1023;
    MAX_H_G    : positive := 1024;
    LABELS_G   : positive := labels_for(MAX_W_G);  -- the worst-case bound (was eq. 3.25), docs/pl/core.md
    JQ_DEPTH_G : positive := join_for(MAX_W_G);  -- the worst-case bound
    FRAMES_G   : positive := FRAMES_DEFAULT_C;  -- frames in flight with their own status (16)
    -- the equivalence unit registers its RAM's words (faster clock, more clocks per operation)
    DS_RD_REG_G : boolean := true;
    -- one copy of the feature record (bt_merge_deferred: the merge side waits for the clocks the
    -- join side does not write) instead of two: 7 RAMB36 fewer at 1024², less headroom at full load
    -- (docs/pl/core.md); false with DS_RD_REG_G = false
    ONE_COPY_G  : boolean := true;
    -- optional feature groups (count and bounding box are always built)
    FEAT_COG_G      : boolean := true;   -- sum_x, sum_y
    FEAT_WEIGHTED_G : boolean := true;   -- sum_w, sum_wx, sum_wy
    FEAT_OCTAGON_G  : boolean := true;   -- min/max of x+y and x-y
    FEAT_MOMENTS_G  : boolean := true;   -- sum_xx, sum_yy, sum_xy
    -- simulation builds of the netlist (Verilator): the simulation-only checks as logic on
    -- Mon_Hazard, which the harness reads every clock; false in the synthesized build
    -- false only for builds below the worst-case bound (tests of the overflow flags)
    SIZE_CHECK_G    : boolean := true;
    MONITOR_G       : boolean := false
  );
  port (
    Clk            : in  std_logic;
    Rst            : in  std_logic;
    In_FrameValid  : in  std_logic;
    In_LineValid   : in  std_logic;
    In_DataValid   : in  std_logic;
    In_Data        : in  std_logic_vector(23 downto 0);  -- pixel x = 3g + i in bits 8i+7..8i
    In_Keep        : in  std_logic_vector(2 downto 0);   -- real pixels of the beat (last beat of a line)
    In_Cycle       : in  unsigned(31 downto 0);          -- clock counter for the frames' time stamps
    Cfg_Enable     : in  std_logic;
    Cfg_Threshold  : in  unsigned(7 downto 0);
    Cfg_WeightOffs : in  std_logic;                      -- '1': w = I - threshold, '0': w = I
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
    -- observation for testbenches (left open in synthesis)
    Dbg_LL         : out ll_debug_t;
    Dbg_Slot       : out slot_t;          -- first-pass output (labels)
    Dbg_QueueFull  : out std_logic;       -- a queue that must never fill did
    -- MONITOR_G (else 0): bit 0 feature-RAM port collision, 1 disjoint-set RAM port collision,
    -- 2 a merge command in the clock of a MERGE's write (ONE_COPY_G: a command with the command
    -- queue full), 3 a merge command's label above LABELS_G,
    -- 4 a queue sized never to fill has filled; each in the clock after the event
    Mon_Hazard     : out std_logic_vector(4 downto 0)
  );
end entity;

architecture rtl of bt_core is
  constant FEATURES_C : feat_enable_t := (cog => FEAT_COG_G, weighted => FEAT_WEIGHTED_G,
                                          octagon => FEAT_OCTAGON_G, moments => FEAT_MOMENTS_G);
  constant WD_C  : feat_widths_t := feat_widths(MAX_W_G, MAX_H_G, FEATURES_C);
  constant FB_C  : positive := feat_bits(WD_C);
  constant LW_C  : positive := bits_for(LABELS_G);
  constant GMAX_C : positive := (MAX_W_G + 2) / 3;

  signal slot1, slot2, slot5, slot6, slot7 : slot_t;
  signal mon : std_logic_vector(3 downto 0);
  signal feat5 : feat_t;
  signal frame_start, track : std_logic;
  signal lc_rden, lc_preload, lc_nextvalid : std_logic;
  signal lc_rdaddr : natural range 0 to GMAX_C - 1;
  signal lc_rdnext : std_logic;
  signal lc_nextaddr : natural range 0 to GMAX_C;
  signal pool_valid, pool_pop : std_logic;
  signal pool_label : label_t;
  signal pool_inuse : unsigned(15 downto 0);
  signal jq_push, jq_valid, jq_pop, jq_full : std_logic;
  signal jq_din, jq_dout : std_logic_vector(31 downto 0);
  signal jq_level : unsigned(15 downto 0);
  signal jq_push_join : std_logic;  -- a join (not a new label's notice) enters the join queue
  signal fq_push, fq_valid, fq_pop, fq_full : std_logic;
  signal fq_label_in : label_t;
  signal fq_dout : std_logic_vector(LW_C - 1 downto 0);
  signal fq_level, rr_level : unsigned(15 downto 0);
  signal fa_we : std_logic;
  signal fa_addr, fb_addr : natural range 0 to LABELS_G;
  signal fa_wr, fa_rd, fb_wr, fb_rd : std_logic_vector(FB_C - 1 downto 0);
  signal fb_we : std_logic;
  signal j_rdaddr : natural range 0 to LABELS_G;
  signal mc_rel, mc_ready, ret_push : std_logic;
  signal mc_rellabel, ret_label : label_t;
  signal ra_addr, rb_addr : natural range 0 to LABELS_G;
  signal ra_we, rb_we : std_logic;
  signal ra_wr, rb_wr : std_logic_vector(FB_C - 1 downto 0);
  signal mc_cmd : mcmd_t;
  signal mc_label : label_t;
  signal m_region, m_frame : std_logic;
  signal m_feat : feat_t;
  signal cfg_push, cfg_full, cfg_valid, st_push, st_full, st_valid, frame_pop : std_logic;
  signal cfg_din, cfg_dout : std_logic_vector(127 downto 0);
  signal st_din, st_dout : std_logic_vector(6 downto 0);
  signal info1, head_info : frame_info_t;
  signal info_push, info_full : std_logic;
  signal info_din, info_dout : std_logic_vector(95 downto 0);
  signal head_cfg, cfg_in : filter_cfg_t;
  signal head_flags : frame_flags_t;
  signal fq_head : label_t;
  signal fq_din : std_logic_vector(LW_C - 1 downto 0);
begin
  assert LABELS_G >= 2 report "bt_core: LABELS_G must be at least 2" severity failure;
  assert JQ_DEPTH_G >= 2 report "bt_core: JQ_DEPTH_G must be at least 2" severity failure;
  -- the worst-case sizes (docs/pl/core.md): a build below them can lose regions on structured
  -- images (flagged in the frame status), so it must say so with SIZE_CHECK_G => false
  assert not SIZE_CHECK_G or LABELS_G >= labels_bound(MAX_W_G)
    report "bt_core: LABELS_G = " & integer'image(LABELS_G) & " is below the worst-case bound "
           & integer'image(labels_bound(MAX_W_G)) & " for MAX_W_G = " & integer'image(MAX_W_G)
           & " (3 * ceil(MAX_W_G / 3)); set SIZE_CHECK_G => false for an undersized build" severity failure;
  assert not SIZE_CHECK_G or JQ_DEPTH_G >= join_bound(MAX_W_G)
    report "bt_core: JQ_DEPTH_G = " & integer'image(JQ_DEPTH_G) & " is below the worst-case bound "
           & integer'image(join_bound(MAX_W_G)) & " for MAX_W_G = " & integer'image(MAX_W_G)
           & " (ceil(MAX_W_G / 3)); set SIZE_CHECK_G => false for an undersized build" severity failure;

  u_preproc : entity work.bt_preproc
    generic map (MAX_W_G => MAX_W_G, MAX_H_G => MAX_H_G)
    port map (Clk => Clk, Rst => Rst, In_FrameValid => In_FrameValid, In_LineValid => In_LineValid,
              In_DataValid => In_DataValid, In_Data => In_Data, In_Keep => In_Keep,
              Cfg_Enable => Cfg_Enable, Cfg_Threshold => Cfg_Threshold, Cfg_WeightOffs => Cfg_WeightOffs,
              In_Cycle => In_Cycle, Out_FrameStart => frame_start, In_Track => track, Lc_RdEn => lc_rden,
              Lc_RdAddr => lc_rdaddr, Lc_RdNext => lc_rdnext, Lc_NextAddr => lc_nextaddr, Lc_Preload => lc_preload,
              Lc_NextValid => lc_nextvalid, Out_Slot => slot1, Out_Info => info1);

  u_first_pass : entity work.bt_first_pass
    generic map (MAX_W_G => MAX_W_G, LABELS_G => LABELS_G, JQ_DEPTH_G => JQ_DEPTH_G)
    port map (Clk => Clk, Rst => Rst, In_Slot => slot1, Lc_RdEn => lc_rden, Lc_RdAddr => lc_rdaddr,
              Lc_RdNext => lc_rdnext, Lc_NextAddr => lc_nextaddr,
              Lc_Preload => lc_preload, Lc_NextValid => lc_nextvalid, Pool_Valid => pool_valid,
              Pool_Label => pool_label, Pool_Pop => pool_pop, Jq_Level => jq_level, Jq_Push => jq_push,
              Jq_Data => jq_din, Out_Slot => slot2);

  u_join_queue : entity work.bt_fifo
    generic map (WIDTH_G => 32, DEPTH_G => JQ_DEPTH_G)
    port map (Clk => Clk, Rst => Rst, In_Push => jq_push, In_Data => jq_din, In_Full => jq_full,
              Out_Valid => jq_valid, Out_Data => jq_dout, Out_Pop => jq_pop, Level => jq_level);

  u_calc : entity work.bt_calc_features
    generic map (MAX_W_G => MAX_W_G, MAX_H_G => MAX_H_G)
    port map (Clk => Clk, Rst => Rst, In_Slot => slot2, Out_Slot => slot5, Out_Feat => feat5);

  u_join_feat : entity work.bt_join_features
    generic map (LABELS_G => LABELS_G, WIDTHS_G => WD_C, ONE_COPY_G => ONE_COPY_G)
    port map (Clk => Clk, Rst => Rst, In_Slot => slot5, In_Feat => feat5, Wr_En => fa_we, Wr_Addr => fa_addr,
              Wr_Data => fa_wr, Rd_Addr => j_rdaddr, Rd_Data => fa_rd,
              Out_Slot => slot7, Out_NextSlot => slot6);

  -- two copies: port A is the join side's (writes only), port B the merge side's; one copy: port A
  -- is the join side's read, port B its write and, in the clocks without one, the merge side's
  u_feature_ram : entity work.bt_ram_tdp
    generic map (WIDTH_G => FB_C, DEPTH_G => LABELS_G + 1, MONITOR_G => MONITOR_G)
    port map (Clk => Clk, A_Addr => ra_addr, A_We => ra_we, A_Wr => ra_wr, A_Rd => fa_rd,
              B_Addr => rb_addr, B_We => rb_we, B_Wr => rb_wr, B_Rd => fb_rd, Hazard => mon(0));

  u_track : entity work.bt_track_regions
    generic map (MAX_H_G => MAX_H_G, LABELS_G => LABELS_G, FRAMES_G => FRAMES_G)
    port map (Clk => Clk, Rst => Rst, In_Slot => slot7, In_NextSlot => slot6, Fin_Push => fq_push,
              Fin_Label => fq_label_in, Rr_Level => rr_level);

  u_finished_queue : entity work.bt_fifo
    generic map (WIDTH_G => LW_C, DEPTH_G => LABELS_G + FRAMES_G)
    port map (Clk => Clk, Rst => Rst, In_Push => fq_push,
              In_Data => fq_din, In_Full => fq_full,
              Out_Valid => fq_valid, Out_Data => fq_dout, Out_Pop => fq_pop, Level => fq_level);

  jq_push_join <= '1' when jq_push = '1' and unsigned(jq_din(15 downto 0)) /= 0 else '0';

  u_linked : entity work.bt_linked_labels
    generic map (LABELS_G => LABELS_G, DS_RD_REG_G => DS_RD_REG_G, MONITOR_G => MONITOR_G,
                 ONE_COPY_G => ONE_COPY_G)
    port map (Clk => Clk, Rst => Rst, Jq_Valid => jq_valid, Jq_Data => jq_dout, Jq_Pop => jq_pop,
              Jq_PushJoin => jq_push_join, Fq_Push => fq_push, Fq_Valid => fq_valid, Fq_Label => fq_head, Fq_Pop => fq_pop,
              Pool_Valid => pool_valid, Pool_Label => pool_label, Pool_Pop => pool_pop, Pool_InUse => pool_inuse,
              Mc_Cmd => mc_cmd, Mc_Label => mc_label, Mc_Rel => mc_rel, Mc_RelLabel => mc_rellabel,
              Mc_Ready => mc_ready, Ret_Push => ret_push, Ret_Label => ret_label,
              Dbg => Dbg_LL, Mon_Hazard => mon(1));

  g_two : if not ONE_COPY_G generate
    u_merge : entity work.bt_merge_features
      generic map (MAX_H_G => MAX_H_G, LABELS_G => LABELS_G, WIDTHS_G => WD_C, MONITOR_G => MONITOR_G)
      port map (Clk => Clk, Rst => Rst, Mc_Cmd => mc_cmd, Mc_Label => mc_label, Ram_Addr => fb_addr,
                Ram_We => fb_we, Ram_Wr => fb_wr, Ram_Rd => fb_rd, Out_Region => m_region, Out_Frame => m_frame,
                Out_Feat => m_feat, Mon_Hazard => mon(3 downto 2));
    ra_addr <= fa_addr; ra_we <= fa_we; ra_wr <= fa_wr;
    rb_addr <= fb_addr; rb_we <= fb_we; rb_wr <= fb_wr;
    mc_ready <= '1'; ret_push <= '0'; ret_label <= (others => '0');
  else generate
    u_merge : entity work.bt_merge_deferred
      generic map (MAX_H_G => MAX_H_G, LABELS_G => LABELS_G, WIDTHS_G => WD_C,
                   DEPTH_G => cmdq_depth(MAX_W_G), MONITOR_G => MONITOR_G)
      port map (Clk => Clk, Rst => Rst, Mc_Cmd => mc_cmd, Mc_Label => mc_label, Mc_Rel => mc_rel,
                Mc_RelLabel => mc_rellabel, Mc_Ready => mc_ready, Ret_Push => ret_push, Ret_Label => ret_label,
                Pool_Pop => pool_pop, Pool_Label => pool_label,
                J_WrEn => fa_we, J_WrAddr => fa_addr, J_WrData => fa_wr,
                B_Addr => rb_addr, B_We => rb_we, B_Wr => rb_wr, B_Rd => fb_rd,
                Out_Region => m_region, Out_Frame => m_frame, Out_Feat => m_feat, Mon_Hazard => mon(3 downto 2));
    ra_addr <= j_rdaddr; ra_we <= '0'; ra_wr <= (others => '0');
  end generate;

  -- per-frame queues: the filter configuration (from frame start) and the status flags (from frame end)
  track    <= not cfg_full;
  cfg_push <= frame_start and not cfg_full;
  cfg_in.min_count <= Cfg_MinCount;
  cfg_in.max_count <= Cfg_MaxCount;
  cfg_in.x0 <= Cfg_RoiX0;
  cfg_in.y0 <= Cfg_RoiY0;
  cfg_in.x1 <= Cfg_RoiX1;
  cfg_in.y1 <= Cfg_RoiY1;
  cfg_din  <= cfg_pack(cfg_in);
  st_push  <= slot7.fend and slot7.tracked;
  st_din   <= flags_pack(slot7.flags);

  u_cfg_queue : entity work.bt_fifo
    generic map (WIDTH_G => 128, DEPTH_G => FRAMES_G)
    port map (Clk => Clk, Rst => Rst, In_Push => cfg_push, In_Data => cfg_din, In_Full => cfg_full,
              Out_Valid => cfg_valid, Out_Data => cfg_dout, Out_Pop => frame_pop, Level => open);

  u_status_queue : entity work.bt_fifo
    generic map (WIDTH_G => 7, DEPTH_G => FRAMES_G)
    port map (Clk => Clk, Rst => Rst, In_Push => st_push, In_Data => st_din, In_Full => st_full,
              Out_Valid => st_valid, Out_Data => st_dout, Out_Pop => frame_pop, Level => open);

  -- what the pre-processing saw of each tracked frame (same frames as the status queue, pushed earlier)
  info_push <= slot1.fend and slot1.tracked;
  info_din  <= info_pack(info1);

  u_info_queue : entity work.bt_fifo
    generic map (WIDTH_G => 96, DEPTH_G => FRAMES_G)
    port map (Clk => Clk, Rst => Rst, In_Push => info_push, In_Data => info_din, In_Full => info_full,
              Out_Valid => open, Out_Data => info_dout, Out_Pop => frame_pop, Level => open);

  head_cfg   <= cfg_unpack(cfg_dout);
  head_info  <= info_unpack(info_dout);
  head_flags <= flags_unpack(st_dout);
  fq_head    <= resize(unsigned(fq_dout), 16);
  fq_din     <= std_logic_vector(fq_label_in(LW_C - 1 downto 0));

  u_filter : entity work.bt_basic_filter
    port map (Clk => Clk, Rst => Rst, In_Region => m_region, In_Frame => m_frame, In_Feat => m_feat,
              Frame_Cfg => head_cfg, Frame_Flags => head_flags, Frame_Info => head_info,
              Frame_Pop => frame_pop,
              Lvl_Join => jq_level, Lvl_Fin => fq_level, Lvl_Rr => rr_level, Lvl_Labels => pool_inuse,
              Out_Valid => Out_Valid, Out_Dropped => Out_Dropped, Out_Feat => Out_Feat,
              Out_FrameDone => Out_FrameDone, Out_Status => Out_Status);

  Dbg_Slot      <= slot2;
  Dbg_QueueFull <= (fq_full and fq_push) or (st_full and st_push) or (info_full and info_push);

  g_monitor : if MONITOR_G generate
    p_monitor : process (Clk)
    begin
      if rising_edge(Clk) then
        Mon_Hazard(4) <= (fq_full and fq_push) or (st_full and st_push) or (info_full and info_push);
      end if;
    end process;
    Mon_Hazard(3 downto 0) <= mon;
  else generate
    Mon_Hazard <= (others => '0');
  end generate;
end architecture;
