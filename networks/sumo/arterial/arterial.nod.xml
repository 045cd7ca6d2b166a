<?xml version="1.0" encoding="UTF-8"?>
<!-- Urban arterial W-E, 3 lanes per direction, traffic lights J1, J2, J3. Written by scripts/make_sumo_networks.py. -->
<nodes>
    <node id="W" x="0.00" y="0.00" type="priority"/>
    <node id="E" x="800.00" y="0.00" type="priority"/>
    <node id="J1" x="200.00" y="0.00" type="traffic_light"/>
    <node id="N1" x="200.00" y="150.00" type="priority"/>
    <node id="S1" x="200.00" y="-150.00" type="priority"/>
    <node id="J2" x="400.00" y="0.00" type="traffic_light"/>
    <node id="N2" x="400.00" y="150.00" type="priority"/>
    <node id="S2" x="400.00" y="-150.00" type="priority"/>
    <node id="J3" x="600.00" y="0.00" type="traffic_light"/>
    <node id="N3" x="600.00" y="150.00" type="priority"/>
    <node id="S3" x="600.00" y="-150.00" type="priority"/>
</nodes>
