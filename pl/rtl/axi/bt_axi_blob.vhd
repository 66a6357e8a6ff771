-- SPDX-License-Identifier: MIT
-- bt_axi_blob: the BLOB core as the processor sees it. AXI4-Lite slave (one clock,
-- the PS7 general-purpose port's FCLK), registers of docs/registers.md (addresses
-- from the generated bt_regs_pkg), a result stream between the core and the bus,
-- and two level interrupts. The whole address window is decoded: an address
-- outside the register map (above it, below BASE_ADDR_G, or misaligned) answers
-- SLVERR; writes to read-only registers are ignored with OKAY; byte strobes are
-- honoured on every writable register; a read and a write may complete in the
-- same clock.
-- Result stream: regions wait in the region FIFO, and at every frame-done a
-- frame record goes into a record FIFO of its own, marked with the number of
-- regions pushed before it; the window (result_kind, result[]) shows the record
-- once those regions have been popped, so a reader sees all of frame N's
-- regions, then frame N's record. A full region FIFO drops regions (counted per
-- frame and in total), never a record; a full record FIFO (software more than
-- REC_DEPTH_G frames behind) drops the record and counts it.
-- Sticky bits: an event in the clock of its write-1-to-clear stays set.
-- camera_format.line_width removes the padding pixels of a line's last beat
-- (bt_line_width) before the core.
-- Doc: docs/pl/axi.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;
use work.bt_regs_pkg.all;

entity bt_axi_blob is
  generic (
    MAX_W_G      : positive := 1023;
    MAX_H_G      : positive := 1024;
    LABELS_G     : positive := labels_for(MAX_W_G);  -- the worst-case bound, docs/pl/core.md
    JQ_DEPTH_G   : positive := join_for(MAX_W_G);  -- the worst-case bound
    FIFO_DEPTH_G : positive := 64;    -- regions
    REC_DEPTH_G  : positive := 16;    -- frame records
    ADDR_W_G     : positive := 32;
    BASE_ADDR_G  : natural  := 0;     -- byte address of register 0 on the bus
    -- false only for builds below the worst-case bound (tests of the overflow flags)
    SIZE_CHECK_G    : boolean := true;
    MONITOR_G    : boolean  := false  -- simulation builds: the core's checks on mon_hazard
  );
  port (
    s_axi_aclk    : in  std_logic;
    s_axi_aresetn : in  std_logic;
    s_axi_awaddr  : in  std_logic_vector(ADDR_W_G - 1 downto 0);
    s_axi_awprot  : in  std_logic_vector(2 downto 0);
    s_axi_awvalid : in  std_logic;
    s_axi_awready : out std_logic;
    s_axi_wdata   : in  std_logic_vector(31 downto 0);
    s_axi_wstrb   : in  std_logic_vector(3 downto 0);
    s_axi_wvalid  : in  std_logic;
    s_axi_wready  : out std_logic;
    s_axi_bresp   : out std_logic_vector(1 downto 0);
    s_axi_bvalid  : out std_logic;
    s_axi_bready  : in  std_logic;
    s_axi_araddr  : in  std_logic_vector(ADDR_W_G - 1 downto 0);
    s_axi_arprot  : in  std_logic_vector(2 downto 0);
    s_axi_arvalid : in  std_logic;
    s_axi_arready : out std_logic;
    s_axi_rdata   : out std_logic_vector(31 downto 0);
    s_axi_rresp   : out std_logic_vector(1 downto 0);
    s_axi_rvalid  : out std_logic;
    s_axi_rready  : in  std_logic;
    -- camera stream in the same clock (bt_zed_top crosses it from the camera clock)
    cam_fv        : in  std_logic;
    cam_lv        : in  std_logic;
    cam_dv        : in  std_logic;
    cam_data      : in  std_logic_vector(23 downto 0);
    cam_keep      : in  std_logic_vector(2 downto 0);
    cam_lost      : in  std_logic_vector(31 downto 0) := (others => '0');  -- words the camera FIFO lost
    test_pattern  : out std_logic;  -- control.test_pattern, for the top's stream selector
    irq_region    : out std_logic;
    irq_frame     : out std_logic;
    mon_hazard    : out std_logic_vector(4 downto 0)  -- bt_core's Mon_Hazard (0 unless MONITOR_G)
  );
