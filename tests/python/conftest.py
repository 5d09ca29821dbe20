"""Shared fixtures: the checkout's configs, and short episodes so the suite stays fast."""

import os

import pytest

import walkopt
from walkopt import _build_info

SOURCE_DIR = _build_info.SOURCE_DIR


def source_path(*parts):
    return os.path.join(SOURCE_DIR, *parts)


@pytest.fixture
def short_episode():
    """Settings overrides for a 1 s episode under the default physics."""
    return {"episode": {"time_limit": 1.0}}


@pytest.fixture
def robust_genes():
    """The robustness-trained flat gait (walks its whole episode; uses the heading loop)."""
    return walkopt.load_yaml(source_path("configs", "gaits", "cmaes_flat_robust.yaml"))[
        "genes"
    ]
