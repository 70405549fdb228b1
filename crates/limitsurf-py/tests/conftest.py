"""Shared helpers: the command-line tool the Python results are compared with."""

import os
import subprocess
from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def cli() -> Path:
    """The `limitsurf` binary built from the same sources (scripts/test sets
    LIMITSURF_CLI). Missing, the comparisons fail rather than pass quietly."""
    path = os.environ.get("LIMITSURF_CLI")
    assert path, "set LIMITSURF_CLI to the limitsurf binary (scripts/test does)"
    assert Path(path).is_file(), f"LIMITSURF_CLI={path} is not a file"
    return Path(path)


def run(cli: Path, *args: str) -> str:
    """Run the CLI, return its standard output, fail with its stderr."""
    done = subprocess.run([str(cli), *args], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


def run_fails(cli: Path, *args: str) -> str:
    """Run the CLI expecting exit 2 (bad input); return its stderr."""
    done = subprocess.run([str(cli), *args], capture_output=True, text=True)
    assert done.returncode == 2, (done.returncode, done.stderr)
    return done.stderr
