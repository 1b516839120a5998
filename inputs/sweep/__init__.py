"""The composition sweep of issue 3: packings, sintering runs, results.

  session      a LIGGGHTS process driven through its standard input
  materials    material data as LIGGGHTS resolved them (from materials.in)
  packing      green compacts (inputs/packing.in) and their checks
  explicit     the explicit integrator: time step, mass scaling, box control
  integrators  the integrator switch (explicit now, implicit later)
  composition  one sintering run, written as it goes
  sweep        all compositions, skipping finished ones
  report       CSV files, plots and summary.md of a sweep
"""
