"""Observation likelihoods of thesis 7.3, vectorised over particles, in log space.

For particles x_n (N, 2) of one entity and one scan:

Eq. 7.2 (observed at z with ray bearing theta). Let d = R(theta)^T (z - x) = (d_along, d_across)
be the error in the ray frame. The likelihood is the probability that the error is at least as
large as the one seen, axis by axis, by the normal CDF Phi,

    P_tail(x) = 2 Phi(-|d_along| / sigma_along) * 2 Phi(-|d_across| / sigma_across),
    L_obs(x)  = (1 - p_miss) P_tail(x) + p_fp,

where p_fp = min(0.5, false_positive_rate / n_entities) is the chance that a detection naming this
entity is a false positive (it keeps one bad detection from wiping out the filter).

Eq. 7.1 (not observed). The measurement of an entity at x would be z = x + R(theta_x) e. It is
inside the unoccluded field of view F with probability

    m(x) = integral N(u; 0, sigma_across^2) P(along-ray coordinate in [0, R_F(phi_u)]) du,

where u is the offset across the ray, phi_u = theta_x + atan2(u, r) the bearing of the offset
point, R_F(phi) the visible range in direction phi, and the along-ray probability
Phi((R_F(phi_u) - rho_u) / sigma_along) - Phi(-rho_u / sigma_along), rho_u = sqrt(r^2 + u^2), in
closed form. The 1-D integral over u is split at the beam boundaries, where R_F is constant, so
each piece is a difference of normal CDFs. Then

    L_not(x) = 1 - (1 - p_miss) m(x).
"""

from __future__ import annotations

import numpy as np
from scipy.special import log_ndtr, ndtr

from .fov import FieldOfView
from .model import ObservationModel

_LOG2 = np.log(2.0)


def false_positive_chance(model: ObservationModel, num_entities: int) -> float:
    """p_fp of Eq. 7.2: the chance that a detection naming a given entity is false."""
    return float(min(0.5, model.false_positive_rate / max(1, num_entities)))


def log_tail_probability(
    particles: np.ndarray, z: np.ndarray, bearing_rad: float, model: ObservationModel
) -> np.ndarray:
    """log P_tail(x) of Eq. 7.2 for particles (N, 2) and a detection at z (2,); shape (N,)."""
    c, s = np.cos(bearing_rad), np.sin(bearing_rad)
    dx = z[0] - particles[:, 0]
    dy = z[1] - particles[:, 1]
    d_along = c * dx + s * dy  # R(theta)^T (z - x)
    d_across = -s * dx + c * dy
    # log(2 Phi(-|d|/sigma)) per axis; log_ndtr keeps the far tails finite.
    return (
        2 * _LOG2
        + log_ndtr(-np.abs(d_along) / model.sigma_along_m)
        + log_ndtr(-np.abs(d_across) / model.sigma_across_m)
    )


def log_likelihood_observed(
    particles: np.ndarray,
    z: np.ndarray,
    bearing_rad: float,
    model: ObservationModel,
    num_entities: int = 1,
) -> np.ndarray:
    """log L_obs(x) of Eq. 7.2 for particles (N, 2); shape (N,)."""
    log_det = np.log1p(-model.miss_probability) + log_tail_probability(
        particles, z, bearing_rad, model
    )
    p_fp = false_positive_chance(model, num_entities)
    if p_fp <= 0:
        return log_det
    return np.logaddexp(log_det, np.log(p_fp))


