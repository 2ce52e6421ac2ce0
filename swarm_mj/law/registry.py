"""The built-in control laws by name, and loading a user's law from ``package.module:Class``.

The registry sits above the laws it names (it imports them; none of them imports it), so the
interface (:mod:`swarm_mj.law.api`) and the laws stay free of each other.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Any

from swarm_mj.files.inputs import clip
from swarm_mj.law.api import ControllerError, is_controller
from swarm_mj.law.cheah2009 import Cheah2009Controller
from swarm_mj.law.paper_controller import PaperController

BUILTIN: dict[str, Callable[[], Any]] = {
    "paper": PaperController,
    "cheah2009": Cheah2009Controller,
}

ControllerLike = Any  # a controller object, a zero-argument factory, a class, or a spec string


def load_controller(spec: str, flag: str = "--controller") -> Any:
    """A new controller from a built-in name or ``package.module:Class``.

    Raises:
        ControllerError: One line naming the flag and the spec: module not found, no such class,
            the class cannot be built without arguments, or the object is not a controller.
    """
    spec = spec.strip()
    if spec in BUILTIN:
        return BUILTIN[spec]()
    module_name, sep, attr = spec.partition(":")
    if not sep or not module_name or not attr:
        raise ControllerError(f"{flag} {clip(spec, 60)!r}: use a built-in name ({', '.join(BUILTIN)}) "
                              "or package.module:Class")
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as err:
        raise ControllerError(f"{flag} {clip(spec, 60)}: module {clip(err.name or module_name, 60)!r} "
                              "not found (is it on PYTHONPATH?)") from None
    except Exception as err:  # the user's module raised while importing: one line, not a traceback
        raise ControllerError(f"{flag} {clip(spec, 60)}: importing {module_name!r} failed "
                              f"({type(err).__name__}: {clip(str(err), 80)})") from None
    target: Any = module
    for part in attr.split("."):
        if not hasattr(target, part):
            names = sorted(n for n in vars(module) if not n.startswith("_"))
            raise ControllerError(f"{flag} {clip(spec, 60)}: {module_name!r} has no {attr!r} "
                                  f"(it has: {clip(', '.join(names), 80)})")
        target = getattr(target, part)
    return make_controller(target, f"{flag} {clip(spec, 60)}")


def make_controller(obj: ControllerLike, what: str = "controller") -> Any:
    """A controller from an object, a class or zero-argument factory, or a spec string."""
    if isinstance(obj, str):
        return load_controller(obj)
    if not is_controller(obj) or isinstance(obj, type):
        if not callable(obj):
            raise ControllerError(f"{what}: {type(obj).__name__} is not a controller (it needs "
                                  "reset(n_robots, robot, dt) and step(sensed, dt) methods)")
        try:
            obj = obj()
        except Exception as err:
            raise ControllerError(f"{what}: calling it without arguments failed "
                                  f"({type(err).__name__}: {clip(str(err), 80)})") from None
    if not is_controller(obj):
        raise ControllerError(f"{what}: {type(obj).__name__} is not a controller (it needs "
                              "reset(n_robots, robot, dt) and step(sensed, dt) methods)")
    return obj
