<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24 11:51:14 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/tmp/tmpf3noed7w/raw.nod.xml"/>
        <edge-files value="/tmp/tmpf3noed7w/raw.edg.xml"/>
        <connection-files value="/tmp/tmpf3noed7w/xpmarl.con.xml"/>
    </input>

    <output>
        <output-file value="/tmp/tmpf3noed7w/net.xml"/>
    </output>

    <building_defaults>
        <default.junctions.radius value="0.6"/>
    </building_defaults>

    <tls_building>
        <tls.guess value="false"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="10"/>
        <junctions.internal-link-detail value="10"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="10" junctionLinkDetail="10" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,12.50,12.50" origBoundary="0.00,0.00,12.50,12.50" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="2.27,3.40 2.27,3.26 2.24,3.13 2.20,3.02 2.14,2.93 2.07,2.86 1.98,2.80 1.87,2.76 1.74,2.73 1.60,2.73"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.27,3.40 2.27,1.60"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="2.27,3.40 2.29,3.16 2.33,2.96 2.40,2.77"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="2.42,3.40 2.41,3.23 2.38,3.07 2.33,2.94"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.42,3.40 2.42,1.60"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="2.42,3.40 2.44,3.20 2.47,3.01 2.53,2.86"/>
    </edge>
    <edge id=":A0_24" function="internal">
        <lane id=":A0_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="2.40,2.77 2.50,2.62 2.62,2.50 2.77,2.40 2.96,2.33 3.16,2.29 3.40,2.27"/>
    </edge>
    <edge id=":A0_25" function="internal">
        <lane id=":A0_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="2.33,2.94 2.26,2.83 2.17,2.74 2.06,2.67 1.93,2.62 1.77,2.59 1.60,2.58"/>
    </edge>
    <edge id=":A0_26" function="internal">
        <lane id=":A0_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="2.53,2.86 2.62,2.73 2.73,2.62 2.86,2.53 3.01,2.47 3.20,2.44 3.40,2.42"/>
    </edge>
    <edge id=":A0_6" function="internal">
        <lane id=":A0_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="3.40,2.73 3.26,2.73 3.13,2.76 3.02,2.80 2.93,2.86 2.86,2.93 2.80,3.02 2.76,3.13 2.73,3.26 2.73,3.40"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="3.40,2.73 1.60,2.73"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="3.40,2.73 3.16,2.71 2.96,2.67 2.77,2.60 2.62,2.50 2.50,2.38 2.40,2.23 2.33,2.04 2.29,1.84 2.27,1.60"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="3.40,2.58 3.23,2.59 3.07,2.62 2.94,2.67 2.83,2.74 2.74,2.83 2.67,2.94 2.62,3.07 2.59,3.23 2.58,3.40"/>
    </edge>
    <edge id=":A0_10" function="internal">
        <lane id=":A0_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="3.40,2.58 1.60,2.58"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="3.40,2.58 3.20,2.56 3.01,2.53 2.86,2.47 2.73,2.38 2.62,2.27 2.53,2.14 2.47,1.99 2.44,1.80 2.42,1.60"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="2.73,1.60 2.73,1.74 2.76,1.87 2.80,1.98 2.86,2.07 2.93,2.14 3.02,2.20 3.13,2.24 3.26,2.27 3.40,2.27"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.73,1.60 2.73,3.40"/>
    </edge>
    <edge id=":A0_14" function="internal">
        <lane id=":A0_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="2.73,1.60 2.71,1.84 2.67,2.04 2.60,2.23"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="2.58,1.60 2.59,1.77 2.62,1.93 2.67,2.06"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.58,1.60 2.58,3.40"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="2.58,1.60 2.56,1.80 2.53,1.99 2.47,2.14"/>
    </edge>
    <edge id=":A0_27" function="internal">
        <lane id=":A0_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="2.60,2.23 2.50,2.38 2.38,2.50 2.23,2.60 2.04,2.67 1.84,2.71 1.60,2.73"/>
    </edge>
    <edge id=":A0_28" function="internal">
        <lane id=":A0_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="2.67,2.06 2.74,2.17 2.83,2.26 2.94,2.33 3.07,2.38 3.23,2.41 3.40,2.42"/>
    </edge>
    <edge id=":A0_29" function="internal">
        <lane id=":A0_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="2.47,2.14 2.38,2.27 2.27,2.38 2.14,2.47 1.99,2.53 1.80,2.56 1.60,2.58"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="1.60,2.27 1.74,2.27 1.87,2.24 1.98,2.20 2.07,2.14 2.14,2.07 2.20,1.98 2.24,1.87 2.27,1.74 2.27,1.60"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="1.60,2.27 3.40,2.27"/>
    </edge>
    <edge id=":A0_20" function="internal">
        <lane id=":A0_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="1.60,2.27 1.84,2.29 2.04,2.33 2.23,2.40 2.38,2.50 2.50,2.62 2.60,2.77 2.67,2.96 2.71,3.16 2.73,3.40"/>
    </edge>
    <edge id=":A0_21" function="internal">
        <lane id=":A0_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="1.60,2.42 1.77,2.41 1.93,2.38 2.06,2.33 2.17,2.26 2.26,2.17 2.33,2.06 2.38,1.93 2.41,1.77 2.42,1.60"/>
    </edge>
    <edge id=":A0_22" function="internal">
        <lane id=":A0_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="1.60,2.42 3.40,2.42"/>
    </edge>
    <edge id=":A0_23" function="internal">
        <lane id=":A0_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="1.60,2.42 1.80,2.44 1.99,2.47 2.14,2.53 2.27,2.62 2.38,2.73 2.47,2.86 2.53,3.01 2.56,3.20 2.58,3.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="2.27,5.90 2.27,5.76 2.24,5.63 2.20,5.53 2.14,5.43 2.07,5.36 1.98,5.30 1.87,5.26 1.74,5.23 1.60,5.22"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.27,5.90 2.27,4.10"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="2.27,5.90 2.29,5.66 2.33,5.46 2.40,5.27"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="2.42,5.90 2.41,5.73 2.38,5.57 2.33,5.44"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.42,5.90 2.42,4.10"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="2.42,5.90 2.44,5.70 2.47,5.51 2.53,5.36"/>
    </edge>
    <edge id=":A1_24" function="internal">
        <lane id=":A1_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="2.40,5.27 2.50,5.12 2.62,5.00 2.77,4.90 2.96,4.83 3.16,4.79 3.40,4.78"/>
    </edge>
    <edge id=":A1_25" function="internal">
        <lane id=":A1_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="2.33,5.44 2.26,5.33 2.17,5.24 2.06,5.17 1.93,5.12 1.77,5.09 1.60,5.08"/>
    </edge>
    <edge id=":A1_26" function="internal">
        <lane id=":A1_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="2.53,5.36 2.62,5.23 2.73,5.12 2.86,5.03 3.01,4.97 3.20,4.94 3.40,4.92"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="3.40,5.22 3.26,5.23 3.13,5.26 3.02,5.30 2.93,5.36 2.86,5.43 2.80,5.52 2.76,5.63 2.73,5.76 2.73,5.90"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="3.40,5.22 1.60,5.22"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="3.40,5.22 3.16,5.21 2.96,5.17 2.77,5.10 2.62,5.00 2.50,4.88 2.40,4.73 2.33,4.54 2.29,4.34 2.27,4.10"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="3.40,5.08 3.23,5.09 3.07,5.12 2.94,5.17 2.83,5.24 2.74,5.33 2.67,5.44 2.62,5.57 2.59,5.73 2.58,5.90"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="3.40,5.08 1.60,5.08"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="3.40,5.08 3.20,5.06 3.01,5.03 2.86,4.97 2.73,4.88 2.62,4.77 2.53,4.64 2.47,4.49 2.44,4.30 2.42,4.10"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="2.73,4.10 2.73,4.24 2.76,4.37 2.80,4.48 2.86,4.57 2.93,4.64 3.02,4.70 3.13,4.74 3.26,4.77 3.40,4.78"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.73,4.10 2.73,5.90"/>
    </edge>
    <edge id=":A1_14" function="internal">
        <lane id=":A1_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="2.73,4.10 2.71,4.34 2.67,4.54 2.60,4.73"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="2.58,4.10 2.59,4.27 2.62,4.43 2.67,4.56"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.58,4.10 2.58,5.90"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="2.58,4.10 2.56,4.30 2.53,4.49 2.47,4.64"/>
    </edge>
    <edge id=":A1_27" function="internal">
        <lane id=":A1_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="2.60,4.73 2.50,4.88 2.38,5.00 2.23,5.10 2.04,5.17 1.84,5.21 1.60,5.22"/>
    </edge>
    <edge id=":A1_28" function="internal">
        <lane id=":A1_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="2.67,4.56 2.74,4.67 2.83,4.76 2.94,4.83 3.07,4.88 3.23,4.91 3.40,4.92"/>
    </edge>
    <edge id=":A1_29" function="internal">
        <lane id=":A1_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="2.47,4.64 2.38,4.77 2.27,4.88 2.14,4.97 1.99,5.03 1.80,5.06 1.60,5.08"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="1.60,4.78 1.74,4.77 1.87,4.74 1.98,4.70 2.07,4.64 2.14,4.57 2.20,4.48 2.24,4.37 2.27,4.24 2.27,4.10"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="1.60,4.78 3.40,4.78"/>
    </edge>
    <edge id=":A1_20" function="internal">
        <lane id=":A1_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="1.60,4.78 1.84,4.79 2.04,4.83 2.23,4.90 2.38,5.00 2.50,5.12 2.60,5.27 2.67,5.46 2.71,5.66 2.73,5.90"/>
    </edge>
    <edge id=":A1_21" function="internal">
        <lane id=":A1_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="1.60,4.92 1.77,4.91 1.93,4.88 2.06,4.83 2.17,4.76 2.26,4.67 2.33,4.56 2.38,4.43 2.41,4.27 2.42,4.10"/>
    </edge>
    <edge id=":A1_22" function="internal">
        <lane id=":A1_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="1.60,4.92 3.40,4.92"/>
    </edge>
    <edge id=":A1_23" function="internal">
        <lane id=":A1_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="1.60,4.92 1.80,4.94 1.99,4.97 2.14,5.03 2.27,5.12 2.38,5.23 2.47,5.36 2.53,5.51 2.56,5.70 2.58,5.90"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="2.27,8.40 2.27,8.26 2.24,8.13 2.20,8.03 2.14,7.93 2.07,7.86 1.98,7.80 1.87,7.76 1.74,7.73 1.60,7.72"/>
    </edge>
    <edge id=":A2_1" function="internal">
        <lane id=":A2_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.27,8.40 2.27,6.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="2.27,8.40 2.29,8.16 2.33,7.96 2.40,7.78"/>
    </edge>
    <edge id=":A2_3" function="internal">
        <lane id=":A2_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="2.42,8.40 2.41,8.23 2.38,8.07 2.33,7.94"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.42,8.40 2.42,6.60"/>
    </edge>
    <edge id=":A2_5" function="internal">
        <lane id=":A2_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="2.42,8.40 2.44,8.20 2.47,8.01 2.53,7.86"/>
    </edge>
    <edge id=":A2_24" function="internal">
        <lane id=":A2_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="2.40,7.78 2.50,7.62 2.62,7.50 2.77,7.40 2.96,7.33 3.16,7.29 3.40,7.28"/>
    </edge>
    <edge id=":A2_25" function="internal">
        <lane id=":A2_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="2.33,7.94 2.26,7.83 2.17,7.74 2.06,7.67 1.93,7.62 1.77,7.59 1.60,7.58"/>
    </edge>
    <edge id=":A2_26" function="internal">
        <lane id=":A2_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="2.53,7.86 2.62,7.73 2.73,7.62 2.86,7.53 3.01,7.47 3.20,7.44 3.40,7.42"/>
    </edge>
    <edge id=":A2_6" function="internal">
        <lane id=":A2_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="3.40,7.72 3.26,7.73 3.13,7.76 3.02,7.80 2.93,7.86 2.86,7.93 2.80,8.02 2.76,8.13 2.73,8.26 2.73,8.40"/>
    </edge>
    <edge id=":A2_7" function="internal">
        <lane id=":A2_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="3.40,7.72 1.60,7.72"/>
    </edge>
    <edge id=":A2_8" function="internal">
        <lane id=":A2_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="3.40,7.72 3.16,7.71 2.96,7.67 2.77,7.60 2.62,7.50 2.50,7.38 2.40,7.23 2.33,7.04 2.29,6.84 2.27,6.60"/>
    </edge>
    <edge id=":A2_9" function="internal">
        <lane id=":A2_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="3.40,7.58 3.23,7.59 3.07,7.62 2.94,7.67 2.83,7.74 2.74,7.83 2.67,7.94 2.62,8.07 2.59,8.23 2.58,8.40"/>
    </edge>
    <edge id=":A2_10" function="internal">
        <lane id=":A2_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="3.40,7.58 1.60,7.58"/>
    </edge>
    <edge id=":A2_11" function="internal">
        <lane id=":A2_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="3.40,7.58 3.20,7.56 3.01,7.53 2.86,7.47 2.73,7.38 2.62,7.27 2.53,7.14 2.47,6.99 2.44,6.80 2.42,6.60"/>
    </edge>
    <edge id=":A2_12" function="internal">
        <lane id=":A2_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="2.73,6.60 2.73,6.74 2.76,6.87 2.80,6.98 2.86,7.07 2.93,7.14 3.02,7.20 3.13,7.24 3.26,7.27 3.40,7.28"/>
    </edge>
    <edge id=":A2_13" function="internal">
        <lane id=":A2_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.73,6.60 2.73,8.40"/>
    </edge>
    <edge id=":A2_14" function="internal">
        <lane id=":A2_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="2.73,6.60 2.71,6.84 2.67,7.04 2.60,7.23"/>
    </edge>
    <edge id=":A2_15" function="internal">
        <lane id=":A2_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="2.58,6.60 2.59,6.77 2.62,6.93 2.67,7.06"/>
    </edge>
    <edge id=":A2_16" function="internal">
        <lane id=":A2_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.58,6.60 2.58,8.40"/>
    </edge>
    <edge id=":A2_17" function="internal">
        <lane id=":A2_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="2.58,6.60 2.56,6.80 2.53,6.99 2.47,7.14"/>
    </edge>
    <edge id=":A2_27" function="internal">
        <lane id=":A2_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="2.60,7.23 2.50,7.38 2.38,7.50 2.23,7.60 2.04,7.67 1.84,7.71 1.60,7.72"/>
    </edge>
    <edge id=":A2_28" function="internal">
        <lane id=":A2_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="2.67,7.06 2.74,7.17 2.83,7.26 2.94,7.33 3.07,7.38 3.23,7.41 3.40,7.42"/>
    </edge>
    <edge id=":A2_29" function="internal">
        <lane id=":A2_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="2.47,7.14 2.38,7.27 2.27,7.38 2.14,7.47 1.99,7.53 1.80,7.56 1.60,7.58"/>
    </edge>
    <edge id=":A2_18" function="internal">
        <lane id=":A2_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="1.60,7.28 1.74,7.27 1.87,7.24 1.98,7.20 2.07,7.14 2.14,7.07 2.20,6.98 2.24,6.87 2.27,6.74 2.27,6.60"/>
    </edge>
    <edge id=":A2_19" function="internal">
        <lane id=":A2_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="1.60,7.28 3.40,7.28"/>
    </edge>
    <edge id=":A2_20" function="internal">
        <lane id=":A2_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="1.60,7.28 1.84,7.29 2.04,7.33 2.23,7.40 2.38,7.50 2.50,7.62 2.60,7.77 2.67,7.96 2.71,8.16 2.73,8.40"/>
    </edge>
    <edge id=":A2_21" function="internal">
        <lane id=":A2_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="1.60,7.42 1.77,7.41 1.93,7.38 2.06,7.33 2.17,7.26 2.26,7.17 2.33,7.06 2.38,6.93 2.41,6.77 2.42,6.60"/>
    </edge>
    <edge id=":A2_22" function="internal">
        <lane id=":A2_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="1.60,7.42 3.40,7.42"/>
    </edge>
    <edge id=":A2_23" function="internal">
        <lane id=":A2_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="1.60,7.42 1.80,7.44 1.99,7.47 2.14,7.53 2.27,7.62 2.38,7.73 2.47,7.86 2.53,8.01 2.56,8.20 2.58,8.40"/>
    </edge>
    <edge id=":A3_0" function="internal">
        <lane id=":A3_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="2.27,10.90 2.27,10.76 2.24,10.63 2.20,10.53 2.14,10.43 2.07,10.36 1.98,10.30 1.87,10.26 1.74,10.23 1.60,10.22"/>
    </edge>
    <edge id=":A3_1" function="internal">
        <lane id=":A3_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.27,10.90 2.27,9.10"/>
    </edge>
    <edge id=":A3_2" function="internal">
        <lane id=":A3_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="2.27,10.90 2.29,10.66 2.33,10.46 2.40,10.28"/>
    </edge>
    <edge id=":A3_3" function="internal">
        <lane id=":A3_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="2.42,10.90 2.41,10.73 2.38,10.57 2.33,10.44"/>
    </edge>
    <edge id=":A3_4" function="internal">
        <lane id=":A3_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.42,10.90 2.42,9.10"/>
    </edge>
    <edge id=":A3_5" function="internal">
        <lane id=":A3_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="2.42,10.90 2.44,10.70 2.47,10.51 2.53,10.36"/>
    </edge>
    <edge id=":A3_24" function="internal">
        <lane id=":A3_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="2.40,10.28 2.50,10.12 2.62,10.00 2.77,9.90 2.96,9.83 3.16,9.79 3.40,9.78"/>
    </edge>
    <edge id=":A3_25" function="internal">
        <lane id=":A3_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="2.33,10.44 2.26,10.33 2.17,10.24 2.06,10.17 1.93,10.12 1.77,10.09 1.60,10.07"/>
    </edge>
    <edge id=":A3_26" function="internal">
        <lane id=":A3_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="2.53,10.36 2.62,10.23 2.73,10.12 2.86,10.03 3.01,9.97 3.20,9.94 3.40,9.93"/>
    </edge>
    <edge id=":A3_6" function="internal">
        <lane id=":A3_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="3.40,10.22 3.26,10.23 3.13,10.26 3.02,10.30 2.93,10.36 2.86,10.43 2.80,10.52 2.76,10.63 2.73,10.76 2.73,10.90"/>
    </edge>
    <edge id=":A3_7" function="internal">
        <lane id=":A3_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="3.40,10.22 1.60,10.22"/>
    </edge>
    <edge id=":A3_8" function="internal">
        <lane id=":A3_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="3.40,10.22 3.16,10.21 2.96,10.17 2.77,10.10 2.62,10.00 2.50,9.88 2.40,9.73 2.33,9.54 2.29,9.34 2.27,9.10"/>
    </edge>
    <edge id=":A3_9" function="internal">
        <lane id=":A3_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="3.40,10.07 3.23,10.09 3.07,10.12 2.94,10.17 2.83,10.24 2.74,10.33 2.67,10.44 2.62,10.57 2.59,10.73 2.58,10.90"/>
    </edge>
    <edge id=":A3_10" function="internal">
        <lane id=":A3_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="3.40,10.07 1.60,10.07"/>
    </edge>
    <edge id=":A3_11" function="internal">
        <lane id=":A3_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="3.40,10.07 3.20,10.06 3.01,10.03 2.86,9.97 2.73,9.88 2.62,9.77 2.53,9.64 2.47,9.49 2.44,9.30 2.42,9.10"/>
    </edge>
    <edge id=":A3_12" function="internal">
        <lane id=":A3_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="2.73,9.10 2.73,9.24 2.76,9.37 2.80,9.48 2.86,9.57 2.93,9.64 3.02,9.70 3.13,9.74 3.26,9.77 3.40,9.78"/>
    </edge>
    <edge id=":A3_13" function="internal">
        <lane id=":A3_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.73,9.10 2.73,10.90"/>
    </edge>
    <edge id=":A3_14" function="internal">
        <lane id=":A3_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="2.73,9.10 2.71,9.34 2.67,9.54 2.60,9.73"/>
    </edge>
    <edge id=":A3_15" function="internal">
        <lane id=":A3_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="2.58,9.10 2.59,9.27 2.62,9.43 2.67,9.56"/>
    </edge>
    <edge id=":A3_16" function="internal">
        <lane id=":A3_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="2.58,9.10 2.58,10.90"/>
    </edge>
    <edge id=":A3_17" function="internal">
        <lane id=":A3_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="2.58,9.10 2.56,9.30 2.53,9.49 2.47,9.64"/>
    </edge>
    <edge id=":A3_27" function="internal">
        <lane id=":A3_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="2.60,9.73 2.50,9.88 2.38,10.00 2.23,10.10 2.04,10.17 1.84,10.21 1.60,10.22"/>
    </edge>
    <edge id=":A3_28" function="internal">
        <lane id=":A3_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="2.67,9.56 2.74,9.67 2.83,9.76 2.94,9.83 3.07,9.88 3.23,9.91 3.40,9.93"/>
    </edge>
    <edge id=":A3_29" function="internal">
        <lane id=":A3_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="2.47,9.64 2.38,9.77 2.27,9.88 2.14,9.97 1.99,10.03 1.80,10.06 1.60,10.07"/>
    </edge>
    <edge id=":A3_18" function="internal">
        <lane id=":A3_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="1.60,9.78 1.74,9.77 1.87,9.74 1.98,9.70 2.07,9.64 2.14,9.57 2.20,9.48 2.24,9.37 2.27,9.24 2.27,9.10"/>
    </edge>
    <edge id=":A3_19" function="internal">
        <lane id=":A3_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="1.60,9.78 3.40,9.78"/>
    </edge>
    <edge id=":A3_20" function="internal">
        <lane id=":A3_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="1.60,9.78 1.84,9.79 2.04,9.83 2.23,9.90 2.38,10.00 2.50,10.12 2.60,10.27 2.67,10.46 2.71,10.66 2.73,10.90"/>
    </edge>
    <edge id=":A3_21" function="internal">
        <lane id=":A3_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="1.60,9.93 1.77,9.91 1.93,9.88 2.06,9.83 2.17,9.76 2.26,9.67 2.33,9.56 2.38,9.43 2.41,9.27 2.42,9.10"/>
    </edge>
    <edge id=":A3_22" function="internal">
        <lane id=":A3_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="1.60,9.93 3.40,9.93"/>
    </edge>
    <edge id=":A3_23" function="internal">
        <lane id=":A3_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="1.60,9.93 1.80,9.94 1.99,9.97 2.14,10.03 2.27,10.12 2.38,10.23 2.47,10.36 2.53,10.51 2.56,10.70 2.58,10.90"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="4.78,3.40 4.77,3.26 4.74,3.13 4.70,3.02 4.64,2.93 4.57,2.86 4.48,2.80 4.37,2.76 4.24,2.73 4.10,2.73"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.78,3.40 4.78,1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="4.78,3.40 4.79,3.16 4.83,2.96 4.90,2.77"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="4.92,3.40 4.91,3.23 4.88,3.07 4.83,2.94"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.92,3.40 4.92,1.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="4.92,3.40 4.94,3.20 4.97,3.01 5.03,2.86"/>
    </edge>
    <edge id=":B0_24" function="internal">
        <lane id=":B0_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="4.90,2.77 5.00,2.62 5.12,2.50 5.27,2.40 5.46,2.33 5.66,2.29 5.90,2.27"/>
    </edge>
    <edge id=":B0_25" function="internal">
        <lane id=":B0_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="4.83,2.94 4.76,2.83 4.67,2.74 4.56,2.67 4.43,2.62 4.27,2.59 4.10,2.58"/>
    </edge>
    <edge id=":B0_26" function="internal">
        <lane id=":B0_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="5.03,2.86 5.12,2.73 5.23,2.62 5.36,2.53 5.51,2.47 5.70,2.44 5.90,2.42"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="5.90,2.73 5.76,2.73 5.63,2.76 5.52,2.80 5.43,2.86 5.36,2.93 5.30,3.02 5.26,3.13 5.23,3.26 5.22,3.40"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.90,2.73 4.10,2.73"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="5.90,2.73 5.66,2.71 5.46,2.67 5.27,2.60 5.12,2.50 5.00,2.38 4.90,2.23 4.83,2.04 4.79,1.84 4.78,1.60"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="5.90,2.58 5.73,2.59 5.57,2.62 5.44,2.67 5.33,2.74 5.24,2.83 5.17,2.94 5.12,3.07 5.09,3.23 5.08,3.40"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.90,2.58 4.10,2.58"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="5.90,2.58 5.70,2.56 5.51,2.53 5.36,2.47 5.23,2.38 5.12,2.27 5.03,2.14 4.97,1.99 4.94,1.80 4.92,1.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="5.22,1.60 5.23,1.74 5.26,1.87 5.30,1.98 5.36,2.07 5.43,2.14 5.52,2.20 5.63,2.24 5.76,2.27 5.90,2.27"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.22,1.60 5.22,3.40"/>
    </edge>
    <edge id=":B0_14" function="internal">
        <lane id=":B0_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="5.22,1.60 5.21,1.84 5.17,2.04 5.10,2.23"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="5.08,1.60 5.09,1.77 5.12,1.93 5.17,2.06"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.08,1.60 5.08,3.40"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="5.08,1.60 5.06,1.80 5.03,1.99 4.97,2.14"/>
    </edge>
    <edge id=":B0_27" function="internal">
        <lane id=":B0_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="5.10,2.23 5.00,2.38 4.88,2.50 4.73,2.60 4.54,2.67 4.34,2.71 4.10,2.73"/>
    </edge>
    <edge id=":B0_28" function="internal">
        <lane id=":B0_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="5.17,2.06 5.24,2.17 5.33,2.26 5.44,2.33 5.57,2.38 5.73,2.41 5.90,2.42"/>
    </edge>
    <edge id=":B0_29" function="internal">
        <lane id=":B0_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="4.97,2.14 4.88,2.27 4.77,2.38 4.64,2.47 4.49,2.53 4.30,2.56 4.10,2.58"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="4.10,2.27 4.24,2.27 4.37,2.24 4.48,2.20 4.57,2.14 4.64,2.07 4.70,1.98 4.74,1.87 4.77,1.74 4.78,1.60"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.10,2.27 5.90,2.27"/>
    </edge>
    <edge id=":B0_20" function="internal">
        <lane id=":B0_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="4.10,2.27 4.34,2.29 4.54,2.33 4.73,2.40 4.88,2.50 5.00,2.62 5.10,2.77 5.17,2.96 5.21,3.16 5.22,3.40"/>
    </edge>
    <edge id=":B0_21" function="internal">
        <lane id=":B0_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="4.10,2.42 4.27,2.41 4.43,2.38 4.56,2.33 4.67,2.26 4.76,2.17 4.83,2.06 4.88,1.93 4.91,1.77 4.92,1.60"/>
    </edge>
    <edge id=":B0_22" function="internal">
        <lane id=":B0_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.10,2.42 5.90,2.42"/>
    </edge>
    <edge id=":B0_23" function="internal">
        <lane id=":B0_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="4.10,2.42 4.30,2.44 4.49,2.47 4.64,2.53 4.77,2.62 4.88,2.73 4.97,2.86 5.03,3.01 5.06,3.20 5.08,3.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="4.78,5.90 4.77,5.76 4.74,5.63 4.70,5.52 4.64,5.43 4.57,5.36 4.48,5.30 4.37,5.26 4.24,5.23 4.10,5.22"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.78,5.90 4.78,4.10"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="4.78,5.90 4.79,5.66 4.83,5.46 4.90,5.27"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="4.92,5.90 4.91,5.73 4.88,5.57 4.83,5.44"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.92,5.90 4.92,4.10"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="4.92,5.90 4.94,5.70 4.97,5.51 5.03,5.36"/>
    </edge>
    <edge id=":B1_24" function="internal">
        <lane id=":B1_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="4.90,5.27 5.00,5.12 5.12,5.00 5.27,4.90 5.46,4.83 5.66,4.79 5.90,4.78"/>
    </edge>
    <edge id=":B1_25" function="internal">
        <lane id=":B1_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="4.83,5.44 4.76,5.33 4.67,5.24 4.56,5.17 4.43,5.12 4.27,5.09 4.10,5.08"/>
    </edge>
    <edge id=":B1_26" function="internal">
        <lane id=":B1_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="5.03,5.36 5.12,5.23 5.23,5.12 5.36,5.03 5.51,4.97 5.70,4.94 5.90,4.92"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="5.90,5.22 5.76,5.23 5.63,5.26 5.52,5.30 5.43,5.36 5.36,5.43 5.30,5.52 5.26,5.63 5.23,5.76 5.22,5.90"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.90,5.22 4.10,5.22"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="5.90,5.22 5.66,5.21 5.46,5.17 5.27,5.10 5.12,5.00 5.00,4.88 4.90,4.73 4.83,4.54 4.79,4.34 4.78,4.10"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="5.90,5.08 5.73,5.09 5.57,5.12 5.44,5.17 5.33,5.24 5.24,5.33 5.17,5.44 5.12,5.57 5.09,5.73 5.08,5.90"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.90,5.08 4.10,5.08"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="5.90,5.08 5.70,5.06 5.51,5.03 5.36,4.97 5.23,4.88 5.12,4.77 5.03,4.64 4.97,4.49 4.94,4.30 4.92,4.10"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="5.22,4.10 5.23,4.24 5.26,4.37 5.30,4.48 5.36,4.57 5.43,4.64 5.52,4.70 5.63,4.74 5.76,4.77 5.90,4.78"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.22,4.10 5.22,5.90"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="5.22,4.10 5.21,4.34 5.17,4.54 5.10,4.73"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="5.08,4.10 5.09,4.27 5.12,4.43 5.17,4.56"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.08,4.10 5.08,5.90"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="5.08,4.10 5.06,4.30 5.03,4.49 4.97,4.64"/>
    </edge>
    <edge id=":B1_27" function="internal">
        <lane id=":B1_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="5.10,4.73 5.00,4.88 4.88,5.00 4.73,5.10 4.54,5.17 4.34,5.21 4.10,5.22"/>
    </edge>
    <edge id=":B1_28" function="internal">
        <lane id=":B1_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="5.17,4.56 5.24,4.67 5.33,4.76 5.44,4.83 5.57,4.88 5.73,4.91 5.90,4.92"/>
    </edge>
    <edge id=":B1_29" function="internal">
        <lane id=":B1_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="4.97,4.64 4.88,4.77 4.77,4.88 4.64,4.97 4.49,5.03 4.30,5.06 4.10,5.08"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="4.10,4.78 4.24,4.77 4.37,4.74 4.48,4.70 4.57,4.64 4.64,4.57 4.70,4.48 4.74,4.37 4.77,4.24 4.78,4.10"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.10,4.78 5.90,4.78"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="4.10,4.78 4.34,4.79 4.54,4.83 4.73,4.90 4.88,5.00 5.00,5.12 5.10,5.27 5.17,5.46 5.21,5.66 5.22,5.90"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="4.10,4.92 4.27,4.91 4.43,4.88 4.56,4.83 4.67,4.76 4.76,4.67 4.83,4.56 4.88,4.43 4.91,4.27 4.92,4.10"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.10,4.92 5.90,4.92"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="4.10,4.92 4.30,4.94 4.49,4.97 4.64,5.03 4.77,5.12 4.88,5.23 4.97,5.36 5.03,5.51 5.06,5.70 5.08,5.90"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="4.78,8.40 4.77,8.26 4.74,8.13 4.70,8.02 4.64,7.93 4.57,7.86 4.48,7.80 4.37,7.76 4.24,7.73 4.10,7.72"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.78,8.40 4.78,6.60"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="4.78,8.40 4.79,8.16 4.83,7.96 4.90,7.78"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="4.92,8.40 4.91,8.23 4.88,8.07 4.83,7.94"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.92,8.40 4.92,6.60"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="4.92,8.40 4.94,8.20 4.97,8.01 5.03,7.86"/>
    </edge>
    <edge id=":B2_24" function="internal">
        <lane id=":B2_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="4.90,7.78 5.00,7.62 5.12,7.50 5.27,7.40 5.46,7.33 5.66,7.29 5.90,7.28"/>
    </edge>
    <edge id=":B2_25" function="internal">
        <lane id=":B2_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="4.83,7.94 4.76,7.83 4.67,7.74 4.56,7.67 4.43,7.62 4.27,7.59 4.10,7.58"/>
    </edge>
    <edge id=":B2_26" function="internal">
        <lane id=":B2_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="5.03,7.86 5.12,7.73 5.23,7.62 5.36,7.53 5.51,7.47 5.70,7.44 5.90,7.42"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="5.90,7.72 5.76,7.73 5.63,7.76 5.52,7.80 5.43,7.86 5.36,7.93 5.30,8.02 5.26,8.13 5.23,8.26 5.22,8.40"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.90,7.72 4.10,7.72"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="5.90,7.72 5.66,7.71 5.46,7.67 5.27,7.60 5.12,7.50 5.00,7.38 4.90,7.23 4.83,7.04 4.79,6.84 4.78,6.60"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="5.90,7.58 5.73,7.59 5.57,7.62 5.44,7.67 5.33,7.74 5.24,7.83 5.17,7.94 5.12,8.07 5.09,8.23 5.08,8.40"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.90,7.58 4.10,7.58"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="5.90,7.58 5.70,7.56 5.51,7.53 5.36,7.47 5.23,7.38 5.12,7.27 5.03,7.14 4.97,6.99 4.94,6.80 4.92,6.60"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="5.22,6.60 5.23,6.74 5.26,6.87 5.30,6.98 5.36,7.07 5.43,7.14 5.52,7.20 5.63,7.24 5.76,7.27 5.90,7.28"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.22,6.60 5.22,8.40"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="5.22,6.60 5.21,6.84 5.17,7.04 5.10,7.23"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="5.08,6.60 5.09,6.77 5.12,6.93 5.17,7.06"/>
    </edge>
    <edge id=":B2_16" function="internal">
        <lane id=":B2_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.08,6.60 5.08,8.40"/>
    </edge>
    <edge id=":B2_17" function="internal">
        <lane id=":B2_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="5.08,6.60 5.06,6.80 5.03,6.99 4.97,7.14"/>
    </edge>
    <edge id=":B2_27" function="internal">
        <lane id=":B2_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="5.10,7.23 5.00,7.38 4.88,7.50 4.73,7.60 4.54,7.67 4.34,7.71 4.10,7.72"/>
    </edge>
    <edge id=":B2_28" function="internal">
        <lane id=":B2_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="5.17,7.06 5.24,7.17 5.33,7.26 5.44,7.33 5.57,7.38 5.73,7.41 5.90,7.42"/>
    </edge>
    <edge id=":B2_29" function="internal">
        <lane id=":B2_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="4.97,7.14 4.88,7.27 4.77,7.38 4.64,7.47 4.49,7.53 4.30,7.56 4.10,7.58"/>
    </edge>
    <edge id=":B2_18" function="internal">
        <lane id=":B2_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="4.10,7.28 4.24,7.27 4.37,7.24 4.48,7.20 4.57,7.14 4.64,7.07 4.70,6.98 4.74,6.87 4.77,6.74 4.78,6.60"/>
    </edge>
    <edge id=":B2_19" function="internal">
        <lane id=":B2_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.10,7.28 5.90,7.28"/>
    </edge>
    <edge id=":B2_20" function="internal">
        <lane id=":B2_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="4.10,7.28 4.34,7.29 4.54,7.33 4.73,7.40 4.88,7.50 5.00,7.62 5.10,7.77 5.17,7.96 5.21,8.16 5.22,8.40"/>
    </edge>
    <edge id=":B2_21" function="internal">
        <lane id=":B2_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="4.10,7.42 4.27,7.41 4.43,7.38 4.56,7.33 4.67,7.26 4.76,7.17 4.83,7.06 4.88,6.93 4.91,6.77 4.92,6.60"/>
    </edge>
    <edge id=":B2_22" function="internal">
        <lane id=":B2_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.10,7.42 5.90,7.42"/>
    </edge>
    <edge id=":B2_23" function="internal">
        <lane id=":B2_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="4.10,7.42 4.30,7.44 4.49,7.47 4.64,7.53 4.77,7.62 4.88,7.73 4.97,7.86 5.03,8.01 5.06,8.20 5.08,8.40"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="4.78,10.90 4.77,10.76 4.74,10.63 4.70,10.52 4.64,10.43 4.57,10.36 4.48,10.30 4.37,10.26 4.24,10.23 4.10,10.22"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.78,10.90 4.78,9.10"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="4.78,10.90 4.79,10.66 4.83,10.46 4.90,10.28"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="4.92,10.90 4.91,10.73 4.88,10.57 4.83,10.44"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.92,10.90 4.92,9.10"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="4.92,10.90 4.94,10.70 4.97,10.51 5.03,10.36"/>
    </edge>
    <edge id=":B3_24" function="internal">
        <lane id=":B3_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="4.90,10.28 5.00,10.12 5.12,10.00 5.27,9.90 5.46,9.83 5.66,9.79 5.90,9.78"/>
    </edge>
    <edge id=":B3_25" function="internal">
        <lane id=":B3_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="4.83,10.44 4.76,10.33 4.67,10.24 4.56,10.17 4.43,10.12 4.27,10.09 4.10,10.07"/>
    </edge>
    <edge id=":B3_26" function="internal">
        <lane id=":B3_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="5.03,10.36 5.12,10.23 5.23,10.12 5.36,10.03 5.51,9.97 5.70,9.94 5.90,9.93"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="5.90,10.22 5.76,10.23 5.63,10.26 5.53,10.30 5.43,10.36 5.36,10.43 5.30,10.52 5.26,10.63 5.23,10.76 5.22,10.90"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.90,10.22 4.10,10.22"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="5.90,10.22 5.66,10.21 5.46,10.17 5.27,10.10 5.12,10.00 5.00,9.88 4.90,9.73 4.83,9.54 4.79,9.34 4.78,9.10"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="5.90,10.07 5.73,10.09 5.57,10.12 5.44,10.17 5.33,10.24 5.24,10.33 5.17,10.44 5.12,10.57 5.09,10.73 5.08,10.90"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.90,10.07 4.10,10.07"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="5.90,10.07 5.70,10.06 5.51,10.03 5.36,9.97 5.23,9.88 5.12,9.77 5.03,9.64 4.97,9.49 4.94,9.30 4.92,9.10"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="5.22,9.10 5.23,9.24 5.26,9.37 5.30,9.48 5.36,9.57 5.43,9.64 5.52,9.70 5.63,9.74 5.76,9.77 5.90,9.78"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.22,9.10 5.22,10.90"/>
    </edge>
    <edge id=":B3_14" function="internal">
        <lane id=":B3_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="5.22,9.10 5.21,9.34 5.17,9.54 5.10,9.73"/>
    </edge>
    <edge id=":B3_15" function="internal">
        <lane id=":B3_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="5.08,9.10 5.09,9.27 5.12,9.43 5.17,9.56"/>
    </edge>
    <edge id=":B3_16" function="internal">
        <lane id=":B3_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.08,9.10 5.08,10.90"/>
    </edge>
    <edge id=":B3_17" function="internal">
        <lane id=":B3_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="5.08,9.10 5.06,9.30 5.03,9.49 4.97,9.64"/>
    </edge>
    <edge id=":B3_27" function="internal">
        <lane id=":B3_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="5.10,9.73 5.00,9.88 4.88,10.00 4.73,10.10 4.54,10.17 4.34,10.21 4.10,10.22"/>
    </edge>
    <edge id=":B3_28" function="internal">
        <lane id=":B3_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="5.17,9.56 5.24,9.67 5.33,9.76 5.44,9.83 5.57,9.88 5.73,9.91 5.90,9.93"/>
    </edge>
    <edge id=":B3_29" function="internal">
        <lane id=":B3_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="4.97,9.64 4.88,9.77 4.77,9.88 4.64,9.97 4.49,10.03 4.30,10.06 4.10,10.07"/>
    </edge>
    <edge id=":B3_18" function="internal">
        <lane id=":B3_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="4.10,9.78 4.24,9.77 4.37,9.74 4.48,9.70 4.57,9.64 4.64,9.57 4.70,9.48 4.74,9.37 4.77,9.24 4.78,9.10"/>
    </edge>
    <edge id=":B3_19" function="internal">
        <lane id=":B3_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.10,9.78 5.90,9.78"/>
    </edge>
    <edge id=":B3_20" function="internal">
        <lane id=":B3_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="4.10,9.78 4.34,9.79 4.54,9.83 4.73,9.90 4.88,10.00 5.00,10.12 5.10,10.27 5.17,10.46 5.21,10.66 5.22,10.90"/>
    </edge>
    <edge id=":B3_21" function="internal">
        <lane id=":B3_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="4.10,9.93 4.27,9.91 4.43,9.88 4.56,9.83 4.67,9.76 4.76,9.67 4.83,9.56 4.88,9.43 4.91,9.27 4.92,9.10"/>
    </edge>
    <edge id=":B3_22" function="internal">
        <lane id=":B3_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.10,9.93 5.90,9.93"/>
    </edge>
    <edge id=":B3_23" function="internal">
        <lane id=":B3_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="4.10,9.93 4.30,9.94 4.49,9.97 4.64,10.03 4.77,10.12 4.88,10.23 4.97,10.36 5.03,10.51 5.06,10.70 5.08,10.90"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="7.28,3.40 7.27,3.26 7.24,3.13 7.20,3.02 7.14,2.93 7.07,2.86 6.98,2.80 6.87,2.76 6.74,2.73 6.60,2.73"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.28,3.40 7.28,1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="7.28,3.40 7.29,3.16 7.33,2.96 7.40,2.77"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="7.42,3.40 7.41,3.23 7.38,3.07 7.33,2.94"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.42,3.40 7.42,1.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="7.42,3.40 7.44,3.20 7.47,3.01 7.53,2.86"/>
    </edge>
    <edge id=":C0_24" function="internal">
        <lane id=":C0_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="7.40,2.77 7.50,2.62 7.62,2.50 7.77,2.40 7.96,2.33 8.16,2.29 8.40,2.27"/>
    </edge>
    <edge id=":C0_25" function="internal">
        <lane id=":C0_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="7.33,2.94 7.26,2.83 7.17,2.74 7.06,2.67 6.93,2.62 6.77,2.59 6.60,2.58"/>
    </edge>
    <edge id=":C0_26" function="internal">
        <lane id=":C0_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="7.53,2.86 7.62,2.73 7.73,2.62 7.86,2.53 8.01,2.47 8.20,2.44 8.40,2.42"/>
    </edge>
    <edge id=":C0_6" function="internal">
        <lane id=":C0_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="8.40,2.73 8.26,2.73 8.13,2.76 8.02,2.80 7.93,2.86 7.86,2.93 7.80,3.02 7.76,3.13 7.73,3.26 7.72,3.40"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="8.40,2.73 6.60,2.73"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="8.40,2.73 8.16,2.71 7.96,2.67 7.78,2.60 7.62,2.50 7.50,2.38 7.40,2.23 7.33,2.04 7.29,1.84 7.28,1.60"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="8.40,2.58 8.23,2.59 8.07,2.62 7.94,2.67 7.83,2.74 7.74,2.83 7.67,2.94 7.62,3.07 7.59,3.23 7.58,3.40"/>
    </edge>
    <edge id=":C0_10" function="internal">
        <lane id=":C0_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="8.40,2.58 6.60,2.58"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="8.40,2.58 8.20,2.56 8.01,2.53 7.86,2.47 7.73,2.38 7.62,2.27 7.53,2.14 7.47,1.99 7.44,1.80 7.42,1.60"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="7.72,1.60 7.73,1.74 7.76,1.87 7.80,1.98 7.86,2.07 7.93,2.14 8.02,2.20 8.13,2.24 8.26,2.27 8.40,2.27"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.72,1.60 7.72,3.40"/>
    </edge>
    <edge id=":C0_14" function="internal">
        <lane id=":C0_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="7.72,1.60 7.71,1.84 7.67,2.04 7.60,2.23"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="7.58,1.60 7.59,1.77 7.62,1.93 7.67,2.06"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.58,1.60 7.58,3.40"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="7.58,1.60 7.56,1.80 7.53,1.99 7.47,2.14"/>
    </edge>
    <edge id=":C0_27" function="internal">
        <lane id=":C0_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="7.60,2.23 7.50,2.38 7.38,2.50 7.23,2.60 7.04,2.67 6.84,2.71 6.60,2.73"/>
    </edge>
    <edge id=":C0_28" function="internal">
        <lane id=":C0_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="7.67,2.06 7.74,2.17 7.83,2.26 7.94,2.33 8.07,2.38 8.23,2.41 8.40,2.42"/>
    </edge>
    <edge id=":C0_29" function="internal">
        <lane id=":C0_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="7.47,2.14 7.38,2.27 7.27,2.38 7.14,2.47 6.99,2.53 6.80,2.56 6.60,2.58"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="6.60,2.27 6.74,2.27 6.87,2.24 6.98,2.20 7.07,2.14 7.14,2.07 7.20,1.98 7.24,1.87 7.27,1.74 7.28,1.60"/>
    </edge>
    <edge id=":C0_19" function="internal">
        <lane id=":C0_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="6.60,2.27 8.40,2.27"/>
    </edge>
    <edge id=":C0_20" function="internal">
        <lane id=":C0_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="6.60,2.27 6.84,2.29 7.04,2.33 7.23,2.40 7.38,2.50 7.50,2.62 7.60,2.77 7.67,2.96 7.71,3.16 7.72,3.40"/>
    </edge>
    <edge id=":C0_21" function="internal">
        <lane id=":C0_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="6.60,2.42 6.77,2.41 6.93,2.38 7.06,2.33 7.17,2.26 7.26,2.17 7.33,2.06 7.38,1.93 7.41,1.77 7.42,1.60"/>
    </edge>
    <edge id=":C0_22" function="internal">
        <lane id=":C0_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="6.60,2.42 8.40,2.42"/>
    </edge>
    <edge id=":C0_23" function="internal">
        <lane id=":C0_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="6.60,2.42 6.80,2.44 6.99,2.47 7.14,2.53 7.27,2.62 7.38,2.73 7.47,2.86 7.53,3.01 7.56,3.20 7.58,3.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="7.28,5.90 7.27,5.76 7.24,5.63 7.20,5.52 7.14,5.43 7.07,5.36 6.98,5.30 6.87,5.26 6.74,5.23 6.60,5.22"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.28,5.90 7.28,4.10"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="7.28,5.90 7.29,5.66 7.33,5.46 7.40,5.27"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="7.42,5.90 7.41,5.73 7.38,5.57 7.33,5.44"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.42,5.90 7.42,4.10"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="7.42,5.90 7.44,5.70 7.47,5.51 7.53,5.36"/>
    </edge>
    <edge id=":C1_24" function="internal">
        <lane id=":C1_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="7.40,5.27 7.50,5.12 7.62,5.00 7.77,4.90 7.96,4.83 8.16,4.79 8.40,4.78"/>
    </edge>
    <edge id=":C1_25" function="internal">
        <lane id=":C1_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="7.33,5.44 7.26,5.33 7.17,5.24 7.06,5.17 6.93,5.12 6.77,5.09 6.60,5.08"/>
    </edge>
    <edge id=":C1_26" function="internal">
        <lane id=":C1_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="7.53,5.36 7.62,5.23 7.73,5.12 7.86,5.03 8.01,4.97 8.20,4.94 8.40,4.92"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="8.40,5.22 8.26,5.23 8.13,5.26 8.02,5.30 7.93,5.36 7.86,5.43 7.80,5.52 7.76,5.63 7.73,5.76 7.72,5.90"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="8.40,5.22 6.60,5.22"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="8.40,5.22 8.16,5.21 7.96,5.17 7.78,5.10 7.62,5.00 7.50,4.88 7.40,4.73 7.33,4.54 7.29,4.34 7.28,4.10"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="8.40,5.08 8.23,5.09 8.07,5.12 7.94,5.17 7.83,5.24 7.74,5.33 7.67,5.44 7.62,5.57 7.59,5.73 7.58,5.90"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="8.40,5.08 6.60,5.08"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="8.40,5.08 8.20,5.06 8.01,5.03 7.86,4.97 7.73,4.88 7.62,4.77 7.53,4.64 7.47,4.49 7.44,4.30 7.42,4.10"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="7.72,4.10 7.73,4.24 7.76,4.37 7.80,4.48 7.86,4.57 7.93,4.64 8.02,4.70 8.13,4.74 8.26,4.77 8.40,4.78"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.72,4.10 7.72,5.90"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="7.72,4.10 7.71,4.34 7.67,4.54 7.60,4.73"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="7.58,4.10 7.59,4.27 7.62,4.43 7.67,4.56"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.58,4.10 7.58,5.90"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="7.58,4.10 7.56,4.30 7.53,4.49 7.47,4.64"/>
    </edge>
    <edge id=":C1_27" function="internal">
        <lane id=":C1_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="7.60,4.73 7.50,4.88 7.38,5.00 7.23,5.10 7.04,5.17 6.84,5.21 6.60,5.22"/>
    </edge>
    <edge id=":C1_28" function="internal">
        <lane id=":C1_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="7.67,4.56 7.74,4.67 7.83,4.76 7.94,4.83 8.07,4.88 8.23,4.91 8.40,4.92"/>
    </edge>
    <edge id=":C1_29" function="internal">
        <lane id=":C1_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="7.47,4.64 7.38,4.77 7.27,4.88 7.14,4.97 6.99,5.03 6.80,5.06 6.60,5.08"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="6.60,4.78 6.74,4.77 6.87,4.74 6.98,4.70 7.07,4.64 7.14,4.57 7.20,4.48 7.24,4.37 7.27,4.24 7.28,4.10"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="6.60,4.78 8.40,4.78"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="6.60,4.78 6.84,4.79 7.04,4.83 7.23,4.90 7.38,5.00 7.50,5.12 7.60,5.27 7.67,5.46 7.71,5.66 7.72,5.90"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="6.60,4.92 6.77,4.91 6.93,4.88 7.06,4.83 7.17,4.76 7.26,4.67 7.33,4.56 7.38,4.43 7.41,4.27 7.42,4.10"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="6.60,4.92 8.40,4.92"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="6.60,4.92 6.80,4.94 6.99,4.97 7.14,5.03 7.27,5.12 7.38,5.23 7.47,5.36 7.53,5.51 7.56,5.70 7.58,5.90"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="7.28,8.40 7.27,8.26 7.24,8.13 7.20,8.02 7.14,7.93 7.07,7.86 6.98,7.80 6.87,7.76 6.74,7.73 6.60,7.72"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.28,8.40 7.28,6.60"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="7.28,8.40 7.29,8.16 7.33,7.96 7.40,7.78"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="7.42,8.40 7.41,8.23 7.38,8.07 7.33,7.94"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.42,8.40 7.42,6.60"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="7.42,8.40 7.44,8.20 7.47,8.01 7.53,7.86"/>
    </edge>
    <edge id=":C2_24" function="internal">
        <lane id=":C2_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="7.40,7.78 7.50,7.62 7.62,7.50 7.77,7.40 7.96,7.33 8.16,7.29 8.40,7.28"/>
    </edge>
    <edge id=":C2_25" function="internal">
        <lane id=":C2_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="7.33,7.94 7.26,7.83 7.17,7.74 7.06,7.67 6.93,7.62 6.77,7.59 6.60,7.58"/>
    </edge>
    <edge id=":C2_26" function="internal">
        <lane id=":C2_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="7.53,7.86 7.62,7.73 7.73,7.62 7.86,7.53 8.01,7.47 8.20,7.44 8.40,7.42"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="8.40,7.72 8.26,7.73 8.13,7.76 8.02,7.80 7.93,7.86 7.86,7.93 7.80,8.02 7.76,8.13 7.73,8.26 7.72,8.40"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="8.40,7.72 6.60,7.72"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="8.40,7.72 8.16,7.71 7.96,7.67 7.78,7.60 7.62,7.50 7.50,7.38 7.40,7.23 7.33,7.04 7.29,6.84 7.28,6.60"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="8.40,7.58 8.23,7.59 8.07,7.62 7.94,7.67 7.83,7.74 7.74,7.83 7.67,7.94 7.62,8.07 7.59,8.23 7.58,8.40"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="8.40,7.58 6.60,7.58"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="8.40,7.58 8.20,7.56 8.01,7.53 7.86,7.47 7.73,7.38 7.62,7.27 7.53,7.14 7.47,6.99 7.44,6.80 7.42,6.60"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="7.72,6.60 7.73,6.74 7.76,6.87 7.80,6.98 7.86,7.07 7.93,7.14 8.02,7.20 8.13,7.24 8.26,7.27 8.40,7.28"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.72,6.60 7.72,8.40"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="7.72,6.60 7.71,6.84 7.67,7.04 7.60,7.23"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="7.58,6.60 7.59,6.77 7.62,6.93 7.67,7.06"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.58,6.60 7.58,8.40"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="7.58,6.60 7.56,6.80 7.53,6.99 7.47,7.14"/>
    </edge>
    <edge id=":C2_27" function="internal">
        <lane id=":C2_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="7.60,7.23 7.50,7.38 7.38,7.50 7.23,7.60 7.04,7.67 6.84,7.71 6.60,7.72"/>
    </edge>
    <edge id=":C2_28" function="internal">
        <lane id=":C2_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="7.67,7.06 7.74,7.17 7.83,7.26 7.94,7.33 8.07,7.38 8.23,7.41 8.40,7.42"/>
    </edge>
    <edge id=":C2_29" function="internal">
        <lane id=":C2_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="7.47,7.14 7.38,7.27 7.27,7.38 7.14,7.47 6.99,7.53 6.80,7.56 6.60,7.58"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="6.60,7.28 6.74,7.27 6.87,7.24 6.98,7.20 7.07,7.14 7.14,7.07 7.20,6.98 7.24,6.87 7.27,6.74 7.28,6.60"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="6.60,7.28 8.40,7.28"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="6.60,7.28 6.84,7.29 7.04,7.33 7.23,7.40 7.38,7.50 7.50,7.62 7.60,7.77 7.67,7.96 7.71,8.16 7.72,8.40"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="6.60,7.42 6.77,7.41 6.93,7.38 7.06,7.33 7.17,7.26 7.26,7.17 7.33,7.06 7.38,6.93 7.41,6.77 7.42,6.60"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="6.60,7.42 8.40,7.42"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="6.60,7.42 6.80,7.44 6.99,7.47 7.14,7.53 7.27,7.62 7.38,7.73 7.47,7.86 7.53,8.01 7.56,8.20 7.58,8.40"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="7.28,10.90 7.27,10.76 7.24,10.63 7.20,10.52 7.14,10.43 7.07,10.36 6.98,10.30 6.87,10.26 6.74,10.23 6.60,10.22"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.28,10.90 7.28,9.10"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="7.28,10.90 7.29,10.66 7.33,10.46 7.40,10.28"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="7.42,10.90 7.41,10.73 7.38,10.57 7.33,10.44"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.42,10.90 7.42,9.10"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="7.42,10.90 7.44,10.70 7.47,10.51 7.53,10.36"/>
    </edge>
    <edge id=":C3_24" function="internal">
        <lane id=":C3_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="7.40,10.28 7.50,10.12 7.62,10.00 7.77,9.90 7.96,9.83 8.16,9.79 8.40,9.78"/>
    </edge>
    <edge id=":C3_25" function="internal">
        <lane id=":C3_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="7.33,10.44 7.26,10.33 7.17,10.24 7.06,10.17 6.93,10.12 6.77,10.09 6.60,10.07"/>
    </edge>
    <edge id=":C3_26" function="internal">
        <lane id=":C3_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="7.53,10.36 7.62,10.23 7.73,10.12 7.86,10.03 8.01,9.97 8.20,9.94 8.40,9.93"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="8.40,10.22 8.26,10.23 8.13,10.26 8.03,10.30 7.93,10.36 7.86,10.43 7.80,10.52 7.76,10.63 7.73,10.76 7.72,10.90"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="8.40,10.22 6.60,10.22"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="8.40,10.22 8.16,10.21 7.96,10.17 7.78,10.10 7.62,10.00 7.50,9.88 7.40,9.73 7.33,9.54 7.29,9.34 7.28,9.10"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="8.40,10.07 8.23,10.09 8.07,10.12 7.94,10.17 7.83,10.24 7.74,10.33 7.67,10.44 7.62,10.57 7.59,10.73 7.58,10.90"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="8.40,10.07 6.60,10.07"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="8.40,10.07 8.20,10.06 8.01,10.03 7.86,9.97 7.73,9.88 7.62,9.77 7.53,9.64 7.47,9.49 7.44,9.30 7.42,9.10"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="7.72,9.10 7.73,9.24 7.76,9.37 7.80,9.48 7.86,9.57 7.93,9.64 8.02,9.70 8.13,9.74 8.26,9.77 8.40,9.78"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.72,9.10 7.72,10.90"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="7.72,9.10 7.71,9.34 7.67,9.54 7.60,9.73"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="7.58,9.10 7.59,9.27 7.62,9.43 7.67,9.56"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.58,9.10 7.58,10.90"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="7.58,9.10 7.56,9.30 7.53,9.49 7.47,9.64"/>
    </edge>
    <edge id=":C3_27" function="internal">
        <lane id=":C3_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="7.60,9.73 7.50,9.88 7.38,10.00 7.23,10.10 7.04,10.17 6.84,10.21 6.60,10.22"/>
    </edge>
    <edge id=":C3_28" function="internal">
        <lane id=":C3_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="7.67,9.56 7.74,9.67 7.83,9.76 7.94,9.83 8.07,9.88 8.23,9.91 8.40,9.93"/>
    </edge>
    <edge id=":C3_29" function="internal">
        <lane id=":C3_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="7.47,9.64 7.38,9.77 7.27,9.88 7.14,9.97 6.99,10.03 6.80,10.06 6.60,10.07"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="6.60,9.78 6.74,9.77 6.87,9.74 6.98,9.70 7.07,9.64 7.14,9.57 7.20,9.48 7.24,9.37 7.27,9.24 7.28,9.10"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="6.60,9.78 8.40,9.78"/>
    </edge>
    <edge id=":C3_20" function="internal">
        <lane id=":C3_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="6.60,9.78 6.84,9.79 7.04,9.83 7.23,9.90 7.38,10.00 7.50,10.12 7.60,10.27 7.67,10.46 7.71,10.66 7.72,10.90"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="6.60,9.93 6.77,9.91 6.93,9.88 7.06,9.83 7.17,9.76 7.26,9.67 7.33,9.56 7.38,9.43 7.41,9.27 7.42,9.10"/>
    </edge>
    <edge id=":C3_22" function="internal">
        <lane id=":C3_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="6.60,9.93 8.40,9.93"/>
    </edge>
    <edge id=":C3_23" function="internal">
        <lane id=":C3_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="6.60,9.93 6.80,9.94 6.99,9.97 7.14,10.03 7.27,10.12 7.38,10.23 7.47,10.36 7.53,10.51 7.56,10.70 7.58,10.90"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="9.78,3.40 9.77,3.26 9.74,3.13 9.70,3.02 9.64,2.93 9.57,2.86 9.48,2.80 9.37,2.76 9.24,2.73 9.10,2.73"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.78,3.40 9.78,1.60"/>
    </edge>
    <edge id=":D0_2" function="internal">
        <lane id=":D0_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="9.78,3.40 9.79,3.16 9.83,2.96 9.90,2.77"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="9.93,3.40 9.91,3.23 9.88,3.07 9.83,2.94"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.93,3.40 9.93,1.60"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="9.93,3.40 9.94,3.20 9.97,3.01 10.03,2.86"/>
    </edge>
    <edge id=":D0_24" function="internal">
        <lane id=":D0_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="9.90,2.77 10.00,2.62 10.12,2.50 10.27,2.40 10.46,2.33 10.66,2.29 10.90,2.27"/>
    </edge>
    <edge id=":D0_25" function="internal">
        <lane id=":D0_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="9.83,2.94 9.76,2.83 9.67,2.74 9.56,2.67 9.43,2.62 9.27,2.59 9.10,2.58"/>
    </edge>
    <edge id=":D0_26" function="internal">
        <lane id=":D0_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="10.03,2.86 10.12,2.73 10.23,2.62 10.36,2.53 10.51,2.47 10.70,2.44 10.90,2.42"/>
    </edge>
    <edge id=":D0_6" function="internal">
        <lane id=":D0_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="10.90,2.73 10.76,2.73 10.63,2.76 10.52,2.80 10.43,2.86 10.36,2.93 10.30,3.02 10.26,3.13 10.23,3.26 10.22,3.40"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.90,2.73 9.10,2.73"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="10.90,2.73 10.66,2.71 10.46,2.67 10.28,2.60 10.12,2.50 10.00,2.38 9.90,2.23 9.83,2.04 9.79,1.84 9.78,1.60"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="10.90,2.58 10.73,2.59 10.57,2.62 10.44,2.67 10.33,2.74 10.24,2.83 10.17,2.94 10.12,3.07 10.09,3.23 10.07,3.40"/>
    </edge>
    <edge id=":D0_10" function="internal">
        <lane id=":D0_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.90,2.58 9.10,2.58"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="10.90,2.58 10.70,2.56 10.51,2.53 10.36,2.47 10.23,2.38 10.12,2.27 10.03,2.14 9.97,1.99 9.94,1.80 9.93,1.60"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="10.22,1.60 10.23,1.74 10.26,1.87 10.30,1.98 10.36,2.07 10.43,2.14 10.52,2.20 10.63,2.24 10.76,2.27 10.90,2.27"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.22,1.60 10.22,3.40"/>
    </edge>
    <edge id=":D0_14" function="internal">
        <lane id=":D0_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="10.22,1.60 10.21,1.84 10.17,2.04 10.10,2.23"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="10.07,1.60 10.09,1.77 10.12,1.93 10.17,2.06"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.07,1.60 10.07,3.40"/>
    </edge>
    <edge id=":D0_17" function="internal">
        <lane id=":D0_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="10.07,1.60 10.06,1.80 10.03,1.99 9.97,2.14"/>
    </edge>
    <edge id=":D0_27" function="internal">
        <lane id=":D0_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="10.10,2.23 10.00,2.38 9.88,2.50 9.73,2.60 9.54,2.67 9.34,2.71 9.10,2.73"/>
    </edge>
    <edge id=":D0_28" function="internal">
        <lane id=":D0_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="10.17,2.06 10.24,2.17 10.33,2.26 10.44,2.33 10.57,2.38 10.73,2.41 10.90,2.42"/>
    </edge>
    <edge id=":D0_29" function="internal">
        <lane id=":D0_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="9.97,2.14 9.88,2.27 9.77,2.38 9.64,2.47 9.49,2.53 9.30,2.56 9.10,2.58"/>
    </edge>
    <edge id=":D0_18" function="internal">
        <lane id=":D0_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="9.10,2.27 9.24,2.27 9.37,2.24 9.47,2.20 9.57,2.14 9.64,2.07 9.70,1.98 9.74,1.87 9.77,1.74 9.78,1.60"/>
    </edge>
    <edge id=":D0_19" function="internal">
        <lane id=":D0_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.10,2.27 10.90,2.27"/>
    </edge>
    <edge id=":D0_20" function="internal">
        <lane id=":D0_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="9.10,2.27 9.34,2.29 9.54,2.33 9.73,2.40 9.88,2.50 10.00,2.62 10.10,2.77 10.17,2.96 10.21,3.16 10.22,3.40"/>
    </edge>
    <edge id=":D0_21" function="internal">
        <lane id=":D0_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="9.10,2.42 9.27,2.41 9.43,2.38 9.56,2.33 9.67,2.26 9.76,2.17 9.83,2.06 9.88,1.93 9.91,1.77 9.93,1.60"/>
    </edge>
    <edge id=":D0_22" function="internal">
        <lane id=":D0_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.10,2.42 10.90,2.42"/>
    </edge>
    <edge id=":D0_23" function="internal">
        <lane id=":D0_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="9.10,2.42 9.30,2.44 9.49,2.47 9.64,2.53 9.77,2.62 9.88,2.73 9.97,2.86 10.03,3.01 10.06,3.20 10.07,3.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="9.78,5.90 9.77,5.76 9.74,5.63 9.70,5.52 9.64,5.43 9.57,5.36 9.48,5.30 9.37,5.26 9.24,5.23 9.10,5.22"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.78,5.90 9.78,4.10"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="9.78,5.90 9.79,5.66 9.83,5.46 9.90,5.27"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="9.93,5.90 9.91,5.73 9.88,5.57 9.83,5.44"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.93,5.90 9.93,4.10"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="9.93,5.90 9.94,5.70 9.97,5.51 10.03,5.36"/>
    </edge>
    <edge id=":D1_24" function="internal">
        <lane id=":D1_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="9.90,5.27 10.00,5.12 10.12,5.00 10.27,4.90 10.46,4.83 10.66,4.79 10.90,4.78"/>
    </edge>
    <edge id=":D1_25" function="internal">
        <lane id=":D1_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="9.83,5.44 9.76,5.33 9.67,5.24 9.56,5.17 9.43,5.12 9.27,5.09 9.10,5.08"/>
    </edge>
    <edge id=":D1_26" function="internal">
        <lane id=":D1_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="10.03,5.36 10.12,5.23 10.23,5.12 10.36,5.03 10.51,4.97 10.70,4.94 10.90,4.92"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="10.90,5.22 10.76,5.23 10.63,5.26 10.52,5.30 10.43,5.36 10.36,5.43 10.30,5.52 10.26,5.63 10.23,5.76 10.22,5.90"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.90,5.22 9.10,5.22"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="10.90,5.22 10.66,5.21 10.46,5.17 10.28,5.10 10.12,5.00 10.00,4.88 9.90,4.73 9.83,4.54 9.79,4.34 9.78,4.10"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="10.90,5.08 10.73,5.09 10.57,5.12 10.44,5.17 10.33,5.24 10.24,5.33 10.17,5.44 10.12,5.57 10.09,5.73 10.07,5.90"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.90,5.08 9.10,5.08"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="10.90,5.08 10.70,5.06 10.51,5.03 10.36,4.97 10.23,4.88 10.12,4.77 10.03,4.64 9.97,4.49 9.94,4.30 9.93,4.10"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="10.22,4.10 10.23,4.24 10.26,4.37 10.30,4.48 10.36,4.57 10.43,4.64 10.52,4.70 10.63,4.74 10.76,4.77 10.90,4.78"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.22,4.10 10.22,5.90"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="10.22,4.10 10.21,4.34 10.17,4.54 10.10,4.73"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="10.07,4.10 10.09,4.27 10.12,4.43 10.17,4.56"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.07,4.10 10.07,5.90"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="10.07,4.10 10.06,4.30 10.03,4.49 9.97,4.64"/>
    </edge>
    <edge id=":D1_27" function="internal">
        <lane id=":D1_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="10.10,4.73 10.00,4.88 9.88,5.00 9.73,5.10 9.54,5.17 9.34,5.21 9.10,5.22"/>
    </edge>
    <edge id=":D1_28" function="internal">
        <lane id=":D1_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="10.17,4.56 10.24,4.67 10.33,4.76 10.44,4.83 10.57,4.88 10.73,4.91 10.90,4.92"/>
    </edge>
    <edge id=":D1_29" function="internal">
        <lane id=":D1_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="9.97,4.64 9.88,4.77 9.77,4.88 9.64,4.97 9.49,5.03 9.30,5.06 9.10,5.08"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="9.10,4.78 9.24,4.77 9.37,4.74 9.48,4.70 9.57,4.64 9.64,4.57 9.70,4.48 9.74,4.37 9.77,4.24 9.78,4.10"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.10,4.78 10.90,4.78"/>
    </edge>
    <edge id=":D1_20" function="internal">
        <lane id=":D1_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="9.10,4.78 9.34,4.79 9.54,4.83 9.73,4.90 9.88,5.00 10.00,5.12 10.10,5.27 10.17,5.46 10.21,5.66 10.22,5.90"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="9.10,4.92 9.27,4.91 9.43,4.88 9.56,4.83 9.67,4.76 9.76,4.67 9.83,4.56 9.88,4.43 9.91,4.27 9.93,4.10"/>
    </edge>
    <edge id=":D1_22" function="internal">
        <lane id=":D1_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.10,4.92 10.90,4.92"/>
    </edge>
    <edge id=":D1_23" function="internal">
        <lane id=":D1_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="9.10,4.92 9.30,4.94 9.49,4.97 9.64,5.03 9.77,5.12 9.88,5.23 9.97,5.36 10.03,5.51 10.06,5.70 10.07,5.90"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="9.78,8.40 9.77,8.26 9.74,8.13 9.70,8.02 9.64,7.93 9.57,7.86 9.48,7.80 9.37,7.76 9.24,7.73 9.10,7.72"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.78,8.40 9.78,6.60"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="9.78,8.40 9.79,8.16 9.83,7.96 9.90,7.78"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="9.93,8.40 9.91,8.23 9.88,8.07 9.83,7.94"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.93,8.40 9.93,6.60"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="9.93,8.40 9.94,8.20 9.97,8.01 10.03,7.86"/>
    </edge>
    <edge id=":D2_24" function="internal">
        <lane id=":D2_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="9.90,7.78 10.00,7.62 10.12,7.50 10.27,7.40 10.46,7.33 10.66,7.29 10.90,7.28"/>
    </edge>
    <edge id=":D2_25" function="internal">
        <lane id=":D2_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="9.83,7.94 9.76,7.83 9.67,7.74 9.56,7.67 9.43,7.62 9.27,7.59 9.10,7.58"/>
    </edge>
    <edge id=":D2_26" function="internal">
        <lane id=":D2_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="10.03,7.86 10.12,7.73 10.23,7.62 10.36,7.53 10.51,7.47 10.70,7.44 10.90,7.42"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="10.90,7.72 10.76,7.73 10.63,7.76 10.52,7.80 10.43,7.86 10.36,7.93 10.30,8.02 10.26,8.13 10.23,8.26 10.22,8.40"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.90,7.72 9.10,7.72"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="10.90,7.72 10.66,7.71 10.46,7.67 10.28,7.60 10.12,7.50 10.00,7.38 9.90,7.23 9.83,7.04 9.79,6.84 9.78,6.60"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="10.90,7.58 10.73,7.59 10.57,7.62 10.44,7.67 10.33,7.74 10.24,7.83 10.17,7.94 10.12,8.07 10.09,8.23 10.07,8.40"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.90,7.58 9.10,7.58"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="10.90,7.58 10.70,7.56 10.51,7.53 10.36,7.47 10.23,7.38 10.12,7.27 10.03,7.14 9.97,6.99 9.94,6.80 9.93,6.60"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="10.22,6.60 10.23,6.74 10.26,6.87 10.30,6.98 10.36,7.07 10.43,7.14 10.52,7.20 10.63,7.24 10.76,7.27 10.90,7.28"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.22,6.60 10.22,8.40"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="10.22,6.60 10.21,6.84 10.17,7.04 10.10,7.23"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="10.07,6.60 10.09,6.77 10.12,6.93 10.17,7.06"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.07,6.60 10.07,8.40"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="10.07,6.60 10.06,6.80 10.03,6.99 9.97,7.14"/>
    </edge>
    <edge id=":D2_27" function="internal">
        <lane id=":D2_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="10.10,7.23 10.00,7.38 9.88,7.50 9.73,7.60 9.54,7.67 9.34,7.71 9.10,7.72"/>
    </edge>
    <edge id=":D2_28" function="internal">
        <lane id=":D2_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="10.17,7.06 10.24,7.17 10.33,7.26 10.44,7.33 10.57,7.38 10.73,7.41 10.90,7.42"/>
    </edge>
    <edge id=":D2_29" function="internal">
        <lane id=":D2_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="9.97,7.14 9.88,7.27 9.77,7.38 9.64,7.47 9.49,7.53 9.30,7.56 9.10,7.58"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="9.10,7.28 9.24,7.27 9.37,7.24 9.48,7.20 9.57,7.14 9.64,7.07 9.70,6.98 9.74,6.87 9.77,6.74 9.78,6.60"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.10,7.28 10.90,7.28"/>
    </edge>
    <edge id=":D2_20" function="internal">
        <lane id=":D2_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="9.10,7.28 9.34,7.29 9.54,7.33 9.73,7.40 9.88,7.50 10.00,7.62 10.10,7.77 10.17,7.96 10.21,8.16 10.22,8.40"/>
    </edge>
    <edge id=":D2_21" function="internal">
        <lane id=":D2_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="9.10,7.42 9.27,7.41 9.43,7.38 9.56,7.33 9.67,7.26 9.76,7.17 9.83,7.06 9.88,6.93 9.91,6.77 9.93,6.60"/>
    </edge>
    <edge id=":D2_22" function="internal">
        <lane id=":D2_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.10,7.42 10.90,7.42"/>
    </edge>
    <edge id=":D2_23" function="internal">
        <lane id=":D2_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="9.10,7.42 9.30,7.44 9.49,7.47 9.64,7.53 9.77,7.62 9.88,7.73 9.97,7.86 10.03,8.01 10.06,8.20 10.07,8.40"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="1.00" length="1.09" width="0.15" shape="9.78,10.90 9.77,10.76 9.74,10.63 9.70,10.52 9.64,10.43 9.57,10.36 9.48,10.30 9.37,10.26 9.24,10.23 9.10,10.22"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.78,10.90 9.78,9.10"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="1.00" length="0.64" width="0.15" shape="9.78,10.90 9.79,10.66 9.83,10.46 9.90,10.28"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="1.00" length="0.47" width="0.15" shape="9.93,10.90 9.91,10.73 9.88,10.57 9.83,10.44"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.93,10.90 9.93,9.10"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="9.93,10.90 9.94,10.70 9.97,10.51 10.03,10.36"/>
    </edge>
    <edge id=":D3_24" function="internal">
        <lane id=":D3_24_0" index="0" speed="1.00" length="1.18" width="0.15" shape="9.90,10.28 10.00,10.12 10.12,10.00 10.27,9.90 10.46,9.83 10.66,9.79 10.90,9.78"/>
    </edge>
    <edge id=":D3_25" function="internal">
        <lane id=":D3_25_0" index="0" speed="1.00" length="0.87" width="0.15" shape="9.83,10.44 9.76,10.33 9.67,10.24 9.56,10.17 9.43,10.12 9.27,10.09 9.10,10.07"/>
    </edge>
    <edge id=":D3_26" function="internal">
        <lane id=":D3_26_0" index="0" speed="1.00" length="1.02" width="0.15" shape="10.03,10.36 10.12,10.23 10.23,10.12 10.36,10.03 10.51,9.97 10.70,9.94 10.90,9.93"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="1.00" length="1.09" width="0.15" shape="10.90,10.22 10.76,10.23 10.63,10.26 10.53,10.30 10.43,10.36 10.36,10.43 10.30,10.52 10.26,10.63 10.23,10.76 10.22,10.90"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.90,10.22 9.10,10.22"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="1.00" length="1.82" width="0.15" shape="10.90,10.22 10.66,10.21 10.46,10.17 10.28,10.10 10.12,10.00 10.00,9.88 9.90,9.73 9.83,9.54 9.79,9.34 9.78,9.10"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="1.00" length="1.34" width="0.15" shape="10.90,10.07 10.73,10.09 10.57,10.12 10.44,10.17 10.33,10.24 10.24,10.33 10.17,10.44 10.12,10.57 10.09,10.73 10.07,10.90"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.90,10.07 9.10,10.07"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="1.00" length="1.58" width="0.15" shape="10.90,10.07 10.70,10.06 10.51,10.03 10.36,9.97 10.23,9.88 10.12,9.77 10.03,9.64 9.97,9.49 9.94,9.30 9.93,9.10"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="10.22,9.10 10.23,9.24 10.26,9.37 10.30,9.47 10.36,9.57 10.43,9.64 10.52,9.70 10.63,9.74 10.76,9.77 10.90,9.78"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.22,9.10 10.22,10.90"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="1.00" length="0.64" width="0.15" shape="10.22,9.10 10.21,9.34 10.17,9.54 10.10,9.73"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="1.00" length="0.47" width="0.15" shape="10.07,9.10 10.09,9.27 10.12,9.43 10.17,9.56"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="10.07,9.10 10.07,10.90"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" speed="1.00" length="0.56" width="0.15" shape="10.07,9.10 10.06,9.30 10.03,9.49 9.97,9.64"/>
    </edge>
    <edge id=":D3_27" function="internal">
        <lane id=":D3_27_0" index="0" speed="1.00" length="1.18" width="0.15" shape="10.10,9.73 10.00,9.88 9.88,10.00 9.73,10.10 9.54,10.17 9.34,10.21 9.10,10.22"/>
    </edge>
    <edge id=":D3_28" function="internal">
        <lane id=":D3_28_0" index="0" speed="1.00" length="0.87" width="0.15" shape="10.17,9.56 10.24,9.67 10.33,9.76 10.44,9.83 10.57,9.88 10.73,9.91 10.90,9.93"/>
    </edge>
    <edge id=":D3_29" function="internal">
        <lane id=":D3_29_0" index="0" speed="1.00" length="1.02" width="0.15" shape="9.97,9.64 9.88,9.77 9.77,9.88 9.64,9.97 9.49,10.03 9.30,10.06 9.10,10.07"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="1.00" length="1.09" width="0.15" shape="9.10,9.78 9.24,9.77 9.37,9.74 9.48,9.70 9.57,9.64 9.64,9.57 9.70,9.48 9.74,9.37 9.77,9.24 9.78,9.10"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.10,9.78 10.90,9.78"/>
    </edge>
    <edge id=":D3_20" function="internal">
        <lane id=":D3_20_0" index="0" speed="1.00" length="1.82" width="0.15" shape="9.10,9.78 9.34,9.79 9.54,9.83 9.73,9.90 9.88,10.00 10.00,10.12 10.10,10.27 10.17,10.46 10.21,10.66 10.22,10.90"/>
    </edge>
    <edge id=":D3_21" function="internal">
        <lane id=":D3_21_0" index="0" speed="1.00" length="1.34" width="0.15" shape="9.10,9.93 9.27,9.91 9.43,9.88 9.56,9.83 9.67,9.76 9.76,9.67 9.83,9.56 9.88,9.43 9.91,9.27 9.93,9.10"/>
    </edge>
    <edge id=":D3_22" function="internal">
        <lane id=":D3_22_0" index="0" speed="1.00" length="1.80" width="0.15" shape="9.10,9.93 10.90,9.93"/>
    </edge>
    <edge id=":D3_23" function="internal">
        <lane id=":D3_23_0" index="0" speed="1.00" length="1.58" width="0.15" shape="9.10,9.93 9.30,9.94 9.49,9.97 9.64,10.03 9.77,10.12 9.88,10.23 9.97,10.36 10.03,10.51 10.06,10.70 10.07,10.90"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="2.73,3.40 2.73,4.10"/>
        <lane id="A0A1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="2.58,3.40 2.58,4.10"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="1.00" length="0.70" width="0.15" shape="3.40,2.27 4.10,2.27"/>
        <lane id="A0B0_1" index="1" speed="1.00" length="0.70" width="0.15" shape="3.40,2.42 4.10,2.42"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" speed="1.00" length="1.60" width="0.15" shape="2.27,1.60 2.27,0.00"/>
        <lane id="A0bottom0_1" index="1" speed="1.00" length="1.60" width="0.15" shape="2.42,1.60 2.42,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" speed="1.00" length="1.60" width="0.15" shape="1.60,2.73 0.00,2.73"/>
        <lane id="A0left0_1" index="1" speed="1.00" length="1.60" width="0.15" shape="1.60,2.58 0.00,2.58"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="1.00" length="0.70" width="0.15" shape="2.27,4.10 2.27,3.40"/>
        <lane id="A1A0_1" index="1" speed="1.00" length="0.70" width="0.15" shape="2.42,4.10 2.42,3.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="2.73,5.90 2.73,6.60"/>
        <lane id="A1A2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="2.58,5.90 2.58,6.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="3.40,4.78 4.10,4.78"/>
        <lane id="A1B1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="3.40,4.92 4.10,4.92"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" speed="1.00" length="1.60" width="0.15" shape="1.60,5.22 0.00,5.22"/>
        <lane id="A1left1_1" index="1" speed="1.00" length="1.60" width="0.15" shape="1.60,5.08 0.00,5.08"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="2.27,6.60 2.27,5.90"/>
        <lane id="A2A1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="2.42,6.60 2.42,5.90"/>
    </edge>
    <edge id="A2A3" from="A2" to="A3" priority="-1">
        <lane id="A2A3_0" index="0" speed="1.00" length="0.70" width="0.15" shape="2.73,8.40 2.73,9.10"/>
        <lane id="A2A3_1" index="1" speed="1.00" length="0.70" width="0.15" shape="2.58,8.40 2.58,9.10"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="3.40,7.28 4.10,7.28"/>
        <lane id="A2B2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="3.40,7.42 4.10,7.42"/>
    </edge>
    <edge id="A2left2" from="A2" to="left2" priority="-1">
        <lane id="A2left2_0" index="0" speed="1.00" length="1.60" width="0.15" shape="1.60,7.72 0.00,7.72"/>
        <lane id="A2left2_1" index="1" speed="1.00" length="1.60" width="0.15" shape="1.60,7.58 0.00,7.58"/>
    </edge>
    <edge id="A3A2" from="A3" to="A2" priority="-1">
        <lane id="A3A2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="2.27,9.10 2.27,8.40"/>
        <lane id="A3A2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="2.42,9.10 2.42,8.40"/>
    </edge>
    <edge id="A3B3" from="A3" to="B3" priority="-1">
        <lane id="A3B3_0" index="0" speed="1.00" length="0.70" width="0.15" shape="3.40,9.78 4.10,9.78"/>
        <lane id="A3B3_1" index="1" speed="1.00" length="0.70" width="0.15" shape="3.40,9.93 4.10,9.93"/>
    </edge>
    <edge id="A3left3" from="A3" to="left3" priority="-1">
        <lane id="A3left3_0" index="0" speed="1.00" length="1.60" width="0.15" shape="1.60,10.22 0.00,10.22"/>
        <lane id="A3left3_1" index="1" speed="1.00" length="1.60" width="0.15" shape="1.60,10.07 0.00,10.07"/>
    </edge>
    <edge id="A3top0" from="A3" to="top0" priority="-1">
        <lane id="A3top0_0" index="0" speed="1.00" length="1.60" width="0.15" shape="2.73,10.90 2.73,12.50"/>
        <lane id="A3top0_1" index="1" speed="1.00" length="1.60" width="0.15" shape="2.58,10.90 2.58,12.50"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="1.00" length="0.70" width="0.15" shape="4.10,2.73 3.40,2.73"/>
        <lane id="B0A0_1" index="1" speed="1.00" length="0.70" width="0.15" shape="4.10,2.58 3.40,2.58"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="5.22,3.40 5.22,4.10"/>
        <lane id="B0B1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="5.08,3.40 5.08,4.10"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="1.00" length="0.70" width="0.15" shape="5.90,2.27 6.60,2.27"/>
        <lane id="B0C0_1" index="1" speed="1.00" length="0.70" width="0.15" shape="5.90,2.42 6.60,2.42"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" speed="1.00" length="1.60" width="0.15" shape="4.78,1.60 4.78,0.00"/>
        <lane id="B0bottom1_1" index="1" speed="1.00" length="1.60" width="0.15" shape="4.92,1.60 4.92,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="4.10,5.22 3.40,5.22"/>
        <lane id="B1A1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="4.10,5.08 3.40,5.08"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="1.00" length="0.70" width="0.15" shape="4.78,4.10 4.78,3.40"/>
        <lane id="B1B0_1" index="1" speed="1.00" length="0.70" width="0.15" shape="4.92,4.10 4.92,3.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="5.22,5.90 5.22,6.60"/>
        <lane id="B1B2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="5.08,5.90 5.08,6.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="5.90,4.78 6.60,4.78"/>
        <lane id="B1C1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="5.90,4.92 6.60,4.92"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="4.10,7.72 3.40,7.72"/>
        <lane id="B2A2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="4.10,7.58 3.40,7.58"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="4.78,6.60 4.78,5.90"/>
        <lane id="B2B1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="4.92,6.60 4.92,5.90"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="1.00" length="0.70" width="0.15" shape="5.22,8.40 5.22,9.10"/>
        <lane id="B2B3_1" index="1" speed="1.00" length="0.70" width="0.15" shape="5.08,8.40 5.08,9.10"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="5.90,7.28 6.60,7.28"/>
        <lane id="B2C2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="5.90,7.42 6.60,7.42"/>
    </edge>
    <edge id="B3A3" from="B3" to="A3" priority="-1">
        <lane id="B3A3_0" index="0" speed="1.00" length="0.70" width="0.15" shape="4.10,10.22 3.40,10.22"/>
        <lane id="B3A3_1" index="1" speed="1.00" length="0.70" width="0.15" shape="4.10,10.07 3.40,10.07"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="4.78,9.10 4.78,8.40"/>
        <lane id="B3B2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="4.92,9.10 4.92,8.40"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="1.00" length="0.70" width="0.15" shape="5.90,9.78 6.60,9.78"/>
        <lane id="B3C3_1" index="1" speed="1.00" length="0.70" width="0.15" shape="5.90,9.93 6.60,9.93"/>
    </edge>
    <edge id="B3top1" from="B3" to="top1" priority="-1">
        <lane id="B3top1_0" index="0" speed="1.00" length="1.60" width="0.15" shape="5.22,10.90 5.22,12.50"/>
        <lane id="B3top1_1" index="1" speed="1.00" length="1.60" width="0.15" shape="5.08,10.90 5.08,12.50"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="1.00" length="0.70" width="0.15" shape="6.60,2.73 5.90,2.73"/>
        <lane id="C0B0_1" index="1" speed="1.00" length="0.70" width="0.15" shape="6.60,2.58 5.90,2.58"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="7.72,3.40 7.72,4.10"/>
        <lane id="C0C1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="7.58,3.40 7.58,4.10"/>
    </edge>
    <edge id="C0D0" from="C0" to="D0" priority="-1">
        <lane id="C0D0_0" index="0" speed="1.00" length="0.70" width="0.15" shape="8.40,2.27 9.10,2.27"/>
        <lane id="C0D0_1" index="1" speed="1.00" length="0.70" width="0.15" shape="8.40,2.42 9.10,2.42"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" speed="1.00" length="1.60" width="0.15" shape="7.28,1.60 7.28,0.00"/>
        <lane id="C0bottom2_1" index="1" speed="1.00" length="1.60" width="0.15" shape="7.42,1.60 7.42,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="6.60,5.22 5.90,5.22"/>
        <lane id="C1B1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="6.60,5.08 5.90,5.08"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="1.00" length="0.70" width="0.15" shape="7.28,4.10 7.28,3.40"/>
        <lane id="C1C0_1" index="1" speed="1.00" length="0.70" width="0.15" shape="7.42,4.10 7.42,3.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="7.72,5.90 7.72,6.60"/>
        <lane id="C1C2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="7.58,5.90 7.58,6.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="8.40,4.78 9.10,4.78"/>
        <lane id="C1D1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="8.40,4.92 9.10,4.92"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="6.60,7.72 5.90,7.72"/>
        <lane id="C2B2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="6.60,7.58 5.90,7.58"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="7.28,6.60 7.28,5.90"/>
        <lane id="C2C1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="7.42,6.60 7.42,5.90"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="1.00" length="0.70" width="0.15" shape="7.72,8.40 7.72,9.10"/>
        <lane id="C2C3_1" index="1" speed="1.00" length="0.70" width="0.15" shape="7.58,8.40 7.58,9.10"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="8.40,7.28 9.10,7.28"/>
        <lane id="C2D2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="8.40,7.42 9.10,7.42"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="1.00" length="0.70" width="0.15" shape="6.60,10.22 5.90,10.22"/>
        <lane id="C3B3_1" index="1" speed="1.00" length="0.70" width="0.15" shape="6.60,10.07 5.90,10.07"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="7.28,9.10 7.28,8.40"/>
        <lane id="C3C2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="7.42,9.10 7.42,8.40"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="1.00" length="0.70" width="0.15" shape="8.40,9.78 9.10,9.78"/>
        <lane id="C3D3_1" index="1" speed="1.00" length="0.70" width="0.15" shape="8.40,9.93 9.10,9.93"/>
    </edge>
    <edge id="C3top2" from="C3" to="top2" priority="-1">
        <lane id="C3top2_0" index="0" speed="1.00" length="1.60" width="0.15" shape="7.72,10.90 7.72,12.50"/>
        <lane id="C3top2_1" index="1" speed="1.00" length="1.60" width="0.15" shape="7.58,10.90 7.58,12.50"/>
    </edge>
    <edge id="D0C0" from="D0" to="C0" priority="-1">
        <lane id="D0C0_0" index="0" speed="1.00" length="0.70" width="0.15" shape="9.10,2.73 8.40,2.73"/>
        <lane id="D0C0_1" index="1" speed="1.00" length="0.70" width="0.15" shape="9.10,2.58 8.40,2.58"/>
    </edge>
    <edge id="D0D1" from="D0" to="D1" priority="-1">
        <lane id="D0D1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="10.22,3.40 10.22,4.10"/>
        <lane id="D0D1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="10.07,3.40 10.07,4.10"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" speed="1.00" length="1.60" width="0.15" shape="9.78,1.60 9.78,0.00"/>
        <lane id="D0bottom3_1" index="1" speed="1.00" length="1.60" width="0.15" shape="9.93,1.60 9.93,0.00"/>
    </edge>
    <edge id="D0right0" from="D0" to="right0" priority="-1">
        <lane id="D0right0_0" index="0" speed="1.00" length="1.60" width="0.15" shape="10.90,2.27 12.50,2.27"/>
        <lane id="D0right0_1" index="1" speed="1.00" length="1.60" width="0.15" shape="10.90,2.42 12.50,2.42"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="9.10,5.22 8.40,5.22"/>
        <lane id="D1C1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="9.10,5.08 8.40,5.08"/>
    </edge>
    <edge id="D1D0" from="D1" to="D0" priority="-1">
        <lane id="D1D0_0" index="0" speed="1.00" length="0.70" width="0.15" shape="9.78,4.10 9.78,3.40"/>
        <lane id="D1D0_1" index="1" speed="1.00" length="0.70" width="0.15" shape="9.93,4.10 9.93,3.40"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="10.22,5.90 10.22,6.60"/>
        <lane id="D1D2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="10.07,5.90 10.07,6.60"/>
    </edge>
    <edge id="D1right1" from="D1" to="right1" priority="-1">
        <lane id="D1right1_0" index="0" speed="1.00" length="1.60" width="0.15" shape="10.90,4.78 12.50,4.78"/>
        <lane id="D1right1_1" index="1" speed="1.00" length="1.60" width="0.15" shape="10.90,4.92 12.50,4.92"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="9.10,7.72 8.40,7.72"/>
        <lane id="D2C2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="9.10,7.58 8.40,7.58"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="1.00" length="0.70" width="0.15" shape="9.78,6.60 9.78,5.90"/>
        <lane id="D2D1_1" index="1" speed="1.00" length="0.70" width="0.15" shape="9.93,6.60 9.93,5.90"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="1.00" length="0.70" width="0.15" shape="10.22,8.40 10.22,9.10"/>
        <lane id="D2D3_1" index="1" speed="1.00" length="0.70" width="0.15" shape="10.07,8.40 10.07,9.10"/>
    </edge>
    <edge id="D2right2" from="D2" to="right2" priority="-1">
        <lane id="D2right2_0" index="0" speed="1.00" length="1.60" width="0.15" shape="10.90,7.28 12.50,7.28"/>
        <lane id="D2right2_1" index="1" speed="1.00" length="1.60" width="0.15" shape="10.90,7.42 12.50,7.42"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="1.00" length="0.70" width="0.15" shape="9.10,10.22 8.40,10.22"/>
        <lane id="D3C3_1" index="1" speed="1.00" length="0.70" width="0.15" shape="9.10,10.07 8.40,10.07"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="1.00" length="0.70" width="0.15" shape="9.78,9.10 9.78,8.40"/>
        <lane id="D3D2_1" index="1" speed="1.00" length="0.70" width="0.15" shape="9.93,9.10 9.93,8.40"/>
    </edge>
    <edge id="D3right3" from="D3" to="right3" priority="-1">
        <lane id="D3right3_0" index="0" speed="1.00" length="1.60" width="0.15" shape="10.90,9.78 12.50,9.78"/>
        <lane id="D3right3_1" index="1" speed="1.00" length="1.60" width="0.15" shape="10.90,9.93 12.50,9.93"/>
    </edge>
    <edge id="D3top3" from="D3" to="top3" priority="-1">
        <lane id="D3top3_0" index="0" speed="1.00" length="1.60" width="0.15" shape="10.22,10.90 10.22,12.50"/>
        <lane id="D3top3_1" index="1" speed="1.00" length="1.60" width="0.15" shape="10.07,10.90 10.07,12.50"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="A0" priority="-1">
        <lane id="bottom0A0_0" index="0" speed="1.00" length="1.60" width="0.15" shape="2.73,0.00 2.73,1.60"/>
        <lane id="bottom0A0_1" index="1" speed="1.00" length="1.60" width="0.15" shape="2.58,0.00 2.58,1.60"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="B0" priority="-1">
        <lane id="bottom1B0_0" index="0" speed="1.00" length="1.60" width="0.15" shape="5.22,0.00 5.22,1.60"/>
        <lane id="bottom1B0_1" index="1" speed="1.00" length="1.60" width="0.15" shape="5.08,0.00 5.08,1.60"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="C0" priority="-1">
        <lane id="bottom2C0_0" index="0" speed="1.00" length="1.60" width="0.15" shape="7.72,0.00 7.72,1.60"/>
        <lane id="bottom2C0_1" index="1" speed="1.00" length="1.60" width="0.15" shape="7.58,0.00 7.58,1.60"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="D0" priority="-1">
        <lane id="bottom3D0_0" index="0" speed="1.00" length="1.60" width="0.15" shape="10.22,0.00 10.22,1.60"/>
        <lane id="bottom3D0_1" index="1" speed="1.00" length="1.60" width="0.15" shape="10.07,0.00 10.07,1.60"/>
    </edge>
    <edge id="left0A0" from="left0" to="A0" priority="-1">
        <lane id="left0A0_0" index="0" speed="1.00" length="1.60" width="0.15" shape="0.00,2.27 1.60,2.27"/>
        <lane id="left0A0_1" index="1" speed="1.00" length="1.60" width="0.15" shape="0.00,2.42 1.60,2.42"/>
    </edge>
    <edge id="left1A1" from="left1" to="A1" priority="-1">
        <lane id="left1A1_0" index="0" speed="1.00" length="1.60" width="0.15" shape="0.00,4.78 1.60,4.78"/>
        <lane id="left1A1_1" index="1" speed="1.00" length="1.60" width="0.15" shape="0.00,4.92 1.60,4.92"/>
    </edge>
    <edge id="left2A2" from="left2" to="A2" priority="-1">
        <lane id="left2A2_0" index="0" speed="1.00" length="1.60" width="0.15" shape="0.00,7.28 1.60,7.28"/>
        <lane id="left2A2_1" index="1" speed="1.00" length="1.60" width="0.15" shape="0.00,7.42 1.60,7.42"/>
    </edge>
    <edge id="left3A3" from="left3" to="A3" priority="-1">
        <lane id="left3A3_0" index="0" speed="1.00" length="1.60" width="0.15" shape="0.00,9.78 1.60,9.78"/>
        <lane id="left3A3_1" index="1" speed="1.00" length="1.60" width="0.15" shape="0.00,9.93 1.60,9.93"/>
    </edge>
    <edge id="right0D0" from="right0" to="D0" priority="-1">
        <lane id="right0D0_0" index="0" speed="1.00" length="1.60" width="0.15" shape="12.50,2.73 10.90,2.73"/>
        <lane id="right0D0_1" index="1" speed="1.00" length="1.60" width="0.15" shape="12.50,2.58 10.90,2.58"/>
    </edge>
    <edge id="right1D1" from="right1" to="D1" priority="-1">
        <lane id="right1D1_0" index="0" speed="1.00" length="1.60" width="0.15" shape="12.50,5.22 10.90,5.22"/>
        <lane id="right1D1_1" index="1" speed="1.00" length="1.60" width="0.15" shape="12.50,5.08 10.90,5.08"/>
    </edge>
    <edge id="right2D2" from="right2" to="D2" priority="-1">
        <lane id="right2D2_0" index="0" speed="1.00" length="1.60" width="0.15" shape="12.50,7.72 10.90,7.72"/>
        <lane id="right2D2_1" index="1" speed="1.00" length="1.60" width="0.15" shape="12.50,7.58 10.90,7.58"/>
    </edge>
    <edge id="right3D3" from="right3" to="D3" priority="-1">
        <lane id="right3D3_0" index="0" speed="1.00" length="1.60" width="0.15" shape="12.50,10.22 10.90,10.22"/>
        <lane id="right3D3_1" index="1" speed="1.00" length="1.60" width="0.15" shape="12.50,10.07 10.90,10.07"/>
    </edge>
    <edge id="top0A3" from="top0" to="A3" priority="-1">
        <lane id="top0A3_0" index="0" speed="1.00" length="1.60" width="0.15" shape="2.27,12.50 2.27,10.90"/>
        <lane id="top0A3_1" index="1" speed="1.00" length="1.60" width="0.15" shape="2.42,12.50 2.42,10.90"/>
    </edge>
    <edge id="top1B3" from="top1" to="B3" priority="-1">
        <lane id="top1B3_0" index="0" speed="1.00" length="1.60" width="0.15" shape="4.78,12.50 4.78,10.90"/>
        <lane id="top1B3_1" index="1" speed="1.00" length="1.60" width="0.15" shape="4.92,12.50 4.92,10.90"/>
    </edge>
    <edge id="top2C3" from="top2" to="C3" priority="-1">
        <lane id="top2C3_0" index="0" speed="1.00" length="1.60" width="0.15" shape="7.28,12.50 7.28,10.90"/>
        <lane id="top2C3_1" index="1" speed="1.00" length="1.60" width="0.15" shape="7.42,12.50 7.42,10.90"/>
    </edge>
    <edge id="top3D3" from="top3" to="D3" priority="-1">
        <lane id="top3D3_0" index="0" speed="1.00" length="1.60" width="0.15" shape="9.78,12.50 9.78,10.90"/>
        <lane id="top3D3_1" index="1" speed="1.00" length="1.60" width="0.15" shape="9.93,12.50 9.93,10.90"/>
    </edge>

    <junction id="A0" type="priority" x="2.50" y="2.50" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1 bottom0A0_0 bottom0A0_1 left0A0_0 left0A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_24_0 :A0_25_0 :A0_4_0 :A0_26_0 :A0_6_0 :A0_7_0 :A0_8_0 :A0_9_0 :A0_10_0 :A0_11_0 :A0_12_0 :A0_13_0 :A0_27_0 :A0_28_0 :A0_16_0 :A0_29_0 :A0_18_0 :A0_19_0 :A0_20_0 :A0_21_0 :A0_22_0 :A0_23_0" shape="2.20,3.40 2.80,3.40 2.82,3.20 2.84,3.12 2.88,3.04 2.92,2.98 2.98,2.92 3.04,2.88 3.12,2.84 3.20,2.82 3.30,2.80 3.40,2.80 3.40,2.20 3.20,2.18 3.12,2.16 3.04,2.12 2.98,2.08 2.92,2.02 2.88,1.96 2.84,1.88 2.82,1.80 2.80,1.70 2.80,1.60 2.20,1.60 2.18,1.80 2.16,1.88 2.12,1.96 2.08,2.02 2.02,2.08 1.96,2.12 1.88,2.16 1.80,2.18 1.70,2.20 1.60,2.20 1.60,2.80 1.80,2.82 1.88,2.84 1.96,2.88 2.02,2.92 2.08,2.98 2.12,3.04 2.16,3.12 2.18,3.20 2.20,3.30" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="2.50" y="5.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1 left1A1_0 left1A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_24_0 :A1_25_0 :A1_4_0 :A1_26_0 :A1_6_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_27_0 :A1_28_0 :A1_16_0 :A1_29_0 :A1_18_0 :A1_19_0 :A1_20_0 :A1_21_0 :A1_22_0 :A1_23_0" shape="2.20,5.90 2.80,5.90 2.82,5.70 2.84,5.62 2.88,5.54 2.92,5.48 2.98,5.42 3.04,5.38 3.12,5.34 3.20,5.32 3.30,5.30 3.40,5.30 3.40,4.70 3.20,4.68 3.12,4.66 3.04,4.62 2.98,4.58 2.92,4.52 2.88,4.46 2.84,4.38 2.82,4.30 2.80,4.20 2.80,4.10 2.20,4.10 2.18,4.30 2.16,4.38 2.12,4.46 2.08,4.52 2.02,4.58 1.96,4.62 1.88,4.66 1.80,4.68 1.70,4.70 1.60,4.70 1.60,5.30 1.80,5.32 1.88,5.34 1.96,5.38 2.02,5.42 2.08,5.48 2.12,5.54 2.16,5.62 2.18,5.70 2.20,5.80" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="2.50" y="7.50" incLanes="A3A2_0 A3A2_1 B2A2_0 B2A2_1 A1A2_0 A1A2_1 left2A2_0 left2A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_24_0 :A2_25_0 :A2_4_0 :A2_26_0 :A2_6_0 :A2_7_0 :A2_8_0 :A2_9_0 :A2_10_0 :A2_11_0 :A2_12_0 :A2_13_0 :A2_27_0 :A2_28_0 :A2_16_0 :A2_29_0 :A2_18_0 :A2_19_0 :A2_20_0 :A2_21_0 :A2_22_0 :A2_23_0" shape="2.20,8.40 2.80,8.40 2.82,8.20 2.84,8.12 2.88,8.04 2.92,7.98 2.98,7.92 3.04,7.88 3.12,7.84 3.20,7.82 3.30,7.80 3.40,7.80 3.40,7.20 3.20,7.18 3.12,7.16 3.04,7.12 2.98,7.08 2.92,7.02 2.88,6.96 2.84,6.88 2.82,6.80 2.80,6.70 2.80,6.60 2.20,6.60 2.18,6.80 2.16,6.88 2.12,6.96 2.08,7.02 2.02,7.08 1.96,7.12 1.88,7.16 1.80,7.18 1.70,7.20 1.60,7.20 1.60,7.80 1.80,7.82 1.88,7.84 1.96,7.88 2.02,7.92 2.08,7.98 2.12,8.04 2.16,8.12 2.18,8.20 2.20,8.30" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="A3" type="priority" x="2.50" y="10.00" incLanes="top0A3_0 top0A3_1 B3A3_0 B3A3_1 A2A3_0 A2A3_1 left3A3_0 left3A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_24_0 :A3_25_0 :A3_4_0 :A3_26_0 :A3_6_0 :A3_7_0 :A3_8_0 :A3_9_0 :A3_10_0 :A3_11_0 :A3_12_0 :A3_13_0 :A3_27_0 :A3_28_0 :A3_16_0 :A3_29_0 :A3_18_0 :A3_19_0 :A3_20_0 :A3_21_0 :A3_22_0 :A3_23_0" shape="2.20,10.90 2.80,10.90 2.82,10.70 2.84,10.62 2.88,10.54 2.92,10.48 2.98,10.42 3.04,10.38 3.12,10.34 3.20,10.32 3.30,10.30 3.40,10.30 3.40,9.70 3.20,9.68 3.12,9.66 3.04,9.62 2.98,9.58 2.92,9.52 2.88,9.46 2.84,9.38 2.82,9.30 2.80,9.20 2.80,9.10 2.20,9.10 2.18,9.30 2.16,9.38 2.12,9.46 2.08,9.52 2.02,9.58 1.96,9.62 1.88,9.66 1.80,9.68 1.70,9.70 1.60,9.70 1.60,10.30 1.80,10.32 1.88,10.34 1.96,10.38 2.02,10.42 2.08,10.48 2.12,10.54 2.16,10.62 2.18,10.70 2.20,10.80" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="5.00" y="2.50" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 bottom1B0_0 bottom1B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_24_0 :B0_25_0 :B0_4_0 :B0_26_0 :B0_6_0 :B0_7_0 :B0_8_0 :B0_9_0 :B0_10_0 :B0_11_0 :B0_12_0 :B0_13_0 :B0_27_0 :B0_28_0 :B0_16_0 :B0_29_0 :B0_18_0 :B0_19_0 :B0_20_0 :B0_21_0 :B0_22_0 :B0_23_0" shape="4.70,3.40 5.30,3.40 5.32,3.20 5.34,3.12 5.38,3.04 5.42,2.98 5.48,2.92 5.54,2.88 5.62,2.84 5.70,2.82 5.80,2.80 5.90,2.80 5.90,2.20 5.70,2.18 5.62,2.16 5.54,2.12 5.48,2.08 5.42,2.02 5.38,1.96 5.34,1.88 5.32,1.80 5.30,1.70 5.30,1.60 4.70,1.60 4.68,1.80 4.66,1.88 4.62,1.96 4.58,2.02 4.52,2.08 4.46,2.12 4.38,2.16 4.30,2.18 4.20,2.20 4.10,2.20 4.10,2.80 4.30,2.82 4.38,2.84 4.46,2.88 4.52,2.92 4.58,2.98 4.62,3.04 4.66,3.12 4.68,3.20 4.70,3.30" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="5.00" y="5.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_24_0 :B1_25_0 :B1_4_0 :B1_26_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0 :B1_12_0 :B1_13_0 :B1_27_0 :B1_28_0 :B1_16_0 :B1_29_0 :B1_18_0 :B1_19_0 :B1_20_0 :B1_21_0 :B1_22_0 :B1_23_0" shape="4.70,5.90 5.30,5.90 5.32,5.70 5.34,5.62 5.38,5.54 5.42,5.48 5.48,5.42 5.54,5.38 5.62,5.34 5.70,5.32 5.80,5.30 5.90,5.30 5.90,4.70 5.70,4.68 5.62,4.66 5.54,4.62 5.48,4.58 5.42,4.52 5.38,4.46 5.34,4.38 5.32,4.30 5.30,4.20 5.30,4.10 4.70,4.10 4.68,4.30 4.66,4.38 4.62,4.46 4.58,4.52 4.52,4.58 4.46,4.62 4.38,4.66 4.30,4.68 4.20,4.70 4.10,4.70 4.10,5.30 4.30,5.32 4.38,5.34 4.46,5.38 4.52,5.42 4.58,5.48 4.62,5.54 4.66,5.62 4.68,5.70 4.70,5.80" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="5.00" y="7.50" incLanes="B3B2_0 B3B2_1 C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_24_0 :B2_25_0 :B2_4_0 :B2_26_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0 :B2_12_0 :B2_13_0 :B2_27_0 :B2_28_0 :B2_16_0 :B2_29_0 :B2_18_0 :B2_19_0 :B2_20_0 :B2_21_0 :B2_22_0 :B2_23_0" shape="4.70,8.40 5.30,8.40 5.32,8.20 5.34,8.12 5.38,8.04 5.42,7.98 5.48,7.92 5.54,7.88 5.62,7.84 5.70,7.82 5.80,7.80 5.90,7.80 5.90,7.20 5.70,7.18 5.62,7.16 5.54,7.12 5.48,7.08 5.42,7.02 5.38,6.96 5.34,6.88 5.32,6.80 5.30,6.70 5.30,6.60 4.70,6.60 4.68,6.80 4.66,6.88 4.62,6.96 4.58,7.02 4.52,7.08 4.46,7.12 4.38,7.16 4.30,7.18 4.20,7.20 4.10,7.20 4.10,7.80 4.30,7.82 4.38,7.84 4.46,7.88 4.52,7.92 4.58,7.98 4.62,8.04 4.66,8.12 4.68,8.20 4.70,8.30" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="5.00" y="10.00" incLanes="top1B3_0 top1B3_1 C3B3_0 C3B3_1 B2B3_0 B2B3_1 A3B3_0 A3B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_24_0 :B3_25_0 :B3_4_0 :B3_26_0 :B3_6_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0 :B3_12_0 :B3_13_0 :B3_27_0 :B3_28_0 :B3_16_0 :B3_29_0 :B3_18_0 :B3_19_0 :B3_20_0 :B3_21_0 :B3_22_0 :B3_23_0" shape="4.70,10.90 5.30,10.90 5.32,10.70 5.34,10.62 5.38,10.54 5.42,10.48 5.48,10.42 5.54,10.38 5.62,10.34 5.70,10.32 5.80,10.30 5.90,10.30 5.90,9.70 5.70,9.68 5.62,9.66 5.54,9.62 5.48,9.58 5.42,9.52 5.38,9.46 5.34,9.38 5.32,9.30 5.30,9.20 5.30,9.10 4.70,9.10 4.68,9.30 4.66,9.38 4.62,9.46 4.58,9.52 4.52,9.58 4.46,9.62 4.38,9.66 4.30,9.68 4.20,9.70 4.10,9.70 4.10,10.30 4.30,10.32 4.38,10.34 4.46,10.38 4.52,10.42 4.58,10.48 4.62,10.54 4.66,10.62 4.68,10.70 4.70,10.80" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="7.50" y="2.50" incLanes="C1C0_0 C1C0_1 D0C0_0 D0C0_1 bottom2C0_0 bottom2C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_24_0 :C0_25_0 :C0_4_0 :C0_26_0 :C0_6_0 :C0_7_0 :C0_8_0 :C0_9_0 :C0_10_0 :C0_11_0 :C0_12_0 :C0_13_0 :C0_27_0 :C0_28_0 :C0_16_0 :C0_29_0 :C0_18_0 :C0_19_0 :C0_20_0 :C0_21_0 :C0_22_0 :C0_23_0" shape="7.20,3.40 7.80,3.40 7.82,3.20 7.84,3.12 7.88,3.04 7.92,2.98 7.98,2.92 8.04,2.88 8.12,2.84 8.20,2.82 8.30,2.80 8.40,2.80 8.40,2.20 8.20,2.18 8.12,2.16 8.04,2.12 7.98,2.08 7.92,2.02 7.88,1.96 7.84,1.88 7.82,1.80 7.80,1.70 7.80,1.60 7.20,1.60 7.18,1.80 7.16,1.88 7.12,1.96 7.08,2.02 7.02,2.08 6.96,2.12 6.88,2.16 6.80,2.18 6.70,2.20 6.60,2.20 6.60,2.80 6.80,2.82 6.88,2.84 6.96,2.88 7.02,2.92 7.08,2.98 7.12,3.04 7.16,3.12 7.18,3.20 7.20,3.30" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="7.50" y="5.00" incLanes="C2C1_0 C2C1_1 D1C1_0 D1C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_24_0 :C1_25_0 :C1_4_0 :C1_26_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_12_0 :C1_13_0 :C1_27_0 :C1_28_0 :C1_16_0 :C1_29_0 :C1_18_0 :C1_19_0 :C1_20_0 :C1_21_0 :C1_22_0 :C1_23_0" shape="7.20,5.90 7.80,5.90 7.82,5.70 7.84,5.62 7.88,5.54 7.92,5.48 7.98,5.42 8.04,5.38 8.12,5.34 8.20,5.32 8.30,5.30 8.40,5.30 8.40,4.70 8.20,4.68 8.12,4.66 8.04,4.62 7.98,4.58 7.92,4.52 7.88,4.46 7.84,4.38 7.82,4.30 7.80,4.20 7.80,4.10 7.20,4.10 7.18,4.30 7.16,4.38 7.12,4.46 7.08,4.52 7.02,4.58 6.96,4.62 6.88,4.66 6.80,4.68 6.70,4.70 6.60,4.70 6.60,5.30 6.80,5.32 6.88,5.34 6.96,5.38 7.02,5.42 7.08,5.48 7.12,5.54 7.16,5.62 7.18,5.70 7.20,5.80" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="7.50" y="7.50" incLanes="C3C2_0 C3C2_1 D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_24_0 :C2_25_0 :C2_4_0 :C2_26_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_11_0 :C2_12_0 :C2_13_0 :C2_27_0 :C2_28_0 :C2_16_0 :C2_29_0 :C2_18_0 :C2_19_0 :C2_20_0 :C2_21_0 :C2_22_0 :C2_23_0" shape="7.20,8.40 7.80,8.40 7.82,8.20 7.84,8.12 7.88,8.04 7.92,7.98 7.98,7.92 8.04,7.88 8.12,7.84 8.20,7.82 8.30,7.80 8.40,7.80 8.40,7.20 8.20,7.18 8.12,7.16 8.04,7.12 7.98,7.08 7.92,7.02 7.88,6.96 7.84,6.88 7.82,6.80 7.80,6.70 7.80,6.60 7.20,6.60 7.18,6.80 7.16,6.88 7.12,6.96 7.08,7.02 7.02,7.08 6.96,7.12 6.88,7.16 6.80,7.18 6.70,7.20 6.60,7.20 6.60,7.80 6.80,7.82 6.88,7.84 6.96,7.88 7.02,7.92 7.08,7.98 7.12,8.04 7.16,8.12 7.18,8.20 7.20,8.30" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="7.50" y="10.00" incLanes="top2C3_0 top2C3_1 D3C3_0 D3C3_1 C2C3_0 C2C3_1 B3C3_0 B3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_24_0 :C3_25_0 :C3_4_0 :C3_26_0 :C3_6_0 :C3_7_0 :C3_8_0 :C3_9_0 :C3_10_0 :C3_11_0 :C3_12_0 :C3_13_0 :C3_27_0 :C3_28_0 :C3_16_0 :C3_29_0 :C3_18_0 :C3_19_0 :C3_20_0 :C3_21_0 :C3_22_0 :C3_23_0" shape="7.20,10.90 7.80,10.90 7.82,10.70 7.84,10.62 7.88,10.54 7.92,10.48 7.98,10.42 8.04,10.38 8.12,10.34 8.20,10.32 8.30,10.30 8.40,10.30 8.40,9.70 8.20,9.68 8.12,9.66 8.04,9.62 7.98,9.58 7.92,9.52 7.88,9.46 7.84,9.38 7.82,9.30 7.80,9.20 7.80,9.10 7.20,9.10 7.18,9.30 7.16,9.38 7.12,9.46 7.08,9.52 7.02,9.58 6.96,9.62 6.88,9.66 6.80,9.68 6.70,9.70 6.60,9.70 6.60,10.30 6.80,10.32 6.88,10.34 6.96,10.38 7.02,10.42 7.08,10.48 7.12,10.54 7.16,10.62 7.18,10.70 7.20,10.80" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="D0" type="priority" x="10.00" y="2.50" incLanes="D1D0_0 D1D0_1 right0D0_0 right0D0_1 bottom3D0_0 bottom3D0_1 C0D0_0 C0D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_24_0 :D0_25_0 :D0_4_0 :D0_26_0 :D0_6_0 :D0_7_0 :D0_8_0 :D0_9_0 :D0_10_0 :D0_11_0 :D0_12_0 :D0_13_0 :D0_27_0 :D0_28_0 :D0_16_0 :D0_29_0 :D0_18_0 :D0_19_0 :D0_20_0 :D0_21_0 :D0_22_0 :D0_23_0" shape="9.70,3.40 10.30,3.40 10.32,3.20 10.34,3.12 10.38,3.04 10.42,2.98 10.48,2.92 10.54,2.88 10.62,2.84 10.70,2.82 10.80,2.80 10.90,2.80 10.90,2.20 10.70,2.18 10.62,2.16 10.54,2.12 10.48,2.08 10.42,2.02 10.38,1.96 10.34,1.88 10.32,1.80 10.30,1.70 10.30,1.60 9.70,1.60 9.68,1.80 9.66,1.88 9.62,1.96 9.58,2.02 9.52,2.08 9.46,2.12 9.38,2.16 9.30,2.18 9.20,2.20 9.10,2.20 9.10,2.80 9.30,2.82 9.38,2.84 9.46,2.88 9.52,2.92 9.58,2.98 9.62,3.04 9.66,3.12 9.68,3.20 9.70,3.30" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="D1" type="priority" x="10.00" y="5.00" incLanes="D2D1_0 D2D1_1 right1D1_0 right1D1_1 D0D1_0 D0D1_1 C1D1_0 C1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_24_0 :D1_25_0 :D1_4_0 :D1_26_0 :D1_6_0 :D1_7_0 :D1_8_0 :D1_9_0 :D1_10_0 :D1_11_0 :D1_12_0 :D1_13_0 :D1_27_0 :D1_28_0 :D1_16_0 :D1_29_0 :D1_18_0 :D1_19_0 :D1_20_0 :D1_21_0 :D1_22_0 :D1_23_0" shape="9.70,5.90 10.30,5.90 10.32,5.70 10.34,5.62 10.38,5.54 10.42,5.48 10.48,5.42 10.54,5.38 10.62,5.34 10.70,5.32 10.80,5.30 10.90,5.30 10.90,4.70 10.70,4.68 10.62,4.66 10.54,4.62 10.48,4.58 10.42,4.52 10.38,4.46 10.34,4.38 10.32,4.30 10.30,4.20 10.30,4.10 9.70,4.10 9.68,4.30 9.66,4.38 9.62,4.46 9.58,4.52 9.52,4.58 9.46,4.62 9.38,4.66 9.30,4.68 9.20,4.70 9.10,4.70 9.10,5.30 9.30,5.32 9.38,5.34 9.46,5.38 9.52,5.42 9.58,5.48 9.62,5.54 9.66,5.62 9.68,5.70 9.70,5.80" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="10.00" y="7.50" incLanes="D3D2_0 D3D2_1 right2D2_0 right2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_24_0 :D2_25_0 :D2_4_0 :D2_26_0 :D2_6_0 :D2_7_0 :D2_8_0 :D2_9_0 :D2_10_0 :D2_11_0 :D2_12_0 :D2_13_0 :D2_27_0 :D2_28_0 :D2_16_0 :D2_29_0 :D2_18_0 :D2_19_0 :D2_20_0 :D2_21_0 :D2_22_0 :D2_23_0" shape="9.70,8.40 10.30,8.40 10.32,8.20 10.34,8.12 10.38,8.04 10.42,7.98 10.48,7.92 10.54,7.88 10.62,7.84 10.70,7.82 10.80,7.80 10.90,7.80 10.90,7.20 10.70,7.18 10.62,7.16 10.54,7.12 10.48,7.08 10.42,7.02 10.38,6.96 10.34,6.88 10.32,6.80 10.30,6.70 10.30,6.60 9.70,6.60 9.68,6.80 9.66,6.88 9.62,6.96 9.58,7.02 9.52,7.08 9.46,7.12 9.38,7.16 9.30,7.18 9.20,7.20 9.10,7.20 9.10,7.80 9.30,7.82 9.38,7.84 9.46,7.88 9.52,7.92 9.58,7.98 9.62,8.04 9.66,8.12 9.68,8.20 9.70,8.30" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="10.00" y="10.00" incLanes="top3D3_0 top3D3_1 right3D3_0 right3D3_1 D2D3_0 D2D3_1 C3D3_0 C3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_24_0 :D3_25_0 :D3_4_0 :D3_26_0 :D3_6_0 :D3_7_0 :D3_8_0 :D3_9_0 :D3_10_0 :D3_11_0 :D3_12_0 :D3_13_0 :D3_27_0 :D3_28_0 :D3_16_0 :D3_29_0 :D3_18_0 :D3_19_0 :D3_20_0 :D3_21_0 :D3_22_0 :D3_23_0" shape="9.70,10.90 10.30,10.90 10.32,10.70 10.34,10.62 10.38,10.54 10.42,10.48 10.48,10.42 10.54,10.38 10.62,10.34 10.70,10.32 10.80,10.30 10.90,10.30 10.90,9.70 10.70,9.68 10.62,9.66 10.54,9.62 10.48,9.58 10.42,9.52 10.38,9.46 10.34,9.38 10.32,9.30 10.30,9.20 10.30,9.10 9.70,9.10 9.68,9.30 9.66,9.38 9.62,9.46 9.58,9.52 9.52,9.58 9.46,9.62 9.38,9.66 9.30,9.68 9.20,9.70 9.10,9.70 9.10,10.30 9.30,10.32 9.38,10.34 9.46,10.38 9.52,10.42 9.58,10.48 9.62,10.54 9.66,10.62 9.68,10.70 9.70,10.80" radius="0.60">
        <request index="0"  response="000000000000000000000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="000000000000000000000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="000000011011000000010000" foes="110110011011110110011000" cont="1"/>
        <request index="3"  response="000000000000000000000110" foes="000000100100010010000110" cont="1"/>
        <request index="4"  response="000000000000000000000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="000000011011000000000000" foes="110110011011110110000000" cont="1"/>
        <request index="6"  response="000000010010000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000110110000000111111" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011110110010000110110" foes="011011110110011000110110" cont="0"/>
        <request index="9"  response="000000010010000110000000" foes="100100010010000110000000" cont="0"/>
        <request index="10" response="000000110110000000111111" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011110110000000110110" foes="011011110110000000110110" cont="0"/>
        <request index="12" response="000000000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="000000000000000000000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="000000010000000000011011" foes="110110011000110110011011" cont="1"/>
        <request index="15" response="000000000110000000000000" foes="010010000110000000100100" cont="1"/>
        <request index="16" response="000000000000000000000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="000000000000000000011011" foes="110110000000110110011011" cont="1"/>
        <request index="18" response="000000000000000000010010" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000111111000000110110" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000110110011011110110" foes="011000110110011011110110" cont="0"/>
        <request index="21" response="000110000000000000010010" foes="000110000000100100010010" cont="0"/>
        <request index="22" response="000000111111000000110110" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000110110011011110110" foes="000000110110011011110110" cont="0"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="2.50" y="0.00" incLanes="A0bottom0_0 A0bottom0_1" intLanes="" shape="2.50,0.00 2.20,0.00 2.50,0.00" fringe="outer"/>
    <junction id="bottom1" type="dead_end" x="5.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1" intLanes="" shape="5.00,0.00 4.70,0.00 5.00,0.00" fringe="outer"/>
    <junction id="bottom2" type="dead_end" x="7.50" y="0.00" incLanes="C0bottom2_0 C0bottom2_1" intLanes="" shape="7.50,0.00 7.20,0.00 7.50,0.00" fringe="outer"/>
    <junction id="bottom3" type="dead_end" x="10.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1" intLanes="" shape="10.00,0.00 9.70,0.00 10.00,0.00" fringe="outer"/>
    <junction id="left0" type="dead_end" x="0.00" y="2.50" incLanes="A0left0_0 A0left0_1" intLanes="" shape="0.00,2.50 0.00,2.80 0.00,2.50" fringe="outer"/>
    <junction id="left1" type="dead_end" x="0.00" y="5.00" incLanes="A1left1_0 A1left1_1" intLanes="" shape="0.00,5.00 0.00,5.30 0.00,5.00" fringe="outer"/>
    <junction id="left2" type="dead_end" x="0.00" y="7.50" incLanes="A2left2_0 A2left2_1" intLanes="" shape="0.00,7.50 0.00,7.80 0.00,7.50" fringe="outer"/>
    <junction id="left3" type="dead_end" x="0.00" y="10.00" incLanes="A3left3_0 A3left3_1" intLanes="" shape="0.00,10.00 0.00,10.30 0.00,10.00" fringe="outer"/>
    <junction id="right0" type="dead_end" x="12.50" y="2.50" incLanes="D0right0_0 D0right0_1" intLanes="" shape="12.50,2.50 12.50,2.20 12.50,2.50" fringe="outer"/>
    <junction id="right1" type="dead_end" x="12.50" y="5.00" incLanes="D1right1_0 D1right1_1" intLanes="" shape="12.50,5.00 12.50,4.70 12.50,5.00" fringe="outer"/>
    <junction id="right2" type="dead_end" x="12.50" y="7.50" incLanes="D2right2_0 D2right2_1" intLanes="" shape="12.50,7.50 12.50,7.20 12.50,7.50" fringe="outer"/>
    <junction id="right3" type="dead_end" x="12.50" y="10.00" incLanes="D3right3_0 D3right3_1" intLanes="" shape="12.50,10.00 12.50,9.70 12.50,10.00" fringe="outer"/>
    <junction id="top0" type="dead_end" x="2.50" y="12.50" incLanes="A3top0_0 A3top0_1" intLanes="" shape="2.50,12.50 2.80,12.50 2.50,12.50" fringe="outer"/>
    <junction id="top1" type="dead_end" x="5.00" y="12.50" incLanes="B3top1_0 B3top1_1" intLanes="" shape="5.00,12.50 5.30,12.50 5.00,12.50" fringe="outer"/>
    <junction id="top2" type="dead_end" x="7.50" y="12.50" incLanes="C3top2_0 C3top2_1" intLanes="" shape="7.50,12.50 7.80,12.50 7.50,12.50" fringe="outer"/>
    <junction id="top3" type="dead_end" x="10.00" y="12.50" incLanes="D3top3_0 D3top3_1" intLanes="" shape="10.00,12.50 10.30,12.50 10.00,12.50" fringe="outer"/>

    <junction id=":A0_24_0" type="internal" x="2.40" y="2.77" incLanes=":A0_2_0 bottom0A0_0 bottom0A0_1" intLanes=":A0_4_0 :A0_7_0 :A0_8_0 :A0_10_0 :A0_11_0 :A0_12_0 :A0_13_0 :A0_15_0 :A0_16_0 :A0_19_0 :A0_20_0 :A0_22_0 :A0_23_0"/>
    <junction id=":A0_25_0" type="internal" x="2.33" y="2.94" incLanes=":A0_3_0 A1A0_0" intLanes=":A0_1_0 :A0_2_0 :A0_7_0 :A0_10_0 :A0_14_0 :A0_17_0"/>
    <junction id=":A0_26_0" type="internal" x="2.53" y="2.86" incLanes=":A0_5_0 bottom0A0_0 bottom0A0_1" intLanes=":A0_7_0 :A0_8_0 :A0_10_0 :A0_11_0 :A0_12_0 :A0_13_0 :A0_15_0 :A0_16_0 :A0_19_0 :A0_20_0 :A0_22_0 :A0_23_0"/>
    <junction id=":A0_27_0" type="internal" x="2.60" y="2.23" incLanes=":A0_14_0 A1A0_0 A1A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_3_0 :A0_4_0 :A0_7_0 :A0_8_0 :A0_10_0 :A0_11_0 :A0_16_0 :A0_19_0 :A0_20_0 :A0_22_0 :A0_23_0"/>
    <junction id=":A0_28_0" type="internal" x="2.67" y="2.06" incLanes=":A0_15_0 bottom0A0_0" intLanes=":A0_2_0 :A0_5_0 :A0_13_0 :A0_14_0 :A0_19_0 :A0_22_0"/>
    <junction id=":A0_29_0" type="internal" x="2.47" y="2.14" incLanes=":A0_17_0 A1A0_0 A1A0_1" intLanes=":A0_0_0 :A0_1_0 :A0_3_0 :A0_4_0 :A0_7_0 :A0_8_0 :A0_10_0 :A0_11_0 :A0_19_0 :A0_20_0 :A0_22_0 :A0_23_0"/>
    <junction id=":A1_24_0" type="internal" x="2.40" y="5.27" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_4_0 :A1_7_0 :A1_8_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_15_0 :A1_16_0 :A1_19_0 :A1_20_0 :A1_22_0 :A1_23_0"/>
    <junction id=":A1_25_0" type="internal" x="2.33" y="5.44" incLanes=":A1_3_0 A2A1_0" intLanes=":A1_1_0 :A1_2_0 :A1_7_0 :A1_10_0 :A1_14_0 :A1_17_0"/>
    <junction id=":A1_26_0" type="internal" x="2.53" y="5.36" incLanes=":A1_5_0 A0A1_0 A0A1_1" intLanes=":A1_7_0 :A1_8_0 :A1_10_0 :A1_11_0 :A1_12_0 :A1_13_0 :A1_15_0 :A1_16_0 :A1_19_0 :A1_20_0 :A1_22_0 :A1_23_0"/>
    <junction id=":A1_27_0" type="internal" x="2.60" y="4.73" incLanes=":A1_14_0 A2A1_0 A2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_3_0 :A1_4_0 :A1_7_0 :A1_8_0 :A1_10_0 :A1_11_0 :A1_16_0 :A1_19_0 :A1_20_0 :A1_22_0 :A1_23_0"/>
    <junction id=":A1_28_0" type="internal" x="2.67" y="4.56" incLanes=":A1_15_0 A0A1_0" intLanes=":A1_2_0 :A1_5_0 :A1_13_0 :A1_14_0 :A1_19_0 :A1_22_0"/>
    <junction id=":A1_29_0" type="internal" x="2.47" y="4.64" incLanes=":A1_17_0 A2A1_0 A2A1_1" intLanes=":A1_0_0 :A1_1_0 :A1_3_0 :A1_4_0 :A1_7_0 :A1_8_0 :A1_10_0 :A1_11_0 :A1_19_0 :A1_20_0 :A1_22_0 :A1_23_0"/>
    <junction id=":A2_24_0" type="internal" x="2.40" y="7.78" incLanes=":A2_2_0 A1A2_0 A1A2_1" intLanes=":A2_4_0 :A2_7_0 :A2_8_0 :A2_10_0 :A2_11_0 :A2_12_0 :A2_13_0 :A2_15_0 :A2_16_0 :A2_19_0 :A2_20_0 :A2_22_0 :A2_23_0"/>
    <junction id=":A2_25_0" type="internal" x="2.33" y="7.94" incLanes=":A2_3_0 A3A2_0" intLanes=":A2_1_0 :A2_2_0 :A2_7_0 :A2_10_0 :A2_14_0 :A2_17_0"/>
    <junction id=":A2_26_0" type="internal" x="2.53" y="7.86" incLanes=":A2_5_0 A1A2_0 A1A2_1" intLanes=":A2_7_0 :A2_8_0 :A2_10_0 :A2_11_0 :A2_12_0 :A2_13_0 :A2_15_0 :A2_16_0 :A2_19_0 :A2_20_0 :A2_22_0 :A2_23_0"/>
    <junction id=":A2_27_0" type="internal" x="2.60" y="7.23" incLanes=":A2_14_0 A3A2_0 A3A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_3_0 :A2_4_0 :A2_7_0 :A2_8_0 :A2_10_0 :A2_11_0 :A2_16_0 :A2_19_0 :A2_20_0 :A2_22_0 :A2_23_0"/>
    <junction id=":A2_28_0" type="internal" x="2.67" y="7.06" incLanes=":A2_15_0 A1A2_0" intLanes=":A2_2_0 :A2_5_0 :A2_13_0 :A2_14_0 :A2_19_0 :A2_22_0"/>
    <junction id=":A2_29_0" type="internal" x="2.47" y="7.14" incLanes=":A2_17_0 A3A2_0 A3A2_1" intLanes=":A2_0_0 :A2_1_0 :A2_3_0 :A2_4_0 :A2_7_0 :A2_8_0 :A2_10_0 :A2_11_0 :A2_19_0 :A2_20_0 :A2_22_0 :A2_23_0"/>
    <junction id=":A3_24_0" type="internal" x="2.40" y="10.28" incLanes=":A3_2_0 A2A3_0 A2A3_1" intLanes=":A3_4_0 :A3_7_0 :A3_8_0 :A3_10_0 :A3_11_0 :A3_12_0 :A3_13_0 :A3_15_0 :A3_16_0 :A3_19_0 :A3_20_0 :A3_22_0 :A3_23_0"/>
    <junction id=":A3_25_0" type="internal" x="2.33" y="10.44" incLanes=":A3_3_0 top0A3_0" intLanes=":A3_1_0 :A3_2_0 :A3_7_0 :A3_10_0 :A3_14_0 :A3_17_0"/>
    <junction id=":A3_26_0" type="internal" x="2.53" y="10.36" incLanes=":A3_5_0 A2A3_0 A2A3_1" intLanes=":A3_7_0 :A3_8_0 :A3_10_0 :A3_11_0 :A3_12_0 :A3_13_0 :A3_15_0 :A3_16_0 :A3_19_0 :A3_20_0 :A3_22_0 :A3_23_0"/>
    <junction id=":A3_27_0" type="internal" x="2.60" y="9.73" incLanes=":A3_14_0 top0A3_0 top0A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_3_0 :A3_4_0 :A3_7_0 :A3_8_0 :A3_10_0 :A3_11_0 :A3_16_0 :A3_19_0 :A3_20_0 :A3_22_0 :A3_23_0"/>
    <junction id=":A3_28_0" type="internal" x="2.67" y="9.56" incLanes=":A3_15_0 A2A3_0" intLanes=":A3_2_0 :A3_5_0 :A3_13_0 :A3_14_0 :A3_19_0 :A3_22_0"/>
    <junction id=":A3_29_0" type="internal" x="2.47" y="9.64" incLanes=":A3_17_0 top0A3_0 top0A3_1" intLanes=":A3_0_0 :A3_1_0 :A3_3_0 :A3_4_0 :A3_7_0 :A3_8_0 :A3_10_0 :A3_11_0 :A3_19_0 :A3_20_0 :A3_22_0 :A3_23_0"/>
    <junction id=":B0_24_0" type="internal" x="4.90" y="2.77" incLanes=":B0_2_0 bottom1B0_0 bottom1B0_1" intLanes=":B0_4_0 :B0_7_0 :B0_8_0 :B0_10_0 :B0_11_0 :B0_12_0 :B0_13_0 :B0_15_0 :B0_16_0 :B0_19_0 :B0_20_0 :B0_22_0 :B0_23_0"/>
    <junction id=":B0_25_0" type="internal" x="4.83" y="2.94" incLanes=":B0_3_0 B1B0_0" intLanes=":B0_1_0 :B0_2_0 :B0_7_0 :B0_10_0 :B0_14_0 :B0_17_0"/>
    <junction id=":B0_26_0" type="internal" x="5.03" y="2.86" incLanes=":B0_5_0 bottom1B0_0 bottom1B0_1" intLanes=":B0_7_0 :B0_8_0 :B0_10_0 :B0_11_0 :B0_12_0 :B0_13_0 :B0_15_0 :B0_16_0 :B0_19_0 :B0_20_0 :B0_22_0 :B0_23_0"/>
    <junction id=":B0_27_0" type="internal" x="5.10" y="2.23" incLanes=":B0_14_0 B1B0_0 B1B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_3_0 :B0_4_0 :B0_7_0 :B0_8_0 :B0_10_0 :B0_11_0 :B0_16_0 :B0_19_0 :B0_20_0 :B0_22_0 :B0_23_0"/>
    <junction id=":B0_28_0" type="internal" x="5.17" y="2.06" incLanes=":B0_15_0 bottom1B0_0" intLanes=":B0_2_0 :B0_5_0 :B0_13_0 :B0_14_0 :B0_19_0 :B0_22_0"/>
    <junction id=":B0_29_0" type="internal" x="4.97" y="2.14" incLanes=":B0_17_0 B1B0_0 B1B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_3_0 :B0_4_0 :B0_7_0 :B0_8_0 :B0_10_0 :B0_11_0 :B0_19_0 :B0_20_0 :B0_22_0 :B0_23_0"/>
    <junction id=":B1_24_0" type="internal" x="4.90" y="5.27" incLanes=":B1_2_0 B0B1_0 B0B1_1" intLanes=":B1_4_0 :B1_7_0 :B1_8_0 :B1_10_0 :B1_11_0 :B1_12_0 :B1_13_0 :B1_15_0 :B1_16_0 :B1_19_0 :B1_20_0 :B1_22_0 :B1_23_0"/>
    <junction id=":B1_25_0" type="internal" x="4.83" y="5.44" incLanes=":B1_3_0 B2B1_0" intLanes=":B1_1_0 :B1_2_0 :B1_7_0 :B1_10_0 :B1_14_0 :B1_17_0"/>
    <junction id=":B1_26_0" type="internal" x="5.03" y="5.36" incLanes=":B1_5_0 B0B1_0 B0B1_1" intLanes=":B1_7_0 :B1_8_0 :B1_10_0 :B1_11_0 :B1_12_0 :B1_13_0 :B1_15_0 :B1_16_0 :B1_19_0 :B1_20_0 :B1_22_0 :B1_23_0"/>
    <junction id=":B1_27_0" type="internal" x="5.10" y="4.73" incLanes=":B1_14_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0 :B1_10_0 :B1_11_0 :B1_16_0 :B1_19_0 :B1_20_0 :B1_22_0 :B1_23_0"/>
    <junction id=":B1_28_0" type="internal" x="5.17" y="4.56" incLanes=":B1_15_0 B0B1_0" intLanes=":B1_2_0 :B1_5_0 :B1_13_0 :B1_14_0 :B1_19_0 :B1_22_0"/>
    <junction id=":B1_29_0" type="internal" x="4.97" y="4.64" incLanes=":B1_17_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_3_0 :B1_4_0 :B1_7_0 :B1_8_0 :B1_10_0 :B1_11_0 :B1_19_0 :B1_20_0 :B1_22_0 :B1_23_0"/>
    <junction id=":B2_24_0" type="internal" x="4.90" y="7.78" incLanes=":B2_2_0 B1B2_0 B1B2_1" intLanes=":B2_4_0 :B2_7_0 :B2_8_0 :B2_10_0 :B2_11_0 :B2_12_0 :B2_13_0 :B2_15_0 :B2_16_0 :B2_19_0 :B2_20_0 :B2_22_0 :B2_23_0"/>
    <junction id=":B2_25_0" type="internal" x="4.83" y="7.94" incLanes=":B2_3_0 B3B2_0" intLanes=":B2_1_0 :B2_2_0 :B2_7_0 :B2_10_0 :B2_14_0 :B2_17_0"/>
    <junction id=":B2_26_0" type="internal" x="5.03" y="7.86" incLanes=":B2_5_0 B1B2_0 B1B2_1" intLanes=":B2_7_0 :B2_8_0 :B2_10_0 :B2_11_0 :B2_12_0 :B2_13_0 :B2_15_0 :B2_16_0 :B2_19_0 :B2_20_0 :B2_22_0 :B2_23_0"/>
    <junction id=":B2_27_0" type="internal" x="5.10" y="7.23" incLanes=":B2_14_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_3_0 :B2_4_0 :B2_7_0 :B2_8_0 :B2_10_0 :B2_11_0 :B2_16_0 :B2_19_0 :B2_20_0 :B2_22_0 :B2_23_0"/>
    <junction id=":B2_28_0" type="internal" x="5.17" y="7.06" incLanes=":B2_15_0 B1B2_0" intLanes=":B2_2_0 :B2_5_0 :B2_13_0 :B2_14_0 :B2_19_0 :B2_22_0"/>
    <junction id=":B2_29_0" type="internal" x="4.97" y="7.14" incLanes=":B2_17_0 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_1_0 :B2_3_0 :B2_4_0 :B2_7_0 :B2_8_0 :B2_10_0 :B2_11_0 :B2_19_0 :B2_20_0 :B2_22_0 :B2_23_0"/>
    <junction id=":B3_24_0" type="internal" x="4.90" y="10.28" incLanes=":B3_2_0 B2B3_0 B2B3_1" intLanes=":B3_4_0 :B3_7_0 :B3_8_0 :B3_10_0 :B3_11_0 :B3_12_0 :B3_13_0 :B3_15_0 :B3_16_0 :B3_19_0 :B3_20_0 :B3_22_0 :B3_23_0"/>
    <junction id=":B3_25_0" type="internal" x="4.83" y="10.44" incLanes=":B3_3_0 top1B3_0" intLanes=":B3_1_0 :B3_2_0 :B3_7_0 :B3_10_0 :B3_14_0 :B3_17_0"/>
    <junction id=":B3_26_0" type="internal" x="5.03" y="10.36" incLanes=":B3_5_0 B2B3_0 B2B3_1" intLanes=":B3_7_0 :B3_8_0 :B3_10_0 :B3_11_0 :B3_12_0 :B3_13_0 :B3_15_0 :B3_16_0 :B3_19_0 :B3_20_0 :B3_22_0 :B3_23_0"/>
    <junction id=":B3_27_0" type="internal" x="5.10" y="9.73" incLanes=":B3_14_0 top1B3_0 top1B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_3_0 :B3_4_0 :B3_7_0 :B3_8_0 :B3_10_0 :B3_11_0 :B3_16_0 :B3_19_0 :B3_20_0 :B3_22_0 :B3_23_0"/>
    <junction id=":B3_28_0" type="internal" x="5.17" y="9.56" incLanes=":B3_15_0 B2B3_0" intLanes=":B3_2_0 :B3_5_0 :B3_13_0 :B3_14_0 :B3_19_0 :B3_22_0"/>
    <junction id=":B3_29_0" type="internal" x="4.97" y="9.64" incLanes=":B3_17_0 top1B3_0 top1B3_1" intLanes=":B3_0_0 :B3_1_0 :B3_3_0 :B3_4_0 :B3_7_0 :B3_8_0 :B3_10_0 :B3_11_0 :B3_19_0 :B3_20_0 :B3_22_0 :B3_23_0"/>
    <junction id=":C0_24_0" type="internal" x="7.40" y="2.77" incLanes=":C0_2_0 bottom2C0_0 bottom2C0_1" intLanes=":C0_4_0 :C0_7_0 :C0_8_0 :C0_10_0 :C0_11_0 :C0_12_0 :C0_13_0 :C0_15_0 :C0_16_0 :C0_19_0 :C0_20_0 :C0_22_0 :C0_23_0"/>
    <junction id=":C0_25_0" type="internal" x="7.33" y="2.94" incLanes=":C0_3_0 C1C0_0" intLanes=":C0_1_0 :C0_2_0 :C0_7_0 :C0_10_0 :C0_14_0 :C0_17_0"/>
    <junction id=":C0_26_0" type="internal" x="7.53" y="2.86" incLanes=":C0_5_0 bottom2C0_0 bottom2C0_1" intLanes=":C0_7_0 :C0_8_0 :C0_10_0 :C0_11_0 :C0_12_0 :C0_13_0 :C0_15_0 :C0_16_0 :C0_19_0 :C0_20_0 :C0_22_0 :C0_23_0"/>
    <junction id=":C0_27_0" type="internal" x="7.60" y="2.23" incLanes=":C0_14_0 C1C0_0 C1C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_3_0 :C0_4_0 :C0_7_0 :C0_8_0 :C0_10_0 :C0_11_0 :C0_16_0 :C0_19_0 :C0_20_0 :C0_22_0 :C0_23_0"/>
    <junction id=":C0_28_0" type="internal" x="7.67" y="2.06" incLanes=":C0_15_0 bottom2C0_0" intLanes=":C0_2_0 :C0_5_0 :C0_13_0 :C0_14_0 :C0_19_0 :C0_22_0"/>
    <junction id=":C0_29_0" type="internal" x="7.47" y="2.14" incLanes=":C0_17_0 C1C0_0 C1C0_1" intLanes=":C0_0_0 :C0_1_0 :C0_3_0 :C0_4_0 :C0_7_0 :C0_8_0 :C0_10_0 :C0_11_0 :C0_19_0 :C0_20_0 :C0_22_0 :C0_23_0"/>
    <junction id=":C1_24_0" type="internal" x="7.40" y="5.27" incLanes=":C1_2_0 C0C1_0 C0C1_1" intLanes=":C1_4_0 :C1_7_0 :C1_8_0 :C1_10_0 :C1_11_0 :C1_12_0 :C1_13_0 :C1_15_0 :C1_16_0 :C1_19_0 :C1_20_0 :C1_22_0 :C1_23_0"/>
    <junction id=":C1_25_0" type="internal" x="7.33" y="5.44" incLanes=":C1_3_0 C2C1_0" intLanes=":C1_1_0 :C1_2_0 :C1_7_0 :C1_10_0 :C1_14_0 :C1_17_0"/>
    <junction id=":C1_26_0" type="internal" x="7.53" y="5.36" incLanes=":C1_5_0 C0C1_0 C0C1_1" intLanes=":C1_7_0 :C1_8_0 :C1_10_0 :C1_11_0 :C1_12_0 :C1_13_0 :C1_15_0 :C1_16_0 :C1_19_0 :C1_20_0 :C1_22_0 :C1_23_0"/>
    <junction id=":C1_27_0" type="internal" x="7.60" y="4.73" incLanes=":C1_14_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_3_0 :C1_4_0 :C1_7_0 :C1_8_0 :C1_10_0 :C1_11_0 :C1_16_0 :C1_19_0 :C1_20_0 :C1_22_0 :C1_23_0"/>
    <junction id=":C1_28_0" type="internal" x="7.67" y="4.56" incLanes=":C1_15_0 C0C1_0" intLanes=":C1_2_0 :C1_5_0 :C1_13_0 :C1_14_0 :C1_19_0 :C1_22_0"/>
    <junction id=":C1_29_0" type="internal" x="7.47" y="4.64" incLanes=":C1_17_0 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_3_0 :C1_4_0 :C1_7_0 :C1_8_0 :C1_10_0 :C1_11_0 :C1_19_0 :C1_20_0 :C1_22_0 :C1_23_0"/>
    <junction id=":C2_24_0" type="internal" x="7.40" y="7.78" incLanes=":C2_2_0 C1C2_0 C1C2_1" intLanes=":C2_4_0 :C2_7_0 :C2_8_0 :C2_10_0 :C2_11_0 :C2_12_0 :C2_13_0 :C2_15_0 :C2_16_0 :C2_19_0 :C2_20_0 :C2_22_0 :C2_23_0"/>
    <junction id=":C2_25_0" type="internal" x="7.33" y="7.94" incLanes=":C2_3_0 C3C2_0" intLanes=":C2_1_0 :C2_2_0 :C2_7_0 :C2_10_0 :C2_14_0 :C2_17_0"/>
    <junction id=":C2_26_0" type="internal" x="7.53" y="7.86" incLanes=":C2_5_0 C1C2_0 C1C2_1" intLanes=":C2_7_0 :C2_8_0 :C2_10_0 :C2_11_0 :C2_12_0 :C2_13_0 :C2_15_0 :C2_16_0 :C2_19_0 :C2_20_0 :C2_22_0 :C2_23_0"/>
    <junction id=":C2_27_0" type="internal" x="7.60" y="7.23" incLanes=":C2_14_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0 :C2_10_0 :C2_11_0 :C2_16_0 :C2_19_0 :C2_20_0 :C2_22_0 :C2_23_0"/>
    <junction id=":C2_28_0" type="internal" x="7.67" y="7.06" incLanes=":C2_15_0 C1C2_0" intLanes=":C2_2_0 :C2_5_0 :C2_13_0 :C2_14_0 :C2_19_0 :C2_22_0"/>
    <junction id=":C2_29_0" type="internal" x="7.47" y="7.14" incLanes=":C2_17_0 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0 :C2_10_0 :C2_11_0 :C2_19_0 :C2_20_0 :C2_22_0 :C2_23_0"/>
    <junction id=":C3_24_0" type="internal" x="7.40" y="10.28" incLanes=":C3_2_0 C2C3_0 C2C3_1" intLanes=":C3_4_0 :C3_7_0 :C3_8_0 :C3_10_0 :C3_11_0 :C3_12_0 :C3_13_0 :C3_15_0 :C3_16_0 :C3_19_0 :C3_20_0 :C3_22_0 :C3_23_0"/>
    <junction id=":C3_25_0" type="internal" x="7.33" y="10.44" incLanes=":C3_3_0 top2C3_0" intLanes=":C3_1_0 :C3_2_0 :C3_7_0 :C3_10_0 :C3_14_0 :C3_17_0"/>
    <junction id=":C3_26_0" type="internal" x="7.53" y="10.36" incLanes=":C3_5_0 C2C3_0 C2C3_1" intLanes=":C3_7_0 :C3_8_0 :C3_10_0 :C3_11_0 :C3_12_0 :C3_13_0 :C3_15_0 :C3_16_0 :C3_19_0 :C3_20_0 :C3_22_0 :C3_23_0"/>
    <junction id=":C3_27_0" type="internal" x="7.60" y="9.73" incLanes=":C3_14_0 top2C3_0 top2C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_3_0 :C3_4_0 :C3_7_0 :C3_8_0 :C3_10_0 :C3_11_0 :C3_16_0 :C3_19_0 :C3_20_0 :C3_22_0 :C3_23_0"/>
    <junction id=":C3_28_0" type="internal" x="7.67" y="9.56" incLanes=":C3_15_0 C2C3_0" intLanes=":C3_2_0 :C3_5_0 :C3_13_0 :C3_14_0 :C3_19_0 :C3_22_0"/>
    <junction id=":C3_29_0" type="internal" x="7.47" y="9.64" incLanes=":C3_17_0 top2C3_0 top2C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_3_0 :C3_4_0 :C3_7_0 :C3_8_0 :C3_10_0 :C3_11_0 :C3_19_0 :C3_20_0 :C3_22_0 :C3_23_0"/>
    <junction id=":D0_24_0" type="internal" x="9.90" y="2.77" incLanes=":D0_2_0 bottom3D0_0 bottom3D0_1" intLanes=":D0_4_0 :D0_7_0 :D0_8_0 :D0_10_0 :D0_11_0 :D0_12_0 :D0_13_0 :D0_15_0 :D0_16_0 :D0_19_0 :D0_20_0 :D0_22_0 :D0_23_0"/>
    <junction id=":D0_25_0" type="internal" x="9.83" y="2.94" incLanes=":D0_3_0 D1D0_0" intLanes=":D0_1_0 :D0_2_0 :D0_7_0 :D0_10_0 :D0_14_0 :D0_17_0"/>
    <junction id=":D0_26_0" type="internal" x="10.03" y="2.86" incLanes=":D0_5_0 bottom3D0_0 bottom3D0_1" intLanes=":D0_7_0 :D0_8_0 :D0_10_0 :D0_11_0 :D0_12_0 :D0_13_0 :D0_15_0 :D0_16_0 :D0_19_0 :D0_20_0 :D0_22_0 :D0_23_0"/>
    <junction id=":D0_27_0" type="internal" x="10.10" y="2.23" incLanes=":D0_14_0 D1D0_0 D1D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_3_0 :D0_4_0 :D0_7_0 :D0_8_0 :D0_10_0 :D0_11_0 :D0_16_0 :D0_19_0 :D0_20_0 :D0_22_0 :D0_23_0"/>
    <junction id=":D0_28_0" type="internal" x="10.17" y="2.06" incLanes=":D0_15_0 bottom3D0_0" intLanes=":D0_2_0 :D0_5_0 :D0_13_0 :D0_14_0 :D0_19_0 :D0_22_0"/>
    <junction id=":D0_29_0" type="internal" x="9.97" y="2.14" incLanes=":D0_17_0 D1D0_0 D1D0_1" intLanes=":D0_0_0 :D0_1_0 :D0_3_0 :D0_4_0 :D0_7_0 :D0_8_0 :D0_10_0 :D0_11_0 :D0_19_0 :D0_20_0 :D0_22_0 :D0_23_0"/>
    <junction id=":D1_24_0" type="internal" x="9.90" y="5.27" incLanes=":D1_2_0 D0D1_0 D0D1_1" intLanes=":D1_4_0 :D1_7_0 :D1_8_0 :D1_10_0 :D1_11_0 :D1_12_0 :D1_13_0 :D1_15_0 :D1_16_0 :D1_19_0 :D1_20_0 :D1_22_0 :D1_23_0"/>
    <junction id=":D1_25_0" type="internal" x="9.83" y="5.44" incLanes=":D1_3_0 D2D1_0" intLanes=":D1_1_0 :D1_2_0 :D1_7_0 :D1_10_0 :D1_14_0 :D1_17_0"/>
    <junction id=":D1_26_0" type="internal" x="10.03" y="5.36" incLanes=":D1_5_0 D0D1_0 D0D1_1" intLanes=":D1_7_0 :D1_8_0 :D1_10_0 :D1_11_0 :D1_12_0 :D1_13_0 :D1_15_0 :D1_16_0 :D1_19_0 :D1_20_0 :D1_22_0 :D1_23_0"/>
    <junction id=":D1_27_0" type="internal" x="10.10" y="4.73" incLanes=":D1_14_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_3_0 :D1_4_0 :D1_7_0 :D1_8_0 :D1_10_0 :D1_11_0 :D1_16_0 :D1_19_0 :D1_20_0 :D1_22_0 :D1_23_0"/>
    <junction id=":D1_28_0" type="internal" x="10.17" y="4.56" incLanes=":D1_15_0 D0D1_0" intLanes=":D1_2_0 :D1_5_0 :D1_13_0 :D1_14_0 :D1_19_0 :D1_22_0"/>
    <junction id=":D1_29_0" type="internal" x="9.97" y="4.64" incLanes=":D1_17_0 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_3_0 :D1_4_0 :D1_7_0 :D1_8_0 :D1_10_0 :D1_11_0 :D1_19_0 :D1_20_0 :D1_22_0 :D1_23_0"/>
    <junction id=":D2_24_0" type="internal" x="9.90" y="7.78" incLanes=":D2_2_0 D1D2_0 D1D2_1" intLanes=":D2_4_0 :D2_7_0 :D2_8_0 :D2_10_0 :D2_11_0 :D2_12_0 :D2_13_0 :D2_15_0 :D2_16_0 :D2_19_0 :D2_20_0 :D2_22_0 :D2_23_0"/>
    <junction id=":D2_25_0" type="internal" x="9.83" y="7.94" incLanes=":D2_3_0 D3D2_0" intLanes=":D2_1_0 :D2_2_0 :D2_7_0 :D2_10_0 :D2_14_0 :D2_17_0"/>
    <junction id=":D2_26_0" type="internal" x="10.03" y="7.86" incLanes=":D2_5_0 D1D2_0 D1D2_1" intLanes=":D2_7_0 :D2_8_0 :D2_10_0 :D2_11_0 :D2_12_0 :D2_13_0 :D2_15_0 :D2_16_0 :D2_19_0 :D2_20_0 :D2_22_0 :D2_23_0"/>
    <junction id=":D2_27_0" type="internal" x="10.10" y="7.23" incLanes=":D2_14_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_3_0 :D2_4_0 :D2_7_0 :D2_8_0 :D2_10_0 :D2_11_0 :D2_16_0 :D2_19_0 :D2_20_0 :D2_22_0 :D2_23_0"/>
    <junction id=":D2_28_0" type="internal" x="10.17" y="7.06" incLanes=":D2_15_0 D1D2_0" intLanes=":D2_2_0 :D2_5_0 :D2_13_0 :D2_14_0 :D2_19_0 :D2_22_0"/>
    <junction id=":D2_29_0" type="internal" x="9.97" y="7.14" incLanes=":D2_17_0 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_3_0 :D2_4_0 :D2_7_0 :D2_8_0 :D2_10_0 :D2_11_0 :D2_19_0 :D2_20_0 :D2_22_0 :D2_23_0"/>
    <junction id=":D3_24_0" type="internal" x="9.90" y="10.28" incLanes=":D3_2_0 D2D3_0 D2D3_1" intLanes=":D3_4_0 :D3_7_0 :D3_8_0 :D3_10_0 :D3_11_0 :D3_12_0 :D3_13_0 :D3_15_0 :D3_16_0 :D3_19_0 :D3_20_0 :D3_22_0 :D3_23_0"/>
    <junction id=":D3_25_0" type="internal" x="9.83" y="10.44" incLanes=":D3_3_0 top3D3_0" intLanes=":D3_1_0 :D3_2_0 :D3_7_0 :D3_10_0 :D3_14_0 :D3_17_0"/>
    <junction id=":D3_26_0" type="internal" x="10.03" y="10.36" incLanes=":D3_5_0 D2D3_0 D2D3_1" intLanes=":D3_7_0 :D3_8_0 :D3_10_0 :D3_11_0 :D3_12_0 :D3_13_0 :D3_15_0 :D3_16_0 :D3_19_0 :D3_20_0 :D3_22_0 :D3_23_0"/>
    <junction id=":D3_27_0" type="internal" x="10.10" y="9.73" incLanes=":D3_14_0 top3D3_0 top3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_3_0 :D3_4_0 :D3_7_0 :D3_8_0 :D3_10_0 :D3_11_0 :D3_16_0 :D3_19_0 :D3_20_0 :D3_22_0 :D3_23_0"/>
    <junction id=":D3_28_0" type="internal" x="10.17" y="9.56" incLanes=":D3_15_0 D2D3_0" intLanes=":D3_2_0 :D3_5_0 :D3_13_0 :D3_14_0 :D3_19_0 :D3_22_0"/>
    <junction id=":D3_29_0" type="internal" x="9.97" y="9.64" incLanes=":D3_17_0 top3D3_0 top3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_3_0 :D3_4_0 :D3_7_0 :D3_8_0 :D3_10_0 :D3_11_0 :D3_19_0 :D3_20_0 :D3_22_0 :D3_23_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_12_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_13_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1left1" fromLane="0" toLane="0" via=":A1_14_0" dir="l" state="m"/>
    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_15_0" dir="r" state="m"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_16_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1left1" fromLane="1" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from="A0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_18_0" dir="r" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_19_0" dir="s" state="m"/>
    <connection from="A0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_20_0" dir="l" state="m"/>
    <connection from="A0B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_21_0" dir="r" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_22_0" dir="s" state="m"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_23_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" dir="r" state="M"/>
    <connection from="A1A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" dir="s" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_2_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0left0" fromLane="1" toLane="1" via=":A0_3_0" dir="r" state="m"/>
    <connection from="A1A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_4_0" dir="s" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_5_0" dir="l" state="m"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_12_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2A3" fromLane="0" toLane="0" via=":A2_13_0" dir="s" state="M"/>
    <connection from="A1A2" to="A2left2" fromLane="0" toLane="0" via=":A2_14_0" dir="l" state="m"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_15_0" dir="r" state="m"/>
    <connection from="A1A2" to="A2A3" fromLane="1" toLane="1" via=":A2_16_0" dir="s" state="M"/>
    <connection from="A1A2" to="A2left2" fromLane="1" toLane="1" via=":A2_17_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_18_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_19_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_20_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_21_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_22_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_23_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" dir="r" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="0" toLane="0" via=":A1_2_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1left1" fromLane="1" toLane="1" via=":A1_3_0" dir="r" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_4_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_5_0" dir="l" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="0" toLane="0" via=":A3_12_0" dir="r" state="M"/>
    <connection from="A2A3" to="A3top0" fromLane="0" toLane="0" via=":A3_13_0" dir="s" state="M"/>
    <connection from="A2A3" to="A3left3" fromLane="0" toLane="0" via=":A3_14_0" dir="l" state="m"/>
    <connection from="A2A3" to="A3B3" fromLane="1" toLane="1" via=":A3_15_0" dir="r" state="m"/>
    <connection from="A2A3" to="A3top0" fromLane="1" toLane="1" via=":A3_16_0" dir="s" state="M"/>
    <connection from="A2A3" to="A3left3" fromLane="1" toLane="1" via=":A3_17_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_18_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_19_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_20_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_21_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_22_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_23_0" dir="l" state="m"/>
    <connection from="A3A2" to="A2left2" fromLane="0" toLane="0" via=":A2_0_0" dir="r" state="M"/>
    <connection from="A3A2" to="A2A1" fromLane="0" toLane="0" via=":A2_1_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="0" toLane="0" via=":A2_2_0" dir="l" state="m"/>
    <connection from="A3A2" to="A2left2" fromLane="1" toLane="1" via=":A2_3_0" dir="r" state="m"/>
    <connection from="A3A2" to="A2A1" fromLane="1" toLane="1" via=":A2_4_0" dir="s" state="M"/>
    <connection from="A3A2" to="A2B2" fromLane="1" toLane="1" via=":A2_5_0" dir="l" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_18_0" dir="r" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="0" toLane="0" via=":B3_19_0" dir="s" state="m"/>
    <connection from="A3B3" to="B3top1" fromLane="0" toLane="0" via=":B3_20_0" dir="l" state="m"/>
    <connection from="A3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_21_0" dir="r" state="m"/>
    <connection from="A3B3" to="B3C3" fromLane="1" toLane="1" via=":B3_22_0" dir="s" state="m"/>
    <connection from="A3B3" to="B3top1" fromLane="1" toLane="1" via=":B3_23_0" dir="l" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_6_0" dir="r" state="m"/>
    <connection from="B0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_7_0" dir="s" state="m"/>
    <connection from="B0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_8_0" dir="l" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_9_0" dir="r" state="m"/>
    <connection from="B0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_10_0" dir="s" state="m"/>
    <connection from="B0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_11_0" dir="l" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_12_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_13_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="0" toLane="0" via=":B1_14_0" dir="l" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_15_0" dir="r" state="m"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_16_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_18_0" dir="r" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="0" toLane="0" via=":C0_19_0" dir="s" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_20_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_21_0" dir="r" state="m"/>
    <connection from="B0C0" to="C0D0" fromLane="1" toLane="1" via=":C0_22_0" dir="s" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_23_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_6_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1left1" fromLane="0" toLane="0" via=":A1_7_0" dir="s" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_8_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_9_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1left1" fromLane="1" toLane="1" via=":A1_10_0" dir="s" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_11_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="M"/>
    <connection from="B1B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" dir="s" state="M"/>
    <connection from="B1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_2_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_4_0" dir="s" state="M"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_5_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_12_0" dir="r" state="M"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_13_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2A2" fromLane="0" toLane="0" via=":B2_14_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_15_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_16_0" dir="s" state="M"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_17_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_18_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_19_0" dir="s" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_20_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_21_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_22_0" dir="s" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_23_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_6_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2left2" fromLane="0" toLane="0" via=":A2_7_0" dir="s" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_8_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_9_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2left2" fromLane="1" toLane="1" via=":A2_10_0" dir="s" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_11_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_2_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_3_0" dir="r" state="m"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_4_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_5_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_12_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3top1" fromLane="0" toLane="0" via=":B3_13_0" dir="s" state="M"/>
    <connection from="B2B3" to="B3A3" fromLane="0" toLane="0" via=":B3_14_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_15_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3top1" fromLane="1" toLane="1" via=":B3_16_0" dir="s" state="M"/>
    <connection from="B2B3" to="B3A3" fromLane="1" toLane="1" via=":B3_17_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_18_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_19_0" dir="s" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_20_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_21_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_22_0" dir="s" state="m"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_23_0" dir="l" state="m"/>
    <connection from="B3A3" to="A3top0" fromLane="0" toLane="0" via=":A3_6_0" dir="r" state="m"/>
    <connection from="B3A3" to="A3left3" fromLane="0" toLane="0" via=":A3_7_0" dir="s" state="m"/>
    <connection from="B3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_8_0" dir="l" state="m"/>
    <connection from="B3A3" to="A3top0" fromLane="1" toLane="1" via=":A3_9_0" dir="r" state="m"/>
    <connection from="B3A3" to="A3left3" fromLane="1" toLane="1" via=":A3_10_0" dir="s" state="m"/>
    <connection from="B3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_11_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="s" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_2_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2A2" fromLane="1" toLane="1" via=":B2_3_0" dir="r" state="m"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_4_0" dir="s" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_5_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_18_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_19_0" dir="s" state="m"/>
    <connection from="B3C3" to="C3top2" fromLane="0" toLane="0" via=":C3_20_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_21_0" dir="r" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_22_0" dir="s" state="m"/>
    <connection from="B3C3" to="C3top2" fromLane="1" toLane="1" via=":C3_23_0" dir="l" state="m"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_6_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_7_0" dir="s" state="m"/>
    <connection from="C0B0" to="B0bottom1" fromLane="0" toLane="0" via=":B0_8_0" dir="l" state="m"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_9_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_10_0" dir="s" state="m"/>
    <connection from="C0B0" to="B0bottom1" fromLane="1" toLane="1" via=":B0_11_0" dir="l" state="m"/>
    <connection from="C0C1" to="C1D1" fromLane="0" toLane="0" via=":C1_12_0" dir="r" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_13_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="0" toLane="0" via=":C1_14_0" dir="l" state="m"/>
    <connection from="C0C1" to="C1D1" fromLane="1" toLane="1" via=":C1_15_0" dir="r" state="m"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_16_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from="C0D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_18_0" dir="r" state="m"/>
    <connection from="C0D0" to="D0right0" fromLane="0" toLane="0" via=":D0_19_0" dir="s" state="m"/>
    <connection from="C0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_20_0" dir="l" state="m"/>
    <connection from="C0D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_21_0" dir="r" state="m"/>
    <connection from="C0D0" to="D0right0" fromLane="1" toLane="1" via=":D0_22_0" dir="s" state="m"/>
    <connection from="C0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_23_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_6_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_7_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_8_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_10_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_11_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" dir="s" state="M"/>
    <connection from="C1C0" to="C0D0" fromLane="0" toLane="0" via=":C0_2_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_3_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_4_0" dir="s" state="M"/>
    <connection from="C1C0" to="C0D0" fromLane="1" toLane="1" via=":C0_5_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_12_0" dir="r" state="M"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_13_0" dir="s" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_14_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_15_0" dir="r" state="m"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_16_0" dir="s" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_17_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_18_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1right1" fromLane="0" toLane="0" via=":D1_19_0" dir="s" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_20_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_21_0" dir="r" state="m"/>
    <connection from="C1D1" to="D1right1" fromLane="1" toLane="1" via=":D1_22_0" dir="s" state="m"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_23_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_6_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_7_0" dir="s" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_8_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_9_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_10_0" dir="s" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_11_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_2_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_3_0" dir="r" state="m"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_4_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_5_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_12_0" dir="r" state="M"/>
    <connection from="C2C3" to="C3top2" fromLane="0" toLane="0" via=":C3_13_0" dir="s" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_14_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_15_0" dir="r" state="m"/>
    <connection from="C2C3" to="C3top2" fromLane="1" toLane="1" via=":C3_16_0" dir="s" state="M"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_17_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_18_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2right2" fromLane="0" toLane="0" via=":D2_19_0" dir="s" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_20_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_21_0" dir="r" state="m"/>
    <connection from="C2D2" to="D2right2" fromLane="1" toLane="1" via=":D2_22_0" dir="s" state="m"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_23_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3top1" fromLane="0" toLane="0" via=":B3_6_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="0" toLane="0" via=":B3_7_0" dir="s" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_8_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3top1" fromLane="1" toLane="1" via=":B3_9_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3A3" fromLane="1" toLane="1" via=":B3_10_0" dir="s" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_11_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="C3C2" to="C2D2" fromLane="0" toLane="0" via=":C2_2_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2B2" fromLane="1" toLane="1" via=":C2_3_0" dir="r" state="m"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_4_0" dir="s" state="M"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_5_0" dir="l" state="m"/>
    <connection from="C3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_18_0" dir="r" state="m"/>
    <connection from="C3D3" to="D3right3" fromLane="0" toLane="0" via=":D3_19_0" dir="s" state="m"/>
    <connection from="C3D3" to="D3top3" fromLane="0" toLane="0" via=":D3_20_0" dir="l" state="m"/>
    <connection from="C3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_21_0" dir="r" state="m"/>
    <connection from="C3D3" to="D3right3" fromLane="1" toLane="1" via=":D3_22_0" dir="s" state="m"/>
    <connection from="C3D3" to="D3top3" fromLane="1" toLane="1" via=":D3_23_0" dir="l" state="m"/>
    <connection from="D0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_6_0" dir="r" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="0" toLane="0" via=":C0_7_0" dir="s" state="m"/>
    <connection from="D0C0" to="C0bottom2" fromLane="0" toLane="0" via=":C0_8_0" dir="l" state="m"/>
    <connection from="D0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_9_0" dir="r" state="m"/>
    <connection from="D0C0" to="C0B0" fromLane="1" toLane="1" via=":C0_10_0" dir="s" state="m"/>
    <connection from="D0C0" to="C0bottom2" fromLane="1" toLane="1" via=":C0_11_0" dir="l" state="m"/>
    <connection from="D0D1" to="D1right1" fromLane="0" toLane="0" via=":D1_12_0" dir="r" state="M"/>
    <connection from="D0D1" to="D1D2" fromLane="0" toLane="0" via=":D1_13_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="0" toLane="0" via=":D1_14_0" dir="l" state="m"/>
    <connection from="D0D1" to="D1right1" fromLane="1" toLane="1" via=":D1_15_0" dir="r" state="m"/>
    <connection from="D0D1" to="D1D2" fromLane="1" toLane="1" via=":D1_16_0" dir="s" state="M"/>
    <connection from="D0D1" to="D1C1" fromLane="1" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_7_0" dir="s" state="m"/>
    <connection from="D1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_8_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_9_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_10_0" dir="s" state="m"/>
    <connection from="D1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_11_0" dir="l" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" dir="r" state="M"/>
    <connection from="D1D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" dir="s" state="M"/>
    <connection from="D1D0" to="D0right0" fromLane="0" toLane="0" via=":D0_2_0" dir="l" state="m"/>
    <connection from="D1D0" to="D0C0" fromLane="1" toLane="1" via=":D0_3_0" dir="r" state="m"/>
    <connection from="D1D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_4_0" dir="s" state="M"/>
    <connection from="D1D0" to="D0right0" fromLane="1" toLane="1" via=":D0_5_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2right2" fromLane="0" toLane="0" via=":D2_12_0" dir="r" state="M"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_13_0" dir="s" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_14_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2right2" fromLane="1" toLane="1" via=":D2_15_0" dir="r" state="m"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_16_0" dir="s" state="M"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_17_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_6_0" dir="r" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_7_0" dir="s" state="m"/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_8_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_9_0" dir="r" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_10_0" dir="s" state="m"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_11_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="D2D1" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>
    <connection from="D2D1" to="D1right1" fromLane="0" toLane="0" via=":D1_2_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1C1" fromLane="1" toLane="1" via=":D1_3_0" dir="r" state="m"/>
    <connection from="D2D1" to="D1D0" fromLane="1" toLane="1" via=":D1_4_0" dir="s" state="M"/>
    <connection from="D2D1" to="D1right1" fromLane="1" toLane="1" via=":D1_5_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3right3" fromLane="0" toLane="0" via=":D3_12_0" dir="r" state="M"/>
    <connection from="D2D3" to="D3top3" fromLane="0" toLane="0" via=":D3_13_0" dir="s" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_14_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3right3" fromLane="1" toLane="1" via=":D3_15_0" dir="r" state="m"/>
    <connection from="D2D3" to="D3top3" fromLane="1" toLane="1" via=":D3_16_0" dir="s" state="M"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_17_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3top2" fromLane="0" toLane="0" via=":C3_6_0" dir="r" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_7_0" dir="s" state="m"/>
    <connection from="D3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_8_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3top2" fromLane="1" toLane="1" via=":C3_9_0" dir="r" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_10_0" dir="s" state="m"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_11_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="0" toLane="0" via=":D2_0_0" dir="r" state="M"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_1_0" dir="s" state="M"/>
    <connection from="D3D2" to="D2right2" fromLane="0" toLane="0" via=":D2_2_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2C2" fromLane="1" toLane="1" via=":D2_3_0" dir="r" state="m"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_4_0" dir="s" state="M"/>
    <connection from="D3D2" to="D2right2" fromLane="1" toLane="1" via=":D2_5_0" dir="l" state="m"/>
    <connection from="bottom0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_12_0" dir="r" state="M"/>
    <connection from="bottom0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_13_0" dir="s" state="M"/>
    <connection from="bottom0A0" to="A0left0" fromLane="0" toLane="0" via=":A0_14_0" dir="l" state="m"/>
    <connection from="bottom0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_15_0" dir="r" state="m"/>
    <connection from="bottom0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_16_0" dir="s" state="M"/>
    <connection from="bottom0A0" to="A0left0" fromLane="1" toLane="1" via=":A0_17_0" dir="l" state="m"/>
    <connection from="bottom1B0" to="B0C0" fromLane="0" toLane="0" via=":B0_12_0" dir="r" state="M"/>
    <connection from="bottom1B0" to="B0B1" fromLane="0" toLane="0" via=":B0_13_0" dir="s" state="M"/>
    <connection from="bottom1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_14_0" dir="l" state="m"/>
    <connection from="bottom1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_15_0" dir="r" state="m"/>
    <connection from="bottom1B0" to="B0B1" fromLane="1" toLane="1" via=":B0_16_0" dir="s" state="M"/>
    <connection from="bottom1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_17_0" dir="l" state="m"/>
    <connection from="bottom2C0" to="C0D0" fromLane="0" toLane="0" via=":C0_12_0" dir="r" state="M"/>
    <connection from="bottom2C0" to="C0C1" fromLane="0" toLane="0" via=":C0_13_0" dir="s" state="M"/>
    <connection from="bottom2C0" to="C0B0" fromLane="0" toLane="0" via=":C0_14_0" dir="l" state="m"/>
    <connection from="bottom2C0" to="C0D0" fromLane="1" toLane="1" via=":C0_15_0" dir="r" state="m"/>
    <connection from="bottom2C0" to="C0C1" fromLane="1" toLane="1" via=":C0_16_0" dir="s" state="M"/>
    <connection from="bottom2C0" to="C0B0" fromLane="1" toLane="1" via=":C0_17_0" dir="l" state="m"/>
    <connection from="bottom3D0" to="D0right0" fromLane="0" toLane="0" via=":D0_12_0" dir="r" state="M"/>
    <connection from="bottom3D0" to="D0D1" fromLane="0" toLane="0" via=":D0_13_0" dir="s" state="M"/>
    <connection from="bottom3D0" to="D0C0" fromLane="0" toLane="0" via=":D0_14_0" dir="l" state="m"/>
    <connection from="bottom3D0" to="D0right0" fromLane="1" toLane="1" via=":D0_15_0" dir="r" state="m"/>
    <connection from="bottom3D0" to="D0D1" fromLane="1" toLane="1" via=":D0_16_0" dir="s" state="M"/>
    <connection from="bottom3D0" to="D0C0" fromLane="1" toLane="1" via=":D0_17_0" dir="l" state="m"/>
    <connection from="left0A0" to="A0bottom0" fromLane="0" toLane="0" via=":A0_18_0" dir="r" state="m"/>
    <connection from="left0A0" to="A0B0" fromLane="0" toLane="0" via=":A0_19_0" dir="s" state="m"/>
    <connection from="left0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_20_0" dir="l" state="m"/>
    <connection from="left0A0" to="A0bottom0" fromLane="1" toLane="1" via=":A0_21_0" dir="r" state="m"/>
    <connection from="left0A0" to="A0B0" fromLane="1" toLane="1" via=":A0_22_0" dir="s" state="m"/>
    <connection from="left0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_23_0" dir="l" state="m"/>
    <connection from="left1A1" to="A1A0" fromLane="0" toLane="0" via=":A1_18_0" dir="r" state="m"/>
    <connection from="left1A1" to="A1B1" fromLane="0" toLane="0" via=":A1_19_0" dir="s" state="m"/>
    <connection from="left1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_20_0" dir="l" state="m"/>
    <connection from="left1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_21_0" dir="r" state="m"/>
    <connection from="left1A1" to="A1B1" fromLane="1" toLane="1" via=":A1_22_0" dir="s" state="m"/>
    <connection from="left1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_23_0" dir="l" state="m"/>
    <connection from="left2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_18_0" dir="r" state="m"/>
    <connection from="left2A2" to="A2B2" fromLane="0" toLane="0" via=":A2_19_0" dir="s" state="m"/>
    <connection from="left2A2" to="A2A3" fromLane="0" toLane="0" via=":A2_20_0" dir="l" state="m"/>
    <connection from="left2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_21_0" dir="r" state="m"/>
    <connection from="left2A2" to="A2B2" fromLane="1" toLane="1" via=":A2_22_0" dir="s" state="m"/>
    <connection from="left2A2" to="A2A3" fromLane="1" toLane="1" via=":A2_23_0" dir="l" state="m"/>
    <connection from="left3A3" to="A3A2" fromLane="0" toLane="0" via=":A3_18_0" dir="r" state="m"/>
    <connection from="left3A3" to="A3B3" fromLane="0" toLane="0" via=":A3_19_0" dir="s" state="m"/>
    <connection from="left3A3" to="A3top0" fromLane="0" toLane="0" via=":A3_20_0" dir="l" state="m"/>
    <connection from="left3A3" to="A3A2" fromLane="1" toLane="1" via=":A3_21_0" dir="r" state="m"/>
    <connection from="left3A3" to="A3B3" fromLane="1" toLane="1" via=":A3_22_0" dir="s" state="m"/>
    <connection from="left3A3" to="A3top0" fromLane="1" toLane="1" via=":A3_23_0" dir="l" state="m"/>
    <connection from="right0D0" to="D0D1" fromLane="0" toLane="0" via=":D0_6_0" dir="r" state="m"/>
    <connection from="right0D0" to="D0C0" fromLane="0" toLane="0" via=":D0_7_0" dir="s" state="m"/>
    <connection from="right0D0" to="D0bottom3" fromLane="0" toLane="0" via=":D0_8_0" dir="l" state="m"/>
    <connection from="right0D0" to="D0D1" fromLane="1" toLane="1" via=":D0_9_0" dir="r" state="m"/>
    <connection from="right0D0" to="D0C0" fromLane="1" toLane="1" via=":D0_10_0" dir="s" state="m"/>
    <connection from="right0D0" to="D0bottom3" fromLane="1" toLane="1" via=":D0_11_0" dir="l" state="m"/>
    <connection from="right1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_6_0" dir="r" state="m"/>
    <connection from="right1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_7_0" dir="s" state="m"/>
    <connection from="right1D1" to="D1D0" fromLane="0" toLane="0" via=":D1_8_0" dir="l" state="m"/>
    <connection from="right1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_9_0" dir="r" state="m"/>
    <connection from="right1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_10_0" dir="s" state="m"/>
    <connection from="right1D1" to="D1D0" fromLane="1" toLane="1" via=":D1_11_0" dir="l" state="m"/>
    <connection from="right2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_6_0" dir="r" state="m"/>
    <connection from="right2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_7_0" dir="s" state="m"/>
    <connection from="right2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_8_0" dir="l" state="m"/>
    <connection from="right2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_9_0" dir="r" state="m"/>
    <connection from="right2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_10_0" dir="s" state="m"/>
    <connection from="right2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_11_0" dir="l" state="m"/>
    <connection from="right3D3" to="D3top3" fromLane="0" toLane="0" via=":D3_6_0" dir="r" state="m"/>
    <connection from="right3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_7_0" dir="s" state="m"/>
    <connection from="right3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_8_0" dir="l" state="m"/>
    <connection from="right3D3" to="D3top3" fromLane="1" toLane="1" via=":D3_9_0" dir="r" state="m"/>
    <connection from="right3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_10_0" dir="s" state="m"/>
    <connection from="right3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_11_0" dir="l" state="m"/>
    <connection from="top0A3" to="A3left3" fromLane="0" toLane="0" via=":A3_0_0" dir="r" state="M"/>
    <connection from="top0A3" to="A3A2" fromLane="0" toLane="0" via=":A3_1_0" dir="s" state="M"/>
    <connection from="top0A3" to="A3B3" fromLane="0" toLane="0" via=":A3_2_0" dir="l" state="m"/>
    <connection from="top0A3" to="A3left3" fromLane="1" toLane="1" via=":A3_3_0" dir="r" state="m"/>
    <connection from="top0A3" to="A3A2" fromLane="1" toLane="1" via=":A3_4_0" dir="s" state="M"/>
    <connection from="top0A3" to="A3B3" fromLane="1" toLane="1" via=":A3_5_0" dir="l" state="m"/>
    <connection from="top1B3" to="B3A3" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="M"/>
    <connection from="top1B3" to="B3B2" fromLane="0" toLane="0" via=":B3_1_0" dir="s" state="M"/>
    <connection from="top1B3" to="B3C3" fromLane="0" toLane="0" via=":B3_2_0" dir="l" state="m"/>
    <connection from="top1B3" to="B3A3" fromLane="1" toLane="1" via=":B3_3_0" dir="r" state="m"/>
    <connection from="top1B3" to="B3B2" fromLane="1" toLane="1" via=":B3_4_0" dir="s" state="M"/>
    <connection from="top1B3" to="B3C3" fromLane="1" toLane="1" via=":B3_5_0" dir="l" state="m"/>
    <connection from="top2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_0_0" dir="r" state="M"/>
    <connection from="top2C3" to="C3C2" fromLane="0" toLane="0" via=":C3_1_0" dir="s" state="M"/>
    <connection from="top2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_2_0" dir="l" state="m"/>
    <connection from="top2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_3_0" dir="r" state="m"/>
    <connection from="top2C3" to="C3C2" fromLane="1" toLane="1" via=":C3_4_0" dir="s" state="M"/>
    <connection from="top2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_5_0" dir="l" state="m"/>
    <connection from="top3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_0_0" dir="r" state="M"/>
    <connection from="top3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_1_0" dir="s" state="M"/>
    <connection from="top3D3" to="D3right3" fromLane="0" toLane="0" via=":D3_2_0" dir="l" state="m"/>
    <connection from="top3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_3_0" dir="r" state="m"/>
    <connection from="top3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_4_0" dir="s" state="M"/>
    <connection from="top3D3" to="D3right3" fromLane="1" toLane="1" via=":D3_5_0" dir="l" state="m"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_2" to="A0B0" fromLane="0" toLane="0" via=":A0_24_0" dir="l" state="m"/>
    <connection from=":A0_24" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_3" to="A0left0" fromLane="0" toLane="1" via=":A0_25_0" dir="r" state="m"/>
    <connection from=":A0_25" to="A0left0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_4" to="A0bottom0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_5" to="A0B0" fromLane="0" toLane="1" via=":A0_26_0" dir="l" state="m"/>
    <connection from=":A0_26" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_6" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_7" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_8" to="A0bottom0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_10" to="A0left0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_11" to="A0bottom0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_12" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_13" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_14" to="A0left0" fromLane="0" toLane="0" via=":A0_27_0" dir="l" state="m"/>
    <connection from=":A0_27" to="A0left0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_15" to="A0B0" fromLane="0" toLane="1" via=":A0_28_0" dir="r" state="m"/>
    <connection from=":A0_28" to="A0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_16" to="A0A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_17" to="A0left0" fromLane="0" toLane="1" via=":A0_29_0" dir="l" state="m"/>
    <connection from=":A0_29" to="A0left0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_18" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_19" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_20" to="A0A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_21" to="A0bottom0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_22" to="A0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A0_23" to="A0A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="0" via=":A1_24_0" dir="l" state="m"/>
    <connection from=":A1_24" to="A1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_3" to="A1left1" fromLane="0" toLane="1" via=":A1_25_0" dir="r" state="m"/>
    <connection from=":A1_25" to="A1left1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_4" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="1" via=":A1_26_0" dir="l" state="m"/>
    <connection from=":A1_26" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_6" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_7" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_8" to="A1A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_9" to="A1A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_10" to="A1left1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_14" to="A1left1" fromLane="0" toLane="0" via=":A1_27_0" dir="l" state="m"/>
    <connection from=":A1_27" to="A1left1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_15" to="A1B1" fromLane="0" toLane="1" via=":A1_28_0" dir="r" state="m"/>
    <connection from=":A1_28" to="A1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_16" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_17" to="A1left1" fromLane="0" toLane="1" via=":A1_29_0" dir="l" state="m"/>
    <connection from=":A1_29" to="A1left1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_18" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_19" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_20" to="A1A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A1_21" to="A1A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_22" to="A1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_23" to="A1A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_0" to="A2left2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="0" via=":A2_24_0" dir="l" state="m"/>
    <connection from=":A2_24" to="A2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_3" to="A2left2" fromLane="0" toLane="1" via=":A2_25_0" dir="r" state="m"/>
    <connection from=":A2_25" to="A2left2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A2_4" to="A2A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_5" to="A2B2" fromLane="0" toLane="1" via=":A2_26_0" dir="l" state="m"/>
    <connection from=":A2_26" to="A2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_6" to="A2A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_7" to="A2left2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_8" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_9" to="A2A3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A2_10" to="A2left2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_11" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_12" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_13" to="A2A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_14" to="A2left2" fromLane="0" toLane="0" via=":A2_27_0" dir="l" state="m"/>
    <connection from=":A2_27" to="A2left2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_15" to="A2B2" fromLane="0" toLane="1" via=":A2_28_0" dir="r" state="m"/>
    <connection from=":A2_28" to="A2B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A2_16" to="A2A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_17" to="A2left2" fromLane="0" toLane="1" via=":A2_29_0" dir="l" state="m"/>
    <connection from=":A2_29" to="A2left2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_18" to="A2A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_19" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_20" to="A2A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_21" to="A2A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A2_22" to="A2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A2_23" to="A2A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_0" to="A3left3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_1" to="A3A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_2" to="A3B3" fromLane="0" toLane="0" via=":A3_24_0" dir="l" state="m"/>
    <connection from=":A3_24" to="A3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_3" to="A3left3" fromLane="0" toLane="1" via=":A3_25_0" dir="r" state="m"/>
    <connection from=":A3_25" to="A3left3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A3_4" to="A3A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_5" to="A3B3" fromLane="0" toLane="1" via=":A3_26_0" dir="l" state="m"/>
    <connection from=":A3_26" to="A3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_6" to="A3top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_7" to="A3left3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_8" to="A3A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_9" to="A3top0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A3_10" to="A3left3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_11" to="A3A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_12" to="A3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_13" to="A3top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_14" to="A3left3" fromLane="0" toLane="0" via=":A3_27_0" dir="l" state="m"/>
    <connection from=":A3_27" to="A3left3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_15" to="A3B3" fromLane="0" toLane="1" via=":A3_28_0" dir="r" state="m"/>
    <connection from=":A3_28" to="A3B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A3_16" to="A3top0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_17" to="A3left3" fromLane="0" toLane="1" via=":A3_29_0" dir="l" state="m"/>
    <connection from=":A3_29" to="A3left3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A3_18" to="A3A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A3_19" to="A3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A3_20" to="A3top0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A3_21" to="A3A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A3_22" to="A3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A3_23" to="A3top0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_2" to="B0C0" fromLane="0" toLane="0" via=":B0_24_0" dir="l" state="m"/>
    <connection from=":B0_24" to="B0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="1" via=":B0_25_0" dir="r" state="m"/>
    <connection from=":B0_25" to="B0A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_4" to="B0bottom1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0C0" fromLane="0" toLane="1" via=":B0_26_0" dir="l" state="m"/>
    <connection from=":B0_26" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_6" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_7" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_8" to="B0bottom1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_10" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_11" to="B0bottom1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_12" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_13" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_14" to="B0A0" fromLane="0" toLane="0" via=":B0_27_0" dir="l" state="m"/>
    <connection from=":B0_27" to="B0A0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_15" to="B0C0" fromLane="0" toLane="1" via=":B0_28_0" dir="r" state="m"/>
    <connection from=":B0_28" to="B0C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_16" to="B0B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_17" to="B0A0" fromLane="0" toLane="1" via=":B0_29_0" dir="l" state="m"/>
    <connection from=":B0_29" to="B0A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_18" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_19" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_20" to="B0B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B0_21" to="B0bottom1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_22" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_23" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="0" via=":B1_24_0" dir="l" state="m"/>
    <connection from=":B1_24" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_3" to="B1A1" fromLane="0" toLane="1" via=":B1_25_0" dir="r" state="m"/>
    <connection from=":B1_25" to="B1A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_4" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_5" to="B1C1" fromLane="0" toLane="1" via=":B1_26_0" dir="l" state="m"/>
    <connection from=":B1_26" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_6" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_7" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_8" to="B1B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_10" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_14" to="B1A1" fromLane="0" toLane="0" via=":B1_27_0" dir="l" state="m"/>
    <connection from=":B1_27" to="B1A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_15" to="B1C1" fromLane="0" toLane="1" via=":B1_28_0" dir="r" state="m"/>
    <connection from=":B1_28" to="B1C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_16" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_17" to="B1A1" fromLane="0" toLane="1" via=":B1_29_0" dir="l" state="m"/>
    <connection from=":B1_29" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_18" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_19" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_20" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_21" to="B1B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_22" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_23" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_2" to="B2C2" fromLane="0" toLane="0" via=":B2_24_0" dir="l" state="m"/>
    <connection from=":B2_24" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_3" to="B2A2" fromLane="0" toLane="1" via=":B2_25_0" dir="r" state="m"/>
    <connection from=":B2_25" to="B2A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_4" to="B2B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_5" to="B2C2" fromLane="0" toLane="1" via=":B2_26_0" dir="l" state="m"/>
    <connection from=":B2_26" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_6" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_7" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_9" to="B2B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_10" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_12" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_13" to="B2B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_14" to="B2A2" fromLane="0" toLane="0" via=":B2_27_0" dir="l" state="m"/>
    <connection from=":B2_27" to="B2A2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_15" to="B2C2" fromLane="0" toLane="1" via=":B2_28_0" dir="r" state="m"/>
    <connection from=":B2_28" to="B2C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_16" to="B2B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_17" to="B2A2" fromLane="0" toLane="1" via=":B2_29_0" dir="l" state="m"/>
    <connection from=":B2_29" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_18" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_19" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_20" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_21" to="B2B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_22" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_23" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3A3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="0" via=":B3_24_0" dir="l" state="m"/>
    <connection from=":B3_24" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_3" to="B3A3" fromLane="0" toLane="1" via=":B3_25_0" dir="r" state="m"/>
    <connection from=":B3_25" to="B3A3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="1" via=":B3_26_0" dir="l" state="m"/>
    <connection from=":B3_26" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_6" to="B3top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_7" to="B3A3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_8" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_9" to="B3top1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_10" to="B3A3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_11" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_12" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_13" to="B3top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_14" to="B3A3" fromLane="0" toLane="0" via=":B3_27_0" dir="l" state="m"/>
    <connection from=":B3_27" to="B3A3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_15" to="B3C3" fromLane="0" toLane="1" via=":B3_28_0" dir="r" state="m"/>
    <connection from=":B3_28" to="B3C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_16" to="B3top1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_17" to="B3A3" fromLane="0" toLane="1" via=":B3_29_0" dir="l" state="m"/>
    <connection from=":B3_29" to="B3A3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_18" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_19" to="B3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B3_20" to="B3top1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_21" to="B3B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_22" to="B3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B3_23" to="B3top1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_2" to="C0D0" fromLane="0" toLane="0" via=":C0_24_0" dir="l" state="m"/>
    <connection from=":C0_24" to="C0D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_3" to="C0B0" fromLane="0" toLane="1" via=":C0_25_0" dir="r" state="m"/>
    <connection from=":C0_25" to="C0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_4" to="C0bottom2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_5" to="C0D0" fromLane="0" toLane="1" via=":C0_26_0" dir="l" state="m"/>
    <connection from=":C0_26" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_6" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_7" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_8" to="C0bottom2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_10" to="C0B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_11" to="C0bottom2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_12" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_13" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_14" to="C0B0" fromLane="0" toLane="0" via=":C0_27_0" dir="l" state="m"/>
    <connection from=":C0_27" to="C0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_15" to="C0D0" fromLane="0" toLane="1" via=":C0_28_0" dir="r" state="m"/>
    <connection from=":C0_28" to="C0D0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_16" to="C0C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_17" to="C0B0" fromLane="0" toLane="1" via=":C0_29_0" dir="l" state="m"/>
    <connection from=":C0_29" to="C0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_18" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_19" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_20" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_21" to="C0bottom2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_22" to="C0D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C0_23" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1D1" fromLane="0" toLane="0" via=":C1_24_0" dir="l" state="m"/>
    <connection from=":C1_24" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1B1" fromLane="0" toLane="1" via=":C1_25_0" dir="r" state="m"/>
    <connection from=":C1_25" to="C1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_4" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1D1" fromLane="0" toLane="1" via=":C1_26_0" dir="l" state="m"/>
    <connection from=":C1_26" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_6" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_8" to="C1C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_9" to="C1C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_10" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_14" to="C1B1" fromLane="0" toLane="0" via=":C1_27_0" dir="l" state="m"/>
    <connection from=":C1_27" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_15" to="C1D1" fromLane="0" toLane="1" via=":C1_28_0" dir="r" state="m"/>
    <connection from=":C1_28" to="C1D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_16" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_17" to="C1B1" fromLane="0" toLane="1" via=":C1_29_0" dir="l" state="m"/>
    <connection from=":C1_29" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_18" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_19" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_20" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_21" to="C1C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_22" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_23" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2D2" fromLane="0" toLane="0" via=":C2_24_0" dir="l" state="m"/>
    <connection from=":C2_24" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2B2" fromLane="0" toLane="1" via=":C2_25_0" dir="r" state="m"/>
    <connection from=":C2_25" to="C2B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_4" to="C2C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2D2" fromLane="0" toLane="1" via=":C2_26_0" dir="l" state="m"/>
    <connection from=":C2_26" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_6" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_8" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_9" to="C2C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_10" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_11" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_13" to="C2C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_14" to="C2B2" fromLane="0" toLane="0" via=":C2_27_0" dir="l" state="m"/>
    <connection from=":C2_27" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_15" to="C2D2" fromLane="0" toLane="1" via=":C2_28_0" dir="r" state="m"/>
    <connection from=":C2_28" to="C2D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_16" to="C2C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_17" to="C2B2" fromLane="0" toLane="1" via=":C2_29_0" dir="l" state="m"/>
    <connection from=":C2_29" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_18" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_19" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_20" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_21" to="C2C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_22" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_23" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_2" to="C3D3" fromLane="0" toLane="0" via=":C3_24_0" dir="l" state="m"/>
    <connection from=":C3_24" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_3" to="C3B3" fromLane="0" toLane="1" via=":C3_25_0" dir="r" state="m"/>
    <connection from=":C3_25" to="C3B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_4" to="C3C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_5" to="C3D3" fromLane="0" toLane="1" via=":C3_26_0" dir="l" state="m"/>
    <connection from=":C3_26" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_6" to="C3top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_7" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_8" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_9" to="C3top2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_10" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_11" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_12" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_13" to="C3top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_14" to="C3B3" fromLane="0" toLane="0" via=":C3_27_0" dir="l" state="m"/>
    <connection from=":C3_27" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_15" to="C3D3" fromLane="0" toLane="1" via=":C3_28_0" dir="r" state="m"/>
    <connection from=":C3_28" to="C3D3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_16" to="C3top2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_17" to="C3B3" fromLane="0" toLane="1" via=":C3_29_0" dir="l" state="m"/>
    <connection from=":C3_29" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_18" to="C3C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_19" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_20" to="C3top2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_21" to="C3C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_22" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_23" to="C3top2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_2" to="D0right0" fromLane="0" toLane="0" via=":D0_24_0" dir="l" state="m"/>
    <connection from=":D0_24" to="D0right0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_3" to="D0C0" fromLane="0" toLane="1" via=":D0_25_0" dir="r" state="m"/>
    <connection from=":D0_25" to="D0C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_4" to="D0bottom3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_5" to="D0right0" fromLane="0" toLane="1" via=":D0_26_0" dir="l" state="m"/>
    <connection from=":D0_26" to="D0right0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_6" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_7" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_8" to="D0bottom3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_10" to="D0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_11" to="D0bottom3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_12" to="D0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_13" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_14" to="D0C0" fromLane="0" toLane="0" via=":D0_27_0" dir="l" state="m"/>
    <connection from=":D0_27" to="D0C0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_15" to="D0right0" fromLane="0" toLane="1" via=":D0_28_0" dir="r" state="m"/>
    <connection from=":D0_28" to="D0right0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_16" to="D0D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_17" to="D0C0" fromLane="0" toLane="1" via=":D0_29_0" dir="l" state="m"/>
    <connection from=":D0_29" to="D0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_18" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_19" to="D0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_20" to="D0D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D0_21" to="D0bottom3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D0_22" to="D0right0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D0_23" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1right1" fromLane="0" toLane="0" via=":D1_24_0" dir="l" state="m"/>
    <connection from=":D1_24" to="D1right1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_3" to="D1C1" fromLane="0" toLane="1" via=":D1_25_0" dir="r" state="m"/>
    <connection from=":D1_25" to="D1C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_4" to="D1D0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_5" to="D1right1" fromLane="0" toLane="1" via=":D1_26_0" dir="l" state="m"/>
    <connection from=":D1_26" to="D1right1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_6" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_8" to="D1D0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_9" to="D1D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_10" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_13" to="D1D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_14" to="D1C1" fromLane="0" toLane="0" via=":D1_27_0" dir="l" state="m"/>
    <connection from=":D1_27" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_15" to="D1right1" fromLane="0" toLane="1" via=":D1_28_0" dir="r" state="m"/>
    <connection from=":D1_28" to="D1right1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_16" to="D1D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_17" to="D1C1" fromLane="0" toLane="1" via=":D1_29_0" dir="l" state="m"/>
    <connection from=":D1_29" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_18" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_19" to="D1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_20" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_21" to="D1D0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_22" to="D1right1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_23" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_2" to="D2right2" fromLane="0" toLane="0" via=":D2_24_0" dir="l" state="m"/>
    <connection from=":D2_24" to="D2right2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_3" to="D2C2" fromLane="0" toLane="1" via=":D2_25_0" dir="r" state="m"/>
    <connection from=":D2_25" to="D2C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_4" to="D2D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_5" to="D2right2" fromLane="0" toLane="1" via=":D2_26_0" dir="l" state="m"/>
    <connection from=":D2_26" to="D2right2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_6" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_8" to="D2D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_9" to="D2D3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_10" to="D2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_11" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_12" to="D2right2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_13" to="D2D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_14" to="D2C2" fromLane="0" toLane="0" via=":D2_27_0" dir="l" state="m"/>
    <connection from=":D2_27" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_15" to="D2right2" fromLane="0" toLane="1" via=":D2_28_0" dir="r" state="m"/>
    <connection from=":D2_28" to="D2right2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_16" to="D2D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_17" to="D2C2" fromLane="0" toLane="1" via=":D2_29_0" dir="l" state="m"/>
    <connection from=":D2_29" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_18" to="D2D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_19" to="D2right2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_20" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_21" to="D2D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_22" to="D2right2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_23" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_0" to="D3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_2" to="D3right3" fromLane="0" toLane="0" via=":D3_24_0" dir="l" state="m"/>
    <connection from=":D3_24" to="D3right3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_3" to="D3C3" fromLane="0" toLane="1" via=":D3_25_0" dir="r" state="m"/>
    <connection from=":D3_25" to="D3C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_4" to="D3D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_5" to="D3right3" fromLane="0" toLane="1" via=":D3_26_0" dir="l" state="m"/>
    <connection from=":D3_26" to="D3right3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_6" to="D3top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_7" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_8" to="D3D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_9" to="D3top3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_10" to="D3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_11" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_12" to="D3right3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_13" to="D3top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_14" to="D3C3" fromLane="0" toLane="0" via=":D3_27_0" dir="l" state="m"/>
    <connection from=":D3_27" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_15" to="D3right3" fromLane="0" toLane="1" via=":D3_28_0" dir="r" state="m"/>
    <connection from=":D3_28" to="D3right3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_16" to="D3top3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_17" to="D3C3" fromLane="0" toLane="1" via=":D3_29_0" dir="l" state="m"/>
    <connection from=":D3_29" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_18" to="D3D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_19" to="D3right3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_20" to="D3top3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_21" to="D3D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_22" to="D3right3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_23" to="D3top3" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
