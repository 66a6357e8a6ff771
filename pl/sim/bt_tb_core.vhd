-- SPDX-License-Identifier: MIT
-- bt_tb_core: testbench of bt_core.
--  * virtual camera (thesis table 3.3): streams the frames named in LIST_FILE
--    back to back with the configured blanking, data-valid delay, data-valid
--    skipping and random stalls; list lines are
--      frame PATH | trunc PATH ROWS BEATS | ragged PATH | empty
--  * region and frame-status writer (OUT_FILE), optional first-pass label map
--  * checkers of the core's invariants (shared/design/core-invariants.md):
--    label conservation, well-formed disjoint set, feature conservation per
--    frame, emission after the row below a region and before its frame's end,
--    queues that must never fill, and coverage of the equivalence states.
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use ieee.math_real.all;
use std.textio.all;
use work.bt_core_pkg.all;
use work.bt_sim_pkg.all;

entity bt_tb_core is
  generic (
    LIST_FILE      : string := "frames.lst";
    OUT_FILE       : string := "regions.out";
    LABELMAP_FILE  : string := "";
    MAX_W          : positive := 255;
    MAX_H          : positive := 256;
    LABELS         : positive := 128;
    JQ_DEPTH       : positive := 32;
    DS_RD_REG      : natural := 1;   -- bt_core's DS_RD_REG_G
    ONE_COPY       : natural := 1;   -- bt_core's ONE_COPY_G
    SIZE_CHECK     : natural := 1;   -- bt_core's SIZE_CHECK_G (0: a build below the worst-case bound)
    THRESHOLD      : natural := 128;
    WEIGHT_OFFS    : natural := 0;
    MIN_COUNT      : natural := 1;
    MAX_COUNT      : natural := 2147483647;
    ROI_X0         : natural := 0;
    ROI_Y0         : natural := 0;
    ROI_X1         : natural := 65535;
    ROI_Y1         : natural := 65535;
    HBLANK         : positive := 1;
    VBLANK         : positive := 1;
    DV_DELAY       : natural := 0;
    DV_SKIP        : natural := 0;
    FV_PAD         : natural := 0;
    STALL_PERMILLE : natural := 0;
    SEED           : positive := 1;
    CLK_PERIOD_NS  : positive := 10;  -- pixel clock period
    REPEAT         : positive := 1;   -- stream the list this many times, back to back
    CHECK_INV      : natural := 1;
    FEAT_COG       : natural := 1;   -- feature groups of the core (1 = built)
    FEAT_WEIGHTED  : natural := 1;
    FEAT_OCTAGON   : natural := 1;
    FEAT_MOMENTS   : natural := 1;
    TIMEOUT        : positive := 4000000
  );
end entity;

architecture sim of bt_tb_core is
  constant FIFO_N : positive := 16;   -- frames remembered by the checkers
  constant WD_C   : feat_widths_t := feat_widths(MAX_W, MAX_H, FEAT_ALL_C);

  signal clk : std_logic := '0';
  signal rst : std_logic := '1';
  signal fv, lv, dv : std_logic := '0';
  signal data : std_logic_vector(23 downto 0) := (others => '0');
  signal keep : std_logic_vector(2 downto 0) := "111";
  signal o_valid, o_dropped, o_done : std_logic;
  signal o_feat : feat_t;
  signal o_status : frame_status_t;
  signal dbg : ll_debug_t;
  signal dbg_slot : slot_t;
  signal dbg_full : std_logic;
  signal cycle : natural := 0;
  signal offs : std_logic := '0';
  signal dbg_state : natural;  -- for waveforms

  -- what the camera sent, per frame (index mod FIFO_N)
  type sums_t is array (0 to 12) of unsigned(63 downto 0);  -- count, sums x..wy, then maxx, minx, maxy, miny
  type rsums_t is array (0 to 12) of real;                   -- the same, exact while below 2^53
  type sums_arr_t is array (0 to FIFO_N - 1) of rsums_t;
  type int_arr_t is array (0 to FIFO_N - 1) of integer;
  type row_end_t is array (0 to FIFO_N - 1, 0 to MAX_H + 1) of integer;
  signal exp_sums : sums_arr_t;
  signal rows_done, frame_ended, last_beat, end_cycle, start_cycle : int_arr_t := (others => -1);
  signal row_end : row_end_t := (others => (others => -1));
  signal frames_sent : natural := 0;
  signal camera_done : boolean := false;
  signal frames_total : natural := 0;
  signal done_count : natural := 0;
  signal frames_started : natural := 0;
