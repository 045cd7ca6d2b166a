<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/make_random_scenarios.py with SUMO 1.28.0. -->
<routes>
    <vTypeDistribution id="mix">
        <vType id="car" vClass="passenger" sigma="0.5" probability="0.75"/>
        <vType id="truck" vClass="truck" length="10" sigma="0.7" probability="0.15"/>
        <vType id="bike" vClass="bicycle" sigma="0.6" probability="0.1"/>
    </vTypeDistribution>
    <flow id="0" begin="0" end="300" period="exp(0.05555555555555555)" from="A2A1" to="B1C1" type="mix" departLane="best"/>
    <flow id="1" begin="0" end="300" period="exp(0.05555555555555555)" from="B0B1" to="B2A2" type="mix" departLane="best"/>
    <flow id="2" begin="0" end="300" period="exp(0.05555555555555555)" from="B2B1" to="A0B0" type="mix" departLane="best"/>
    <flow id="3" begin="0" end="300" period="exp(0.05555555555555555)" from="A0A1" to="C1C0" type="mix" departLane="best"/>
    <flow id="4" begin="0" end="300" period="exp(0.05555555555555555)" from="A2B2" to="A2A1" type="mix" departLane="best"/>
    <flow id="5" begin="0" end="300" period="exp(0.05555555555555555)" from="C2C1" to="B1B0" type="mix" departLane="best"/>
    <flow id="6" begin="0" end="300" period="exp(0.05555555555555555)" from="C1C0" to="B1B0" type="mix" departLane="best"/>
    <flow id="7" begin="0" end="300" period="exp(0.05555555555555555)" from="B2B1" to="A1A2" type="mix" departLane="best"/>
    <flow id="8" begin="0" end="300" period="exp(0.05555555555555555)" from="B2B1" to="C1C0" type="mix" departLane="best"/>
    <flow id="9" begin="0" end="300" period="exp(0.05555555555555555)" from="B1B2" to="C0B0" type="mix" departLane="best"/>
    <flow id="10" begin="0" end="300" period="exp(0.05555555555555555)" from="B2C2" to="A0B0" type="mix" departLane="best"/>
    <flow id="11" begin="0" end="300" period="exp(0.05555555555555555)" from="C0C1" to="B2A2" type="mix" departLane="best"/>
</routes>
