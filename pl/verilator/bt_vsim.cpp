// SPDX-License-Identifier: MIT
// bt_vsim: Verilator model of the synthesized bt_core with a virtual camera.
#include "bt_vsim.h"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <vector>

#include "Vbt_core.h"
#include "verilated.h"

double sc_time_stamp() { return 0; }

// bt_core_top registers every input once; latencies are counted from the core's own input
static const int64_t kInputRegs = 1;

struct FrameInfo {
    std::vector<int64_t> row_end;
    int64_t last_beat = -1, start = -1, end = -1;
    bool ended = false;
};

struct bt_vsim {
    std::unique_ptr<VerilatedContext> ctx;
    std::unique_ptr<Vbt_core> m;
    bt_vsim_config cfg{128, 0, 1, 0x7fffffff, 0, 0, 65535, 65535};
    bt_vsim_timing tim{1, 1, 0, 0, 0, 0, 1};
    uint64_t cycle = 0, rng = 1;
    int frames = 0, done = 0;
    std::vector<FrameInfo> info;
    std::vector<bt_vsim_region> regions;
    std::vector<bt_vsim_done> dones;
};

static void apply_config(bt_vsim *s) {
    s->m->Cfg_Enable = 1;
    s->m->Cfg_Threshold = s->cfg.threshold;
    s->m->Cfg_WeightOffs = s->cfg.weight_offset;
    s->m->Cfg_MinCount = s->cfg.min_count;
    s->m->Cfg_MaxCount = s->cfg.max_count;
    s->m->Cfg_RoiX0 = s->cfg.roi_x0;
    s->m->Cfg_RoiY0 = s->cfg.roi_y0;
    s->m->Cfg_RoiX1 = s->cfg.roi_x1;
    s->m->Cfg_RoiY1 = s->cfg.roi_y1;
}

// bt_core's Mon_Hazard bits (MONITOR_G): the checks GHDL runs as assertions
static const char *const kHazards[5] = {"feature-RAM ports collided", "disjoint-set RAM ports collided",
                                        "merge command in the clock of a MERGE's write (one copy: a command with the command queue full)",
                                        "merge command with a label above LABELS_G",
                                        "a queue sized never to fill has filled"};

// One clock: outputs are sampled after the rising edge, inputs set before it.
static void tick(bt_vsim *s) {
    Vbt_core *m = s->m.get();
    m->In_Cycle = (uint32_t)s->cycle;
    m->Clk = 0;
    m->eval();
    m->Clk = 1;
    m->eval();
    s->cycle++;
    if (m->Mon_Hazard) {  // stop as the GHDL simulation stops on its assertion
        for (int i = 0; i < 5; i++)
            if (m->Mon_Hazard >> i & 1)
                std::fprintf(stderr, "bt_vsim: hazard failure at clock %llu: %s\n", (unsigned long long)s->cycle,
                             kHazards[i]);
        std::exit(3);
    }
    if (m->Out_Valid || m->Out_Dropped) {
        bt_vsim_region r{};
        r.frame = s->done;
        r.passed = m->Out_Valid ? 1 : 0;
        const uint64_t v[17] = {m->Out_Feat_count, m->Out_Feat_min_x, m->Out_Feat_max_x, m->Out_Feat_min_y,
                                m->Out_Feat_max_y, m->Out_Feat_sum_x, m->Out_Feat_sum_y, m->Out_Feat_sum_xx,
                                m->Out_Feat_sum_yy, m->Out_Feat_sum_xy, m->Out_Feat_sum_w, m->Out_Feat_sum_wx,
                                m->Out_Feat_sum_wy, m->Out_Feat_min_xpy, m->Out_Feat_max_xpy,
                                m->Out_Feat_min_xmy, m->Out_Feat_max_xmy};
        for (int i = 0; i < 17; i++) r.f[i] = (int64_t)v[i];
        if (r.frame < (int)s->info.size()) {
            FrameInfo &fi = s->info[r.frame];
            int64_t y = (int64_t)m->Out_Feat_max_y + 1;
            if (y < (int64_t)fi.row_end.size() && fi.row_end[y] >= 0)
                r.latency = (int64_t)s->cycle - fi.row_end[y] - kInputRegs;
            else
                r.latency = (int64_t)s->cycle - fi.end - kInputRegs;
        }
        s->regions.push_back(r);
    }
    if (m->Out_FrameDone) {
        bt_vsim_done d{};
        d.frame = s->done;
        d.regions = m->Out_Status_regions;
        d.dropped = m->Out_Status_dropped;
        d.flags = m->Out_Status_flags;
        d.max_join = m->Out_Status_max_join;
        d.max_fin = m->Out_Status_max_fin;
        d.max_rr = m->Out_Status_max_rr;
        d.max_labels = m->Out_Status_max_labels;
        // the 96-bit info record as GHDL flattens it: first field in the least significant bits
        const uint32_t *iw = m->Out_Status_info.data();
        d.width = iw[0] & 0xFFFFu;
        d.height = iw[0] >> 16;
        d.cyc_start = iw[1];
        d.cyc_last = iw[2];
        // counted like the GHDL testbench, which drives bt_core without bt_core_top's input register
        d.cyc_done = (uint32_t)(s->cycle - kInputRegs);
        if (d.frame < (int)s->info.size()) {
            d.done_latency = (int64_t)s->cycle - s->info[d.frame].last_beat - kInputRegs;
            d.frame_clocks = s->info[d.frame].end - s->info[d.frame].start;
        }
        s->dones.push_back(d);
        s->done++;
    }
}