begin
  clk <= not clk after (CLK_PERIOD_NS * 1 ns) / 2;
  offs <= '1' when WEIGHT_OFFS /= 0 else '0';
  dbg_state <= ll_state_t'pos(dbg.state);

  u_dut : entity work.bt_core
    generic map (MAX_W_G => MAX_W, MAX_H_G => MAX_H, LABELS_G => LABELS, JQ_DEPTH_G => JQ_DEPTH,
                 DS_RD_REG_G => DS_RD_REG /= 0, ONE_COPY_G => ONE_COPY /= 0, FEAT_COG_G => FEAT_COG /= 0, FEAT_WEIGHTED_G => FEAT_WEIGHTED /= 0,
                 FEAT_OCTAGON_G => FEAT_OCTAGON /= 0, FEAT_MOMENTS_G => FEAT_MOMENTS /= 0,
                 SIZE_CHECK_G => SIZE_CHECK /= 0)
    port map (Clk => clk, Rst => rst, In_FrameValid => fv, In_LineValid => lv, In_DataValid => dv,
              In_Data => data, In_Keep => keep, In_Cycle => to_unsigned(cycle, 32), Cfg_Enable => '1', Cfg_Threshold => to_unsigned(THRESHOLD, 8),
              Cfg_WeightOffs => offs,
              Cfg_MinCount => to_unsigned(MIN_COUNT, 32), Cfg_MaxCount => to_unsigned(MAX_COUNT, 32),
              Cfg_RoiX0 => to_unsigned(ROI_X0, 16), Cfg_RoiY0 => to_unsigned(ROI_Y0, 16),
              Cfg_RoiX1 => to_unsigned(ROI_X1, 16), Cfg_RoiY1 => to_unsigned(ROI_Y1, 16),
              Out_Valid => o_valid, Out_Dropped => o_dropped, Out_Feat => o_feat, Out_FrameDone => o_done,
              Out_Status => o_status, Dbg_LL => dbg, Dbg_Slot => dbg_slot, Dbg_QueueFull => dbg_full);

  p_cycle : process (clk)
  begin
    if rising_edge(clk) then
      cycle <= cycle + 1;
    end if;
  end process;

  ---------------------------------------------------------------------------- camera
  p_camera : process
    file lst : text;
    variable l : line;
    variable cmd : string(1 to 8);
    variable path : line;
    variable st : file_open_status;
    variable img : image_t;
    variable rows_lim, beats_lim : integer;
    variable ragged : boolean;
    variable s1, s2 : positive := SEED;
    variable rnd : real;
    variable k, nf : natural := 0;
    variable sums : rsums_t;
    variable ch : character;
    variable good : boolean;
    variable px, w, nbeats, y_lim : natural;
    variable xr, yr, wr : real;

    procedure tick is
    begin
      wait until rising_edge(clk);
    end procedure;

    procedure read_word(ln : inout line; word : out line) is
      variable c : character;
      variable ok : boolean;
      variable buf : line;
    begin
      -- skip blanks
      loop
        exit when ln'length = 0;
        exit when ln(ln'left) /= ' ';
        read(ln, c, ok);
      end loop;
      buf := new string'("");
      while ln'length > 0 and ln(ln'left) /= ' ' loop
        read(ln, c, ok);
        write(buf, c);
      end loop;
      word := buf;
    end procedure;
  begin
    -- count frames first
    file_open(st, lst, LIST_FILE, read_mode);
    assert st = open_ok report "bt_tb_core: cannot open " & LIST_FILE severity failure;
    nf := 0;
    while not endfile(lst) loop
      readline(lst, l);
      if l'length > 0 then nf := nf + 1; end if;
    end loop;
    file_close(lst);
    frames_total <= nf * REPEAT;

    rst <= '1';
    for i in 0 to 9 loop tick; end loop;
    rst <= '0';
    for i in 0 to 4 loop tick; end loop;

    k := 0;
    for rep in 1 to REPEAT loop
    file_open(st, lst, LIST_FILE, read_mode);
    while not endfile(lst) loop
      readline(lst, l);
      next when l'length = 0;
      read_word(l, path);
      ragged := path.all = "ragged";
      rows_lim := -1;
      beats_lim := -1;
      sums := (others => 0.0);
      sums(10) := 1.0e9; sums(12) := 1.0e9;  -- min x, min y start high
      if path.all = "empty" then
        fv <= '1';
        start_cycle(k mod FIFO_N) <= cycle;
        frames_started <= k + 1;
        tick; tick; tick;
        fv <= '0';
        exp_sums(k mod FIFO_N) <= sums;
        rows_done(k mod FIFO_N) <= 0;
        last_beat(k mod FIFO_N) <= cycle;
        frame_ended(k mod FIFO_N) <= 1;
        end_cycle(k mod FIFO_N) <= cycle;
      else
        if path.all = "trunc" then
          read_word(l, path);
          read(l, rows_lim);
          read(l, beats_lim);
        elsif path.all = "frame" or ragged then
          read_word(l, path);
        end if;
        load_image(path.all, img);
        start_cycle(k mod FIFO_N) <= cycle;
        frames_started <= k + 1;
        rows_done(k mod FIFO_N) <= 0;
        frame_ended(k mod FIFO_N) <= 0;
        fv <= '1';
        for i in 1 to FV_PAD loop tick; end loop;
        y_lim := img.height;
        if rows_lim >= 0 then y_lim := rows_lim + 1; end if;
        for y in 0 to y_lim - 1 loop
          lv <= '1';
          dv <= '0';
          for i in 1 to DV_DELAY loop tick; end loop;
          nbeats := (img.width + 2) / 3;
          if ragged and y mod 2 = 1 and nbeats > 1 then nbeats := nbeats - 1; end if;
          if rows_lim >= 0 and y = rows_lim then nbeats := beats_lim; end if;
          for b in 0 to nbeats - 1 loop
            -- random stalls
            loop
              uniform(s1, s2, rnd);
              exit when rnd * 1000.0 >= real(STALL_PERMILLE);
              dv <= '0';
              tick;
            end loop;
            dv <= '1';
            for i in 0 to 2 loop
              if 3 * b + i < img.width then
                px := img.px(y * img.width + 3 * b + i);
                keep(i) <= '1';
                data(8 * i + 7 downto 8 * i) <= std_logic_vector(to_unsigned(px, 8));
                if px >= THRESHOLD and 3 * b + i < MAX_W and y < MAX_H then
                  if WEIGHT_OFFS /= 0 then w := px - THRESHOLD; else w := px; end if;
                  xr := real(3 * b + i);
                  yr := real(y);
                  wr := real(w);
                  sums(0) := sums(0) + 1.0;
                  sums(1) := sums(1) + xr;
                  sums(2) := sums(2) + yr;
                  sums(3) := sums(3) + xr * xr;
                  sums(4) := sums(4) + yr * yr;
                  sums(5) := sums(5) + xr * yr;
                  sums(6) := sums(6) + wr;
                  sums(7) := sums(7) + xr * wr;
                  sums(8) := sums(8) + yr * wr;
                  sums(9) := realmax(sums(9), xr);
                  sums(10) := realmin(sums(10), xr);
                  sums(11) := realmax(sums(11), yr);
                  sums(12) := realmin(sums(12), yr);
                end if;
              else
                keep(i) <= '0';
                data(8 * i + 7 downto 8 * i) <= x"EE";  -- padding
              end if;
            end loop;
            last_beat(k mod FIFO_N) <= cycle;
            tick;
            if DV_SKIP /= 0 then
              dv <= '0';
              tick;
            end if;
          end loop;
          dv <= '0';
          keep <= "111";
          exit when rows_lim >= 0 and y = rows_lim;  -- truncated: frame valid drops inside the line
          lv <= '0';
          if y <= MAX_H + 1 then row_end(k mod FIFO_N, y) <= cycle; end if;
          rows_done(k mod FIFO_N) <= y + 1;
          if y < y_lim - 1 then
            for i in 1 to HBLANK loop tick; end loop;
          end if;
        end loop;
        if FV_PAD > 0 then
          for i in 1 to FV_PAD loop tick; end loop;
        end if;
        lv <= '0';
        fv <= '0';
        exp_sums(k mod FIFO_N) <= sums;
        frame_ended(k mod FIFO_N) <= 1;
        end_cycle(k mod FIFO_N) <= cycle;
        deallocate(img.px);
      end if;
      tick;
      for i in 2 to VBLANK loop tick; end loop;
      k := k + 1;
      frames_sent <= k;
    end loop;
    file_close(lst);
    end loop;
    camera_done <= true;
    wait;
  end process;

  ---------------------------------------------------------------------------- outputs
  p_monitor : process (clk)
    file f : text;
    variable opened : boolean := false;
    variable l : line;
    variable k : natural := 0;
    variable acc : sums_t;
    variable slot : natural;
    variable ymax : integer;
    variable lat : integer;
    variable flags_v : std_logic_vector(6 downto 0);
    variable last_done_cycle : integer := 0;
    procedure reset_acc is
    begin
      acc := (others => (others => '0'));
      acc(10) := (others => '1'); acc(12) := (others => '1');
    end procedure;
  begin
    if rising_edge(clk) then
      if not opened then
        file_open(f, OUT_FILE, write_mode);
        opened := true;
        reset_acc;
      end if;
      slot := k mod FIFO_N;
      if o_valid = '1' or o_dropped = '1' then
        assert k < frames_started
          report "bt_tb_core: region output before its frame started" severity failure;
        ymax := to_integer(o_feat.max_y);
        -- a region can only be known finished once the row below its last row has passed
        assert frame_ended(slot) = 1 or rows_done(slot) >= ymax + 2
          report "bt_tb_core: region emitted before the row below its last row (y=" & integer'image(ymax) & ")"
          severity failure;
        if ymax + 1 < MAX_H + 1 and row_end(slot, ymax + 1) >= 0 and rows_done(slot) >= ymax + 2 then
          lat := cycle - row_end(slot, ymax + 1);
        else
          lat := cycle - end_cycle(slot);
        end if;
        acc(0) := acc(0) + o_feat.count;
        acc(1) := acc(1) + o_feat.sum_x;
        acc(2) := acc(2) + o_feat.sum_y;
        acc(3) := acc(3) + o_feat.sum_xx;
        acc(4) := acc(4) + o_feat.sum_yy;
        acc(5) := acc(5) + o_feat.sum_xy;
        acc(6) := acc(6) + o_feat.sum_w;
        acc(7) := acc(7) + o_feat.sum_wx;
        acc(8) := acc(8) + o_feat.sum_wy;
        if o_feat.max_x > acc(9) then acc(9) := o_feat.max_x; end if;
        if o_feat.min_x < acc(10) then acc(10) := o_feat.min_x; end if;
        if o_feat.max_y > acc(11) then acc(11) := o_feat.max_y; end if;
        if o_feat.min_y < acc(12) then acc(12) := o_feat.min_y; end if;
        if o_valid = '1' then
          write(l, string'("R "));
        else
          write(l, string'("X "));
        end if;
        write(l, integer'image(k) & " " & integer'image(lat));
        write(l, " " & hex(o_feat.count) & " " & hex(o_feat.min_x) & " " & hex(o_feat.max_x) & " " & hex(o_feat.min_y)
                 & " " & hex(o_feat.max_y) & " " & hex(o_feat.sum_x) & " " & hex(o_feat.sum_y) & " " & hex(o_feat.sum_xx)
                 & " " & hex(o_feat.sum_yy) & " " & hex(o_feat.sum_xy) & " " & hex(o_feat.sum_w) & " " & hex(o_feat.sum_wx)
                 & " " & hex(o_feat.sum_wy) & " " & hex(o_feat.min_xpy) & " " & hex(o_feat.max_xpy)
                 & " " & hex(o_feat.min_xmy) & " " & hex(o_feat.max_xmy));
        writeline(f, l);
      end if;
      if o_done = '1' then
        assert k < frames_started and frame_ended(slot) = 1
          report "bt_tb_core: frame-done strobe before its frame ended" severity failure;
        flags_v := flags_pack(o_status.flags);
        -- features are conserved over a frame without overflow
        if flags_any_overflow(o_status.flags) = '0' and o_status.flags.too_large = '0' then
          for i in 0 to 12 loop
            assert u2r(acc(i)) = exp_sums(slot)(i) or (i >= 9 and exp_sums(slot)(0) = 0.0)
                   or ((i = 1 or i = 2) and FEAT_COG = 0) or ((i >= 3 and i <= 5) and FEAT_MOMENTS = 0)
                   or ((i >= 6 and i <= 8) and FEAT_WEIGHTED = 0)
              report "bt_tb_core: frame " & integer'image(k) & " feature sum " & integer'image(i)
                     & " over its regions is " & hex(acc(i)) & ", over its foreground " & real'image(exp_sums(slot)(i))
              severity failure;
          end loop;
        end if;
        write(l, "D " & integer'image(k) & " " & integer'image(cycle - last_beat(slot)) & " "
                 & integer'image(to_integer(o_status.regions)) & " " & integer'image(to_integer(o_status.dropped))
                 & " " & integer'image(to_integer(unsigned(flags_v))) & " " & integer'image(to_integer(o_status.max_join))
                 & " " & integer'image(to_integer(o_status.max_fin)) & " " & integer'image(to_integer(o_status.max_rr))
                 & " " & integer'image(to_integer(o_status.max_labels)) & " "
                 & integer'image(end_cycle(slot) - start_cycle(slot))
                 & " " & integer'image(to_integer(o_status.info.width))
                 & " " & integer'image(to_integer(o_status.info.height))
                 & " " & integer'image(to_integer(o_status.info.cyc_start))
                 & " " & integer'image(to_integer(o_status.info.cyc_last)) & " " & integer'image(cycle));
        writeline(f, l);
        k := k + 1;
        done_count <= k;
        reset_acc;
      end if;
      assert dbg_full = '0' report "bt_tb_core: a queue sized never to fill has filled" severity failure;
    end if;
  end process;

  ---------------------------------------------------------------------------- label map
  g_map : if LABELMAP_FILE /= "" generate
    p_map : process (clk)
      file f : text;
      variable opened : boolean := false;
      variable l : line;
    begin
      if rising_edge(clk) then
        if not opened then
          file_open(f, LABELMAP_FILE, write_mode);
          opened := true;
        end if;
        if dbg_slot.gvalid = '1' then
          write(l, integer'image(to_integer(dbg_slot.y)) & " " & integer'image(to_integer(dbg_slot.g)) & " "
                   & integer'image(to_integer(dbg_slot.lab)) & " " & to_string(dbg_slot.c));
          writeline(f, l);
        end if;
      end if;
    end process;
  end generate;

  ---------------------------------------------------------------------------- invariants
  p_invariants : process (clk)
    type lab_arr_t is array (0 to LABELS) of natural;
    type bit_arr_t is array (0 to LABELS) of boolean;
    variable nxt, prv, mst : lab_arr_t := (others => 0);
    variable fin : bit_arr_t := (others => false);
    variable in_use, in_ds : bit_arr_t := (others => false);
    type touch_t is array (0 to 2 * LABELS + 8) of natural;
    variable touch_list : touch_t;
    variable n_touched : natural range 0 to 2 * LABELS + 8 := 0;
    variable full_due  : boolean := false;
    variable alloc_frame : lab_arr_t := (others => 0);
    variable fends_s2 : natural := 0;
    type cov_t is array (ll_state_t) of natural;
    variable cov : cov_t := (others => 0);
    variable prev_state : ll_state_t := STARTUP_S;
    variable n_use : natural := 0;
    file fcov : text;
    variable l : line;
    variable finished_sim : boolean := false;
    variable seen_reset : boolean := false;

    procedure check_elem(e : natural; ctx : string) is
      variable m : natural;
    begin
      if e = 0 or not in_ds(e) then return; end if;
      assert in_use(e) report "bt_tb_core: label " & integer'image(e) & " is in the disjoint set but free (" & ctx & ")"
        severity failure;
      m := mst(e);
      assert m /= 0 and in_ds(m) report "bt_tb_core: label " & integer'image(e) & " has master "
        & integer'image(m) & " outside the set (" & ctx & ")" severity failure;
      if m = e then
        -- a master's previous field: 0, or its accumulator (a finished label out of every list, in use,
        -- beside a master that is not finished)
        assert prv(e) = 0 or (in_use(prv(e)) and not in_ds(prv(e)) and not fin(e))
          report "bt_tb_core: master " & integer'image(e) & " has a bad accumulator " & integer'image(prv(e))
                 & " (" & ctx & ")" severity failure;
      elsif prv(e) = 0 then
        assert false report "bt_tb_core: first element " & integer'image(e) & " is not its own master (" & ctx & ")"
          severity failure;
      else
        assert in_ds(prv(e)) and nxt(prv(e)) = e and mst(prv(e)) = m
          report "bt_tb_core: broken previous link at " & integer'image(e) & " (" & ctx & ")" severity failure;
      end if;
      if nxt(e) /= 0 then
        assert in_ds(nxt(e)) and prv(nxt(e)) = e and mst(nxt(e)) = m
          report "bt_tb_core: broken next link at " & integer'image(e) & " (" & ctx & ")" severity failure;
      end if;
      assert not fin(e) or m = e
        report "bt_tb_core: finished flag on child " & integer'image(e) & " (" & ctx & ")" severity failure;
      assert not (fin(e) and m = e and nxt(e) = 0)
        report "bt_tb_core: finished master " & integer'image(e) & " alone in its subset (" & ctx & ")" severity failure;
    end procedure;

    procedure full_check(ctx : string) is
      variable e, n : natural;
    begin
      for i in 1 to LABELS loop
        check_elem(i, ctx);
        if in_ds(i) and mst(i) = i then
          -- walk the list: acyclic and bounded
          e := i; n := 0;
          while e /= 0 loop
            n := n + 1;
            assert n <= LABELS report "bt_tb_core: cyclic list from master " & integer'image(i) severity failure;
            e := nxt(e);
          end loop;
        end if;
      end loop;
    end procedure;
  begin
    if rising_edge(clk) and CHECK_INV /= 0 and rst = '0' then
      if dbg.state /= prev_state or dbg.state = UPDATE_MASTERS_S or not seen_reset then
        cov(dbg.state) := cov(dbg.state) + 1;  -- state entries (each updateMasters step counts)
      end if;
      seen_reset := true;
      prev_state := dbg.state;
      if dbg_slot.gvalid = '1' or dbg_slot.fend = '1' then
        if dbg_slot.fend = '1' then fends_s2 := fends_s2 + 1; end if;
      end if;
      -- label conservation
      if dbg.alloc = '1' then
        assert not in_use(to_integer(dbg.alloc_lab))
          report "bt_tb_core: label " & integer'image(to_integer(dbg.alloc_lab)) & " taken from the pool while in use"
          severity failure;
        in_use(to_integer(dbg.alloc_lab)) := true;
        alloc_frame(to_integer(dbg.alloc_lab)) := fends_s2;
        n_use := n_use + 1;
      end if;
      if dbg.rel = '1' then
        assert in_use(to_integer(dbg.rel_lab))
          report "bt_tb_core: free label " & integer'image(to_integer(dbg.rel_lab)) & " returned to the pool again"
          severity failure;
        in_use(to_integer(dbg.rel_lab)) := false;
        in_ds(to_integer(dbg.rel_lab)) := false;
        n_use := n_use - 1;
      end if;
      -- shadow of the disjoint set
      if dbg.a_we = '1' then
        nxt(to_integer(dbg.a_addr)) := to_integer(dbg.a_nxt);
        prv(to_integer(dbg.a_addr)) := to_integer(dbg.a_prv);
        mst(to_integer(dbg.a_addr)) := to_integer(dbg.a_mst);
        fin(to_integer(dbg.a_addr)) := dbg.a_fin = '1';
        if to_integer(dbg.a_mst) = to_integer(dbg.a_addr) and dbg.a_prv = 0 and dbg.a_nxt = 0 and dbg.a_fin = '0' then
          in_ds(to_integer(dbg.a_addr)) := true;  -- a new subset
        end if;
        if to_integer(dbg.a_mst) = to_integer(dbg.a_addr) and dbg.a_prv /= 0 then
          in_ds(to_integer(dbg.a_prv)) := false;  -- the master's accumulator has left the lists
        end if;
        touch_list(n_touched) := to_integer(dbg.a_addr);
        n_touched := n_touched + 1;
      end if;
      if dbg.b_we = '1' then
        nxt(to_integer(dbg.b_addr)) := to_integer(dbg.b_nxt);
        prv(to_integer(dbg.b_addr)) := to_integer(dbg.b_prv);
        mst(to_integer(dbg.b_addr)) := to_integer(dbg.b_mst);
        fin(to_integer(dbg.b_addr)) := dbg.b_fin = '1';
        if to_integer(dbg.b_mst) = to_integer(dbg.b_addr) and dbg.b_prv = 0 and dbg.b_nxt = 0 and dbg.b_fin = '0' then
          in_ds(to_integer(dbg.b_addr)) := true;  -- a new subset, written through port B
        end if;
        if to_integer(dbg.b_mst) = to_integer(dbg.b_addr) and dbg.b_prv /= 0 then
          in_ds(to_integer(dbg.b_prv)) := false;
        end if;
        touch_list(n_touched) := to_integer(dbg.b_addr);
        n_touched := n_touched + 1;
      end if;
      if dbg.dispatch = '1' then
        for j in 0 to n_touched - 1 loop
          check_elem(touch_list(j), "after an operation");
          if in_ds(touch_list(j)) then
            check_elem(nxt(touch_list(j)), "neighbour");
            check_elem(prv(touch_list(j)), "neighbour");
          end if;
        end loop;
        n_touched := 0;
        if full_due then
          full_check("at the first dispatch after frame done");
          full_due := false;
        end if;
      end if;
      if o_done = '1' then
        -- every label of this frame and the frames before it is back in the pool
        for i in 1 to LABELS loop
          assert not (in_use(i) and alloc_frame(i) <= done_count)
            report "bt_tb_core: label " & integer'image(i) & " of frame " & integer'image(alloc_frame(i))
                   & " still in use after frame " & integer'image(done_count) & " is done" severity failure;
        end loop;
        -- the whole set is checked between two operations: frame done leaves through the merge
        -- stage, by when the state machine may be inside the next operation
        full_due := true;
        if frames_started = done_count + 1 then
          assert n_use = 0 and dbg.in_use = 0 report "bt_tb_core: labels in use with no frame in flight" severity failure;
        end if;
      end if;
    end if;
    if rising_edge(clk) and not finished_sim and camera_done and done_count = frames_total then
      finished_sim := true;
      file_open(fcov, OUT_FILE & ".cov", write_mode);
      for s in ll_state_t loop
        write(l, ll_state_t'image(s) & " " & integer'image(cov(s)));
        writeline(fcov, l);
      end loop;
      file_close(fcov);
    end if;
  end process;

  ---------------------------------------------------------------------------- end
  p_end : process
  begin
    wait until camera_done;
    for i in 0 to TIMEOUT loop
      wait until rising_edge(clk);
      if done_count = frames_total then
        for j in 0 to 3 loop wait until rising_edge(clk); end loop;
        std.env.finish;
      end if;
    end loop;
    report "bt_tb_core: timeout, " & integer'image(done_count) & " of " & integer'image(frames_total)
           & " frames done" severity failure;
    wait;
  end process;
end architecture;
