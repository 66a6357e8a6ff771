# SPDX-License-Identifier: MIT
"""The ``blobtrack`` command line."""
from __future__ import annotations

import sys
from pathlib import Path

import click

from blobtrack import __version__
from blobtrack.images import CLASSES, ImageFormatError, generate, read_image, write_pgm
from blobtrack.model import Config
from blobtrack.verify.report import frame_record, print_region_table, write_report


def _parse_roi(_ctx, _param, value: str | None):
    if value is None:
        return None
    try:
        parts = tuple(int(v) for v in value.split(","))
    except ValueError:
        raise click.BadParameter(f"{value!r} is not four integers x0,y0,x1,y1") from None
    if len(parts) != 4:
        raise click.BadParameter(f"{value!r} has {len(parts)} values, need x0,y0,x1,y1")
    x0, y0, x1, y1 = parts
    if min(parts) < 0 or x1 < x0 or y1 < y0:
        raise click.BadParameter(f"{value!r} must satisfy 0 <= x0 <= x1 and 0 <= y0 <= y1")
    return parts


def frame_options(fn):
    """Options shared by every engine's ``run`` command."""
    opts = [
        click.argument("images", nargs=-1, required=True, type=click.Path(dir_okay=False)),
        click.option("--threshold", "-t", type=click.IntRange(0, 255), default=128, show_default=True,
                     help="Foreground is every pixel >= threshold."),
        click.option("--weight", type=click.Choice(["value", "offset"]), default="value", show_default=True,
                     help="Weight w = I (value) or w = I - threshold (offset)."),
        click.option("--min-count", type=click.IntRange(0), default=1, show_default=True),
        click.option("--max-count", type=click.IntRange(0), default=None, help="Default: no upper bound."),
        click.option("--roi", callback=_parse_roi, default=None, metavar="x0,y0,x1,y1",
                     help="Keep regions whose bounding box meets this rectangle (inclusive)."),
        click.option("--json", "json_out", type=click.Path(dir_okay=False), default=None,
                     help="Write the frames to this JSON file."),
    ]
    for opt in reversed(opts):
        fn = opt(fn)
    return fn


def make_config(threshold, weight, min_count, max_count, roi) -> Config:
    try:
        return Config(threshold=threshold, weight=weight, min_count=min_count, max_count=max_count, roi=roi)
    except ValueError as exc:
        raise click.UsageError(str(exc)) from None


def load_images(paths):
    out = []
    for p in paths:
        try:
            out.append((p, read_image(p)))
        except ImageFormatError as exc:
            raise click.ClickException(str(exc)) from None
    return out


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="blobtrack")
def main() -> None:
    """blobtrack: BLOB tracking on the Zynq-7020 -- host tools, golden model and simulations."""


@main.group()
def images() -> None:
    """Generate test images (PGM)."""


