"""Generated from pl/regs/blobtrack_regs.toml by blobtrack.regmap -- do not edit."""

from __future__ import annotations

REGISTERS: dict[str, dict] = {
    'id': {'address': 0, 'mode': 'r', 'reset': 1112297282, 'fields': {'value': (0, 32)}},
    'version': {'address': 4, 'mode': 'r', 'reset': 256, 'fields': {'patch': (0, 8), 'minor': (8, 8), 'major': (16, 8)}},
    'size': {'address': 8, 'mode': 'r', 'reset': 67109887, 'fields': {'max_width': (0, 16), 'max_height': (16, 16)}},
    'control': {'address': 12, 'mode': 'r_w', 'reset': 0, 'fields': {'enable': (0, 1), 'irq_region_enable': (1, 1), 'irq_frame_enable': (2, 1), 'test_pattern': (3, 1)}},
    'command': {'address': 16, 'mode': 'wpulse', 'reset': 0, 'fields': {'soft_reset': (0, 1), 'pop': (1, 1)}},
    'threshold': {'address': 20, 'mode': 'r_w', 'reset': 128, 'fields': {'value': (0, 8)}},
    'weight_mode': {'address': 24, 'mode': 'r_w', 'reset': 0, 'fields': {'offset': (0, 1)}},
    'min_count': {'address': 28, 'mode': 'r_w', 'reset': 1, 'fields': {'value': (0, 32)}},
    'max_count': {'address': 32, 'mode': 'r_w', 'reset': 4294967295, 'fields': {'value': (0, 32)}},
    'roi_start': {'address': 36, 'mode': 'r_w', 'reset': 0, 'fields': {'x0': (0, 16), 'y0': (16, 16)}},
    'roi_end': {'address': 40, 'mode': 'r_w', 'reset': 4294967295, 'fields': {'x1': (0, 16), 'y1': (16, 16)}},
    'status': {'address': 44, 'mode': 'r_wpulse', 'reset': 0, 'fields': {'fifo_empty': (0, 1), 'fifo_full': (1, 1), 'frame_done': (2, 1), 'pool_exhausted': (3, 1), 'join_overflow': (4, 1), 'too_large': (5, 1), 'truncated': (6, 1), 'line_length': (7, 1), 'no_lines': (8, 1), 'fifo_level': (9, 16)}},
    'irq_status': {'address': 48, 'mode': 'r_wpulse', 'reset': 0, 'fields': {'region_available': (0, 1), 'frame_done': (1, 1)}},
    'cycle_counter': {'address': 52, 'mode': 'r', 'reset': 0, 'fields': {}},
    'cycle_frame_start': {'address': 56, 'mode': 'r', 'reset': 0, 'fields': {}},
    'cycle_frame_end': {'address': 60, 'mode': 'r', 'reset': 0, 'fields': {}},
    'frame_counter': {'address': 64, 'mode': 'r', 'reset': 0, 'fields': {}},
    'last_frame_regions': {'address': 68, 'mode': 'r', 'reset': 0, 'fields': {}},
    'fifo_dropped': {'address': 72, 'mode': 'r', 'reset': 0, 'fields': {}},
}
RESULT_BASE = 76
RESULT_LENGTH = 36


def address(name: str) -> int:
    return REGISTERS[name]['address']


def field(value: int, register: str, name: str) -> int:
    base, width = REGISTERS[register]['fields'][name]
    return (value >> base) & ((1 << width) - 1)
