"""Regenerate converters/womd/proto/scenario_pb2.py from scenario.proto.

Needs grpcio-tools (which bundles protoc) in a scratch environment:
    python -m venv /tmp/protoc && /tmp/protoc/bin/pip install grpcio-tools
    /tmp/protoc/bin/python scripts/gen_proto.py
The generated module requires a protobuf runtime at least as new as the protoc that wrote it
(pyproject.toml pins the floor).
"""

from pathlib import Path

from grpc_tools import protoc

PROTO_DIR = Path(__file__).resolve().parents[1] / "converters" / "womd" / "proto"

if __name__ == "__main__":
    rc = protoc.main(["protoc", f"-I{PROTO_DIR}", f"--python_out={PROTO_DIR}", str(PROTO_DIR / "scenario.proto")])
    raise SystemExit(rc)
