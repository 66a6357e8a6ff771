-- SPDX-License-Identifier: MIT
-- bt_preproc: pre-processing of the camera stream (thesis 3.4, first-pass modules).
-- Registers the camera signals, tracks frames and lines, thresholds three pixels
-- per clock into the foreground flag F, computes the pixel weights, and applies
-- the 2x1 closing to the connectivity flag C only (pixel values are not changed).
-- The closing of a group needs the first pixel of the next group, so each group
-- is held until the next data beat of its line arrives or the line ends; the
-- stream itself is never paused. It also issues the line-cache reads for the
-- first-pass neighbourhood and detects malformed frames (too large, truncated,
-- unequal line lengths, no line at all), which it reports with the frame-end slot.
-- Doc: docs/pl/core.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_preproc is
  generic (
    MAX_W_G : positive := 1023;
    MAX_H_G : positive := 1024
  );
  port (
    Clk            : in  std_logic;
    Rst            : in  std_logic;
    -- camera: 3 pixels per clock, tap 0 leftmost; Keep marks real pixels on a line's last beat
    In_FrameValid  : in  std_logic;
    In_LineValid   : in  std_logic;
    In_DataValid   : in  std_logic;
    In_Data        : in  std_logic_vector(23 downto 0);
    In_Keep        : in  std_logic_vector(2 downto 0);
    -- configuration, sampled at frame start
    Cfg_Enable     : in  std_logic;
    Cfg_Threshold  : in  unsigned(7 downto 0);
    Cfg_WeightOffs : in  std_logic;
    -- clock counter, for the frame's time stamps
    In_Cycle       : in  unsigned(31 downto 0);
    -- frame start pulse; In_Track says whether the frame can be tracked (status queue has room)
    Out_FrameStart : out std_logic;
    In_Track       : in  std_logic;
    -- line-cache read (address valid this clock, data one clock later with Out_Slot)
    Lc_RdEn        : out std_logic;
    Lc_RdAddr      : out natural range 0 to (MAX_W_G + 2) / 3 - 1;
    -- the address's two sources, for a consumer's compare (timing): with Lc_RdNext the address is
    -- Lc_NextAddr (a register), else 0
    Lc_RdNext      : out std_logic;
    Lc_NextAddr    : out natural range 0 to (MAX_W_G + 2) / 3;
    Lc_Preload     : out std_logic;  -- registered: the data now on the RAM is group 0 of the row above
    Lc_NextValid   : out std_logic;  -- registered: the data belongs to group g+1 of the row above
    Out_Slot       : out slot_t;
    Out_Info       : out frame_info_t   -- with a frame-end slot: what was seen of the frame
  );
end entity;

