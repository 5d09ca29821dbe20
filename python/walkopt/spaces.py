"""Gymnasium's Box when gymnasium is importable, else a small equivalent with its interface."""

import numpy as np

try:
    from gymnasium.spaces import Box
except ImportError:

    class Box:
        """A box in R^n: low, high, shape, dtype, sample(), contains(), seed()."""

        def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
            self.dtype = np.dtype(dtype)
            if shape is None:
                shape = np.shape(low) if np.ndim(low) else np.shape(high)
            self.shape = tuple(int(n) for n in shape)
            self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), self.shape).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), self.shape).copy()
            if np.any(self.low > self.high):
                raise ValueError("low: must not exceed high")
            self._np_random = np.random.default_rng(seed)

        @property
        def np_random(self):
            return self._np_random

        def seed(self, seed=None):
            self._np_random = np.random.default_rng(seed)
            return [seed]

        def sample(self):
            # Uniform where bounded, normal where unbounded, as Gymnasium's Box samples.
            low = np.where(np.isfinite(self.low), self.low, -np.inf)
            high = np.where(np.isfinite(self.high), self.high, np.inf)
            bounded = np.isfinite(low) & np.isfinite(high)
            out = self._np_random.normal(size=self.shape)
            out[bounded] = self._np_random.uniform(low[bounded], high[bounded])
            below = np.isfinite(low) & ~np.isfinite(high)
            out[below] = low[below] + self._np_random.exponential(size=int(below.sum()))
            above = ~np.isfinite(low) & np.isfinite(high)
            out[above] = high[above] - self._np_random.exponential(size=int(above.sum()))
            return out.astype(self.dtype)

        def contains(self, x):
            x = np.asarray(x)
            return bool(
                x.shape == self.shape
                and np.can_cast(x.dtype, self.dtype)
                and np.all(x >= self.low)
                and np.all(x <= self.high)
            )

        __contains__ = contains

        def __eq__(self, other):
            return (
                isinstance(other, Box)
                and self.shape == other.shape
                and self.dtype == other.dtype
                and np.array_equal(self.low, other.low)
                and np.array_equal(self.high, other.high)
            )

        def __repr__(self):
            return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"
