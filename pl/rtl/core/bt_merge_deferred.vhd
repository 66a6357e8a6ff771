-- SPDX-License-Identifier: MIT
-- bt_merge_deferred: the merge side of the one-copy feature RAM (bt_core's
-- ONE_COPY_G). The join side reads through port A and writes through port B;
-- the merge side's commands (those of bt_merge_features) wait in a queue for
-- a clock in which the join side does not write, take port B then, and are
-- carried out one a clock in order:
--   STORE_A / STORE_B  read the label's record into buffer A / B
--   MERGE      write A merged with B to the label (not in the clock after a
--              store's read: the buffer is loaded at the end of that clock)
--   SEND       read the label's record and send it out
--   MERGE_SEND send A merged with B out
--   FRAME      send the frame-done marker out
--   ADD        add buffer A to the label's record (a STORE_B and a MERGE in one
--              command: a finished child into its master or accumulator)
-- The record of the last MERGE's label is held in a register instead of being
-- written (the held record): a chain of merges into one target, the children
-- of a growing master merged into its accumulator one after the other, reads
-- and writes it there. A STORE_B or ADD of that label takes it from the
-- register; a STORE_A or SEND of it (rare) writes it back first and then reads
-- the RAM, so buffer A and the output have one source each. It is written back,
-- on port B, by a MERGE into another label, and dropped when its label is
-- freed. An ADD to the held label needs no port and may follow the child's
-- STORE_A at once: it copies the held record to buffer B, and its sum (the one
-- adder's, A plus B) is formed in the clock after, when buffer A is loaded; the
-- commands that would see the held record before that (a MERGE, a command on
-- the held label, a write-back) wait a clock. A child added to an accumulator
-- then takes two commands and one port-B clock (its read), not three and three.
-- An ADD to another label is carried out as its STORE_B and then as a MERGE.
-- The queue's next entry and its head wait in registers, so that the head's
-- decode (its label against the held one) starts from flip-flops.
-- Port B's owner is known from a register (the join side's write enable), so
-- no decision of this clock reaches the RAM's address. Every output appears two
-- clocks after its command is carried out, so outputs keep the order of their
-- commands. A label
-- freed beside a command goes back to the pool when that command is carried
-- out, so no earlier command of the queue can find its record overwritten.
-- Mc_Ready tells bt_linked_labels that the queue has room for the commands of
-- an operation. The merge side only touches finished labels, the join side
-- only growing ones, so their accesses never meet on one address. The x-y bias
-- is removed at the output.
-- Doc: docs/pl/core.md
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_merge_deferred is
  generic (
    MAX_H_G   : positive := 1024;
    LABELS_G  : positive := 512;
    WIDTHS_G  : feat_widths_t;
    DEPTH_G   : positive := 512;  -- command queue entries
    ROOM_G    : positive := 32;   -- free entries an operation may need (Mc_Ready)
    MONITOR_G : boolean := false  -- the simulation-only checks below as logic on Mon_Hazard
  );
  port (
    Clk         : in  std_logic;
    Rst         : in  std_logic;
    -- from bt_linked_labels: a command and the label freed in the same clock
    Mc_Cmd      : in  mcmd_t;
    Mc_Label    : in  label_t;
    Mc_Rel      : in  std_logic;
    Mc_RelLabel : in  label_t;
    Mc_Ready    : out std_logic;
    Ret_Push    : out std_logic;   -- a freed label goes back to the pool
    Ret_Label   : out label_t;
    -- the first pass takes a label from the pool (for the simulation check only)
    Pool_Pop    : in  std_logic := '0';
    Pool_Label  : in  label_t := (others => '0');
    -- the join side's write (bt_join_features; its read has port A to itself)
    J_WrEn      : in  std_logic;
    J_WrAddr    : in  natural range 0 to LABELS_G;
    J_WrData    : in  std_logic_vector(feat_bits(WIDTHS_G) - 1 downto 0);
    -- port B of the feature RAM (bt_ram_tdp)
    B_Addr      : out natural range 0 to LABELS_G;
    B_We        : out std_logic;
    B_Wr        : out std_logic_vector(feat_bits(WIDTHS_G) - 1 downto 0);
    B_Rd        : in  std_logic_vector(feat_bits(WIDTHS_G) - 1 downto 0);
    Out_Region  : out std_logic;
    Out_Frame   : out std_logic;
    Out_Feat    : out feat_t;
    -- MONITOR_G: bit 0 a command arrived with the queue full, bit 1 a command's label above
    -- LABELS_G (each in the clock after); 0 in the synthesized build
    Mon_Hazard  : out std_logic_vector(1 downto 0) := "00"
  );
end entity;

