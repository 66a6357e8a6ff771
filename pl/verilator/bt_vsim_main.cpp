// SPDX-License-Identifier: MIT
// bt_vsim_main: command-line front end of the Verilator model. Reads a frame list
// like the VHDL testbench (frame PATH | trunc PATH ROWS BEATS | ragged PATH | empty)
// and writes the same region / frame-done lines.
//   bt_vsim LIST OUT threshold weight_offs min max x0 y0 x1 y1 hblank vblank dv_delay dv_skip fv_pad stall_permille seed
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bt_vsim.h"

static bool read_pgm(const char *path, std::vector<uint8_t> &px, int &w, int &h) {
    FILE *f = std::fopen(path, "rb");
    if (!f) return false;
    int maxval = 0;
    bool ok = std::fscanf(f, "P5 %d %d %d", &w, &h, &maxval) == 3 && w > 0 && h > 0 && maxval <= 255;
    if (ok) {
        std::fgetc(f);
        px.resize((size_t)w * h);
        ok = std::fread(px.data(), 1, px.size(), f) == px.size();
    }
    std::fclose(f);
    return ok;
}

int main(int argc, char **argv) {
    if (argc != 18) {
        std::fprintf(stderr, "usage: %s LIST OUT threshold weight_offs min max x0 y0 x1 y1 hblank vblank dv_delay "
                             "dv_skip fv_pad stall_permille seed\n", argv[0]);
        return 2;
    }
    auto arg = [&](int i) { return std::strtoull(argv[i], nullptr, 10); };
    bt_vsim_config c{(uint8_t)arg(3), (uint8_t)arg(4), (uint32_t)arg(5), (uint32_t)arg(6), (uint16_t)arg(7),
                     (uint16_t)arg(8), (uint16_t)arg(9), (uint16_t)arg(10)};
    bt_vsim_timing t{(uint32_t)arg(11), (uint32_t)arg(12), (uint32_t)arg(13), (uint32_t)arg(15), (uint32_t)arg(14),
                     (uint32_t)arg(16), arg(17)};
    FILE *lst = std::fopen(argv[1], "r");
    if (!lst) {
        std::fprintf(stderr, "bt_vsim: cannot open %s\n", argv[1]);
        return 2;
    }
    bt_vsim *s = bt_vsim_new();
    bt_vsim_set_config(s, &c);
    bt_vsim_set_timing(s, &t);
    char line[4096];
    auto t0 = std::chrono::steady_clock::now();
    uint64_t c0 = bt_vsim_clocks(s);
    while (std::fgets(line, sizeof line, lst)) {
        char cmd[32] = {0}, path[4000] = {0};
        int rows = 0, beats = 0;
        int n = std::sscanf(line, "%31s %3999s %d %d", cmd, path, &rows, &beats);
        if (n < 1) continue;
        std::vector<uint8_t> px;
        int w = 0, h = 0;
        int mode = BT_FRAME;
        if (!std::strcmp(cmd, "empty")) {
            mode = BT_EMPTY;
        } else {
            if (!read_pgm(path, px, w, h)) {
                std::fprintf(stderr, "bt_vsim: cannot read PGM %s\n", path);
                return 2;
            }
            if (!std::strcmp(cmd, "trunc")) mode = BT_TRUNC;
            else if (!std::strcmp(cmd, "ragged")) mode = BT_RAGGED;
        }
        if (bt_vsim_frame(s, px.data(), w, h, mode, rows, beats) != 0) {
            std::fprintf(stderr, "bt_vsim: bad frame %s\n", line);
            return 2;
        }
    }
    std::fclose(lst);
    if (bt_vsim_finish(s, 50000000ull) != 0) {
        std::fprintf(stderr, "bt_vsim: timeout: %d frame-done strobes\n", bt_vsim_done_count(s));
        return 1;
    }
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    FILE *out = std::fopen(argv[2], "w");
    if (!out) return 2;
    for (int i = 0; i < bt_vsim_region_count(s); i++) {
        const bt_vsim_region *r = bt_vsim_region_at(s, i);
        std::fprintf(out, "%s %d %" PRId64, r->passed ? "R" : "X", r->frame, r->latency);
        for (int k = 0; k < 17; k++) std::fprintf(out, " %016" PRIX64, (uint64_t)r->f[k]);
        std::fprintf(out, "\n");
    }
    for (int i = 0; i < bt_vsim_done_count(s); i++) {
        const bt_vsim_done *d = bt_vsim_done_at(s, i);
        std::fprintf(out, "D %d %" PRId64 " %u %u %u %u %u %u %u %" PRId64 " %u %u %u %u %u\n", d->frame, d->done_latency,
                     d->regions, d->dropped, d->flags, d->max_join, d->max_fin, d->max_rr, d->max_labels,
                     d->frame_clocks, d->width, d->height, d->cyc_start, d->cyc_last, d->cyc_done);
    }
    std::fprintf(out, "T %" PRIu64 " %.6f\n", bt_vsim_clocks(s) - c0, secs);
    std::fclose(out);
    bt_vsim_free(s);
    return 0;
}
