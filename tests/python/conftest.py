"""Shared paths of the python_* tests (CTest sets PYTHONPATH=build-X/python and TANDEM_BIN, the CLI oracle)."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BOXES = str(ROOT / "configs/scenarios/boxes.yaml")
MINI = str(ROOT / "configs/python_ppo.yaml")  # the flat mini-curriculum: builds in well under a second


@pytest.fixture(scope="session")
def tandem_bin():
    path = os.environ.get("TANDEM_BIN")
    if not path or not os.path.exists(path):
        pytest.skip("TANDEM_BIN (the tandem CLI) not set; CTest sets it")
    return path
