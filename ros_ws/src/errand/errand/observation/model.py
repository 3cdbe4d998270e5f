"""The laser/depth observation model of thesis 7.3.

Model
-----
An entity at position x, seen from a sensor at o, is detected (with probability 1 - p_miss when it
is inside the unoccluded field of view) at

    z = x + R(theta) e,   e ~ N(0, diag(sigma_along^2, sigma_across^2)),

where theta is the bearing of x from o and R(theta) the rotation by theta: the error's axes lie
along and across the ray (Sigma_obs = R diag(.) R^T). False positives arrive as a Poisson process
of ``false_positive_rate`` per scan, uniform over the field of view, each naming a random entity.

Likelihoods (vectorised over particles, log space), in :mod:`errand.observation.likelihood`:

- observed (Eq. 7.2): the probability that the error is at least as large as the one seen, per axis
  of the ray frame, by the normal CDF, mixed with the false-positive chance;
- not observed (Eq. 7.1): one minus the detection probability times the Gaussian mass of the
  measurement inside the unoccluded field of view, by a 1-D integration along the axis across the
  ray, split at the beam boundaries (the along-ray axis in closed form with the normal CDF).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from errand_spec import check_fields, spec


@dataclass(frozen=True)
class ObservationModel:
    """Parameters of the detector and of its likelihoods (each field's range and description in
    its ``spec``)."""

    sigma_along_m: float = spec(0.15, 1e-4, 5.0, "detection error std along the ray, m")
    sigma_across_m: float = spec(0.08, 1e-4, 5.0, "detection error std across the ray, m")
    miss_probability: float = spec(0.1, 0.0, 0.99, "chance an entity in view is not detected")
    false_positive_rate: float = spec(0.02, 0.0, 10.0, "expected false detections per scan")

    def __post_init__(self):
        check_fields(self)

    def covariance(self, bearing_rad: float | np.ndarray) -> np.ndarray:
        """Sigma_obs = R(theta) diag(sigma_along^2, sigma_across^2) R(theta)^T; shape (..., 2,
        2)."""
        c, s = np.cos(bearing_rad), np.sin(bearing_rad)
        a2, b2 = self.sigma_along_m**2, self.sigma_across_m**2
        xx = a2 * c * c + b2 * s * s
        yy = a2 * s * s + b2 * c * c
        xy = (a2 - b2) * c * s
        return np.stack([np.stack([xx, xy], -1), np.stack([xy, yy], -1)], -2)