end entity;

architecture rtl of bt_axi_blob is
  constant RES_W_C : positive := 17 * 64 + 64;  -- a region: features, emission cycle, frame number
  constant REC_WORDS_C : positive := BT_RECORD_CYCLE_DONE_WORD_C + 1;
  constant REC_W_C : positive := 32 * REC_WORDS_C + 16;  -- a frame record and its end mark
  constant MAP_BYTES_C : positive := 4 * BT_REG_COUNT_C;
  subtype word_t is std_logic_vector(31 downto 0);
  type words_t is array (0 to REC_WORDS_C - 1) of word_t;

  signal rst, core_rst : std_logic;
  -- registers
  signal r_control, r_threshold, r_weight, r_min, r_max, r_roi0, r_roi1, r_format : word_t;
  signal st_sticky : std_logic_vector(BT_STATUS_CAM_OVERFLOW_LSB_C downto BT_STATUS_FRAME_DONE_LSB_C) :=
    (others => '0');
  signal irq_frame_st, irq_region_q : std_logic := '0';
  signal cycles, cyc_start, cyc_end, frames, last_regions, dropped, rec_lost : unsigned(31 downto 0) :=
    (others => '0');
  signal frame_drops : unsigned(31 downto 0) := (others => '0');
  signal cam_lost_q : std_logic_vector(31 downto 0) := (others => '0');
  signal soft_rst, pop_region, pop_record : std_logic := '0';
  -- camera after the line-width stage
  signal l_fv, l_lv, l_dv : std_logic;
  signal l_data : std_logic_vector(23 downto 0);
  signal l_keep : std_logic_vector(2 downto 0);
  -- core
  signal o_valid, o_dropped, o_done : std_logic;
  signal o_feat : feat_t;
  signal o_status : frame_status_t;
  -- region FIFO
  signal f_push, f_full, f_valid : std_logic;
  signal f_din, f_dout : std_logic_vector(RES_W_C - 1 downto 0);
  signal f_level : unsigned(15 downto 0);
  signal pushed, popped : unsigned(15 downto 0) := (others => '0');  -- regions, modulo 2^16
  -- record FIFO
  signal q_push, q_full, q_valid : std_logic;
  signal q_din, q_dout : std_logic_vector(REC_W_C - 1 downto 0);
  signal q_level : unsigned(15 downto 0);
  signal rec : words_t;
  -- what the window shows
  signal kind : natural range 0 to 2;
  -- AXI
  signal b_v, r_v : std_logic := '0';
  signal b_resp, r_resp : std_logic_vector(1 downto 0) := "00";
  signal r_data : word_t := (others => '0');
  signal do_write, do_read : std_logic;

  function clamp16(v : std_logic_vector(15 downto 0); m : natural) return std_logic_vector is
  begin
    if to_integer(unsigned(v)) > m then
      return std_logic_vector(to_unsigned(m, 16));
    end if;
    return v;
  end function;

  function strobe(old, new_v : word_t; strb : std_logic_vector(3 downto 0)) return word_t is
    variable r : word_t := old;
  begin
    for i in 0 to 3 loop
      if strb(i) = '1' then
        r(8 * i + 7 downto 8 * i) := new_v(8 * i + 7 downto 8 * i);
      end if;
    end loop;
    return r;
  end function;

  function word_of(f : std_logic_vector; i : natural) return word_t is
    alias fa : std_logic_vector(f'length - 1 downto 0) is f;
  begin
    return fa(32 * i + 31 downto 32 * i);
  end function;

  -- the register offset of a bus address, and whether it is a register of the map
  function offset(a : std_logic_vector(ADDR_W_G - 1 downto 0)) return unsigned is
  begin
    return unsigned(a) - to_unsigned(BASE_ADDR_G, ADDR_W_G);
  end function;

  function mapped(a : std_logic_vector(ADDR_W_G - 1 downto 0)) return boolean is
    constant off : unsigned(ADDR_W_G - 1 downto 0) := offset(a);
  begin
    return off(1 downto 0) = "00" and off < MAP_BYTES_C;
  end function;

  function index(a : std_logic_vector(ADDR_W_G - 1 downto 0)) return natural is
    constant off : unsigned(ADDR_W_G - 1 downto 0) := offset(a);
  begin
    return to_integer(off(bits_for(MAP_BYTES_C) - 1 downto 0));
  end function;
begin
  assert ADDR_W_G >= bits_for(MAP_BYTES_C) and ADDR_W_G <= 32
    report "bt_axi_blob: ADDR_W_G must cover the register map and be at most 32" severity failure;
  assert BASE_ADDR_G mod 2 ** bits_for(MAP_BYTES_C) = 0
    report "bt_axi_blob: BASE_ADDR_G must be aligned to the register map's size" severity failure;
  assert REC_DEPTH_G <= 255 report "bt_axi_blob: REC_DEPTH_G must be at most 255" severity failure;

  rst      <= not s_axi_aresetn;  -- the one inversion of the active-low reset
  core_rst <= rst or soft_rst;

  u_width : entity work.bt_line_width
    port map (Clk => s_axi_aclk, Rst => rst, Cfg_Width => unsigned(r_format(15 downto 0)),
              In_Fv => cam_fv, In_Lv => cam_lv, In_Dv => cam_dv, In_Data => cam_data, In_Keep => cam_keep,
              Out_Fv => l_fv, Out_Lv => l_lv, Out_Dv => l_dv, Out_Data => l_data, Out_Keep => l_keep);

  u_core : entity work.bt_core_top
    generic map (MAX_W_G => MAX_W_G, MAX_H_G => MAX_H_G, LABELS_G => LABELS_G, JQ_DEPTH_G => JQ_DEPTH_G,
                 MONITOR_G => MONITOR_G, SIZE_CHECK_G => SIZE_CHECK_G)
    port map (Clk => s_axi_aclk, Rst => core_rst, In_FrameValid => l_fv, In_LineValid => l_lv,
              In_DataValid => l_dv, In_Data => l_data, In_Keep => l_keep, In_Cycle => cycles,
              Cfg_Enable => r_control(BT_CONTROL_ENABLE_LSB_C),
              Cfg_Threshold => unsigned(r_threshold(7 downto 0)),
              Cfg_WeightOffs => r_weight(BT_WEIGHT_MODE_OFFSET_LSB_C),
              Cfg_MinCount => unsigned(r_min), Cfg_MaxCount => unsigned(r_max),
              Cfg_RoiX0 => unsigned(r_roi0(15 downto 0)), Cfg_RoiY0 => unsigned(r_roi0(31 downto 16)),
              Cfg_RoiX1 => unsigned(r_roi1(15 downto 0)), Cfg_RoiY1 => unsigned(r_roi1(31 downto 16)),
              Out_Valid => o_valid, Out_Dropped => o_dropped, Out_Feat => o_feat, Out_FrameDone => o_done,
              Out_Status => o_status, Mon_Hazard => mon_hazard);

  -- a region and a frame-done never come in the same clock (the merge side carries out one command a clock)
  -- pragma translate_off
  p_check : process (s_axi_aclk)
  begin
    if rising_edge(s_axi_aclk) then
      assert not ((o_valid = '1' or o_dropped = '1') and o_done = '1')
        report "bt_axi_blob: a region and a frame-done in the same clock" severity failure;
    end if;
  end process;
  -- pragma translate_on

  -- region FIFO: 17 features (64 bits each), the emission cycle and the frame number
  f_din  <= std_logic_vector(frames) & std_logic_vector(cycles)
            & std_logic_vector(o_feat.max_xmy) & std_logic_vector(o_feat.min_xmy)
            & std_logic_vector(o_feat.max_xpy) & std_logic_vector(o_feat.min_xpy)
            & std_logic_vector(o_feat.sum_wy) & std_logic_vector(o_feat.sum_wx) & std_logic_vector(o_feat.sum_w)
            & std_logic_vector(o_feat.sum_xy) & std_logic_vector(o_feat.sum_yy) & std_logic_vector(o_feat.sum_xx)
            & std_logic_vector(o_feat.sum_y) & std_logic_vector(o_feat.sum_x)
            & std_logic_vector(o_feat.max_y) & std_logic_vector(o_feat.min_y)
            & std_logic_vector(o_feat.max_x) & std_logic_vector(o_feat.min_x) & std_logic_vector(o_feat.count);
  f_push <= o_valid and not f_full;

  u_regions : entity work.bt_fifo
    generic map (WIDTH_G => RES_W_C, DEPTH_G => FIFO_DEPTH_G)
    port map (Clk => s_axi_aclk, Rst => core_rst, In_Push => f_push, In_Data => f_din, In_Full => f_full,
              Out_Valid => f_valid, Out_Data => f_dout, Out_Pop => pop_region, Level => f_level);

  -- the frame record of the frame that is done in this clock
  rec(BT_RECORD_FRAME_WORD_C) <= std_logic_vector(frames);
  rec(BT_RECORD_FLAGS_WORD_C) <= (31 downto 7 => '0') & flags_pack(o_status.flags);
  rec(BT_RECORD_SIZE_WORD_C) <= std_logic_vector(o_status.info.height) & std_logic_vector(o_status.info.width);
  rec(BT_RECORD_REGIONS_WORD_C) <= std_logic_vector(o_status.regions);
  rec(BT_RECORD_SUPPRESSED_WORD_C) <= std_logic_vector(o_status.dropped);
  rec(BT_RECORD_FIFO_DROPPED_WORD_C) <= std_logic_vector(frame_drops);
  rec(BT_RECORD_PEAK_LABELS_JOIN_WORD_C) <= std_logic_vector(o_status.max_join)
                                             & std_logic_vector(o_status.max_labels);
  rec(BT_RECORD_PEAK_FIN_RR_WORD_C) <= std_logic_vector(o_status.max_rr) & std_logic_vector(o_status.max_fin);
  rec(BT_RECORD_CYCLE_START_WORD_C) <= std_logic_vector(o_status.info.cyc_start);
  rec(BT_RECORD_CYCLE_LAST_WORD_C) <= std_logic_vector(o_status.info.cyc_last);
  rec(BT_RECORD_CYCLE_DONE_WORD_C) <= std_logic_vector(cycles);

  p_rec_pack : process (all)
    variable v : std_logic_vector(REC_W_C - 1 downto 0);
  begin
    v(REC_W_C - 1 downto REC_W_C - 16) := std_logic_vector(pushed);  -- regions before it: its end mark
    for i in 0 to REC_WORDS_C - 1 loop
      v(32 * i + 31 downto 32 * i) := rec(i);
    end loop;
    q_din <= v;
  end process;
  q_push <= o_done;

  u_records : entity work.bt_fifo
    generic map (WIDTH_G => REC_W_C, DEPTH_G => REC_DEPTH_G)
    port map (Clk => s_axi_aclk, Rst => core_rst, In_Push => q_push, In_Data => q_din, In_Full => q_full,
              Out_Valid => q_valid, Out_Data => q_dout, Out_Pop => pop_record, Level => q_level);

  -- the head of the stream: the oldest record once every region before it has been popped
  kind <= BT_RESULT_KIND_FRAME_C when q_valid = '1' and unsigned(q_dout(REC_W_C - 1 downto REC_W_C - 16)) = popped
          else BT_RESULT_KIND_REGION_C when f_valid = '1'
          else BT_RESULT_KIND_NONE_C;

  -- AXI4-Lite: a write completes when address and data have both arrived and no response is pending
  do_write <= s_axi_awvalid and s_axi_wvalid and not b_v;
  -- a read waits while a write is accepted and in the clock after a pop, so it sees the window as
  -- the writes before it left it (a pop takes effect one clock after its write)
  do_read  <= s_axi_arvalid and not r_v and not do_write and not pop_region and not pop_record;
  s_axi_awready <= do_write;
  s_axi_wready  <= do_write;
  s_axi_arready <= do_read;
  s_axi_bvalid  <= b_v;
  s_axi_bresp   <= b_resp;
  s_axi_rvalid  <= r_v;
  s_axi_rresp   <= r_resp;
  s_axi_rdata   <= r_data;

  p_regs : process (s_axi_aclk)
    variable wa, ra : natural;
    variable wd, rd : word_t;
    variable v : word_t;
  begin
    if rising_edge(s_axi_aclk) then
      soft_rst   <= '0';
      pop_region <= '0';
      pop_record <= '0';
      cycles     <= cycles + 1;
      cam_lost_q <= cam_lost;
      if pop_region = '1' then
        popped <= popped + 1;
      end if;
      if f_push = '1' then
        pushed <= pushed + 1;
      end if;

      -- write channel (before the events below: in the clock of a write-1-to-clear an event wins)
      if b_v = '1' and s_axi_bready = '1' then
        b_v <= '0';
      end if;
      if do_write = '1' then
        wa := index(s_axi_awaddr);
        wd := s_axi_wdata;
        if mapped(s_axi_awaddr) then
          if wa = BT_CONTROL_ADDR_C then
            r_control <= strobe(r_control, wd, s_axi_wstrb) and x"0000000F";
          elsif wa = BT_THRESHOLD_ADDR_C then
            r_threshold <= strobe(r_threshold, wd, s_axi_wstrb) and x"000000FF";
          elsif wa = BT_WEIGHT_MODE_ADDR_C then
            r_weight <= strobe(r_weight, wd, s_axi_wstrb) and x"00000001";
          elsif wa = BT_MIN_COUNT_ADDR_C then
            v := strobe(r_min, wd, s_axi_wstrb);
            if unsigned(v) > unsigned(r_max) then v := r_max; end if;  -- clamped to max_count
            r_min <= v;
          elsif wa = BT_MAX_COUNT_ADDR_C then
            v := strobe(r_max, wd, s_axi_wstrb);
            if unsigned(v) < unsigned(r_min) then v := r_min; end if;  -- clamped to min_count
            r_max <= v;
          elsif wa = BT_ROI_START_ADDR_C then
            v := strobe(r_roi0, wd, s_axi_wstrb);
            r_roi0 <= clamp16(v(31 downto 16), MAX_H_G - 1) & clamp16(v(15 downto 0), MAX_W_G - 1);
          elsif wa = BT_ROI_END_ADDR_C then
            v := strobe(r_roi1, wd, s_axi_wstrb);
            r_roi1 <= clamp16(v(31 downto 16), MAX_H_G - 1) & clamp16(v(15 downto 0), MAX_W_G - 1);
          elsif wa = BT_CAMERA_FORMAT_ADDR_C then
            r_format <= strobe(r_format, wd, s_axi_wstrb) and x"0000FFFF";
          elsif wa = BT_COMMAND_ADDR_C then
            if s_axi_wstrb(0) = '1' then
              soft_rst <= wd(BT_COMMAND_SOFT_RESET_LSB_C);
              if wd(BT_COMMAND_POP_LSB_C) = '1' and kind = BT_RESULT_KIND_FRAME_C then
                pop_record <= '1';
              elsif wd(BT_COMMAND_POP_LSB_C) = '1' and kind = BT_RESULT_KIND_REGION_C then
                pop_region <= '1';
              end if;
            end if;
          elsif wa = BT_STATUS_ADDR_C then  -- write 1 to clear the sticky bits
            for i in st_sticky'range loop
              if s_axi_wstrb(i / 8) = '1' and wd(i) = '1' then
                st_sticky(i) <= '0';
              end if;
            end loop;
          elsif wa = BT_IRQ_STATUS_ADDR_C then
            if s_axi_wstrb(0) = '1' and wd(BT_IRQ_STATUS_FRAME_DONE_LSB_C) = '1' then
              irq_frame_st <= '0';
            end if;
          end if;
          b_resp <= "00";
        else
          b_resp <= "10";  -- SLVERR: outside the register map or misaligned
        end if;
        b_v <= '1';
      end if;

      -- events (after the writes, so that they win over a clear in the same clock)
      if o_valid = '1' and f_full = '1' then
        dropped     <= dropped + 1;
        frame_drops <= frame_drops + 1;
      end if;
      if unsigned(cam_lost) /= unsigned(cam_lost_q) then
        st_sticky(BT_STATUS_CAM_OVERFLOW_LSB_C) <= '1';
      end if;
      if o_done = '1' then
        frames       <= frames + 1;
        cyc_start    <= o_status.info.cyc_start;
        cyc_end      <= cycles;
        last_regions <= o_status.regions;
        frame_drops  <= (others => '0');
        irq_frame_st <= '1';
        st_sticky(BT_STATUS_FRAME_DONE_LSB_C) <= '1';
        if o_status.flags.pool_exhausted = '1' then st_sticky(BT_STATUS_POOL_EXHAUSTED_LSB_C) <= '1'; end if;
        if o_status.flags.join_overflow = '1' then st_sticky(BT_STATUS_JOIN_OVERFLOW_LSB_C) <= '1'; end if;
        if o_status.flags.too_large = '1' then st_sticky(BT_STATUS_TOO_LARGE_LSB_C) <= '1'; end if;
        if o_status.flags.truncated = '1' then st_sticky(BT_STATUS_TRUNCATED_LSB_C) <= '1'; end if;
        if o_status.flags.line_length = '1' then st_sticky(BT_STATUS_LINE_LENGTH_LSB_C) <= '1'; end if;
        if o_status.flags.no_lines = '1' then st_sticky(BT_STATUS_NO_LINES_LSB_C) <= '1'; end if;
        if o_status.flags.merged = '1' then st_sticky(BT_STATUS_MERGED_LSB_C) <= '1'; end if;
        if q_full = '1' then
          rec_lost <= rec_lost + 1;
          st_sticky(BT_STATUS_RECORD_LOST_LSB_C) <= '1';
        end if;
      end if;

      -- read channel
      if r_v = '1' and s_axi_rready = '1' then
        r_v <= '0';
      end if;
      if do_read = '1' then
        ra := index(s_axi_araddr);
        rd := (others => '0');
        if not mapped(s_axi_araddr) then
          null;
        elsif ra = BT_ID_ADDR_C then
          rd := BT_ID_RESET_C;
        elsif ra = BT_VERSION_ADDR_C then
          rd := BT_VERSION_RESET_C;
        elsif ra = BT_SIZE_ADDR_C then
          rd := std_logic_vector(to_unsigned(MAX_H_G, 16)) & std_logic_vector(to_unsigned(MAX_W_G, 16));
        elsif ra = BT_CONTROL_ADDR_C then
          rd := r_control;
        elsif ra = BT_THRESHOLD_ADDR_C then
          rd := r_threshold;
        elsif ra = BT_WEIGHT_MODE_ADDR_C then
          rd := r_weight;
        elsif ra = BT_MIN_COUNT_ADDR_C then
          rd := r_min;
        elsif ra = BT_MAX_COUNT_ADDR_C then
          rd := r_max;
        elsif ra = BT_ROI_START_ADDR_C then
          rd := r_roi0;
        elsif ra = BT_ROI_END_ADDR_C then
          rd := r_roi1;
        elsif ra = BT_CAMERA_FORMAT_ADDR_C then
          rd := r_format;
        elsif ra = BT_STATUS_ADDR_C then
          if kind = BT_RESULT_KIND_NONE_C then rd(BT_STATUS_FIFO_EMPTY_LSB_C) := '1'; end if;
          rd(BT_STATUS_FIFO_FULL_LSB_C) := f_full;
          rd(st_sticky'range) := st_sticky;
          rd(BT_STATUS_FIFO_LEVEL_LSB_C + 15 downto BT_STATUS_FIFO_LEVEL_LSB_C) := std_logic_vector(f_level);
        elsif ra = BT_IRQ_STATUS_ADDR_C then
          if kind /= BT_RESULT_KIND_NONE_C then rd(BT_IRQ_STATUS_REGION_AVAILABLE_LSB_C) := '1'; end if;
          rd(BT_IRQ_STATUS_FRAME_DONE_LSB_C) := irq_frame_st;
        elsif ra = BT_CYCLE_COUNTER_ADDR_C then
          rd := std_logic_vector(cycles);
        elsif ra = BT_CYCLE_FRAME_START_ADDR_C then
          rd := std_logic_vector(cyc_start);
        elsif ra = BT_CYCLE_FRAME_END_ADDR_C then
          rd := std_logic_vector(cyc_end);
        elsif ra = BT_FRAME_COUNTER_ADDR_C then
          rd := std_logic_vector(frames);
        elsif ra = BT_LAST_FRAME_REGIONS_ADDR_C then
          rd := std_logic_vector(last_regions);
        elsif ra = BT_FIFO_DROPPED_ADDR_C then
          rd := std_logic_vector(dropped);
        elsif ra = BT_CAM_FIFO_LOST_ADDR_C then
          rd := cam_lost_q;
        elsif ra = BT_RECORDS_LOST_ADDR_C then
          rd := std_logic_vector(rec_lost);
        elsif ra = BT_RESULT_KIND_ADDR_C then
          rd(BT_RESULT_KIND_KIND_LSB_C + 1 downto BT_RESULT_KIND_KIND_LSB_C) := std_logic_vector(to_unsigned(kind, 2));
          rd(BT_RESULT_KIND_RECORDS_WAITING_LSB_C + 7 downto BT_RESULT_KIND_RECORDS_WAITING_LSB_C) :=
            std_logic_vector(q_level(7 downto 0));
          rd(BT_RESULT_KIND_REGIONS_WAITING_LSB_C + 15 downto BT_RESULT_KIND_REGIONS_WAITING_LSB_C) :=
            std_logic_vector(f_level);
        elsif ra >= BT_RESULT_BASE_ADDR_C and ra < BT_RESULT_BASE_ADDR_C + 4 * BT_RESULT_LENGTH_C then
          if kind = BT_RESULT_KIND_REGION_C then
            rd := word_of(f_dout, (ra - BT_RESULT_BASE_ADDR_C) / 4);
          elsif kind = BT_RESULT_KIND_FRAME_C and (ra - BT_RESULT_BASE_ADDR_C) / 4 < REC_WORDS_C then
            rd := word_of(q_dout, (ra - BT_RESULT_BASE_ADDR_C) / 4);
          end if;
        end if;
        r_data <= rd;
        r_resp <= "00" when mapped(s_axi_araddr) else "10";
        r_v    <= '1';
      end if;

      if core_rst = '1' then  -- the result stream restarts with the core
        pushed <= (others => '0');
        popped <= (others => '0');
        frame_drops <= (others => '0');
      end if;
      if rst = '1' then
        r_control   <= BT_CONTROL_RESET_C;
        r_threshold <= BT_THRESHOLD_RESET_C;
        r_weight    <= BT_WEIGHT_MODE_RESET_C;
        r_min       <= BT_MIN_COUNT_RESET_C;
        r_max       <= BT_MAX_COUNT_RESET_C;
        r_roi0      <= BT_ROI_START_RESET_C;
        r_roi1      <= clamp16(BT_ROI_END_RESET_C(31 downto 16), MAX_H_G - 1)
                       & clamp16(BT_ROI_END_RESET_C(15 downto 0), MAX_W_G - 1);
        r_format    <= BT_CAMERA_FORMAT_RESET_C;
        st_sticky   <= (others => '0');
        irq_frame_st <= '0';
        cycles <= (others => '0'); cyc_start <= (others => '0'); cyc_end <= (others => '0');
        frames <= (others => '0'); last_regions <= (others => '0'); dropped <= (others => '0');
        rec_lost <= (others => '0');
        cam_lost_q <= (others => '0');
        b_v <= '0';
        r_v <= '0';
        soft_rst <= '0';
        pop_region <= '0';
        pop_record <= '0';
      end if;
    end if;
  end process;

  -- the interrupt lines leave from registers: irq_region's condition is a compare of the result stream's
  -- state (which could glitch while it changes), so it is registered (a level interrupt one clock late is
  -- harmless; it still falls before a read that follows the last pop can complete); irq_frame is the AND of
  -- two registers of this clock, so that it falls in the clock the acknowledging write's response leaves
  p_irq : process (s_axi_aclk)
  begin
    if rising_edge(s_axi_aclk) then
      irq_region_q <= '0';
      if kind /= BT_RESULT_KIND_NONE_C then
        irq_region_q <= r_control(BT_CONTROL_IRQ_REGION_ENABLE_LSB_C);
      end if;
      if rst = '1' then
        irq_region_q <= '0';
      end if;
    end if;
  end process;

  test_pattern <= r_control(BT_CONTROL_TEST_PATTERN_LSB_C);
  irq_region   <= irq_region_q;
  irq_frame    <= r_control(BT_CONTROL_IRQ_FRAME_ENABLE_LSB_C) and irq_frame_st;
end architecture;
