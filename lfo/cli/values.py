"""Argument types for the command line: a bad number is refused by argparse with its flag named."""

from __future__ import annotations

import argparse
import math

MAX_SEED = 2**32 - 1


def integer(low: int, high: int | None = None):
    """An ``int`` argument in [low, high]; ``lfo: error: argument --size: must be ...`` (exit 2) otherwise."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            value = None
        if value is None or value < low or (high is not None and value > high):
            bound = f"between {low} and {high}" if high is not None else f">= {low}"
            raise argparse.ArgumentTypeError(f"must be an integer {bound}, got {text!r}")
        return value

    return parse


def positive(text: str) -> float:
    """A finite ``float`` > 0."""
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"must be a positive number, got {text!r}")
    return value


seed = integer(0, MAX_SEED)


def add_hand_box(parser) -> None:
    """``--hand-box X0 Y0 X1 Y1`` (recognize, teach): the hand's box in the image, in pixels."""
    parser.add_argument(
        "--hand-box",
        nargs=4,
        type=float,
        metavar=("X0", "Y0", "X1", "Y1"),
        help="the hand's box in the image (pixels): crop a square around it (default: the full frame)",
    )


def add_engine(parser) -> None:
    """``--engine local|ray`` and ``--address ADDR`` (teach --batch, synth): who runs the workers."""
    parser.add_argument(
        "--engine",
        choices=("local", "ray"),
        default="local",
        help="local: worker processes on this machine (default); ray: Ray actors (see --address)",
    )
    parser.add_argument(
        "--address",
        metavar="ADDR",
        help="--engine ray: the Ray cluster to join (host:port from 'ray start --head'); default: start one here",
    )
