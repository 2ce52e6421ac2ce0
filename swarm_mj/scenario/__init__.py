"""A scenario is data: the frozen config dataclasses, the strict YAML loader, resource budgets,
expectations (the checks a scenario carries) and reading past run summaries. Imports neither mujoco
nor rerun.
"""
