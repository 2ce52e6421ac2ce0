"""What a run measures: the per-sample metrics, the coverage figures, and their numba kernels.
Imports neither mujoco nor rerun.
"""
