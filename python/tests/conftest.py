"""Shared inputs and tolerances for the rigidbatch Python tests.

Tolerances: the library's own bounds (README, "Accuracy") are 1e-6 (float) and 2e-15 (double)
against a long-double reference; here the comparison is with scipy or numpy in double precision,
whose own rounding adds a few ulp, so double is checked at 1e-13 and float at 2e-6 on unit-sized
outputs (angles, matrix entries), relative to the size of larger ones.
"""

import numpy as np
import pytest

DTYPES = [np.float32, np.float64]


def tolerance(dtype):
    return 2e-6 if np.dtype(dtype) == np.float32 else 1e-13


@pytest.fixture(params=DTYPES, ids=["f32", "f64"])
def dtype(request):
    return np.dtype(request.param)


@pytest.fixture
def rng():
    return np.random.default_rng(20261221)


def random_rotvecs(rng, n, dtype, max_angle=np.pi - 1e-3):
    axis = rng.normal(size=(n, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    angle = rng.uniform(0, max_angle, size=(n, 1))
    return (axis * angle).astype(dtype)


def random_quats(rng, n, dtype):
    """Unit quaternions x y z w."""
    q = rng.normal(size=(n, 4))
    return (q / np.linalg.norm(q, axis=1, keepdims=True)).astype(dtype)


def edge_rotvecs(dtype):
    """Zero, tiny and near-pi angles, the axis-aligned half turns."""
    rows = [[0, 0, 0], [1e-12, 0, 0], [0, 1e-7, 0], [0, 0, 1e-4], [np.pi, 0, 0], [0, np.pi, 0], [0, 0, np.pi],
            [np.pi - 1e-7, 0, 0], [0, 0, -(np.pi - 1e-3)], [1, 1, 1]]
    return np.array(rows, dtype=dtype)


def close(actual, expected, dtype, scale=1.0):
    """Max abs difference within the dtype's tolerance times scale (and the size of the values)."""
    actual = np.asarray(actual, dtype=np.float64)
    expected = np.asarray(expected, dtype=np.float64)
    assert actual.shape == expected.shape, (actual.shape, expected.shape)
    size = np.maximum(1.0, np.abs(expected))
    err = np.max(np.abs(actual - expected) / size) if actual.size else 0.0
    assert err <= tolerance(dtype) * scale, f"max error {err:.3g} > {tolerance(dtype) * scale:.3g}"
