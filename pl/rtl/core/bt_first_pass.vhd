-- SPDX-License-Identifier: MIT
-- bt_first_pass: neighbourhood, line cache and first-pass label assignment
-- with join detection (thesis 3.4, figures 3.15-3.18), three pixels per clock.
-- The C-pixels of a group form one run (the closing guarantees it), so a group
-- gets one label. The line cache stores (label, C-mask) per group of the row
-- above; the neighbourhood is the last pixel of group g-1, group g and the first
-- pixel of group g+1 of that row, and the label of the group to the left.
-- Label rule: the left neighbour's label when it touches, else the leftmost
-- touching label above, else a new label from the free pool. At most one other
-- label above can touch that is not yet known to be equivalent; it is pushed to
-- the join queue with the assigned label. A new label is pushed as (label, 0).
-- Without a free label or room in the join queue, pixels get no label and the
-- frame's overflow flag is raised: never a silently wrong region.
-- The line-cache word and the group pass through one register stage before the
-- label logic (the block RAM's output would otherwise start the slowest path);
-- a read then sees the writes of the two clocks after it through two bypasses.
-- Doc: docs/pl/core.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_first_pass is
  generic (
    MAX_W_G    : positive := 1023;
    LABELS_G   : positive := labels_for(MAX_W_G);  -- the worst-case bound, docs/pl/core.md
    JQ_DEPTH_G : positive := join_for(MAX_W_G)
  );
  port (
    Clk          : in  std_logic;
    Rst          : in  std_logic;
    In_Slot      : in  slot_t;
    Lc_RdEn      : in  std_logic;
    Lc_RdAddr    : in  natural range 0 to (MAX_W_G + 2) / 3 - 1;
    Lc_RdNext    : in  std_logic;  -- Lc_RdAddr is Lc_NextAddr (a register of bt_preproc), else 0
    Lc_NextAddr  : in  natural range 0 to (MAX_W_G + 2) / 3;
    Lc_Preload   : in  std_logic;
    Lc_NextValid : in  std_logic;
    -- free-label pool (head valid combinationally, pop in the same clock)
    Pool_Valid   : in  std_logic;
    Pool_Label   : in  label_t;
    Pool_Pop     : out std_logic;
    -- join queue
    Jq_Level     : in  unsigned(15 downto 0);
    Jq_Push      : out std_logic;
    Jq_Data      : out std_logic_vector(31 downto 0);  -- (a, b): b = 0 announces the new label a
    Out_Slot     : out slot_t
  );
end entity;

architecture rtl of bt_first_pass is
  constant GMAX_C : positive := (MAX_W_G + 2) / 3;
  constant LW_C   : positive := bits_for(LABELS_G);
  constant GB_C   : positive := maximum(1, bits_for(GMAX_C - 1));

  type entry_t is record
    lab  : label_t;
    mask : std_logic_vector(2 downto 0);
  end record;
  constant ENTRY_NONE_C : entry_t := ((others => '0'), "000");

  type reg_t is record
    w_prev, w_cur : entry_t;      -- groups g-1 and g of the row above
    pl            : entry_t;      -- the group to the left in this row
    flags         : frame_flags_t;
    slot          : slot_t;
    jq_push       : std_logic;
    jq_a, jq_b    : label_t;
    byp           : std_logic;    -- the line-cache read collided with a write
    byp_e         : entry_t;
    rd_en         : std_logic;    -- the read of the last clock, for the second bypass
    rd_addr       : natural range 0 to GMAX_C - 1;
    -- input stage: the group, the line-cache word and the preload flag, one clock behind the RAM
    q_slot        : slot_t;
    q_nxt         : entry_t;
    q_preload     : std_logic;
  end record;
  constant REG_INIT_C : reg_t := (ENTRY_NONE_C, ENTRY_NONE_C, ENTRY_NONE_C, FLAGS_NONE_C, SLOT_NONE_C, '0',
                                  (others => '0'), (others => '0'), '0', ENTRY_NONE_C, '0', 0,
                                  SLOT_NONE_C, ENTRY_NONE_C, '0');
  signal r, rin : reg_t := REG_INIT_C;
  -- a label's source in the label logic: the group to the left, groups g-1, g and g+1 of the row above
  constant SRC_PL_C : natural := 0;
  constant SRC_WP_C : natural := 1;
  constant SRC_WC_C : natural := 2;
  constant SRC_NX_C : natural := 3;
  constant SRC_NONE_C : natural := 4;
  type src_eq_t is array (0 to 4, 0 to 4) of boolean;
  type src_zero_t is array (0 to 4) of boolean;
  signal jq_room_r : std_logic := '1';  -- the join queue has room for a push in the next clock

  function push_bit(p : std_logic) return natural is
  begin
    if p = '1' then
      return 1;
    end if;
    return 0;
  end function;

  signal lc_we    : std_logic;
  signal lc_waddr : natural range 0 to GMAX_C - 1;
  signal lc_wdata, lc_rdata : std_logic_vector(LW_C + 2 downto 0);
  signal pop_i    : std_logic;

  function to_entry(d : std_logic_vector(LW_C + 2 downto 0)) return entry_t is
    variable e : entry_t;
  begin
    e.lab  := resize(unsigned(d(LW_C + 2 downto 3)), 16);
    e.mask := d(2 downto 0);
    return e;
  end function;
begin
  assert LABELS_G < 65535 report "bt_first_pass: LABELS_G must be below 65535" severity failure;

  u_line_cache : entity work.bt_ram_sdp
    generic map (WIDTH_G => LW_C + 3, DEPTH_G => GMAX_C)
    port map (Clk => Clk, Wr_En => lc_we, Wr_Addr => lc_waddr, Wr_Data => lc_wdata,
              Rd_Addr => Lc_RdAddr, Rd_Data => lc_rdata);

  p_comb : process (all)
    variable v         : reg_t;
    variable s         : slot_t;
    variable nxt       : entry_t;
    variable t         : std_logic_vector(4 downto 0);  -- C-mask of the row above, positions -1..3
    variable tl        : std_logic_vector(4 downto 0);  -- touched positions
    variable tlab      : label_t;
    variable first_s, last_e : integer range 0 to 2;
    variable pl_touch  : std_logic;
    variable lab, partner : label_t;
    variable has_partner : boolean;
    variable room      : boolean;
    variable new_ok    : boolean;
    variable lc_e      : entry_t;
    variable pop       : std_logic;
    -- the sources of lab and partner, their labels' compares, and which are 0 (SRC_NONE_C: lab is 0)
    variable ls, ps    : natural range 0 to 4;
    variable eq        : src_eq_t;
    variable zr        : src_zero_t;
    variable same      : boolean;  -- the chosen pair: the same label, or one of them 0
  begin
    v := r;
    s := r.q_slot;
    pop := '0';
    v.jq_push := '0';
    v.jq_a := (others => '0');
    v.jq_b := (others => '0');
    lc_e := ENTRY_NONE_C;

    -- the line-cache word of group g+1 of the row above (or of group 0 on a preload)
    nxt := r.q_nxt;
    if r.q_preload = '1' then
      v.w_prev := ENTRY_NONE_C;
      v.w_cur  := nxt;
      v.pl     := ENTRY_NONE_C;
    end if;

    -- the label logic's compares (partner = lab, partner = 0, lab = 0) on its sources' registers
    eq(SRC_PL_C, SRC_WC_C) := r.pl.lab = r.w_cur.lab;
    eq(SRC_PL_C, SRC_NX_C) := r.pl.lab = nxt.lab;
    eq(SRC_WP_C, SRC_WC_C) := r.w_prev.lab = r.w_cur.lab;
    eq(SRC_WP_C, SRC_NX_C) := r.w_prev.lab = nxt.lab;
    eq(SRC_WC_C, SRC_NX_C) := r.w_cur.lab = nxt.lab;
    eq(SRC_PL_C, SRC_WP_C) := r.pl.lab = r.w_prev.lab;
    zr(SRC_PL_C) := r.pl.lab = 0;
    zr(SRC_WP_C) := r.w_prev.lab = 0;
    zr(SRC_WC_C) := r.w_cur.lab = 0;
    zr(SRC_NX_C) := nxt.lab = 0;
    zr(SRC_NONE_C) := true;  -- (no source: the label is 0)
    for i in 0 to 4 loop
      eq(i, i) := true;
      eq(i, SRC_NONE_C) := zr(i);
      for j in 0 to i - 1 loop
        eq(i, j) := eq(j, i);
      end loop;
    end loop;
    ls := SRC_NONE_C; ps := SRC_NONE_C;

    -- room in the join queue for a push in the next clock, from a register (the level compare would
    -- otherwise sit in front of the label logic): computed a clock ahead from the level then and that
    -- clock's push, counting a push in this clock whether or not it comes (one entry conservative)
    room := jq_room_r = '1';

    if s.gvalid = '1' then
      lab := (others => '0');
      s.is_new := '0';
      if s.c /= "000" then
        -- extent of the run of C-pixels in this group
        first_s := 0;
        last_e := 0;
        for i in 2 downto 0 loop
          if s.c(i) = '1' then first_s := i; end if;
        end loop;
        for i in 0 to 2 loop
          if s.c(i) = '1' then last_e := i; end if;
        end loop;
        t := nxt.mask(0) & r.w_cur.mask & r.w_prev.mask(2);  -- t(k+1) is position k
        for k in -1 to 3 loop
          if t(k + 1) = '1' and k >= first_s - 1 and k <= last_e + 1 then
            tl(k + 1) := '1';
          else
            tl(k + 1) := '0';
          end if;
        end loop;
        if s.g /= 0 and first_s = 0 and r.pl.mask(2) = '1' then
          pl_touch := '1';
        else
          pl_touch := '0';
        end if;
        has_partner := false;
        partner := (others => '0');
        -- where lab and partner come from (the registers of the row above, or of the group to the
        -- left): the test whether they differ is made on compares of those registers, in parallel
        -- with the choice, not on the chosen labels (the choice is the label logic's slowest part)
        ls := SRC_NONE_C; ps := SRC_NONE_C;
        if pl_touch = '1' then
          lab := r.pl.lab; ls := SRC_PL_C;
          -- the row above at positions -1 and 0 was already seen by the group to the left
          if t(1) = '0' and (tl(2) = '1' or tl(3) = '1') then
            partner := r.w_cur.lab; has_partner := true; ps := SRC_WC_C;
          elsif tl(4) = '1' and not (t(1) = '1' and t(2) = '1' and t(3) = '1') then
            partner := nxt.lab; has_partner := true; ps := SRC_NX_C;
          end if;
        else
          -- leftmost and rightmost touching labels above
          for k in 3 downto -1 loop
            if tl(k + 1) = '1' then
              if k = -1 then
                tlab := r.w_prev.lab; ls := SRC_WP_C;
              elsif k = 3 then
                tlab := nxt.lab; ls := SRC_NX_C;
              else
                tlab := r.w_cur.lab; ls := SRC_WC_C;
              end if;
              lab := tlab;
            end if;
          end loop;
          for k in -1 to 3 loop
            if tl(k + 1) = '1' then
              if k = -1 then
                tlab := r.w_prev.lab; ps := SRC_WP_C;
              elsif k = 3 then
                tlab := nxt.lab; ps := SRC_NX_C;
              else
                tlab := r.w_cur.lab; ps := SRC_WC_C;
              end if;
              partner := tlab; has_partner := true;
            end if;
          end loop;
        end if;
        -- (the compare of the chosen pair by constant indices: GHDL 2.0's synthesis gets a variable
        -- index into a two-dimensional array wrong, docs/synthesis.md)
        same := false;
        for i in 0 to 4 loop
          for j in 0 to 4 loop
            if ls = i and ps = j then
              same := eq(i, j) or zr(i) or zr(j);
            end if;
          end loop;
        end loop;
        if has_partner and same then
          has_partner := false;
        end if;

        if tl = "00000" and pl_touch = '0' then  -- (lab is 0 then)
          -- a new region starts here
          new_ok := room and Pool_Valid = '1';
          if new_ok then
            lab := Pool_Label;
            pop := '1';
            s.is_new := '1';
            v.jq_push := '1';
            v.jq_a := Pool_Label;
          elsif Pool_Valid = '0' then
            v.flags.pool_exhausted := '1';
          else
            v.flags.join_overflow := '1';
          end if;
        elsif has_partner then
          if room then
            v.jq_push := '1';
            v.jq_a := lab;
            v.jq_b := partner;
          else
            v.flags.join_overflow := '1';
          end if;
        end if;
      end if;
      s.lab := lab;
      lc_e.lab := lab;
      if lab /= 0 then
        lc_e.mask := s.c;
      end if;
      -- slide the window
      v.w_prev := r.w_cur;
      v.w_cur  := nxt;
      v.pl     := lc_e;
    end if;

    if s.fend = '1' then
      s.flags := flags_or(s.flags, v.flags);
      v.flags := FLAGS_NONE_C;
    end if;
    v.slot := s;

    -- line-cache write of this group; a read of the same address in this clock takes the new word
    lc_we    <= s.gvalid;
    if to_integer(s.g(GB_C - 1 downto 0)) < GMAX_C then  -- always: bt_preproc bounds the group index
      lc_waddr <= to_integer(s.g(GB_C - 1 downto 0));
    else
      lc_waddr <= 0;
    end if;
    lc_wdata <= std_logic_vector(lc_e.lab(LW_C - 1 downto 0)) & lc_e.mask;
    -- input stage: the word read in the last clock, with the writes of that clock (byp) and of
    -- this one (the group just labelled) in front of the RAM's old data
    if r.rd_en = '1' and s.gvalid = '1' and r.rd_addr = to_integer(s.g(GB_C - 1 downto 0)) then
      v.q_nxt := lc_e;
    elsif r.byp = '1' then
      v.q_nxt := r.byp_e;
    else
      v.q_nxt := to_entry(lc_rdata);
    end if;
    if Lc_NextValid = '0' then
      v.q_nxt := ENTRY_NONE_C;
    end if;
    v.q_slot    := In_Slot;
    v.q_preload := Lc_Preload;
    v.rd_en     := Lc_RdEn;
    v.rd_addr   := Lc_RdAddr;
    -- the read of this clock is of the group just labelled: compared on the address's register
    -- source and on 0, not on the address itself (whose decode in bt_preproc comes first)
    v.byp := '0';
    if Lc_RdEn = '1' and s.gvalid = '1' then
      if Lc_RdNext = '1' then
        if Lc_NextAddr = to_integer(s.g(GB_C - 1 downto 0)) then
          v.byp := '1';
        end if;
      elsif s.g(GB_C - 1 downto 0) = 0 then
        v.byp := '1';
      end if;
    end if;
    v.byp_e := lc_e;  -- used only with byp
    pop_i <= pop;
    rin <= v;
  end process;

  p_reg : process (Clk)
  begin
    if rising_edge(Clk) then
      r <= rin;
      -- the level can only grow by the push now leaving (pops only make room)
      if to_integer(Jq_Level) + 1 + push_bit(r.jq_push) < JQ_DEPTH_G then
        jq_room_r <= '1';
      else
        jq_room_r <= '0';
      end if;
      if Rst = '1' then
        r <= REG_INIT_C;
        jq_room_r <= '1';
      end if;
    end if;
  end process;

  Pool_Pop <= pop_i;
  Jq_Push  <= r.jq_push;
  Jq_Data  <= std_logic_vector(r.jq_a) & std_logic_vector(r.jq_b);
  Out_Slot <= r.slot;
end architecture;
