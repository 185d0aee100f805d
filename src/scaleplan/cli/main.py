"""Entry point of the ``scaleplan`` command.

Each subcommand is a module in this package with ``add_arguments(parser)`` and
``run(args) -> int``; :data:`COMMANDS` lists them (name -> module, one-line help).
Errors the user can cause become one line on stderr and the error's exit code.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Collection, Sequence

from scaleplan import __version__
from scaleplan.errors import ScaleplanError
from scaleplan.printable import MAX_MESSAGE_CHARS, printable
from scaleplan.settings import set_data_dir

COMMANDS: dict[str, tuple[str, str]] = {
    "graph": ("scaleplan.cli.graph", "print a domain's action graph"),
    "filter": ("scaleplan.cli.filter", "filter a scene down to what some terminal actions need"),
    "solve": ("scaleplan.cli.solve", "solve a PDDL problem and validate the plan"),
    "plan": ("scaleplan.cli.plan", "turn an instruction into a validated multi-robot plan"),
    "execute": ("scaleplan.cli.execute", "run a saved plan.json again in a simulator and score it"),
    "validate": ("scaleplan.cli.validate", "check a plan (plan.json or sas_plan) against a PDDL domain and problem"),
    "bench": ("scaleplan.cli.bench", "run benchmark tasks with one or more methods"),
    "report": ("scaleplan.cli.report", "print tables from a benchmark run directory"),
    "serve": ("scaleplan.cli.serve", "serve POST /plan over HTTP on this machine, kept warm between calls"),
}


def command_of(argv: Sequence[str]) -> str | None:
    """The subcommand named in ``argv`` (skipping the global options), or None.

    >>> command_of(["--data-dir", "plan", "graph", "--domain", "household"])
    'graph'
    >>> command_of(["--version"]) is None
    True
    """
    tokens = iter(argv)
    for token in tokens:
        if token == "--data-dir":
            next(tokens, None)
        elif not token.startswith("-"):
            return token if token in COMMANDS else None
    return None


def build_parser(commands: Collection[str] | None = None) -> argparse.ArgumentParser:
    """The parser; only the modules of ``commands`` (default: all) are imported and get their options.

    Importing a subcommand's module is most of the start-up time (the pipeline, the planners),
    so ``scaleplan --version`` imports none and ``scaleplan graph`` imports only the graph module.
    """
    parser = argparse.ArgumentParser(
        prog="scaleplan",
        description="Language-enabled task planning for heterogeneous multi-robot teams.",
    )
    parser.add_argument("--version", action="version", version=f"scaleplan {__version__}")
    parser.add_argument(
        "--data-dir",
        metavar="DIR",
        help="reference data directory (AI2-THOR scenes, benchmarks, robots); default: $SCALEPLAN_DATA",
    )
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (module_name, help_text) in COMMANDS.items():
        sub = subparsers.add_parser(name, help=help_text)
        if commands is not None and name not in commands:
            continue
        module = importlib.import_module(module_name)
        sub.description = module.__doc__
        module.add_arguments(sub)
        sub.set_defaults(run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    arguments = sys.argv[1:] if argv is None else list(argv)
    command = command_of(arguments)
    parser = build_parser(() if command is None else (command,))
    args = parser.parse_args(arguments)
    if args.data_dir:
        set_data_dir(args.data_dir)
    if not getattr(args, "run", None):
        parser.print_help()
        return 2
    try:
        return int(args.run(args))
    except ScaleplanError as exc:
        print(f"scaleplan {args.command}: error: {printable(exc, MAX_MESSAGE_CHARS)}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("scaleplan: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
