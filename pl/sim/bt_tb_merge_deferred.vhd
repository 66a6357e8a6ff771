-- SPDX-License-Identifier: MIT
-- bt_tb_merge_deferred: bt_merge_deferred (the one-copy build's merge side) and its feature RAM
-- against a model of the command contract in the entity's header, under random traffic:
--   STORE_A / STORE_B l   buffer A / B := record(l)
--   MERGE l               record(l) := A + B
--   ADD l                 record(l) := record(l) + A        (buffer B is not defined after it)
--   SEND l                out record(l)
--   MERGE_SEND            out A + B
--   FRAME                 out the frame marker
-- A label's life is the core's: taken from the pool, written by the join side while it grows (port B,
-- in random clocks, as often as JOIN_P percent of them), finished (only then named by commands), freed
-- beside a command and returned to the pool by bt_merge_deferred. Commands favour a few labels, so the
-- held record is hit, written back and dropped in every order. Checked: every output against the model,
-- in order; at the end every finished label's record (sent) and every growing label's record (read
-- through port A) against the model, so a write-back to a wrong label or a lost one is found. The
-- entity's own checks (no label back in the pool while a queued command names it, no command for a
-- label in the pool, no command with the queue full) and the RAM's collision check run beside.
-- Doc: docs/pl/core.md ("One copy of the feature record")
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use ieee.math_real.all;
use work.bt_core_pkg.all;

entity bt_tb_merge_deferred is
  generic (
    SEED     : positive := 1;
    N_CMDS   : positive := 4000;
    JOIN_P   : natural  := 60;   -- percent of the clocks in which the join side writes
    CMD_P    : natural  := 70;   -- percent of the clocks in which a command is issued (when there is room)
    LABELS   : positive := 24;
    DEPTH    : positive := 64;   -- command queue entries (small: back-pressure)
    VERBOSE  : boolean  := false
  );
end entity;

architecture sim of bt_tb_merge_deferred is
  constant MAX_W_C : positive := 126;
  constant MAX_H_C : positive := 64;
  constant WD_C : feat_widths_t := feat_widths(MAX_W_C, MAX_H_C, FEAT_ALL_C);
  constant FB_C : positive := feat_bits(WD_C);
  type lstate_t is (L_FREE, L_GROWING, L_FINISHED, L_FREED);  -- L_FREED: on its way back to the pool
  type lstates_t is array (1 to LABELS) of lstate_t;
  type recs_t is array (1 to LABELS) of feat_t;

  signal clk : std_logic := '0';
  signal rst : std_logic := '1';
  signal mc_cmd : mcmd_t := MC_NONE_S;
  signal mc_label, mc_rellabel, ret_label, pool_label : label_t := (others => '0');
  signal mc_rel, mc_ready, ret_push, pool_pop : std_logic := '0';
  signal j_wren : std_logic := '0';
  signal j_wraddr : natural range 0 to LABELS := 0;
  signal j_wrdata : std_logic_vector(FB_C - 1 downto 0) := (others => '0');
  signal b_addr, a_addr : natural range 0 to LABELS := 0;
  signal b_we : std_logic;
  signal b_wr, b_rd, a_rd : std_logic_vector(FB_C - 1 downto 0);
  signal o_region, o_frame : std_logic;
  signal o_feat : feat_t;
  signal hazard : std_logic;

  -- expected outputs, in order (a frame marker or a record)
  type exp_t is record
    frame : boolean;
    f     : feat_t;
  end record;
  type exps_t is array (0 to 65535) of exp_t;
  signal finished_all : boolean := false;
