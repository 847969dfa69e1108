import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from lfo.fusion import METHODS, decide, fuse
from lfo_base.errors import InputError

G = 13
probs = arrays(np.float64, G, elements=st.floats(0.0, 1.0, allow_subnormal=True))
positive = arrays(np.float64, G, elements=st.floats(1e-6, 1.0))


def _support(seed_vec):
    """An affordance row with 1..4 nonzero types, derived from a random vector."""
    order = np.argsort(-seed_vec)
    a = np.zeros(G)
    a[order[: 1 + int(seed_vec.sum() * 10) % 4]] = 1.0
    return a


def test_formula_on_a_worked_example():
    pi = np.array([0.5, 0.3, 0.2])
    po = np.array([0.2, 0.8, 0.0])
    pg = np.array([0.5, 0.25, 0.25])
    expected = pi * po / pg
    expected /= expected.sum()
    np.testing.assert_allclose(fuse(pi, po, pg).posterior, expected, rtol=1e-12)
    assert int(fuse(pi, po, pg).argmax) == 1


@settings(max_examples=200, deadline=None)
@given(pi=positive, po_seed=positive)
def test_posterior_is_a_distribution(pi, po_seed):
    po = _support(po_seed) * po_seed
    post = fuse(pi, po).posterior
    assert np.all(post >= 0) and post.sum() == pytest.approx(1.0)
    assert np.all(post[po == 0] == 0)


@settings(max_examples=200, deadline=None)
@given(pi=positive, po_seed=positive, c1=st.floats(1e-30, 1e30), c2=st.floats(1e-30, 1e30))
def test_invariant_to_scaling_the_inputs(pi, po_seed, c1, c2):
    po = _support(po_seed) * po_seed
    np.testing.assert_allclose(fuse(pi, po).posterior, fuse(c1 * pi, c2 * po).posterior, rtol=1e-9, atol=1e-15)


@settings(max_examples=200, deadline=None)
@given(po=positive)
def test_uniform_cnn_gives_the_affordance_argmax(po):
    chosen = int(fuse(np.ones(G), po).argmax)
    assert po[chosen] >= po.max() * (1 - 1e-12)  # the argmax, up to ties within rounding


@settings(max_examples=200, deadline=None)
@given(pi=positive, po_seed=positive)
def test_uniform_affordance_restricts_the_cnn_argmax_to_the_support(pi, po_seed):
    support = _support(po_seed)
    uniform = support / support.sum()
    chosen = int(fuse(pi, uniform).argmax)
    assert support[chosen] > 0
    assert pi[chosen] >= pi[support > 0].max() * (1 - 1e-12)  # the CNN argmax on the support


def test_batched_equals_row_by_row():
    rng = np.random.default_rng(3)
    pi = rng.random((50, G))
    po = rng.random((50, G)) * (rng.random((50, G)) < 0.3)
    po[:, 0] += 0.01
    prior = rng.random(G) + 0.1
    batch = fuse(pi, po, prior).posterior
    rows = np.stack([fuse(pi[i], po[i], prior).posterior for i in range(50)])
    np.testing.assert_allclose(batch, rows, rtol=1e-12)


def test_prior_divides_out():
    pi = np.array([0.4, 0.4, 0.2])
    po = np.array([0.5, 0.5, 0.0])
    post = fuse(pi, po, prior=np.array([0.8, 0.1, 0.1])).posterior
    assert post[1] == pytest.approx(8 * post[0])


def test_vanishing_product_falls_back_to_affordance_and_flags_it():
    pi = np.array([[0.0, 0.0, 1.0], [0.5, 0.5, 0.0]])
    po = np.array([[0.3, 0.7, 0.0], [0.3, 0.7, 0.0]])
    result = fuse(pi, po)
    np.testing.assert_allclose(result.posterior[0], [0.3, 0.7, 0.0])
    assert result.affordance_only.tolist() == [True, False]


