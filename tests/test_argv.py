"""The survey options as flags (boustro.argv): library messages name options by their Python
names (`` `name` ``), never by a flag; the command spells each as its flag and the web API as
its key, and every flag a message of the command names exists."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from boustro.argv import error_message, flag_of, options_of
from boustro.errors import OPTION, InvalidSettings, naming
from boustro.main import parser

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "boustro"
#: The modules that speak to the user in flags: the program, the command, the batch and the
#: argv layer under them.
FLAG_MODULES = {"main", "cli", "batch", "argv"}
#: Not our options: the SITL harness drives ArduCopter's own program by its flags.
FOREIGN_FLAGS = {"sitl"}
FLAG = re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")


def messages(path: Path) -> list[tuple[int, str]]:
    """The string constants of a module that are not docstrings, with their lines (an
    f-string's pieces each on its own)."""
    tree = ast.parse(path.read_text())
    docs = {id(n.body[0].value) for n in ast.walk(tree)
            if isinstance(n, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef)
            and n.body and isinstance(n.body[0], ast.Expr)
            and isinstance(n.body[0].value, ast.Constant)}
    return [(n.lineno, n.value) for n in ast.walk(tree)
            if isinstance(n, ast.Constant) and isinstance(n.value, str) and id(n) not in docs]


def library_files() -> list[Path]:
    top = FLAG_MODULES | FOREIGN_FLAGS | {"server", "web", "__main__"}
    return [f for f in sorted(PACKAGE.rglob("*.py"))
            if f.relative_to(PACKAGE).parts[0].removesuffix(".py") not in top]


def known_flags() -> set[str]:
    out: set[str] = set()

    def walk(p):
        for a in p._actions:
            out.update(a.option_strings)
            if isinstance(getattr(a, "choices", None), dict):
                for sub in a.choices.values():
                    walk(sub)

    walk(parser())
    return out


def test_no_library_message_names_a_flag():
    found = [f"{f.relative_to(PACKAGE)}:{line}: {FLAG.search(text).group()}"
             for f in library_files() for line, text in messages(f) if FLAG.search(text)]
    assert found == []


def test_the_checker_finds_a_flag_in_a_message_and_not_in_a_docstring(tmp_path: Path):
    probe = tmp_path / "probe.py"
    probe.write_text('"""Give --spacing."""\n\ndef f(x):\n    """Not --this."""\n'
                     '    raise ValueError(f"raise --max-items to {x}")\n')
    hits = [t for _, t in messages(probe) if FLAG.search(t)]
    assert hits == ["raise --max-items to "]


def test_every_option_a_library_message_names_is_a_flag_of_the_command():
    flags = known_flags()
    names = {m for f in library_files() for _, text in messages(f)
             for m in OPTION.findall(text)}
    assert names >= {"dem", "endurance", "max_items", "sortie_overlap", "spacing"}
    assert {n: flag_of(n) for n in names if flag_of(n) not in flags} == {}


def test_every_flag_a_message_of_the_command_names_exists():
    flags = known_flags() | {"--help"}
    named = {(f.name, m) for f in sorted(PACKAGE.glob("*.py"))
             if f.stem in FLAG_MODULES for _, text in messages(f) for m in FLAG.findall(text)}
    assert named and {m for _, m in named} - flags == set()


def test_an_error_names_the_flag_in_the_command_and_the_key_in_the_api():
    from boustro.server import api_message

    e = InvalidSettings("sortie_overlap", "fewer than the legs: lower `sortie_overlap` or "
                        "raise `endurance`")
    assert error_message(e) == ("--sortie-overlap: fewer than the legs: lower "
                                "--sortie-overlap or raise --endurance")
    assert api_message(e) == ("sortie_overlap: fewer than the legs: lower sortie_overlap or "
                              "raise endurance")
    # Parameters of the library that are not options keep the name the command maps.
    assert flag_of("sensor_width") == "--sensor" and flag_of("kind") == "--vehicle"
    assert naming("no `such` name", flag_of) == "no such name"


@pytest.mark.parametrize("argv,option,problem", [
    (["--home", "1;2"], "home", "must be X,Y in the input's CRS"),
    (["--origin", "23.7"], "origin", "must be LON,LAT in degrees"),
    (["--entry", "up"], "entry", "must be auto or one of N, NE"),
])
def test_bad_option_text_names_the_option(argv, option, problem):
    args = parser().parse_args(["plan", "f.geojson", "-o", "p.geojson", "--spacing", "10",
                                *argv])
    with pytest.raises(InvalidSettings) as e:
        options_of(args)
    assert e.value.option == option and problem in e.value.problem


def test_the_flags_give_the_options_by_their_types():
    args = parser().parse_args(["plan", "f.geojson", "-o", "p.plan", "--sensor", "13.2", "8.8",
                                "--image", "5472", "3648", "--focal", "8.8", "--home",
                                "23.5,61.25", "--altitude", "80", "--edge-photos"])
    o = options_of(args)
    assert o.sensor == (13.2, 8.8) and o.image == (5472, 3648) and o.home == (23.5, 61.25)
    assert o.edge_photos is True and o.altitude == 80.0 and o.margin == 5.0


def test_the_navigation_flags_are_the_options_the_model_takes():
    from boustro.app import NAVIGATION_KEYS
    from boustro.argv import NAVIGATION_OPTIONS

    assert tuple(flag[2:].replace("-", "_") for flag, *_ in NAVIGATION_OPTIONS) == \
        NAVIGATION_KEYS
