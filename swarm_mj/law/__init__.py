"""Control laws: the paper's law (eq. 5-21) as a readable numpy reference and its compiled twin, the
controller interface a user implements, the Cheah et al. 2009 baseline, and the registry of built-in
laws by name. Imports neither mujoco nor rerun.
"""
