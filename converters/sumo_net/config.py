"""Settings of the WOMD map → SUMO network conversion."""

from __future__ import annotations

from dataclasses import dataclass, field, fields


@dataclass(frozen=True)
class NetworkConfig:
    """How WOMD lanes become a SUMO network; every field documents itself in its metadata."""

    merge_tolerance_m: float = field(default=0.5, metadata={
        "help": "unlinked lane ends closer than this (and at a similar height) share a node"})
    default_lane_width_m: float = field(default=3.5, metadata={
        "help": "lane width where neither neighbour lanes nor boundary lines give one"})
    min_lane_width_m: float = field(default=2.0, metadata={"help": "lower cap of a measured car lane width"})
    max_lane_width_m: float = field(default=5.0, metadata={"help": "upper cap of a measured lane width"})
    bike_lane_width_m: float = field(default=1.5, metadata={"help": "width of WOMD bike lanes"})
    default_speed_m_s: float = field(default=13.89, metadata={
        "help": "speed limit of lanes whose WOMD speed_limit_mph is 0"})
    min_lane_length_m: float = field(default=0.1, metadata={
        "help": "lanes shorter than this (after removing repeated points) are dropped as degenerate"})
    overpass_dz_m: float = field(default=3.0, metadata={
        "help": "lanes crossing in plan but this far apart in height are an overpass: neither joined nor conflicting"})
    max_connector_length_m: float = field(default=40.0, metadata={
        "help": "longest lane taken into an intersection only because it branches off where intersection lanes do"})
    max_path_lanes: int = field(default=8, metadata={
        "help": "most WOMD lanes chained into one SUMO junction connection (caps the path search)"})
    multi_lane_edges: bool = field(default=True, metadata={
        "help": "group side-by-side WOMD neighbour lanes into multi-lane SUMO edges (lane changes possible)"})
    min_segment_length_m: float = field(default=0.5, metadata={
        "help": "neighbour-range cuts closer than this to another cut or a lane end are snapped onto it"})
    netconvert_options: tuple[str, ...] = field(default=(), metadata={
        "help": "extra netconvert command-line options, appended after the converter's own"})
    netconvert_timeout_s: float = field(default=300.0, metadata={"help": "wall-clock limit of one netconvert run"})
    check_load: bool = field(default=True, metadata={
        "help": "load the produced network in SUMO and count its errors and warnings"})

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, float | int) and not isinstance(value, bool) and value < 0:
                raise ValueError(f"NetworkConfig.{f.name} must be >= 0, got {value}")
        if not 0 < self.min_lane_width_m <= self.default_lane_width_m <= self.max_lane_width_m:
            raise ValueError("NetworkConfig needs 0 < min_lane_width_m <= default_lane_width_m <= max_lane_width_m, "
                             f"got {self.min_lane_width_m}, {self.default_lane_width_m}, {self.max_lane_width_m}")
        if self.bike_lane_width_m <= 0 or self.default_speed_m_s <= 0 or self.netconvert_timeout_s <= 0:
            raise ValueError("NetworkConfig bike_lane_width_m, default_speed_m_s and netconvert_timeout_s must be > 0")
        if self.max_path_lanes < 1:
            raise ValueError(f"NetworkConfig.max_path_lanes must be >= 1, got {self.max_path_lanes}")
        if not all(isinstance(o, str) for o in self.netconvert_options):
            raise ValueError("NetworkConfig.netconvert_options must be a tuple of strings")
