"""The public API refuses input whose values it would silently change, and stays bounded in
memory for any number of angles.

Kinds of check: refusals with their messages (masked arrays, misaligned pandas Series,
float16), closed forms through the accepted paths, and the engine's traced memory.
"""

import math
import tracemalloc

import numpy as np
import pandas as pd
import pytest

import arcmax
import arcmax.api as api
from arcmax.cli import main
from arcmax.params import THETA_MIN_RAD


@pytest.mark.parametrize(
    "call",
    [
        lambda m: arcmax.sweep("linear", theta_deg=m([30.0, 45.0, 60.0], [0, 1, 0]), n=1),
        lambda m: arcmax.sweep_arrays("linear", m([0.5, 1.0], [1, 0]), n=1),
        lambda m: arcmax.optima("linear", n=m([0.1, 0.2], [0, 1]), v0=1, g=1),
        lambda m: arcmax.optima("power", n=1, v0=[1, 2], g=1, p=m([1.5, 2.0], [1, 0])),
    ],
)
def test_masked_values_are_refused(call):
    with pytest.raises(ValueError, match=r"masked array with 1 masked value.*compressed\(\)"):
        call(lambda data, mask: np.ma.masked_array(data, mask=mask))


def test_a_masked_array_without_masked_values_is_its_data():
    angles = np.ma.masked_array([30.0, 45.0, 60.0], mask=[0, 0, 0])
    got = arcmax.sweep("vacuum", theta_deg=angles)
    # vacuum, v0 = g = 1: range sin(2 theta)
    assert got["range"].to_numpy() == pytest.approx(np.sin(np.radians([60, 90, 120])), rel=1e-14)


def test_misaligned_series_are_refused_and_aligned_ones_pair_by_label():
    n = pd.Series([0.1, 0.2], index=[5, 7])
    with pytest.raises(ValueError, match=r"n and v0 are pandas Series with different indexes"):
        arcmax.optima("linear", n=n, v0=pd.Series([1.0, 2.0], index=[7, 5]), g=1)
    v0 = pd.Series([1.0, 2.0], index=[7, 5]).reindex(n.index)  # as the message says
    out = arcmax.optima("linear", n=n, v0=v0, g=1)
    assert out["n"].tolist() == [0.1, 0.2] and out["v0"].tolist() == [2.0, 1.0]
    # beta = n v0 / g pairs label 5 with label 5
    assert out["beta"].tolist() == pytest.approx([0.2, 0.2], rel=1e-15)
    with pytest.raises(ValueError, match="n and g are pandas Series"):
        arcmax.optima("linear", n=n, v0=1.0, g=pd.Series([1.0, 1.0], index=[0, 1]))


@pytest.mark.parametrize(
    "call",
    [
        lambda: arcmax.sweep("linear", theta_deg=np.array([45.1], dtype=np.float16), n=1),
        lambda: arcmax.sweep("linear", theta_deg=[30.0, np.float16(45.1)], n=1),
        lambda: arcmax.optimum("linear", n=np.float16(0.1)),
        lambda: arcmax.optima("linear", n=np.array([0.1], dtype=np.float16), v0=1, g=1),
        lambda: arcmax.optima("linear", n=pd.Series([0.1], dtype=np.float16), v0=1, g=1),
    ],
)
def test_float16_is_refused(call):
    with pytest.raises(ValueError, match=r"float16.*45\.09375.*float32 or float64"):
        call()


def test_float32_is_taken_as_its_value():
    angle = np.float32(45.1)
    got = arcmax.sweep("vacuum", theta_deg=np.array([angle]))
    assert got["theta_deg"].iloc[0] == float(angle)


def test_sweep_arrays_calls_the_engine_in_bounded_blocks(monkeypatch):
    # Measured: 10^6 angles of power drag peaked at 2302 MB of resident memory in one engine
    # call, and at 305 MB in blocks of 65,536.  Here the block is 2,048 angles and the sweep
    # 20,000: one call holds ~45 MB of work arrays, a block ~5 MB; the result is 1.3 MB.
    theta = np.linspace(0.05, 90.0, 20_000)
    kwargs = dict(theta_deg=theta, n=1.0, v0=1.0, g=1.0, p=1.5)
    whole = arcmax.sweep_arrays("power", **kwargs)
    monkeypatch.setattr(api, "_PAIRS_PER_CALL", 2048)
    tracemalloc.start()
    try:
        blocks = arcmax.sweep_arrays("power", **kwargs)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 15e6, f"peak {peak / 1e6:.1f} MB"
    for name in arcmax.SWEEP_COLUMNS:
        # the engine's values may differ in the last bit with the batch (1e-15 measured)
        np.testing.assert_allclose(blocks[name], whole[name], rtol=1e-13, err_msg=name)


def test_angles_in_degrees_below_the_smallest_are_refused(capsys) -> None:
    with pytest.raises(ValueError, match="theta_deg must be at least 1e-100 radians"):
        arcmax.sweep("linear", theta_deg=[1e-160], n=1.0)
    with pytest.raises(ValueError, match="theta_deg must be real numbers"):
        arcmax.sweep("linear", theta_deg=["30"], n=1.0)
    assert main(["sweep", "--model", "quadratic", "--n", "1", "--angles", "1e-300"]) == 2
    assert "at least 1e-100 radians" in capsys.readouterr().err
    # Just above the smallest angle the small-angle limit L/theta -> 2 v0^2/g holds.
    smallest = math.degrees(THETA_MIN_RAD) * 2
    frame = arcmax.sweep("quadratic", theta_deg=[smallest], n=1.0)
    assert frame["arc_length"][0] / frame["theta_rad"][0] == pytest.approx(2.0, rel=1e-12)


def test_huge_integers_are_refused_not_overflowed() -> None:
    with pytest.raises(ValueError, match="n must be a finite real number"):
        arcmax.optimum("linear", n=10**400)
