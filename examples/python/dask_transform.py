#!/usr/bin/env python3
"""Transforming points with rigidbatch over dask arrays, chunk by chunk.

Each dask chunk is a numpy array handed to one rigidbatch call (map_blocks); the kernel releases
the GIL, so dask's threaded scheduler runs chunks on all cores, and a distributed scheduler runs
the same graph across machines. Run: PYTHONPATH=<build>/python python3 dask_transform.py
"""

import argparse
import sys
import time

import dask
import dask.array as da
import numpy as np

import rigidbatch as rb


def random_data(rng, n):
    """n poses (n, 4, 4) and n points (n, 3)."""
    poses = rb.se3_exp(np.concatenate([rng.normal(size=(n, 3)) * 10, rng.normal(size=(n, 3))], axis=1))
    points = rng.normal(size=(n, 3)) * 100
    return poses, points


def transform_each(poses, points, chunk):
    """Point i moved by pose i: (n, 4, 4) poses and (n, 3) points, chunked along n."""
    n = len(points)
    # The two arrays have different ranks; as (n, 16) and (n, 3), both chunked only along n,
    # map_blocks pairs block i of one with block i of the other.
    g = da.from_array(poses.reshape(n, 16), chunks=(chunk, 16))
    p = da.from_array(points, chunks=(chunk, 3))
    return da.map_blocks(lambda gb, pb: rb.se3_transform_points(gb.reshape(-1, 4, 4), pb), g, p,
                         dtype=points.dtype, chunks=p.chunks)


def transform_all(pose, points, chunk):
    """Every point moved by one pose (4, 4)."""
    p = da.from_array(points, chunks=(chunk, 3))
    return p.map_blocks(lambda pb: rb.se3_transform_points(pose, pb), dtype=points.dtype)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=2_000_000, help="points (and poses)")
    parser.add_argument("--chunk", type=int, default=250_000, help="elements per dask chunk")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(0)
    poses, points = random_data(rng, args.n)
    with dask.config.set(scheduler="threads"):
        start = time.perf_counter()
        moved = transform_each(poses, points, args.chunk).compute()
        seconds = time.perf_counter() - start
    expected = np.einsum("nij,nj->ni", poses[:, :3, :3], points) + poses[:, :3, 3]
    err = float(np.max(np.abs(moved - expected)))
    print(f"{args.n} points in chunks of {args.chunk}: {seconds * 1e3:.1f} ms, max error {err:.3g} "
          f"(isa {rb.active_isa()})")
    return 0 if err <= 1e-12 * float(np.max(np.abs(expected))) else 1


if __name__ == "__main__":
    sys.exit(main())
