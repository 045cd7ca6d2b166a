"""WOMD → SUMO scenario conversion. Knows nothing of the planner: the scenario bundle is the contract."""
