"""Geometry shared by conversion and checks: oriented boxes and signed distance to road edges."""
