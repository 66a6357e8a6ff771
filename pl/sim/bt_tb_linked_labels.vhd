-- SPDX-License-Identifier: MIT
-- bt_tb_linked_labels: bt_linked_labels (the one-copy build, registered words) alone, on the ordering
-- contract between its two queues: a join queued before a label's finish must be carried out before
-- that finish, even while the join waits behind new-label notices (which a finished label may pass:
-- bt_linked_labels' fin_go). The stimulus:
--   1. labels a, f and N_NOTICES more are taken from the pool; the notices of a and f are queued and
--      written;
--   2. with the command queue reported full (Mc_Ready = '0': no operation starts) the join queue gets
--      the N_NOTICES notices and then the join (a, f), and f is pushed into the finished queue;
--   3. Mc_Ready returns; later a finishes, then the frame's end marker.
-- With N_NOTICES = 2 the join waits in a head register when f is pushed (its mark), with 8 in the
-- queue behind the four head registers (the count of joins queued before the push).
-- Expected, from the label rule (thesis 3.3: a join unites two subsets; a region leaves when its last
-- label has finished): f is no region of its own, so no SEND names f; exactly one region leaves (a's
-- subset, {a, f}), named a, then the frame marker. The commands are checked as they leave.
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_tb_linked_labels is
  generic (
    N_NOTICES : positive := 8;
    STALL     : boolean  := true   -- step 2 with the command queue full (else all at the unit's pace)
  );
end entity;

architecture sim of bt_tb_linked_labels is
  constant LABELS_C : positive := 64;
  constant LW_C     : positive := bits_for(LABELS_C);
  signal clk : std_logic := '0';
  signal rst : std_logic := '1';
  signal done : boolean := false;
  signal jq_push, jq_valid, jq_pop, jq_full, jq_push_join : std_logic := '0';
  signal jq_din, jq_dout : std_logic_vector(31 downto 0) := (others => '0');
  signal fq_push, fq_valid, fq_pop, fq_full : std_logic := '0';
  signal fq_din, fq_dout : std_logic_vector(LW_C - 1 downto 0) := (others => '0');
  signal fq_head : label_t;
  signal pool_valid, pool_pop : std_logic := '0';
  signal pool_label : label_t;
  signal mc_cmd : mcmd_t;
  signal mc_label, mc_rellabel : label_t;
  signal mc_rel, mc_ready, ret_push : std_logic := '0';
  signal ret_label : label_t := (others => '0');
  signal dbg : ll_debug_t;
  signal lab_a, lab_f : label_t := (others => '0');
  signal regions, sends_f, frames : natural := 0;
  signal region_lab : label_t := (others => '0');
begin
  clk <= not clk after 5 ns when not done;

  u_jq : entity work.bt_fifo
    generic map (WIDTH_G => 32, DEPTH_G => 32)
    port map (Clk => clk, Rst => rst, In_Push => jq_push, In_Data => jq_din, In_Full => jq_full,
              Out_Valid => jq_valid, Out_Data => jq_dout, Out_Pop => jq_pop, Level => open);
  u_fq : entity work.bt_fifo
    generic map (WIDTH_G => LW_C, DEPTH_G => 32)
    port map (Clk => clk, Rst => rst, In_Push => fq_push, In_Data => fq_din, In_Full => fq_full,
              Out_Valid => fq_valid, Out_Data => fq_dout, Out_Pop => fq_pop, Level => open);
  fq_head <= resize(unsigned(fq_dout), 16);

  dut : entity work.bt_linked_labels
    generic map (LABELS_G => LABELS_C, DS_RD_REG_G => true, ONE_COPY_G => true)
    port map (Clk => clk, Rst => rst, Jq_Valid => jq_valid, Jq_Data => jq_dout, Jq_Pop => jq_pop,
              Jq_PushJoin => jq_push_join, Fq_Push => fq_push, Fq_Valid => fq_valid, Fq_Label => fq_head,
              Fq_Pop => fq_pop, Pool_Valid => pool_valid, Pool_Label => pool_label, Pool_Pop => pool_pop,
              Pool_InUse => open, Mc_Cmd => mc_cmd, Mc_Label => mc_label, Mc_Rel => mc_rel,
              Mc_RelLabel => mc_rellabel, Mc_Ready => mc_ready, Ret_Push => ret_push, Ret_Label => ret_label,
              Dbg => dbg, Mon_Hazard => open);

  -- the command queue's side: a freed label returns to the pool a clock after its command
  p_ret : process (clk)
  begin
    if rising_edge(clk) then
      ret_push <= mc_rel;
      ret_label <= mc_rellabel;
    end if;
  end process;

  -- the commands as they leave
  p_mon : process (clk)
  begin
    if rising_edge(clk) and rst = '0' then
      if mc_cmd = MC_SEND_S or mc_cmd = MC_MERGE_SEND_S then
        regions <= regions + 1;
        region_lab <= mc_label;
        if mc_cmd = MC_SEND_S and mc_label = lab_f then
          sends_f <= sends_f + 1;
          report "bt_tb_linked_labels: f (" & integer'image(to_integer(lab_f))
                 & ") sent as a region of its own: its finish went before the join (a, f)" severity error;
        end if;
      elsif mc_cmd = MC_FRAME_S then
        frames <= frames + 1;
      end if;
    end if;
  end process;

  p_stim : process
    type labs_t is array (0 to N_NOTICES + 1) of label_t;
    variable labs : labs_t;
    procedure tick is
    begin
      wait until rising_edge(clk);
    end procedure;
    procedure push_join(a, b : label_t) is
    begin
      jq_din <= std_logic_vector(a) & std_logic_vector(b);
      jq_push <= '1';
      if b /= 0 then jq_push_join <= '1'; end if;
      tick;
      jq_push <= '0'; jq_push_join <= '0';
    end procedure;
    procedure push_fin(l : label_t) is
    begin
      fq_din <= std_logic_vector(l(LW_C - 1 downto 0));
      fq_push <= '1';
      tick;
      fq_push <= '0';
    end procedure;
  begin
    rst <= '1';
    for i in 1 to 4 loop tick; end loop;
    rst <= '0';
    mc_ready <= '1';
    for i in labs'range loop
      while pool_valid /= '1' loop tick; end loop;
      labs(i) := pool_label;
      pool_pop <= '1';
      tick;
      pool_pop <= '0';
      tick;
    end loop;
    lab_a <= labs(0); lab_f <= labs(1);
    push_join(labs(0), (others => '0'));
    push_join(labs(1), (others => '0'));
    for i in 1 to 20 loop tick; end loop;
    -- nothing starts now: the queues fill (four head registers, the rest in the queue)
    if STALL then
      mc_ready <= '0';
    end if;
    for i in 1 to 4 loop tick; end loop;
    for i in 2 to N_NOTICES + 1 loop
      push_join(labs(i), (others => '0'));
    end loop;
    push_join(labs(0), labs(1));
    push_fin(labs(1));
    for i in 1 to 10 loop tick; end loop;
    mc_ready <= '1';
    for i in 1 to 60 loop tick; end loop;
    push_fin(labs(0));
    push_fin((others => '0'));
    for i in 1 to 60 loop tick; end loop;
    assert sends_f = 0 report "bt_tb_linked_labels: f left as a region of its own" severity failure;
    assert regions = 1 report "bt_tb_linked_labels: " & integer'image(regions) & " regions left, not 1"
      severity failure;
    assert region_lab = labs(0) report "bt_tb_linked_labels: the region left under label "
      & integer'image(to_integer(region_lab)) & ", not a = " & integer'image(to_integer(labs(0)))
      severity failure;
    assert frames = 1 report "bt_tb_linked_labels: no frame marker" severity failure;
    report "bt_tb_linked_labels: done, " & integer'image(N_NOTICES) & " notices, 1 region (a = "
      & integer'image(to_integer(labs(0))) & ", f = " & integer'image(to_integer(labs(1))) & ")";
    done <= true;
    wait;
  end process;
end architecture;