def test_denormal_probabilities_do_not_underflow_to_a_false_fallback():
    pi = np.array([5e-324, 1e-320, 1.0])
    po = np.array([1e-310, 1e-300, 0.0])
    result = fuse(pi, po)
    assert not result.affordance_only and int(result.argmax) == 1
    assert np.all(np.isfinite(result.posterior))


@pytest.mark.parametrize(
    "pi, po, prior, message",
    [
        ([np.nan, 0.5], [0.5, 0.5], None, "p\\(g\\|i\\).*not finite"),
        ([0.5, 0.5], [-0.1, 1.1], None, "p\\(g\\|o\\).*negative"),
        ([0.0, 0.0], [0.5, 0.5], None, "no probability mass"),
        ([0.5, 0.5], [0.5, 0.5, 0.0], None, "does not match"),
        ([0.5, 0.5], [0.5, 0.5], [0.0, 1.0], "prior is zero"),
        ([0.5, 0.5], [0.5, 0.5], [np.inf, 1.0], "not finite"),
    ],
)
def test_bad_inputs_are_rejected(pi, po, prior, message):
    with pytest.raises(InputError, match=message):
        fuse(pi, po, prior)


def test_five_methods():
    pi = np.array([[0.1, 0.6, 0.3], [0.7, 0.2, 0.1]])
    varied = np.array([[0.0, 0.2, 0.8], [0.6, 0.4, 0.0]])
    uniform = (varied > 0) / (varied > 0).sum(1, keepdims=True)
    assert decide("cnn", pi).tolist() == [1, 0]
    assert decide("varied", varied=varied).tolist() == [2, 0]
    assert decide("cnn+uniform", pi, uniform=uniform).tolist() == [1, 0]
    assert decide("cnn+varied", pi, varied=varied).tolist() == [2, 0]
    assert set(decide("uniform", uniform=uniform, rng=0).tolist()) <= {1, 2, 0}
    assert set(METHODS) == {"cnn", "uniform", "varied", "cnn+uniform", "cnn+varied"}


def test_uniform_only_is_seeded_and_stays_on_the_support():
    rng = np.random.default_rng(0)
    uniform = (rng.random((2000, G)) < 0.3).astype(float)
    uniform[:, 5] = 1.0
    a = decide("uniform", uniform=uniform, rng=42)
    b = decide("uniform", uniform=uniform, rng=42)
    assert np.array_equal(a, b)
    assert np.all(uniform[np.arange(2000), a] > 0)
    # Each plausible type is chosen about equally often: for rows with support {5, k}, k is half.
    two = np.flatnonzero(uniform.sum(1) == 2)
    if two.size > 50:
        assert 0.35 < np.mean(a[two] == 5) < 0.65
    with pytest.raises(InputError, match="seed"):
        decide("uniform", uniform=uniform)
    with pytest.raises(InputError, match="unknown method"):
        decide("image+text", np.ones(G))


EXTREMES = [0.0, 5e-324, 1e-310, 1e-200, 1e-30, 0.5, 1.0, 1e30, 1e300]


@given(
    st.lists(st.sampled_from(EXTREMES), min_size=13, max_size=13),
    st.lists(st.sampled_from(EXTREMES), min_size=13, max_size=13),
    st.one_of(st.none(), st.lists(st.sampled_from(EXTREMES[1:]), min_size=13, max_size=13)),
)
def test_extreme_probabilities_give_a_distribution_or_a_clear_error(pi, po, prior):
    """Zeros, denormals and huge values: never NaN, and the answer stays on the affordance's support."""
    try:
        result = fuse(pi, po, prior)
    except InputError as err:
        assert "no probability mass" in str(err)
        assert sum(pi) == 0 or sum(po) == 0
        return
    post = result.posterior
    assert np.all(np.isfinite(post)) and np.all(post >= 0)
    assert math.isclose(post.sum(), 1.0, rel_tol=1e-9)
    assert po[int(post.argmax())] > 0  # the fused answer is a type the object affords
    both = [a > 0 and b > 0 for a, b in zip(pi, po, strict=True)]
    assert bool(result.affordance_only) == (not any(both))
