"""libsumo co-simulation: planner-controlled CAVs among SUMO-driven traffic, branching, worker pools."""
