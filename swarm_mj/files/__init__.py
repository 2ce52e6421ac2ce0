"""Untrusted input and atomic output: strict YAML reading with line numbers, bounded sizes, and
writes that either land whole or leave the old file. The bottom layer: imports nothing of swarm_mj.
"""
