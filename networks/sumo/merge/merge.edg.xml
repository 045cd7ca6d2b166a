<?xml version="1.0" encoding="UTF-8"?>
<!-- Highway on-ramp merge: 2-lane highway, acceleration lane hw_merge_0 ends at H2. Written by scripts/make_sumo_networks.py. -->
<edges>
    <edge id="hw_in" from="H0" to="H1" numLanes="2" speed="27.80" priority="3"/>
    <edge id="hw_merge" from="H1" to="H2" numLanes="3" speed="27.80" priority="3"/>
    <edge id="hw_out" from="H2" to="H3" numLanes="2" speed="27.80" priority="3"/>
    <edge id="ramp" from="R0" to="H1" numLanes="1" speed="22.22" priority="1" shape="50.00,-40.00 190.00,-6.40 250.00,-6.40"/>
</edges>
