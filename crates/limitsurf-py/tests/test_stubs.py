"""The type stubs and docstrings cover the whole compiled module."""

import re
from pathlib import Path

import limitsurf
from limitsurf import _limitsurf

STUB = Path(limitsurf.__file__).with_name("_limitsurf.pyi")


def public(module):
    return {n for n in dir(module) if not n.startswith("_")}


def test_stub_names_every_class_and_function():
    text = STUB.read_text()
    named = set(re.findall(r"^(?:class|def) (\w+)", text, re.M))
    assert public(_limitsurf) == named


def test_every_stubbed_method_exists_and_everything_has_a_docstring():
    text = STUB.read_text()
    for cls, body in re.findall(r"^class (\w+).*?:\n((?:    .*\n|\n)*)", text, re.M):
        for method in re.findall(r"^    def (\w+)", body, re.M):
            if not method.startswith("__"):
                assert hasattr(getattr(limitsurf, cls), method), f"{cls}.{method}"
    for name in public(_limitsurf):
        assert getattr(_limitsurf, name).__doc__, name
    for name in ("from_trimesh", "to_trimesh", "to_pyvista"):
        assert getattr(limitsurf, name).__doc__


def test_the_worked_example_prints_the_documented_table(capsys):
    """docs/python.md quotes this example's output: the table must still be it."""
    import importlib.util

    path = Path(__file__).parents[1] / "examples" / "figure_one.py"
    spec = importlib.util.spec_from_file_location("figure_one", path)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    example.main(["figure_one.py"])
    printed = capsys.readouterr().out
    docs = (Path(__file__).parents[3] / "docs" / "python.md").read_text()
    for line in printed.splitlines():
        assert line in docs, line
