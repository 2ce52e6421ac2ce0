"""The command line: a thin layer over the library functions the tests also call.

``parser`` holds every command, flag and help text; ``commands`` one function per command, each
calling the library; ``progress`` the terminal bar. ``swarm-mj`` is :func:`entry`.
"""

from swarm_mj.cli.commands import entry, main

__all__ = ["entry", "main"]
