<?xml version="1.0" encoding="UTF-8"?>
<!-- Signalised four-way intersection, 2 lanes per direction, traffic light C. Written by scripts/make_sumo_networks.py. -->
<routes>
    <!-- sigma=0: no driver imperfection, so runs with the same seed are reproducible -->
    <vType id="car" vClass="passenger" length="4.5" width="1.9" minGap="2.5" sigma="0"/>
    <flow id="N_S" type="car" from="N_C" to="C_S" begin="0.0" end="300" period="10.0" departLane="best" departSpeed="max"/>
    <flow id="E_W" type="car" from="E_C" to="C_W" begin="0.5" end="300" period="10.0" departLane="best" departSpeed="max"/>
    <flow id="S_N" type="car" from="S_C" to="C_N" begin="1.0" end="300" period="10.0" departLane="best" departSpeed="max"/>
    <flow id="W_E" type="car" from="W_C" to="C_E" begin="1.5" end="300" period="10.0" departLane="best" departSpeed="max"/>
    <flow id="N_E" type="car" from="N_C" to="C_E" begin="2.0" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="E_S" type="car" from="E_C" to="C_S" begin="2.5" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="S_W" type="car" from="S_C" to="C_W" begin="3.0" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="W_N" type="car" from="W_C" to="C_N" begin="3.5" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="N_W" type="car" from="N_C" to="C_W" begin="4.0" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="E_N" type="car" from="E_C" to="C_N" begin="4.5" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="S_E" type="car" from="S_C" to="C_E" begin="5.0" end="300" period="30.0" departLane="best" departSpeed="max"/>
    <flow id="W_S" type="car" from="W_C" to="C_S" begin="5.5" end="300" period="30.0" departLane="best" departSpeed="max"/>
</routes>
