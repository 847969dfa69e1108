"""Fusing the image CNN with text-driven affordance, and the paper's five methods.

``p(g|i,o) ∝ p(g|i) · p(g|o) / p(g)``, normalised over the grasp types g. All arrays
are over the same ordered grasp types (a :class:`grasp_map.taxonomy.Taxonomy`): shape (G,) for
one image or (N, G) for a batch. Inputs need not be normalised (only ratios matter).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lfo_base.errors import InputError

METHODS = ("cnn", "uniform", "varied", "cnn+uniform", "cnn+varied")
FLAG_AFFORDANCE_ONLY = "cnn_outside_support"


@dataclass(frozen=True)
class Fusion:
    """Posterior p(g|i,o) with shape like the inputs, and a boolean ``affordance_only``
    mask (shape () or (N,)) marking rows where p(g|i) put no mass on the object's support,
    so that the posterior fell back to the normalised affordance."""

    posterior: np.ndarray
    affordance_only: np.ndarray

    @property
    def argmax(self) -> np.ndarray:
        return np.argmax(self.posterior, axis=-1)


def check_probabilities(p: np.ndarray | list, name: str, *, allow_zero_rows: bool = False) -> np.ndarray:
    """Return ``p`` as a float array of shape (G,) or (N, G); reject NaN, inf, negatives
    and (unless ``allow_zero_rows``) rows without mass, naming the offending input."""
    a = np.asarray(p, dtype=float)
    if a.ndim not in (1, 2) or a.shape[-1] == 0:
        raise InputError(f"{name}: expected shape (G,) or (N, G), got {a.shape}")
    if not np.all(np.isfinite(a)):
        row = np.argwhere(~np.isfinite(a))[0]
        raise InputError(f"{name}: value at {tuple(int(i) for i in row)} is not finite ({a[tuple(row)]})")
    if np.any(a < 0):
        row = np.argwhere(a < 0)[0]
        raise InputError(f"{name}: value at {tuple(int(i) for i in row)} is negative ({a[tuple(row)]})")
    if not allow_zero_rows and np.any(a.sum(axis=-1) <= 0):
        raise InputError(f"{name}: a row has no probability mass (all zeros)")
    return a


def fuse(p_image, p_object, prior=None) -> Fusion:
    """Posterior p(g|i,o) = p(g|i) p(g|o) / p(g), normalised.

    ``p_image``: (G,) or (N, G) CNN output; ``p_object``: affordance rows of the same shape
    (or a single (G,) row broadcast over the batch); ``prior``: (G,) grasp prior p(g) of the
    CNN's training set, default uniform. The product is formed in log space, so tiny or
    denormal probabilities neither underflow to a false zero nor overflow.
    """
    pi = check_probabilities(p_image, "p(g|i)")
    po = check_probabilities(p_object, "p(g|o)")
    if po.shape[-1] != pi.shape[-1] or (po.ndim == 2 and pi.ndim == 2 and po.shape[0] != pi.shape[0]):
        raise InputError(f"p(g|o): shape {po.shape} does not match p(g|i) shape {pi.shape}")
    if prior is None:
        pg = np.ones(pi.shape[-1])
    else:
        pg = check_probabilities(prior, "p(g)")
        if pg.shape != (pi.shape[-1],):
            raise InputError(f"p(g): expected shape ({pi.shape[-1]},), got {pg.shape}")
    with np.errstate(divide="ignore"):
        log_i, log_o, log_g = np.log(pi), np.log(po), np.log(pg)
    numerator = log_i + log_o
    zero_prior = np.isneginf(log_g) & np.isfinite(numerator)
    if zero_prior.any():
        g = int(np.argwhere(zero_prior.reshape(-1, pg.size).any(axis=0))[0, 0])
        raise InputError(f"p(g): prior is zero for grasp type #{g}, where p(g|i) p(g|o) > 0")
    with np.errstate(invalid="ignore"):  # -inf - -inf where the prior and the product are both zero
        score = np.where(np.isfinite(log_g), numerator - log_g, -np.inf)
    best = score.max(axis=-1, keepdims=True)
    vanished = np.isneginf(best)
    with np.errstate(invalid="ignore"):
        posterior = np.exp(score - np.where(vanished, 0.0, best))
    fallback = np.broadcast_to(po / po.sum(axis=-1, keepdims=True), posterior.shape)
    posterior = np.where(vanished, fallback, posterior)
    posterior = posterior / posterior.sum(axis=-1, keepdims=True)
    return Fusion(posterior, vanished[..., 0])


def decide(
    method: str,
    p_image=None,
    varied=None,
    uniform=None,
    prior=None,
    rng: np.random.Generator | int | None = None,
) -> np.ndarray:
    """Grasp-type indices chosen by one of the paper's five :data:`METHODS`.

    - ``cnn``: argmax p(g|i);
    - ``uniform``: a random choice among the plausible types (nonzero uniform affordance),
      drawn from ``rng`` (a seed or a Generator; required for reproducibility);
    - ``varied``: argmax p(g|o) of the varied affordance;
    - ``cnn+uniform`` / ``cnn+varied``: argmax of :func:`fuse` with that affordance.

    Inputs are (N, G) arrays (or (G,) for one image); returns (N,) (or a scalar) int64.
    Ties go to the first grasp type in taxonomy order.
    """
    if method == "cnn":
        return np.argmax(check_probabilities(p_image, "p(g|i)"), axis=-1)
    if method == "varied":
        return np.argmax(check_probabilities(varied, "varied p(g|o)"), axis=-1)
    if method == "uniform":
        u = check_probabilities(uniform, "uniform p(g|o)")
        if rng is None:
            raise InputError("method 'uniform' draws at random: give a seed (rng)")
        rng = np.random.default_rng(rng)
        counts = np.cumsum(u > 0, axis=-1)
        n = counts[..., -1:]
        rank = np.minimum((rng.random(n.shape) * n).astype(np.int64), n - 1)
        return np.argmax(counts > rank, axis=-1)
    if method == "cnn+uniform":
        return fuse(p_image, uniform, prior).argmax
    if method == "cnn+varied":
        return fuse(p_image, varied, prior).argmax
    raise InputError(f"unknown method {method!r} (known: {', '.join(METHODS)})")


def vector_from_mapping(mapping, taxonomy, source: str) -> np.ndarray:
    """(G,) array in ``taxonomy`` order from a {grasp name: value} mapping; absent types are 0.

    Any accepted spelling of a grasp type works (``PowerSphere``, ``power_sphere``).
    """
    if not isinstance(mapping, dict) or not mapping:
        raise InputError(f"{source}: expected a non-empty mapping of grasp type to probability")
    out = np.zeros(len(taxonomy))
    for name, value in mapping.items():
        gid = taxonomy.find(str(name))
        if gid is None:
            raise InputError(f"{source}: unknown grasp type {name!r} (known: {', '.join(taxonomy.ids)})")
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise InputError(f"{source}: value of {name!r} is {value!r}, expected a number")
        if not math.isfinite(value):
            raise InputError(f"{source}: value of {name!r} is not finite ({value!r})")
        if value < 0:
            raise InputError(f"{source}: value of {name!r} is negative ({value!r})")
        out[taxonomy.index(gid)] = value
    return out
