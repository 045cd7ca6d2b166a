<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/make_random_scenarios.py with SUMO 1.28.0. -->
<routes>
    <person id="p0" depart="0.00">
        <walk from="A2A1" to="A1A0"/>
    </person>
    <person id="p1" depart="3.00">
        <walk from="B0C0" to="A1A2"/>
    </person>
    <person id="p2" depart="6.00">
        <walk from="A0B0" to="B0C0"/>
    </person>
    <person id="p3" depart="9.00">
        <walk from="C2B2" to="C1B1"/>
    </person>
    <person id="p4" depart="12.00">
        <walk from="C0C1" to="A2A1"/>
    </person>
    <person id="p5" depart="15.00">
        <walk from="B1B2" to="A2B2"/>
    </person>
    <person id="p6" depart="18.00">
        <walk from="A1B1" to="A1A0"/>
    </person>
    <person id="p7" depart="21.00">
        <walk from="A2A1" to="C2B2"/>
    </person>
    <person id="p8" depart="24.00">
        <walk from="C1B1" to="C1B1"/>
    </person>
    <person id="p9" depart="27.00">
        <walk from="C1B1" to="A1B1"/>
    </person>
    <person id="p10" depart="30.00">
        <walk from="B0A0" to="B2B1"/>
    </person>
    <person id="p11" depart="33.00">
        <walk from="C0B0" to="C1C0"/>
    </person>
    <person id="p12" depart="36.00">
        <walk from="C1C2" to="A1A0"/>
    </person>
    <person id="p13" depart="39.00">
        <walk from="B2A2" to="B2C2"/>
    </person>
    <person id="p14" depart="42.00">
        <walk from="B1B2" to="A1B1"/>
    </person>
    <person id="p15" depart="45.00">
        <walk from="B1B0" to="A1A0"/>
    </person>
    <person id="p16" depart="48.00">
        <walk from="C2B2" to="C1C0"/>
    </person>
    <person id="p17" depart="51.00">
        <walk from="B1C1" to="B0A0"/>
    </person>
    <person id="p18" depart="54.00">
        <walk from="C1C2" to="B1C1"/>
    </person>
    <person id="p19" depart="57.00">
        <walk from="C1C2" to="C1C0"/>
    </person>
    <person id="p20" depart="60.00">
        <walk from="B1B2" to="B0C0"/>
    </person>
    <person id="p21" depart="63.00">
        <walk from="B2A2" to="B1A1"/>
    </person>
    <person id="p22" depart="66.00">
        <walk from="A1A2" to="B0A0"/>
    </person>
    <person id="p23" depart="69.00">
        <walk from="C1B1" to="A0B0"/>
    </person>
    <person id="p24" depart="72.00">
        <walk from="A0B0" to="B2B1"/>
    </person>
    <person id="p25" depart="75.00">
        <walk from="A2B2" to="B1B2"/>
    </person>
    <person id="p26" depart="78.00">
        <walk from="B1B0" to="B0B1"/>
    </person>
    <person id="p27" depart="81.00">
        <walk from="C2C1" to="A1B1"/>
    </person>
    <person id="p28" depart="84.00">
        <walk from="B0C0" to="A1B1"/>
    </person>
    <person id="p29" depart="87.00">
        <walk from="B2B1" to="A2B2"/>
    </person>
    <person id="p30" depart="90.00">
        <walk from="B0B1" to="C0B0"/>
    </person>
    <person id="p31" depart="93.00">
        <walk from="B0A0" to="B1C1"/>
    </person>
    <person id="p32" depart="96.00">
        <walk from="C1C2" to="A1A0"/>
    </person>
    <person id="p33" depart="99.00">
        <walk from="A0B0" to="A2A1"/>
    </person>
    <person id="p34" depart="102.00">
        <walk from="C0C1" to="B2A2"/>
    </person>
    <person id="p35" depart="105.00">
        <walk from="A2A1" to="B0A0"/>
    </person>
    <person id="p36" depart="108.00">
        <walk from="A1B1" to="B1B0"/>
    </person>
    <person id="p37" depart="111.00">
        <walk from="A0B0" to="B2C2"/>
    </person>
    <person id="p38" depart="114.00">
        <walk from="C1C2" to="C2B2"/>
    </person>
    <person id="p39" depart="117.00">
        <walk from="C0B0" to="C2C1"/>
    </person>
    <person id="p40" depart="120.00">
        <walk from="A0A1" to="A2B2"/>
    </person>
    <person id="p41" depart="123.00">
        <walk from="C2C1" to="C0C1"/>
    </person>
    <person id="p42" depart="126.00">
        <walk from="B0C0" to="C2B2"/>
    </person>
    <person id="p43" depart="129.00">
        <walk from="B2A2" to="C1B1"/>
    </person>
    <person id="p44" depart="132.00">
        <walk from="B0A0" to="A1B1"/>
    </person>
    <person id="p45" depart="135.00">
        <walk from="B1A1" to="A1A2"/>
    </person>
    <person id="p46" depart="138.00">
        <walk from="B0C0" to="C2C1"/>
    </person>
    <person id="p47" depart="141.00">
        <walk from="B0A0" to="A0A1"/>
    </person>
    <person id="p48" depart="144.00">
        <walk from="A0B0" to="A1B1"/>
    </person>
    <person id="p49" depart="147.00">
        <walk from="C0C1" to="B0B1"/>
    </person>
    <person id="p50" depart="150.00">
        <walk from="A2B2" to="A1A0"/>
    </person>
    <person id="p51" depart="153.00">
        <walk from="C2C1" to="B1A1"/>
    </person>
    <person id="p52" depart="156.00">
        <walk from="A1B1" to="A0B0"/>
    </person>
    <person id="p53" depart="159.00">
        <walk from="A0B0" to="A1B1"/>
    </person>
    <person id="p54" depart="162.00">
        <walk from="B2C2" to="A1A2"/>
    </person>
    <person id="p55" depart="165.00">
        <walk from="A0A1" to="B1B0"/>
    </person>
    <person id="p56" depart="168.00">
        <walk from="A2A1" to="C2C1"/>
    </person>
    <person id="p57" depart="171.00">
        <walk from="A1A0" to="B1B2"/>
    </person>
    <person id="p58" depart="174.00">
        <walk from="C0C1" to="B0C0"/>
    </person>
    <person id="p59" depart="177.00">
        <walk from="C2C1" to="B1B0"/>
    </person>
    <person id="p60" depart="180.00">
        <walk from="A2A1" to="B0C0"/>
    </person>
    <person id="p61" depart="183.00">
        <walk from="A0A1" to="B1A1"/>
    </person>
    <person id="p62" depart="186.00">
        <walk from="A2A1" to="C1C2"/>
    </person>
    <person id="p63" depart="189.00">
        <walk from="C1B1" to="B1B0"/>
    </person>
    <person id="p64" depart="192.00">
        <walk from="A0A1" to="A2B2"/>
    </person>
    <person id="p65" depart="195.00">
        <walk from="A2A1" to="A1B1"/>
    </person>
    <person id="p66" depart="198.00">
        <walk from="A2A1" to="C1C0"/>
    </person>
    <person id="p67" depart="201.00">
        <walk from="A1A2" to="A0B0"/>
    </person>
    <person id="p68" depart="204.00">
        <walk from="C2B2" to="B1C1"/>
    </person>
    <person id="p69" depart="207.00">
        <walk from="C2C1" to="B0C0"/>
    </person>
    <person id="p70" depart="210.00">
        <walk from="C1C2" to="B2B1"/>
    </person>
    <person id="p71" depart="213.00">
        <walk from="C0C1" to="C0B0"/>
    </person>
    <person id="p72" depart="216.00">
        <walk from="B1B0" to="A1A0"/>
    </person>
    <person id="p73" depart="219.00">
        <walk from="A2A1" to="C1C0"/>
    </person>
    <person id="p74" depart="222.00">
        <walk from="C1C2" to="C2B2"/>
    </person>
    <person id="p75" depart="225.00">
        <walk from="B0B1" to="B2B1"/>
    </person>
    <person id="p76" depart="228.00">
        <walk from="C1B1" to="B2B1"/>
    </person>
    <person id="p77" depart="231.00">
        <walk from="C1B1" to="B1B2"/>
    </person>
    <person id="p78" depart="234.00">
        <walk from="B2B1" to="B2C2"/>
    </person>
    <person id="p79" depart="237.00">
        <walk from="A2B2" to="C2B2"/>
    </person>
    <person id="p80" depart="240.00">
        <walk from="C2B2" to="A0B0"/>
    </person>
    <person id="p81" depart="243.00">
        <walk from="C2C1" to="C2C1"/>
    </person>
    <person id="p82" depart="246.00">
        <walk from="B2C2" to="A0B0"/>
    </person>
    <person id="p83" depart="249.00">
        <walk from="C1C2" to="A1A2"/>
    </person>
    <person id="p84" depart="252.00">
        <walk from="C2C1" to="B2C2"/>
    </person>
    <person id="p85" depart="255.00">
        <walk from="A0B0" to="A1B1"/>
    </person>
    <person id="p86" depart="258.00">
        <walk from="B2B1" to="B1C1"/>
    </person>
    <person id="p87" depart="261.00">
        <walk from="C0B0" to="C2B2"/>
    </person>
    <person id="p88" depart="264.00">
        <walk from="A2A1" to="A0A1"/>
    </person>
    <person id="p89" depart="267.00">
        <walk from="C2B2" to="A0A1"/>
    </person>
    <person id="p90" depart="270.00">
        <walk from="C1C2" to="A1A0"/>
    </person>
    <person id="p91" depart="273.00">
        <walk from="C1B1" to="C0C1"/>
    </person>
    <person id="p92" depart="276.00">
        <walk from="C1C2" to="B1C1"/>
    </person>
    <person id="p93" depart="279.00">
        <walk from="C1C2" to="A1B1"/>
    </person>
    <person id="p94" depart="282.00">
        <walk from="B2C2" to="B0A0"/>
    </person>
    <person id="p95" depart="285.00">
        <walk from="C1C2" to="C0C1"/>
    </person>
    <person id="p96" depart="288.00">
        <walk from="B1B0" to="B1B2"/>
    </person>
    <person id="p97" depart="291.00">
        <walk from="A0A1" to="A0A1"/>
    </person>
    <person id="p98" depart="294.00">
        <walk from="B2A2" to="B1B0"/>
    </person>
    <person id="p99" depart="297.00">
        <walk from="C1C0" to="B2A2"/>
    </person>
</routes>
