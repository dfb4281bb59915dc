"""Shared fixtures: the two-link derivation and its compiled model (derived once per session)."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def der2():
    from paperrepro.derivation import derive_upm

    return derive_upm(2)


@pytest.fixture(scope="session")
def model2(der2):
    from paperrepro.numeric import compile_model

    return compile_model(der2)


@pytest.fixture(scope="session")
def paper_cfg():
    from paperrepro.config import check_config

    return check_config({})
