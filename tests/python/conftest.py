"""Shared fixtures: the checkout's configs, and short episodes so the suite stays fast."""

import os

import pytest

import walkopt
from walkopt import _build_info

SOURCE_DIR = _build_info.SOURCE_DIR
# Exit code of a file whose tests were all skipped: ctest's SKIP_RETURN_CODE for the Python
# entries (tests/CMakeLists.txt), so a skip shows as a skip, not a pass.
SKIPPED_EXIT = 77


def pytest_sessionfinish(session, exitstatus):
    """All tests skipped: exit 77. Some skipped, some run: an error, since ctest would report
    the file as passed and hide the skip; a skippable test goes into a file of its own."""
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    if reporter is None or exitstatus != 0:
        return
    skipped = len(reporter.stats.get("skipped", []))
    ran = len(reporter.stats.get("passed", [])) + len(reporter.stats.get("xfailed", []))
    if skipped and ran:
        print(f"\n{skipped} test(s) skipped beside {ran} run: move them to a file of their own")
        session.exitstatus = 1
    elif skipped:
        session.exitstatus = SKIPPED_EXIT


def source_path(*parts):
    return os.path.join(SOURCE_DIR, *parts)


def block(env, obs, name):
    """The named block of an observation, by the env's declared layout."""
    start, size = env.observation_layout[name]
    return obs[start:start + size]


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
