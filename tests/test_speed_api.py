"""Threads, the single-point call, the compiled point function for numba callers, and the
dask path of :func:`granmix.evaluate` (issue 12).

Every test compares against an independent path through the package: ``threads=1`` (one
loop over the batch), :func:`granmix.evaluate` (labelled batch evaluation), the
validation messages of ``evaluate(errors="raise")``.  Speed itself is measured by
``benchmarks/bench_evaluate.py``, not here.
"""

from __future__ import annotations

import numba
import numpy as np
import pytest

import granmix
from granmix import kernel
from granmix import status as st


def random_points(n, seed=0):
    rng = np.random.default_rng(seed)
    return dict(mass_ratio=10 ** rng.uniform(-3, 3, n), size_ratio=10 ** rng.uniform(-1, 1, n),
                x1=rng.uniform(1e-4, 1 - 1e-4, n), alpha11=rng.uniform(0.05, 1, n),
                alpha22=rng.uniform(0.05, 1, n), alpha12=rng.uniform(0.05, 1, n))


def bits(a):
    """The array's bytes as integers (bitwise comparison; NaN == NaN of the same payload)."""
    a = np.asarray(a)
    return a.view(np.int64) if a.dtype == np.float64 else a


def assert_same_bits(r1, r2):
    for name in granmix.OUTPUT_NAMES:
        assert np.array_equal(bits(r1[name].values), bits(r2[name].values)), name
    assert r1["status_text"].values.tolist() == r2["status_text"].values.tolist()


# ---- threads ---------------------------------------------------------------------------------


@pytest.mark.parametrize("opts", [{}, dict(cumulants=False, dimension=2), dict(equipartition=True)])
def test_threads_give_the_same_bits(opts):
    pts = random_points(3 * kernel._MIN_CHUNK * 4 + 17)   # several chunks per thread, uneven length
    pts["x1"][5] = 1.5                                     # an invalid point inside a chunk
    r1 = granmix.evaluate(**pts, threads=1, **opts)
    assert kernel.chunk_bounds(pts["x1"].size, 3)[0] != (0, pts["x1"].size)  # really split
    for threads in (2, 3):
        assert_same_bits(r1, granmix.evaluate(**pts, threads=threads, **opts))
    assert int(r1["status"][5]) == st.INVALID_INPUT


def test_threads_give_the_same_bits_with_the_sonine_solver():
    """The Sonine solver keeps work arrays (with a cache of the like-particle families):
    each chunk has its own, and the values must not depend on what a chunk computed before."""
    pts = random_points(2 * kernel._MIN_CHUNK + 5, seed=3)
    r1 = granmix.evaluate(**pts, sonine_order=2, threads=1)
    assert_same_bits(r1, granmix.evaluate(**pts, sonine_order=2, threads=2))


def test_chunks_cover_the_batch_in_order():
    for n in (0, 1, 2 * kernel._MIN_CHUNK - 1, 2 * kernel._MIN_CHUNK, 10 ** 6 + 3):
        for threads in (1, 2, 7):
            c = kernel.chunk_bounds(n, threads)
            assert c[0][0] == 0 and c[-1][1] == n
            assert all(a[1] == b[0] for a, b in zip(c, c[1:]))
            assert all(b - a >= kernel._MIN_CHUNK for a, b in c) or len(c) == 1
            assert len(c) == 1 or len(c) <= threads * kernel._CHUNKS_PER_THREAD


def test_thread_count_default_environment_and_errors(monkeypatch):
    monkeypatch.delenv(kernel.THREADS_ENV, raising=False)
    assert kernel.resolve_threads() == kernel.available_cores() >= 1
    monkeypatch.setenv(kernel.THREADS_ENV, "3")
    assert kernel.resolve_threads() == 3
    assert kernel.resolve_threads(1) == 1             # the argument wins over the environment
    for bad in ("0", "two", "-1"):
        monkeypatch.setenv(kernel.THREADS_ENV, bad)
        with pytest.raises(ValueError, match=kernel.THREADS_ENV):
            granmix.evaluate(4, 1, 0.2, alpha=0.9)
    monkeypatch.delenv(kernel.THREADS_ENV)
    for bad in (0, -2, 1.5, "2", True):
        with pytest.raises(ValueError, match="threads"):
            granmix.evaluate(4, 1, 0.2, alpha=0.9, threads=bad)


# ---- point -----------------------------------------------------------------------------------


MODELS = [{}, dict(cumulants=False), dict(dimension=2), dict(equipartition=True), dict(model="GMD06-Maxwellian"),
          dict(sonine_order=2), dict(hcs_order=2)]


