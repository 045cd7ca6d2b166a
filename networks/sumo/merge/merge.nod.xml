<?xml version="1.0" encoding="UTF-8"?>
<!-- Highway on-ramp merge: 2-lane highway, acceleration lane hw_merge_0 ends at H2. Written by scripts/make_sumo_networks.py. -->
<nodes>
    <node id="H0" x="0.00" y="0.00" type="priority"/>
    <node id="H1" x="250.00" y="0.00" type="priority"/>
    <node id="H2" x="450.00" y="0.00" type="priority"/>
    <node id="H3" x="650.00" y="0.00" type="priority"/>
    <node id="R0" x="50.00" y="-40.00" type="priority"/>
</nodes>
