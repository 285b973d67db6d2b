"""The ``--condition`` / ``--conditions all`` options the evaluation commands share, and the names they ask for."""

from __future__ import annotations

import argparse


def add_condition_arguments(parser: argparse.ArgumentParser, *, scored: str) -> None:
    """Add ``--condition NAME`` (repeatable) and ``--conditions all``; ``scored`` says what each row scores."""
    parser.add_argument("--condition", action="append", default=[], metavar="NAME",
                        help=f"score {scored} of this held-out condition apart, one row each (repeatable; "
                             "'default' is the default scenes; names: edge.sim.conditions)")
    parser.add_argument("--conditions", choices=["all"], default=None,
                        help="'all': the default scenes and every held-out condition, one row each")


def requested_conditions(args: argparse.Namespace) -> list[str]:
    """The condition names of ``args``, once each: "default" first with ``--conditions all`` or no
    ``--condition``, then the named ones (every condition with ``all``).

    Raises
    ------
    SystemExit
        An unknown name; the message lists the known ones.

    Examples
    --------
    >>> requested_conditions(argparse.Namespace(condition=["backlit", "default"], conditions=None))
    ['backlit', 'default']
    >>> requested_conditions(argparse.Namespace(condition=[], conditions=None))
    ['default']
    """
    from edge.sim.conditions import condition_names

    first = ["default"] if args.conditions or not args.condition else []
    try:
        return list(dict.fromkeys(first + condition_names(args.condition, all_=bool(args.conditions))))
    except ValueError as e:
        raise SystemExit(f"--condition: {e}") from None
