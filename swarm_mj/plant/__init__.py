"""The robots' unknown dynamics f_i and disturbance w_i (eq. 1-2): the forces of the plant that the
controller never sees, in numpy and as numba kernels. Imports neither mujoco nor rerun.
"""
