"""The observation's layout as Python sees it: walkopt's env names where each block is."""

import numpy as np

import walkopt


def test_layout_blocks_cover_the_observation_in_order(short_episode):
    env = walkopt.WalkingEnv(**short_episode)
    layout = env.observation_layout
    assert list(layout)[:2] == ["torso_position", "torso_quaternion"]
    offset = 0
    for name, (start, size) in layout.items():
        assert start == offset, name
        offset += size
    assert offset == env.observation_space.shape[0]
    start, size = layout["joint_angles"]
    assert size == len(env.actuated_joints)
    assert env.observation_names[start] == "q_" + env.actuated_joints[0]


def test_torso_and_contact_blocks_hold_a_standing_robot(short_episode):
    env = walkopt.WalkingEnv(**short_episode)
    obs, _ = env.reset(seed=1)
    start, size = env.observation_layout["torso_quaternion"]
    assert np.isclose(np.linalg.norm(obs[start:start + size]), 1.0)
    start, size = env.observation_layout["foot_forces"]
    assert obs[start:start + size].sum() > 0