@images.command("generate")
@click.argument("kind", type=click.Choice(CLASSES))
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--count", type=click.IntRange(1), default=1, show_default=True, help="Images (seeds seed..seed+count-1).")
@click.option("--width", type=click.IntRange(1), default=None)
@click.option("--height", type=click.IntRange(1), default=None)
@click.option("--name", default=None, help="Adversarial: only this shape.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), default=".", show_default=True)
def images_generate(kind, seed, count, width, height, name, out_dir) -> None:
    """Write images of one corpus class; prints each file with its suggested threshold."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for s in range(seed, seed + count):
        try:
            scenes = generate(kind, s, width, height, name)
        except KeyError as exc:
            raise click.UsageError(str(exc.args[0])) from None
        for sc in scenes:
            path = out / f"{sc.name}.pgm"
            write_pgm(path, sc.image)
            click.echo(f"{path}\tthreshold={sc.threshold}")
        if kind == "adversarial":
            break


@main.group()
def model() -> None:
    """The golden model (scipy/numpy)."""


@model.command("run")
@frame_options
def model_run(images, threshold, weight, min_count, max_count, roi, json_out) -> None:
    """Label IMAGES with the golden model and report their regions."""
    from blobtrack.model import run_frame

    cfg = make_config(threshold, weight, min_count, max_count, roi)
    frames = [frame_record(path, run_frame(img, cfg), i) for i, (path, img) in enumerate(load_images(images))]
    emit(frames, json_out)


def emit(frames: list[dict], json_out: str | None) -> None:
    if json_out:
        write_report(json_out, frames)
    else:
        for fr in frames:
            print_region_table(fr)


@main.group()
def rtl() -> None:
    """Run the VHDL core in simulation."""


@rtl.command("run")
@frame_options
@click.option("--engine", type=click.Choice(["ghdl", "verilator", "gates"]), default="ghdl", show_default=True,
              help="ghdl: the VHDL with its checkers; verilator: the synthesized netlist, fast; gates: what "
                   "synth_xilinx maps for the XC7Z020, with checked cell models (slow to build).")
@click.option("--hblank", type=click.IntRange(1), default=1, show_default=True, help="Line blanking, clocks.")
@click.option("--vblank", type=click.IntRange(1), default=1, show_default=True, help="Frame blanking, clocks.")
@click.option("--dv-delay", type=click.IntRange(0), default=0, show_default=True,
              help="Clocks from line valid to the first data valid.")
@click.option("--dv-skip", is_flag=True, help="Data valid low every second clock.")
@click.option("--stall-prob", type=click.FloatRange(0.0, 0.95), default=0.0, show_default=True,
              help="Probability of a random data-valid stall per clock.")
@click.option("--seed", type=int, default=1, show_default=True)
def rtl_run(images, threshold, weight, min_count, max_count, roi, json_out, engine, hblank, vblank,
            dv_delay, dv_skip, stall_prob, seed) -> None:
    """Stream IMAGES back to back through the simulated core and report their regions."""
    from blobtrack.rtl import CameraTiming, SimulationError, run_gates, run_ghdl, run_verilator

    cfg = make_config(threshold, weight, min_count, max_count, roi)
    loaded = load_images(images)
    timing = CameraTiming(hblank=hblank, vblank=vblank, dv_delay=dv_delay, dv_skip=dv_skip,
                          stall_prob=stall_prob, seed=seed)
    try:
        runner = {"ghdl": run_ghdl, "verilator": run_verilator, "gates": run_gates}[engine]
        results = runner([img for _, img in loaded], cfg, timing)
    except SimulationError as exc:
        raise click.ClickException(str(exc)) from None
    frames = [frame_record(path, res, i) for i, ((path, _), res) in enumerate(zip(loaded, results))]
    emit(frames, json_out)


@main.command()
@click.option("--frames", type=click.IntRange(1), default=600, show_default=True,
              help="Frames to stream (a 98 x 98 MT9V034 window is 2.6 ms: 600 frames are 1.6 s of the cell).")
@click.option("--robots", type=click.IntRange(1, 16), default=3, show_default=True)
@click.option("--scene", type=click.Choice(["mixed", "circles", "square", "lines", "random", "crossing"]),
              default="mixed", show_default=True,
              help="Trajectories: mixed = the square of thesis fig. 5.16, two robots passing close, circles, ...")
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--sensor", type=click.Choice(["752x480", "2592x1944"]), default="752x480", show_default=True,
              help="The thesis' robot camera (6 um pixels) or its 5-Mpixel camera (2.2 um).")
@click.option("--k", "k", type=click.FloatRange(-1e-6, 1e-6), default=None,
              help="Barrel distortion k of the lens (1/px^2, eq. 5.6); the firmware is configured with it. "
                   "Default: 1e-7 at 752x480, scaled with the sensor's half diagonal squared (the corners move "
                   "by 2 % on any sensor).")
@click.option("--centre", type=(float, float), default=None, metavar="CX CY",
              help="Centre of distortion, pixels (default: the sensor's centre); the firmware is told it too.")
@click.option("--exposure", type=click.FloatRange(1, 10000), default=50.0, show_default=True,
              help="Exposure, us: the firmware sets the sensor's shutter to it (whole rows), the LEDs are integrated over it.")
@click.option("--shot-gain", type=click.FloatRange(0, 1000), default=4.0, show_default=True,
              help="Electrons per DN for shot noise (0: no shot noise).")
@click.option("--noise", type=click.FloatRange(0, 50), default=2.0, show_default=True, help="Read noise, DN.")
@click.option("--fixed-camera", is_flag=True,
              help="A camera whose window cannot be set (whole frames; the IP's ROI filter selects), timed by "
                   "--hblank, --vblank, --pixel-rate. Default: the register-level image sensor (MT9V034 at 752x480, "
                   "MT9P031 at 2592x1944) on the firmware's I2C bus, as on the board (docs/camera.md).")
@click.option("--hblank", type=click.IntRange(0, 100000), default=8, show_default=True,
              help="With --fixed-camera: line blanking, clocks.")
@click.option("--vblank", type=click.IntRange(0, 10_000_000), default=200, show_default=True,
              help="With --fixed-camera: frame blanking, clocks.")
@click.option("--pixel-rate", type=click.FloatRange(0.01, 3.0), default=3.0, show_default=True,
              help="With --fixed-camera: pixels per 100 MHz clock (3: the IP's full rate).")
@click.option("--can", "can_if", type=click.Choice(["virtual", "udp_multicast"]), default="virtual", show_default=True,
              help="python-can interface of the bus (udp_multicast: other processes can listen and send commands).")
@click.option("--channel", default=None, help="Bus channel (virtual: a name; udp_multicast: a multicast group).")
@click.option("--socketcand", type=click.IntRange(0, 65535), default=None, metavar="PORT",
              help="Also serve the bus to socketcand clients on 127.0.0.1:PORT (0: a free port, printed).")
@click.option("--closed-loop", is_flag=True, help="A controller on the bus drives the robots along squares (eq. 5.10).")
@click.option("--speed", type=click.FloatRange(0.01, 10), default=1.0, show_default=True, help="Robot speed factor.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path), default=Path("build/demo"),
              show_default=True, help="Where the pictures go.")
@click.option("--html", is_flag=True, help="Also a one-page report.html with the table and the pictures.")
@click.option("--no-plots", is_flag=True)
@click.option("--regions", is_flag=True,
              help="Only the core: moving LED spots, regions against the ground truth (no firmware).")
@click.option("--engine", type=click.Choice(["verilator", "model"]), default="verilator", show_default=True,
              help="With --regions: the netlist or the golden model.")
def demo(frames, robots, scene, seed, sensor, k, centre, exposure, shot_gain, noise, fixed_camera, hblank, vblank,
         pixel_rate, can_if, channel, socketcand, closed_loop, speed, out_dir, html, no_plots, regions, engine) -> None:
    """The whole system: robots -> camera -> synthesized IP -> firmware application -> CAN poses."""
    from blobtrack.board.links import LinkError
    from blobtrack.rtl import SimulationError

    try:
        if regions:
            from blobtrack.twin.regions_demo import run_demo

            sys.exit(run_demo(frames=frames, seed=seed, engine=engine))
        from blobtrack.twin.demo import DemoConfig, run_twin_demo
        from blobtrack.twin.system import CameraTiming

        if k is None:
            from blobtrack.twin.demo import default_k

            k = default_k(sensor)
        cfg = DemoConfig(frames=frames, robots=robots, scene=scene, seed=seed, sensor=sensor, k=k,
                         exposure_us=exposure, read_noise=noise, gain_e=shot_gain, centre=centre,
                         camera=CameraTiming(hblank, vblank, pixel_rate) if fixed_camera else None,
                         can=can_if, channel=channel, closed_loop=closed_loop, speed=speed, socketcand=socketcand)
        sys.exit(run_twin_demo(cfg, out_dir, html=html, plots=not no_plots))
    except SimulationError as exc:
        raise click.ClickException(str(exc)) from None
    except LinkError as exc:
        click.echo(f"Error: {exc}", err=True)
        sys.exit(int(exc.code))


@main.command()
@click.option("--frames", type=click.IntRange(1), default=3, show_default=True)
@click.option("--ghdl/--no-ghdl", default=True, show_default=True, help="Also time the GHDL simulation (slow).")
def bench(frames, ghdl) -> None:
    """Simulation speed of the engines at 1023x1024, with the machine it ran on."""
    from blobtrack.verify.bench import run_bench

    run_bench(frames=frames, ghdl=ghdl)


from blobtrack.board.commands import config_cmd, listen_cmd, plot_cmd
from blobtrack.verify.campaign import campaign_cmd
from blobtrack.verify.stress import stress_cmd

main.add_command(campaign_cmd)
main.add_command(config_cmd)
main.add_command(listen_cmd)
main.add_command(plot_cmd)
main.add_command(stress_cmd)


if __name__ == "__main__":
    main()
