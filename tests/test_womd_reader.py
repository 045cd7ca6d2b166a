"""The WOMD reader: framing, CRCs, decoding against a schema-free oracle, bad input, the CLI."""

from __future__ import annotations

import dataclasses
import gc
import struct
import tracemalloc
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

import converters.womd.decode as decode
from converters.errors import RecordError
from converters.womd import (
    TFRecordFile,
    decode_scenario,
    encode_scenario,
    iter_scenarios,
    native_readers,
    read_scenario,
    scan_scenarios,
    write_tfrecord,
)
from converters.womd.proto import scenario_pb2 as pb
from converters.womd.tfrecord import masked_crc32c
from converters.womd.types import Scenario, Tracks
from converters.womd.wire_readers import _LANE_END_ID
from scorp_sumo.cli import main

import wire
from conftest import BUNDLED_WOMD
from scenarios import tiny_scenario

FEATURE_KINDS = {3: "lane", 4: "road_line", 5: "road_edge", 7: "stop_sign", 8: "crosswalk", 9: "speed_bump",
                 10: "driveway"}


def write_records(path: Path, scenarios: list[Scenario]) -> Path:
    write_tfrecord(path, [encode_scenario(s) for s in scenarios])
    return path


# --- real record against the schema-free oracle -------------------------------------------------------

def test_real_record_matches_generic_wire_decode(real_record: Path) -> None:
    data = TFRecordFile(real_record).read(0)
    top = wire.fields(data)
    scenario = decode_scenario(data, str(real_record))

    assert scenario.scenario_id == top[5][0][1].decode()
    assert scenario.timestamps_seconds.tolist() == wire.doubles(top[1])
    assert scenario.current_time_index == top[10][0][1]
    assert scenario.sdc_track_index == top[6][0][1]
    assert list(scenario.objects_of_interest) == wire.varints(top.get(4, []))
    assert [p.track_index for p in scenario.tracks_to_predict] == [
        wire.fields(v)[1][0][1] for _, v in top[11]]

    tracks = wire.messages(data, 2)
    assert scenario.tracks.num_tracks == len(tracks)
    assert scenario.tracks.ids.tolist() == [t[1][0][1] for t in tracks]
    assert Counter(scenario.tracks.object_type.tolist()) == Counter(t[2][0][1] for t in tracks)
    assert all(len(t[3]) == scenario.num_steps for t in tracks)
    # Positions of one track, state by state: center_x is field 2 (fixed64 double).
    states = [wire.fields(v) for _, v in tracks[5][3]]
    xs = [struct.unpack("<d", s[2][0][1])[0] if 2 in s else 0.0 for s in states]
    np.testing.assert_array_equal(scenario.tracks.x[5], xs)
    assert scenario.tracks.valid[5].tolist() == [bool(s[11][0][1]) if 11 in s else False for s in states]

    kinds: Counter[str] = Counter()
    lane_points = exit_links = 0
    for feature in wire.messages(data, 8):
        (number,) = [n for n in feature if n in FEATURE_KINDS]
        kinds[FEATURE_KINDS[number]] += 1
        if number == 3:
            lane = wire.fields(feature[3][0][1])
            lane_points += len(lane.get(8, []))
            exit_links += len(wire.varints(lane.get(10, [])))
    assert len(scenario.lanes) == kinds["lane"]
    assert len(scenario.road_lines) == kinds["road_line"]
    assert len(scenario.road_edges) == kinds["road_edge"]
    assert len(scenario.stop_signs) == kinds["stop_sign"]
    assert len(scenario.crosswalks) == kinds["crosswalk"]
    assert len(scenario.speed_bumps) == kinds["speed_bump"]
    assert len(scenario.driveways) == kinds["driveway"]
    assert sum(len(lane.polyline) for lane in scenario.lanes.values()) == lane_points
    assert sum(len(lane.exit_lanes) for lane in scenario.lanes.values()) == exit_links

    dynamic = wire.messages(data, 7)
    assert scenario.signals.states.shape[0] == len(dynamic)
    assert int(scenario.signals.observed.sum()) == sum(len(d.get(1, [])) for d in dynamic)
    lane_ids = {wire.fields(v)[1][0][1] for d in dynamic for _, v in d.get(1, [])}
    assert set(scenario.signals.lane_ids.tolist()) == lane_ids


def test_real_record_issues_name_file_and_record(real_record: Path) -> None:
    scenario = read_scenario(real_record)
    single = [lid for lid, lane in scenario.lanes.items() if len(lane.polyline) == 1]
    assert single, "the real record holds a single-point lane"
    assert any(f"lane {single[0]} has 1 point" in msg for msg in scenario.issues)
    assert all(msg.startswith(f"{real_record}: record 0: ") for msg in scenario.issues)