def fov_mass(particles: np.ndarray, fov: FieldOfView, model: ObservationModel) -> np.ndarray:
    """m(x) of Eq. 7.1: probability that a measurement of an entity at x lands in the unoccluded
    field of view; particles (N, 2) -> (N,).

    The across-ray integral is split at the beam boundaries: beam k covers bearings
    [b_k - inc/2, b_k + inc/2], i.e. across-ray offsets [r tan(a_k - theta), r tan(a_k+1 - theta)],
    whose Gaussian mass is a difference of normal CDFs; within it the along-ray probability uses
    the beam's visible range. Particles far outside the field of view get 0 without evaluation.
    """
    n = len(particles)
    out = np.zeros(n)
    dx = particles[:, 0] - fov.x
    dy = particles[:, 1] - fov.y
    r = np.hypot(dx, dy)
    theta = np.arctan2(dy, dx)
    sa, sc = model.sigma_along_m, model.sigma_across_m
    inc = fov.angle_increment
    start = fov.heading + fov.angle_min - 0.5 * inc  # bearing of the first wedge's first edge
    span = inc * fov.num_beams
    full_circle = span >= 2 * np.pi - 1e-9
    # Candidates: within reach along the ray, and within a few sigma of the angular span.
    rel = np.mod(theta - start, 2 * np.pi)  # in [0, 2 pi)
    margin = np.arctan2(5 * sc, np.maximum(r, 1e-9))
    near = r < fov.visible.max() + 5 * sa
    if not full_circle:
        near &= (rel <= span + margin) | (rel >= 2 * np.pi - margin)
    idx = np.flatnonzero(near)
    if idx.size == 0:
        return out
    nb = fov.num_beams
    first = fov.heading + fov.angle_min  # bearing of beam 0
    # Beams farther than 5 sigma_across from a particle's ray carry no mass (< 1e-6): evaluate only
    # a window of beams around each particle's own bearing, its width set by the nearest particle
    # of each range band.
    for lo, hi in ((0.0, 1.0), (1.0, 2.0), (2.0, np.inf)):
        band = idx[(r[idx] >= lo) & (r[idx] < hi)]
        if band.size == 0:
            continue
        half = int(np.ceil(np.arctan2(5 * sc, max(lo, 1e-3)) / max(inc, 1e-12))) + 1
        half = min(half, (nb - 1) // 2 if full_circle else nb)  # each beam at most once
        out[band] = _windowed_mass(
            r[band], theta[band], fov, first, inc, nb, half, sa, sc, full_circle
        )
    return out


def _windowed_mass(r, theta, fov, first, inc, nb, half, sa, sc, full_circle):
    """m(x) for particles at range r (M,), bearing theta (M,) over the 2 * half + 1 beams around
    each one's nearest beam.

    The approximation. Eq. 7.1 integrates, across the ray, N(u; 0, sigma_across^2) times the
    along-ray probability Phi((R_F(phi_u) - rho_u) / sigma_along) - Phi(-rho_u / sigma_along),
    with rho_u = sqrt(r^2 + u^2). Within one beam's wedge R_F is constant, and the across-ray
    Gaussian mass of the wedge is exact (a difference of normal CDFs); the along-ray factor is
    evaluated once per wedge instead of integrated over it: at the beam centre's offset
    u_mid = r tan(beam bearing - theta), clipped to +-5 sigma_across, so rho = sqrt(r^2 + u_mid^2)
    stands for rho_u over the whole wedge. Its near-side tail Phi(-rho_u / sigma_along) uses r
    instead (rho_u >= r; the tail is below 1e-6 beyond 5 sigma_along = 0.75 m of the sensor).
    The error is largest at a wedge whose visible range ends within about sigma_along of the
    particle, and shrinks with the beam width (about 1 degree for the default camera).
    """
    rc = r[:, None]
    rel0 = np.mod(theta - first + np.pi, 2 * np.pi) - np.pi  # particle bearing relative to beam 0
    k0 = np.rint(rel0 / inc).astype(int) if inc > 0 else np.zeros(len(r), dtype=int)
    ks = k0[:, None] + np.arange(-half, half + 1)[None, :]  # (M, W)
    if full_circle:
        valid = np.ones(ks.shape, dtype=bool)
        ks = np.mod(ks, nb)
    else:
        valid = (ks >= 0) & (ks < nb)
    # Bearing of each beam centre relative to the particle's ray, in [-pi, pi).
    rel = np.mod(first + inc * ks - theta[:, None] + np.pi, 2 * np.pi) - np.pi
    # Each beam's wedge spans +-inc/2 about its centre; edges at or beyond +-pi/2 (behind the
    # sensor) go to +-inf. (Edges are not shared between neighbours: a window may wrap past pi.)

    def offset(angle):
        u = rc * np.tan(np.clip(angle, -np.pi / 2 + 1e-9, np.pi / 2 - 1e-9))
        return np.where(angle >= np.pi / 2, np.inf, np.where(angle <= -np.pi / 2, -np.inf, u))

    w_across = ndtr(offset(rel + 0.5 * inc) / sc) - ndtr(offset(rel - 0.5 * inc) / sc)  # (M, W)
    u_mid = np.clip(rc * np.tan(np.clip(rel, -1.5, 1.5)), -5 * sc, 5 * sc)
    rho = np.sqrt(rc * rc + u_mid * u_mid)
    reach = np.where(valid, fov.visible[np.clip(ks, 0, nb - 1)], 0.0)
    near_tail = ndtr(-r / sa)[:, None]  # P(along-ray coordinate < 0); ~0 beyond a metre
    p_along = np.where(reach > 0, ndtr((reach - rho) / sa) - near_tail, 0.0)
    return np.einsum("mw,mw->m", w_across, p_along)


def log_likelihood_not_observed(
    particles: np.ndarray, fov: FieldOfView, model: ObservationModel
) -> np.ndarray:
    """log L_not(x) = log(1 - (1 - p_miss) m(x)) of Eq. 7.1; particles (N, 2) -> (N,)."""
    m = fov_mass(particles, fov, model)
    with np.errstate(divide="ignore"):  # p_miss = 0 and m = 1: impossible, -inf
        return np.log(np.clip(1.0 - (1.0 - model.miss_probability) * m, 0.0, 1.0))
