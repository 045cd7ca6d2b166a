"""scorp_sumo: SUMO co-simulation, scene context, diffusion planner and training for SCORP."""

__version__ = "0.1.0"