def test_encode_decode_round_trip_on_real_record(real_record: Path) -> None:
    scenario = read_scenario(real_record)
    again = decode_scenario(encode_scenario(scenario))
    assert again.scenario_id == scenario.scenario_id
    for f in dataclasses.fields(Tracks):
        np.testing.assert_array_equal(getattr(again.tracks, f.name), getattr(scenario.tracks, f.name))
    assert again.lanes.keys() == scenario.lanes.keys()
    for lid, lane in scenario.lanes.items():
        np.testing.assert_array_equal(again.lanes[lid].polyline, lane.polyline)
        assert again.lanes[lid].exit_lanes == lane.exit_lanes
        assert again.lanes[lid].left_neighbors == lane.left_neighbors
    np.testing.assert_array_equal(again.signals.states, scenario.signals.states)
    assert encode_scenario(again) == encode_scenario(scenario)


# --- bulk wire readers against the field-by-field path ----------------------------------------------

BULK_READERS = ("state_table", "polylines", "lane_tails", "lane_state_table")
NATIVE_READERS = ("native_state_table", "native_map_features", "native_lane_state_table")
needs_native = pytest.mark.skipif(not native_readers.AVAILABLE, reason="converters.womd._wire is not built")
FIELD_BY_FIELD = ("_state_columns", "_points", "_lane_links", "_lane_state_rows")


def assert_identical(a, b, where: str = "scenario") -> None:
    """Equal values, types, dtypes and shapes all the way down, `issues` included."""
    assert type(a) is type(b), where
    if dataclasses.is_dataclass(a):
        for f in dataclasses.fields(a):
            assert_identical(getattr(a, f.name), getattr(b, f.name), f"{where}.{f.name}")
    elif isinstance(a, np.ndarray):
        assert (a.dtype, a.shape) == (b.dtype, b.shape), where
        assert np.array_equal(a, b, equal_nan=a.dtype.kind == "f"), where
    elif isinstance(a, dict | tuple | list):
        assert len(a) == len(b), where
        if isinstance(a, dict):
            assert list(a) == list(b), where
            a, b = list(a.values()), list(b.values())
        for k, (x, y) in enumerate(zip(a, b, strict=True)):
            assert_identical(x, y, f"{where}[{k}]")
    else:
        assert a == b, f"{where}: {a!r} != {b!r}"


def counted(name: str, calls: Counter[str]):
    original = getattr(decode, name)

    def reader(*args):
        calls[name] += 1
        return original(*args)
    return reader


def decode_both(data: bytes, monkeypatch: pytest.MonkeyPatch,
                native: bool = False) -> tuple[Scenario, Scenario, Counter[str]]:
    """(decoded as usual, decoded field by field only, calls made by the usual decode: to the field-by-field
    readers, and "none:" + name for each C reader that returned None). The usual decode uses the C readers only
    if ``native``, else it starts with the numpy bulk readers."""
    calls: Counter[str] = Counter()
    with monkeypatch.context() as m:
        for name in FIELD_BY_FIELD:
            m.setattr(decode, name, counted(name, calls))
        for name in NATIVE_READERS:
            m.setattr(decode, name, gave_none(name, calls) if native else lambda *a: None)
        fast = decode_scenario(data)
    with monkeypatch.context() as m:
        for name in BULK_READERS + NATIVE_READERS:
            m.setattr(decode, name, lambda *a: None)
        slow = decode_scenario(data)
    return fast, slow, calls


def gave_none(name: str, calls: Counter[str]):
    original = getattr(decode, name)

    def reader(*args):
        out = original(*args)
        if out is None:
            calls["none:" + name] += 1
        return out
    return reader