architecture rtl of bt_preproc is
  constant GMAX_C : positive := (MAX_W_G + 2) / 3;

  type reg_t is record
    fv, lv, dv     : std_logic;                   -- camera signals, registered
    data           : std_logic_vector(23 downto 0);
    keep           : std_logic_vector(2 downto 0);
    fv_q, lv_q     : std_logic;                   -- previous values (edge detection)
    in_frame       : std_logic;
    tracked        : std_logic;
    merged_pending : std_logic;
    thr            : unsigned(7 downto 0);
    offs           : std_logic;
    row            : natural range 0 to 65535;
    row_open       : std_logic;
    row_ok         : std_logic;
    g_cnt          : natural range 0 to GMAX_C;
    px_cnt         : natural range 0 to 65535;
    ref_len        : natural range 0 to 65535;
    have_ref       : std_logic;
    prev_len       : natural range 0 to GMAX_C;
    held           : std_logic;
    held_f         : std_logic_vector(2 downto 0);
    held_w         : w3_t;
    held_g         : natural range 0 to GMAX_C - 1;
    held_g1        : natural range 0 to GMAX_C;  -- held_g + 1 (the next line-cache address, no adder there)
    left_f         : std_logic;
    flags          : frame_flags_t;
    slot           : slot_t;
    info           : frame_info_t;
    cyc_start      : unsigned(31 downto 0);
    cyc_last       : unsigned(31 downto 0);
    lc_preload     : std_logic;
    lc_next_valid  : std_logic;
  end record;

  constant REG_INIT_C : reg_t := (
    fv => '0', lv => '0', dv => '0', data => (others => '0'), keep => "000", fv_q => '0', lv_q => '0',
    in_frame => '0', tracked => '0', merged_pending => '0', thr => (others => '0'), offs => '0',
    row => 0, row_open => '0', row_ok => '0', g_cnt => 0, px_cnt => 0, ref_len => 0, have_ref => '0',
    prev_len => 0, held => '0', held_f => "000", held_w => (others => (others => '0')), held_g => 0, held_g1 => 0,
    left_f => '0', flags => FLAGS_NONE_C, slot => SLOT_NONE_C, info => FRAME_INFO_NONE_C,
    cyc_start => (others => '0'), cyc_last => (others => '0'), lc_preload => '0', lc_next_valid => '0');

  signal r, rin : reg_t := REG_INIT_C;
  signal start_i : std_logic;
  signal rd_en_i : std_logic;
  signal rd_addr_i : natural range 0 to GMAX_C - 1;
  signal rd_next_i : std_logic;
  -- compares of register fields, made one clock ahead on the next values (so they hold for the
  -- register's value in every clock): the line-cache control then starts from flip-flops. Kept
  -- outside the record: GHDL 2.0's synthesis of these fields as record members gave a netlist that
  -- differs from the simulation (docs/synthesis.md)
  signal held_rd_q  : std_logic := '1';  -- r.held_g1 < GMAX_C: the next group is in the line cache
  signal held_nv_q  : std_logic := '0';  -- r.held_g1 < r.prev_len: ... and the row above has it
  signal row_lt_q   : std_logic := '1';  -- r.row < MAX_H_G
begin
  assert MAX_W_G >= 1 and MAX_W_G <= 65535 report "bt_preproc: MAX_W_G must be 1..65535" severity failure;
  assert MAX_H_G >= 1 and MAX_H_G <= 65535 report "bt_preproc: MAX_H_G must be 1..65535" severity failure;

  p_comb : process (all)
    variable v        : reg_t;
    variable lv_now   : std_logic;
    variable fstart, fend, lstart, lend, beat : std_logic;
    variable f        : std_logic_vector(2 downto 0);
    variable w        : w3_t;
    variable px       : unsigned(7 downto 0);
    variable emit     : std_logic;
    variable right_f  : std_logic;
    variable lft, rgt : std_logic;
    variable s        : slot_t;
    variable rd_en    : std_logic;
    variable rd_addr  : natural range 0 to GMAX_C - 1;
    variable nkeep    : natural range 0 to 3;
  begin
    v := r;
    -- stage 0: register the camera
    v.fv := In_FrameValid; v.lv := In_LineValid; v.dv := In_DataValid;
    v.data := In_Data; v.keep := In_Keep;
    v.fv_q := r.fv; v.lv_q := r.fv and r.lv;

    -- stage 1: events of the registered camera signals
    lv_now := r.fv and r.lv;
    fstart := r.fv and not r.fv_q;
    fend   := r.fv_q and not r.fv and r.in_frame;
    lend   := r.lv_q and not lv_now and r.in_frame;
    s      := SLOT_NONE_C;
    emit   := '0';
    right_f := '0';
    rd_en  := '0';
    rd_addr := 0;
    rd_next_i <= '0';
    v.lc_preload := '0';
    v.lc_next_valid := '0';
    start_i <= '0';

    if fstart = '1' and Cfg_Enable = '1' then
      v.in_frame := '1';
      v.tracked  := In_Track;
      v.thr      := Cfg_Threshold;
      v.offs     := Cfg_WeightOffs;
      v.row      := 0;
      v.row_open := '0';
      v.have_ref := '0';
      v.prev_len := 0;
      v.flags    := FLAGS_NONE_C;
      v.flags.merged := r.merged_pending or not In_Track;
      v.cyc_start := In_Cycle;
      v.cyc_last  := In_Cycle;
      if In_Track = '1' then
        v.merged_pending := '0';
      end if;
      start_i    <= '1';
    end if;

    lstart := lv_now and not r.lv_q and v.in_frame;
    beat   := lv_now and r.dv and v.in_frame;

    -- a line (and the group held in it) ends
    if lend = '1' then
      if r.row_ok = '1' then
        s.lend := '1';
        if r.held = '1' then
          emit := '1';
        end if;
        if r.have_ref = '1' and r.px_cnt /= r.ref_len then
          v.flags.line_length := '1';
        end if;
        v.prev_len := r.g_cnt;
      end if;
      if r.have_ref = '0' then
        v.ref_len  := r.px_cnt;
        v.have_ref := '1';
      end if;
      v.row_open := '0';
      if r.row < 65535 then
        v.row := r.row + 1;
      end if;
    end if;

    if fend = '1' then
      s.fend := '1';
      -- frame valid falls inside a line that is shorter than the lines before it
      if r.lv_q = '1' and r.have_ref = '1' and r.px_cnt < r.ref_len then
        v.flags.truncated := '1';
      end if;
      if r.row = 0 and r.row_open = '0' and lend = '0' then
        v.flags.no_lines := '1';
      end if;
      v.in_frame := '0';
      if r.tracked = '0' then
        v.merged_pending := '1';
      end if;
    end if;

    if lstart = '1' then
      v.row_open := '1';
      v.g_cnt    := 0;
      v.px_cnt   := 0;
      v.left_f   := '0';
      v.held     := '0';
      -- v.row is 0 after a frame start in this clock, else r.row (a line end is not in this clock)
      if (fstart = '1' and Cfg_Enable = '1') or row_lt_q = '1' then
        v.row_ok := '1';
        rd_en    := '1';
        rd_addr  := 0;
        v.lc_preload := '1';
        if v.prev_len > 0 then
          v.lc_next_valid := '1';
        end if;
      else
        v.row_ok := '0';
        v.flags.too_large := '1';
      end if;
    end if;

    if beat = '1' then
      v.cyc_last := In_Cycle;
      -- threshold, keep and the maximum width
      nkeep := 0;
      for i in 0 to 2 loop
        px := unsigned(r.data(8 * i + 7 downto 8 * i));
        f(i) := '0';
        if r.keep(i) = '1' then
          nkeep := nkeep + 1;
          -- 3 * g + i >= MAX_W_G, as a compare with a constant (the product became a multiplier)
          if v.g_cnt >= (MAX_W_G - i + 2) / 3 then
            v.flags.too_large := '1';
          elsif px >= v.thr then
            f(i) := '1';
          end if;
        end if;
        if v.offs = '1' then
          w(i) := px - v.thr;
        else
          w(i) := px;
        end if;
      end loop;
      if v.px_cnt <= 65532 then
        v.px_cnt := v.px_cnt + nkeep;
      end if;
      if v.row_ok = '1' then
        if v.g_cnt >= GMAX_C then
          v.flags.too_large := '1';
        else
          if r.held = '1' then
            emit    := '1';
            right_f := f(0);
          end if;
          v.held   := '1';
          v.held_f := f;
          v.held_w := w;
          v.held_g := v.g_cnt;
          v.g_cnt  := v.g_cnt + 1;
          v.held_g1 := v.g_cnt;
        end if;
      end if;
    end if;

    -- emit the held group with the 2x1 closing applied to C
    if emit = '1' then
      s.gvalid := '1';
      s.f := r.held_f;
      s.w := r.held_w;
      s.g := to_unsigned(r.held_g, 16);
      s.y := to_unsigned(r.row, 16);
      for i in 0 to 2 loop
        if i = 0 then lft := r.left_f; else lft := r.held_f(i - 1); end if;
        if i = 2 then rgt := right_f;  else rgt := r.held_f(i + 1); end if;
        s.c(i) := r.held_f(i) or (lft and rgt);
      end loop;
      v.left_f := r.held_f(2);
      if beat = '0' then
        v.held := '0';
      end if;
      if held_rd_q = '1' then
        rd_en   := '1';
        rd_addr := r.held_g1;
        rd_next_i <= '1';
        if held_nv_q = '1' then
          v.lc_next_valid := '1';
        end if;
      end if;
    end if;

    if s.fend = '1' then
      s.tracked := r.tracked;
      s.flags   := v.flags;
      -- the first line's length and the number of lines (both counted past the maximum size)
      -- (a line cut by the end of the frame has its line end in this clock, so it is counted)
      v.info.width  := (others => '0');
      if v.have_ref = '1' then
        v.info.width := to_unsigned(v.ref_len, 16);
      end if;
      v.info.height := to_unsigned(v.row, 16);
      v.info.cyc_start := v.cyc_start;
      v.info.cyc_last  := v.cyc_last;
    end if;
    v.slot := s;

    rd_en_i   <= rd_en;
    rd_addr_i <= rd_addr;
    rin <= v;
  end process;

  p_reg : process (Clk)
  begin
    if rising_edge(Clk) then
      r <= rin;
      held_rd_q <= '1' when rin.held_g1 < GMAX_C else '0';
      held_nv_q <= '1' when rin.held_g1 < rin.prev_len else '0';
      row_lt_q  <= '1' when rin.row < MAX_H_G else '0';
      if Rst = '1' then
        r <= REG_INIT_C;
        held_rd_q <= '1';
        held_nv_q <= '0';
        row_lt_q  <= '1';
      end if;
    end if;
  end process;

  Out_FrameStart <= start_i;
  Lc_RdEn        <= rd_en_i;
  Lc_RdAddr      <= rd_addr_i;
  Lc_RdNext      <= rd_next_i;
  Lc_NextAddr    <= r.held_g1;
  Lc_Preload     <= r.lc_preload;
  Lc_NextValid   <= r.lc_next_valid;
  Out_Slot       <= r.slot;
  Out_Info       <= r.info;
end architecture;
