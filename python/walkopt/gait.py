"""The paper's sinusoid gait driving a WalkingEnv from Python, tick by tick, exactly as the
walking problem drives it in C++ (WalkingProblem::RunEpisode)."""

import numpy as np

from . import _walkopt

SinusoidGait = _walkopt.SinusoidGait
torso_attitude = _walkopt.torso_attitude


class GaitController:
    """Targets of a gene map (every gene by name, e.g. an individual file's `genes`) for
    the env's actuated joints; joints the gait does not drive hold their pose."""

    def __init__(self, genes, env):
        self.genes = {str(k): float(v) for k, v in genes.items()}
        self.env = env
        self.gait = SinusoidGait(self.genes, env.control_tick)
        names = SinusoidGait.joint_names
        joints = env.actuated_joints
        self._pairs = [(a, names.index(j)) for a, j in enumerate(joints) if j in names]
        self._direct = [i for _, i in self._pairs] == list(range(len(joints)))
        self.action = None

    def reset_options(self):
        """reset() options: the gait's first targets as the pose when episode.start_pose
        is "gait"."""
        if self.env.settings.get("episode", {}).get("start_pose", "initial") != "gait":
            return None
        first = SinusoidGait(self.genes, self.env.control_tick).next_targets()
        pose = np.full(len(self.env.actuated_joints), np.nan)
        for a, i in self._pairs:
            pose[a] = first[i]
        return {"pose": pose}

    def start(self, obs):
        self.gait.reset()
        offset, size = self.env.observation_layout["joint_angles"]
        self.action = np.array(obs[offset:offset + size], dtype=np.float64)

    def __call__(self, obs, info):
        if self.gait.uses_feedback:
            yaw, pitch, roll = torso_attitude(obs)
            targets = self.gait.next_targets(yaw, info["dy"], pitch, roll)
        else:
            targets = self.gait.next_targets()
        if self._direct:
            return targets
        for a, i in self._pairs:
            self.action[a] = targets[i]
        return self.action


def run_gait_episode(env, genes, seed):
    """One episode of a gene map on `env` from Python; returns the final info (its
    "score" is the walking problem's run score for the same seed and settings)."""
    controller = GaitController(genes, env)
    obs, info = env.reset(seed=seed, options=controller.reset_options())
    controller.start(obs)
    terminated = truncated = False
    while not (terminated or truncated):
        obs, _, terminated, truncated, info = env.step(controller(obs, info))
    return info
