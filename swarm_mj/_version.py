"""swarm_mj's version, in a module of its own so that any layer can read it without importing the
package face (which imports the run loop and so MuJoCo)."""

__version__ = "0.2.0"