static bool stall(bt_vsim *s) {
    if (!s->tim.stall_permille) return false;
    s->rng ^= s->rng << 13;
    s->rng ^= s->rng >> 7;
    s->rng ^= s->rng << 17;
    return (s->rng % 1000) < s->tim.stall_permille;
}

extern "C" {

bt_vsim *bt_vsim_new(void) {
    bt_vsim *s = new bt_vsim();
    s->ctx = std::make_unique<VerilatedContext>();
    s->m = std::make_unique<Vbt_core>(s->ctx.get());
    apply_config(s);
    s->m->In_Keep = 7;
    s->m->Rst = 1;
    for (int i = 0; i < 10; i++) tick(s);
    s->m->Rst = 0;
    for (int i = 0; i < 5; i++) tick(s);
    return s;
}

void bt_vsim_free(bt_vsim *s) {
    if (s) {
        s->m->final();
        delete s;
    }
}

void bt_vsim_set_config(bt_vsim *s, const bt_vsim_config *c) {
    s->cfg = *c;
    apply_config(s);
}

void bt_vsim_set_timing(bt_vsim *s, const bt_vsim_timing *t) {
    s->tim = *t;
    s->rng = t->seed ? t->seed : 1;
}

int bt_vsim_frame(bt_vsim *s, const uint8_t *px, int w, int h, int mode, int rows_lim, int beats_lim) {
    if (mode < BT_FRAME || mode > BT_EMPTY || (mode != BT_EMPTY && (!px || w <= 0 || h <= 0))) return -1;
    Vbt_core *m = s->m.get();
    s->info.emplace_back();
    FrameInfo &fi = s->info.back();
    fi.start = (int64_t)s->cycle;
    s->frames++;
    if (mode == BT_EMPTY) {
        m->In_FrameValid = 1;
        tick(s); tick(s); tick(s);
        m->In_FrameValid = 0;
        fi.last_beat = fi.end = (int64_t)s->cycle;
    } else {
        int y_lim = h;
        if (mode == BT_TRUNC) y_lim = rows_lim + 1;
        fi.row_end.assign((size_t)y_lim + 2, -1);
        m->In_FrameValid = 1;
        for (uint32_t i = 0; i < s->tim.fv_pad; i++) tick(s);
        for (int y = 0; y < y_lim && y < h; y++) {
            m->In_LineValid = 1;
            m->In_DataValid = 0;
            for (uint32_t i = 0; i < s->tim.dv_delay; i++) tick(s);
            int nbeats = (w + 2) / 3;
            if (mode == BT_RAGGED && (y % 2) == 1 && nbeats > 1) nbeats--;
            if (mode == BT_TRUNC && y == rows_lim) nbeats = beats_lim;
            for (int b = 0; b < nbeats; b++) {
                while (stall(s)) {
                    m->In_DataValid = 0;
                    tick(s);
                }
                uint32_t data = 0, keep = 0;
                for (int i = 0; i < 3; i++) {
                    int x = 3 * b + i;
                    if (x < w) {
                        data |= (uint32_t)px[(size_t)y * w + x] << (8 * i);
                        keep |= 1u << i;
                    } else {
                        data |= 0xEEu << (8 * i);
                    }
                }
                m->In_DataValid = 1;
                m->In_Data = data;
                m->In_Keep = keep;
                fi.last_beat = (int64_t)s->cycle;
                tick(s);
                if (s->tim.dv_skip) {
                    m->In_DataValid = 0;
                    tick(s);
                }
            }
            m->In_DataValid = 0;
            m->In_Keep = 7;
            if (mode == BT_TRUNC && y == rows_lim) break;
            m->In_LineValid = 0;
            fi.row_end[y] = (int64_t)s->cycle;
            if (y < y_lim - 1)
                for (uint32_t i = 0; i < s->tim.hblank; i++) tick(s);
        }
        for (uint32_t i = 0; i < s->tim.fv_pad; i++) tick(s);
        m->In_LineValid = 0;
        m->In_FrameValid = 0;
        fi.end = (int64_t)s->cycle;
    }
    fi.ended = true;
    for (uint32_t i = 0; i < (s->tim.vblank ? s->tim.vblank : 1); i++) tick(s);
    return 0;
}

int bt_vsim_finish(bt_vsim *s, uint64_t max_clocks) {
    for (uint64_t i = 0; i < max_clocks; i++) {
        if (s->done >= s->frames) {
            for (int j = 0; j < 4; j++) tick(s);
            return 0;
        }
        tick(s);
    }
    return -1;
}

uint64_t bt_vsim_clocks(const bt_vsim *s) { return s->cycle; }
int bt_vsim_region_count(const bt_vsim *s) { return (int)s->regions.size(); }
const bt_vsim_region *bt_vsim_region_at(const bt_vsim *s, int i) { return &s->regions.at((size_t)i); }
int bt_vsim_done_count(const bt_vsim *s) { return (int)s->dones.size(); }
const bt_vsim_done *bt_vsim_done_at(const bt_vsim *s, int i) { return &s->dones.at((size_t)i); }

}  // extern "C"
