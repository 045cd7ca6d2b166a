<?xml version="1.0" encoding="UTF-8"?>
<!-- Urban arterial W-E, 3 lanes per direction, traffic lights J1, J2, J3. Written by scripts/make_sumo_networks.py. -->
<routes>
    <!-- sigma=0: no driver imperfection, so runs with the same seed are reproducible -->
    <vType id="car" vClass="passenger" length="4.5" width="1.9" minGap="2.5" sigma="0"/>
    <flow id="W_E" type="car" from="W_J1" to="J3_E" begin="0.0" end="300" period="6.0" departLane="best" departSpeed="max"/>
    <flow id="N1_S3" type="car" from="N1_J1" to="J3_S3" begin="0.0" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="E_W" type="car" from="E_J3" to="J1_W" begin="0.5" end="300" period="6.0" departLane="best" departSpeed="max"/>
    <flow id="S3_N1" type="car" from="S3_J3" to="J1_N1" begin="0.5" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="W_N2" type="car" from="W_J1" to="J2_N2" begin="1.0" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="S2_E" type="car" from="S2_J2" to="J3_E" begin="1.0" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="E_S1" type="car" from="E_J3" to="J1_S1" begin="1.5" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="N3_W" type="car" from="N3_J3" to="J1_W" begin="1.5" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="W_S3" type="car" from="W_J1" to="J3_S3" begin="2.0" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="N2_S2" type="car" from="N2_J2" to="J2_S2" begin="2.0" end="300" period="40.0" departLane="best" departSpeed="max"/>
    <flow id="E_N2" type="car" from="E_J3" to="J2_N2" begin="2.5" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="S1_N1" type="car" from="S1_J1" to="J1_N1" begin="2.5" end="300" period="40.0" departLane="best" departSpeed="max"/>
</routes>
