"""Atom types, phase names and contact types of the Ni/Al2O3 runs."""
NI = 1       # atom type of nickel
AL = 2       # atom type of alumina
PHASES = {NI: "Ni", AL: "Al2O3"}

# contact types, named by their two phases; the order is the column order of
# every CSV file
CONTACT_TYPES = ("NiNi", "AlAl", "NiAl")
CONTACT_LABELS = {"NiNi": "Ni-Ni", "AlAl": "Al2O3-Al2O3", "NiAl": "Ni-Al2O3"}


def contact_type_codes(type_i, type_j):
    """Per contact, the index into CONTACT_TYPES (0 NiNi, 1 AlAl, 2 NiAl)."""
    import numpy as np
    ti = np.asarray(type_i)
    tj = np.asarray(type_j)
    code = np.full(ti.shape, 2, dtype=int)
    code[(ti == NI) & (tj == NI)] = 0
    code[(ti == AL) & (tj == AL)] = 1
    return code
