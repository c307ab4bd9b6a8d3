"""Calls from several Python threads at once, and the GIL released while a kernel runs."""

import threading

import numpy as np

import rigidbatch as rb


def test_concurrent_calls_match_sequential_ones():
    rng = np.random.default_rng(7)
    inputs = [rng.normal(size=(50_000 + 1000 * k, 3)) for k in range(6)]
    expected = [rb.so3_exp(x) for x in inputs]
    results = [None] * len(inputs)
    errors = []

    def work(k):
        try:
            for _ in range(5):
                r = rb.so3_exp(inputs[k])
                if not np.array_equal(r, expected[k]):
                    raise AssertionError(f"thread {k}: result differs from the sequential call")
            results[k] = rb.quat_to_rot3(rb.quat_from_rotvec(inputs[k]))
        except Exception as e:  # reported in the main thread
            errors.append(e)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(len(inputs))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    for k, x in enumerate(inputs):
        assert np.array_equal(results[k], rb.quat_to_rot3(rb.quat_from_rotvec(x)))


def test_gil_is_released_during_a_kernel():
    # A kernel over a few million elements takes tens of milliseconds; with the GIL held the main
    # thread could not run a single loop iteration meanwhile.
    phi = np.random.default_rng(8).normal(size=(3_000_000, 3))
    out = np.empty((len(phi), 3, 3))
    started = threading.Event()

    def work():
        started.set()
        for _ in range(3):
            rb.so3_exp(phi, out=out)

    t = threading.Thread(target=work)
    t.start()
    started.wait()
    count = 0
    while t.is_alive():
        count += 1
    t.join()
    assert count > 100, f"the main thread ran only {count} iterations while the kernels ran"
