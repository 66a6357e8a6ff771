# SPDX-License-Identifier: MIT
"""blobtrack: open BLOB tracking for the Zynq-7020 -- host tools, golden model, RTL runners."""

__version__ = "0.1.0"