@pytest.mark.parametrize("path", sorted(BUNDLED_WOMD.glob("*.tfrecord")), ids=lambda p: p.stem)
def test_bulk_readers_match_field_by_field_on_bundled_records(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    for data in TFRecordFile(path):
        fast, slow, calls = decode_both(data, monkeypatch)
        assert not calls, "the bulk readers should read these records themselves"
        assert_identical(fast, slow)


def test_bulk_readers_match_field_by_field_on_real_record(real_record: Path,
                                                          monkeypatch: pytest.MonkeyPatch) -> None:
    fast, slow, calls = decode_both(TFRecordFile(real_record).read(0), monkeypatch)
    assert not calls
    assert_identical(fast, slow)


def four_way() -> pb.Scenario:
    return pb.Scenario.FromString(TFRecordFile(BUNDLED_WOMD / "four_way.tfrecord").read(0))


def lanes_with(proto: pb.Scenario, field: str) -> list[pb.LaneCenter]:
    return [f.lane for f in proto.map_features if f.HasField("lane") and len(getattr(f.lane, field))]


def clear_some_state_fields(proto: pb.Scenario) -> None:
    """Several state layouts side by side, an empty state among them."""
    for k, state in enumerate(proto.tracks[0].states):
        state.ClearField(("height", "valid", "center_x", "velocity_y")[k % 4])
    proto.tracks[1].states[3].Clear()


def negative_and_wide_lane_links(proto: pb.Scenario) -> None:
    segment = lanes_with(proto, "left_boundaries")[0].left_boundaries[0]
    segment.lane_start_index, segment.boundary_feature_id = -3, 2**40
    neighbor = lanes_with(proto, "left_neighbors")[0].left_neighbors[0]
    neighbor.self_end_index, neighbor.boundaries[0].lane_end_index = -1, 70000


def unknown_field_in_a_state(proto: pb.Scenario) -> None:
    proto.tracks[2].states[5].MergeFromString(wire.key(15, 0) + wire.encode_varint(7))


def unknown_boundary_type(proto: pb.Scenario) -> None:
    # An unknown closed-enum value stays behind as an unknown field with the field's own key.
    segment = lanes_with(proto, "left_boundaries")[0].left_boundaries[0]
    segment.ClearField("boundary_type")
    segment.MergeFromString(wire.key(4, 0) + wire.encode_varint(99))


def unknown_boundary_type_beside_a_known_one(proto: pb.Scenario) -> None:
    neighbor = lanes_with(proto, "left_neighbors")[0].left_neighbors[0]
    neighbor.boundaries[0].MergeFromString(wire.key(4, 0) + wire.encode_varint(99))


def segment_hidden_in_a_nested_segment(proto: pb.Scenario) -> None:
    # An unknown field with the key of LaneNeighbor.boundaries, holding what reads as one more segment.
    hidden = wire.length_delimited(6, b"".join(wire.key(n, 0) + wire.encode_varint(n) for n in range(1, 5)))
    lanes_with(proto, "left_neighbors")[0].left_neighbors[0].boundaries[0].MergeFromString(hidden)


def unset_neighbor_field(proto: pb.Scenario) -> None:
    lanes_with(proto, "right_neighbors")[-1].right_neighbors[0].ClearField("neighbor_start_index")


def unset_boundary_field(proto: pb.Scenario) -> None:
    lanes_with(proto, "right_boundaries")[0].right_boundaries[0].ClearField("lane_end_index")


def unset_field_in_the_last_boundary(proto: pb.Scenario) -> None:
    lanes_with(proto, "right_boundaries")[-1].right_boundaries[-1].ClearField("lane_end_index")


def boundary_tokens_shifted(proto: pb.Scenario) -> None:
    # As many varints as fully set boundaries in all, one boundary short of two and another two more.
    lanes_with(proto, "left_boundaries")[0].left_boundaries[0].ClearField("boundary_feature_id")
    unknown_field = wire.key(5, 0) + wire.encode_varint(1)
    lanes_with(proto, "right_boundaries")[-1].right_boundaries[-1].MergeFromString(unknown_field)


def empty_neighbor(proto: pb.Scenario) -> None:
    # Serialized empty, as the end marks of `wire_readers.lane_tails` are: the marks no longer part the lanes.
    lanes_with(proto, "left_neighbors")[0].left_neighbors.add()


def lane_end_mark_as_entry_lane(proto: pb.Scenario) -> None:
    lanes_with(proto, "polyline")[2].entry_lanes.append(_LANE_END_ID)


def dangling_lane_references(proto: pb.Scenario) -> None:
    lane = lanes_with(proto, "exit_lanes")[1]
    lane.exit_lanes.append(123456)
    lane.left_neighbors.add(feature_id=654321, self_start_index=0, self_end_index=1, neighbor_start_index=0,
                            neighbor_end_index=1)


def point_without_z(proto: pb.Scenario) -> None:
    lanes_with(proto, "polyline")[4].polyline[2].ClearField("z")


def unknown_field_in_a_point(proto: pb.Scenario) -> None:
    lanes_with(proto, "polyline")[1].polyline[0].MergeFromString(wire.key(9, 0) + wire.encode_varint(1))


@pytest.mark.parametrize("edit, bulk", [pytest.param(edit, bulk, id=edit.__name__) for edit, bulk in [
    (clear_some_state_fields, True),
    (negative_and_wide_lane_links, True),
    (unknown_field_in_a_state, False),
    (unknown_boundary_type, False),
    (unknown_boundary_type_beside_a_known_one, False),
    (segment_hidden_in_a_nested_segment, False),
    (unset_neighbor_field, False),
    (unset_boundary_field, False),
    (unset_field_in_the_last_boundary, False),
    (boundary_tokens_shifted, False),
    (empty_neighbor, False),
    (lane_end_mark_as_entry_lane, False),
    (dangling_lane_references, True),
    (point_without_z, False),
    (unknown_field_in_a_point, False),
]])
def test_bulk_readers_on_unusual_encodings(edit, bulk: bool, monkeypatch: pytest.MonkeyPatch) -> None:
    """Layouts the bulk readers read (``bulk``) or must leave to the field-by-field path: the same result."""
    proto = four_way()
    edit(proto)
    fast, slow, calls = decode_both(proto.SerializeToString(), monkeypatch)
    assert bool(calls) is not bulk
    assert_identical(fast, slow)


# --- the record's own bytes, laid out otherwise than protobuf serializes them ----------------------------

def entries(data: bytes) -> list[tuple[int, int, object]]:
    """(field number, wire type, value) in record order; length-delimited values stay bytes."""
    out, pos = [], 0
    while pos < len(data):
        key, pos = wire.varint(data, pos)
        number, wire_type = key >> 3, key & 7
        if wire_type == 0:
            value, pos = wire.varint(data, pos)
        else:
            size = {1: 8, 5: 4}.get(wire_type)
            if size is None:
                size, pos = wire.varint(data, pos)
            value, pos = data[pos:pos + size], pos + size
        out.append((number, wire_type, value))
    return out


def emit(fields: list[tuple[int, int, object]]) -> bytes:
    return b"".join(wire.length_delimited(n, v) if w == 2 else wire.key(n, w) + (wire.encode_varint(v) if w == 0 else v)
                    for n, w, v in fields)


def edit_field(data: bytes, number: int, edit, which=lambda k: True) -> bytes:
    """``data`` with edit(payload) for the chosen entries (by their index k) of length-delimited field ``number``."""
    picked = [k for k, (n, w, _) in enumerate(entries(data)) if n == number and w == 2]
    chosen = {k for i, k in enumerate(picked) if which(i)}
    return emit([(n, w, edit(v) if k in chosen else v) for k, (n, w, v) in enumerate(entries(data))])


def reversed_fields(payload: bytes) -> bytes:
    return emit(entries(payload)[::-1])


def in_lanes(data: bytes, edit) -> bytes:
    """``data`` with ``edit`` applied to its LaneCenter payloads (field 8 of Scenario, 3 of MapFeature)."""
    return edit_field(data, 8, lambda feature: edit_field(feature, 3, edit))


def lane_fields_reversed(data: bytes) -> bytes:
    return in_lanes(data, reversed_fields)


def lane_points_interleaved(data: bytes) -> bytes:
    def edit(lane: bytes) -> bytes:
        fields = entries(lane)
        points = [f for f in fields if f[0] == 8]
        rest = [f for f in fields if f[0] != 8]
        return emit(points[:1] + rest + points[1:]) if len(points) > 1 and len(rest) > 3 else lane
    return in_lanes(data, edit)


def states_reversed(data: bytes) -> bytes:
    return edit_field(data, 2, lambda track: edit_field(track, 3, reversed_fields))


def track_id_after_states(data: bytes) -> bytes:
    return edit_field(data, 2, reversed_fields)


def track_id_between_states(data: bytes) -> bytes:
    def edit(track: bytes) -> bytes:
        fields = entries(track)
        return emit(fields[:5] + [f for f in fields if f[0] == 1] + fields[5:])
    return edit_field(data, 2, edit)


def state_copy_in_an_unknown_field(data: bytes) -> bytes:
    # Shaped as a state entry, but under field 15: stepping from state to state must not take it for one.
    def edit(track: bytes) -> bytes:
        fields = entries(track)
        at = [k for k, (n, _, _) in enumerate(fields) if n == 3][3]
        return emit([*fields[:at], (15, 2, fields[at][2]), *fields[at:]])
    return edit_field(data, 2, edit, lambda k: k == 0)


def unknown_group_before_the_tracks(data: bytes) -> bytes:
    return wire.key(15, 3) + wire.key(15, 4) + data


def overlong_key_of_a_track(data: bytes) -> bytes:
    # The second track under a two-byte key (0x92 0x00 for field 2, wire type 2).
    fields = entries(data)
    at = [k for k, (n, _, _) in enumerate(fields) if n == 2][1]
    track = fields[at][2]
    return emit(fields[:at]) + bytes([0x92, 0x00]) + wire.encode_varint(len(track)) + track + emit(fields[at + 1:])


def lane_in_two_entries(data: bytes) -> bytes:
    # A repeated singular message field merges: the parser joins the two halves into one lane.
    def edit(feature: bytes) -> bytes:
        out = []
        for n, w, v in entries(feature):
            halves = [emit(entries(v)[:3]), emit(entries(v)[3:])] if n == 3 else [v]
            out += [(n, w, half) for half in halves]
        return emit(out)
    return edit_field(data, 8, edit)


def lane_replaced_by_road_line(data: bytes) -> bytes:
    point = emit([(axis, 1, struct.pack("<d", value)) for axis, value in ((1, 5.0), (2, 6.0), (3, 7.0))])
    line = emit([(1, 0, 2), (2, 2, point)])
    return edit_field(data, 8, lambda feature: feature + wire.length_delimited(4, line), lambda k: k == 0)


def overlong_varint_in_a_segment(data: bytes) -> bytes:
    # lane_start_index as a 2-byte varint, its length byte kept canonical: the parser reads a different split.
    def edit(lane: bytes) -> bytes:
        out = []
        for n, w, v in entries(lane):
            if n == 13 and (not out or out[-1][0] != 13):
                fields = entries(v)
                v = bytes([0x08, fields[0][2] | 0x80, 0x00]) + emit(fields[1:])
            out.append((n, w, v))
        return emit(out)
    return in_lanes(data, edit)


def five_byte_negative_int32(data: bytes) -> bytes:
    # -3 as the 5-byte varint of 2**32 - 3: the parser cuts int32 fields to 32 bits.
    def edit(lane: bytes) -> bytes:
        return emit([(n, w, emit([(1, 0, 2**32 - 3), *entries(v)[1:]]) if n == 14 else v) for n, w, v in entries(lane)])
    return in_lanes(data, edit)


def boundary_type_moved_to_the_next_boundary(data: bytes) -> bytes:
    # Two lanes' left boundaries, as many varints as two fully set ones and laid out as two fully set ones would
    # be read in one go, but parted otherwise: the first lacks its type, the second sets its own twice.
    taken: list | None = None
    done = False

    def edit(lane: bytes) -> bytes:
        nonlocal taken, done
        fields = entries(lane)
        at = [k for k, (n, _, _) in enumerate(fields) if n == 13]
        if not at or done:
            return lane
        segment = entries(fields[at[0]][2])
        if taken is None:
            taken = [f for f in segment if f[0] == 4]
            segment = [f for f in segment if f[0] != 4]
        else:
            segment, done = taken + segment, True
        fields[at[0]] = (13, 2, emit(segment))
        return emit(fields)
    return in_lanes(data, edit)


def entry_and_exit_lanes_unpacked(data: bytes) -> bytes:
    def edit(lane: bytes) -> bytes:
        return emit([item for n, w, v in entries(lane)
                     for item in ([(n, 0, x) for x in wire.varints([(w, v)])] if n in (9, 10) else [(n, w, v)])])
    return in_lanes(data, edit)


def lane_state_fields_reversed(data: bytes) -> bytes:
    return edit_field(data, 7, lambda step: edit_field(step, 1, reversed_fields))


def unknown_signal_state(data: bytes) -> bytes:
    # In place, so the layout stays: the parser keeps the closed enum's unknown value as an unknown field.
    def edit(lane_state: bytes) -> bytes:
        return emit([(n, w, 99 if n == 2 else v) for n, w, v in entries(lane_state)])
    return edit_field(data, 7, lambda step: edit_field(step, 1, edit), lambda k: k == 3)


def unknown_field_for_a_signal_state(data: bytes) -> bytes:
    def edit(lane_state: bytes) -> bytes:
        return emit([(5 if n == 2 else n, w, v) for n, w, v in entries(lane_state)])
    return edit_field(data, 7, lambda step: edit_field(step, 1, edit), lambda k: k == 3)


def unknown_field_in_a_lane_state(data: bytes) -> bytes:
    def edit(lane_state: bytes) -> bytes:
        fields = entries(lane_state)
        return emit([fields[0], (15, 0, 1), *fields[1:]])
    return edit_field(data, 7, lambda step: edit_field(step, 1, edit), lambda k: k == 3)


def lane_state_with_wide_lane_id(data: bytes) -> bytes:
    return edit_field(data, 7, lambda step: edit_field(step, 1, lambda ls: emit([(1, 0, 2**62 + 5), *entries(ls)[1:]])))


@pytest.mark.parametrize("edit, bulk", [pytest.param(edit, bulk, id=edit.__name__) for edit, bulk in [
    (states_reversed, True),
    (track_id_after_states, True),
    (track_id_between_states, False),
    (state_copy_in_an_unknown_field, False),
    (unknown_group_before_the_tracks, False),
    (overlong_key_of_a_track, False),
    (lane_in_two_entries, True),
    (lane_replaced_by_road_line, True),
    (lane_fields_reversed, True),
    (lane_points_interleaved, False),
    (overlong_varint_in_a_segment, False),
    (five_byte_negative_int32, False),
    (entry_and_exit_lanes_unpacked, True),
    (boundary_type_moved_to_the_next_boundary, False),
    (lane_state_fields_reversed, False),
    (unknown_signal_state, False),
    (unknown_field_in_a_lane_state, False),
    (unknown_field_for_a_signal_state, False),
    (lane_state_with_wide_lane_id, True),
]])
def test_bulk_readers_on_unusual_record_bytes(edit, bulk: bool, monkeypatch: pytest.MonkeyPatch) -> None:
    """The bulk readers read the record's own bytes: any valid layout reads right or falls back."""
    data = edit(TFRecordFile(BUNDLED_WOMD / "four_way.tfrecord").read(0))
    fast, slow, calls = decode_both(data, monkeypatch)
    assert bool(calls) is not bulk
    assert_identical(fast, slow)


PROTO_EDITS = [clear_some_state_fields, negative_and_wide_lane_links, unknown_field_in_a_state, unknown_boundary_type,
               unknown_boundary_type_beside_a_known_one, segment_hidden_in_a_nested_segment, unset_neighbor_field,
               unset_boundary_field, unset_field_in_the_last_boundary, boundary_tokens_shifted, empty_neighbor,
               lane_end_mark_as_entry_lane, dangling_lane_references, point_without_z, unknown_field_in_a_point]
BYTE_EDITS = [states_reversed, track_id_after_states, track_id_between_states, state_copy_in_an_unknown_field,
              unknown_group_before_the_tracks, overlong_key_of_a_track, lane_in_two_entries, lane_replaced_by_road_line,
              lane_fields_reversed, lane_points_interleaved, overlong_varint_in_a_segment, five_byte_negative_int32,
              entry_and_exit_lanes_unpacked, boundary_type_moved_to_the_next_boundary, lane_state_fields_reversed,
              unknown_signal_state, unknown_field_in_a_lane_state, unknown_field_for_a_signal_state,
              lane_state_with_wide_lane_id]
# What the C walk leaves to the other readers: a group, a oneof set twice (the parser merges or replaces), and a
# closed-enum value the schema does not know (the parser keeps it as an unknown field).
NATIVE_LEAVES = {unknown_group_before_the_tracks: {"native_state_table", "native_map_features",
                                                   "native_lane_state_table"},
                 lane_in_two_entries: {"native_map_features"}, lane_replaced_by_road_line: {"native_map_features"},
                 unknown_boundary_type: {"native_map_features"},
                 unknown_boundary_type_beside_a_known_one: {"native_map_features"},
                 unknown_signal_state: {"native_lane_state_table"}}


def edited_record(edit) -> bytes:
    if edit in PROTO_EDITS:
        proto = four_way()
        edit(proto)
        return proto.SerializeToString()
    return edit(TFRecordFile(BUNDLED_WOMD / "four_way.tfrecord").read(0))


@needs_native
@pytest.mark.parametrize("edit", PROTO_EDITS + BYTE_EDITS, ids=lambda edit: edit.__name__)
def test_native_readers_on_unusual_layouts(edit, monkeypatch: pytest.MonkeyPatch) -> None:
    """Every layout above decodes in C as the parser reads it, or is left to the other readers: the same result."""
    fast, slow, calls = decode_both(edited_record(edit), monkeypatch, native=True)
    assert {name.removeprefix("none:") for name in calls if name.startswith("none:")} == NATIVE_LEAVES.get(edit, set())
    assert_identical(fast, slow)


@needs_native
@pytest.mark.parametrize("path", sorted(BUNDLED_WOMD.glob("*.tfrecord")), ids=lambda p: p.stem)
def test_native_readers_match_field_by_field_on_bundled_records(path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    for data in TFRecordFile(path):
        fast, slow, calls = decode_both(data, monkeypatch, native=True)
        assert not calls, "the C readers should read these records themselves"
        assert_identical(fast, slow)


@needs_native
def test_native_readers_match_field_by_field_on_real_record(real_record: Path,
                                                            monkeypatch: pytest.MonkeyPatch) -> None:
    fast, slow, calls = decode_both(TFRecordFile(real_record).read(0), monkeypatch, native=True)
    assert not calls
    assert_identical(fast, slow)


@needs_native
def test_native_walks_refuse_what_they_cannot_read() -> None:
    from converters.womd import _wire
    whole = np.zeros(1, np.int64)
    ends = lambda data: np.array([len(data)], np.int64)  # noqa: E731
    ok = wire.length_delimited(2, b"abc")
    starts, stops, parents, which = (np.frombuffer(x, np.int64) for x in _wire.spans(ok, whole, ends(ok), (2,)))
    assert [ok[a:b] for a, b in zip(starts, stops, strict=True)] == [b"abc"] and parents == [0] and which == [0]
    for bad in (ok[:-1], b"\x80", wire.key(2, 3) + ok, wire.key(2, 0) + b"\x01"):  # truncated, varint, group, type
        assert _wire.spans(bad, whole, ends(bad), (2,)) is None, bad
    out = np.zeros(1, np.float64)
    double = wire.key(1, 1) + struct.pack("<d", 2.5)
    assert _wire.fields(double, whole, ends(double), None, ((1, "d", 0, 0, 0, 1),), (out,)) and out[0] == 2.5
    assert _wire.fields(double, whole, ends(double), np.ones(1, np.int64), ((1, "d", 0, 0, 0, 1),), (out,)) is None
    enum = wire.key(1, 0) + wire.encode_varint(9)
    assert _wire.fields(enum, whole, ends(enum), None, ((1, "e", 8, 0, 0, 1),), (np.zeros(1, np.int32),)) is None
    with pytest.raises(TypeError):
        _wire.spans(ok, np.zeros(1, np.float64), ends(ok), (2,))


def test_unusual_record_bytes_change_the_scenario() -> None:
    """The edits above are not no-ops: each one the parser reads differently shows in the decode."""
    data = TFRecordFile(BUNDLED_WOMD / "four_way.tfrecord").read(0)
    base = decode_scenario(data)
    lane_id, lane = next(iter(base.lanes.items()))
    assert decode_scenario(lane_replaced_by_road_line(data)).road_lines.keys() - base.road_lines.keys() == {lane_id}
    assert {lane.right_boundaries[0].lane_start_index
            for lane in decode_scenario(five_byte_negative_int32(data)).lanes.values() if lane.right_boundaries} == {-3}
    assert decode_scenario(unknown_signal_state(data)).signals.states[3].tolist() == [0] * base.signals.num_lanes
    assert base.signals.states[3].any()
    assert (decode_scenario(lane_state_with_wide_lane_id(data)).signals.lane_ids == 2**62 + 5).all()
    assert np.array_equal(decode_scenario(lane_in_two_entries(data)).lanes[lane_id].polyline, lane.polyline)


def test_edits_to_lane_links_change_the_scenario() -> None:
    """The lane edits above are read as the parser reads them: the end marks of `wire_readers.lane_tails` stay
    apart from a lane's own entries, and dangling references are reported."""
    proto = four_way()
    lane_end_mark_as_entry_lane(proto)
    lanes = decode_scenario(proto.SerializeToString()).lanes.values()
    assert [lane.entry_lanes[-1] for lane in lanes if _LANE_END_ID in lane.entry_lanes] == [_LANE_END_ID]
    proto = four_way()
    dangling_lane_references(proto)
    issues = "\n".join(decode_scenario(proto.SerializeToString()).issues)
    assert "exit_lanes references missing lane 123456" in issues
    assert "left_neighbors references missing lane 654321" in issues
    data = TFRecordFile(BUNDLED_WOMD / "four_way.tfrecord").read(0)
    unpacked = entry_and_exit_lanes_unpacked(data)
    refs = [[(lane.entry_lanes, lane.exit_lanes) for lane in decode_scenario(record).lanes.values()]
            for record in (data, unpacked)]
    assert unpacked != data and refs[0] == refs[1] and any(entries or exits for entries, exits in refs[0])


def test_decode_leaves_the_collector_as_it_was() -> None:
    data = encode_scenario(tiny_scenario())
    for enabled in (True, False):
        (gc.enable if enabled else gc.disable)()
        try:
            decode_scenario(data)
            assert gc.isenabled() is enabled
            with pytest.raises(RecordError):
                decode_scenario(encode_scenario(dataclasses.replace(tiny_scenario(), current_time_index=500)))
            assert gc.isenabled() is enabled
        finally:
            gc.enable()


def test_lane_reported_twice_in_a_step_keeps_the_last_report() -> None:
    proto = pb.Scenario.FromString(encode_scenario(tiny_scenario()))
    proto.dynamic_map_states[3].lane_states.add(lane=1, state=4, stop_point=pb.MapPoint(x=1, y=2, z=3))
    proto.dynamic_map_states[3].lane_states.add(lane=2, state=5)
    proto.dynamic_map_states[3].lane_states.add(lane=1, state=6, stop_point=pb.MapPoint(x=7, y=8, z=9))
    proto.dynamic_map_states[5].lane_states.add(lane=2, state=1)
    signals = decode_scenario(proto.SerializeToString()).signals
    assert signals.lane_ids.tolist() == [1, 2]
    assert signals.states[3].tolist() == [6, 5] and signals.states[5].tolist() == [0, 1]
    assert np.flatnonzero(signals.observed.any(axis=1)).tolist() == [3, 5]
    assert signals.stop_points.tolist() == [[1, 2, 3], [0, 0, 0]]


def test_tracks_never_or_once_valid_have_no_validity_gaps() -> None:
    s = tiny_scenario()
    for valid in (np.zeros_like(s.tracks.valid), np.arange(s.num_steps)[None] == 40):
        issues = decode_scenario(encode_scenario(dataclasses.replace(
            s, tracks=dataclasses.replace(s.tracks, valid=valid)))).issues
        assert not [msg for msg in issues if "validity gaps" in msg]


# --- framing ------------------------------------------------------------------------------------

def test_masked_crc_matches_tfrecord_definition() -> None:
    # Independent bitwise CRC-32C (Castagnoli, reflected 0x82F63B78), then TFRecord's mask.
    def crc32c(data: bytes) -> int:
        crc = 0xFFFFFFFF
        for byte in data:
            crc ^= byte
            for _ in range(8):
                crc = (crc >> 1) ^ (0x82F63B78 if crc & 1 else 0)
        return crc ^ 0xFFFFFFFF

    for data in (b"", b"123456789", bytes(range(256))):
        c = crc32c(data)
        assert masked_crc32c(data) == ((((c >> 15) | (c << 17)) & 0xFFFFFFFF) + 0xA282EAD8) & 0xFFFFFFFF
    assert crc32c(b"123456789") == 0xE3069283  # the published CRC-32C check value


def test_seek_reads_nth_record_and_streams(tmp_path: Path) -> None:
    base = tiny_scenario()
    scenarios = [dataclasses.replace(base, scenario_id=f"s{i}") for i in range(5)]
    path = write_records(tmp_path / "five.tfrecord", scenarios)
    assert len(TFRecordFile(path)) == 5
    assert read_scenario(path, 3).scenario_id == "s3"
    assert [s.scenario_id for s in iter_scenarios(path)] == [f"s{i}" for i in range(5)]
    with pytest.raises(IndexError, match="out of range"):
        read_scenario(path, 5)


def test_iteration_holds_one_record_at_a_time(tmp_path: Path) -> None:
    record = encode_scenario(tiny_scenario())
    path = tmp_path / "many.tfrecord"
    write_tfrecord(path, [record] * 40)
    tracemalloc.start()
    count = sum(1 for _ in TFRecordFile(path))
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert count == 40
    assert peak < 4 * len(record) < path.stat().st_size / 5


# --- bad input ----------------------------------------------------------------------------------

def test_truncated_file(tmp_path: Path) -> None:
    path = write_records(tmp_path / "t.tfrecord", [tiny_scenario()])
    path.write_bytes(path.read_bytes()[:-100])
    with pytest.raises(RecordError, match=r"t\.tfrecord: record 0: truncated"):
        list(iter_scenarios(path))


def test_flipped_byte_fails_data_crc(tmp_path: Path) -> None:
    path = write_records(tmp_path / "f.tfrecord", [tiny_scenario()] * 3)
    raw = bytearray(path.read_bytes())
    second = TFRecordFile(path).offsets()[1]
    raw[second + 40] ^= 0x01
    path.write_bytes(bytes(raw))
    with pytest.raises(RecordError, match=r"record 1: data CRC mismatch"):
        list(iter_scenarios(path))
    # --skip-invalid semantics: the other records still decode.
    assert len(list(iter_scenarios(path, skip_invalid=True))) == 2
    kinds = [type(item).__name__ for _, item in scan_scenarios(path)]
    assert kinds == ["Scenario", "RecordError", "Scenario"]


def test_flipped_length_byte_is_unrecoverable(tmp_path: Path) -> None:
    path = write_records(tmp_path / "l.tfrecord", [tiny_scenario()] * 2)
    raw = bytearray(path.read_bytes())
    raw[2] ^= 0x10
    path.write_bytes(bytes(raw))
    with pytest.raises(RecordError, match="length CRC mismatch") as info:
        list(iter_scenarios(path, skip_invalid=True))
    assert not info.value.recoverable


def test_empty_file(tmp_path: Path) -> None:
    path = tmp_path / "empty.tfrecord"
    path.write_bytes(b"")
    with pytest.raises(RecordError, match="empty file"):
        list(iter_scenarios(path))


def tf_example_bytes() -> bytes:
    """A minimal tf.Example: features { feature { key: 'roadgraph_samples/xyz' value { float_list } } }."""
    floats = wire.length_delimited(1, struct.pack("<3f", 1.0, 2.0, 3.0))  # FloatList.value, packed
    feature = wire.length_delimited(2, floats)  # Feature.float_list
    entry = wire.length_delimited(1, b"roadgraph_samples/xyz") + wire.length_delimited(2, feature)
    return wire.length_delimited(1, wire.length_delimited(1, entry))


def test_tf_example_flavour_is_detected(tmp_path: Path) -> None:
    path = tmp_path / "example.tfrecord"
    write_tfrecord(path, [tf_example_bytes()])
    with pytest.raises(RecordError, match=r"record 0: record is a tf\.Example"):
        read_scenario(path)


def test_garbage_record_is_not_a_scenario(tmp_path: Path) -> None:
    path = tmp_path / "garbage.tfrecord"
    write_tfrecord(path, [b"\xff" * 64])
    with pytest.raises(RecordError, match="not a Scenario proto"):
        read_scenario(path)


def test_track_with_wrong_state_count_is_an_error() -> None:
    s = tiny_scenario()
    data = encode_scenario(dataclasses.replace(s, timestamps_seconds=s.timestamps_seconds[:50]))
    with pytest.raises(RecordError, match="track 7 has 91 states, scenario has 50 timestamps"):
        decode_scenario(data, "x.tfrecord", 4)


def test_single_point_lane_dangling_reference_and_gaps_are_reported() -> None:
    s = tiny_scenario()
    lanes = dict(s.lanes)
    lanes[2] = dataclasses.replace(lanes[2], polyline=lanes[2].polyline[:1], exit_lanes=(99,))
    valid = s.tracks.valid.copy()
    valid[0, 30:33] = False
    bad = dataclasses.replace(s, lanes=lanes, tracks=dataclasses.replace(s.tracks, valid=valid))
    issues = decode_scenario(encode_scenario(bad), "bad.tfrecord", 2).issues
    assert "bad.tfrecord: record 2: lane 2 has 1 point(s): no centreline" in issues
    assert "bad.tfrecord: record 2: lane 2 exit_lanes references missing lane 99" in issues
    assert any("track 7 (vehicle) has validity gaps: 3 invalid steps" in msg for msg in issues)
    assert not decode_scenario(encode_scenario(s)).issues


# --- the command line ---------------------------------------------------------------------------

def test_inspect_prints_summary(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write_records(tmp_path / "ok.tfrecord", [tiny_scenario()])
    assert main(["inspect", str(path)]) == 0
    out = capsys.readouterr().out
    assert "scenario tiny" in out
    assert "tracks: 1 (vehicle 1)" in out
    assert "map: 2 lanes (surface_street 2)" in out
    assert "time: 91 steps, 0.00-9.00 s, current index 10 (1.00 s)" in out


def test_inspect_bad_record_one_line_error_and_skip(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "mixed.tfrecord"
    write_tfrecord(path, [encode_scenario(tiny_scenario()), tf_example_bytes(), encode_scenario(tiny_scenario())])
    assert main(["inspect", str(path)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"scorp inspect: error: {path}: record 1: record is a tf.Example")
    assert main(["inspect", "--skip-invalid", str(path)]) == 0
    captured = capsys.readouterr()
    assert captured.out.count("scenario tiny") == 2
    assert "2 scenarios read, 1 bad records skipped" in captured.err
