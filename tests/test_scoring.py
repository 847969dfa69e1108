"""Test datasets and the five methods scored from cached p(g|i), against a direct computation."""

import numpy as np

from lfo.experiments.scoring import Pool, affordances_of, paired_table, sample_test_sets, score
from lfo.fusion import METHODS, fuse


def _pool(seed=0, n=400, objects=4, types=5):
    rng = np.random.default_rng(seed)
    reference = np.zeros((objects, types))
    for o in range(objects):
        support = rng.choice(types, size=2 + o % 2, replace=False)
        reference[o, support] = rng.dirichlet(np.ones(support.size))
    obj = rng.integers(0, objects, n)
    grasp = np.array([rng.choice(np.flatnonzero(reference[o] > 0)) for o in obj])
    probs = rng.dirichlet(np.ones(types), n) * 0.5
    probs[np.arange(n), grasp] += 0.3  # a CNN better than chance
    return Pool(tuple(f"o{i}" for i in range(objects)), obj, grasp, probs / probs.sum(1, keepdims=True)), reference


def test_test_sets_hold_per_object_images_from_the_reference_support():
    pool, reference = _pool()
    sets = sample_test_sets(pool, reference, 5, 30, seed=1)
    assert len(sets) == 5 and all(len(s) == 4 * 30 for s in sets)
    for s in sets:
        assert np.all(reference[pool.object_index[s], pool.grasp_index[s]] > 0)
        assert np.all(np.bincount(pool.object_index[s], minlength=4) == 30)
    again = sample_test_sets(pool, reference, 5, 30, seed=1)
    assert all(np.array_equal(a, b) for a, b in zip(sets, again, strict=True))


def test_scorer_agrees_with_a_per_image_computation():
    pool, reference = _pool()
    sets = sample_test_sets(pool, reference, 4, 25, seed=2)
    prior = np.array([0.3, 0.1, 0.2, 0.25, 0.15])
    result = score(pool, sets, prior, seed=3)
    for s, idx in enumerate(sets):
        varied, uniform = affordances_of(pool, idx, 5)
        hits = {"cnn": 0, "varied": 0, "cnn+uniform": 0, "cnn+varied": 0}
        for i in idx:
            o, g, p = pool.object_index[i], pool.grasp_index[i], pool.probs[i]
            hits["cnn"] += int(np.argmax(p) == g)
            hits["varied"] += int(np.argmax(varied[o]) == g)
            hits["cnn+varied"] += int(np.argmax(fuse(p, varied[o], prior).posterior) == g)
            manual = p * uniform[o] / prior
            hits["cnn+uniform"] += int(np.argmax(manual) == g)
        for method, n in hits.items():
            assert result["accuracy"][method][s] == n / len(idx), method
        assert 0 <= result["accuracy"]["uniform"][s] <= 1
    assert set(result["accuracy"]) == set(METHODS)
    assert result["heterogeneity"].shape == (4,) and np.all(result["heterogeneity"] >= 0)


def test_varied_affordance_is_the_test_sets_own_histogram():
    pool, reference = _pool()
    idx = sample_test_sets(pool, reference, 1, 40, seed=4)[0]
    varied, uniform = affordances_of(pool, idx, 5)
    for o in range(4):
        labels = pool.grasp_index[idx][pool.object_index[idx] == o]
        np.testing.assert_allclose(varied[o], np.bincount(labels, minlength=5) / len(labels))
        assert np.allclose(uniform[o][uniform[o] > 0], 1 / np.count_nonzero(uniform[o]))


def test_paired_table():
    acc = {m: np.full(10, 0.5) for m in METHODS}
    acc["cnn+varied"] = np.linspace(0.6, 0.7, 10)
    rows = {r["method"]: r for r in paired_table(acc)}
    assert rows["cnn"]["wins"] == 10 and rows["cnn"]["mean_difference"] > 0.1 and rows["cnn"]["wilcoxon_p"] < 0.01
