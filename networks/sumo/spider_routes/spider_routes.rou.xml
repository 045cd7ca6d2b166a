<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/make_random_scenarios.py with SUMO 1.28.0. -->
<routes>
    <vTypeDistribution id="mix">
        <vType id="car" vClass="passenger" sigma="0.8" probability="0.85"/>
        <vType id="van" vClass="delivery" length="6.5" sigma="0.8" probability="0.15"/>
    </vTypeDistribution>
    <routeDistribution id="dist0">
        <route id="dist0_0" edges="C4B4 B4B5 B5C5 C5D5" probability="1"/>
        <route id="dist0_1" edges="D1D5 D5C5 C5C4 C4D4 D4D5" probability="2"/>
        <route id="dist0_2" edges="C5D5 D5D4 D4D3" probability="3"/>
        <route id="dist0_3" edges="D4D5 D5C5 C5C4 C4C3" probability="1"/>
        <route id="dist0_4" edges="D4C4 C4B4 B4A1 A1B1 B1B2" probability="2"/>
        <route id="dist0_5" edges="D1C1 C1B1 B1B2 B2A1" probability="3"/>
        <route id="dist0_6" edges="A1B1 B1B2 B2B3 B3C3 C3D3 D3D2" probability="1"/>
        <route id="dist0_7" edges="D5D1 D1C1 C1C2 C2C3 C3D3 D3D2" probability="2"/>
        <route id="dist0_8" edges="C2D2 D2D3 D3C3 C3C4 C4D4" probability="3"/>
        <route id="dist0_9" edges="B2C2 C2C3 C3C4 C4D4 D4D5" probability="1"/>
        <route id="dist0_10" edges="D3D4 D4C4 C4B4 B4A1" probability="2"/>
        <route id="dist0_11" edges="B4B3 B3C3 C3D3" probability="3"/>
        <route id="dist0_12" edges="A1B1 B1B5 B5B4 B4C4 C4D4" probability="1"/>
        <route id="dist0_13" edges="D2D1 D1D5 D5C5 C5C1 C1D1" probability="2"/>
        <route id="dist0_14" edges="B4B3 B3A1 A1B1 B1C1 C1D1" probability="3"/>
        <route id="dist0_15" edges="D5D1 D1C1 C1B1 B1A1 A1B2" probability="1"/>
        <route id="dist0_16" edges="C5D5 D5D1 D1D2 D2D3" probability="2"/>
        <route id="dist0_17" edges="A1B2 B2B1 B1C1 C1D1 D1D5" probability="3"/>
        <route id="dist0_18" edges="B5A1 A1B3 B3C3 C3C2" probability="1"/>
        <route id="dist0_19" edges="B2B1 B1C1 C1D1 D1D5 D5C5" probability="2"/>
        <route id="dist0_20" edges="D4D3 D3C3 C3C4 C4D4 D4D5" probability="3"/>
        <route id="dist0_21" edges="B1B2 B2A1 A1B5 B5C5 C5D5" probability="1"/>
        <route id="dist0_22" edges="D1D5 D5D4 D4D3 D3C3" probability="2"/>
        <route id="dist0_23" edges="A1B3 B3B4 B4C4 C4D4 D4D5" probability="3"/>
        <route id="dist0_24" edges="B1A1 A1B4 B4C4" probability="1"/>
        <route id="dist0_25" edges="B4C4 C4D4 D4D3" probability="2"/>
        <route id="dist0_26" edges="C5B5 B5B1 B1C1 C1C5 C5D5 D5D4" probability="3"/>
        <route id="dist0_27" edges="D5D4 D4C4 C4B4 B4A1 A1B2 B2C2 C2D2" probability="1"/>
        <route id="dist0_28" edges="C3C4 C4B4 B4A1 A1B2 B2C2 C2D2 D2D1" probability="2"/>
        <route id="dist0_29" edges="D2D3 D3C3 C3B3 B3A1 A1B1 B1B5" probability="3"/>
        <route id="dist0_30" edges="C4B4 B4A1 A1B1 B1C1 C1D1 D1D5" probability="1"/>
        <route id="dist0_31" edges="B1C1 C1C2 C2D2 D2D3" probability="2"/>
        <route id="dist0_32" edges="D5D4 D4D3 D3C3" probability="3"/>
        <route id="dist0_33" edges="C2B2 B2A1 A1B5 B5C5 C5C4" probability="1"/>
        <route id="dist0_34" edges="B5B1 B1C1 C1C5 C5D5 D5D4" probability="2"/>
        <route id="dist0_35" edges="D5C5 C5C4 C4B4" probability="3"/>
        <route id="dist0_36" edges="C2B2 B2A1 A1B4 B4C4" probability="1"/>
        <route id="dist0_37" edges="B1A1 A1B3 B3C3" probability="2"/>
        <route id="dist0_38" edges="D1D2 D2C2 C2C3 C3D3 D3D2" probability="3"/>
        <route id="dist0_39" edges="D1D2 D2C2 C2C1 C1C5 C5B5" probability="1"/>
        <route id="dist0_40" edges="C4C5 C5D5 D5D1 D1C1" probability="2"/>
        <route id="dist0_41" edges="D1D2 D2C2 C2C1 C1C5 C5B5" probability="3"/>
        <route id="dist0_42" edges="B4A1 A1B5 B5B4 B4C4 C4D4 D4D5" probability="1"/>
        <route id="dist0_43" edges="C4C3 C3C2" probability="2"/>
        <route id="dist0_44" edges="A1B1 B1B2 B2C2 C2D2" probability="3"/>
        <route id="dist0_45" edges="B3B4 B4C4 C4D4" probability="1"/>
        <route id="dist0_46" edges="C4C3 C3B3 B3A1 A1B1 B1C1 C1D1 D1D5" probability="2"/>
        <route id="dist0_47" edges="C5D5 D5D1 D1C1 C1C2 C2D2 D2D1" probability="3"/>
        <route id="dist0_48" edges="B5A1 A1B2 B2C2 C2D2 D2D3" probability="1"/>
        <route id="dist0_49" edges="D3D2 D2C2 C2C1 C1C5 C5B5" probability="2"/>
    </routeDistribution>
    <routeDistribution id="dist1">
        <route id="dist1_0" edges="C2C3" probability="1"/>
        <route id="dist1_1" edges="B2A1 A1B3 B3B2 B2C2 C2D2 D2D3" probability="2"/>
        <route id="dist1_2" edges="D4D5 D5C5 C5C1 C1D1" probability="3"/>
        <route id="dist1_3" edges="C5B5 B5B1 B1C1 C1C5 C5C4" probability="1"/>
        <route id="dist1_4" edges="D1D2 D2C2 C2B2 B2B3 B3C3 C3C2" probability="2"/>
        <route id="dist1_5" edges="C4C5 C5C1 C1B1" probability="3"/>
        <route id="dist1_6" edges="C4B4 B4A1 A1B1 B1C1 C1D1 D1D2" probability="1"/>
        <route id="dist1_7" edges="C1C2 C2B2 B2A1 A1B4 B4C4 C4C5" probability="2"/>
        <route id="dist1_8" edges="C3D3 D3D2 D2C2 C2C3 C3C4" probability="3"/>
        <route id="dist1_9" edges="B3C3 C3C4 C4B4 B4B5 B5C5" probability="1"/>
        <route id="dist1_10" edges="C2D2 D2D3 D3C3 C3B3 B3B4 B4C4" probability="2"/>
        <route id="dist1_11" edges="C3C2 C2C1 C1D1 D1D5 D5C5" probability="3"/>
        <route id="dist1_12" edges="D2D1 D1C1 C1B1" probability="1"/>
        <route id="dist1_13" edges="D2C2 C2B2 B2A1 A1B4 B4C4 C4C3" probability="2"/>
        <route id="dist1_14" edges="D5C5 C5B5 B5B1 B1C1 C1C5 C5D5 D5D1" probability="3"/>
        <route id="dist1_15" edges="D3D4 D4C4 C4B4 B4A1 A1B1" probability="1"/>
        <route id="dist1_16" edges="C3D3 D3D2 D2C2 C2B2 B2B1 B1C1" probability="2"/>
        <route id="dist1_17" edges="D5D1 D1C1 C1C5 C5B5 B5B1" probability="3"/>
        <route id="dist1_18" edges="D5C5 C5B5 B5A1 A1B3 B3C3 C3D3 D3D4 D4C4" probability="1"/>
        <route id="dist1_19" edges="D5D1 D1C1 C1C2 C2B2" probability="2"/>
        <route id="dist1_20" edges="D5D4 D4C4 C4C3 C3C2 C2B2" probability="3"/>
        <route id="dist1_21" edges="B4A1 A1B1 B1C1 C1D1" probability="1"/>
        <route id="dist1_22" edges="B3C3 C3C4 C4D4 D4D5" probability="2"/>
        <route id="dist1_23" edges="D1D2 D2C2 C2B2 B2A1 A1B3 B3B2" probability="3"/>
        <route id="dist1_24" edges="D5D4 D4C4 C4B4 B4A1" probability="1"/>
        <route id="dist1_25" edges="C3D3 D3D2 D2C2 C2C1 C1D1" probability="2"/>
        <route id="dist1_26" edges="C4C3 C3D3" probability="3"/>
        <route id="dist1_27" edges="D1C1 C1B1 B1A1 A1B4 B4B3" probability="1"/>
        <route id="dist1_28" edges="C2D2 D2D3 D3C3 C3B3 B3B4 B4C4" probability="2"/>
        <route id="dist1_29" edges="C5D5 D5D4 D4D3 D3C3 C3C4" probability="3"/>
        <route id="dist1_30" edges="C1C5 C5D5 D5D4 D4C4" probability="1"/>
        <route id="dist1_31" edges="D3D4 D4C4 C4B4 B4A1 A1B2 B2C2 C2D2" probability="2"/>
        <route id="dist1_32" edges="A1B1 B1C1 C1D1 D1D2" probability="3"/>
        <route id="dist1_33" edges="C1B1 B1A1 A1B3 B3C3 C3C2" probability="1"/>
        <route id="dist1_34" edges="C1D1 D1D5 D5D4 D4C4" probability="2"/>
        <route id="dist1_35" edges="B4A1 A1B2 B2C2 C2D2 D2D1" probability="3"/>
        <route id="dist1_36" edges="A1B4 B4B3 B3B2 B2C2 C2D2 D2D3" probability="1"/>
        <route id="dist1_37" edges="B4A1 A1B1 B1C1 C1D1 D1D2" probability="2"/>
        <route id="dist1_38" edges="D4C4 C4B4 B4A1 A1B1 B1C1" probability="3"/>
        <route id="dist1_39" edges="C1D1 D1D5 D5C5 C5C1 C1C2 C2D2" probability="1"/>
        <route id="dist1_40" edges="C2B2 B2A1 A1B4 B4B5" probability="2"/>
        <route id="dist1_41" edges="B2A1 A1B3 B3C3 C3C4" probability="3"/>
        <route id="dist1_42" edges="D2C2 C2B2 B2A1 A1B5" probability="1"/>
        <route id="dist1_43" edges="B3A1 A1B2 B2C2 C2D2 D2D1" probability="2"/>
        <route id="dist1_44" edges="D1D5 D5D4 D4C4 C4C5" probability="3"/>
        <route id="dist1_45" edges="D5D1 D1C1 C1C5 C5D5 D5D4" probability="1"/>
        <route id="dist1_46" edges="C5C1 C1B1 B1A1 A1B3" probability="2"/>
        <route id="dist1_47" edges="D2D3 D3C3 C3B3 B3A1" probability="3"/>
        <route id="dist1_48" edges="C4C3 C3B3 B3B4 B4C4 C4D4 D4D5 D5C5" probability="1"/>
        <route id="dist1_49" edges="C5C1 C1B1 B1B5 B5A1 A1B1 B1C1" probability="2"/>
    </routeDistribution>
    <flow id="flow0" type="mix" route="dist0" begin="0" end="300" probability="0.25" departLane="best" departSpeed="max"/>
    <flow id="flow1" type="mix" route="dist1" begin="0" end="300" probability="0.25" departLane="best" departSpeed="max"/>
</routes>