architecture rtl of bt_merge_deferred is
  constant FB_C : positive := feat_bits(WIDTHS_G);
  constant LW_C : positive := bits_for(LABELS_G);
  constant QW_C : positive := 3 + 2 * LW_C + 1;  -- command, label, freed flag, freed label
  type kind_t is (K_NONE, K_SEND, K_DATA, K_FRAME);

  signal q_push, q_full, q_valid, q_pop : std_logic;
  signal q_din, q_dout : std_logic_vector(QW_C - 1 downto 0);
  signal q_level : unsigned(15 downto 0);
  -- the queue's next entry waits in registers (p_*), so that the head's decode (which compares its label
  -- with the held one) starts from flip-flops, not from the queue's block-RAM output; the head waits in
  -- registers too, with what it needs decoded
  signal p_v, p_rel : std_logic := '0';
  signal p_cmd : mcmd_t := MC_NONE_S;
  signal p_lab, p_rlab : label_t := (others => '0');
  signal take, p_free : std_logic;  -- the head takes the next entry; the entry register is refilled
  signal h_v, h_rel, h_ram, h_merge : std_logic := '0';
  -- the head names the held label (h_hit); the head is a MERGE that writes the held record back (h_wb)
  signal h_hit, h_wb : std_logic := '0';
  -- the head is an ADD to the held label (h_add), an ADD to another label in its STORE_B step (h_split:
  -- the head stays, as a MERGE); an ADD to the held record is summed in this clock (add_p)
  signal h_add, h_split, add_p : std_logic := '0';
  -- the head is a STORE_A or SEND of the held label: the held record is written back first (the step
  -- that clears h_flush), then read as from any label (the buffer A and output paths need no second
  -- source: these are rare; STORE_B and ADD of the held label, the common ones, take it directly)
  signal h_flush : std_logic := '0';
  signal fin : std_logic;  -- the head is done (carried out, and no step of an ADD is left)
  -- the held record (the last MERGE's result, not in the RAM) and its label
  signal hd_v : std_logic := '0';
  signal hd_lab : label_t := (others => '0');
  signal hd_rec : std_logic_vector(feat_bits(WIDTHS_G) - 1 downto 0) := (others => '0');
  signal h_cmd : mcmd_t := MC_NONE_S;
  signal h_lab, h_rlab : label_t := (others => '0');
  signal q_cmd : mcmd_t;
  signal go : std_logic;
  signal ready_r : std_logic := '0';
  -- the read carried out in the last clock: into buffer A / B
  signal rd_a_r, rd_b_r : std_logic := '0';
  signal buf_a, buf_b : feat_t := FEAT_ZERO_C;
  signal merged, rd_feat, hd_feat : feat_t;
  signal merged_v : std_logic_vector(FB_C - 1 downto 0);
  signal s0_kind : kind_t := K_NONE;
  signal s1_region, s1_frame : std_logic := '0';
  signal s1_feat : feat_t := FEAT_ZERO_C;
  signal ret_r : std_logic := '0';
  signal ret_lab_r : label_t := (others => '0');
begin
  assert DEPTH_G > ROOM_G + 2 report "bt_merge_deferred: DEPTH_G must exceed ROOM_G + 2" severity failure;

  -- the queue: every clock with a command or a freed label is one entry
  q_push <= '1' when Mc_Cmd /= MC_NONE_S or Mc_Rel = '1' else '0';
  q_din  <= std_logic_vector(Mc_RelLabel(LW_C - 1 downto 0)) & Mc_Rel
            & std_logic_vector(Mc_Label(LW_C - 1 downto 0)) & mcmd_pack(Mc_Cmd);

  u_queue : entity work.bt_fifo
    generic map (WIDTH_G => QW_C, DEPTH_G => DEPTH_G)
    port map (Clk => Clk, Rst => Rst, In_Push => q_push, In_Data => q_din, In_Full => q_full,
              Out_Valid => q_valid, Out_Data => q_dout, Out_Pop => q_pop, Level => q_level);

  q_cmd <= mcmd_unpack(q_dout(2 downto 0));
  take   <= not h_v or fin;
  p_free <= not p_v or take;
  q_pop  <= q_valid and p_free;

  -- the head is carried out when it needs no port or finds port B free; a MERGE not in the clock
  -- after a store's read from the RAM (its buffer is loaded at the end of that clock)
  -- (a MERGE, or a read of the held record, not while an ADD's sum is formed)
  go <= '1' when h_v = '1' and (h_ram = '0' or J_WrEn = '0')
                 and not (h_merge = '1' and (rd_a_r = '1' or rd_b_r = '1' or add_p = '1'))
                 and not (add_p = '1' and (h_hit = '1' or h_wb = '1')) else '0';
  fin <= go and not h_split and not h_flush;

  merged   <= feat_trim(feat_merge(buf_a, buf_b), WIDTHS_G);
  merged_v <= feat_pack(merged, WIDTHS_G)(FB_C - 1 downto 0);
  rd_feat  <= feat_unpack(B_Rd, WIDTHS_G);
  hd_feat  <= feat_unpack(hd_rec, WIDTHS_G);

  -- port B: the join side's write, else the held record's write-back or the head's label (read while
  -- it waits: the label is finished, the join side reads only growing ones)
  B_Addr <= J_WrAddr when J_WrEn = '1' else lab_addr(hd_lab, LABELS_G) when h_wb = '1'
            else lab_addr(h_lab, LABELS_G);
  B_We   <= J_WrEn or (go and h_wb);
  B_Wr   <= J_WrData when J_WrEn = '1' else hd_rec;

  p_reg : process (Clk)
    variable f : feat_t;
    variable nv : std_logic;   -- the held record after this clock: valid, label
    variable nl : label_t;
    variable hit : boolean;
    variable rl_eq, pl_eq : boolean;  -- h_rlab = nl, p_lab = nl
  begin
    if rising_edge(Clk) then
      ready_r <= '1' when q_level < DEPTH_G - ROOM_G else '0';
      -- the held record: a MERGE's result stays in the register (the last one is written back first,
      -- h_wb); a label freed beside a command carried out is not held any more (its record is dead)
      -- (the label compares are made on both candidates for nl, the held label and the head's, and
      -- chosen with it: go comes late in the clock)
      nv := hd_v; nl := hd_lab; rl_eq := h_rlab = hd_lab; pl_eq := p_lab = hd_lab;
      if add_p = '1' then
        hd_rec <= merged_v;  -- buffer A plus the held record, copied to buffer B by the ADD (no MERGE now)
      end if;
      if go = '1' and h_merge = '1' then
        nv := '1'; nl := h_lab; rl_eq := h_rlab = h_lab; pl_eq := p_lab = h_lab;
        hd_rec <= merged_v;
      end if;
      add_p <= go and h_add;
      if fin = '1' and h_rel = '1' and rl_eq then
        nv := '0';
      end if;
      if go = '1' and h_flush = '1' then
        -- the held record is written back (not held any more): the command reads it from the RAM next
        nv := '0';
        h_flush <= '0';
        h_wb    <= '0';
        h_hit   <= '0';
      elsif go = '1' and h_split = '1' then
        -- an ADD to a label not held: its STORE_B is carried out, its MERGE is next
        h_split <= '0';
        h_cmd   <= MC_MERGE_S;
        h_merge <= '1';
        h_hit   <= '0';
        h_ram   <= nv;
        h_wb    <= nv;
      elsif take = '1' then
        hit    := nv = '1' and pl_eq;
        h_v    <= p_v;
        h_cmd  <= p_cmd;
        h_lab  <= p_lab;
        h_rel  <= p_rel;
        h_rlab <= p_rlab;
        h_hit  <= '1' when hit else '0';
        -- port B: a store or send of a label not held (an ADD's STORE_B step too); a MERGE when another
        -- label's record is held
        h_ram  <= '1' when ((p_cmd = MC_STORE_A_S or p_cmd = MC_STORE_B_S or p_cmd = MC_SEND_S
                             or p_cmd = MC_ADD_S) and not hit)
                           or (p_cmd = MC_MERGE_S and nv = '1' and not hit) else '0';
        h_wb   <= '1' when p_cmd = MC_MERGE_S and nv = '1' and not hit else '0';
        h_merge <= '1' when p_cmd = MC_MERGE_S else '0';
        h_add   <= '1' when p_cmd = MC_ADD_S and hit else '0';
        h_split <= '1' when p_cmd = MC_ADD_S and not hit else '0';
        h_flush <= '0';
        if (p_cmd = MC_STORE_A_S or p_cmd = MC_SEND_S) and hit then
          h_flush <= '1'; h_wb <= '1'; h_ram <= '1'; h_hit <= '0';
        end if;
        if p_cmd = MC_ADD_S and not hit then
          h_cmd <= MC_STORE_B_S;
        end if;
      end if;
      hd_v <= nv; hd_lab <= nl;
      if p_free = '1' then
        p_v    <= q_valid;
        p_cmd  <= q_cmd;
        p_lab  <= resize(unsigned(q_dout(LW_C + 2 downto 3)), 16);
        p_rel  <= q_dout(LW_C + 3);
        p_rlab <= resize(unsigned(q_dout(2 * LW_C + 3 downto LW_C + 4)), 16);
      end if;
      rd_a_r <= '1' when fin = '1' and h_cmd = MC_STORE_A_S else '0';
      rd_b_r <= '1' when go = '1' and h_cmd = MC_STORE_B_S and h_hit = '0' else '0';
      if rd_a_r = '1' then
        buf_a <= rd_feat;
      end if;
      if rd_b_r = '1' then
        buf_b <= rd_feat;
      end if;
      -- a store of the held label into B (or an ADD's copy): the buffer takes it now (a later command than
      -- a RAM read arriving)
      if go = '1' and h_hit = '1' and (h_cmd = MC_STORE_B_S or h_cmd = MC_ADD_S) then
        buf_b <= hd_feat;  -- (an ADD's sum uses the one adder: A plus B, B undefined after the ADD)
      end if;
      ret_r <= fin and h_rel;
      ret_lab_r <= h_rlab;
      -- stage 0: what the command will send (an if-chain: see bt_merge_features)
      if fin = '1' and h_cmd = MC_SEND_S then
        s0_kind <= K_SEND;
      elsif go = '1' and h_cmd = MC_MERGE_SEND_S then
        s0_kind <= K_DATA;
      elsif go = '1' and h_cmd = MC_FRAME_S then
        s0_kind <= K_FRAME;
      else
        s0_kind <= K_NONE;
      end if;
      -- stage 1: the output (a SEND's record is on the RAM's output now)
      if s0_kind = K_SEND then
        f := rd_feat;
      else
        f := merged;
      end if;
      s1_feat   <= feat_output(f, WIDTHS_G, MAX_H_G);  -- without the x-y bias
      s1_region <= '1' when s0_kind = K_SEND or s0_kind = K_DATA else '0';
      s1_frame  <= '1' when s0_kind = K_FRAME else '0';
      if Rst = '1' then
        ready_r <= '0';
        h_v <= '0';
        p_v <= '0';
        h_hit <= '0';
        h_wb <= '0';
        h_add <= '0';
        h_split <= '0';
        h_flush <= '0';
        add_p <= '0';
        hd_v <= '0';
        rd_a_r <= '0';
        rd_b_r <= '0';
        ret_r <= '0';
        s0_kind <= K_NONE;
        s1_region <= '0';
        s1_frame <= '0';
      end if;
    end if;
  end process;

  g_monitor : if MONITOR_G generate
    p_monitor : process (Clk)
    begin
      if rising_edge(Clk) then
        Mon_Hazard <= "00";
        if q_push = '1' and q_full = '1' then
          Mon_Hazard(0) <= '1';
        end if;
        if Mc_Cmd /= MC_NONE_S and Mc_Cmd /= MC_FRAME_S and Mc_Label > LABELS_G then
          Mon_Hazard(1) <= '1';
        end if;
      end if;
    end process;
  else generate
    Mon_Hazard <= "00";
  end generate;

  -- pragma translate_off
  -- a label goes back to the pool only when no queued command names it, and no command names a label
  -- that is in the pool
  p_check : process (Clk)
    type count_t is array (0 to LABELS_G) of natural;
    variable queued : count_t := (others => 0);
    variable pooled : std_logic_vector(0 to LABELS_G) := (others => '0');
    variable l : natural;
  begin
    if rising_edge(Clk) then
      assert not (q_push = '1' and q_full = '1')
        report "bt_merge_deferred: a command arrived with the queue full" severity failure;
      if Rst = '1' then
        queued := (others => 0);
        pooled := (others => '0');
      else
        if Mc_Cmd /= MC_NONE_S and Mc_Cmd /= MC_FRAME_S and Mc_Label <= LABELS_G then
          l := to_integer(Mc_Label);
          assert pooled(l) = '0'
            report "bt_merge_deferred: a command for label " & integer'image(l) & ", which is in the pool"
            severity failure;
          queued(l) := queued(l) + 1;
        end if;
        if fin = '1' and h_cmd /= MC_NONE_S and h_cmd /= MC_FRAME_S then
          queued(to_integer(h_lab)) := queued(to_integer(h_lab)) - 1;
        end if;
        if ret_r = '1' then
          l := to_integer(ret_lab_r);
          assert queued(l) = 0
            report "bt_merge_deferred: label " & integer'image(l) & " returns to the pool before its commands"
            severity failure;
          pooled(l) := '1';
        end if;
        if Pool_Pop = '1' and Pool_Label <= LABELS_G then
          pooled(to_integer(Pool_Label)) := '0';
        end if;
      end if;
    end if;
  end process;
  -- pragma translate_on

  Mc_Ready  <= ready_r;
  Ret_Push  <= ret_r;
  Ret_Label <= ret_lab_r;
  Out_Region <= s1_region;
  Out_Frame  <= s1_frame;
  Out_Feat   <= s1_feat;
end architecture;