@pytest.mark.parametrize("opts", MODELS)
def test_point_equals_evaluate(opts):
    pts = random_points(40, seed=11)
    r = granmix.evaluate(**pts, m2=2.0, sigma2=0.5, n=3.0, T=0.7, threads=1, **opts)
    for i in range(40):
        p = granmix.point(*(pts[k][i] for k in ("mass_ratio", "size_ratio", "x1", "alpha11", "alpha22", "alpha12")),
                          m2=2.0, sigma2=0.5, n=3.0, T=0.7, **opts)
        assert list(p) == list(granmix.OUTPUT_NAMES)
        assert type(p["status"]) is int and p["status"] == int(r["status"][i])
        for k in kernel.OUTPUTS:
            # the same compiled stages, inlined into another function: equal to rounding.  k_par_c
            # (the edge of the unstable band of the longitudinal modes) amplifies rounding
            # differences by about 1e2 (up to 5e-13 relative seen with the Sonine solver; see
            # also its ulp sensitivity in tests/test_known_defects.py)
            rtol = 1e-11 if k == "k_par_c" else 1e-13
            np.testing.assert_allclose(p[k], float(r[k][i]), rtol=rtol, atol=0, equal_nan=True, err_msg=k)


@pytest.mark.parametrize("opts", [{}, dict(cumulants=False), dict(dimension=2, cumulants=False),
                                  dict(equipartition=True)])
def test_a_point_has_the_same_bits_anywhere_in_a_batch(opts):
    """The batch loop computes the Maxwellian roots of 32 points at once in vector
    instructions: a point's outputs must not depend on its neighbours or on its place in the
    batch (the same points shifted by 13, so that every block holds other points), and
    granmix.point (a batch of one point) must agree."""
    pts = random_points(70, seed=4)
    r = granmix.evaluate(**pts, threads=1, **opts)
    shifted = {k: np.concatenate([random_points(13, seed=9)[k], v]) for k, v in pts.items()}
    r2 = granmix.evaluate(**shifted, threads=1, **opts).isel(point=slice(13, None))
    for name in granmix.OUTPUT_NAMES:
        assert np.array_equal(bits(r[name].values), bits(r2[name].values)), name
    for i in range(0, 70, 3):
        p = granmix.point(*(pts[k][i] for k in ("mass_ratio", "size_ratio", "x1", "alpha11", "alpha22", "alpha12")),
                          **opts)
        assert p["status"] == int(r["status"][i])
        for k in kernel.OUTPUTS:   # as test_point_equals_evaluate
            rtol = 1e-11 if k == "k_par_c" else 1e-13
            np.testing.assert_allclose(p[k], float(r[k][i]), rtol=rtol, atol=0, equal_nan=True, err_msg=k)


BAD = [dict(alpha=1.5), dict(x1=0.0), dict(mass_ratio="heavy"), dict(alpha11=True, alpha22=0.9, alpha12=0.9),
       dict(size_ratio=float("nan")), dict(T=-1.0), dict(alpha11=0.9, alpha22=0.0, alpha12=0.9)]


@pytest.mark.parametrize("bad", BAD)
def test_point_validates_like_evaluate(bad):
    args = dict(mass_ratio=4.0, size_ratio=1.0, x1=0.2)
    if not any(k.startswith("alpha") for k in bad):
        args["alpha"] = 0.9
    args.update(bad)
    with pytest.raises(ValueError) as e_eval:
        granmix.evaluate(**args, errors="raise")
    with pytest.raises(ValueError) as e_point:
        granmix.point(**args, errors="raise")
    assert str(e_point.value) == str(e_eval.value)
    p = granmix.point(**args)                             # errors="flag": NaN and the status
    assert p["status"] == st.INVALID_INPUT == int(granmix.evaluate(**args)["status"])
    assert all(np.isnan(p[k]) for k in kernel.OUTPUTS)


def test_point_rejects_arrays_and_inconsistent_options():
    with pytest.raises(ValueError, match="scalar"):
        granmix.point([4.0, 2.0], 1, 0.2, alpha=0.9)
    with pytest.raises(ValueError, match="not both"):
        granmix.point(4, 1, 0.2, alpha=0.9, alpha11=0.9)
    with pytest.raises(TypeError, match="sonine"):
        granmix.point(4, 1, 0.2, alpha=0.9, sonine=2)
    granmix.point(4, 1, 0.2, alpha=0.9, cumulants=True)
    with pytest.raises(ValueError, match="cumulants"):       # not accepted from a cached True
        granmix.point(4, 1, 0.2, alpha=0.9, cumulants=1)
    with pytest.raises(ValueError, match="errors"):
        granmix.point(4, 1, 0.2, alpha=0.9, errors="ignore")


