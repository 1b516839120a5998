"""Material data of a run as LIGGGHTS resolved them from inputs/materials.in.

The driver asks LIGGGHTS for MATERIAL_EXPRESSION after materials.in is read
(one line 'gamma g11 g12 g22 dD ... rho r1 r2', variables substituted);
parse_material_line turns it into the per-contact-type laws that the explicit
integrator needs (the same formulas as the plugin's core).
"""
import math
import re
from dataclasses import dataclass

K_BOLTZMANN = 1.380649e-23     # J/K (plugin/core/sintering_constants.h)
R_GAS = 8.314462618            # J/(mol K)

# order of the three values per quantity in the line
_PAIR_ORDER = ("NiNi", "NiAl", "AlAl")

MATERIAL_EXPRESSION = (
    "gamma ${gam_Ni} ${gam_12} ${gam_Al} dD ${dD_Ni} ${dD_12} ${dD_Al} "
    "Q ${Q_Ni} ${Q_12} ${Q_Al} Om ${Om_Ni} ${Om_12} ${Om_Al} "
    "eta ${eta_NiNi} ${mixedEta} ${eta_AlAl} cmax ${cmax_NiNi} ${cmax_12} ${cmax_AlAl} "
    "E ${E_Ni} ${E_Al} nu ${nu_Ni} ${nu_Al} rho ${rho_Ni} ${rho_Al}")


@dataclass
class ContactLaw:
    gamma: float         # surface energy [J/m^2]
    delta: float         # diffusion parameter Delta at the run temperature [m^5/(N s)]
    eta: float           # tangential viscosity ratio [-]
    cmax: float          # end of sintering factor c_max [-] (0: never)
    estar: float         # effective modulus of the capped neck [Pa]


def diffusion_parameter(omega, dD, Q, T):
    """Delta = Omega delta_b D_0b exp(-Q/(R T)) / (k_B T) (MODEL.md section 2)."""
    return omega * dD * math.exp(-Q / (R_GAS * T)) / (K_BOLTZMANN * T)


def effective_modulus(E1, nu1, E2, nu2):
    return 1.0 / ((1 - nu1 * nu1) / E1 + (1 - nu2 * nu2) / E2)


@dataclass
class Materials:
    laws: dict           # 'NiNi' | 'AlAl' | 'NiAl' -> ContactLaw
    density: dict        # atom type (1, 2) -> kg/m^3
    temperature: float

    def law_list(self):
        """Laws in phases.CONTACT_TYPES order."""
        from analysis.phases import CONTACT_TYPES
        return [self.laws[name] for name in CONTACT_TYPES]


def parse_material_line(words, temperature):
    """words: the MAT line split on whitespace (first word 'MAT' optional)."""
    if words and words[0] == "MAT":
        words = words[1:]
    values = {}
    k = 0
    while k < len(words):
        key = words[k]
        n = 2 if key in ("E", "nu", "rho") else 3
        values[key] = [float(x) for x in words[k + 1:k + 1 + n]]
        k += 1 + n
    E = values["E"]
    nu = values["nu"]
    moduli = {"NiNi": effective_modulus(E[0], nu[0], E[0], nu[0]),
              "NiAl": effective_modulus(E[0], nu[0], E[1], nu[1]),
              "AlAl": effective_modulus(E[1], nu[1], E[1], nu[1])}
    laws = {}
    for p, name in enumerate(_PAIR_ORDER):
        laws[name] = ContactLaw(
            gamma=values["gamma"][p],
            delta=diffusion_parameter(values["Om"][p], values["dD"][p], values["Q"][p],
                                      temperature),
            eta=values["eta"][p], cmax=values["cmax"][p], estar=moduli[name])
    rho = values["rho"]
    return Materials(laws=laws, density={1: rho[0], 2: rho[1]}, temperature=temperature)


def densities_from_file(path):
    """The two densities of materials.in (for the packing, which runs without
    the plugin's properties): {1: rho_Ni, 2: rho_Al2O3}."""
    with open(path) as f:
        text = f.read()
    out = {}
    for t, name in ((1, "rho_Ni"), (2, "rho_Al")):
        m = re.search(r"^variable\s+%s\s+equal\s+([0-9.eE+-]+)" % name, text, re.M)
        if not m:
            raise ValueError(f"{path}: no numeric 'variable {name} equal ...'")
        out[t] = float(m.group(1))
    return out
