"""Gymnasium's checks written out so they run without gymnasium (not packaged in Debian 12);
the checker itself runs in test_gymnasium_checker.py, a ctest entry of its own that reports a
skip when gymnasium is missing."""

import numpy as np

import walkopt

SHORT = {"episode": {"time_limit": 0.5}, "noise": {"initial_joint_stddev": 0.01}}


def test_space_attributes_as_gymnasium_checks():
    env = walkopt.WalkingEnv(**SHORT)
    for space in (env.action_space, env.observation_space):
        assert isinstance(space.shape, tuple)
        assert space.low.shape == space.high.shape == space.shape
        assert space.low.dtype == space.high.dtype == space.dtype == np.float64
        assert np.all(space.low <= space.high)
    assert np.all(np.isfinite(env.action_space.low)), "actions are bounded by the joint limits"
    sample = env.action_space.sample()
    assert env.action_space.contains(sample) and sample.dtype == np.float64


def test_reset_and_step_as_gymnasium_checks():
    env = walkopt.WalkingEnv(**SHORT)
    # reset(seed) is repeatable, sets np_random, and returns (obs in space, info dict).
    obs1, info1 = env.reset(seed=123)
    seed_draw = env.np_random.integers(1 << 30)
    obs2, info2 = env.reset(seed=123)
    assert np.array_equal(obs1, obs2) and info1 == info2
    assert env.np_random.integers(1 << 30) == seed_draw
    assert env.observation_space.contains(obs1)
    # A different seed gives a different (noisy) start; reset() without a seed too.
    assert not np.array_equal(env.reset(seed=124)[0], obs1)
    assert not np.array_equal(env.reset()[0], obs1)
    # options=None and options={} both accepted; step returns the 5-tuple with Python types.
    env.reset(seed=1, options=None)
    env.reset(seed=1, options={})
    result = env.step(env.action_space.sample())
    assert len(result) == 5
    obs, reward, terminated, truncated, info = result
    assert env.observation_space.contains(obs)
    assert isinstance(reward, float) and np.isfinite(reward)
    assert type(terminated) is bool and type(truncated) is bool and isinstance(info, dict)
    # The step does not keep a reference to the caller's action nor hand out shared buffers.
    action = env.action_space.sample()
    obs_a = env.step(action)[0]
    obs_a_copy = obs_a.copy()
    action[:] = 0
    env.step(action)
    assert np.array_equal(obs_a, obs_a_copy)
    # Render metadata as Gymnasium expects it.
    assert env.render_mode is None or env.render_mode in env.metadata["render_modes"]
    assert env.metadata["render_fps"] == 40
    env.close()


def test_accepts_float32_and_lists():
    env = walkopt.WalkingEnv(**SHORT)
    obs, _ = env.reset(seed=4)
    start, size = env.observation_layout["joint_angles"]
    hold = obs[start:start + size]
    a = env.step(hold.astype(np.float32))[0]
    env.reset(seed=4)
    b = env.step(hold.astype(np.float32).astype(np.float64).tolist())[0]
    assert np.array_equal(a, b)
