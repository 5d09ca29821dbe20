"""Gymnasium's own env checker, when gymnasium is importable. Not packaged in Debian 12: there
the test is skipped and ctest reports the skip (conftest.py, exit code 77)."""

import pytest

import walkopt

SHORT = {"episode": {"time_limit": 0.5}, "noise": {"initial_joint_stddev": 0.01}}


def test_gymnasium_env_checker():
    checker = pytest.importorskip("gymnasium.utils.env_checker")
    checker.check_env(walkopt.WalkingEnv(**SHORT), skip_render_check=True)
