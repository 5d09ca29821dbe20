"""WalkingEnv's Gymnasium contract on real Simbody episodes."""

import math

import numpy as np
import pytest

import walkopt
from conftest import block, source_path


def test_spaces_and_reset_shapes(short_episode):
    env = walkopt.WalkingEnv(**short_episode)
    n = len(env.actuated_joints)
    assert n == 12
    assert env.action_space.shape == (n,)
    assert env.action_space.dtype == np.float64
    assert np.all(env.action_space.low < env.action_space.high)
    names = env.observation_names
    assert env.observation_space.shape == (len(names),)
    layout = env.observation_layout
    assert layout["joint_angles"][1] == layout["joint_speeds"][1] == n
    assert list(block(env, names, "torso_quaternion")) == ["torso_qw", "torso_qx", "torso_qy",
                                                           "torso_qz"]
    assert block(env, names, "joint_angles")[0] == "q_" + env.actuated_joints[0]
    assert list(block(env, names, "foot_forces")) == ["contact_left_n", "contact_right_n"]
    space = env.observation_space
    assert np.all(block(env, space.low, "torso_quaternion") == -1.0)
    assert np.all(block(env, space.high, "torso_quaternion") == 1.0)
    assert np.all(block(env, space.low, "foot_forces") == 0.0)
    assert np.all(np.isinf(block(env, space.high, "foot_forces")))
    obs, info = env.reset(seed=3)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float64
    assert obs.shape == env.observation_space.shape
    assert env.observation_space.contains(obs)
    assert isinstance(info, dict) and info["seed"] == 3 and info["ticks"] == 0
    # Standing on the ground, upright: torso height positive, quaternion of unit norm.
    assert 0.2 < block(env, obs, "torso_position")[2] < 0.5
    assert math.isclose(np.linalg.norm(block(env, obs, "torso_quaternion")), 1.0, rel_tol=1e-9)


def test_step_types_rewards_sum_to_score_and_time_limit(short_episode):
    env = walkopt.WalkingEnv(**short_episode)
    obs, _ = env.reset(seed=1)
    hold = block(env, obs, "joint_angles").copy()  # stand still
    total, steps = 0.0, 0
    while True:
        obs, reward, terminated, truncated, info = env.step(hold)
        assert isinstance(obs, np.ndarray) and obs.shape == env.observation_space.shape
        assert isinstance(reward, float)
        assert isinstance(terminated, bool) and isinstance(truncated, bool)
        total += reward
        steps += 1
        if terminated or truncated:
            break
    assert steps == round(1.0 / env.control_tick)
    assert truncated and not terminated and info["end_reason"] == "time_limit"
    assert info["ticks"] == steps
    assert math.isclose(1.0 + total, info["score"], rel_tol=0, abs_tol=1e-9)
    assert math.isclose(env.score(), info["score"])


def test_fall_terminates(short_episode):
    env = walkopt.WalkingEnv(episode={"time_limit": 5.0})
    obs, _ = env.reset(seed=1)
    # Hips fully flexed one way, knees straight: the robot topples.
    action = env.action_space.high.copy()
    for _ in range(200):
        obs, reward, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            break
    assert terminated and not truncated
    assert info["fell"] and info["end_reason"] in ("fall", "blow_up")


def test_reset_seed_is_deterministic():
    noisy = {"episode": {"time_limit": 0.5}, "noise": {"initial_joint_stddev": 0.02,
                                                        "target_stddev": 0.01}}
    env = walkopt.WalkingEnv(**noisy)
    other = walkopt.WalkingEnv(**noisy)

    def episode(e, seed):
        obs, _ = e.reset(seed=seed)
        trace = [obs]
        action = block(e, obs, "joint_angles").copy()
        done = False
        while not done:
            obs, _, terminated, truncated, _ = e.step(action)
            trace.append(obs)
            done = terminated or truncated
        return np.array(trace)

    a = episode(env, 11)
    b = episode(env, 11)
    c = episode(other, 11)
    assert np.array_equal(a, b) and np.array_equal(a, c)
    assert not np.array_equal(a, episode(env, 12))
    # reset() without a seed continues the generator of the last seed: also reproducible.
    env.reset(seed=5)
    first = [env.reset()[1]["seed"] for _ in range(3)]
    env.reset(seed=5)
    assert [env.reset()[1]["seed"] for _ in range(3)] == first


def test_python_gait_loop_matches_cpp_episode(robust_genes):
    """The same gait stepped through the binding scores exactly what the C++ problem scores."""
    individual = source_path("configs", "gaits", "cmaes_flat_robust.yaml")
    overrides = {"episode": {"time_limit": 3.0}}
    env = walkopt.WalkingEnv(individual, **overrides)
    problem = walkopt.WalkingProblem(individual, **overrides)
    for seed in (7, 8):
        info = walkopt.run_gait_episode(env, robust_genes, seed)
        run = problem.run_episode(robust_genes, seed)
        assert info["score"] == run.score
        assert info["dx"] == run.dx and info["ticks"] == round(run.duration_s / 0.025)
    assert run.dx > 0.3  # it walks


