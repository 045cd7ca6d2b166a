<?xml version="1.0" encoding="UTF-8"?>
<!-- Highway on-ramp merge: 2-lane highway, acceleration lane hw_merge_0 ends at H2. Written by scripts/make_sumo_networks.py. -->
<routes>
    <!-- sigma=0: no driver imperfection, so runs with the same seed are reproducible -->
    <vType id="car" vClass="passenger" length="4.5" width="1.9" minGap="2.5" sigma="0"/>
    <flow id="highway" type="car" from="hw_in" to="hw_out" begin="0.0" end="300" period="2.0" departLane="best" departSpeed="max"/>
    <flow id="on_ramp" type="car" from="ramp" to="hw_out" begin="1.0" end="300" period="6.0" departLane="best" departSpeed="max"/>
</routes>
