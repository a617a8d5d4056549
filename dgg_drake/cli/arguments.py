"""What every `dgg-drake` command shares: its parser (with --verbose and an example) and the
argument types of its flags."""

from __future__ import annotations

import argparse


def _subparser(subparsers, name: str, help: str, description: str, epilog: str):
    """A command's parser, with the options every command has (--verbose) and its example."""
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--verbose", action="store_true", help="print the traceback of an error")
    return subparsers.add_parser(
        name,
        parents=[common],
        help=help,
        description=description,
        epilog=epilog,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )


def _non_negative_float(text: str) -> float:
    """A number of seconds >= 0 (a flag's value)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not (value >= 0 and value < float("inf")):
        raise argparse.ArgumentTypeError(f"must be a finite number >= 0, got {text}")
    return value


def _seconds(text: str) -> float:
    """A number of seconds (its range is checked with the scenario's rule, scenario.check_duration)."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
