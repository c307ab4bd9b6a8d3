"""The dask example (examples/python/dask_transform.py) on a small array, threaded scheduler."""

import importlib.util
import os
from pathlib import Path

import numpy as np

import rigidbatch as rb

EXAMPLE = Path(os.environ.get("RIGIDBATCH_SOURCE_DIR", Path(__file__).parents[2])) / "examples/python/dask_transform.py"


def load_example():
    spec = importlib.util.spec_from_file_location("dask_transform", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_dask_transform_matches_numpy():
    import dask

    example = load_example()
    rng = np.random.default_rng(11)
    poses, points = example.random_data(rng, 10_000)
    with dask.config.set(scheduler="threads"):
        # One pose per point, and one pose for the whole cloud; chunks of 1000 (10 tasks each).
        per_point = example.transform_each(poses, points, chunk=1000).compute()
        one = example.transform_all(poses[0], points, chunk=1000).compute()
    expected = np.einsum("nij,nj->ni", poses[:, :3, :3], points) + poses[:, :3, 3]
    assert np.max(np.abs(per_point - expected)) < 1e-12 * np.max(np.abs(expected))
    expected_one = points @ poses[0, :3, :3].T + poses[0, :3, 3]
    assert np.max(np.abs(one - expected_one)) < 1e-12 * np.max(np.abs(expected_one))
    # The chunked result is the unchunked call's, bit for bit.
    assert np.array_equal(per_point, rb.se3_transform_points(poses, points))


def test_example_runs_as_a_script(capsys):
    example = load_example()
    assert example.main(["--n", "20000", "--chunk", "4096"]) == 0
    assert "max error" in capsys.readouterr().out
