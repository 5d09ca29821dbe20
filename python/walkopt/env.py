"""WalkingEnv: the Simbody NAO walking environment with Gymnasium's API."""

import numbers

import numpy as np

from . import _walkopt
from ._config import config_text
from .spaces import Box

try:
    import gymnasium

    _EnvBase = gymnasium.Env
except ImportError:

    class _EnvBase:
        """What WalkingEnv needs of gymnasium.Env: np_random seeded by reset(seed=...)."""

        metadata = {}
        render_mode = None
        _np_random = None

        @property
        def np_random(self):
            if self._np_random is None:
                self._np_random = np.random.default_rng()
            return self._np_random

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                self._np_random = np.random.default_rng(seed)

        @property
        def unwrapped(self):
            return self

        def close(self):
            pass


def check_seed(seed, name="seed"):
    """`seed` as a Python int in [0, 2**64), or TypeError/ValueError naming the argument."""
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"{name}: expected a non-negative integer, got {type(seed).__name__}")
    if not 0 <= int(seed) < 2**64:
        raise ValueError(f"{name}: must be in [0, 2**64), got {seed}")
    return int(seed)


class WalkingEnv(_EnvBase):
    """The NAO walking environment (env/walking_env.h) with Gymnasium's API.

    config: None (defaults), a YAML file (a study or individual file is read by its
    `problem:` mapping), YAML text, or a dict, in the walking problem's layout: `env`,
    `terrain`, `episode`, `noise` (docs/environment.md). Keyword overrides merge over it,
    e.g. WalkingEnv(terrain={"type": "ramp"}, episode={"time_limit": 5}).

    An action is one servo target per actuated joint (rad, clamped to the joint limits; a
    non-finite entry holds that joint's previous target), held for one control tick. The
    reward is the tick's increase of the paper's equation-5 score, so 1 + the sum of an
    episode's rewards is info["score"]. terminated: the robot fell (or the simulation blew
    up, info["blew_up"]); truncated: any other end (time limit, max_distance, a ramp stop
    rule), named by info["end_reason"].
    """

    metadata = {"render_modes": ["poses"], "render_fps": 40}

    def __init__(self, config=None, render_mode=None, **overrides):
        if render_mode not in (None, "poses"):
            raise ValueError(f"render_mode: expected None or 'poses', got {render_mode!r}")
        text, source, settings = config_text(config, overrides)
        self._core = _walkopt.Env(text, source, settings)
        self.render_mode = render_mode
        self.metadata = dict(self.metadata, render_fps=round(1.0 / self._core.control_tick))
        self._body_names = None
        if render_mode == "poses":
            self._body_names = self._core.body_names()  # before any reset: it resets
            self._core.set_record_bodies(True)
        self.action_space = Box(
            low=self._core.lower_limits, high=self._core.upper_limits, dtype=np.float64
        )
        # The environment's declared layout: names and bounds per element (observation_names).
        self.observation_space = Box(
            low=self._core.observation_low, high=self._core.observation_high, dtype=np.float64
        )
        self.episode_seed = None

    @property
    def observation_names(self):
        """One name per observation element, e.g. "torso_qw", "q_LKneePitch"."""
        return list(self._core.observation_names)

    @property
    def observation_layout(self):
        """{block: (offset, size)} in the observation's order: obs[offset:offset + size] of
        "torso_quaternion", "joint_angles", "foot_forces", ..."""
        return dict(self._core.observation_layout)

    @property
    def actuated_joints(self):
        """Joint names in action order."""
        return list(self._core.actuated_joints)

    @property
    def control_tick(self):
        return self._core.control_tick

    @property
    def settings(self):
        """The walking problem settings in force (as a study's `problem:` would hold them)."""
        return self._core.settings

    def reset(self, *, seed=None, options=None):
        """Starts an episode. reset(seed=s) runs the C++ Reset(s), as `study replay` does;
        reset() draws the episode seed from np_random (seeded by the last seed given).
        options: {"pose": angles} starts from that pose (one angle per actuated joint)."""
        if seed is not None:
            seed = check_seed(seed)
        options = {} if options is None else options
        if not isinstance(options, dict):
            raise TypeError(f"options: expected a dict, got {type(options).__name__}")
        unknown = set(options) - {"pose"}
        if unknown:
            raise ValueError(f"options: unknown key {sorted(unknown)[0]!r} (known: 'pose')")
        super().reset(seed=seed)
        episode_seed = seed if seed is not None else int(self.np_random.integers(0, 2**63))
        pose = options.get("pose")
        pose = [] if pose is None else np.asarray(pose, dtype=np.float64).ravel().tolist()
        obs = self._core.reset(episode_seed, pose)
        self.episode_seed = episode_seed
        info = self._core.info()
        info["seed"] = episode_seed
        return obs, info

    def step(self, action):
        """(observation, reward, terminated, truncated, info); the GIL is released while
        Simbody integrates the tick."""
        return self._core.step(action)

    def score(self):
        """The paper's equation 5 for the episode so far."""
        return self._core.score()

    def render(self):
        """With render_mode="poses": the recording of the episode so far, a dict of
        t (T,), poses (T, bodies, 7: x, y, z, qw, qx, qy, qz), bodies (names); also the
        torso's path, torso (T, 4: t, x, y, z). None without a render mode."""
        if self.render_mode is None:
            return None
        times, poses = self._core.body_trajectory()
        return {
            "t": times,
            "poses": poses,
            "bodies": list(self._body_names),
            "torso": self._core.torso_trajectory(),
        }

    def torso_trajectory(self):
        """(ticks, 4) array of t, x, y, z of the torso, one row per tick."""
        return self._core.torso_trajectory()

    def close(self):
        pass