begin
  clk <= not clk after 5 ns when not finished_all;

  dut : entity work.bt_merge_deferred
    generic map (MAX_H_G => MAX_H_C, LABELS_G => LABELS, WIDTHS_G => WD_C, DEPTH_G => DEPTH, ROOM_G => 8)
    port map (Clk => clk, Rst => rst, Mc_Cmd => mc_cmd, Mc_Label => mc_label, Mc_Rel => mc_rel,
              Mc_RelLabel => mc_rellabel, Mc_Ready => mc_ready, Ret_Push => ret_push, Ret_Label => ret_label,
              Pool_Pop => pool_pop, Pool_Label => pool_label,
              J_WrEn => j_wren, J_WrAddr => j_wraddr, J_WrData => j_wrdata,
              B_Addr => b_addr, B_We => b_we, B_Wr => b_wr, B_Rd => b_rd,
              Out_Region => o_region, Out_Frame => o_frame, Out_Feat => o_feat, Mon_Hazard => open);

  u_ram : entity work.bt_ram_tdp
    generic map (WIDTH_G => FB_C, DEPTH_G => LABELS + 1)
    port map (Clk => clk, A_Addr => a_addr, A_We => '0', A_Wr => (others => '0'), A_Rd => a_rd,
              B_Addr => b_addr, B_We => b_we, B_Wr => b_wr, B_Rd => b_rd, Hazard => hazard);

  p_stim : process
    variable s1, s2 : positive;
    variable st : lstates_t := (others => L_FREE);
    variable rec : recs_t := (others => FEAT_ZERO_C);
    variable a_buf, b_buf : feat_t := FEAT_ZERO_C;
    variable a_def, b_def : boolean := false;
    variable issued, adds, sends : natural := 0;
    variable in_pool : std_logic_vector(1 to LABELS) := (others => '1');
    variable written : std_logic_vector(1 to LABELS) := (others => '0');  -- the join side wrote it
    variable l, k, c : natural;
    variable f : feat_t;
    variable rel_ok : boolean;
    variable exps : exps_t;
    variable n_exp, n_got : natural := 0;

    impure function rnd(n : positive) return natural is
      variable x : real;
    begin
      uniform(s1, s2, x);
      return integer(floor(x * real(n))) mod n;
    end function;

    impure function pct(p : natural) return boolean is
    begin
      return rnd(100) < p;
    end function;

    -- a record as the RAM holds it (trimmed, packed and unpacked)
    function canon(x : feat_t) return feat_t is
    begin
      return feat_unpack(feat_pack(feat_trim(x, WD_C), WD_C)(FB_C - 1 downto 0), WD_C);
    end function;

    impure function rnd_feat return feat_t is
      variable r : feat_t := FEAT_ZERO_C;
      variable x0, y0 : natural;
    begin
      x0 := rnd(120); y0 := rnd(60);
      r.count := to_unsigned(1 + rnd(7), r.count'length);
      r.min_x := to_unsigned(x0, r.min_x'length); r.max_x := to_unsigned(x0 + rnd(5), r.max_x'length);
      r.min_y := to_unsigned(y0, r.min_y'length); r.max_y := to_unsigned(y0 + rnd(3), r.max_y'length);
      r.sum_x := to_unsigned(rnd(1000), r.sum_x'length);
      r.sum_y := to_unsigned(rnd(1000), r.sum_y'length);
      r.sum_xx := to_unsigned(rnd(100000), r.sum_xx'length);
      r.sum_w := to_unsigned(rnd(5000), r.sum_w'length);
      r.sum_wx := to_unsigned(rnd(90000), r.sum_wx'length);
      r.min_xpy := to_unsigned(x0 + y0, r.min_xpy'length); r.max_xpy := to_unsigned(x0 + y0 + 4, r.max_xpy'length);
      r.min_xmy := to_unsigned(x0 + 64, r.min_xmy'length); r.max_xmy := to_unsigned(x0 + 70, r.max_xmy'length);
      return canon(r);
    end function;

    -- a finished label, mostly one of the lowest finished ones (hits on the held record)
    impure function pick_finished return natural is
      variable n : natural := 0;
      variable i : natural;
    begin
      for j in 1 to LABELS loop
        if st(j) = L_FINISHED then n := n + 1; end if;
      end loop;
      if n = 0 then
        return 0;
      end if;
      if pct(70) then i := rnd(minimum(n, 3)); else i := rnd(n); end if;
      for j in 1 to LABELS loop
        if st(j) = L_FINISHED then
          if i = 0 then return j; end if;
          i := i - 1;
        end if;
      end loop;
      return 0;
    end function;

    procedure expect_region(x : feat_t) is
    begin
      exps(n_exp) := (frame => false, f => feat_output(canon(x), WD_C, MAX_H_C));
      n_exp := n_exp + 1;
    end procedure;

    -- the next clock (falling edge): the outputs of the one before against the model's list (they are
    -- registers: each stands for one clock), and a label bt_merge_deferred returned to the pool
    procedure tick is
      variable e : exp_t;
      variable r : natural;
    begin
      wait until falling_edge(clk);
      if ret_push = '1' then
        r := to_integer(ret_label);
        assert st(r) = L_FREED report "bt_tb_merge_deferred: label " & integer'image(r)
                                      & " returned to the pool, not freed" severity failure;
        st(r) := L_FREE; in_pool(r) := '1';
      end if;
      assert not (o_region = '1' and o_frame = '1') report "region and frame marker at once" severity failure;
      if o_region = '1' or o_frame = '1' then
        assert n_got < n_exp report "bt_tb_merge_deferred: an output the model did not expect" severity failure;
        e := exps(n_got);
        if o_frame = '1' then
          assert e.frame report "bt_tb_merge_deferred: frame marker " & integer'image(n_got)
                               & " where the model has a region" severity failure;
        else
          assert not e.frame report "bt_tb_merge_deferred: region " & integer'image(n_got)
                                    & " where the model has a frame marker" severity failure;
          assert o_feat = e.f report "bt_tb_merge_deferred: region " & integer'image(n_got) & " count "
                                     & integer'image(to_integer(o_feat.count)) & " sum_x "
                                     & integer'image(to_integer(o_feat.sum_x)) & ", model count "
                                     & integer'image(to_integer(e.f.count)) & " sum_x "
                                     & integer'image(to_integer(e.f.sum_x)) severity failure;
        end if;
        n_got := n_got + 1;
      end if;
    end procedure;
  begin
    s1 := SEED; s2 := 7 * SEED + 13;
    rst <= '1';
    wait until rising_edge(clk);
    wait until rising_edge(clk);
    rst <= '0';
    loop
      tick;
      mc_cmd <= MC_NONE_S; mc_rel <= '0'; pool_pop <= '0'; j_wren <= '0';
      exit when issued >= N_CMDS;
      -- the pool: a free label starts to grow
      if pct(20) then
        for j in 1 to LABELS loop
          if st(j) = L_FREE and in_pool(j) = '1' then
            pool_pop <= '1'; pool_label <= to_unsigned(j, 16);
            in_pool(j) := '0'; st(j) := L_GROWING;
            rec(j) := FEAT_ZERO_C; written(j) := '0';
            exit;
          end if;
        end loop;
      end if;
      -- the join side: a growing label's record written (its first write overwrites), or one finishes
      if pct(JOIN_P) then
        k := rnd(LABELS) + 1;
        if st(k) = L_GROWING and pool_pop = '0' then
          f := rnd_feat;
          rec(k) := f; written(k) := '1';
          j_wren <= '1'; j_wraddr <= k; j_wrdata <= feat_pack(f, WD_C)(FB_C - 1 downto 0);
        end if;
      elsif pct(10) then
        k := rnd(LABELS) + 1;
        -- (a label's first group writes its record: it finishes with one)
        if st(k) = L_GROWING and written(k) = '1' then st(k) := L_FINISHED; end if;
      end if;
      -- a command (and maybe a label freed beside it)
      if mc_ready = '1' and pct(CMD_P) then
        c := rnd(100);
        l := pick_finished;
        if l /= 0 then
          issued := issued + 1;
          mc_label <= to_unsigned(l, 16);
          rel_ok := true;
          if c < 25 then
            mc_cmd <= MC_STORE_A_S; a_buf := rec(l); a_def := true;
          elsif c < 40 then
            mc_cmd <= MC_STORE_B_S; b_buf := rec(l); b_def := true;
          elsif c < 55 and a_def and b_def then
            mc_cmd <= MC_MERGE_S; rec(l) := canon(feat_merge(a_buf, b_buf));
          elsif c < 80 and a_def then
            mc_cmd <= MC_ADD_S; rec(l) := canon(feat_merge(a_buf, rec(l))); b_def := false;
            adds := adds + 1;
          elsif c < 88 then
            mc_cmd <= MC_SEND_S; expect_region(rec(l)); sends := sends + 1;
          elsif c < 94 and a_def and b_def then
            mc_cmd <= MC_MERGE_SEND_S; expect_region(feat_merge(a_buf, b_buf)); rel_ok := false;
          elsif c < 97 then
            mc_cmd <= MC_FRAME_S; exps(n_exp) := (frame => true, f => FEAT_ZERO_C); n_exp := n_exp + 1;
            rel_ok := false;
          else
            mc_cmd <= MC_NONE_S;
          end if;
          if VERBOSE then
            report "cmd " & integer'image(issued) & " " & integer'image(c) & " label " & integer'image(l)
                   & " A.count " & integer'image(to_integer(a_buf.count)) & " rec.count "
                   & integer'image(to_integer(rec(l).count)) & " nexp " & integer'image(n_exp);
          end if;
          -- a label freed beside it: the command's own (after it), or another finished one
          if pct(25) then
            if rel_ok and pct(50) then
              k := l;
            else
              k := pick_finished;
            end if;
            if k /= 0 then
              -- named by no further command; it comes back through Ret_Push
              mc_rel <= '1'; mc_rellabel <= to_unsigned(k, 16);
              if VERBOSE then report "  freed " & integer'image(k); end if;
              st(k) := L_FREED; rec(k) := FEAT_ZERO_C;
            end if;
          end if;
        end if;
      end if;
    end loop;
    -- drain: wait for the queue to empty, then send every finished label and read every growing one
    for i in 1 to 4 * DEPTH loop
      tick;
    end loop;
    for j in 1 to LABELS loop
      if st(j) = L_FINISHED then
        mc_cmd <= MC_SEND_S; mc_label <= to_unsigned(j, 16); expect_region(rec(j));
        tick;
        mc_cmd <= MC_NONE_S;
        tick;
        tick;
        tick;
      end if;
    end loop;
    for i in 1 to 8 loop
      tick;
    end loop;
    assert n_got = n_exp report "bt_tb_merge_deferred: " & integer'image(n_got) & " outputs, the model has "
                                & integer'image(n_exp) severity failure;
    -- growing labels: their records as the join side wrote them (port A; port B is idle now)
    for j in 1 to LABELS loop
      if st(j) = L_GROWING and written(j) = '1' then
        a_addr <= j;
        tick;
        assert feat_unpack(a_rd, WD_C) = rec(j)
          report "bt_tb_merge_deferred: growing label " & integer'image(j) & " overwritten by the merge side"
          severity failure;
      end if;
    end loop;
    report "bt_tb_merge_deferred: done, " & integer'image(issued) & " commands (" & integer'image(adds)
           & " ADD, " & integer'image(sends) & " SEND), " & integer'image(n_got) & " outputs";
    finished_all <= true;
    wait;
  end process;
end architecture;
