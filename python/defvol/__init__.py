"""defvol: quasi-static path planning for deformable volumes, from Python.

Thin bindings over the C++ libraries the ``defvol`` command uses, with numpy arrays in and out
(README "Python"). Positions are float64 arrays of shape (N, 3), N = nx * ny * nz masses in the
lattice's index order, idx(i, j, k) = (i * ny + j) * nz + k (docs/model.md); a path's are
(S, N, 3). Bad input raises ValueError with the CLI's message.

The object of ``minimize`` is described by three small dataclasses, Lattice, Material and
Constraint (a dict of the same fields is accepted for each); their defaults are those of
``defvol minimize``.
"""

from dataclasses import asdict, dataclass
from typing import Optional, Tuple

from ._defvol import (  # noqa: F401  (re-exported)
    MinimizeResult,
    Path,
    PlanResult,
    Scenario,
    load_scenario,
    plan,
    read_path,
    read_png,
    render,
    snapshots,
)
from . import _defvol

__all__ = [
    "Constraint", "Lattice", "Material", "MinimizeResult", "Path", "PlanResult", "Scenario",
    "load_scenario", "minimize", "plan", "read_path", "read_png", "render", "snapshots",
]


@dataclass(frozen=True)
class Lattice:
    """The masses along x (the pipe), y, z and the rest geometry: ``size`` (overall length,
    width, height [m]) or ``spacing`` (rest spring lengths [m]); size (1, 0.1, 0.1) when
    neither is given."""

    dims: Tuple[int, int, int] = (21, 3, 3)
    size: Optional[Tuple[float, float, float]] = None
    spacing: Optional[Tuple[float, float, float]] = None
    max_masses: int = 1_000_000


@dataclass(frozen=True)
class Material:
    """Young's modulus [Pa] and Poisson's ratio, or ``lame`` = (lambda, mu) [Pa] instead; zeta is
    the cos^2 threshold of the extra bending energy (Eq. 11)."""

    youngs_modulus: float = 2e6
    poisson_ratio: float = 0.3
    lame: Optional[Tuple[float, float]] = None
    zeta: float = 0.5


@dataclass(frozen=True)
class Constraint:
    """Face B held at x, y, z [m] (its centre in face A's frame) with its axis at theta, phi
    [degrees], as ``defvol minimize --constraint`` takes it."""

    x: float = 0.65
    y: float = 0.6
    z: float = 0.0
    theta: float = 90.0
    phi: float = 0.0


def _as(cls, value, what):
    if isinstance(value, cls):
        return value
    if isinstance(value, dict):
        try:
            return cls(**value)
        except TypeError as e:
            raise ValueError(f"{what}: {e}; the fields are {list(asdict(cls()))}") from None
    raise ValueError(f"{what}: expected a defvol.{cls.__name__} or a dict, got {type(value).__name__}")


def minimize(lattice=Lattice(), material=Material(), constraint=Constraint(), *,
             model="springs", law="neo-hookean", solver="newton", psd_model="gauss-newton",
             tolerance=1e-6, max_iterations=0, strain_limit=0.1,
             curvature_limit=10.0) -> MinimizeResult:
    """The minimum-energy shape of the pipe under the constraint, from the Hermite guess, as
    ``defvol minimize`` computes it. Returns positions (N, 3), energy [J], status, and the shape
    report (``report``: the keys and values of ``defvol minimize --json``). The GIL is released
    while it solves. model: springs, paper or fem (with law neo-hookean or stvk); solver: newton
    or cg; max_iterations 0: the solver's default cap."""
    lat = _as(Lattice, lattice, "lattice")
    mat = _as(Material, material, "material")
    con = _as(Constraint, constraint, "constraint")
    return _defvol._minimize(
        dims=lat.dims, spacing=lat.spacing, size=lat.size, max_masses=lat.max_masses,
        youngs_modulus=mat.youngs_modulus, poisson_ratio=mat.poisson_ratio, lame=mat.lame,
        zeta=mat.zeta, model=model, law=law,
        constraint=(con.x, con.y, con.z, con.theta, con.phi), solver=solver,
        psd_model=psd_model, tolerance=tolerance, max_iterations=max_iterations,
        strain_limit=strain_limit, curvature_limit=curvature_limit)
