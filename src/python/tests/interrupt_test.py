"""KeyboardInterrupt during a run: the results so far, marked interrupted; Python goes on."""

import _thread
import os
import signal
import threading
import time
import warnings

import pytest

import stokeslux


def interrupted_run(interrupt, after=1.5):
    scene = stokeslux.Scene.load("examples/paper_room.yaml")
    timer = threading.Timer(after, interrupt)
    timer.start()
    start = time.monotonic()
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            res = scene.run(histories=10**12, seed=1, threads=2)
    finally:
        timer.cancel()
    return res, time.monotonic() - start, caught


@pytest.mark.parametrize(
    "interrupt",
    [_thread.interrupt_main, lambda: os.kill(os.getpid(), signal.SIGINT)],
    ids=["interrupt_main", "SIGINT"],
)
def test_keyboard_interrupt_returns_the_results_so_far(source_dir, interrupt):
    res, seconds, caught = interrupted_run(interrupt)
    assert res.interrupted and res.stop_reason == "interrupted"
    # Whole chunks of 1024 histories, stopped at the next chunk: well within the run's cap.
    assert 0 < res.histories < 10**9 and res.histories % 1024 == 0
    assert seconds < 60
    assert any("interrupted after" in str(w.message) for w in caught)
    centre = res["P22"]
    assert centre["E_pol"] > 0 and 0 < centre["E_pol_err"] < centre["E_pol"]
    # The interpreter is usable: another run, then a plain computation.
    again = stokeslux.Scene.load("examples/paper_room.yaml").run(histories=2048, seed=1)
    assert again.histories == 2048 and not again.interrupted
    assert sum(range(10)) == 45


def test_an_interrupted_run_is_a_prefix_of_the_full_run(source_dir):
    res, _, _ = interrupted_run(_thread.interrupt_main, after=1.0)
    full = stokeslux.Scene.load("examples/paper_room.yaml").run(histories=res.histories, seed=1)
    # The same histories, merged in the same order: the same numbers.
    assert res["P22"]["E_pol"] == full["P22"]["E_pol"]
    assert res["P11"]["dE_err"] == full["P11"]["dE_err"]