def test_run_episode_run_index_picks_the_course_per_run(robust_genes):
    """Under a terrain's per_run, run r walks the range's course r, as that course alone."""
    individual = source_path("configs", "gaits", "cmaes_flat_robust.yaml")
    genes = robust_genes
    course = {"type": "course", "random": {"seeds": [101, 102], "per_run": True}}
    per_run = walkopt.WalkingProblem(individual, terrain=course, episode={"time_limit": 8.0})
    for seed in (102, 101):
        alone = walkopt.WalkingProblem(
            individual,
            terrain={"type": "course", "random": {"seed": seed}},
            episode={"time_limit": 8.0},
        )
        run = per_run.run_episode(genes, 5, run=seed - 101)
        assert run.along == alone.run_episode(genes, 5).along
        assert run.score == alone.run_episode(genes, 5).score
    assert run.along > 2.0  # past the 2 m flat start: the courses differ under its feet


def test_python_gait_loop_matches_cpp_episode_with_rate_terms(robust_genes):
    """The pitch and roll rate terms read the torso attitude the same way in both loops."""
    individual = source_path("configs", "gaits", "cmaes_flat_robust.yaml")
    overrides = {"episode": {"time_limit": 2.0}}
    env = walkopt.WalkingEnv(individual, **overrides)
    problem = walkopt.WalkingProblem(individual, **overrides)
    genes = dict(robust_genes, Kd=0.01, Kr=0.015)
    info = walkopt.run_gait_episode(env, genes, 7)
    run = problem.run_episode(genes, 7)
    assert info["score"] == run.score and info["dy"] == run.dy
    assert run.score != problem.run_episode(robust_genes, 7).score  # the terms act


def test_torso_attitude_reads_the_quaternion(short_episode):
    env = walkopt.WalkingEnv(**short_episode)
    start, size = env.observation_layout["torso_quaternion"]  # w, x, y, z
    half = 0.5 * 0.2  # a 0.2 rad rotation about each axis in turn
    for axis, index in (("roll", start + 1), ("pitch", start + 2), ("yaw", start + 3)):
        obs = np.zeros(env.observation_space.shape)
        obs[start], obs[index] = np.cos(half), np.sin(half)
        yaw, pitch, roll = walkopt.torso_attitude(obs)
        got = {"yaw": yaw, "pitch": pitch, "roll": roll}
        for name, value in got.items():
            assert value == pytest.approx(0.2 if name == axis else 0.0, abs=1e-12), (axis, name)
    with pytest.raises(ValueError):
        walkopt.torso_attitude(np.zeros(start + size - 1))


def test_render_returns_pose_recording(short_episode):
    env = walkopt.WalkingEnv(render_mode="poses", **short_episode)
    obs, _ = env.reset(seed=2)
    for _ in range(4):
        env.step(block(env, obs, "joint_angles"))
    frames = env.render()
    assert frames["poses"].shape[1:] == (len(frames["bodies"]), 7)
    assert frames["t"].shape[0] == frames["poses"].shape[0] >= 4
    assert "torso" in frames["bodies"][0].lower() or len(frames["bodies"]) > 1
    assert frames["torso"].shape[1] == 4
    assert walkopt.WalkingEnv(**short_episode).render() is None


def test_settings_through_the_yaml_readers():
    env = walkopt.WalkingEnv("terrain: {type: ramp, ramp_angle_deg: 3}", episode={"time_limit": 2})
    assert env.settings["terrain"]["type"] == "ramp"
    assert env.settings["episode"]["time_limit"] == 2
    from_file = walkopt.WalkingEnv(source_path("configs", "paper_ramp.yaml"))
    assert from_file.settings["terrain"]["type"] == "ramp"


def test_bad_arguments_raise_with_the_argument_named(short_episode):
    env = walkopt.WalkingEnv(**short_episode)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(12))
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action"):
        env.step(np.zeros(3))
    with pytest.raises(TypeError):
        env.step("walk")
    with pytest.raises(TypeError, match="seed"):
        env.reset(seed=1.5)
    with pytest.raises(ValueError, match="seed"):
        env.reset(seed=-1)
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"pos": []})
    with pytest.raises(ValueError, match="pose"):
        env.reset(options={"pose": [0.0]})
    with pytest.raises(ValueError, match=r"terain.*did you mean 'terrain'"):
        walkopt.WalkingEnv(terain={"type": "ramp"})
    with pytest.raises(ValueError, match=r"episode\.time_limit"):
        walkopt.WalkingEnv(episode={"time_limit": "long"})
    with pytest.raises(ValueError, match="<yaml>"):
        walkopt.WalkingEnv("terrain: [unclosed")
    with pytest.raises(TypeError, match="config"):
        walkopt.WalkingEnv(42)
    with pytest.raises(ValueError, match="render_mode"):
        walkopt.WalkingEnv(render_mode="human")


def test_envs_step_in_threads_with_the_gil_released(robust_genes):
    """Two envs stepped from two Python threads at once (each step releases the GIL) give the
    episodes they give one after the other."""
    import threading

    overrides = {"episode": {"time_limit": 1.5}}
    envs = [walkopt.WalkingEnv(**overrides) for _ in range(2)]
    expected = [walkopt.run_gait_episode(e, robust_genes, 30 + i) for i, e in enumerate(envs)]
    got = [None, None]

    def work(i):
        got[i] = walkopt.run_gait_episode(envs[i], robust_genes, 30 + i)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert got == expected
