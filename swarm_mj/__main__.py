from swarm_mj.cli import entry

entry()
