"""Studies over many runs: contact-aware against idealised comparison, parameter sweeps, the bench.
"""