# ---- point_function from numba code -----------------------------------------------------------


@pytest.mark.parametrize("opts", [{}, dict(cumulants=False, dimension=2)])
def test_point_function_from_an_njit_caller(opts):
    f = kernel.point_function(**opts)
    assert kernel.point_function(**opts) is f                # one compiled function per model
    gamma = kernel.POINT_OUTPUTS.index("gamma")
    eta = kernel.POINT_OUTPUTS.index("eta")

    @numba.njit
    def cfd_loop(mu, x1, alpha, out):                        # a user's compiled loop over cells
        n_bad = 0
        for i in range(mu.shape[0]):
            r = f(mu[i], 1.0, x1[i], alpha[i], alpha[i], alpha[i], 1.0, 1.0, 1.0, 1.0)
            out[i, 0] = r[gamma]
            out[i, 1] = r[eta]
            if r[0] != 0.0:
                n_bad += 1
        return n_bad

    rng = np.random.default_rng(5)
    mu, x1, alpha = 10 ** rng.uniform(-2, 2, 50), rng.uniform(0.05, 0.95, 50), rng.uniform(0.3, 1.0, 50)
    alpha[3] = 1.2                                           # invalid: flagged, not an exception
    out = np.empty((50, 2))
    n_bad = cfd_loop(mu, x1, alpha, out)
    r = granmix.evaluate(mu, 1.0, x1, alpha=alpha, threads=1, **opts)
    assert n_bad == int(np.sum(r["status"].values != 0)) >= 1
    np.testing.assert_allclose(out[:, 0], r["gamma"].values, rtol=1e-13, equal_nan=True)
    np.testing.assert_allclose(out[:, 1], r["eta"].values, rtol=1e-13, equal_nan=True)
    assert np.isnan(out[3]).all()


def test_point_function_order_and_sonine_models():
    assert kernel.POINT_OUTPUTS == granmix.OUTPUT_NAMES
    with pytest.raises(NotImplementedError, match="Sonine"):
        kernel.point_function(sonine_order=3)


# ---- dask ------------------------------------------------------------------------------------


def test_dask_inputs_give_a_lazy_chunked_result_equal_to_numpy():
    da = pytest.importorskip("dask.array")
    import dask
    import xarray as xr

    pts = random_points(3000, seed=8)
    pts["alpha12"][7] = 0.0                                  # invalid point
    mu = xr.DataArray(da.from_array(pts.pop("mass_ratio"), chunks=700), dims="case")
    x1 = xr.DataArray(pts.pop("x1"), dims="case")            # a numpy-backed input beside it
    alpha_grid = xr.DataArray(np.array([0.6, 0.95]), dims="alpha_grid")
    lazy = granmix.evaluate(mu, 1.5, x1, alpha11=alpha_grid,
                            alpha22=xr.DataArray(pts["alpha22"], dims="case"),
                            alpha12=xr.DataArray(pts["alpha12"], dims="case"), T=2.0)
    assert lazy["eta"].chunks is not None and lazy["eta"].chunks[lazy["eta"].dims.index("case")][0] == 700
    assert lazy["status_text"].chunks is not None
    with dask.config.set(scheduler="threads"):
        computed = lazy.compute()
    eager = granmix.evaluate(mu.compute(), 1.5, x1, alpha11=alpha_grid,
                             alpha22=xr.DataArray(pts["alpha22"], dims="case"),
                             alpha12=xr.DataArray(pts["alpha12"], dims="case"), T=2.0, threads=1)
    computed = computed.transpose(*eager["eta"].dims)
    assert_same_bits(eager, computed)
    for name in granmix.INPUT_NAMES:
        np.testing.assert_array_equal(computed["input_" + name].values, eager["input_" + name].values)
    assert computed.attrs == eager.attrs
    assert computed["eta"].attrs == eager["eta"].attrs
    assert (computed["status"].values & st.INVALID_INPUT).sum() > 0


def test_dask_errors_raise_when_computed():
    da = pytest.importorskip("dask.array")
    import xarray as xr

    x1 = xr.DataArray(da.from_array(np.array([0.2, 0.3, 1.2, 0.4]), chunks=2), dims="case")
    lazy = granmix.evaluate(4.0, 1.0, x1, alpha=0.9, errors="raise")   # no exception yet
    with pytest.raises(ValueError, match=r"invalid x1=1.2 at index \(0,\)"):
        lazy.compute(scheduler="threads")
