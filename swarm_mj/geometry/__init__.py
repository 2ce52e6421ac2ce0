"""Regions, neighbour search and the compiled geometry helpers the law and the metrics share.
Pure numpy and numba: imports neither mujoco nor rerun.
"""
