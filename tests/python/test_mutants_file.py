"""The mutation suite's list (tests/mutation/mutants.toml, `make mutate`) still applies to the code:
every mutant's text occurs exactly once in its file, so an edit that moves or rewrites a mutated line
fails here instead of breaking `make mutate` later."""
import importlib.util
from pathlib import Path

import pytest

RUN = Path(__file__).resolve().parents[1] / "mutation" / "run.py"


def test_every_mutant_matches_its_file_once():
    spec = importlib.util.spec_from_file_location("mutation_run", RUN)
    run = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(run)
    mutants = run.load()
    assert len(mutants) > 30
    try:
        run.check_matches(mutants)
    except SystemExit as e:  # check_matches names the mutant and the file
        pytest.fail(str(e))
