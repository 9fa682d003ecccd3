"""`spindle analyze MODEL [-o report.pdf]`: the robot analysis report (book §18.6).

MODEL is a SMURF file, or a spanning-tree URDF followed by its submechanism YAML file. Any failure
ends with one line on stderr and exit status 2 (as every spindle command), never a traceback.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time


class _Progress:
    """A one-line progress bar on stderr, redrawn in place on a terminal and printed once per
    stage otherwise (so that CI logs stay short)."""

    def __init__(self, enabled: bool):
        self.enabled = enabled
        self.tty = sys.stderr.isatty()
        self.stage = None
        self.start = time.monotonic()

    def __call__(self, stage: str, done: int, total: int) -> None:
        if not self.enabled:
            return
        if self.tty:
            width = 30
            filled = int(width * done / max(total, 1))
            sys.stderr.write(f"\r  {stage:<40.40} [{'#' * filled}{'.' * (width - filled)}] {done}/{total}")
            if done >= total:
                sys.stderr.write("\n")
            sys.stderr.flush()
        elif done >= total and stage != self.stage:
            sys.stderr.write(f"  {stage}: {total} done ({time.monotonic() - self.start:.1f} s)\n")
        if done >= total:
            self.stage = stage


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="spindle analyze", description=__doc__.splitlines()[0])
    p.add_argument("model", nargs="+", metavar="MODEL", help="a .smurf file, or URDF and submechanism YAML")
    p.add_argument("-o", "--output", default="report.pdf", help="PDF to write (default: report.pdf)")
    p.add_argument("--joint-limits", metavar="YAML",
                   help="HyRoDyn joint-limits file overriding the URDF limits of the listed joints")
    p.add_argument("--end-effector", action="append", default=[], metavar="LINK[@X,Y,Z]",
                   help="link whose frame origin (or the point X,Y,Z in the link frame, in m) to analyse; "
                        "repeatable; default: the centre of mass of every tip link")
    p.add_argument("--samples", type=int, default=3000, help="workspace samples per end effector (default 3000)")
    p.add_argument("--seed", type=int, default=1, help="random seed of the workspace sampling")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress output")
    return p


def _load(core, files: list[str]):
    if len(files) == 1:
        if not files[0].endswith(".smurf"):
            raise core.Error(f"{files[0]}: give a .smurf file, or a URDF and its submechanism file")
        return core.load_smurf(files[0])
    if len(files) == 2:
        return core.load_hybrid(files[0], files[1])
    raise core.Error(f"expected one SMURF file or a URDF and a submechanism file, got {len(files)} files")


def _end_effector(core, robot, arg: str):
    link, _, point = arg.partition("@")
    ee = robot.end_effector(robot.check_end_effector(link), at_com=False)
    if point:
        try:
            xyz = [float(v) for v in point.split(",")]
        except ValueError:
            xyz = []
        if len(xyz) != 3 or not all(map(math.isfinite, xyz)):
            raise core.Error(f"--end-effector '{arg}': the point must be three finite numbers X,Y,Z [m]")
        ee = robot.end_effector_at(link, xyz)
    return ee


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    prog = "spindle analyze"
    try:
        from . import _spindle as core
        from . import analysis
    except ImportError as e:
        print(f"{prog}: error: the spindle Python module is not available ({e})", file=sys.stderr)
        return 2
    if args.samples < 1:
        print(f"{prog}: error: --samples must be at least 1", file=sys.stderr)
        return 2
    try:
        for f in args.model + ([args.joint_limits] if args.joint_limits else []):
            if not os.path.isfile(f):
                raise core.Error(f"{f}: no such file")
        model = _load(core, args.model)
        limits = analysis.read_joint_limits(args.joint_limits) if args.joint_limits else None
        robot = analysis.Robot(model, limits)
        # A link the user names is analysed at its frame origin; the tips found automatically at
        # their centre of mass, since tip links often have their origin on the last joint axis.
        ees = [_end_effector(core, robot, arg) for arg in args.end_effector] or \
            [robot.end_effector(f, at_com=True) for f in robot.default_end_effectors()]
        from . import report  # matplotlib is only needed once the inputs are known to be good

        progress = _Progress(not args.quiet)
        start = time.monotonic()
        rep = report.Report(robot, args.output, args.model, ees, args.samples, args.seed, progress,
                            args.joint_limits)
        sections = rep.build()
        if not args.quiet:
            print(f"{prog}: wrote {args.output}: {len(sections)} pages, sections: "
                  f"{', '.join(dict.fromkeys(sections))} ({time.monotonic() - start:.1f} s)", file=sys.stderr)
        return 0
    except core.Error as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"{prog}: error: {e.filename or args.output}: {e.strerror}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
