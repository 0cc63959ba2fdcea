"""The ``boustro`` program: one parser over the front ends' commands, each run by its own
front end (:mod:`boustro.cli`: plan, show, cameras; :mod:`boustro.batch`; :mod:`boustro.server`,
imported only when served, as it needs the ``web`` extra). The only module that imports the
front ends; they never import each other. Errors become one line on stderr with exit code
2 (bad input or options) or 3 (a failed safety check)."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from . import __version__, batch, cli
from .argv import error_message, internal_message
from .errors import BoustroError, MissingExtra


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit code 2
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def parser(parser_class: type[argparse.ArgumentParser] = _Parser) -> argparse.ArgumentParser:
    """Every command and its options."""
    p = parser_class(prog="boustro", description=cli.DESCRIPTION,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"boustro {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=parser_class)
    cli.add_commands(sub)
    batch.add_command(sub)
    sv = sub.add_parser("serve", help="the interactive planner: draw, plan live, download "
                        "(needs boustro[web])")
    sv.add_argument("--port", type=int, default=8765)
    sv.add_argument("--host", default="127.0.0.1",
                    help="address to listen on (default 127.0.0.1: this machine only)")
    sv.add_argument("--open", action="store_true", help="open the page in a browser")
    return p


def _serve(args: argparse.Namespace) -> int:
    try:
        from .server import serve
    except ImportError as e:
        if e.name and e.name.split(".")[0] in ("starlette", "uvicorn"):
            raise MissingExtra("boustro serve", "web") from None
        raise
    return serve(args.host, args.port, args.open)


def main(argv: Sequence[str] | None = None) -> int:
    p = parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["batch"]:
        args, rest = p.parse_known_args(argv)
    else:
        args, rest = p.parse_args(argv), []
    if args.command is None:
        p.print_help()
        return 2
    try:
        if args.command == "batch":
            return batch.command(args, rest, p)
        if args.command == "serve":
            return _serve(args)
        return cli.run(args, p)
    except BoustroError as e:
        if getattr(args, "debug", False):
            raise
        print(f"boustro: error: {error_message(e, p)}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        print("boustro: interrupted", file=sys.stderr)
        return 130
    except Exception as e:  # a bug of ours or of a library: said in one line, not a traceback
        if getattr(args, "debug", False):
            raise
        print(f"boustro: internal error: {internal_message(e)}", file=sys.stderr)
        return 1


__all__ = ["main", "parser"]
