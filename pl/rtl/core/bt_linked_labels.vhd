-- SPDX-License-Identifier: MIT
-- bt_linked_labels: the equivalence handling (thesis 3.3 and 3.4, linked labels).
-- The disjoint set of labels in use is a doubly linked list per region with a
-- master pointer in every element, held in a true dual-port RAM; the finished
-- flag of each master lives in the same word. A Mealy state machine (the states
-- of thesis figure 3.8) creates subsets for new labels, unites subsets (the
-- second list is inserted behind the first master), keeps a finished master as
-- master of a union, removes one of two finished masters, shrinks subsets by
-- their finished labels and removes a subset when its last label is done. A
-- child that finishes before its master becomes the master's accumulator (the
-- thesis exchanges the master instead, walking the list: kept for
-- DS_RD_REG_G = false); the accumulator is merged into the master when that
-- finishes; a chain of finished children that leave in list order is removed
-- without reading each child's word (closeGap hands on the word it writes).
-- It drives bt_merge_features / bt_merge_deferred
-- (store to buffer A/B, merge, send out) so that features are only ever merged
-- between two finished labels, into the master, and returns labels to the
-- free-label pool. Joins take priority over finished labels; a finished label may go
-- before new-label notices at the join queue's head (beside them, through the other port)
-- unless a join queued before its finish still waits: such a join may name it (the unit
-- counts the joins queued before the last finished-queue push and marks those in its head
-- registers; Fq_Push, fin_go).
-- The free-label pool is a counter of never-used labels plus a queue of
-- returned ones, so the start-up state takes one clock instead of one per label;
-- its head waits in a register for the first pass. The heads of the join queue
-- and of the finished queue wait in registers too (a dispatch then starts from
-- flip-flops, not from the queues' block-RAM outputs).
-- With DS_RD_REG_G (the default) the RAM's read words pass a register before any
-- decision: a state that reads is followed by one wait clock, and the next state
-- works on registers only (the block RAM's clock-to-output time would otherwise
-- start the slowest path). Without it, a word is used in the clock after its
-- read, as in the thesis: a slower clock, but fewer clocks per operation.
-- With DS_RD_REG_G, three kinds of chains overlap the next operation's reads with
-- the current one (issue 28): one-label finishes streamed one a clock (the next
-- finished label's word read beside the last one's), singletons joined into the
-- set of the join before one a clock (fastJoin: the set's master and first child
-- held in registers until fastFlush), and, with ONE_COPY_G, finished children of
-- the master of the removal before removed without reading the master (its word
-- kept while no write reaches it), two clocks a child in list order from the
-- tail. Look-ahead registers of four join-queue and three finished-queue entries
-- supply the labels to read; a chain decides on flags registered beside the
-- read registers, and anything else goes the general way.
-- Doc: docs/pl/core.md, docs/pl/equivalence.md (section 6)
library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.bt_core_pkg.all;

entity bt_linked_labels is
  generic (
    LABELS_G    : positive := 512;
    DS_RD_REG_G : boolean  := true;  -- register the disjoint-set RAM's words (see above)
    MONITOR_G   : boolean  := false; -- the RAM's collision check as logic on Mon_Hazard
    -- the one-copy feature RAM (bt_merge_deferred): commands wait in a queue, so a label leaves for
    -- the pool only when the queue has carried out the commands issued before it was freed
    ONE_COPY_G  : boolean  := false
  );
  port (
    Clk        : in  std_logic;
    Rst        : in  std_logic;
    -- join queue: (a, b), b = 0 announces the new label a
    Jq_Valid   : in  std_logic;
    Jq_Data    : in  std_logic_vector(31 downto 0);
    Jq_Pop     : out std_logic;
    -- a join (b /= 0, not a notice) is pushed into the join queue in this clock: the unit counts the
    -- joins in the queue (a join queued before a label finished must be carried out before its finish)
    Jq_PushJoin : in std_logic;
    -- a label is pushed into the finished queue in this clock: the joins queued before it (counted
    -- then) are the only ones that may name a finished label in the queue; a finished label may go
    -- before the joins queued after the last such push (fin_go)
    Fq_Push    : in  std_logic;
    -- finished queue: a finished label, or 0 for a frame's end marker
    Fq_Valid   : in  std_logic;
    Fq_Label   : in  label_t;
    Fq_Pop     : out std_logic;
    -- free-label pool for the first pass
    Pool_Valid : out std_logic;
    Pool_Label : out label_t;
    Pool_Pop   : in  std_logic;
    Pool_InUse : out unsigned(15 downto 0);
    -- merge-features control
    Mc_Cmd     : out mcmd_t;
    Mc_Label   : out label_t;
    -- ONE_COPY_G: the label freed in the command's clock (to the queue, beside the command), room
    -- in the queue for an operation's commands (else no operation starts), and the labels the queue
    -- returns to the pool
    Mc_Rel     : out std_logic;
    Mc_RelLabel : out label_t;
    Mc_Ready   : in  std_logic := '1';
    Ret_Push   : in  std_logic := '0';
    Ret_Label  : in  label_t := (others => '0');
    Dbg        : out ll_debug_t;
    Mon_Hazard : out std_logic := '0'  -- MONITOR_G: the disjoint-set RAM's ports collided (bt_ram_tdp)
  );
end entity;

architecture rtl of bt_linked_labels is
  constant LW_C : positive := bits_for(LABELS_G);
  -- a master's word also counts its subset (saturating; only a hint for which list to walk in a
  -- union), in as many bits as still fit a 36-bit block-RAM word
  function size_bits(lw : positive) return positive is
  begin
    if 3 * lw + 1 + 5 <= 36 then
      return 5;
    end if;
    return 3;
  end function;
  constant SW_C : positive := size_bits(LW_C);
  constant DW_C : positive := 3 * LW_C + 1 + SW_C;

  type word_t is record
    nxt, prv, mst : label_t;
    fin           : std_logic;
    size          : unsigned(SW_C - 1 downto 0);
  end record;
  constant WORD_NONE_C : word_t := ((others => '0'), (others => '0'), (others => '0'), '0', (others => '0'));

  function pack(w : word_t) return std_logic_vector is
  begin
    return std_logic_vector(w.size) & w.fin & std_logic_vector(w.mst(LW_C - 1 downto 0))
           & std_logic_vector(w.prv(LW_C - 1 downto 0)) & std_logic_vector(w.nxt(LW_C - 1 downto 0));
  end function;

  -- a master's word b is kept before a: b finished and a not, else the larger subset
  function keeps_b(a, b : word_t) return std_logic is
  begin
    if (b.fin = '1' and a.fin = '0') or (a.fin = b.fin and a.size < b.size) then
      return '1';
    end if;
    return '0';
  end function;

  function sat_add(a, b : unsigned(SW_C - 1 downto 0)) return unsigned is
    variable t : unsigned(SW_C downto 0);
  begin
    t := resize(a, SW_C + 1) + resize(b, SW_C + 1);
    if t(SW_C) = '1' then
      return to_unsigned(2 ** SW_C - 1, SW_C);
    end if;
    return t(SW_C - 1 downto 0);
  end function;

  -- two labels alike, on the bits a label of this unit has (the words' fields are resized)
  function same_lab(a, b : label_t) return std_logic is
  begin
    if a(LW_C - 1 downto 0) = b(LW_C - 1 downto 0) then
      return '1';
    end if;
    return '0';
  end function;

  function unpack(d : std_logic_vector(DW_C - 1 downto 0)) return word_t is
    variable w : word_t;
  begin
    w.nxt := resize(unsigned(d(LW_C - 1 downto 0)), 16);
    w.prv := resize(unsigned(d(2 * LW_C - 1 downto LW_C)), 16);
    w.mst := resize(unsigned(d(3 * LW_C - 1 downto 2 * LW_C)), 16);
    w.fin := d(3 * LW_C);
    w.size := unsigned(d(DW_C - 1 downto 3 * LW_C + 1));
    return w;
  end function;

  function mk(nxt, prv, mst : label_t; fin : std_logic; size : unsigned(SW_C - 1 downto 0)) return word_t is
  begin
    return (nxt => nxt, prv => prv, mst => mst, fin => fin, size => size);
  end function;

  function mk(nxt, prv, mst : label_t; fin : std_logic) return word_t is
  begin
    return mk(nxt, prv, mst, fin, (SW_C - 1 downto 0 => '0'));
  end function;

  -- the word of a new subset of one label
  function subset1(l : label_t) return word_t is
  begin
    return mk((others => '0'), (others => '0'), l, '0', to_unsigned(1, SW_C));
  end function;

  type reg_t is record
    state      : ll_state_t;
    ja, jb, f  : label_t;
    ma, mb     : label_t;     -- masters, then A (kept) and B (joined into A)
    ea, eb     : word_t;
    ef, em, en : word_t;
    m          : label_t;
    fm         : std_logic;
    c          : label_t;
    new_master : label_t;
    buf_child  : label_t;
    last_b     : label_t;
    first_fin  : std_logic;
    next_new   : natural range 0 to LABELS_G;
    jh_v       : std_logic;   -- join-queue head
    jh_d       : std_logic_vector(31 downto 0);
    fh_v       : std_logic;   -- finished-queue head
    fh_l       : label_t;
    head_v     : std_logic;   -- the pool's head, offered to the first pass
    head_lab   : label_t;
    rel2_v     : std_logic;
    rel2       : label_t;
    in_use     : natural range 0 to LABELS_G;
    rd_wait    : std_logic;   -- a read was issued: its words reach the registers in this clock
    f_on_b     : std_logic;   -- the finished label's word was read through port B
    pend_cmd   : mcmd_t;      -- a store command held back to the wait clock
    pend_lab   : label_t;
    -- compares made when their operands are registered, for the states after (timing)
    prv_is_m   : std_logic;   -- ef.prv = m: the finished child follows its master
    ef_last    : std_logic;   -- ef.nxt = 0: ... and is the last element
    jh_new     : std_logic;   -- the join-queue head is a new-label notice (b = 0)
    fh_end     : std_logic;   -- the finished-queue head is a frame's end marker (0)
    fh2_v      : std_logic;   -- the finished queue's entry behind the head (its next read)
    fh2_l      : label_t;
    fh2_end    : std_logic;
    fh3_v      : std_logic;
    fh3_l      : label_t;
    fh3_end    : std_logic;
    sp         : std_logic;   -- the head's word was read in the last clock (a streamed finish)
    st_def     : std_logic;   -- a streamed finish: its store into buffer A is not issued yet
    jh2_v      : std_logic;   -- the join queue's two entries behind the head
    jh2_d      : std_logic_vector(31 downto 0);
    jh2_new    : std_logic;
    jh3_v      : std_logic;
    jh3_d      : std_logic_vector(31 downto 0);
    jh3_new    : std_logic;
    jh4_v      : std_logic;   -- a fourth, so that the queue is read whenever it was not full
    jh4_d      : std_logic_vector(31 downto 0);
    jh4_new    : std_logic;
    -- a join in a head register queued before the last finished-queue push (it may name a finished
    -- label: no finished label goes before it)
    jh_b, jh2_b, jh3_b, jh4_b : std_logic;
    -- a chain of singletons joined into one set (fastJoin): the set's master and its word, its first
    -- child and that child's next element; in the chain the master's and the first child's words are
    -- held here and written when the chain ends (hd)
    hj         : std_logic;   -- checkMasterFlags joined a singleton (B) into a set with children (A)
    hm, hc, hcn : label_t;
    hw         : word_t;
    hd         : std_logic;
    sj         : std_logic_vector(1 downto 0);  -- the word of the head of two clocks later was read
    sp2        : std_logic;   -- closeGap read the next finished label's word (port B) for a chain
    pb         : std_logic;   -- closeGap finds the previous element's word in the port-B register
    nd         : std_logic;   -- en is the next element's word, not yet written (a chain goes on)
    emv        : std_logic;   -- em is m's word as the RAM has it (no write to m since checkMasterFin)
    -- the same tests on ef, set where a chain hands its word on (fwd): its previous element is its
    -- master, its master is m, it is the last element, its previous element is the next clock's head
    ef_pm, ef_mm, ef_l0, ef_ph : std_logic;
    nbq        : std_logic;   -- closeGap finds the next element's word in the port-B register
    -- the RAM's writes of the last clock (emv: a write to m ends it)
    wae, wbe   : std_logic;
    wa, wb     : label_t;
    enk        : std_logic;   -- checkMasterFin keeps en (checkFinished wrote it back, read nothing)
    fast_join  : std_logic;   -- two masters, the one to join (B) alone, the kept one (A) with a child
                              -- whose word was read beside the hold (see checkMasters)
  end record;
  constant REG_INIT_C : reg_t := (
    state => STARTUP_S, ja => (others => '0'), jb => (others => '0'), f => (others => '0'),
    ma => (others => '0'), mb => (others => '0'), ea => WORD_NONE_C, eb => WORD_NONE_C, ef => WORD_NONE_C,
    em => WORD_NONE_C, en => WORD_NONE_C, m => (others => '0'), fm => '0', c => (others => '0'),
    new_master => (others => '0'), buf_child => (others => '0'), last_b => (others => '0'), first_fin => '0',
    next_new => 0, jh_v => '0', jh_d => (others => '0'), fh_v => '0', fh_l => (others => '0'), head_v => '0', head_lab => (others => '0'), rel2_v => '0', rel2 => (others => '0'), in_use => 0, rd_wait => '0',
    f_on_b => '0', pend_cmd => MC_NONE_S, pend_lab => (others => '0'), prv_is_m => '0', ef_last => '0',
    jh_new => '0', fh_end => '0', fh2_v => '0', fh2_l => (others => '0'), fh2_end => '0', fh3_v => '0', fh3_l => (others => '0'),
    fh3_end => '0', sp => '0',
    st_def => '0', jh2_v => '0', jh2_d => (others => '0'), jh2_new => '0', jh3_v => '0',
    jh3_d => (others => '0'), jh3_new => '0', jh4_v => '0', jh4_d => (others => '0'), jh4_new => '0',
    jh_b => '0', jh2_b => '0', jh3_b => '0', jh4_b => '0',
    hj => '0', hm => (others => '0'),
    hc => (others => '0'), hcn => (others => '0'), hw => WORD_NONE_C, hd => '0', sj => "00",
    sp2 => '0', pb => '0', nd => '0', enk => '0', emv => '0', ef_pm => '0', ef_mm => '0', ef_l0 => '0',
    ef_ph => '0', nbq => '0', wae => '0', wbe => '0',
    wa => (others => '0'), wb => (others => '0'),
    fast_join => '0');
  -- the registers keep a label's LW_C bits only: every label is below 2^LW_C, and without this
  -- synthesis keeps the upper bits as flip-flops (fed by multiplexers it cannot prove constant) and
  -- every label compare and multiplexer at their full 16 bits
  function lt(l : label_t) return label_t is
  begin
    return resize(l(LW_C - 1 downto 0), 16);
  end function;

  function wt(w : word_t) return word_t is
    variable t : word_t := w;
  begin
    t.nxt := lt(w.nxt); t.prv := lt(w.prv); t.mst := lt(w.mst);
    return t;
  end function;

  function trim(v : reg_t) return reg_t is
    variable t : reg_t := v;
  begin
    t.ja := lt(v.ja); t.jb := lt(v.jb); t.f := lt(v.f); t.ma := lt(v.ma); t.mb := lt(v.mb);
    t.ea := wt(v.ea); t.eb := wt(v.eb); t.ef := wt(v.ef); t.em := wt(v.em); t.en := wt(v.en);
    t.m := lt(v.m); t.c := lt(v.c); t.new_master := lt(v.new_master); t.buf_child := lt(v.buf_child);
    t.last_b := lt(v.last_b); t.fh_l := lt(v.fh_l); t.fh2_l := lt(v.fh2_l); t.fh3_l := lt(v.fh3_l);
    t.wa := lt(v.wa); t.wb := lt(v.wb);
    t.hm := lt(v.hm); t.hc := lt(v.hc); t.hcn := lt(v.hcn); t.hw := wt(v.hw); t.head_lab := lt(v.head_lab); t.rel2 := lt(v.rel2);
    t.pend_lab := lt(v.pend_lab);
    return t;
  end function;

  -- a queue's look-ahead registers (the join queue's four, the finished queue's three and an unused
  -- fourth), as the refill sees them: valid, the entry (a finished label in the low 16 bits), its
  -- notice / end-marker bit, its mark (the join queue's: queued before the last finished-queue push)
  type la_entry_t is record
    v : std_logic;
    d : std_logic_vector(31 downto 0);
    z : std_logic;
    b : std_logic;
  end record;
  constant LA_NONE_C : la_entry_t := ('0', (others => '0'), '0', '0');
  type la_regs_t is array (0 to 3) of la_entry_t;

  -- the look-ahead registers 0 to last after a clock: moved up by sh entries (0 or 1: the head was
  -- taken or empty; the last one then empty, its entry kept), the entry read from the queue (t, when
  -- t.v) in the first empty one, every mark set when mark = '1' (a label was pushed into the finished
  -- queue in the last clock: every join then was queued before it). The join queue and the finished
  -- queue (last = 3, 2) share it: one refill rule, and the caller forms both outcomes of sh from the
  -- registers and chooses by the pop last (timing)
  function la_refill(q : la_regs_t; last : natural range 0 to 3; sh : natural range 0 to 1; t : la_entry_t;
                     mark : std_logic) return la_regs_t is
    variable n : la_regs_t := q;
    variable put : boolean := t.v = '1';
  begin
    for i in 0 to 3 loop
      if i <= last then
        if i + sh <= last then
          n(i) := q(i + sh);
        else
          n(i).v := '0'; n(i).b := '0';
        end if;
        if put and n(i).v = '0' then
          n(i) := t; put := false;
        end if;
      end if;
    end loop;
    if put then
      n(last) := t;  -- (never: the queue is read only when the last entry was empty at the clock's start)
    end if;
    if mark = '1' then
      for i in 0 to 3 loop
        n(i).b := '1';
      end loop;
    end if;
    return n;
  end function;

  signal r, rin : reg_t := REG_INIT_C;
  signal a_q, b_q : std_logic_vector(DW_C - 1 downto 0) := (others => '0');  -- registered read words
  signal a_w, b_w : std_logic_vector(DW_C - 1 downto 0);                      -- the words the states see
  signal q_hold   : std_logic;  -- the read registers keep their words for the next state
  -- checkMasterFlags' choice (B's master is kept) for the words in a_q / b_q, compared on the RAM's
  -- outputs beside the read registers (the compare would otherwise come before the RAM address)
  signal swap_q   : std_logic := '0';
  -- likewise: both words finished, and each word's next pointer 0
  signal fin2_q, a_last_q, b_last_q : std_logic := '0';
  signal a_acc0_q, b_acc0_q : std_logic := '1';  -- the word's previous field is 0 (a master: no accumulator)
  -- the masters compared in the wait clock, with the labels the read was issued for (checkMasters:
  -- one subset already, each label its own master; checkFinished: the finished label is a master)
  signal same_m_q, a_mja_q, b_mjb_q, a_mf_q, b_mf_q : std_logic := '0';
  -- the label port A was given in the last clock: the word on its output is that label's (a_mf_q
  -- compares the word's master with it; a streamed finish's read is issued before the label is r.f)
  signal aa_i, ra_r : label_t := (others => '0');
  -- a finished child's tests on its word, beside the read registers (checkFinished decides on flags):
  -- its previous element is its master; its master is the one em holds (m)
  signal a_pm_q, b_pm_q, a_mm_q, b_mm_q : std_logic := '0';
  -- with the read register, a finished child that leaves its subset while the master still grows
  -- becomes the master's accumulator (the master's previous field, otherwise 0, points to it; later
  -- such children are merged into it; it is merged into the master when that finishes), instead of
  -- becoming the master itself (the thesis' master exchange walks the whole list)
  constant ACC_C : boolean := DS_RD_REG_G;
  -- the accumulators' registers, beside the record (see docs/synthesis.md: GHDL 2.0's synthesis)
  signal acc_pend_r, acc_pend_n : std_logic := '0';  -- a union left an accumulator to merge (src into dst)
  signal acc_src_r, acc_src_n, acc_dst_r, acc_dst_n : label_t := (others => '0');
  signal acc_send_r, acc_send_n : std_logic := '0';  -- ... and the merged record leaves as a region
  signal m_acc0_r, m_acc0_n : std_logic := '1';      -- the finished child's master has no accumulator
  -- closeGap went on with the next finished label, the child's previous element: its word is the one
  -- closeGap wrote (in ef), checkFinished needs no read (a chain of children that finish in list order)
  signal fwd_r, fwd_n : std_logic := '0';
  -- ONE_COPY_G: the queue heads, valid and the command queue with room (registered: Mc_Ready stays
  -- off the dispatch's paths)
  signal jh_ok_r, jh_ok_n, fh_ok_r, fh_ok_n : std_logic := '0';
  -- the joins in the join queue (pushed, not yet in the head registers): what pc_r is set to
  signal jc_r, jc_n : unsigned(LW_C + 1 downto 0) := (others => '0');
  signal pj_r : std_logic := '0';  -- Jq_PushJoin, registered (a join that matters is a row older)
  signal tkj_r, tkj_n : std_logic := '0';  -- a join left the queue for the head registers
  -- the joins in the join queue queued before the last finished-queue push (pz: that count is 0),
  -- and Fq_Push registered (fin_go: neither the queue nor a head register holds such a join)
  signal pc_r, pc_n : unsigned(LW_C + 1 downto 0) := (others => '0');
  signal pz_r, pz_n : std_logic := '1';
  signal pf_r : std_logic := '0';
  -- a marked join in a head register (a mark on a notice or an empty entry means nothing: the marks are
  -- set without looking at the entries, which keeps the join queue's block-RAM output off their logic),
  -- or a join there in the clock after a finished-queue push (its marks reach the registers then):
  -- registered from the registers, so a clock late: a join taken from the queue is counted until the
  -- clock after the one it reaches a head register in, and a finished label starts two clocks after
  -- its push at the earliest (the queue, then the head register), when the marks of its push are in
  signal ab_r, ab_n : std_logic := '0';
  function wait_flag return std_logic is
  begin
    if DS_RD_REG_G then
      return '1';
    end if;
    return '0';
  end function;
  constant WAIT_C : std_logic := wait_flag;  -- a read is followed by a wait clock
  -- streamed one-label finishes (with the read register): while a finished label's word is on its
  -- way, the next finished label's word is read too; when the first is a region of one label (a SEND,
  -- which writes no word) the second is checked in the next clock, one finish a clock
  constant STREAM_C : boolean := DS_RD_REG_G;
  -- a chain of finished children removed in list order from the tail takes two clocks a child
  -- (checkFinished: its store; closeGap: its ADD and the write of the previous element, whose word was
  -- read in the closeGap before): the one-copy build (its ADD needs no STORE_B first)
  constant FASTREM_C : boolean := STREAM_C and ONE_COPY_G;

  signal a_addr, b_addr : natural range 0 to LABELS_G;
  signal a_we, b_we     : std_logic;
  signal a_wr, b_wr, a_rd, b_rd : std_logic_vector(DW_C - 1 downto 0);
  -- returned-label queue
  signal fl_push, fl_valid, fl_pop, fl_full : std_logic;
  signal fl_din, fl_dout : std_logic_vector(LW_C - 1 downto 0);
  -- the label freed in this clock (to the pool, or with ONE_COPY_G to the command queue)
  signal rl_push : std_logic;
  signal rl_lab  : std_logic_vector(LW_C - 1 downto 0);
  signal mc_rel_r : std_logic := '0';
  signal mc_rlab_r : label_t := (others => '0');
  signal jq_pop_i, fq_pop_i : std_logic;
  signal cmd_i : mcmd_t;
  signal cmd_lab_i : label_t;
  signal mc_cmd_r  : mcmd_t := MC_NONE_S;
  signal mc_lab_r  : label_t := (others => '0');
  signal dbg_i : ll_debug_t;
  signal pool_lab_i : label_t;
  signal pool_v_i : std_logic;
begin
  u_ds_ram : entity work.bt_ram_tdp
    generic map (WIDTH_G => DW_C, DEPTH_G => LABELS_G + 1, MONITOR_G => MONITOR_G)
    port map (Clk => Clk, A_Addr => a_addr, A_We => a_we, A_Wr => a_wr, A_Rd => a_rd,
              B_Addr => b_addr, B_We => b_we, B_Wr => b_wr, B_Rd => b_rd, Hazard => Mon_Hazard);

  u_free_labels : entity work.bt_fifo
    generic map (WIDTH_G => LW_C, DEPTH_G => LABELS_G)
    port map (Clk => Clk, Rst => Rst, In_Push => fl_push, In_Data => fl_din, In_Full => fl_full,
              Out_Valid => fl_valid, Out_Data => fl_dout, Out_Pop => fl_pop, Level => open);

  assert not ONE_COPY_G or DS_RD_REG_G
    report "bt_linked_labels: ONE_COPY_G needs DS_RD_REG_G (bounded operations): build DS_RD_REG_G = false with ONE_COPY_G = false"
    severity failure;
  fl_push <= Ret_Push when ONE_COPY_G else rl_push;
  fl_din  <= std_logic_vector(Ret_Label(LW_C - 1 downto 0)) when ONE_COPY_G else rl_lab;

  a_w <= a_q when DS_RD_REG_G else a_rd;
  b_w <= b_q when DS_RD_REG_G else b_rd;

  -- pool head (a register): refilled when empty or taken, with a returned label first, else the next
  -- never-used one
  pool_v_i   <= r.head_v;
  pool_lab_i <= r.head_lab;
  fl_pop     <= '1' when (r.head_v = '0' or Pool_Pop = '1') and fl_valid = '1' else '0';

  p_comb : process (all)
    variable v        : reg_t;
    variable aa, ba   : label_t;
    variable awe, bwe : std_logic;
    variable aw, bw   : word_t;
    variable e1, e2, ec, ep : word_t;
    variable cmd      : mcmd_t;
    variable cmd_lab  : label_t;
    variable rel      : std_logic;
    variable rel_lab  : label_t;
    variable ret      : std_logic;
    variable jpop, fpop, disp : std_logic;
    variable jq_v, fq_v : std_logic;
    variable jq_d : std_logic_vector(31 downto 0);
    variable fq_l : label_t;
    variable hold : std_logic;
    variable sw, fin2, b_alone : std_logic;
    variable same, a_m, b_m : std_logic;
    variable acc_a, acc_b, acc0 : std_logic;
    variable acc_n : label_t;
    variable acc_pend_v, acc_send_v, m_acc0_v : std_logic;
    variable acc_src_v, acc_dst_v : label_t;
    variable fwd_v : std_logic;
    variable mop : mcmd_t;
    variable fq_take, jq_take, jq_new, fq_end : std_logic;
    variable nb : label_t;
    variable fj_ok, fj_same : std_logic;
    variable nb2 : label_t;
    variable jc : unsigned(LW_C + 1 downto 0);
    -- a finished label may start (or a stream of them go on) now: no join that may name it waits,
    -- and the join queue's head is no join (joins go first)
    variable fin_go : std_logic;
    variable pc : unsigned(LW_C + 1 downto 0);
    variable cont : std_logic;
    variable emv_eff : std_logic;
    variable enw : word_t;
    variable pm, mm, lst : std_logic;
    variable nn : label_t;  -- a join-queue entry's first label (a notice's new label)
    variable jsh, fsh : boolean;  -- the join / finished queue's head moves up (taken or empty)
    variable jt, ft : la_entry_t;  -- the entry read from the queue in this clock (its v: taken)
    variable jn : la_regs_t;  -- the look-ahead registers' next contents (the finished queue's: three)
    variable fn : la_regs_t;

    -- the next operation; when this clock leaves a RAM port free (and is no MERGE, which keeps the
    -- next clock free of reading commands), its first step happens right here: a new label's subset
    -- is written (either port), or the words of a join's two labels (both ports) or of a finished
    -- label (port A, else port B) are read; checkJoin and getFinished are then skipped
    procedure dispatch is
      variable free : boolean;
      variable na   : label_t;
      -- the finished label's word is read now (port B when on_b); its store leaves in the wait clock
      -- (with DS_RD_REG_G, else checkFinished issues it)
      procedure start_finished(on_b : boolean) is
      begin
        fpop := '1';
        v.f := fq_l;
        v.rd_wait := WAIT_C;
        v.pend_cmd := MC_STORE_A_S; v.pend_lab := fq_l;
        v.state := CHECK_FINISHED_S;
        if on_b then
          ba := fq_l; v.f_on_b := '1';
        else
          aa := fq_l;
        end if;
      end procedure;
    begin
      disp := '1';
      -- a port is free when this clock does not write through it (a dispatching state reads nothing)
      free := cmd /= MC_MERGE_S;
      na := resize(unsigned(jq_d(16 + LW_C - 1 downto 16)), 16);
      v.f_on_b := '0';
      if jq_v = '1' then
        jpop := '1';
        v.ja := na;
        v.jb := resize(unsigned(jq_d(LW_C - 1 downto 0)), 16);
        v.state := CHECK_JOIN_S;
        if free and r.jh_new = '1' then
          -- a new label is in no subset yet: no other access of this clock can touch it
          if awe = '0' then
            aa := na; awe := '1';
            aw := subset1(na);
            v.state := IDLE_S;
            -- unless a join queued before its finish waits, port B starts a finished label in the
            -- same clock (a field of dots: a new label and a finished one every two clocks; a row of
            -- teeth beside the removals of the row before); the new label is not it (it was in the pool)
            if fin_go = '1' and fq_v = '1' and r.fh_end = '0' and bwe = '0' then
              start_finished(true);
            end if;
          elsif bwe = '0' then
            ba := na; bwe := '1';
            bw := subset1(na);
            v.state := IDLE_S;
          end if;
        elsif free and awe = '0' and bwe = '0' then
          aa := na; ba := v.jb; v.rd_wait := WAIT_C;
          v.state := CHECK_MASTERS_S;
        end if;
      elsif fq_v = '1' then
        fpop := '1';
        v.f := fq_l;
        v.state := GET_FINISHED_S;
        if free and r.fh_end = '0' then
          if awe = '0' and bwe = '0' then
            start_finished(false);
          elsif bwe = '0' and same_lab(aa, fq_l) = '0' then
            start_finished(true);
          end if;
        end if;
      else
        v.state := IDLE_S;
      end if;
    end procedure;

    -- the end of a union: an accumulator left to merge first, else the next operation
    procedure union_done is
    begin
      if acc_pend_v = '1' then  -- (v: checkMasterFlags may have set it in this clock)
        acc_pend_v := '0';
        v.state := ACC_STORE_A_S;
      else
        dispatch;
      end if;
    end procedure;

    procedure rd_a(addr : label_t) is
    begin
      aa := addr; v.rd_wait := WAIT_C;
    end procedure;

    procedure rd_b(addr : label_t) is
    begin
      ba := addr; v.rd_wait := WAIT_C;
    end procedure;

    -- a read whose word the state after the next one takes (the next state neither waits nor
    -- touches that label)
    procedure rd_b_early(addr : label_t) is
    begin
      ba := addr;
    end procedure;

    procedure wr_a(addr : label_t; w : word_t) is
    begin
      aa := addr; awe := '1'; aw := w;
    end procedure;

    procedure wr_b(addr : label_t; w : word_t) is
    begin
      ba := addr; bwe := '1'; bw := w;
    end procedure;

    -- the notice at the join queue's head: its new subset written through port B, the entry taken
    procedure notice_b is
    begin
      jpop := '1';
      wr_b(resize(unsigned(jq_d(16 + LW_C - 1 downto 16)), 16),
           subset1(resize(unsigned(jq_d(16 + LW_C - 1 downto 16)), 16)));
    end procedure;

    procedure command(c : mcmd_t; l : label_t) is
    begin
      cmd := c; cmd_lab := l;
    end procedure;

    procedure free_label(l : label_t) is
    begin
      rel := '1'; rel_lab := l;
    end procedure;
  begin
    -- read the queue heads here, so that they are in the sensitivity list of this process
    jq_v := r.jh_v; jq_d := r.jh_d; fq_v := r.fh_v; fq_l := r.fh_l;
    if ONE_COPY_G then
      -- no operation starts (and no chain goes on) while the command queue lacks room for its commands
      jq_v := jh_ok_r; fq_v := fh_ok_r;
    end if;
    v := r;
    acc_pend_v := acc_pend_r; acc_send_v := acc_send_r; m_acc0_v := m_acc0_r;
    acc_src_v := acc_src_r; acc_dst_v := acc_dst_r;
    fwd_v := '0';
    aa := (others => '0'); ba := (others => '0');
    awe := '0'; bwe := '0';
    aw := WORD_NONE_C; bw := WORD_NONE_C;
    cmd := MC_NONE_S; cmd_lab := (others => '0');
    rel := '0'; rel_lab := (others => '0');
    jpop := '0'; fpop := '0'; disp := '0';
    fin_go := '0';
    if pz_r = '1' and ab_r = '0' and (r.jh_v = '0' or r.jh_new = '1') then
      fin_go := '1';
    end if;
    hold := '0';
    e1 := unpack(a_w);
    ec := WORD_NONE_C;
    ep := WORD_NONE_C;
    e2 := unpack(b_w);
    v.rd_wait := '0';

    -- an if-chain, not a case: GHDL 2.0 writes a case on an enumeration without a default,
    -- from which Yosys would infer latches
    v.sp := '0';
    v.hj := '0';
    v.sj := r.sj(0) & '0';
    v.sp2 := '0';
    v.pb := '0';
    -- em stays m's word while no write reaches m (the writes of the last clock, compared here)
    emv_eff := r.emv;
    if (r.wae = '1' and same_lab(r.wa, r.m) = '1') or (r.wbe = '1' and same_lab(r.wb, r.m) = '1') then
      emv_eff := '0';
    end if;
    v.emv := emv_eff;
    if r.rd_wait = '1' then
        -- the words read in the last clock are registered now; the state goes on next clock
        command(r.pend_cmd, r.pend_lab);
        v.pend_cmd := MC_NONE_S;
        v.pend_lab := (others => '0');
        -- a finished child: its previous element is read now, for closeGap two clocks later
        if r.state = CHECK_MASTER_FIN_S and r.prv_is_m = '0' then
          aa := r.ef.prv;
        end if;
        -- the chain of singleton joins starts: the second join's second label is read now
        if STREAM_C and r.state = FAST_JOIN_S and r.jh2_v = '1' and r.jh2_new = '0' then
          rd_b_early(resize(unsigned(r.jh2_d(LW_C - 1 downto 0)), 16));
          v.sj(0) := '1';
        end if;
        -- a child's neighbours are on their way (checkFinished with a known master): the finished
        -- queue's head is read beside them, for checkFinished right after closeGap
        if FASTREM_C and r.state = CLOSE_GAP_S and fq_v = '1' and r.fh_end = '0' then
          aa := fq_l;
          v.sp := '1';
        end if;
        -- a finished label's word is on its way: the next finished label's word is read beside it
        -- (port A is free in this clock, and nothing is written); it stays the queue's head
        if STREAM_C and r.state = CHECK_FINISHED_S and fq_v = '1' and r.fh_end = '0' then
          aa := fq_l;
          v.sp := '1';
        end if;

    elsif r.state = STARTUP_S then
        v.next_new := 0;
        v.in_use   := 0;
        dispatch;

    elsif r.state = IDLE_S then
        dispatch;

      -- ---------------------------------------------------------- union of subsets
    elsif r.state = CHECK_JOIN_S then
        if r.jb = 0 then
          wr_a(r.ja, subset1(r.ja));  -- a new subset of one label
          dispatch;
        else
          rd_a(r.ja);
          rd_b(r.jb);
          v.state := CHECK_MASTERS_S;
        end if;

    elsif r.state = CHECK_MASTERS_S then
        v.fast_join := '0';
        -- with the read register the compares come from flags set beside it in the wait clock
        if DS_RD_REG_G then
          same := same_m_q; a_m := a_mja_q; b_m := b_mjb_q;
        else
          same := '0'; a_m := '0'; b_m := '0';
          if e1.mst = e2.mst then same := '1'; end if;
          if e1.mst = r.ja then a_m := '1'; end if;
          if e2.mst = r.jb then b_m := '1'; end if;
        end if;
        if same = '1' then
          dispatch;  -- already in one subset
        elsif a_m = '1' and b_m = '1' and ((DS_RD_REG_G and a_last_q = '1' and b_last_q = '1'
                                            and a_acc0_q = '1' and b_acc0_q = '1')
                                           or (not DS_RD_REG_G and e1.nxt = 0 and e2.nxt = 0)) then
          -- two subsets of one element each (figure 3.9)
          wr_a(r.ja, mk(r.jb, (others => '0'), r.ja, e1.fin, sat_add(e1.size, e2.size)));
          wr_b(r.jb, mk((others => '0'), r.ja, r.ja, '0'));
          dispatch;
        elsif DS_RD_REG_G and a_m = '1' and b_m = '1' then
          -- both labels are masters: their words are the masters' words, so they stay in the read
          -- registers for checkMasterFlags instead of being read again (two clocks less a join)
          hold := '1';
          v.ma := r.ja;
          v.mb := r.jb;
          v.state := CHECK_MASTER_FLAGS_S;
          -- the kept master's first child (swap_q already tells which master is kept) is read now
          -- through port B; when B is alone, checkMasterFlags writes both masters and
          -- correctLastChild finds that word in b_q (one clock less than writing B after A)
          if swap_q = '1' then
            rd_b_early(e2.nxt);
            v.fast_join := a_last_q;
          else
            rd_b_early(e1.nxt);
            v.fast_join := b_last_q;
          end if;
        else
          rd_a(e1.mst);
          rd_b(e2.mst);
          v.ma := e1.mst;
          v.mb := e2.mst;
          v.state := CHECK_MASTER_FLAGS_S;
        end if;

    elsif r.state = CHECK_MASTER_FLAGS_S then
        -- e1, e2: the masters; a finished master is kept (A), the other joins it (B); between two
        -- masters alike the larger subset is kept, so that the shorter list is walked (with the read
        -- register, these decisions come from flags compared beside it: swap_q, fin2_q, *_last_q)
        if DS_RD_REG_G then
          sw := swap_q; fin2 := fin2_q;
          if swap_q = '1' then b_alone := a_last_q; else b_alone := b_last_q; end if;
        else
          sw := keeps_b(e1, e2); fin2 := e1.fin and e2.fin;
          b_alone := '0';  -- (only the read-register build reads the element to walk here)
        end if;
        if sw = '1' then
          v.ma := r.mb; v.ea := e2; v.mb := r.ma; v.eb := e1;
        else
          v.ea := e1; v.eb := e2;
        end if;
        -- the first element to walk (B's first child, else A's) is read now for the state after next
        -- (without the read register the next state reads it)
        if fin2 = '1' then
          command(MC_STORE_A_S, v.mb);   -- B's features into buffer A
          if DS_RD_REG_G then
            rd_b_early(v.eb.nxt);
          end if;
          v.state := JOIN_FIN_MASTERS_S;
        else
          -- the union's accumulator: A's, else B's when A still grows; two of them (or B's beside a
          -- finished A) are merged once the lists are joined (acc_pend)
          acc_n := (others => '0');
          if ACC_C then
            if sw = '1' then acc_a := b_acc0_q; acc_b := a_acc0_q; else acc_a := a_acc0_q; acc_b := b_acc0_q; end if;
            if acc_b = '1' then
              acc_n := v.ea.prv;
            elsif acc_a = '1' and v.ea.fin = '0' then
              acc_n := v.eb.prv;
            else
              acc_n := v.ea.prv;
              acc_pend_v := '1';
              acc_src_v := v.eb.prv;
              acc_send_v := '0';
              if v.ea.fin = '1' then
                acc_dst_v := v.ma;
              else
                acc_dst_v := v.ea.prv;
              end if;
            end if;
          end if;
          wr_a(v.ma, mk(v.mb, acc_n, v.ma, v.ea.fin, sat_add(v.ea.size, v.eb.size)));
          v.buf_child := v.ea.nxt;
          if DS_RD_REG_G and r.fast_join = '1' then
            -- B alone into A: B's word behind A's master word in the same clock; A's old first child
            -- (its word read by checkMasters, in b_q next clock) points back to B in correctLastChild
            wr_b(v.mb, mk(v.ea.nxt, v.ma, v.ma, '0'));
            v.last_b := v.mb;
            v.state := CORRECT_LAST_CHILD_S;
            -- the words as written: a chain of singletons joined into A may go on in fastJoin
            v.hm := v.ma; v.hc := v.mb; v.hcn := v.ea.nxt;
            v.hw := mk(v.mb, acc_n, v.ma, v.ea.fin, sat_add(v.ea.size, v.eb.size));
            if STREAM_C and acc_pend_v = '0' and v.ea.fin = '0' then
              v.hj := '1';
            end if;
            if (sw = '1' and b_last_q = '1') or (sw = '0' and a_last_q = '1') then
              -- A was alone too (both kept an accumulator, so figure 3.9 did not apply): no child to
              -- fix; the union ends in the next clock (no dispatch from this state)
              if acc_pend_v = '1' then
                acc_pend_v := '0';
                v.state := ACC_STORE_A_S;
              else
                v.state := IDLE_S;
              end if;
            end if;
          else
            if not DS_RD_REG_G then
              null;
            elsif b_alone = '0' then
              rd_b_early(v.eb.nxt);
            else
              rd_b_early(v.ea.nxt);
            end if;
            v.state := CORRECT_MASTERS_S;
          end if;
        end if;

    elsif r.state = CORRECT_MASTERS_S then
        if r.eb.nxt /= 0 then
          wr_a(r.mb, mk(r.eb.nxt, r.ma, r.ma, '0'));  -- B's first child: read by checkMasterFlags
          if not DS_RD_REG_G then
            rd_b(r.eb.nxt);
          end if;
          v.c := r.eb.nxt;
          v.new_master := r.ma;
          v.first_fin := '0';
          v.state := UPDATE_MASTERS_S;
        else
          wr_a(r.mb, mk(r.buf_child, r.ma, r.ma, '0'));
          if r.buf_child /= 0 then
            v.last_b := r.mb;                        -- A's first child: read by checkMasterFlags
            if not DS_RD_REG_G then
              rd_b(r.buf_child);
            end if;
            v.state := CORRECT_LAST_CHILD_S;
          else
            union_done;
          end if;
        end if;

    elsif r.state = JOIN_FIN_MASTERS_S then
        -- both masters finished (figure 3.11): B leaves, its children follow A
        wr_a(r.ma, mk(r.eb.nxt, (others => '0'), r.ma, '1', sat_add(r.ea.size, r.eb.size)));
        v.c := r.eb.nxt;                             -- its word was read by checkMasterFlags
        if not DS_RD_REG_G then
          rd_b(r.eb.nxt);
        end if;
        v.buf_child := r.ea.nxt;
        v.new_master := r.ma;
        v.first_fin := '1';
        command(MC_STORE_B_S, r.ma);
        free_label(r.mb);
        v.state := UPDATE_MASTERS_S;

    elsif r.state = UPDATE_MASTERS_S then
        ec := e2;
        if r.first_fin = '1' then
          command(MC_MERGE_S, r.new_master);
          ec.prv := r.new_master;
        end if;
        v.first_fin := '0';
        if DS_RD_REG_G then
          b_m := not b_last_q;
        else
          b_m := '0';
          if ec.nxt /= 0 then b_m := '1'; end if;
        end if;
        if b_m = '1' then  -- the walk goes on
          wr_a(r.c, mk(ec.nxt, ec.prv, r.new_master, '0'));
          rd_b(ec.nxt);
          v.c := ec.nxt;
        else
          wr_a(r.c, mk(r.buf_child, ec.prv, r.new_master, '0'));
          if r.buf_child /= 0 then
            rd_b(r.buf_child);
            v.last_b := r.c;
            v.state := CORRECT_LAST_CHILD_S;
          else
            union_done;
          end if;
        end if;

    elsif r.state = CORRECT_LAST_CHILD_S then
        wr_a(r.buf_child, mk(e2.nxt, r.last_b, e2.mst, e2.fin, e2.size));
        nb := resize(unsigned(jq_d(LW_C - 1 downto 0)), 16);
        if r.hj = '1' and jq_v = '1' and r.jh_new = '0' and same_lab(nb, r.buf_child) = '0' then
          -- a singleton was joined into a set with children, and the next join waits: its second
          -- label's word is read now (port B; port A writes another label), for fastJoin
          disp := '1';
          rd_b(nb);
          v.sj(0) := '1';
          v.hd := '0';
          v.state := FAST_JOIN_S;
        else
          union_done;
        end if;

      -- ---------------------------------------------------------- a chain of singleton joins
    elsif r.state = FAST_JOIN_S then
        -- the head (a, b): b's word was read two clocks ago (it is in the read register, sj(1)). When
        -- a is the set's master hm and b a singleton, b becomes hm's first child, as checkMasterFlags
        -- would link it (hm is kept: its subset is the larger), in one clock: the first child before
        -- it gets its last word (its back pointer to b), through port A; hm's word and b's (the new
        -- first child) stay in the registers until the chain ends (hd). Words not current in the RAM
        -- when the read was issued: hm's, the first child's and the one before (written in the last
        -- clock) — b among them is in hm's set, as is a b whose master field is hm: the join is
        -- carried out already. Port B reads the second label of the join that is the head two clocks
        -- later (not the label written through port A now). Anything else ends the chain: hm's and
        -- the first child's words are written, and the join goes the general way.
        nn := resize(unsigned(jq_d(16 + LW_C - 1 downto 16)), 16);
        nb := resize(unsigned(jq_d(LW_C - 1 downto 0)), 16);
        fj_ok := '0';
        fj_same := '0';
        if jq_v = '1' and r.jh_new = '0' and r.sj(1) = '1' and same_lab(nn, r.hm) = '1' then
          if same_lab(nb, r.hm) = '1' or same_lab(nb, r.hc) = '1' or same_lab(nb, r.hcn) = '1'
             or same_lab(e2.mst, r.hm) = '1' then
            fj_same := '1';
          elsif same_lab(e2.mst, nb) = '1' and e2.nxt = 0 and e2.prv = 0 and e2.fin = '0' then
            fj_ok := '1';
          end if;
        end if;
        -- (the ports' addresses here do not depend on the decision: port A is given the first child,
        -- written when the join is linked in, port B the label read)
        aa := r.hc;
        aw := mk(r.hcn, nb, r.hm, '0');
        nb2 := resize(unsigned(r.jh3_d(LW_C - 1 downto 0)), 16);
        ba := nb2;
        if same_lab(nb2, r.hc) = '1' then
          ba := (others => '0');  -- (not the label port A may write now: it is in hm's set anyway)
        elsif r.jh3_v = '1' and r.jh3_new = '0' then
          v.sj(0) := '1';
        end if;
        if fj_ok = '1' or fj_same = '1' then
          jpop := '1';
          if fj_ok = '1' then
            awe := '1';
            v.hw.nxt := nb;
            v.hw.size := sat_add(r.hw.size, e2.size);
            v.hcn := r.hc;
            v.hc := nb;
            v.hd := '1';
          end if;
        else
          v.sj(0) := '0';
          v.state := FAST_FLUSH_S;  -- (the head is still the join: the general way after it)
        end if;

    elsif r.state = FAST_FLUSH_S then
        -- the end of a chain of singleton joins: the held words are written (when one was linked in)
        if r.hd = '1' then
          wr_a(r.hm, r.hw);
          wr_b(r.hc, mk(r.hcn, r.hm, r.hm, '0'));
          v.hd := '0';
        end if;
        dispatch;

      -- ---------------------------------------------------------- finished labels
    elsif r.state = GET_FINISHED_S then
        if r.f = 0 then
          command(MC_FRAME_S, (others => '0'));  -- every label of the frame is done
          dispatch;
        else
          rd_a(r.f);
          if DS_RD_REG_G then
            command(MC_STORE_A_S, r.f);  -- leaves in the wait clock
          else
            -- issued by checkFinished when a merge needs it (a MERGE may have been the last command)
            v.pend_cmd := MC_STORE_A_S; v.pend_lab := r.f;
          end if;
          v.state := CHECK_FINISHED_S;
        end if;

    elsif r.state = CHECK_FINISHED_S then
        if r.f_on_b = '1' then
          e1 := e2;
        end if;
        if fwd_r = '1' then
          e1 := r.ef;  -- written by closeGap in the last clock (a child: the decisions below follow)
        end if;
        v.ef := e1;
        if not DS_RD_REG_G then
          pm := '0'; lst := '0'; mm := '0';
          if e1.prv = e1.mst then pm := '1'; end if;
          if e1.nxt = 0 then lst := '1'; end if;
        elsif fwd_r = '1' then
          pm := r.ef_pm; mm := r.ef_mm; lst := r.ef_l0;
        elsif r.f_on_b = '1' then
          pm := b_pm_q; mm := b_mm_q; lst := b_last_q;
        else
          pm := a_pm_q; mm := a_mm_q; lst := a_last_q;
        end if;
        v.prv_is_m := pm;
        v.ef_last := lst;
        if not DS_RD_REG_G then
          v.pend_cmd := MC_NONE_S;  -- a dispatch's store of this label, without a wait clock to leave in
          v.pend_lab := (others => '0');
        end if;
        -- the finished label's word has no accumulator (a master's previous field)
        if r.f_on_b = '1' then acc0 := b_acc0_q; else acc0 := a_acc0_q; end if;
        if not ACC_C then
          acc0 := '1';
        end if;
        if fwd_r = '1' then
          a_m := '0'; b_m := '0';
        elsif DS_RD_REG_G then
          if r.f_on_b = '1' then a_m := b_mf_q; b_m := b_last_q; else a_m := a_mf_q; b_m := a_last_q; end if;
        else
          a_m := '0'; b_m := '0';
          if e1.mst = r.f then a_m := '1'; end if;
          if e1.nxt = 0 then b_m := '1'; end if;
        end if;
        -- a_m: the finished label is a master; b_m: its word is the last of the list
        v.st_def := '0';
        if r.st_def = '1' and a_m = '1' and not (b_m = '1' and acc0 = '1') then
          -- a streamed finish of a master that is no region of one label: its store into buffer A
          -- leaves now, and this state runs again on the same words in the next clock (as after a
          -- wait clock; a streamed child's store leaves with its own reads below)
          command(MC_STORE_A_S, r.f);
          hold := '1';
          v.st_def := '0';
        elsif a_m = '1' and b_m = '1' then
          if acc0 = '1' then
            command(MC_SEND_S, r.f);       -- a region of one label: done
            free_label(r.f);
            v.st_def := '0';
            if STREAM_C and r.sp = '1' and fq_v = '1' and fin_go = '1' then
              -- the head's word was read in the last clock (it reaches the read register now): it
              -- is checked in the next clock, without a wait; a SEND writes no word, so that word is
              -- current (a new label's notice below is another label: it came from the pool)
              disp := '1';
              fpop := '1';
              v.f := fq_l;
              v.f_on_b := '0';
              v.st_def := '1';
              v.state := CHECK_FINISHED_S;
              if r.fh2_v = '1' and r.fh2_end = '0' then
                aa := r.fh2_l;   -- the head of the next clock
                v.sp := '1';
              end if;
              if jq_v = '1' then  -- a notice (no join waits: joins go first)
                notice_b;
              end if;
            else
              dispatch;
            end if;
          else
            -- its accumulator joins it (buffer A holds the label's record) and the region leaves
            command(MC_STORE_B_S, e1.prv);
            acc_src_v := e1.prv; acc_dst_v := r.f; acc_send_v := '1';
            v.state := ACC_MERGE_S;
          end if;
        elsif a_m = '1' then
          wr_a(r.f, mk(e1.nxt, (others => '0'), e1.mst, '1', e1.size));  -- the master finishes first
          if acc0 = '1' then
            dispatch;
          else
            command(MC_STORE_B_S, e1.prv);  -- ... and takes its accumulator's features
            acc_src_v := e1.prv; acc_dst_v := r.f; acc_send_v := '0';
            v.state := ACC_MERGE_S;
          end if;
        elsif FASTREM_C and fwd_r = '1' and r.sp2 = '1' and fq_v = '1' and r.ef_ph = '1'
              and (lst = '1' or r.nd = '1') and pm = '0' and mm = '1'
              and emv_eff = '1' and (r.fm = '1' or m_acc0_r = '0') then
          -- a chain from the tail: the child's master is the one of the child before (its word, in
          -- em, is unchanged: closeGap wrote no master), it has no next element, and the previous
          -- element's word (the finished queue's head) reaches the port-B register now: closeGap
          -- follows at once (no reads, no wait)
          command(MC_STORE_A_S, r.f);
          v.pb := '1';
          v.state := CLOSE_GAP_S;
          if jq_v = '1' and r.jh_new = '1' then
            -- a notice waits: written now (no access this clock; it names a new label, which no
            -- operation in flight touches)
            notice_b;
          end if;
        elsif FASTREM_C and emv_eff = '1' and mm = '1' and (r.fm = '1' or m_acc0_r = '0')
              and not (r.fm = '1' and pm = '1' and lst = '1') then
          -- a child of the master of the child before (its word, em, unchanged since): no read of
          -- the master; the previous and the next element are read now (when not the master, and
          -- not held by a chain), closeGap follows after the wait clock
          if fwd_r = '1' or r.st_def = '1' then
            command(MC_STORE_A_S, r.f);  -- (leaves in the wait clock)
          end if;
          if pm = '0' then
            rd_a(e1.prv);
          end if;
          if lst = '0' and not (fwd_r = '1' and r.nd = '1') then
            rd_b(e1.nxt);
            v.nbq := '1';
          end if;
          v.state := CLOSE_GAP_S;
        else
          if not DS_RD_REG_G then
            command(r.pend_cmd, r.pend_lab);  -- buffer A for the merge in closeGap
          elsif fwd_r = '1' or r.st_def = '1' then
            command(MC_STORE_A_S, r.f);       -- (leaves in the wait clock)
          end if;
          v.emv := '0';
          v.m := e1.mst;
          rd_a(e1.mst);
          if FASTREM_C and fwd_r = '1' and r.nd = '1' then
            wr_b(e1.nxt, r.en);  -- the next element's word, held by the chain: written back, not read
            v.nd := '0';
            v.enk := '1';
          else
            rd_b(e1.nxt);
          end if;
          v.state := CHECK_MASTER_FIN_S;
        end if;

    elsif r.state = CHECK_MASTER_FIN_S then
        v.em := e1;
        v.emv := '1';
        if r.enk = '0' then
          v.en := e2;
        end if;
        v.enk := '0';
        v.fm := e1.fin;
        m_acc0_v := '1';
        if ACC_C then
          m_acc0_v := a_acc0_q;  -- e1 is the master's word
        end if;
        if ONE_COPY_G and not (e1.fin = '1' and r.prv_is_m = '1' and r.ef_last = '1') then
          null;  -- closeGap adds the child to the master or accumulator (MC_ADD_S: no store first)
        elsif e1.fin = '1' then
          command(MC_STORE_B_S, r.m);
        elsif ACC_C and a_acc0_q = '0' then
          command(MC_STORE_B_S, e1.prv);  -- the accumulator, merged with the child in closeGap
        end if;
        if not DS_RD_REG_G and r.prv_is_m = '0' then
          rd_a(r.ef.prv);
        end if;
        v.state := CLOSE_GAP_S;  -- (with the read register, the previous element was read in the wait clock)

    elsif r.state = CLOSE_GAP_S then
        if r.prv_is_m = '1' then
          ep := r.em;
        elsif FASTREM_C and r.pb = '1' then
          ep := e2;
        else
          ep := e1;
        end if;
        if r.fm = '1' and r.prv_is_m = '1' and r.ef_last = '1' then
          -- the last child of a finished master: the region is complete
          command(MC_MERGE_SEND_S, r.m);
          free_label(r.f);
          v.rel2_v := '1';
          v.rel2 := r.m;
          dispatch;
        else
          -- a child that leaves a growing master without accumulator becomes it: when the master is
          -- its previous element, that write sets the pointer too
          if ACC_C and r.fm = '0' and m_acc0_r = '1' and r.prv_is_m = '1' then
            ep.prv := r.f;
          end if;
          wr_a(r.ef.prv, mk(r.ef.nxt, ep.prv, ep.mst, ep.fin, ep.size));
          -- the chain below goes on: the next element's word is written by the closeGap that ends it
          -- (every child of the chain has that next element), or back by checkFinished
          cont := '0';
          if (r.fm = '1' or (ACC_C and m_acc0_r = '0')) and ACC_C and r.prv_is_m = '0'
             and (jq_v = '0' or (FASTREM_C and fin_go = '1')) and fq_v = '1'
             and same_lab(fq_l, r.ef.prv) = '1' then
            cont := '1';
          end if;
          v.nd := '0';
          v.nbq := '0';
          enw := r.en;
          if FASTREM_C and r.nbq = '1' then
            enw := e2;  -- read by checkFinished (a known master)
          end if;
          if r.ef_last = '0' then
            v.en := mk(enw.nxt, r.ef.prv, enw.mst, enw.fin, enw.size);
            if FASTREM_C and cont = '1' then
              v.nd := '1';
            else
              wr_b(r.ef.nxt, v.en);
            end if;
          end if;
          if r.fm = '1' or (ACC_C and m_acc0_r = '0') then
            -- the one-copy build adds buffer A (the child) to the target's record in one command
            if ONE_COPY_G then mop := MC_ADD_S; else mop := MC_MERGE_S; end if;
            if r.fm = '1' then
              command(mop, r.m);       -- shrink (figure 3.6)
            else
              command(mop, r.em.prv);  -- into the master's accumulator
            end if;
            free_label(r.f);
            if cont = '1' then
              -- the next finished label is the previous element (a child too): its word is the one
              -- written now, so checkFinished goes on without a read (its store leaves after the
              -- wait clock that follows, not in the clock after this MERGE)
              fpop := '1';
              v.f := fq_l;
              v.f_on_b := '0';
              v.ef := mk(r.ef.nxt, ep.prv, ep.mst, ep.fin, ep.size);
              v.ef_pm := same_lab(ep.prv, ep.mst);
              v.ef_mm := same_lab(ep.mst, r.m);
              v.ef_l0 := r.ef_last;
              v.ef_ph := r.fh2_v and same_lab(ep.prv, r.fh2_l);
              fwd_v := '1';
              v.state := CHECK_FINISHED_S;
              if FASTREM_C and r.fh2_v = '1' and r.fh2_end = '0' then
                -- port B is free: the finished label after it (the head of the next clock) is read
                -- now, for a chain from the tail (checkFinished, fast)
                rd_b_early(r.fh2_l);
                v.sp2 := '1';
              end if;
            elsif FASTREM_C and r.sp = '1' and fq_v = '1' and (jq_v = '0' or fin_go = '1')
                  and same_lab(fq_l, r.ef.prv) = '0' then
              -- the head's word was read in the wait clock (checkFinished with a known master)
              disp := '1';
              fpop := '1';
              v.f := fq_l;
              v.f_on_b := '0';
              v.state := CHECK_FINISHED_S;
              if r.ef_last = '0' and same_lab(fq_l, r.ef.nxt) = '1' then
                v.ef := v.en;  -- the next element, written now: its word from here
                v.ef_pm := same_lab(r.ef.prv, enw.mst);
                v.ef_mm := same_lab(enw.mst, r.m);
                v.ef_l0 := '0';
                if enw.nxt = 0 then v.ef_l0 := '1'; end if;
                v.ef_ph := r.fh2_v and same_lab(r.ef.prv, r.fh2_l);
                fwd_v := '1';
              else
                v.st_def := '1';  -- its word reaches the read register now (no write of this clock is it)
              end if;
            else
              dispatch;
            end if;
          elsif ACC_C and r.prv_is_m = '1' then
            dispatch;                    -- the child is the accumulator now
          elsif ACC_C then
            v.state := ACC_SET_S;        -- the master's pointer to its new accumulator
          else
            v.state := CLEAR_ELEMENT_S;  -- master exchange (figures 3.12, 3.13)
          end if;
        end if;

    elsif r.state = CLEAR_ELEMENT_S then
        wr_a(r.f, mk(r.m, (others => '0'), r.f, '1', r.em.size));
        rd_b(r.m);
        v.state := REPLACE_MASTER_S;

    elsif r.state = REPLACE_MASTER_S then
        wr_a(r.m, mk(e2.nxt, r.f, r.f, '0'));
        if e2.nxt /= 0 then
          rd_b(e2.nxt);
          v.c := e2.nxt;
          v.new_master := r.f;
          v.buf_child := (others => '0');
          v.first_fin := '0';
          v.state := UPDATE_MASTERS_S;
        else
          dispatch;
        end if;

      -- ---------------------------------------------------------- accumulators
    elsif r.state = ACC_SET_S then
        wr_a(r.m, mk(r.em.nxt, r.f, r.m, r.em.fin, r.em.size));
        dispatch;

    elsif r.state = ACC_STORE_A_S then
        command(MC_STORE_A_S, acc_src_r);
        v.state := ACC_STORE_B_S;

    elsif r.state = ACC_STORE_B_S then
        command(MC_STORE_B_S, acc_dst_r);
        v.state := ACC_MERGE_S;

    elsif r.state = ACC_MERGE_S then
        if acc_send_r = '1' then
          command(MC_MERGE_SEND_S, acc_dst_r);  -- a master alone with its accumulator: the region
          free_label(acc_dst_r);
          v.rel2_v := '1';
          v.rel2 := acc_src_r;
        else
          command(MC_MERGE_S, acc_dst_r);
          free_label(acc_src_r);
        end if;
        dispatch;

    else  -- unreachable
        v.state := IDLE_S;
    end if;

    -- a store that starts with a read leaves in the wait clock, so that a merge of the next state
    -- still comes in the clock right after its STORE_B (bt_merge_features takes B from the RAM)
    if v.rd_wait = '1' and (cmd = MC_STORE_A_S or cmd = MC_STORE_B_S) then
      v.pend_cmd := cmd;
      v.pend_lab := cmd_lab;
      cmd := MC_NONE_S;
    end if;

    -- pool bookkeeping
    if r.head_v = '0' or Pool_Pop = '1' then
      if fl_valid = '1' then
        v.head_v := '1';
        v.head_lab := resize(unsigned(fl_dout), 16);
      elsif r.next_new < LABELS_G then
        v.head_v := '1';
        v.head_lab := to_unsigned(r.next_new + 1, 16);
        v.next_new := r.next_new + 1;
      else
        v.head_v := '0';
      end if;
    end if;
    rl_push <= '0';
    rl_lab  <= (others => '0');
    if rel = '1' then
      rl_push <= '1';
      rl_lab  <= std_logic_vector(rel_lab(LW_C - 1 downto 0));
    elsif r.rel2_v = '1' then
      rl_push <= '1';
      rl_lab  <= std_logic_vector(r.rel2(LW_C - 1 downto 0));
      v.rel2_v := '0';
    end if;
    if ONE_COPY_G then
      ret := Ret_Push;
    else
      ret := rel or r.rel2_v;
    end if;
    if Pool_Pop = '1' and ret = '0' and r.in_use < LABELS_G then
      v.in_use := r.in_use + 1;
    elsif Pool_Pop = '0' and ret = '1' and r.in_use > 0 then
      v.in_use := r.in_use - 1;
    end if;
    if r.state = STARTUP_S then
      v.in_use := 0;
    end if;

    v.wae := awe; v.wa := aa; v.wbe := bwe; v.wb := ba;
    q_hold <= hold;
    a_addr <= lab_addr(aa, LABELS_G);
    aa_i <= aa;
    b_addr <= lab_addr(ba, LABELS_G);
    a_we <= awe; b_we <= bwe;
    a_wr <= pack(aw); b_wr <= pack(bw);
    -- queue heads: refilled when empty or taken (read the queues here, for the sensitivity list)
    jq_pop_i <= '0';
    fq_pop_i <= '0';
    -- the join queue's head and the three entries behind it (valid entries from the head on): taken
    -- or empty, the head moves up; the queue is read when the last entry was empty at the clock's
    -- start (so that its pop depends on no decision of this clock), into the first empty entry.
    -- Both outcomes (moved up or not) are formed from the registers and chosen by jsh last: the pop
    -- comes out of the clock's whole decision, and the refill's own choices do not follow it (timing)
    jsh := r.jh_v = '0' or jpop = '1';
    jq_new := '0';
    if unsigned(Jq_Data(LW_C - 1 downto 0)) = 0 then
      jq_new := '1';
    end if;
    jq_take := '0';
    if STREAM_C then
      if r.jh4_v = '0' then
        jq_take := Jq_Valid;
      end if;
    elsif jsh then
      jq_take := Jq_Valid;
    end if;
    -- an entry taken while the queue still counts joins queued before the last finished-queue push
    -- may be one of them (they are the oldest; pz_r lags, so this may mark a later one: only slower)
    jt := (jq_take, Jq_Data, jq_new, not pz_r);
    jn := ((r.jh_v, r.jh_d, r.jh_new, r.jh_b), (r.jh2_v, r.jh2_d, r.jh2_new, r.jh2_b),
           (r.jh3_v, r.jh3_d, r.jh3_new, r.jh3_b), (r.jh4_v, r.jh4_d, r.jh4_new, r.jh4_b));
    if jsh then
      jn := la_refill(jn, 3, 1, jt, pf_r);
    else
      jn := la_refill(jn, 3, 0, jt, pf_r);
    end if;
    v.jh_v := jn(0).v; v.jh_d := jn(0).d; v.jh_new := jn(0).z; v.jh_b := jn(0).b;
    v.jh2_v := jn(1).v; v.jh2_d := jn(1).d; v.jh2_new := jn(1).z; v.jh2_b := jn(1).b;
    v.jh3_v := jn(2).v; v.jh3_d := jn(2).d; v.jh3_new := jn(2).z; v.jh3_b := jn(2).b;
    v.jh4_v := jn(3).v; v.jh4_d := jn(3).d; v.jh4_new := jn(3).z; v.jh4_b := jn(3).b;
    jq_pop_i <= jq_take;
    jc := jc_r;
    if pj_r = '1' then
      jc := jc + 1;
    end if;
    if tkj_r = '1' then
      jc := jc - 1;  -- (a join taken in the last clock: it waits in a head register now)
    end if;
    tkj_n <= jq_take and not jq_new;
    jc_n <= jc;
    -- the joins queued before the last finished-queue push: all joins counted then (the ones pushed
    -- in the clock of that push included), less each one taken since
    pc := pc_r;
    if tkj_r = '1' and pz_r = '0' then
      pc := pc - 1;
    end if;
    if pf_r = '1' then
      pc := jc;
    end if;
    pc_n <= pc;
    pz_n <= '1' when pc = 0 else '0';
    ab_n <= ((r.jh_b or pf_r) and r.jh_v and not r.jh_new) or ((r.jh2_b or pf_r) and r.jh2_v and not r.jh2_new)
            or ((r.jh3_b or pf_r) and r.jh3_v and not r.jh3_new) or ((r.jh4_b or pf_r) and r.jh4_v and not r.jh4_new);
    -- the finished queue's head and the two entries behind it, as for the join queue: the queue is
    -- read when the last entry was empty at the clock's start (the thesis timing build: the head only)
    fsh := r.fh_v = '0' or fpop = '1';
    fq_end := '0';
    if Fq_Label = 0 then
      fq_end := '1';
    end if;
    fq_take := '0';
    if STREAM_C then
      if r.fh3_v = '0' then
        fq_take := Fq_Valid;
      end if;
    elsif fsh then
      fq_take := Fq_Valid;
    end if;
    ft := (fq_take, x"0000" & std_logic_vector(Fq_Label), fq_end, '0');
    fn := ((r.fh_v, x"0000" & std_logic_vector(r.fh_l), r.fh_end, '0'),
           (r.fh2_v, x"0000" & std_logic_vector(r.fh2_l), r.fh2_end, '0'),
           (r.fh3_v, x"0000" & std_logic_vector(r.fh3_l), r.fh3_end, '0'), LA_NONE_C);
    if fsh then
      fn := la_refill(fn, 2, 1, ft, '0');
    else
      fn := la_refill(fn, 2, 0, ft, '0');
    end if;
    v.fh_v := fn(0).v; v.fh_l := unsigned(fn(0).d(15 downto 0)); v.fh_end := fn(0).z;
    v.fh2_v := fn(1).v; v.fh2_l := unsigned(fn(1).d(15 downto 0)); v.fh2_end := fn(1).z;
    v.fh3_v := fn(2).v; v.fh3_l := unsigned(fn(2).d(15 downto 0)); v.fh3_end := fn(2).z;
    fq_pop_i <= fq_take;
    cmd_i <= cmd;
    cmd_lab_i <= cmd_lab;

    dbg_i.state <= r.state;
    dbg_i.dispatch <= disp;
    dbg_i.alloc <= Pool_Pop;
    dbg_i.alloc_lab <= pool_lab_i;
    if rel = '1' then
      dbg_i.rel <= '1'; dbg_i.rel_lab <= rel_lab;
    else
      dbg_i.rel <= r.rel2_v; dbg_i.rel_lab <= r.rel2;
    end if;
    dbg_i.a_we <= awe; dbg_i.a_addr <= aa;
    dbg_i.a_nxt <= aw.nxt; dbg_i.a_prv <= aw.prv; dbg_i.a_mst <= aw.mst; dbg_i.a_fin <= aw.fin;
    dbg_i.b_we <= bwe; dbg_i.b_addr <= ba;
    dbg_i.b_nxt <= bw.nxt; dbg_i.b_prv <= bw.prv; dbg_i.b_mst <= bw.mst; dbg_i.b_fin <= bw.fin;
    dbg_i.in_use <= to_unsigned(r.in_use, 16);
    rin <= v;
    acc_pend_n <= acc_pend_v; acc_send_n <= acc_send_v; m_acc0_n <= m_acc0_v;
    acc_src_n <= acc_src_v; acc_dst_n <= acc_dst_v;
    fwd_n <= fwd_v;
    jh_ok_n <= v.jh_v and Mc_Ready;
    fh_ok_n <= v.fh_v and Mc_Ready;
  end process;

  -- the merge commands leave through a register: the disjoint-set RAM's output would otherwise
  -- reach the feature RAM's address in one clock (the slowest path on ECP5)
  p_reg : process (Clk)
  begin
    if rising_edge(Clk) then
      r <= trim(rin);
      acc_pend_r <= acc_pend_n; acc_send_r <= acc_send_n; m_acc0_r <= m_acc0_n;
      acc_src_r <= lt(acc_src_n); acc_dst_r <= lt(acc_dst_n);
      fwd_r <= fwd_n;
      ra_r <= lt(aa_i);
      jh_ok_r <= jh_ok_n; fh_ok_r <= fh_ok_n;
      jc_r <= jc_n; tkj_r <= tkj_n; pj_r <= Jq_PushJoin;
      pc_r <= pc_n; pz_r <= pz_n; pf_r <= Fq_Push; ab_r <= ab_n;
      if q_hold = '0' then
        a_q <= a_rd;
        b_q <= b_rd;
        swap_q <= keeps_b(unpack(a_rd), unpack(b_rd));
        fin2_q <= unpack(a_rd).fin and unpack(b_rd).fin;
        a_last_q <= '1' when unpack(a_rd).nxt = 0 else '0';
        b_last_q <= '1' when unpack(b_rd).nxt = 0 else '0';
        a_acc0_q <= '1' when unpack(a_rd).prv = 0 else '0';
        b_acc0_q <= '1' when unpack(b_rd).prv = 0 else '0';
        same_m_q <= same_lab(unpack(a_rd).mst, unpack(b_rd).mst);
        a_mja_q <= same_lab(unpack(a_rd).mst, r.ja);
        b_mjb_q <= same_lab(unpack(b_rd).mst, r.jb);
        a_mf_q <= same_lab(unpack(a_rd).mst, ra_r);
        a_pm_q <= same_lab(unpack(a_rd).prv, unpack(a_rd).mst);
        b_pm_q <= same_lab(unpack(b_rd).prv, unpack(b_rd).mst);
        a_mm_q <= same_lab(unpack(a_rd).mst, r.m);
        b_mm_q <= same_lab(unpack(b_rd).mst, r.m);
        b_mf_q <= same_lab(unpack(b_rd).mst, r.f);
      end if;
      mc_cmd_r <= cmd_i;
      mc_lab_r <= cmd_lab_i;
      mc_rel_r <= rl_push;
      mc_rlab_r <= resize(unsigned(rl_lab), 16);
      if Rst = '1' then
        r <= REG_INIT_C;
        acc_pend_r <= '0'; acc_send_r <= '0'; m_acc0_r <= '1'; fwd_r <= '0';
        jh_ok_r <= '0'; fh_ok_r <= '0';
        jc_r <= (others => '0'); tkj_r <= '0'; pj_r <= '0';
        pc_r <= (others => '0'); pz_r <= '1'; pf_r <= '0'; ab_r <= '0';
        mc_cmd_r <= MC_NONE_S;
        mc_rel_r <= '0';
      end if;
    end if;
  end process;

  Jq_Pop     <= jq_pop_i;
  Fq_Pop     <= fq_pop_i;
  Pool_Valid <= pool_v_i;
  Pool_Label <= pool_lab_i;
  Pool_InUse <= to_unsigned(r.in_use, 16);
  Mc_Cmd     <= mc_cmd_r;
  Mc_Label   <= mc_lab_r;
  Mc_Rel     <= mc_rel_r;
  Mc_RelLabel <= mc_rlab_r;
  Dbg        <= dbg_i;
end architecture;
