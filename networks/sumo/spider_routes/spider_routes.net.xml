<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="169.89,199.72" convBoundary="0.00,0.00,379.89,399.44" origBoundary="-169.89,-199.72,210.00,199.72" projParameter="!"/>

    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="5.93" length="9.09" shape="170.97,208.21 169.81,205.86 168.27,204.70 166.35,204.73 164.03,205.96"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="15.22" shape="170.97,208.21 169.50,204.72 167.50,201.46 165.02,198.54 162.15,196.07"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="13.89" length="17.18" shape="170.97,208.21 170.10,204.22 169.81,199.72 170.10,195.22 170.97,191.23"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="7.15" length="13.80" shape="170.97,208.21 170.98,204.96 172.59,201.68 175.22,199.14 178.29,198.12"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="5.93" length="9.10" shape="178.29,201.32 175.70,201.69 174.12,202.79 173.56,204.64 174.01,207.22"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="15.22" shape="178.29,201.32 174.53,201.63 170.80,202.54 167.26,203.99 164.03,205.96"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="13.89" length="17.18" shape="178.29,201.32 174.23,200.91 169.86,199.80 165.68,198.13 162.15,196.07"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="7.15" length="13.80" shape="178.29,201.32 175.22,200.30 172.59,197.76 170.98,194.48 170.97,191.23"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="5.93" length="9.09" shape="174.01,192.22 173.56,194.80 174.12,196.65 175.70,197.75 178.29,198.12"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="15.22" shape="174.01,192.22 173.14,195.90 172.85,199.72 173.14,203.54 174.01,207.22"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="13.89" length="17.18" shape="174.01,192.22 172.37,195.96 169.96,199.77 167.08,203.24 164.03,205.96"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="7.15" length="13.80" shape="174.01,192.22 172.09,194.83 168.86,196.55 165.24,197.06 162.15,196.07"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="5.93" length="9.10" shape="164.03,193.49 166.35,194.71 168.27,194.75 169.81,193.59 170.97,191.23"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="15.22" shape="164.03,193.49 167.26,195.45 170.80,196.90 174.53,197.81 178.29,198.12"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="13.89" length="17.18" shape="164.03,193.49 167.08,196.20 169.96,199.67 172.37,203.48 174.01,207.22"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="7.15" length="13.80" shape="164.03,193.49 165.92,196.12 166.55,199.72 165.92,203.32 164.03,205.96"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="5.93" length="9.10" shape="162.15,203.37 164.03,201.54 164.66,199.72 164.03,197.90 162.15,196.07"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="13.89" length="15.22" shape="162.15,203.37 165.02,200.90 167.50,197.98 169.51,194.72 170.97,191.23"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="13.89" length="17.18" shape="162.15,203.37 165.68,201.31 169.86,199.64 174.23,198.53 178.29,198.12"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="7.15" length="13.80" shape="162.15,203.37 165.24,202.38 168.86,202.89 172.09,204.61 174.01,207.22"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="10.58" length="13.31" shape="245.52,201.32 243.07,201.80 240.52,203.23 237.88,205.63 235.14,208.98"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="15.91" shape="245.52,201.32 229.61,201.32"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="11.67" length="16.32" shape="245.52,201.32 242.29,200.76 239.06,199.08 235.81,196.27 232.55,192.34"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="10.58" length="13.31" shape="235.14,190.46 237.88,193.81 240.52,196.21 243.07,197.64 245.52,198.12"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="10.71" length="19.95" shape="235.14,190.46 237.66,195.09 238.50,199.72 237.66,204.35 235.14,208.98"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="7.38" length="17.63" shape="235.14,190.46 237.75,195.21 237.70,198.61 234.99,200.64 229.61,201.32"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="5.57" length="9.38" shape="229.61,198.12 232.47,197.76 233.92,196.68 233.94,194.87 232.55,192.34"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="13.89" length="15.91" shape="229.61,198.12 245.52,198.12"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="7.38" length="17.63" shape="229.61,198.12 234.99,198.80 237.70,200.83 237.75,204.23 235.14,208.98"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="5.57" length="9.38" shape="232.55,207.10 233.94,204.57 233.92,202.76 232.47,201.68 229.61,201.32"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="9.61" length="15.90" shape="232.55,207.10 234.56,203.41 235.23,199.72 234.56,196.03 232.55,192.34"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="11.67" length="16.32" shape="232.55,207.10 235.81,203.17 239.06,200.36 242.29,198.68 245.52,198.12"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="10.58" length="13.31" shape="191.74,272.15 190.53,269.96 188.37,267.98 185.28,266.21 181.25,264.64"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="13.89" length="15.91" shape="191.74,272.15 186.82,257.02"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="11.67" length="16.32" shape="191.74,272.15 191.27,268.91 191.87,265.31 193.54,261.35 196.27,257.04"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="10.58" length="13.31" shape="198.86,258.92 196.52,262.56 195.06,265.81 194.48,268.68 194.78,271.16"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="10.71" length="19.95" shape="198.86,258.92 195.23,262.75 191.09,264.98 186.43,265.61 181.25,264.64"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="7.38" length="17.63" shape="198.86,258.92 195.15,262.88 191.90,263.88 189.13,261.92 186.82,257.02"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="5.57" length="9.38" shape="189.87,256.03 191.09,258.64 192.57,259.68 194.29,259.14 196.27,257.04"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="13.89" length="15.91" shape="189.87,256.03 194.78,271.16"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="7.38" length="17.63" shape="189.87,256.03 190.88,261.35 189.78,264.56 186.57,265.66 181.25,264.64"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="5.57" length="9.38" shape="182.24,261.60 185.07,262.14 186.78,261.56 187.36,259.85 186.82,257.02"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="9.61" length="15.90" shape="182.24,261.60 186.37,262.37 190.08,261.87 193.38,260.09 196.27,257.04"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="11.67" length="16.32" shape="182.24,261.60 186.98,263.48 190.65,265.71 193.25,268.26 194.78,271.16"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="10.58" length="13.31" shape="122.54,245.57 118.36,244.47 114.82,244.08 111.91,244.42 109.65,245.47"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="10.71" length="19.95" shape="122.54,245.57 117.78,243.31 114.38,240.06 112.34,235.82 111.66,230.59"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="7.38" length="17.63" shape="122.54,245.57 117.64,243.26 115.68,240.49 116.68,237.24 120.64,233.53"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="5.57" length="9.38" shape="122.52,236.12 120.41,238.10 119.88,239.82 120.92,241.30 123.53,242.53"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="13.89" length="15.91" shape="122.52,236.12 109.65,245.47"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="7.38" length="17.63" shape="122.52,236.12 117.77,238.73 114.37,238.68 112.34,235.97 111.66,230.59"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="5.57" length="9.38" shape="114.86,230.59 115.22,233.45 116.30,234.90 118.11,234.92 120.64,233.53"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="9.61" length="15.90" shape="114.86,230.59 115.40,234.75 117.03,238.13 119.74,240.72 123.53,242.53"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="11.67" length="16.32" shape="114.86,230.59 114.53,235.68 113.56,239.86 111.93,243.12 109.65,245.47"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="10.58" length="13.31" shape="107.76,242.88 109.47,241.06 110.69,238.40 111.42,234.91 111.66,230.59"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="13.89" length="15.91" shape="107.76,242.88 120.64,233.53"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="11.67" length="16.32" shape="107.76,242.88 110.71,241.44 114.31,240.90 118.59,241.26 123.53,242.53"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="10.58" length="13.31" shape="111.66,168.86 111.42,164.54 110.69,161.05 109.47,158.39 107.76,156.56"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="10.71" length="19.95" shape="111.66,168.86 112.34,163.63 114.38,159.39 117.78,156.14 122.54,153.88"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="7.38" length="17.63" shape="111.66,168.86 112.34,163.48 114.37,160.77 117.77,160.72 122.52,163.33"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="5.57" length="9.38" shape="120.64,165.92 118.11,164.53 116.30,164.55 115.22,166.00 114.86,168.86"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="13.89" length="15.91" shape="120.64,165.92 107.76,156.56"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="7.38" length="17.63" shape="120.64,165.92 116.68,162.21 115.68,158.96 117.64,156.19 122.54,153.88"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="5.57" length="9.38" shape="123.53,156.92 120.92,158.15 119.88,159.63 120.41,161.35 122.52,163.33"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="9.61" length="15.90" shape="123.53,156.92 119.74,158.73 117.03,161.32 115.40,164.69 114.86,168.86"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="11.67" length="16.32" shape="123.53,156.92 118.59,158.19 114.31,158.55 110.71,158.01 107.76,156.56"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="10.58" length="13.31" shape="109.65,153.98 111.91,155.03 114.82,155.37 118.36,154.98 122.54,153.88"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="13.89" length="15.91" shape="109.65,153.98 122.52,163.33"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="11.67" length="16.32" shape="109.65,153.98 111.93,156.33 113.56,159.59 114.53,163.77 114.86,168.86"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="5.57" length="9.38" shape="196.27,142.41 194.29,140.30 192.57,139.77 191.09,140.81 189.86,143.42"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="9.61" length="15.90" shape="196.27,142.41 193.38,139.36 190.08,137.58 186.37,137.08 182.24,137.85"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="11.67" length="16.32" shape="196.27,142.41 193.54,138.10 191.87,134.14 191.27,130.54 191.74,127.30"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="10.58" length="13.31" shape="194.78,128.29 194.48,130.77 195.06,133.64 196.52,136.89 198.86,140.53"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="13.89" length="15.91" shape="194.78,128.29 189.86,143.42"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="11.67" length="16.32" shape="194.78,128.29 193.25,131.19 190.65,133.74 186.98,135.97 182.24,137.85"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="10.58" length="13.31" shape="181.25,134.81 185.28,133.24 188.37,131.47 190.52,129.49 191.74,127.30"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="10.71" length="19.95" shape="181.25,134.81 186.43,133.84 191.09,134.47 195.23,136.70 198.86,140.53"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="7.38" length="17.63" shape="181.25,134.81 186.57,133.79 189.78,134.89 190.88,138.10 189.86,143.42"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="5.57" length="9.38" shape="186.82,142.43 187.36,139.60 186.78,137.89 185.07,137.31 182.24,137.85"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="13.89" length="15.91" shape="186.82,142.43 191.74,127.30"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="7.38" length="17.63" shape="186.82,142.43 189.13,137.53 191.90,135.57 195.15,136.57 198.86,140.53"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="10.58" length="13.31" shape="315.52,201.32 313.07,201.80 310.52,203.23 307.88,205.63 305.14,208.98"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="15.91" shape="315.52,201.32 299.61,201.32"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="11.67" length="16.32" shape="315.52,201.32 312.29,200.76 309.06,199.08 305.81,196.27 302.55,192.34"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="10.58" length="13.31" shape="305.14,190.46 307.88,193.81 310.52,196.21 313.07,197.64 315.52,198.12"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="10.71" length="19.95" shape="305.14,190.46 307.66,195.09 308.51,199.72 307.66,204.35 305.14,208.98"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="7.38" length="17.63" shape="305.14,190.46 307.75,195.21 307.70,198.61 304.99,200.64 299.61,201.32"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="5.57" length="9.38" shape="299.61,198.12 302.47,197.76 303.92,196.68 303.94,194.87 302.55,192.34"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="13.89" length="15.91" shape="299.61,198.12 315.52,198.12"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="7.38" length="17.63" shape="299.61,198.12 304.99,198.80 307.70,200.83 307.75,204.23 305.14,208.98"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="5.57" length="9.38" shape="302.55,207.10 303.94,204.57 303.92,202.76 302.47,201.68 299.61,201.32"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="9.61" length="15.90" shape="302.55,207.10 304.56,203.41 305.23,199.72 304.56,196.03 302.55,192.34"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="11.67" length="16.32" shape="302.55,207.10 305.81,203.17 309.06,200.36 312.29,198.68 315.52,198.12"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="10.58" length="13.32" shape="213.38,338.72 212.16,336.53 210.01,334.55 206.92,332.78 202.89,331.21"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="13.89" length="15.91" shape="213.38,338.72 208.46,323.59"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="11.67" length="16.32" shape="213.38,338.72 212.91,335.48 213.51,331.88 215.18,327.92 217.91,323.61"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="10.58" length="13.31" shape="220.50,325.49 218.16,329.13 216.70,332.38 216.12,335.25 216.42,337.73"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="10.71" length="19.95" shape="220.50,325.49 216.87,329.32 212.73,331.55 208.07,332.18 202.89,331.21"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="7.38" length="17.63" shape="220.50,325.49 216.79,329.45 213.54,330.45 210.77,328.49 208.46,323.59"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="5.57" length="9.38" shape="211.50,322.60 212.73,325.21 214.21,326.25 215.93,325.72 217.91,323.61"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="13.89" length="15.91" shape="211.50,322.60 216.42,337.73"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="7.38" length="17.63" shape="211.50,322.60 212.52,327.92 211.42,331.13 208.21,332.23 202.89,331.21"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="5.57" length="9.38" shape="203.88,328.17 206.71,328.71 208.42,328.13 209.00,326.42 208.46,323.59"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="9.61" length="15.90" shape="203.88,328.17 208.01,328.94 211.72,328.44 215.02,326.66 217.91,323.61"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="11.67" length="16.32" shape="203.88,328.17 208.62,330.05 212.29,332.28 214.89,334.83 216.42,337.73"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="10.58" length="13.31" shape="65.91,286.71 61.73,285.61 58.19,285.22 55.28,285.56 53.02,286.61"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="10.71" length="19.95" shape="65.91,286.71 61.15,284.45 57.75,281.20 55.71,276.96 55.03,271.73"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="7.38" length="17.63" shape="65.91,286.71 61.01,284.40 59.05,281.63 60.05,278.38 64.01,274.67"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="5.57" length="9.38" shape="65.89,277.26 63.78,279.24 63.25,280.96 64.29,282.44 66.90,283.67"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="13.89" length="15.91" shape="65.89,277.26 53.02,286.61"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="7.38" length="17.63" shape="65.89,277.26 61.14,279.87 57.74,279.82 55.71,277.11 55.03,271.73"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="5.57" length="9.38" shape="58.23,271.73 58.59,274.59 59.67,276.04 61.48,276.06 64.01,274.67"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="9.61" length="15.90" shape="58.23,271.73 58.77,275.90 60.40,279.27 63.11,281.86 66.90,283.67"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="11.67" length="16.32" shape="58.23,271.73 57.90,276.82 56.93,281.00 55.30,284.26 53.02,286.61"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="10.58" length="13.31" shape="51.13,284.03 52.84,282.20 54.06,279.54 54.79,276.05 55.03,271.73"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="13.89" length="15.91" shape="51.13,284.03 64.01,274.67"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="11.67" length="16.32" shape="51.13,284.03 54.08,282.58 57.68,282.04 61.96,282.40 66.90,283.67"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="10.58" length="13.31" shape="55.03,127.71 54.79,123.39 54.06,119.90 52.84,117.24 51.13,115.42"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="10.71" length="19.95" shape="55.03,127.71 55.71,122.48 57.75,118.24 61.15,114.99 65.91,112.73"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="7.38" length="17.63" shape="55.03,127.71 55.71,122.33 57.74,119.62 61.14,119.57 65.89,122.18"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="5.57" length="9.38" shape="64.01,124.77 61.48,123.38 59.67,123.40 58.59,124.85 58.23,127.71"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="13.89" length="15.91" shape="64.01,124.77 51.13,115.42"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="7.38" length="17.63" shape="64.01,124.77 60.05,121.06 59.05,117.81 61.01,115.04 65.91,112.73"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="5.57" length="9.38" shape="66.90,115.78 64.29,117.00 63.25,118.48 63.78,120.20 65.89,122.18"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="9.61" length="15.90" shape="66.90,115.78 63.11,117.58 60.40,120.17 58.77,123.55 58.23,127.71"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="11.67" length="16.32" shape="66.90,115.78 61.96,117.04 57.68,117.40 54.08,116.86 51.13,115.42"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="10.58" length="13.31" shape="53.02,112.83 55.28,113.88 58.19,114.22 61.73,113.83 65.91,112.73"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="13.89" length="15.91" shape="53.02,112.83 65.89,122.18"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="11.67" length="16.32" shape="53.02,112.83 55.30,115.18 56.93,118.44 57.90,122.62 58.23,127.71"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="5.57" length="9.38" shape="217.91,75.83 215.93,73.72 214.21,73.19 212.73,74.23 211.50,76.84"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="9.61" length="15.90" shape="217.91,75.83 215.02,72.78 211.72,71.00 208.01,70.50 203.88,71.27"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="11.67" length="16.32" shape="217.91,75.83 215.18,71.52 213.51,67.56 212.91,63.96 213.38,60.72"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="10.58" length="13.31" shape="216.42,61.71 216.12,64.19 216.70,67.06 218.16,70.31 220.50,73.95"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="13.89" length="15.91" shape="216.42,61.71 211.50,76.84"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="11.67" length="16.32" shape="216.42,61.71 214.89,64.61 212.29,67.16 208.62,69.39 203.88,71.27"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="10.58" length="13.31" shape="202.89,68.23 206.92,66.66 210.01,64.89 212.16,62.91 213.38,60.72"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="10.71" length="19.95" shape="202.89,68.23 208.07,67.26 212.73,67.89 216.87,70.12 220.50,73.95"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="7.38" length="17.63" shape="202.89,68.23 208.21,67.21 211.42,68.31 212.52,71.52 211.50,76.84"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="5.57" length="9.38" shape="208.46,75.85 209.00,73.02 208.42,71.31 206.71,70.73 203.88,71.27"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" speed="13.89" length="15.91" shape="208.46,75.85 213.38,60.72"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="7.38" length="17.63" shape="208.46,75.85 210.77,70.95 213.54,68.99 216.79,69.99 220.50,73.95"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="10.71" length="19.95" shape="375.14,190.46 377.66,195.09 378.50,199.72 377.66,204.35 375.14,208.98"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="7.38" length="17.63" shape="375.14,190.46 377.75,195.21 377.70,198.61 374.99,200.64 369.61,201.32"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="5.57" length="9.38" shape="369.61,198.12 372.47,197.76 373.92,196.68 373.94,194.87 372.55,192.34"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="7.38" length="17.63" shape="369.61,198.12 374.99,198.80 377.70,200.83 377.75,204.23 375.14,208.98"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="5.57" length="9.38" shape="372.55,207.10 373.94,204.57 373.92,202.76 372.47,201.68 369.61,201.32"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="9.61" length="15.90" shape="372.55,207.10 374.56,203.41 375.23,199.72 374.56,196.03 372.55,192.34"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="10.71" length="19.95" shape="242.13,392.06 238.50,395.89 234.36,398.12 229.70,398.75 224.52,397.79"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="7.38" length="17.63" shape="242.13,392.06 238.42,396.02 235.17,397.02 232.40,395.06 230.09,390.16"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="5.57" length="9.38" shape="233.13,389.17 234.36,391.78 235.84,392.82 237.56,392.29 239.54,390.18"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="7.38" length="17.63" shape="233.13,389.17 234.15,394.49 233.05,397.70 229.84,398.80 224.52,397.79"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="5.57" length="9.38" shape="225.51,394.74 228.34,395.28 230.05,394.70 230.63,392.99 230.09,390.16"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="9.61" length="15.90" shape="225.51,394.74 229.64,395.51 233.35,395.01 236.65,393.23 239.54,390.18"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="10.71" length="19.95" shape="9.28,327.86 4.52,325.60 1.12,322.35 -0.92,318.11 -1.60,312.88"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="7.38" length="17.63" shape="9.28,327.86 4.38,325.55 2.42,322.78 3.42,319.53 7.38,315.82"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="5.57" length="9.38" shape="9.26,318.41 7.15,320.39 6.62,322.11 7.66,323.59 10.27,324.81"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="7.38" length="17.63" shape="9.26,318.41 4.51,321.02 1.11,320.97 -0.92,318.26 -1.60,312.88"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="5.57" length="9.38" shape="1.60,312.88 1.96,315.74 3.04,317.19 4.85,317.21 7.38,315.82"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="9.61" length="15.90" shape="1.60,312.88 2.14,317.04 3.77,320.42 6.48,323.01 10.27,324.81"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="10.71" length="19.95" shape="-1.60,86.57 -0.92,81.34 1.12,77.10 4.52,73.85 9.28,71.59"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="7.38" length="17.63" shape="-1.60,86.57 -0.92,81.19 1.11,78.48 4.51,78.43 9.26,81.04"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="5.57" length="9.38" shape="7.38,83.63 4.85,82.24 3.04,82.26 1.96,83.71 1.60,86.57"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="7.38" length="17.63" shape="7.38,83.63 3.42,79.92 2.42,76.67 4.38,73.90 9.28,71.59"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="5.57" length="9.38" shape="10.27,74.63 7.66,75.86 6.62,77.34 7.15,79.06 9.26,81.04"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="9.61" length="15.90" shape="10.27,74.63 6.48,76.44 3.77,79.03 2.14,82.40 1.60,86.57"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="5.57" length="9.38" shape="239.54,9.26 237.56,7.15 235.84,6.62 234.36,7.66 233.13,10.27"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="9.61" length="15.90" shape="239.54,9.26 236.65,6.21 233.35,4.43 229.64,3.93 225.51,4.70"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" speed="10.71" length="19.95" shape="224.52,1.66 229.70,0.69 234.36,1.32 238.50,3.55 242.13,7.38"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="7.38" length="17.63" shape="224.52,1.66 229.84,0.64 233.05,1.74 234.15,4.95 233.13,10.27"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="5.57" length="9.38" shape="230.09,9.28 230.63,6.45 230.05,4.74 228.34,4.16 225.51,4.70"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="7.38" length="17.63" shape="230.09,9.28 232.40,4.38 235.17,2.42 238.42,3.42 242.13,7.38"/>
    </edge>

    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="51.31" shape="178.29,198.12 229.61,198.12"/>
    </edge>
    <edge id="A1B2" from="A1" to="B2" priority="-1">
        <lane id="A1B2_0" index="0" speed="13.89" length="51.32" shape="174.01,207.22 189.87,256.03"/>
    </edge>
    <edge id="A1B3" from="A1" to="B3" priority="-1">
        <lane id="A1B3_0" index="0" speed="13.89" length="51.32" shape="164.03,205.96 122.52,236.12"/>
    </edge>
    <edge id="A1B4" from="A1" to="B4" priority="-1">
        <lane id="A1B4_0" index="0" speed="13.89" length="51.31" shape="162.15,196.07 120.64,165.92"/>
    </edge>
    <edge id="A1B5" from="A1" to="B5" priority="-1">
        <lane id="A1B5_0" index="0" speed="13.89" length="51.31" shape="170.97,191.23 186.82,142.43"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="51.31" shape="229.61,201.32 178.29,201.32"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="61.73" shape="235.14,208.98 198.86,258.92"/>
    </edge>
    <edge id="B1B5" from="B1" to="B5" priority="-1">
        <lane id="B1B5_0" index="0" speed="13.89" length="61.73" shape="232.55,192.34 196.27,142.41"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="54.09" shape="245.52,198.12 299.61,198.12"/>
    </edge>
    <edge id="B2A1" from="B2" to="A1" priority="-1">
        <lane id="B2A1_0" index="0" speed="13.89" length="51.32" shape="186.82,257.02 170.97,208.21"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="61.73" shape="196.27,257.04 232.55,207.10"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="13.89" length="61.73" shape="181.25,264.64 122.54,245.57"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="54.09" shape="194.78,271.16 211.50,322.60"/>
    </edge>
    <edge id="B3A1" from="B3" to="A1" priority="-1">
        <lane id="B3A1_0" index="0" speed="13.89" length="51.32" shape="120.64,233.53 162.15,203.37"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="13.89" length="61.73" shape="123.53,242.53 182.24,261.60"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="13.89" length="61.73" shape="111.66,230.59 111.66,168.86"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="13.89" length="54.08" shape="109.65,245.47 65.89,277.26"/>
    </edge>
    <edge id="B4A1" from="B4" to="A1" priority="-1">
        <lane id="B4A1_0" index="0" speed="13.89" length="51.31" shape="122.52,163.33 164.03,193.49"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="13.89" length="61.73" shape="114.86,168.86 114.86,230.59"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="13.89" length="61.73" shape="122.54,153.88 181.25,134.81"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="13.89" length="54.09" shape="107.76,156.56 64.01,124.77"/>
    </edge>
    <edge id="B5A1" from="B5" to="A1" priority="-1">
        <lane id="B5A1_0" index="0" speed="13.89" length="51.31" shape="189.86,143.42 174.01,192.22"/>
    </edge>
    <edge id="B5B1" from="B5" to="B1" priority="-1">
        <lane id="B5B1_0" index="0" speed="13.89" length="61.73" shape="198.86,140.53 235.14,190.46"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="13.89" length="61.73" shape="182.24,137.85 123.53,156.92"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="13.89" length="54.10" shape="191.74,127.30 208.46,75.85"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="54.09" shape="299.61,201.32 245.52,201.32"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="144.02" shape="305.14,208.98 220.50,325.49"/>
    </edge>
    <edge id="C1C5" from="C1" to="C5" priority="-1">
        <lane id="C1C5_0" index="0" speed="13.89" length="144.02" shape="302.55,192.34 217.91,75.83"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="54.09" shape="315.52,198.12 369.61,198.12"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="54.09" shape="208.46,323.59 191.74,272.15"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="144.02" shape="217.91,323.61 302.55,207.10"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="13.89" length="144.02" shape="202.89,331.21 65.91,286.71"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="13.89" length="54.08" shape="216.42,337.73 233.13,389.17"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="13.89" length="54.08" shape="64.01,274.67 107.76,242.88"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="13.89" length="144.02" shape="66.90,283.67 203.88,328.17"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="13.89" length="144.02" shape="55.03,271.73 55.03,127.71"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="13.89" length="54.09" shape="53.02,286.61 9.26,318.41"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="13.89" length="54.09" shape="65.89,122.18 109.65,153.98"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="13.89" length="144.02" shape="58.23,127.71 58.23,271.73"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="13.89" length="144.02" shape="65.91,112.73 202.89,68.23"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="13.89" length="54.08" shape="51.13,115.42 7.38,83.63"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="13.89" length="54.10" shape="211.50,76.84 194.78,128.29"/>
    </edge>
    <edge id="C5C1" from="C5" to="C1" priority="-1">
        <lane id="C5C1_0" index="0" speed="13.89" length="144.02" shape="220.50,73.95 305.14,190.46"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="13.89" length="144.02" shape="203.88,71.27 66.90,115.78"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="13.89" length="54.08" shape="213.38,60.72 230.09,9.28"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="54.09" shape="369.61,201.32 315.52,201.32"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="13.89" length="226.30" shape="375.14,208.98 242.13,392.06"/>
    </edge>
    <edge id="D1D5" from="D1" to="D5" priority="-1">
        <lane id="D1D5_0" index="0" speed="13.89" length="226.30" shape="372.55,192.34 239.54,9.26"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="13.89" length="54.08" shape="230.09,390.16 213.38,338.72"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="13.89" length="226.30" shape="239.54,390.18 372.55,207.10"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="13.89" length="226.31" shape="224.52,397.79 9.28,327.86"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="13.89" length="54.09" shape="7.38,315.82 51.13,284.03"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="13.89" length="226.31" shape="10.27,324.81 225.51,394.74"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="13.89" length="226.31" shape="-1.60,312.88 -1.60,86.57"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="13.89" length="54.08" shape="9.26,81.04 53.02,112.83"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="13.89" length="226.31" shape="1.60,86.57 1.60,312.88"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="13.89" length="226.31" shape="9.28,71.59 224.52,1.66"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="13.89" length="54.08" shape="233.13,10.27 216.42,61.71"/>
    </edge>
    <edge id="D5D1" from="D5" to="D1" priority="-1">
        <lane id="D5D1_0" index="0" speed="13.89" length="226.30" shape="242.13,7.38 375.14,190.46"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="13.89" length="226.31" shape="225.51,4.70 10.27,74.63"/>
    </edge>

    <junction id="A1" type="unregulated" x="169.89" y="199.72" incLanes="B2A1_0 B1A1_0 B5A1_0 B4A1_0 B3A1_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_14_0 :A1_15_0 :A1_16_0 :A1_17_0 :A1_18_0 :A1_19_0" shape="169.44,208.70 175.53,206.72 175.29,204.61 175.60,203.87 176.21,203.34 177.11,203.03 178.29,202.92 178.29,196.52 176.21,196.10 175.60,195.57 175.29,194.83 175.26,193.88 175.53,192.72 169.44,190.74 168.40,192.59 167.71,193.00 166.91,193.07 165.99,192.80 164.97,192.19 161.21,197.37 162.65,198.94 162.83,199.72 162.65,200.50 162.11,201.29 161.21,202.07 164.97,207.25 166.91,206.37 167.71,206.44 168.40,206.85 168.98,207.61"/>
    <junction id="B1" type="right_before_left" x="239.89" y="199.72" incLanes="C1B1_0 B5B1_0 A1B1_0 B2B1_0" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0" shape="245.52,202.92 245.52,196.52 242.73,195.74 241.25,194.77 239.70,193.41 238.10,191.66 236.44,189.52 231.26,193.28 232.12,195.08 232.02,195.71 231.57,196.16 230.77,196.43 229.61,196.52 229.61,202.92 231.57,203.28 232.02,203.73 232.12,204.36 231.87,205.17 231.26,206.16 236.44,209.92 238.10,207.78 239.71,206.03 241.25,204.67 242.73,203.70 244.16,203.11">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B2" type="right_before_left" x="191.52" y="266.30" incLanes="C2B2_0 B1B2_0 A1B2_0 B3B2_0" intLanes=":B2_0_0 :B2_1_0 :B2_2_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0" shape="190.22,272.64 196.30,270.67 196.18,267.77 196.65,266.06 197.46,264.17 198.63,262.11 200.15,259.86 194.97,256.10 193.53,257.48 192.90,257.58 192.33,257.29 191.83,256.61 191.39,255.53 185.30,257.51 185.56,259.49 185.28,260.06 184.71,260.34 183.86,260.35 182.73,260.08 180.75,266.17 183.30,267.09 185.46,268.07 187.23,269.12 188.62,270.23 189.61,271.41">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B3" type="right_before_left" x="113.26" y="240.87" incLanes="B2B3_0 A1B3_0 B4B3_0 C3B3_0" intLanes=":B3_0_0 :B3_1_0 :B3_2_0 :B3_3_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0" shape="122.05,247.09 124.03,241.00 122.27,240.06 121.98,239.49 122.08,238.86 122.57,238.17 123.46,237.42 119.70,232.24 117.90,233.10 117.27,233.00 116.82,232.55 116.55,231.75 116.46,230.59 110.06,230.59 109.97,233.30 109.70,235.66 109.25,237.66 108.62,239.32 107.81,240.63 106.82,241.59 110.59,246.77 113.30,245.76 115.07,245.67 117.12,245.87 119.44,246.34">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B4" type="right_before_left" x="113.26" y="158.58" incLanes="B3B4_0 A1B4_0 B5B4_0 C4B4_0" intLanes=":B4_0_0 :B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0 :B4_8_0 :B4_9_0 :B4_10_0 :B4_11_0" shape="110.06,168.86 116.46,168.86 116.82,166.90 117.27,166.45 117.90,166.35 118.71,166.60 119.70,167.21 123.46,162.03 122.08,160.59 121.98,159.96 122.27,159.39 122.95,158.89 124.03,158.45 122.05,152.36 119.44,153.11 117.12,153.58 115.07,153.78 113.30,153.69 111.80,153.33 110.59,152.68 106.82,157.86 108.62,160.13 109.25,161.78 109.70,163.79 109.97,166.15">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="B5" type="right_before_left" x="191.52" y="133.15" incLanes="B1B5_0 C5B5_0 B4B5_0 A1B5_0" intLanes=":B5_0_0 :B5_1_0 :B5_2_0 :B5_3_0 :B5_4_0 :B5_5_0 :B5_6_0 :B5_7_0 :B5_8_0 :B5_9_0 :B5_10_0 :B5_11_0" shape="194.97,143.35 200.15,139.59 198.63,137.34 197.46,135.28 196.65,133.39 196.18,131.68 196.07,130.14 196.30,128.78 190.22,126.81 188.62,129.22 187.23,130.33 185.46,131.38 183.30,132.36 180.75,133.28 182.73,139.37 184.71,139.11 185.28,139.39 185.56,139.96 185.57,140.81 185.30,141.94 191.39,143.92 192.33,142.16 192.90,141.87 193.53,141.97 194.22,142.46">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C1" type="right_before_left" x="309.89" y="199.72" incLanes="D1C1_0 C5C1_0 B1C1_0 C2C1_0" intLanes=":C1_0_0 :C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0" shape="315.52,202.92 315.52,196.52 312.73,195.74 311.25,194.77 309.71,193.41 308.10,191.66 306.44,189.52 301.26,193.28 302.12,195.08 302.02,195.71 301.57,196.16 300.77,196.43 299.61,196.52 299.61,202.92 301.57,203.28 302.02,203.73 302.12,204.36 301.87,205.17 301.26,206.16 306.44,209.92 308.10,207.78 309.71,206.03 311.25,204.67 312.73,203.70 314.16,203.11">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C2" type="right_before_left" x="213.16" y="332.87" incLanes="D2C2_0 C1C2_0 B2C2_0 C3C2_0" intLanes=":C2_0_0 :C2_1_0 :C2_2_0 :C2_3_0 :C2_4_0 :C2_5_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_11_0" shape="211.86,339.21 217.94,337.24 217.82,334.35 218.29,332.63 219.10,330.74 220.27,328.68 221.79,326.43 216.61,322.67 215.17,324.05 214.54,324.15 213.97,323.86 213.47,323.18 213.02,322.10 206.94,324.08 207.20,326.06 206.91,326.63 206.35,326.91 205.50,326.92 204.37,326.65 202.39,332.74 204.94,333.66 207.10,334.64 208.87,335.69 210.26,336.80 211.25,337.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C3" type="right_before_left" x="56.63" y="282.01" incLanes="C2C3_0 B3C3_0 C4C3_0 D3C3_0" intLanes=":C3_0_0 :C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_7_0 :C3_8_0 :C3_9_0 :C3_10_0 :C3_11_0" shape="65.42,288.23 67.40,282.14 65.64,281.20 65.35,280.63 65.45,280.00 65.95,279.31 66.83,278.56 63.07,273.38 61.27,274.24 60.64,274.14 60.19,273.69 59.92,272.89 59.83,271.73 53.43,271.73 53.34,274.44 53.07,276.80 52.62,278.81 51.99,280.46 51.18,281.77 50.19,282.73 53.96,287.91 56.67,286.90 58.44,286.81 60.49,287.01 62.82,287.48">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C4" type="right_before_left" x="56.63" y="117.43" incLanes="C3C4_0 B4C4_0 C5C4_0 D4C4_0" intLanes=":C4_0_0 :C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_5_0 :C4_6_0 :C4_7_0 :C4_8_0 :C4_9_0 :C4_10_0 :C4_11_0" shape="53.43,127.71 59.83,127.71 60.19,125.75 60.64,125.30 61.27,125.20 62.08,125.45 63.07,126.06 66.83,120.88 65.45,119.44 65.35,118.81 65.64,118.24 66.32,117.74 67.40,117.30 65.42,111.21 62.81,111.96 60.49,112.43 58.44,112.63 56.67,112.54 55.17,112.18 53.96,111.53 50.19,116.71 51.99,118.98 52.62,120.64 53.07,122.64 53.34,125.00">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110011000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="C5" type="right_before_left" x="213.16" y="66.57" incLanes="C1C5_0 D5C5_0 C4C5_0 B5C5_0" intLanes=":C5_0_0 :C5_1_0 :C5_2_0 :C5_3_0 :C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_8_0 :C5_9_0 :C5_10_0 :C5_11_0" shape="216.61,76.77 221.79,73.01 220.27,70.76 219.10,68.70 218.29,66.81 217.82,65.10 217.71,63.56 217.94,62.20 211.86,60.23 210.26,62.64 208.87,63.75 207.10,64.80 204.94,65.78 202.39,66.70 204.37,72.79 206.35,72.53 206.92,72.81 207.20,73.38 207.21,74.23 206.94,75.36 213.03,77.34 213.97,75.58 214.54,75.29 215.17,75.39 215.86,75.88">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111000000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000111000000" foes="000111100110" cont="0"/>
        <request index="11" response="000110111000" foes="000110111110" cont="0"/>
    </junction>
    <junction id="D1" type="right_before_left" x="379.89" y="199.72" incLanes="D5D1_0 C1D1_0 D2D1_0" intLanes=":D1_0_0 :D1_1_0 :D1_2_0 :D1_3_0 :D1_4_0 :D1_5_0" shape="376.44,189.52 371.26,193.28 372.12,195.08 372.02,195.71 371.57,196.16 370.77,196.43 369.61,196.52 369.61,202.92 371.57,203.28 372.02,203.73 372.12,204.36 371.87,205.17 371.26,206.16 376.44,209.92 378.49,206.52 379.73,203.12 380.14,199.72 379.73,196.32 378.49,192.92">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="D2" type="right_before_left" x="234.79" y="399.44" incLanes="D1D2_0 C2D2_0 D3D2_0" intLanes=":D2_0_0 :D2_1_0 :D2_2_0 :D2_3_0 :D2_4_0 :D2_5_0" shape="243.42,393.00 238.24,389.24 236.80,390.62 236.17,390.72 235.60,390.43 235.10,389.75 234.66,388.67 228.57,390.65 228.83,392.63 228.55,393.20 227.98,393.48 227.13,393.49 226.00,393.22 224.02,399.31 227.89,400.21 231.51,400.34 234.87,399.68 237.97,398.24 240.82,396.01">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="D3" type="right_before_left" x="0.00" y="323.16" incLanes="D2D3_0 C3D3_0 D4D3_0" intLanes=":D3_0_0 :D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_5_0" shape="8.79,329.38 10.77,323.29 9.01,322.35 8.72,321.78 8.82,321.15 9.31,320.46 10.20,319.71 6.44,314.53 4.64,315.39 4.01,315.29 3.56,314.84 3.29,314.04 3.20,312.88 -3.20,312.88 -2.87,316.84 -1.87,320.32 -0.20,323.31 2.13,325.82 5.13,327.84">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="D4" type="right_before_left" x="0.00" y="76.29" incLanes="D3D4_0 C4D4_0 D5D4_0" intLanes=":D4_0_0 :D4_1_0 :D4_2_0 :D4_3_0 :D4_4_0 :D4_5_0" shape="-3.20,86.57 3.20,86.57 3.56,84.61 4.01,84.16 4.64,84.06 5.45,84.31 6.44,84.92 10.20,79.74 8.82,78.30 8.72,77.67 9.01,77.10 9.69,76.60 10.77,76.16 8.79,70.07 5.13,71.61 2.13,73.63 -0.20,76.14 -1.87,79.13 -2.87,82.61">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>
    <junction id="D5" type="right_before_left" x="234.79" y="0.00" incLanes="D1D5_0 D4D5_0 C5D5_0" intLanes=":D5_0_0 :D5_1_0 :D5_2_0 :D5_3_0 :D5_4_0 :D5_5_0" shape="238.24,10.20 243.42,6.44 240.82,3.43 237.97,1.20 234.87,-0.24 231.51,-0.90 227.89,-0.77 224.02,0.13 226.00,6.22 227.98,5.96 228.55,6.24 228.83,6.81 228.84,7.66 228.57,8.79 234.66,10.77 235.60,9.01 236.17,8.72 236.80,8.82 237.49,9.31">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="0"/>
    </junction>

    <connection from="A1B1" to="B1B5" fromLane="0" toLane="0" via=":B1_6_0" dir="r" state="M"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_7_0" dir="s" state="="/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_8_0" dir="l" state="="/>
    <connection from="A1B2" to="B2B1" fromLane="0" toLane="0" via=":B2_6_0" dir="r" state="M"/>
    <connection from="A1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_7_0" dir="s" state="="/>
    <connection from="A1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_8_0" dir="l" state="="/>
    <connection from="A1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_3_0" dir="r" state="M"/>
    <connection from="A1B3" to="B3C3" fromLane="0" toLane="0" via=":B3_4_0" dir="s" state="="/>
    <connection from="A1B3" to="B3B4" fromLane="0" toLane="0" via=":B3_5_0" dir="l" state="="/>
    <connection from="A1B4" to="B4B3" fromLane="0" toLane="0" via=":B4_3_0" dir="r" state="M"/>
    <connection from="A1B4" to="B4C4" fromLane="0" toLane="0" via=":B4_4_0" dir="s" state="="/>
    <connection from="A1B4" to="B4B5" fromLane="0" toLane="0" via=":B4_5_0" dir="l" state="="/>
    <connection from="A1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_9_0" dir="r" state="M"/>
    <connection from="A1B5" to="B5C5" fromLane="0" toLane="0" via=":B5_10_0" dir="s" state="="/>
    <connection from="A1B5" to="B5B1" fromLane="0" toLane="0" via=":B5_11_0" dir="l" state="="/>
    <connection from="B1A1" to="A1B2" fromLane="0" toLane="0" via=":A1_4_0" dir="r" state="M"/>
    <connection from="B1A1" to="A1B3" fromLane="0" toLane="0" via=":A1_5_0" dir="R" state="M"/>
    <connection from="B1A1" to="A1B4" fromLane="0" toLane="0" via=":A1_6_0" dir="s" state="M"/>
    <connection from="B1A1" to="A1B5" fromLane="0" toLane="0" via=":A1_7_0" dir="l" state="M"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_4_0" dir="L" state="="/>
    <connection from="B1B2" to="B2A1" fromLane="0" toLane="0" via=":B2_5_0" dir="l" state="="/>
    <connection from="B1B5" to="B5A1" fromLane="0" toLane="0" via=":B5_0_0" dir="r" state="M"/>
    <connection from="B1B5" to="B5B4" fromLane="0" toLane="0" via=":B5_1_0" dir="R" state="="/>
    <connection from="B1B5" to="B5C5" fromLane="0" toLane="0" via=":B5_2_0" dir="l" state="="/>
    <connection from="B1C1" to="C1C5" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="M"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_7_0" dir="s" state="="/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_8_0" dir="l" state="="/>
    <connection from="B2A1" to="A1B3" fromLane="0" toLane="0" via=":A1_0_0" dir="r" state="M"/>
    <connection from="B2A1" to="A1B4" fromLane="0" toLane="0" via=":A1_1_0" dir="R" state="M"/>
    <connection from="B2A1" to="A1B5" fromLane="0" toLane="0" via=":A1_2_0" dir="s" state="M"/>
    <connection from="B2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_3_0" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_9_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B5" fromLane="0" toLane="0" via=":B1_10_0" dir="R" state="="/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_11_0" dir="l" state="="/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_1_0" dir="L" state="="/>
    <connection from="B2B3" to="B3A1" fromLane="0" toLane="0" via=":B3_2_0" dir="l" state="="/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_6_0" dir="r" state="M"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_7_0" dir="s" state="="/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_8_0" dir="l" state="="/>
    <connection from="B3A1" to="A1B4" fromLane="0" toLane="0" via=":A1_16_0" dir="r" state="M"/>
    <connection from="B3A1" to="A1B5" fromLane="0" toLane="0" via=":A1_17_0" dir="R" state="M"/>
    <connection from="B3A1" to="A1B1" fromLane="0" toLane="0" via=":A1_18_0" dir="s" state="M"/>
    <connection from="B3A1" to="A1B2" fromLane="0" toLane="0" via=":A1_19_0" dir="l" state="M"/>
    <connection from="B3B2" to="B2A1" fromLane="0" toLane="0" via=":B2_9_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_10_0" dir="R" state="="/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_11_0" dir="l" state="="/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="M"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_1_0" dir="L" state="="/>
    <connection from="B3B4" to="B4A1" fromLane="0" toLane="0" via=":B4_2_0" dir="l" state="="/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_3_0" dir="r" state="M"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_4_0" dir="s" state="="/>
    <connection from="B3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_5_0" dir="l" state="="/>
    <connection from="B4A1" to="A1B5" fromLane="0" toLane="0" via=":A1_12_0" dir="r" state="M"/>
    <connection from="B4A1" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" dir="R" state="M"/>
    <connection from="B4A1" to="A1B2" fromLane="0" toLane="0" via=":A1_14_0" dir="s" state="M"/>
    <connection from="B4A1" to="A1B3" fromLane="0" toLane="0" via=":A1_15_0" dir="l" state="M"/>
    <connection from="B4B3" to="B3A1" fromLane="0" toLane="0" via=":B3_6_0" dir="r" state="M"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_7_0" dir="R" state="="/>
    <connection from="B4B3" to="B3C3" fromLane="0" toLane="0" via=":B3_8_0" dir="l" state="="/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_6_0" dir="r" state="M"/>
    <connection from="B4B5" to="B5B1" fromLane="0" toLane="0" via=":B5_7_0" dir="L" state="="/>
    <connection from="B4B5" to="B5A1" fromLane="0" toLane="0" via=":B5_8_0" dir="l" state="="/>
    <connection from="B4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_3_0" dir="r" state="M"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_4_0" dir="s" state="="/>
    <connection from="B4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_5_0" dir="l" state="="/>
    <connection from="B5A1" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" dir="r" state="M"/>
    <connection from="B5A1" to="A1B2" fromLane="0" toLane="0" via=":A1_9_0" dir="R" state="M"/>
    <connection from="B5A1" to="A1B3" fromLane="0" toLane="0" via=":A1_10_0" dir="s" state="M"/>
    <connection from="B5A1" to="A1B4" fromLane="0" toLane="0" via=":A1_11_0" dir="l" state="M"/>
    <connection from="B5B1" to="B1C1" fromLane="0" toLane="0" via=":B1_3_0" dir="r" state="M"/>
    <connection from="B5B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" dir="L" state="="/>
    <connection from="B5B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="l" state="="/>
    <connection from="B5B4" to="B4A1" fromLane="0" toLane="0" via=":B4_6_0" dir="r" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_7_0" dir="R" state="="/>
    <connection from="B5B4" to="B4C4" fromLane="0" toLane="0" via=":B4_8_0" dir="l" state="="/>
    <connection from="B5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_9_0" dir="r" state="M"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_10_0" dir="s" state="="/>
    <connection from="B5C5" to="C5C1" fromLane="0" toLane="0" via=":C5_11_0" dir="l" state="="/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="="/>
    <connection from="C1B1" to="B1B5" fromLane="0" toLane="0" via=":B1_2_0" dir="l" state="="/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_3_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_4_0" dir="L" state="="/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_5_0" dir="l" state="="/>
    <connection from="C1C5" to="C5B5" fromLane="0" toLane="0" via=":C5_0_0" dir="r" state="M"/>
    <connection from="C1C5" to="C5C4" fromLane="0" toLane="0" via=":C5_1_0" dir="R" state="="/>
    <connection from="C1C5" to="C5D5" fromLane="0" toLane="0" via=":C5_2_0" dir="l" state="="/>
    <connection from="C1D1" to="D1D5" fromLane="0" toLane="0" via=":D1_2_0" dir="r" state="M"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_3_0" dir="l" state="="/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="C2B2" to="B2A1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="="/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_2_0" dir="l" state="="/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_9_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C5" fromLane="0" toLane="0" via=":C1_10_0" dir="R" state="="/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_11_0" dir="l" state="="/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_0_0" dir="r" state="M"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_1_0" dir="L" state="="/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_2_0" dir="l" state="="/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_2_0" dir="r" state="M"/>
    <connection from="C2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_3_0" dir="l" state="="/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_9_0" dir="r" state="M"/>
    <connection from="C3B3" to="B3A1" fromLane="0" toLane="0" via=":B3_10_0" dir="s" state="="/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_11_0" dir="l" state="="/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_9_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_10_0" dir="R" state="="/>
    <connection from="C3C2" to="C2D2" fromLane="0" toLane="0" via=":C2_11_0" dir="l" state="="/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_0_0" dir="r" state="M"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_1_0" dir="L" state="="/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_2_0" dir="l" state="="/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_2_0" dir="r" state="M"/>
    <connection from="C3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_3_0" dir="l" state="="/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_9_0" dir="r" state="M"/>
    <connection from="C4B4" to="B4A1" fromLane="0" toLane="0" via=":B4_10_0" dir="s" state="="/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_11_0" dir="l" state="="/>
    <connection from="C4C3" to="C3B3" fromLane="0" toLane="0" via=":C3_6_0" dir="r" state="M"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_7_0" dir="R" state="="/>
    <connection from="C4C3" to="C3D3" fromLane="0" toLane="0" via=":C3_8_0" dir="l" state="="/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_6_0" dir="r" state="M"/>
    <connection from="C4C5" to="C5C1" fromLane="0" toLane="0" via=":C5_7_0" dir="L" state="="/>
    <connection from="C4C5" to="C5B5" fromLane="0" toLane="0" via=":C5_8_0" dir="l" state="="/>
    <connection from="C4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_2_0" dir="r" state="M"/>
    <connection from="C4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_3_0" dir="l" state="="/>
    <connection from="C5B5" to="B5B1" fromLane="0" toLane="0" via=":B5_3_0" dir="r" state="M"/>
    <connection from="C5B5" to="B5A1" fromLane="0" toLane="0" via=":B5_4_0" dir="s" state="="/>
    <connection from="C5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_5_0" dir="l" state="="/>
    <connection from="C5C1" to="C1D1" fromLane="0" toLane="0" via=":C1_3_0" dir="r" state="M"/>
    <connection from="C5C1" to="C1C2" fromLane="0" toLane="0" via=":C1_4_0" dir="L" state="="/>
    <connection from="C5C1" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" dir="l" state="="/>
    <connection from="C5C4" to="C4B4" fromLane="0" toLane="0" via=":C4_6_0" dir="r" state="M"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_7_0" dir="R" state="="/>
    <connection from="C5C4" to="C4D4" fromLane="0" toLane="0" via=":C4_8_0" dir="l" state="="/>
    <connection from="C5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_4_0" dir="r" state="M"/>
    <connection from="C5D5" to="D5D1" fromLane="0" toLane="0" via=":D5_5_0" dir="l" state="="/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="="/>
    <connection from="D1C1" to="C1C5" fromLane="0" toLane="0" via=":C1_2_0" dir="l" state="="/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_0_0" dir="L" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_1_0" dir="l" state="="/>
    <connection from="D1D5" to="D5C5" fromLane="0" toLane="0" via=":D5_0_0" dir="r" state="M"/>
    <connection from="D1D5" to="D5D4" fromLane="0" toLane="0" via=":D5_1_0" dir="R" state="="/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="="/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_2_0" dir="l" state="="/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_4_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D5" fromLane="0" toLane="0" via=":D1_5_0" dir="R" state="="/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_0_0" dir="L" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_1_0" dir="l" state="="/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_9_0" dir="r" state="M"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_10_0" dir="s" state="="/>
    <connection from="D3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_11_0" dir="l" state="="/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_4_0" dir="r" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_5_0" dir="R" state="="/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_0_0" dir="L" state="M"/>
    <connection from="D3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_1_0" dir="l" state="="/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_9_0" dir="r" state="M"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_10_0" dir="s" state="="/>
    <connection from="D4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_11_0" dir="l" state="="/>
    <connection from="D4D3" to="D3C3" fromLane="0" toLane="0" via=":D3_4_0" dir="r" state="M"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_5_0" dir="R" state="="/>
    <connection from="D4D5" to="D5D1" fromLane="0" toLane="0" via=":D5_2_0" dir="L" state="M"/>
    <connection from="D4D5" to="D5C5" fromLane="0" toLane="0" via=":D5_3_0" dir="l" state="="/>
    <connection from="D5C5" to="C5C1" fromLane="0" toLane="0" via=":C5_3_0" dir="r" state="M"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_4_0" dir="s" state="="/>
    <connection from="D5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_5_0" dir="l" state="="/>
    <connection from="D5D1" to="D1D2" fromLane="0" toLane="0" via=":D1_0_0" dir="L" state="M"/>
    <connection from="D5D1" to="D1C1" fromLane="0" toLane="0" via=":D1_1_0" dir="l" state="="/>
    <connection from="D5D4" to="D4C4" fromLane="0" toLane="0" via=":D4_4_0" dir="r" state="M"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_5_0" dir="R" state="="/>

    <connection from=":A1_0" to="A1B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_2" to="A1B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_4" to="A1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_6" to="A1B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_7" to="A1B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_10" to="A1B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_11" to="A1B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_14" to="A1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_15" to="A1B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_16" to="A1B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_17" to="A1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":A1_18" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_19" to="A1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_6" to="B1B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_9" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_10" to="B1B5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B1_11" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2B3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B2_5" to="B2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_9" to="B2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_10" to="B2B1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B2_11" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B3_2" to="B3A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_3" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_4" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_5" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_6" to="B3A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_7" to="B3B2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B3_8" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_9" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_10" to="B3A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B4_2" to="B4A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_3" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_4" to="B4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_5" to="B4B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_6" to="B4A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_7" to="B4B3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B4_8" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_9" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_10" to="B4A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B4_11" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_0" to="B5A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5B4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":B5_2" to="B5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_3" to="B5B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_4" to="B5A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_6" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_7" to="B5B1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":B5_8" to="B5A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_9" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_10" to="B5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B5_11" to="B5B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_4" to="C1C2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_6" to="C1C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_9" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_10" to="C1C5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C1_11" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_4" to="C2C3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C2_5" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_6" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_9" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_10" to="C2C1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C2_11" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_0" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C3_2" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_3" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_4" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_5" to="C3C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_6" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3C2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_10" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_3" to="C4C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_4" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_5" to="C4C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_6" to="C4B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_7" to="C4C3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_9" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_10" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_11" to="C4C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_0" to="C5B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_1" to="C5C4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_2" to="C5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_3" to="C5C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_4" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_5" to="C5C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_6" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_7" to="C5C1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C5_8" to="C5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_9" to="C5C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_10" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_11" to="C5C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D1_1" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_2" to="D1D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1D5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D2_1" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_2" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D3_0" to="D3D4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D3_1" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_2" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_3" to="D3D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_4" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_5" to="D3D2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D4_0" to="D4D5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D4_1" to="D4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_2" to="D4D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_3" to="D4D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_4" to="D4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_5" to="D4D3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D5_0" to="D5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_1" to="D5D4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D5_2" to="D5D1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D5_3" to="D5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_4" to="D5D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_5" to="D5D1" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
