"""Material data of the integration tests (MODEL.md 4), atom type 1 = Ni,
type 2 = Al2O3, and the `fix property/global` lines that carry them.

The mixed Ni-Al2O3 contact: gamma_12 = 1.1 J/m^2 (work of adhesion), the
Arrhenius data of alumina ("slow" option), and for the direct route the
geometric mean of the two Delta at the reference temperature.
"""

import math

import liggghts_run as lr

DENSITY = {1: 8900.0, 2: 3950.0}
GAMMA = [[2.0, 1.1], [1.1, 1.0]]
BOUNDARY_DIFFUSIVITY = [[3.5e-15, 1.3e-8], [1.3e-8, 1.3e-8]]
ACTIVATION_ENERGY = [[115e3, 475e3], [475e3, 475e3]]
ATOMIC_VOLUME = [[1.09e-29, 8.47e-30], [8.47e-30, 8.47e-30]]
ETA_T = [[0.01, 0.01], [0.01, 0.01]]
T_REF = 1500.0


def arrhenius_delta(i, j, temperature):
    """Delta of the pair (i, j) (1-based types) by the Arrhenius route."""
    return lr.diffusion_parameter(BOUNDARY_DIFFUSIVITY[i - 1][j - 1],
                                  ACTIVATION_ENERGY[i - 1][j - 1],
                                  ATOMIC_VOLUME[i - 1][j - 1], temperature)


def direct_delta_matrix(temperature=T_REF):
    d11 = float(arrhenius_delta(1, 1, temperature))
    d22 = float(arrhenius_delta(2, 2, temperature))
    d12 = math.sqrt(d11 * d22)
    return [[d11, d12], [d12, d22]]


def _matrix_line(fix_id, name, m):
    values = " ".join(lr.fmt(m[i][j]) for i in range(2) for j in range(2))
    return "fix %s all property/global %s peratomtypepair 2 %s" % (fix_id, name, values)


def property_lines(route, delta=None, temperature=T_REF, temperature_variable=None,
                   gamma=GAMMA, eta_t=ETA_T, cmax=None, boundary_diffusivity=None):
    """The property fixes for route 'direct' (delta: 2x2 matrix) or
    'arrhenius' (temperature scalar, or temperature_variable: an equal-style
    expression that becomes `variable sinteringTemperature equal ...`)."""
    cmax = cmax or [[0.0, 0.0], [0.0, 0.0]]
    lines = [_matrix_line("pGamma", "surfaceEnergy", gamma),
             _matrix_line("pEta", "tangentialViscosity", eta_t),
             _matrix_line("pCmax", "maxOverlapFactor", cmax)]
    if route == "direct":
        lines.append(_matrix_line("pDelta", "diffusionParameter", delta or direct_delta_matrix()))
    elif route == "arrhenius":
        lines += [_matrix_line("pDb", "boundaryDiffusivity",
                               boundary_diffusivity or BOUNDARY_DIFFUSIVITY),
                  _matrix_line("pQ", "activationEnergy", ACTIVATION_ENERGY),
                  _matrix_line("pOmega", "atomicVolume", ATOMIC_VOLUME)]
        if temperature_variable is not None:
            lines.append("variable sinteringTemperature equal %s" % temperature_variable)
        else:
            lines.append("fix pT all property/global sinteringTemperature scalar %s"
                         % lr.fmt(temperature))
    else:
        raise ValueError(route)
    return "\n".join(lines)


def route_keywords(route):
    return "directDiffusion on" if route == "direct" else "directDiffusion off"
