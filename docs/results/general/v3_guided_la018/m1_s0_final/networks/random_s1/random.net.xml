<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24 11:51:30 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/tmp/tmp151bvd1j/raw.nod.xml"/>
        <edge-files value="/tmp/tmp151bvd1j/raw.edg.xml"/>
        <connection-files value="/tmp/tmp151bvd1j/xpmarl.con.xml"/>
    </input>

    <output>
        <output-file value="/tmp/tmp151bvd1j/net.xml"/>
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

    <location netOffset="23.14,15.99" convBoundary="0.00,0.00,42.74,23.44" origBoundary="-23.14,-15.99,19.60,7.45" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="1.00" length="1.03" width="0.15" shape="23.26,17.05 23.21,16.91 23.15,16.80 23.08,16.72 23.00,16.67 22.91,16.65 22.82,16.65 22.72,16.69 22.61,16.75 22.49,16.83"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" speed="1.00" length="1.84" width="0.15" shape="23.26,17.05 22.61,15.32"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" speed="1.00" length="0.72" width="0.15" shape="23.26,17.05 23.19,16.78 23.16,16.54 23.17,16.34"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" speed="1.00" length="0.49" width="0.15" shape="23.41,17.00 23.33,16.82 23.25,16.68 23.16,16.58"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" speed="1.00" length="1.85" width="0.15" shape="23.41,17.00 22.75,15.26"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="1.00" length="0.61" width="0.15" shape="23.41,17.00 23.34,16.77 23.31,16.57 23.32,16.40"/>
    </edge>
    <edge id=":1_22" function="internal">
        <lane id=":1_22_0" index="0" speed="1.00" length="1.25" width="0.15" shape="23.17,16.34 23.22,16.16 23.32,16.02 23.46,15.90 23.65,15.82 23.88,15.77 24.15,15.75"/>
    </edge>
    <edge id=":1_23" function="internal">
        <lane id=":1_23_0" index="0" speed="1.00" length="0.85" width="0.15" shape="23.16,16.58 23.06,16.51 22.95,16.48 22.82,16.48 22.69,16.53 22.55,16.61 22.40,16.72"/>
    </edge>
    <edge id=":1_24" function="internal">
        <lane id=":1_24_0" index="0" speed="1.00" length="1.06" width="0.15" shape="23.32,16.40 23.37,16.25 23.45,16.12 23.57,16.03 23.73,15.96 23.92,15.91 24.15,15.90"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" speed="1.00" length="1.85" width="0.15" shape="24.16,16.20 23.89,16.20 23.66,16.22 23.48,16.24 23.32,16.28 23.17,16.34 23.03,16.42 22.87,16.52 22.70,16.66 22.49,16.83"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" speed="1.00" length="1.90" width="0.15" shape="24.16,16.20 23.91,16.19 23.68,16.16 23.47,16.11 23.28,16.03 23.10,15.94 22.95,15.82 22.82,15.68 22.70,15.51 22.61,15.32"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" speed="1.00" length="1.95" width="0.15" shape="24.15,16.05 23.87,16.05 23.63,16.07 23.44,16.09 23.27,16.13 23.11,16.19 22.96,16.28 22.80,16.39 22.61,16.54 22.40,16.72"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" speed="1.00" length="1.72" width="0.15" shape="24.15,16.05 23.93,16.04 23.72,16.01 23.52,15.97 23.35,15.90 23.19,15.81 23.06,15.71 22.93,15.58 22.83,15.43 22.75,15.26"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" speed="1.00" length="1.36" width="0.15" shape="23.02,15.15 23.09,15.28 23.17,15.39 23.26,15.49 23.37,15.57 23.50,15.64 23.64,15.69 23.79,15.72 23.96,15.74 24.15,15.75"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" speed="1.00" length="1.88" width="0.15" shape="23.02,15.15 23.69,16.90"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" speed="1.00" length="0.61" width="0.15" shape="23.02,15.15 23.09,15.35 23.13,15.54 23.14,15.74"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" speed="1.00" length="1.54" width="0.15" shape="22.88,15.21 22.96,15.35 23.05,15.48 23.16,15.60 23.28,15.69 23.43,15.77 23.58,15.83 23.76,15.87 23.94,15.89 24.15,15.90"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" speed="1.00" length="1.87" width="0.15" shape="22.88,15.21 23.55,16.95"/>
    </edge>
    <edge id=":1_15" function="internal">
        <lane id=":1_15_0" index="0" speed="1.00" length="0.54" width="0.15" shape="22.88,15.21 22.95,15.38 22.98,15.56 22.98,15.73"/>
    </edge>
    <edge id=":1_25" function="internal">
        <lane id=":1_25_0" index="0" speed="1.00" length="1.31" width="0.15" shape="23.14,15.74 23.11,15.93 23.05,16.12 22.96,16.30 22.84,16.48 22.68,16.66 22.49,16.83"/>
    </edge>
    <edge id=":1_26" function="internal">
        <lane id=":1_26_0" index="0" speed="1.00" length="1.18" width="0.15" shape="22.98,15.73 22.96,15.90 22.90,16.07 22.82,16.24 22.71,16.40 22.57,16.56 22.40,16.72"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" speed="1.00" length="1.34" width="0.15" shape="22.20,16.49 22.34,16.37 22.45,16.24 22.54,16.11 22.61,15.98 22.66,15.85 22.68,15.72 22.68,15.59 22.65,15.46 22.61,15.32"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" speed="1.00" length="2.16" width="0.15" shape="22.20,16.49 22.44,16.29 22.65,16.13 22.83,16.00 23.00,15.91 23.17,15.84 23.36,15.80 23.57,15.77 23.83,15.75 24.15,15.75"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" speed="1.00" length="1.99" width="0.15" shape="22.20,16.49 22.43,16.32 22.64,16.21 22.83,16.14 23.01,16.13 23.18,16.18 23.33,16.28 23.46,16.43 23.58,16.64 23.69,16.90"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" speed="1.00" length="1.53" width="0.15" shape="22.30,16.61 22.45,16.46 22.58,16.32 22.68,16.17 22.76,16.03 22.81,15.88 22.83,15.73 22.83,15.57 22.80,15.42 22.75,15.26"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" speed="1.00" length="2.05" width="0.15" shape="22.30,16.61 22.53,16.41 22.72,16.26 22.89,16.14 23.06,16.05 23.22,15.99 23.40,15.95 23.60,15.92 23.85,15.90 24.15,15.90"/>
    </edge>
    <edge id=":1_21" function="internal">
        <lane id=":1_21_0" index="0" speed="1.00" length="1.67" width="0.15" shape="22.30,16.61 22.49,16.46 22.66,16.37 22.83,16.31 22.98,16.31 23.12,16.34 23.24,16.43 23.36,16.56 23.46,16.73 23.55,16.95"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" speed="1.00" length="0.76" width="0.15" shape="21.22,17.92 21.15,17.97 21.07,18.02 20.99,18.04 20.92,18.06 20.84,18.06 20.77,18.04 20.69,18.01 20.61,17.97 20.54,17.91"/>
        <lane id=":10_0_1" index="1" speed="1.00" length="0.54" width="0.15" shape="21.12,17.80 21.07,17.84 21.02,17.87 20.96,17.89 20.91,17.90 20.85,17.90 20.80,17.89 20.74,17.87 20.69,17.84 20.64,17.80"/>
    </edge>
    <edge id=":121_0" function="internal">
        <lane id=":121_0_0" index="0" speed="1.00" length="0.90" width="0.15" shape="31.09,12.02 31.21,12.00 31.32,12.00 31.41,12.01 31.49,12.05 31.56,12.10 31.62,12.16 31.67,12.24 31.70,12.34 31.73,12.46"/>
        <lane id=":121_0_1" index="1" speed="1.00" length="0.64" width="0.15" shape="31.13,12.17 31.21,12.15 31.29,12.15 31.35,12.16 31.41,12.19 31.46,12.22 31.50,12.27 31.54,12.33 31.56,12.40 31.58,12.48"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" speed="1.00" length="1.07" width="0.15" shape="22.01,13.93 21.94,13.80 21.87,13.70 21.79,13.62 21.70,13.56 21.61,13.53 21.51,13.53 21.40,13.55 21.28,13.59 21.15,13.66"/>
    </edge>
    <edge id=":16_1" function="internal">
        <lane id=":16_1_0" index="0" speed="1.00" length="1.90" width="0.15" shape="22.01,13.93 21.26,12.18"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" speed="1.00" length="0.67" width="0.15" shape="22.01,13.93 21.93,13.70 21.88,13.48 21.87,13.28"/>
    </edge>
    <edge id=":16_3" function="internal">
        <lane id=":16_3_0" index="0" speed="1.00" length="0.48" width="0.15" shape="22.15,13.87 22.06,13.71 21.97,13.58 21.88,13.48"/>
    </edge>
    <edge id=":16_4" function="internal">
        <lane id=":16_4_0" index="0" speed="1.00" length="1.90" width="0.15" shape="22.15,13.87 21.40,12.12"/>
    </edge>
    <edge id=":16_5" function="internal">
        <lane id=":16_5_0" index="0" speed="1.00" length="0.59" width="0.15" shape="22.15,13.87 22.07,13.67 22.03,13.48 22.02,13.29"/>
    </edge>
    <edge id=":16_24" function="internal">
        <lane id=":16_24_0" index="0" speed="1.00" length="1.26" width="0.15" shape="21.87,13.28 21.89,13.08 21.95,12.90 22.04,12.73 22.17,12.57 22.33,12.41 22.53,12.27"/>
    </edge>
    <edge id=":16_25" function="internal">
        <lane id=":16_25_0" index="0" speed="1.00" length="0.86" width="0.15" shape="21.88,13.48 21.77,13.41 21.65,13.37 21.52,13.37 21.38,13.39 21.23,13.44 21.07,13.53"/>
    </edge>
    <edge id=":16_26" function="internal">
        <lane id=":16_26_0" index="0" speed="1.00" length="1.12" width="0.15" shape="22.02,13.29 22.04,13.12 22.09,12.96 22.17,12.80 22.29,12.66 22.43,12.53 22.61,12.40"/>
    </edge>
    <edge id=":16_6" function="internal">
        <lane id=":16_6_0" index="0" speed="1.00" length="1.28" width="0.15" shape="22.77,12.66 22.64,12.75 22.53,12.85 22.44,12.96 22.38,13.07 22.34,13.19 22.33,13.32 22.34,13.46 22.37,13.60 22.42,13.75"/>
    </edge>
    <edge id=":16_7" function="internal">
        <lane id=":16_7_0" index="0" speed="1.00" length="1.90" width="0.15" shape="22.77,12.66 21.15,13.66"/>
    </edge>
    <edge id=":16_8" function="internal">
        <lane id=":16_8_0" index="0" speed="1.00" length="1.88" width="0.15" shape="22.77,12.66 22.54,12.78 22.34,12.85 22.14,12.89 21.96,12.88 21.79,12.83 21.64,12.73 21.50,12.59 21.37,12.41 21.26,12.18"/>
    </edge>
    <edge id=":16_9" function="internal">
        <lane id=":16_9_0" index="0" speed="1.00" length="1.49" width="0.15" shape="22.69,12.53 22.53,12.64 22.41,12.75 22.31,12.88 22.24,13.01 22.19,13.16 22.17,13.31 22.18,13.47 22.22,13.63 22.28,13.81"/>
    </edge>
    <edge id=":16_10" function="internal">
        <lane id=":16_10_0" index="0" speed="1.00" length="1.90" width="0.15" shape="22.69,12.53 21.07,13.53"/>
    </edge>
    <edge id=":16_11" function="internal">
        <lane id=":16_11_0" index="0" speed="1.00" length="1.61" width="0.15" shape="22.69,12.53 22.50,12.63 22.32,12.70 22.15,12.73 22.00,12.72 21.85,12.68 21.72,12.59 21.60,12.47 21.50,12.32 21.40,12.12"/>
    </edge>
    <edge id=":16_12" function="internal">
        <lane id=":16_12_0" index="0" speed="1.00" length="1.07" width="0.15" shape="21.68,12.01 21.74,12.13 21.81,12.24 21.89,12.32 21.98,12.37 22.07,12.40 22.17,12.41 22.28,12.39 22.40,12.34 22.53,12.27"/>
    </edge>
    <edge id=":16_13" function="internal">
        <lane id=":16_13_0" index="0" speed="1.00" length="1.90" width="0.15" shape="21.68,12.01 22.42,13.75"/>
    </edge>
    <edge id=":16_14" function="internal">
        <lane id=":16_14_0" index="0" speed="1.00" length="0.67" width="0.15" shape="21.68,12.01 21.76,12.23 21.80,12.45 21.82,12.66"/>
    </edge>
    <edge id=":16_15" function="internal">
        <lane id=":16_15_0" index="0" speed="1.00" length="0.48" width="0.15" shape="21.54,12.06 21.62,12.22 21.71,12.36 21.81,12.45"/>
    </edge>
    <edge id=":16_16" function="internal">
        <lane id=":16_16_0" index="0" speed="1.00" length="1.90" width="0.15" shape="21.54,12.06 22.28,13.81"/>
    </edge>
    <edge id=":16_17" function="internal">
        <lane id=":16_17_0" index="0" speed="1.00" length="0.60" width="0.15" shape="21.54,12.06 21.61,12.27 21.65,12.46 21.66,12.64"/>
    </edge>
    <edge id=":16_27" function="internal">
        <lane id=":16_27_0" index="0" speed="1.00" length="1.25" width="0.15" shape="21.82,12.66 21.79,12.85 21.73,13.04 21.64,13.21 21.51,13.37 21.35,13.52 21.15,13.66"/>
    </edge>
    <edge id=":16_28" function="internal">
        <lane id=":16_28_0" index="0" speed="1.00" length="0.86" width="0.15" shape="21.81,12.45 21.92,12.52 22.03,12.56 22.16,12.57 22.30,12.54 22.45,12.49 22.61,12.40"/>
    </edge>
    <edge id=":16_29" function="internal">
        <lane id=":16_29_0" index="0" speed="1.00" length="1.11" width="0.15" shape="21.66,12.64 21.64,12.82 21.59,12.98 21.51,13.13 21.39,13.27 21.25,13.41 21.07,13.53"/>
    </edge>
    <edge id=":16_18" function="internal">
        <lane id=":16_18_0" index="0" speed="1.00" length="1.27" width="0.15" shape="20.92,13.27 21.05,13.18 21.15,13.08 21.24,12.98 21.30,12.86 21.34,12.74 21.36,12.61 21.35,12.48 21.32,12.33 21.26,12.18"/>
    </edge>
    <edge id=":16_19" function="internal">
        <lane id=":16_19_0" index="0" speed="1.00" length="1.90" width="0.15" shape="20.92,13.27 22.53,12.27"/>
    </edge>
    <edge id=":16_20" function="internal">
        <lane id=":16_20_0" index="0" speed="1.00" length="1.88" width="0.15" shape="20.92,13.27 21.14,13.15 21.35,13.08 21.54,13.05 21.72,13.06 21.89,13.11 22.04,13.20 22.18,13.34 22.31,13.53 22.42,13.75"/>
    </edge>
    <edge id=":16_21" function="internal">
        <lane id=":16_21_0" index="0" speed="1.00" length="1.49" width="0.15" shape="20.99,13.40 21.15,13.29 21.27,13.18 21.37,13.05 21.45,12.92 21.49,12.78 21.51,12.63 21.50,12.47 21.46,12.30 21.40,12.12"/>
    </edge>
    <edge id=":16_22" function="internal">
        <lane id=":16_22_0" index="0" speed="1.00" length="1.90" width="0.15" shape="20.99,13.40 22.61,12.40"/>
    </edge>
    <edge id=":16_23" function="internal">
        <lane id=":16_23_0" index="0" speed="1.00" length="1.61" width="0.15" shape="20.99,13.40 21.18,13.30 21.36,13.23 21.53,13.21 21.68,13.22 21.83,13.26 21.96,13.34 22.08,13.46 22.19,13.62 22.28,13.81"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="1.00" length="1.57" width="0.15" shape="27.34,16.45 27.12,16.36 26.95,16.29 26.80,16.24 26.67,16.20 26.54,16.17 26.40,16.16 26.24,16.16 26.05,16.16 25.82,16.16"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" speed="1.00" length="0.59" width="0.15" shape="27.34,16.45 27.15,16.36 26.99,16.25 26.85,16.12"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" speed="1.00" length="1.64" width="0.15" shape="27.40,16.32 27.18,16.22 26.99,16.15 26.84,16.09 26.70,16.05 26.57,16.03 26.42,16.01 26.26,16.01 26.06,16.01 25.82,16.01"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" speed="1.00" length="0.53" width="0.15" shape="27.40,16.32 27.23,16.23 27.09,16.13 26.97,16.02"/>
    </edge>
    <edge id=":2_12" function="internal">
        <lane id=":2_12_0" index="0" speed="1.00" length="1.17" width="0.15" shape="26.85,16.12 26.74,15.98 26.65,15.82 26.58,15.65 26.54,15.46 26.52,15.25 26.52,15.03"/>
    </edge>
    <edge id=":2_13" function="internal">
        <lane id=":2_13_0" index="0" speed="1.00" length="1.05" width="0.15" shape="26.97,16.02 26.87,15.89 26.79,15.75 26.73,15.59 26.69,15.42 26.67,15.24 26.67,15.04"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" speed="1.00" length="1.21" width="0.15" shape="26.97,15.06 26.97,15.22 26.98,15.36 27.01,15.49 27.06,15.61 27.12,15.72 27.19,15.82 27.29,15.90 27.40,15.98 27.52,16.04"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" speed="1.00" length="1.79" width="0.15" shape="26.97,15.06 26.94,15.29 26.89,15.49 26.81,15.66 26.71,15.81 26.58,15.93 26.43,16.03 26.25,16.10 26.05,16.14 25.82,16.16"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" speed="1.00" length="1.39" width="0.15" shape="26.82,15.05 26.82,15.23 26.84,15.39 26.87,15.54 26.92,15.68 26.99,15.81 27.08,15.92 27.19,16.02 27.32,16.11 27.46,16.18"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" speed="1.00" length="1.57" width="0.15" shape="26.82,15.05 26.80,15.25 26.75,15.42 26.68,15.58 26.59,15.71 26.48,15.81 26.35,15.90 26.19,15.96 26.02,16.00 25.82,16.01"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" speed="1.00" length="1.11" width="0.15" shape="25.81,15.71 25.95,15.70 26.08,15.67 26.19,15.63 26.28,15.57 26.36,15.50 26.42,15.40 26.47,15.30 26.51,15.17 26.52,15.03"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" speed="1.00" length="1.77" width="0.15" shape="25.81,15.71 26.07,15.71 26.29,15.71 26.46,15.71 26.62,15.73 26.77,15.75 26.92,15.80 27.08,15.86 27.28,15.94 27.52,16.04"/>
    </edge>
    <edge id=":2_10" function="internal">
        <lane id=":2_10_0" index="0" speed="1.00" length="0.47" width="0.15" shape="25.81,15.86 25.98,15.85 26.13,15.82 26.27,15.76"/>
    </edge>
    <edge id=":2_11" function="internal">
        <lane id=":2_11_0" index="0" speed="1.00" length="1.70" width="0.15" shape="25.81,15.86 26.07,15.86 26.27,15.86 26.44,15.86 26.59,15.88 26.73,15.90 26.88,15.94 27.04,16.00 27.23,16.08 27.46,16.18"/>
    </edge>
    <edge id=":2_14" function="internal">
        <lane id=":2_14_0" index="0" speed="1.00" length="0.87" width="0.15" shape="26.27,15.76 26.38,15.69 26.48,15.60 26.55,15.49 26.61,15.36 26.65,15.21 26.67,15.04"/>
    </edge>
    <edge id=":216_0" function="internal">
        <lane id=":216_0_0" index="0" speed="1.00" length="1.03" width="0.15" shape="11.78,8.50 11.65,8.43 11.53,8.40 11.42,8.38 11.33,8.40 11.25,8.44 11.18,8.50 11.12,8.59 11.08,8.71 11.04,8.85"/>
    </edge>
    <edge id=":216_1" function="internal">
        <lane id=":216_1_0" index="0" speed="1.00" length="1.88" width="0.15" shape="11.78,8.50 11.56,8.37 11.38,8.23 11.21,8.08 11.08,7.93 10.97,7.76 10.88,7.59 10.82,7.41 10.78,7.22 10.77,7.02"/>
    </edge>
    <edge id=":216_2" function="internal">
        <lane id=":216_2_0" index="0" speed="1.00" length="1.35" width="0.15" shape="11.85,8.37 11.68,8.28 11.52,8.23 11.39,8.22 11.26,8.24 11.16,8.29 11.07,8.37 10.99,8.49 10.94,8.64 10.90,8.83"/>
    </edge>
    <edge id=":216_3" function="internal">
        <lane id=":216_3_0" index="0" speed="1.00" length="1.72" width="0.15" shape="11.85,8.37 11.65,8.25 11.48,8.12 11.33,7.99 11.20,7.84 11.10,7.69 11.02,7.54 10.96,7.37 10.93,7.20 10.92,7.02"/>
    </edge>
    <edge id=":216_4" function="internal">
        <lane id=":216_4_0" index="0" speed="1.00" length="1.44" width="0.15" shape="11.22,7.02 11.22,7.23 11.25,7.39 11.29,7.53 11.35,7.64 11.43,7.74 11.54,7.83 11.66,7.91 11.82,8.00 12.00,8.11"/>
    </edge>
    <edge id=":216_5" function="internal">
        <lane id=":216_5_0" index="0" speed="1.00" length="1.84" width="0.15" shape="11.22,7.02 11.22,7.30 11.21,7.52 11.20,7.70 11.19,7.87 11.18,8.02 11.15,8.18 11.13,8.36 11.09,8.58 11.04,8.85"/>
    </edge>
    <edge id=":216_6" function="internal">
        <lane id=":216_6_0" index="0" speed="1.00" length="0.72" width="0.15" shape="11.07,7.02 11.07,7.25 11.10,7.43 11.14,7.59 11.21,7.72"/>
    </edge>
    <edge id=":216_7" function="internal">
        <lane id=":216_7_0" index="0" speed="1.00" length="1.81" width="0.15" shape="11.07,7.02 11.07,7.29 11.06,7.51 11.05,7.69 11.04,7.85 11.03,8.00 11.01,8.16 10.98,8.34 10.94,8.56 10.90,8.83"/>
    </edge>
    <edge id=":216_12" function="internal">
        <lane id=":216_12_0" index="0" speed="1.00" length="0.89" width="0.15" shape="11.21,7.72 11.30,7.83 11.41,7.93 11.55,8.02 11.72,8.12 11.92,8.24"/>
    </edge>
    <edge id=":216_8" function="internal">
        <lane id=":216_8_0" index="0" speed="1.00" length="1.76" width="0.15" shape="10.60,8.78 10.64,8.52 10.68,8.31 10.71,8.13 10.73,7.98 10.74,7.83 10.75,7.68 10.76,7.50 10.77,7.29 10.77,7.02"/>
    </edge>
    <edge id=":216_9" function="internal">
        <lane id=":216_9_0" index="0" speed="1.00" length="0.72" width="0.15" shape="10.60,8.78 10.66,8.51 10.74,8.28 10.85,8.11"/>
    </edge>
    <edge id=":216_10" function="internal">
        <lane id=":216_10_0" index="0" speed="1.00" length="1.79" width="0.15" shape="10.75,8.80 10.79,8.54 10.83,8.32 10.86,8.15 10.88,7.99 10.89,7.84 10.90,7.69 10.91,7.51 10.92,7.29 10.92,7.02"/>
    </edge>
    <edge id=":216_11" function="internal">
        <lane id=":216_11_0" index="0" speed="1.00" length="0.60" width="0.15" shape="10.75,8.80 10.80,8.57 10.87,8.39 10.96,8.24"/>
    </edge>
    <edge id=":216_13" function="internal">
        <lane id=":216_13_0" index="0" speed="1.00" length="1.25" width="0.15" shape="10.85,8.11 10.98,7.99 11.14,7.91 11.32,7.89 11.52,7.91 11.75,7.98 12.00,8.11"/>
    </edge>
    <edge id=":216_14" function="internal">
        <lane id=":216_14_0" index="0" speed="1.00" length="1.05" width="0.15" shape="10.96,8.24 11.07,8.14 11.20,8.07 11.35,8.05 11.52,8.07 11.71,8.13 11.92,8.24"/>
    </edge>
    <edge id=":226_0" function="internal">
        <lane id=":226_0_0" index="0" speed="1.00" length="0.10" width="0.15" shape="15.60,7.22 15.61,7.30"/>
        <lane id=":226_0_1" index="1" speed="1.00" length="0.10" width="0.15" shape="15.46,7.27 15.46,7.29"/>
    </edge>
    <edge id=":226_2" function="internal">
        <lane id=":226_2_0" index="0" speed="1.00" length="0.10" width="0.15" shape="15.17,7.28 15.18,7.36"/>
        <lane id=":226_2_1" index="1" speed="1.00" length="0.10" width="0.15" shape="15.32,7.29 15.32,7.31"/>
    </edge>
    <edge id=":231_0" function="internal">
        <lane id=":231_0_0" index="0" speed="1.00" length="1.81" width="0.15" shape="7.53,9.63 7.35,9.50 7.17,9.40 6.99,9.31 6.80,9.24 6.62,9.20 6.42,9.17 6.23,9.16 6.03,9.18 5.83,9.21"/>
    </edge>
    <edge id=":231_1" function="internal">
        <lane id=":231_1_0" index="0" speed="1.00" length="1.97" width="0.15" shape="7.53,9.63 7.32,9.46 7.15,9.28 7.01,9.10 6.90,8.91 6.82,8.72 6.78,8.53 6.76,8.33 6.78,8.13 6.83,7.93"/>
    </edge>
    <edge id=":231_2" function="internal">
        <lane id=":231_2_0" index="0" speed="1.00" length="1.95" width="0.15" shape="7.62,9.51 7.43,9.38 7.24,9.26 7.04,9.17 6.85,9.10 6.64,9.05 6.44,9.02 6.23,9.01 6.01,9.03 5.79,9.07"/>
    </edge>
    <edge id=":231_3" function="internal">
        <lane id=":231_3_0" index="0" speed="1.00" length="1.78" width="0.15" shape="7.62,9.51 7.43,9.35 7.27,9.19 7.14,9.02 7.04,8.86 6.97,8.69 6.93,8.51 6.91,8.34 6.93,8.16 6.97,7.98"/>
    </edge>
    <edge id=":231_4" function="internal">
        <lane id=":231_4_0" index="0" speed="1.00" length="1.47" width="0.15" shape="7.26,8.07 7.21,8.26 7.19,8.43 7.20,8.57 7.23,8.70 7.30,8.81 7.39,8.92 7.50,9.03 7.64,9.15 7.81,9.28"/>
    </edge>
    <edge id=":231_5" function="internal">
        <lane id=":231_5_0" index="0" speed="1.00" length="1.88" width="0.15" shape="7.26,8.07 7.17,8.34 7.11,8.55 7.06,8.73 7.02,8.89 6.98,9.05 6.95,9.21 6.92,9.40 6.88,9.62 6.83,9.90"/>
    </edge>
    <edge id=":231_6" function="internal">
        <lane id=":231_6_0" index="0" speed="1.00" length="0.60" width="0.15" shape="7.26,8.07 7.18,8.26 7.09,8.43 6.97,8.59"/>
    </edge>
    <edge id=":231_7" function="internal">
        <lane id=":231_7_0" index="0" speed="1.00" length="0.48" width="0.15" shape="7.11,8.02 7.08,8.18 7.07,8.34 7.08,8.50"/>
    </edge>
    <edge id=":231_8" function="internal">
        <lane id=":231_8_0" index="0" speed="1.00" length="1.90" width="0.15" shape="7.11,8.02 7.03,8.29 6.96,8.51 6.91,8.70 6.87,8.86 6.84,9.01 6.81,9.18 6.77,9.36 6.73,9.59 6.69,9.87"/>
    </edge>
    <edge id=":231_9" function="internal">
        <lane id=":231_9_0" index="0" speed="1.00" length="0.55" width="0.15" shape="7.11,8.02 7.05,8.20 6.96,8.35 6.85,8.50"/>
    </edge>
    <edge id=":231_22" function="internal">
        <lane id=":231_22_0" index="0" speed="1.00" length="1.33" width="0.15" shape="6.97,8.59 6.84,8.74 6.68,8.86 6.50,8.97 6.29,9.07 6.07,9.15 5.83,9.21"/>
    </edge>
    <edge id=":231_23" function="internal">
        <lane id=":231_23_0" index="0" speed="1.00" length="1.12" width="0.15" shape="7.08,8.50 7.12,8.65 7.19,8.80 7.28,8.95 7.40,9.10 7.54,9.25 7.71,9.39"/>
    </edge>
    <edge id=":231_24" function="internal">
        <lane id=":231_24_0" index="0" speed="1.00" length="1.22" width="0.15" shape="6.85,8.50 6.73,8.63 6.58,8.75 6.41,8.85 6.23,8.93 6.02,9.01 5.79,9.07"/>
    </edge>
    <edge id=":231_10" function="internal">
        <lane id=":231_10_0" index="0" speed="1.00" length="1.49" width="0.15" shape="5.73,8.77 5.94,8.73 6.12,8.68 6.27,8.64 6.40,8.58 6.51,8.51 6.60,8.41 6.68,8.29 6.76,8.13 6.83,7.93"/>
    </edge>
    <edge id=":231_11" function="internal">
        <lane id=":231_11_0" index="0" speed="1.00" length="2.21" width="0.15" shape="5.73,8.77 5.98,8.73 6.22,8.71 6.46,8.72 6.70,8.75 6.93,8.81 7.15,8.89 7.37,8.99 7.59,9.12 7.81,9.28"/>
    </edge>
    <edge id=":231_12" function="internal">
        <lane id=":231_12_0" index="0" speed="1.00" length="2.03" width="0.15" shape="5.73,8.77 6.01,8.73 6.25,8.73 6.45,8.77 6.61,8.85 6.74,8.97 6.82,9.14 6.86,9.35 6.87,9.60 6.83,9.90"/>
    </edge>
    <edge id=":231_13" function="internal">
        <lane id=":231_13_0" index="0" speed="1.00" length="1.66" width="0.15" shape="5.76,8.92 5.99,8.87 6.19,8.82 6.36,8.76 6.50,8.70 6.62,8.62 6.72,8.51 6.81,8.37 6.89,8.20 6.97,7.98"/>
    </edge>
    <edge id=":231_14" function="internal">
        <lane id=":231_14_0" index="0" speed="1.00" length="2.08" width="0.15" shape="5.76,8.92 5.99,8.88 6.22,8.86 6.45,8.87 6.67,8.90 6.89,8.95 7.10,9.03 7.31,9.13 7.51,9.25 7.71,9.39"/>
    </edge>
    <edge id=":231_15" function="internal">
        <lane id=":231_15_0" index="0" speed="1.00" length="1.71" width="0.15" shape="5.76,8.92 6.00,8.88 6.20,8.88 6.37,8.92 6.50,8.99 6.61,9.09 6.67,9.23 6.71,9.41 6.71,9.62 6.69,9.87"/>
    </edge>
    <edge id=":231_16" function="internal">
        <lane id=":231_16_0" index="0" speed="1.00" length="1.07" width="0.15" shape="6.39,9.82 6.41,9.66 6.41,9.53 6.39,9.41 6.34,9.32 6.28,9.26 6.20,9.21 6.09,9.19 5.97,9.19 5.83,9.21"/>
    </edge>
    <edge id=":231_17" function="internal">
        <lane id=":231_17_0" index="0" speed="1.00" length="1.94" width="0.15" shape="6.39,9.82 6.44,9.53 6.48,9.30 6.51,9.11 6.54,8.94 6.58,8.78 6.62,8.62 6.67,8.43 6.74,8.21 6.83,7.93"/>
    </edge>
    <edge id=":231_18" function="internal">
        <lane id=":231_18_0" index="0" speed="1.00" length="0.77" width="0.15" shape="6.39,9.82 6.46,9.52 6.55,9.29 6.66,9.11"/>
    </edge>
    <edge id=":231_19" function="internal">
        <lane id=":231_19_0" index="0" speed="1.00" length="0.53" width="0.15" shape="6.54,9.84 6.56,9.64 6.56,9.47 6.53,9.32"/>
    </edge>
    <edge id=":231_20" function="internal">
        <lane id=":231_20_0" index="0" speed="1.00" length="1.92" width="0.15" shape="6.54,9.84 6.59,9.56 6.62,9.33 6.66,9.14 6.69,8.98 6.73,8.82 6.77,8.66 6.82,8.47 6.89,8.25 6.97,7.98"/>
    </edge>
    <edge id=":231_21" function="internal">
        <lane id=":231_21_0" index="0" speed="1.00" length="0.64" width="0.15" shape="6.54,9.84 6.59,9.60 6.67,9.40 6.76,9.26"/>
    </edge>
    <edge id=":231_25" function="internal">
        <lane id=":231_25_0" index="0" speed="1.00" length="1.29" width="0.15" shape="6.66,9.11 6.79,8.99 6.95,8.93 7.13,8.93 7.33,8.99 7.56,9.10 7.81,9.28"/>
    </edge>
    <edge id=":231_26" function="internal">
        <lane id=":231_26_0" index="0" speed="1.00" length="0.87" width="0.15" shape="6.53,9.32 6.47,9.21 6.39,9.12 6.28,9.06 6.15,9.04 5.98,9.04 5.79,9.07"/>
    </edge>
    <edge id=":231_27" function="internal">
        <lane id=":231_27_0" index="0" speed="1.00" length="1.07" width="0.15" shape="6.76,9.26 6.87,9.16 7.00,9.11 7.15,9.11 7.32,9.15 7.51,9.25 7.71,9.39"/>
    </edge>
    <edge id=":245_0" function="internal">
        <lane id=":245_0_0" index="0" speed="1.00" length="1.21" width="0.15" shape="29.13,17.90 29.10,17.76 29.07,17.62 29.02,17.50 28.96,17.38 28.89,17.28 28.81,17.18 28.71,17.10 28.60,17.02 28.47,16.96"/>
    </edge>
    <edge id=":245_1" function="internal">
        <lane id=":245_1_0" index="0" speed="1.00" length="1.71" width="0.15" shape="29.13,17.90 29.12,17.69 29.13,17.50 29.17,17.32 29.23,17.15 29.32,17.00 29.43,16.86 29.57,16.73 29.73,16.62 29.91,16.52"/>
    </edge>
    <edge id=":245_2" function="internal">
        <lane id=":245_2_0" index="0" speed="1.00" length="1.37" width="0.15" shape="29.28,17.89 29.25,17.72 29.21,17.57 29.16,17.43 29.09,17.30 29.01,17.18 28.91,17.07 28.80,16.98 28.67,16.90 28.53,16.82"/>
    </edge>
    <edge id=":245_3" function="internal">
        <lane id=":245_3_0" index="0" speed="1.00" length="1.52" width="0.15" shape="29.28,17.89 29.27,17.70 29.28,17.53 29.32,17.37 29.37,17.22 29.45,17.08 29.55,16.96 29.67,16.85 29.81,16.75 29.98,16.66"/>
    </edge>
    <edge id=":245_4" function="internal">
        <lane id=":245_4_0" index="0" speed="1.00" length="1.15" width="0.15" shape="30.10,16.93 29.98,17.00 29.87,17.07 29.78,17.16 29.71,17.25 29.65,17.35 29.60,17.47 29.58,17.59 29.57,17.72 29.57,17.86"/>
    </edge>
    <edge id=":245_5" function="internal">
        <lane id=":245_5_0" index="0" speed="1.00" length="1.69" width="0.15" shape="30.10,16.93 29.92,17.01 29.73,17.07 29.55,17.11 29.37,17.13 29.19,17.13 29.01,17.12 28.83,17.08 28.65,17.03 28.47,16.96"/>
    </edge>
    <edge id=":245_6" function="internal">
        <lane id=":245_6_0" index="0" speed="1.00" length="1.34" width="0.15" shape="30.04,16.80 29.90,16.87 29.77,16.96 29.66,17.06 29.58,17.17 29.51,17.29 29.46,17.42 29.43,17.56 29.42,17.71 29.42,17.87"/>
    </edge>
    <edge id=":245_7" function="internal">
        <lane id=":245_7_0" index="0" speed="1.00" length="1.56" width="0.15" shape="30.04,16.80 29.87,16.87 29.70,16.92 29.53,16.96 29.36,16.98 29.19,16.98 29.03,16.97 28.86,16.94 28.70,16.89 28.53,16.82"/>
    </edge>
    <edge id=":245_8" function="internal">
        <lane id=":245_8_0" index="0" speed="1.00" length="1.30" width="0.15" shape="28.65,16.55 28.79,16.60 28.93,16.64 29.07,16.67 29.21,16.68 29.35,16.68 29.49,16.66 29.63,16.63 29.77,16.58 29.91,16.52"/>
    </edge>
    <edge id=":245_9" function="internal">
        <lane id=":245_9_0" index="0" speed="1.00" length="0.56" width="0.15" shape="28.65,16.55 28.83,16.64 28.99,16.74 29.12,16.86"/>
    </edge>
    <edge id=":245_10" function="internal">
        <lane id=":245_10_0" index="0" speed="1.00" length="1.43" width="0.15" shape="28.59,16.69 28.74,16.75 28.90,16.79 29.05,16.82 29.20,16.83 29.35,16.83 29.51,16.81 29.66,16.78 29.82,16.73 29.98,16.66"/>
    </edge>
    <edge id=":245_11" function="internal">
        <lane id=":245_11_0" index="0" speed="1.00" length="0.51" width="0.15" shape="28.59,16.69 28.75,16.77 28.89,16.86 29.02,16.97"/>
    </edge>
    <edge id=":245_12" function="internal">
        <lane id=":245_12_0" index="0" speed="1.00" length="1.12" width="0.15" shape="29.12,16.86 29.24,16.99 29.35,17.13 29.43,17.29 29.50,17.47 29.54,17.66 29.57,17.86"/>
    </edge>
    <edge id=":245_13" function="internal">
        <lane id=":245_13_0" index="0" speed="1.00" length="1.01" width="0.15" shape="29.02,16.97 29.13,17.08 29.22,17.22 29.29,17.36 29.35,17.52 29.40,17.69 29.42,17.87"/>
    </edge>
    <edge id=":260_0" function="internal">
        <lane id=":260_0_0" index="0" speed="1.00" length="1.05" width="0.15" shape="31.96,16.82 31.92,16.68 31.87,16.57 31.81,16.48 31.74,16.41 31.65,16.37 31.55,16.35 31.44,16.35 31.32,16.38 31.19,16.43"/>
    </edge>
    <edge id=":260_1" function="internal">
        <lane id=":260_1_0" index="0" speed="1.00" length="1.98" width="0.15" shape="31.96,16.82 31.62,14.87"/>
    </edge>
    <edge id=":260_2" function="internal">
        <lane id=":260_2_0" index="0" speed="1.00" length="1.99" width="0.15" shape="31.96,16.82 31.92,16.58 31.92,16.35 31.95,16.14 32.01,15.94 32.10,15.77 32.23,15.60 32.39,15.46 32.58,15.33 32.80,15.22"/>
    </edge>
    <edge id=":260_3" function="internal">
        <lane id=":260_3_0" index="0" speed="1.00" length="1.34" width="0.15" shape="32.11,16.79 32.06,16.62 31.99,16.47 31.92,16.35 31.82,16.27 31.71,16.21 31.59,16.19 31.45,16.19 31.29,16.23 31.12,16.30"/>
    </edge>
    <edge id=":260_4" function="internal">
        <lane id=":260_4_0" index="0" speed="1.00" length="1.97" width="0.15" shape="32.11,16.79 31.77,14.85"/>
    </edge>
    <edge id=":260_5" function="internal">
        <lane id=":260_5_0" index="0" speed="1.00" length="1.79" width="0.15" shape="32.11,16.79 32.07,16.57 32.07,16.37 32.10,16.18 32.15,16.01 32.23,15.85 32.35,15.70 32.49,15.57 32.66,15.46 32.86,15.36"/>
    </edge>
    <edge id=":260_6" function="internal">
        <lane id=":260_6_0" index="0" speed="1.00" length="1.37" width="0.15" shape="32.98,15.63 32.83,15.71 32.70,15.80 32.59,15.90 32.50,16.01 32.43,16.13 32.39,16.26 32.37,16.41 32.37,16.56 32.40,16.73"/>
    </edge>
    <edge id=":260_7" function="internal">
        <lane id=":260_7_0" index="0" speed="1.00" length="1.97" width="0.15" shape="32.98,15.63 31.19,16.43"/>
    </edge>
    <edge id=":260_8" function="internal">
        <lane id=":260_8_0" index="0" speed="1.00" length="0.70" width="0.15" shape="32.98,15.63 32.73,15.72 32.50,15.77 32.30,15.77"/>
    </edge>
    <edge id=":260_9" function="internal">
        <lane id=":260_9_0" index="0" speed="1.00" length="0.71" width="0.15" shape="32.92,15.49 32.74,15.58 32.59,15.68 32.47,15.80 32.37,15.93"/>
    </edge>
    <edge id=":260_10" function="internal">
        <lane id=":260_10_0" index="0" speed="1.00" length="1.97" width="0.15" shape="32.92,15.49 31.12,16.30"/>
    </edge>
    <edge id=":260_11" function="internal">
        <lane id=":260_11_0" index="0" speed="1.00" length="0.59" width="0.15" shape="32.92,15.49 32.71,15.57 32.52,15.61 32.35,15.61"/>
    </edge>
    <edge id=":260_24" function="internal">
        <lane id=":260_24_0" index="0" speed="1.00" length="1.23" width="0.15" shape="32.30,15.77 32.13,15.73 31.98,15.65 31.85,15.52 31.75,15.35 31.67,15.13 31.62,14.87"/>
    </edge>
    <edge id=":260_25" function="internal">
        <lane id=":260_25_0" index="0" speed="1.00" length="0.86" width="0.15" shape="32.37,15.93 32.29,16.07 32.24,16.22 32.22,16.39 32.22,16.57 32.25,16.76"/>
    </edge>
    <edge id=":260_26" function="internal">
        <lane id=":260_26_0" index="0" speed="1.00" length="1.05" width="0.15" shape="32.35,15.61 32.20,15.58 32.07,15.51 31.96,15.40 31.88,15.25 31.81,15.07 31.77,14.85"/>
    </edge>
    <edge id=":260_12" function="internal">
        <lane id=":260_12_0" index="0" speed="1.00" length="1.05" width="0.15" shape="32.06,14.80 32.09,14.95 32.13,15.06 32.19,15.16 32.26,15.23 32.34,15.27 32.43,15.30 32.54,15.29 32.67,15.27 32.80,15.22"/>
    </edge>
    <edge id=":260_13" function="internal">
        <lane id=":260_13_0" index="0" speed="1.00" length="1.96" width="0.15" shape="32.06,14.80 32.40,16.73"/>
    </edge>
    <edge id=":260_14" function="internal">
        <lane id=":260_14_0" index="0" speed="1.00" length="2.01" width="0.15" shape="32.06,14.80 32.08,15.05 32.08,15.28 32.04,15.50 31.97,15.69 31.87,15.88 31.75,16.04 31.59,16.19 31.40,16.32 31.19,16.43"/>
    </edge>
    <edge id=":260_15" function="internal">
        <lane id=":260_15_0" index="0" speed="1.00" length="1.34" width="0.15" shape="31.91,14.83 31.95,15.01 32.00,15.16 32.08,15.28 32.16,15.37 32.27,15.43 32.39,15.46 32.53,15.45 32.69,15.42 32.86,15.36"/>
    </edge>
    <edge id=":260_16" function="internal">
        <lane id=":260_16_0" index="0" speed="1.00" length="1.97" width="0.15" shape="31.91,14.83 32.25,16.76"/>
    </edge>
    <edge id=":260_17" function="internal">
        <lane id=":260_17_0" index="0" speed="1.00" length="1.81" width="0.15" shape="31.91,14.83 31.93,15.05 31.93,15.26 31.89,15.45 31.83,15.63 31.74,15.79 31.63,15.94 31.49,16.08 31.32,16.19 31.12,16.30"/>
    </edge>
    <edge id=":260_18" function="internal">
        <lane id=":260_18_0" index="0" speed="1.00" length="1.42" width="0.15" shape="31.00,16.03 31.15,15.94 31.28,15.85 31.39,15.75 31.48,15.63 31.55,15.50 31.60,15.36 31.63,15.21 31.63,15.04 31.62,14.87"/>
    </edge>
    <edge id=":260_19" function="internal">
        <lane id=":260_19_0" index="0" speed="1.00" length="1.98" width="0.15" shape="31.00,16.03 32.80,15.22"/>
    </edge>
    <edge id=":260_20" function="internal">
        <lane id=":260_20_0" index="0" speed="1.00" length="0.69" width="0.15" shape="31.00,16.03 31.24,15.93 31.46,15.88 31.66,15.87"/>
    </edge>
    <edge id=":260_21" function="internal">
        <lane id=":260_21_0" index="0" speed="1.00" length="0.55" width="0.15" shape="31.06,16.16 31.24,16.07 31.39,15.96 31.51,15.84"/>
    </edge>
    <edge id=":260_22" function="internal">
        <lane id=":260_22_0" index="0" speed="1.00" length="1.97" width="0.15" shape="31.06,16.16 32.86,15.36"/>
    </edge>
    <edge id=":260_23" function="internal">
        <lane id=":260_23_0" index="0" speed="1.00" length="0.59" width="0.15" shape="31.06,16.16 31.27,16.08 31.46,16.04 31.63,16.03"/>
    </edge>
    <edge id=":260_27" function="internal">
        <lane id=":260_27_0" index="0" speed="1.00" length="1.22" width="0.15" shape="31.66,15.87 31.84,15.90 32.00,15.98 32.13,16.10 32.24,16.27 32.33,16.48 32.40,16.73"/>
    </edge>
    <edge id=":260_28" function="internal">
        <lane id=":260_28_0" index="0" speed="1.00" length="1.06" width="0.15" shape="31.51,15.84 31.61,15.71 31.69,15.57 31.75,15.41 31.78,15.23 31.78,15.05 31.77,14.85"/>
    </edge>
    <edge id=":260_29" function="internal">
        <lane id=":260_29_0" index="0" speed="1.00" length="1.04" width="0.15" shape="31.63,16.03 31.78,16.06 31.91,16.12 32.02,16.23 32.12,16.37 32.19,16.55 32.25,16.76"/>
    </edge>
    <edge id=":274_0" function="internal">
        <lane id=":274_0_0" index="0" speed="1.00" length="2.11" width="0.15" shape="29.59,21.75 29.30,19.65"/>
    </edge>
    <edge id=":274_1" function="internal">
        <lane id=":274_1_0" index="0" speed="1.00" length="0.76" width="0.15" shape="29.59,21.75 29.56,21.47 29.56,21.22 29.59,20.99"/>
    </edge>
    <edge id=":274_2" function="internal">
        <lane id=":274_2_0" index="0" speed="1.00" length="2.10" width="0.15" shape="29.74,21.72 29.45,19.64"/>
    </edge>
    <edge id=":274_3" function="internal">
        <lane id=":274_3_0" index="0" speed="1.00" length="0.88" width="0.15" shape="29.74,21.72 29.71,21.47 29.71,21.25 29.74,21.04 29.79,20.85"/>
    </edge>
    <edge id=":274_22" function="internal">
        <lane id=":274_22_0" index="0" speed="1.00" length="1.34" width="0.15" shape="29.59,20.99 29.65,20.78 29.75,20.60 29.88,20.43 30.04,20.28 30.24,20.16 30.47,20.05"/>
    </edge>
    <edge id=":274_23" function="internal">
        <lane id=":274_23_0" index="0" speed="1.00" length="1.01" width="0.15" shape="29.79,20.85 29.88,20.68 30.00,20.53 30.14,20.40 30.32,20.29 30.52,20.20"/>
    </edge>
    <edge id=":274_4" function="internal">
        <lane id=":274_4_0" index="0" speed="1.00" length="1.47" width="0.15" shape="30.63,20.48 30.47,20.55 30.34,20.63 30.23,20.74 30.14,20.85 30.07,20.99 30.03,21.13 30.01,21.30 30.01,21.47 30.03,21.67"/>
    </edge>
    <edge id=":274_5" function="internal">
        <lane id=":274_5_0" index="0" speed="1.00" length="2.02" width="0.15" shape="30.63,20.48 30.35,20.58 30.12,20.67 29.94,20.76 29.78,20.84 29.63,20.92 29.49,21.02 29.32,21.15 29.13,21.30 28.90,21.48"/>
    </edge>
    <edge id=":274_6" function="internal">
        <lane id=":274_6_0" index="0" speed="1.00" length="1.93" width="0.15" shape="30.63,20.48 30.37,20.56 30.15,20.59 29.95,20.59 29.77,20.54 29.62,20.45 29.50,20.31 29.41,20.14 29.34,19.92 29.30,19.65"/>
    </edge>
    <edge id=":274_7" function="internal">
        <lane id=":274_7_0" index="0" speed="1.00" length="1.68" width="0.15" shape="30.57,20.34 30.39,20.42 30.24,20.52 30.11,20.63 30.01,20.77 29.93,20.92 29.88,21.09 29.86,21.27 29.86,21.47 29.89,21.69"/>
    </edge>
    <edge id=":274_8" function="internal">
        <lane id=":274_8_0" index="0" speed="1.00" length="2.06" width="0.15" shape="30.57,20.34 30.29,20.45 30.06,20.54 29.87,20.62 29.71,20.71 29.56,20.79 29.41,20.90 29.24,21.02 29.04,21.17 28.80,21.37"/>
    </edge>
    <edge id=":274_9" function="internal">
        <lane id=":274_9_0" index="0" speed="1.00" length="1.64" width="0.15" shape="30.57,20.34 30.36,20.40 30.17,20.44 30.00,20.43 29.85,20.39 29.72,20.31 29.62,20.20 29.54,20.05 29.48,19.86 29.45,19.64"/>
    </edge>
    <edge id=":274_10" function="internal">
        <lane id=":274_10_0" index="0" speed="1.00" length="1.05" width="0.15" shape="29.75,19.61 29.77,19.75 29.81,19.87 29.86,19.97 29.92,20.04 30.00,20.09 30.10,20.12 30.21,20.12 30.33,20.10 30.47,20.05"/>
    </edge>
    <edge id=":274_11" function="internal">
        <lane id=":274_11_0" index="0" speed="1.00" length="2.08" width="0.15" shape="29.75,19.61 30.03,21.67"/>
    </edge>
    <edge id=":274_12" function="internal">
        <lane id=":274_12_0" index="0" speed="1.00" length="0.71" width="0.15" shape="29.75,19.61 29.76,19.85 29.74,20.09 29.70,20.31"/>
    </edge>
    <edge id=":274_13" function="internal">
        <lane id=":274_13_0" index="0" speed="1.00" length="0.61" width="0.15" shape="29.60,19.62 29.63,19.81 29.67,19.96 29.74,20.08 29.82,20.18"/>
    </edge>
    <edge id=":274_14" function="internal">
        <lane id=":274_14_0" index="0" speed="1.00" length="2.09" width="0.15" shape="29.60,19.62 29.89,21.69"/>
    </edge>
    <edge id=":274_15" function="internal">
        <lane id=":274_15_0" index="0" speed="1.00" length="0.66" width="0.15" shape="29.60,19.62 29.61,19.85 29.59,20.07 29.55,20.28"/>
    </edge>
    <edge id=":274_24" function="internal">
        <lane id=":274_24_0" index="0" speed="1.00" length="1.45" width="0.15" shape="29.70,20.31 29.63,20.53 29.54,20.74 29.42,20.94 29.27,21.13 29.10,21.31 28.90,21.48"/>
    </edge>
    <edge id=":274_25" function="internal">
        <lane id=":274_25_0" index="0" speed="1.00" length="0.73" width="0.15" shape="29.82,20.18 29.93,20.24 30.05,20.27 30.19,20.28 30.34,20.25 30.52,20.20"/>
    </edge>
    <edge id=":274_26" function="internal">
        <lane id=":274_26_0" index="0" speed="1.00" length="1.35" width="0.15" shape="29.55,20.28 29.49,20.48 29.40,20.67 29.29,20.86 29.15,21.03 28.99,21.20 28.80,21.37"/>
    </edge>
    <edge id=":274_16" function="internal">
        <lane id=":274_16_0" index="0" speed="1.00" length="1.70" width="0.15" shape="28.62,21.13 28.78,20.99 28.92,20.85 29.03,20.70 29.13,20.54 29.21,20.37 29.26,20.20 29.29,20.03 29.31,19.84 29.30,19.65"/>
    </edge>
    <edge id=":274_17" function="internal">
        <lane id=":274_17_0" index="0" speed="1.00" length="2.16" width="0.15" shape="28.62,21.13 28.87,20.93 29.07,20.77 29.25,20.64 29.40,20.53 29.56,20.44 29.73,20.36 29.93,20.27 30.17,20.17 30.47,20.05"/>
    </edge>
    <edge id=":274_18" function="internal">
        <lane id=":274_18_0" index="0" speed="1.00" length="2.06" width="0.15" shape="28.62,21.13 28.86,20.96 29.09,20.84 29.29,20.78 29.47,20.78 29.63,20.84 29.76,20.96 29.87,21.14 29.97,21.37 30.03,21.67"/>
    </edge>
    <edge id=":274_19" function="internal">
        <lane id=":274_19_0" index="0" speed="1.00" length="1.85" width="0.15" shape="28.71,21.25 28.88,21.10 29.03,20.94 29.16,20.78 29.27,20.60 29.35,20.42 29.41,20.24 29.44,20.05 29.46,19.85 29.45,19.64"/>
    </edge>
    <edge id=":274_20" function="internal">
        <lane id=":274_20_0" index="0" speed="1.00" length="2.11" width="0.15" shape="28.71,21.25 28.96,21.05 29.16,20.90 29.33,20.77 29.48,20.66 29.63,20.57 29.80,20.49 29.99,20.40 30.23,20.31 30.52,20.20"/>
    </edge>
    <edge id=":274_21" function="internal">
        <lane id=":274_21_0" index="0" speed="1.00" length="1.71" width="0.15" shape="28.71,21.25 28.91,21.10 29.10,21.01 29.27,20.96 29.42,20.96 29.55,21.01 29.66,21.11 29.75,21.25 29.83,21.45 29.89,21.69"/>
    </edge>
    <edge id=":389_0" function="internal">
        <lane id=":389_0_0" index="0" speed="1.00" length="1.46" width="0.15" shape="36.99,14.73 36.83,14.62 36.67,14.53 36.51,14.47 36.36,14.42 36.21,14.40 36.06,14.39 35.91,14.40 35.76,14.44 35.61,14.49"/>
    </edge>
    <edge id=":389_1" function="internal">
        <lane id=":389_1_0" index="0" speed="1.00" length="2.21" width="0.15" shape="36.99,14.73 36.73,14.54 36.52,14.37 36.36,14.22 36.23,14.06 36.14,13.90 36.06,13.72 36.00,13.50 35.95,13.24 35.89,12.92"/>
    </edge>
    <edge id=":389_2" function="internal">
        <lane id=":389_2_0" index="0" speed="1.00" length="2.01" width="0.15" shape="36.99,14.73 36.78,14.55 36.62,14.38 36.51,14.20 36.46,14.03 36.47,13.85 36.53,13.68 36.64,13.50 36.81,13.32 37.04,13.14"/>
    </edge>
    <edge id=":389_3" function="internal">
        <lane id=":389_3_0" index="0" speed="1.00" length="1.62" width="0.15" shape="37.08,14.60 36.90,14.49 36.73,14.39 36.55,14.32 36.38,14.27 36.21,14.25 36.05,14.24 35.88,14.25 35.72,14.29 35.55,14.35"/>
    </edge>
    <edge id=":389_4" function="internal">
        <lane id=":389_4_0" index="0" speed="1.00" length="2.09" width="0.15" shape="37.08,14.60 36.83,14.42 36.64,14.27 36.48,14.12 36.36,13.98 36.27,13.82 36.20,13.65 36.14,13.44 36.09,13.20 36.04,12.90"/>
    </edge>
    <edge id=":389_5" function="internal">
        <lane id=":389_5_0" index="0" speed="1.00" length="1.70" width="0.15" shape="37.08,14.60 36.90,14.46 36.76,14.31 36.68,14.16 36.63,14.02 36.64,13.87 36.69,13.72 36.79,13.57 36.93,13.41 37.13,13.26"/>
    </edge>
    <edge id=":389_6" function="internal">
        <lane id=":389_6_0" index="0" speed="1.00" length="1.96" width="0.15" shape="37.30,13.50 37.06,13.68 36.87,13.81 36.71,13.93 36.56,14.02 36.42,14.11 36.27,14.19 36.10,14.27 35.88,14.37 35.61,14.49"/>
    </edge>
    <edge id=":389_7" function="internal">
        <lane id=":389_7_0" index="0" speed="1.00" length="0.75" width="0.15" shape="37.30,13.50 37.05,13.66 36.83,13.77 36.62,13.81"/>
    </edge>
    <edge id=":389_8" function="internal">
        <lane id=":389_8_0" index="0" speed="1.00" length="1.93" width="0.15" shape="37.21,13.38 36.98,13.55 36.79,13.69 36.63,13.80 36.49,13.89 36.35,13.97 36.20,14.05 36.03,14.14 35.82,14.24 35.55,14.35"/>
    </edge>
    <edge id=":389_9" function="internal">
        <lane id=":389_9_0" index="0" speed="1.00" length="0.63" width="0.15" shape="37.21,13.38 37.01,13.51 36.82,13.60 36.65,13.64"/>
    </edge>
    <edge id=":389_22" function="internal">
        <lane id=":389_22_0" index="0" speed="1.00" length="1.28" width="0.15" shape="36.62,13.81 36.44,13.80 36.29,13.74 36.15,13.62 36.04,13.44 35.95,13.21 35.89,12.92"/>
    </edge>
    <edge id=":389_23" function="internal">
        <lane id=":389_23_0" index="0" speed="1.00" length="1.07" width="0.15" shape="36.65,13.64 36.50,13.63 36.37,13.58 36.26,13.48 36.16,13.33 36.09,13.14 36.04,12.90"/>
    </edge>
    <edge id=":389_10" function="internal">
        <lane id=":389_10_0" index="0" speed="1.00" length="1.02" width="0.15" shape="36.33,12.85 36.37,12.99 36.41,13.11 36.46,13.20 36.53,13.26 36.61,13.29 36.70,13.29 36.80,13.27 36.91,13.22 37.04,13.14"/>
    </edge>
    <edge id=":389_11" function="internal">
        <lane id=":389_11_0" index="0" speed="1.00" length="1.77" width="0.15" shape="36.33,12.85 37.25,14.36"/>
    </edge>
    <edge id=":389_12" function="internal">
        <lane id=":389_12_0" index="0" speed="1.00" length="1.96" width="0.15" shape="36.33,12.85 36.37,13.11 36.37,13.36 36.35,13.58 36.29,13.78 36.21,13.97 36.11,14.13 35.97,14.27 35.81,14.39 35.61,14.49"/>
    </edge>
    <edge id=":389_13" function="internal">
        <lane id=":389_13_0" index="0" speed="1.00" length="1.35" width="0.15" shape="36.19,12.87 36.23,13.06 36.29,13.22 36.36,13.34 36.45,13.42 36.55,13.46 36.67,13.47 36.81,13.43 36.96,13.37 37.13,13.26"/>
    </edge>
    <edge id=":389_14" function="internal">
        <lane id=":389_14_0" index="0" speed="1.00" length="1.88" width="0.15" shape="36.19,12.87 37.16,14.48"/>
    </edge>
    <edge id=":389_15" function="internal">
        <lane id=":389_15_0" index="0" speed="1.00" length="1.75" width="0.15" shape="36.19,12.87 36.22,13.11 36.22,13.33 36.20,13.54 36.15,13.72 36.08,13.88 35.99,14.03 35.87,14.16 35.72,14.26 35.55,14.35"/>
    </edge>
    <edge id=":389_16" function="internal">
        <lane id=":389_16_0" index="0" speed="1.00" length="1.35" width="0.15" shape="35.43,14.08 35.56,14.01 35.67,13.93 35.75,13.83 35.82,13.72 35.87,13.59 35.91,13.45 35.92,13.29 35.91,13.11 35.89,12.92"/>
    </edge>
    <edge id=":389_17" function="internal">
        <lane id=":389_17_0" index="0" speed="1.00" length="1.86" width="0.15" shape="35.43,14.08 35.69,13.96 35.89,13.87 36.06,13.79 36.21,13.71 36.34,13.63 36.48,13.54 36.63,13.43 36.81,13.30 37.04,13.14"/>
    </edge>
    <edge id=":389_18" function="internal">
        <lane id=":389_18_0" index="0" speed="1.00" length="0.61" width="0.15" shape="35.43,14.08 35.63,14.00 35.83,13.96 36.03,13.94"/>
    </edge>
    <edge id=":389_19" function="internal">
        <lane id=":389_19_0" index="0" speed="1.00" length="0.48" width="0.15" shape="35.49,14.21 35.64,14.14 35.77,14.04 35.87,13.93"/>
    </edge>
    <edge id=":389_20" function="internal">
        <lane id=":389_20_0" index="0" speed="1.00" length="1.90" width="0.15" shape="35.49,14.21 35.75,14.10 35.96,14.00 36.13,13.92 36.28,13.84 36.41,13.76 36.55,13.67 36.71,13.56 36.90,13.43 37.13,13.26"/>
    </edge>
    <edge id=":389_21" function="internal">
        <lane id=":389_21_0" index="0" speed="1.00" length="0.56" width="0.15" shape="35.49,14.21 35.67,14.15 35.86,14.11 36.04,14.09"/>
    </edge>
    <edge id=":389_24" function="internal">
        <lane id=":389_24_0" index="0" speed="1.00" length="1.32" width="0.15" shape="36.03,13.94 36.23,13.94 36.43,13.97 36.63,14.03 36.84,14.12 37.04,14.22 37.25,14.36"/>
    </edge>
    <edge id=":389_25" function="internal">
        <lane id=":389_25_0" index="0" speed="1.00" length="1.08" width="0.15" shape="35.87,13.93 35.95,13.80 36.01,13.65 36.05,13.49 36.07,13.31 36.06,13.11 36.04,12.90"/>
    </edge>
    <edge id=":389_26" function="internal">
        <lane id=":389_26_0" index="0" speed="1.00" length="1.21" width="0.15" shape="36.04,14.09 36.22,14.09 36.41,14.12 36.59,14.18 36.78,14.25 36.97,14.36 37.16,14.48"/>
    </edge>
    <edge id=":449_0" function="internal">
        <lane id=":449_0_0" index="0" speed="1.00" length="0.75" width="0.15" shape="32.90,19.13 32.91,19.23 32.91,19.31 32.90,19.40 32.88,19.47 32.84,19.53 32.79,19.59 32.73,19.65 32.66,19.69 32.57,19.73"/>
        <lane id=":449_0_1" index="1" speed="1.00" length="0.54" width="0.15" shape="32.75,19.16 32.76,19.23 32.76,19.29 32.75,19.35 32.74,19.40 32.71,19.45 32.68,19.49 32.63,19.53 32.58,19.56 32.52,19.59"/>
    </edge>
    <edge id=":46_0" function="internal">
        <lane id=":46_0_0" index="0" speed="1.00" length="0.10" width="0.15" shape="24.21,19.76 24.17,19.68"/>
        <lane id=":46_0_1" index="1" speed="1.00" length="0.10" width="0.15" shape="24.32,19.66 24.31,19.63"/>
    </edge>
    <edge id=":46_2" function="internal">
        <lane id=":46_2_0" index="0" speed="1.00" length="0.10" width="0.15" shape="24.59,19.54 24.55,19.46"/>
        <lane id=":46_2_1" index="1" speed="1.00" length="0.10" width="0.15" shape="24.45,19.59 24.44,19.56"/>
    </edge>
    <edge id=":464_0" function="internal">
        <lane id=":464_0_0" index="0" speed="1.00" length="2.04" width="0.15" shape="27.87,22.30 27.63,22.49 27.43,22.64 27.26,22.75 27.10,22.84 26.95,22.91 26.78,22.97 26.58,23.03 26.34,23.10 26.05,23.18"/>
    </edge>
    <edge id=":464_1" function="internal">
        <lane id=":464_1_0" index="0" speed="1.00" length="0.64" width="0.15" shape="27.87,22.30 27.67,22.44 27.48,22.53 27.29,22.58"/>
    </edge>
    <edge id=":464_2" function="internal">
        <lane id=":464_2_0" index="0" speed="1.00" length="1.98" width="0.15" shape="27.77,22.19 27.54,22.37 27.35,22.51 27.18,22.62 27.03,22.71 26.88,22.78 26.72,22.84 26.52,22.89 26.29,22.96 26.01,23.03"/>
    </edge>
    <edge id=":464_3" function="internal">
        <lane id=":464_3_0" index="0" speed="1.00" length="0.56" width="0.15" shape="27.77,22.19 27.60,22.30 27.44,22.38 27.27,22.42"/>
    </edge>
    <edge id=":464_10" function="internal">
        <lane id=":464_10_0" index="0" speed="1.00" length="1.32" width="0.15" shape="27.29,22.58 27.10,22.59 26.91,22.55 26.72,22.48 26.53,22.36 26.34,22.21 26.16,22.01"/>
    </edge>
    <edge id=":464_11" function="internal">
        <lane id=":464_11_0" index="0" speed="1.00" length="1.17" width="0.15" shape="27.27,22.42 27.10,22.43 26.94,22.40 26.77,22.33 26.60,22.23 26.44,22.09 26.27,21.91"/>
    </edge>
    <edge id=":464_4" function="internal">
        <lane id=":464_4_0" index="0" speed="1.00" length="1.26" width="0.15" shape="26.50,21.72 26.62,21.85 26.74,21.95 26.87,22.03 26.99,22.09 27.11,22.11 27.23,22.11 27.35,22.08 27.47,22.03 27.59,21.95"/>
    </edge>
    <edge id=":464_5" function="internal">
        <lane id=":464_5_0" index="0" speed="1.00" length="2.03" width="0.15" shape="26.50,21.72 26.68,21.95 26.80,22.17 26.86,22.36 26.87,22.54 26.82,22.70 26.71,22.85 26.55,22.98 26.33,23.09 26.05,23.18"/>
    </edge>
    <edge id=":464_6" function="internal">
        <lane id=":464_6_0" index="0" speed="1.00" length="1.50" width="0.15" shape="26.38,21.82 26.53,21.97 26.67,22.09 26.82,22.18 26.96,22.24 27.11,22.27 27.25,22.27 27.39,22.23 27.54,22.17 27.68,22.07"/>
    </edge>
    <edge id=":464_7" function="internal">
        <lane id=":464_7_0" index="0" speed="1.00" length="1.69" width="0.15" shape="26.38,21.82 26.53,22.01 26.63,22.19 26.69,22.35 26.70,22.50 26.65,22.64 26.56,22.76 26.43,22.87 26.24,22.96 26.01,23.03"/>
    </edge>
    <edge id=":464_8" function="internal">
        <lane id=":464_8_0" index="0" speed="1.00" length="1.89" width="0.15" shape="25.93,22.74 26.20,22.67 26.41,22.61 26.59,22.56 26.75,22.50 26.89,22.44 27.03,22.36 27.19,22.25 27.37,22.12 27.59,21.95"/>
        <lane id=":464_8_1" index="1" speed="1.00" length="1.89" width="0.15" shape="25.97,22.89 26.25,22.81 26.47,22.75 26.66,22.70 26.82,22.64 26.96,22.57 27.11,22.49 27.27,22.38 27.45,22.24 27.68,22.07"/>
    </edge>
    <edge id=":502_0" function="internal">
        <lane id=":502_0_0" index="0" speed="1.00" length="0.26" width="0.15" shape="39.29,12.08 39.08,12.23"/>
        <lane id=":502_0_1" index="1" speed="1.00" length="0.26" width="0.15" shape="39.21,11.96 39.00,12.11"/>
    </edge>
    <edge id=":502_2" function="internal">
        <lane id=":502_2_0" index="0" speed="1.00" length="0.27" width="0.15" shape="38.82,11.86 39.04,11.71"/>
        <lane id=":502_2_1" index="1" speed="1.00" length="0.27" width="0.15" shape="38.91,11.99 39.13,11.83"/>
    </edge>
    <edge id=":52_0" function="internal">
        <lane id=":52_0_0" index="0" speed="1.00" length="1.83" width="0.15" shape="18.55,16.20 17.16,15.00"/>
    </edge>
    <edge id=":52_1" function="internal">
        <lane id=":52_1_0" index="0" speed="1.00" length="0.71" width="0.15" shape="18.55,16.20 18.35,16.01 18.21,15.83 18.12,15.65"/>
    </edge>
    <edge id=":52_2" function="internal">
        <lane id=":52_2_0" index="0" speed="1.00" length="1.83" width="0.15" shape="18.65,16.09 17.26,14.89"/>
    </edge>
    <edge id=":52_3" function="internal">
        <lane id=":52_3_0" index="0" speed="1.00" length="0.60" width="0.15" shape="18.65,16.09 18.48,15.93 18.36,15.77 18.28,15.62"/>
    </edge>
    <edge id=":52_12" function="internal">
        <lane id=":52_12_0" index="0" speed="1.00" length="1.24" width="0.15" shape="18.12,15.65 18.08,15.47 18.09,15.30 18.16,15.13 18.28,14.96 18.45,14.80 18.67,14.65"/>
    </edge>
    <edge id=":52_13" function="internal">
        <lane id=":52_13_0" index="0" speed="1.00" length="1.05" width="0.15" shape="18.28,15.62 18.25,15.47 18.26,15.32 18.32,15.18 18.42,15.04 18.56,14.91 18.75,14.78"/>
    </edge>
    <edge id=":52_4" function="internal">
        <lane id=":52_4_0" index="0" speed="1.00" length="1.04" width="0.15" shape="18.91,15.03 18.79,15.12 18.70,15.20 18.64,15.29 18.60,15.38 18.59,15.47 18.61,15.56 18.66,15.66 18.74,15.76 18.84,15.86"/>
    </edge>
    <edge id=":52_5" function="internal">
        <lane id=":52_5_0" index="0" speed="1.00" length="1.89" width="0.15" shape="18.91,15.03 18.69,15.15 18.48,15.24 18.27,15.30 18.07,15.33 17.88,15.33 17.69,15.29 17.51,15.23 17.33,15.13 17.16,15.00"/>
    </edge>
    <edge id=":52_6" function="internal">
        <lane id=":52_6_0" index="0" speed="1.00" length="1.34" width="0.15" shape="18.83,14.91 18.68,15.01 18.56,15.12 18.48,15.23 18.43,15.35 18.42,15.47 18.45,15.59 18.51,15.72 18.61,15.84 18.74,15.97"/>
    </edge>
    <edge id=":52_7" function="internal">
        <lane id=":52_7_0" index="0" speed="1.00" length="1.70" width="0.15" shape="18.83,14.91 18.63,15.02 18.44,15.10 18.25,15.15 18.07,15.18 17.90,15.18 17.73,15.15 17.57,15.09 17.41,15.00 17.26,14.89"/>
    </edge>
    <edge id=":52_8" function="internal">
        <lane id=":52_8_0" index="0" speed="1.00" length="1.31" width="0.15" shape="17.46,14.66 17.57,14.75 17.69,14.81 17.81,14.85 17.94,14.87 18.08,14.87 18.22,14.85 18.36,14.80 18.52,14.74 18.67,14.65"/>
    </edge>
    <edge id=":52_9" function="internal">
        <lane id=":52_9_0" index="0" speed="1.00" length="1.83" width="0.15" shape="17.46,14.66 18.84,15.86"/>
    </edge>
    <edge id=":52_10" function="internal">
        <lane id=":52_10_0" index="0" speed="1.00" length="0.47" width="0.15" shape="17.36,14.78 17.49,14.87 17.63,14.95 17.77,15.00"/>
    </edge>
    <edge id=":52_11" function="internal">
        <lane id=":52_11_0" index="0" speed="1.00" length="1.83" width="0.15" shape="17.36,14.78 18.74,15.97"/>
    </edge>
    <edge id=":52_14" function="internal">
        <lane id=":52_14_0" index="0" speed="1.00" length="1.03" width="0.15" shape="17.77,15.00 17.92,15.02 18.07,15.02 18.24,15.00 18.40,14.95 18.57,14.88 18.75,14.78"/>
    </edge>
    <edge id=":541_0" function="internal">
        <lane id=":541_0_0" index="0" speed="1.00" length="1.11" width="0.15" shape="11.90,4.07 11.76,4.05 11.63,4.06 11.53,4.09 11.43,4.13 11.36,4.20 11.30,4.30 11.26,4.41 11.23,4.54 11.22,4.70"/>
    </edge>
    <edge id=":541_1" function="internal">
        <lane id=":541_1_0" index="0" speed="1.00" length="1.84" width="0.15" shape="11.90,4.07 11.64,4.02 11.42,3.99 11.23,3.97 11.07,3.97 10.91,3.99 10.75,4.02 10.58,4.07 10.36,4.13 10.11,4.22"/>
    </edge>
    <edge id=":541_2" function="internal">
        <lane id=":541_2_0" index="0" speed="1.00" length="1.85" width="0.15" shape="11.90,4.07 11.67,4.02 11.46,3.94 11.28,3.84 11.12,3.73 10.99,3.59 10.89,3.43 10.82,3.26 10.78,3.06 10.76,2.84"/>
    </edge>
    <edge id=":541_3" function="internal">
        <lane id=":541_3_0" index="0" speed="1.00" length="1.39" width="0.15" shape="11.93,3.92 11.75,3.90 11.59,3.91 11.45,3.94 11.34,4.00 11.24,4.09 11.17,4.20 11.12,4.34 11.08,4.51 11.07,4.70"/>
    </edge>
    <edge id=":541_4" function="internal">
        <lane id=":541_4_0" index="0" speed="1.00" length="1.91" width="0.15" shape="11.93,3.92 11.65,3.87 11.42,3.84 11.23,3.82 11.06,3.82 10.90,3.83 10.73,3.87 10.55,3.92 10.33,3.99 10.06,4.08"/>
    </edge>
    <edge id=":541_5" function="internal">
        <lane id=":541_5_0" index="0" speed="1.00" length="1.64" width="0.15" shape="11.93,3.92 11.72,3.87 11.53,3.81 11.37,3.72 11.23,3.62 11.12,3.50 11.03,3.36 10.96,3.20 10.92,3.03 10.91,2.84"/>
    </edge>
    <edge id=":541_6" function="internal">
        <lane id=":541_6_0" index="0" speed="1.00" length="1.22" width="0.15" shape="11.21,2.83 11.22,2.97 11.25,3.10 11.30,3.21 11.37,3.31 11.45,3.40 11.56,3.48 11.68,3.54 11.82,3.59 11.98,3.63"/>
    </edge>
    <edge id=":541_7" function="internal">
        <lane id=":541_7_0" index="0" speed="1.00" length="1.87" width="0.15" shape="11.21,2.83 11.22,4.70"/>
    </edge>
    <edge id=":541_8" function="internal">
        <lane id=":541_8_0" index="0" speed="1.00" length="0.62" width="0.15" shape="11.21,2.83 11.20,3.05 11.16,3.25 11.09,3.43"/>
    </edge>
    <edge id=":541_9" function="internal">
        <lane id=":541_9_0" index="0" speed="1.00" length="0.47" width="0.15" shape="11.06,2.83 11.07,3.00 11.11,3.15 11.16,3.29"/>
    </edge>
    <edge id=":541_10" function="internal">
        <lane id=":541_10_0" index="0" speed="1.00" length="1.87" width="0.15" shape="11.06,2.83 11.07,4.70"/>
    </edge>
    <edge id=":541_11" function="internal">
        <lane id=":541_11_0" index="0" speed="1.00" length="0.55" width="0.15" shape="11.06,2.83 11.05,3.03 11.01,3.21 10.95,3.37"/>
    </edge>
    <edge id=":541_22" function="internal">
        <lane id=":541_22_0" index="0" speed="1.00" length="1.30" width="0.15" shape="11.09,3.43 11.00,3.60 10.88,3.76 10.73,3.90 10.55,4.02 10.34,4.13 10.11,4.22"/>
    </edge>
    <edge id=":541_23" function="internal">
        <lane id=":541_23_0" index="0" speed="1.00" length="0.96" width="0.15" shape="11.16,3.29 11.24,3.41 11.34,3.51 11.46,3.60 11.61,3.67 11.77,3.73 11.96,3.78"/>
    </edge>
    <edge id=":541_24" function="internal">
        <lane id=":541_24_0" index="0" speed="1.00" length="1.17" width="0.15" shape="10.95,3.37 10.87,3.52 10.76,3.66 10.62,3.79 10.46,3.90 10.27,3.99 10.06,4.08"/>
    </edge>
    <edge id=":541_12" function="internal">
        <lane id=":541_12_0" index="0" speed="1.00" length="1.34" width="0.15" shape="9.96,3.79 10.13,3.73 10.28,3.65 10.41,3.57 10.52,3.47 10.61,3.36 10.68,3.25 10.72,3.12 10.75,2.99 10.76,2.84"/>
    </edge>
    <edge id=":541_13" function="internal">
        <lane id=":541_13_0" index="0" speed="1.00" length="2.07" width="0.15" shape="9.96,3.79 10.25,3.70 10.49,3.62 10.69,3.57 10.87,3.53 11.05,3.52 11.23,3.52 11.44,3.54 11.68,3.58 11.98,3.63"/>
    </edge>
    <edge id=":541_14" function="internal">
        <lane id=":541_14_0" index="0" speed="1.00" length="1.96" width="0.15" shape="9.96,3.79 10.23,3.72 10.46,3.69 10.66,3.70 10.84,3.76 10.98,3.86 11.08,4.01 11.16,4.19 11.21,4.43 11.22,4.70"/>
    </edge>
    <edge id=":541_15" function="internal">
        <lane id=":541_15_0" index="0" speed="1.00" length="1.53" width="0.15" shape="10.01,3.94 10.20,3.86 10.37,3.77 10.52,3.68 10.64,3.57 10.74,3.44 10.82,3.31 10.87,3.16 10.90,3.01 10.91,2.84"/>
    </edge>
    <edge id=":541_16" function="internal">
        <lane id=":541_16_0" index="0" speed="1.00" length="1.99" width="0.15" shape="10.01,3.94 10.29,3.84 10.52,3.77 10.71,3.72 10.89,3.68 11.05,3.67 11.23,3.67 11.43,3.69 11.67,3.72 11.96,3.78"/>
    </edge>
    <edge id=":541_17" function="internal">
        <lane id=":541_17_0" index="0" speed="1.00" length="1.65" width="0.15" shape="10.01,3.94 10.23,3.87 10.43,3.85 10.60,3.86 10.75,3.91 10.86,3.99 10.96,4.11 11.02,4.27 11.06,4.47 11.07,4.70"/>
    </edge>
    <edge id=":541_18" function="internal">
        <lane id=":541_18_0" index="0" speed="1.00" length="1.86" width="0.15" shape="10.77,4.70 10.76,2.84"/>
    </edge>
    <edge id=":541_19" function="internal">
        <lane id=":541_19_0" index="0" speed="1.00" length="0.71" width="0.15" shape="10.77,4.70 10.79,4.43 10.83,4.20 10.91,4.01"/>
    </edge>
    <edge id=":541_20" function="internal">
        <lane id=":541_20_0" index="0" speed="1.00" length="1.86" width="0.15" shape="10.92,4.70 10.91,2.84"/>
    </edge>
    <edge id=":541_21" function="internal">
        <lane id=":541_21_0" index="0" speed="1.00" length="0.61" width="0.15" shape="10.92,4.70 10.94,4.47 10.97,4.27 11.04,4.10"/>
    </edge>
    <edge id=":541_25" function="internal">
        <lane id=":541_25_0" index="0" speed="1.00" length="1.23" width="0.15" shape="10.91,4.01 11.01,3.85 11.15,3.73 11.31,3.65 11.51,3.61 11.73,3.60 11.98,3.63"/>
    </edge>
    <edge id=":541_26" function="internal">
        <lane id=":541_26_0" index="0" speed="1.00" length="1.05" width="0.15" shape="11.04,4.10 11.13,3.97 11.24,3.87 11.38,3.80 11.55,3.76 11.74,3.75 11.96,3.78"/>
    </edge>
    <edge id=":548_0" function="internal">
        <lane id=":548_0_0" index="0" speed="1.00" length="1.40" width="0.15" shape="9.06,4.57 8.87,4.64 8.71,4.69 8.58,4.75 8.47,4.82 8.37,4.89 8.29,4.99 8.22,5.11 8.15,5.26 8.09,5.44"/>
    </edge>
    <edge id=":548_1" function="internal">
        <lane id=":548_1_0" index="0" speed="1.00" length="1.87" width="0.15" shape="9.06,4.57 8.82,4.64 8.60,4.67 8.41,4.65 8.23,4.60 8.08,4.52 7.95,4.39 7.84,4.23 7.76,4.02 7.70,3.78"/>
    </edge>
    <edge id=":548_2" function="internal">
        <lane id=":548_2_0" index="0" speed="1.00" length="1.54" width="0.15" shape="9.02,4.43 8.81,4.50 8.63,4.57 8.48,4.63 8.36,4.70 8.26,4.79 8.17,4.89 8.09,5.03 8.02,5.19 7.94,5.40"/>
    </edge>
    <edge id=":548_3" function="internal">
        <lane id=":548_3_0" index="0" speed="1.00" length="1.61" width="0.15" shape="9.02,4.43 8.81,4.49 8.62,4.51 8.45,4.50 8.30,4.46 8.17,4.38 8.06,4.27 7.97,4.13 7.90,3.96 7.84,3.75"/>
    </edge>
    <edge id=":548_4" function="internal">
        <lane id=":548_4_0" index="0" speed="1.00" length="1.07" width="0.15" shape="8.14,3.69 8.17,3.83 8.22,3.95 8.28,4.04 8.36,4.11 8.44,4.16 8.54,4.19 8.66,4.20 8.78,4.18 8.92,4.15"/>
    </edge>
    <edge id=":548_5" function="internal">
        <lane id=":548_5_0" index="0" speed="1.00" length="1.79" width="0.15" shape="8.14,3.69 8.19,3.95 8.23,4.16 8.26,4.34 8.27,4.50 8.27,4.65 8.26,4.81 8.22,4.99 8.16,5.19 8.09,5.44"/>
    </edge>
    <edge id=":548_6" function="internal">
        <lane id=":548_6_0" index="0" speed="1.00" length="0.48" width="0.15" shape="7.99,3.72 8.03,3.89 8.10,4.04 8.17,4.16"/>
    </edge>
    <edge id=":548_7" function="internal">
        <lane id=":548_7_0" index="0" speed="1.00" length="1.71" width="0.15" shape="7.99,3.72 8.04,3.97 8.08,4.17 8.11,4.34 8.12,4.50 8.12,4.64 8.11,4.79 8.07,4.96 8.02,5.16 7.94,5.40"/>
    </edge>
    <edge id=":548_12" function="internal">
        <lane id=":548_12_0" index="0" speed="1.00" length="0.86" width="0.15" shape="8.17,4.16 8.27,4.25 8.37,4.31 8.50,4.35 8.64,4.35 8.80,4.33 8.97,4.29"/>
    </edge>
    <edge id=":548_8" function="internal">
        <lane id=":548_8_0" index="0" speed="1.00" length="1.56" width="0.15" shape="7.66,5.31 7.73,5.09 7.77,4.91 7.80,4.76 7.82,4.62 7.82,4.49 7.80,4.35 7.78,4.19 7.74,4.01 7.70,3.78"/>
    </edge>
    <edge id=":548_9" function="internal">
        <lane id=":548_9_0" index="0" speed="1.00" length="0.56" width="0.15" shape="7.66,5.31 7.73,5.13 7.81,4.97 7.91,4.81"/>
    </edge>
    <edge id=":548_10" function="internal">
        <lane id=":548_10_0" index="0" speed="1.00" length="1.64" width="0.15" shape="7.80,5.35 7.87,5.12 7.92,4.93 7.95,4.77 7.97,4.63 7.97,4.49 7.96,4.35 7.93,4.18 7.89,3.99 7.84,3.75"/>
    </edge>
    <edge id=":548_11" function="internal">
        <lane id=":548_11_0" index="0" speed="1.00" length="0.76" width="0.15" shape="7.80,5.35 7.88,5.13 7.96,4.95 8.04,4.80 8.14,4.68"/>
    </edge>
    <edge id=":548_13" function="internal">
        <lane id=":548_13_0" index="0" speed="1.00" length="1.22" width="0.15" shape="7.91,4.81 8.04,4.67 8.18,4.54 8.34,4.42 8.51,4.32 8.71,4.23 8.92,4.15"/>
    </edge>
    <edge id=":548_14" function="internal">
        <lane id=":548_14_0" index="0" speed="1.00" length="0.93" width="0.15" shape="8.14,4.68 8.25,4.59 8.39,4.51 8.55,4.44 8.74,4.37 8.97,4.29"/>
    </edge>
    <edge id=":600_0" function="internal">
        <lane id=":600_0_0" index="0" speed="1.00" length="1.55" width="0.15" shape="14.46,5.29 14.39,5.12 14.31,4.96 14.21,4.82 14.10,4.70 13.98,4.59 13.85,4.50 13.70,4.43 13.53,4.37 13.36,4.33"/>
    </edge>
    <edge id=":600_1" function="internal">
        <lane id=":600_1_0" index="0" speed="1.00" length="2.02" width="0.15" shape="14.46,5.29 14.36,5.01 14.29,4.78 14.23,4.58 14.18,4.41 14.15,4.24 14.13,4.06 14.12,3.86 14.11,3.62 14.10,3.32"/>
    </edge>
    <edge id=":600_2" function="internal">
        <lane id=":600_2_0" index="0" speed="1.00" length="1.93" width="0.15" shape="14.46,5.29 14.39,5.04 14.36,4.81 14.37,4.61 14.42,4.43 14.52,4.29 14.66,4.17 14.84,4.08 15.06,4.02 15.33,3.99"/>
    </edge>
    <edge id=":600_3" function="internal">
        <lane id=":600_3_0" index="0" speed="1.00" length="1.71" width="0.15" shape="14.60,5.24 14.53,5.05 14.44,4.88 14.33,4.73 14.21,4.59 14.07,4.47 13.92,4.37 13.76,4.29 13.58,4.23 13.38,4.18"/>
    </edge>
    <edge id=":600_4" function="internal">
        <lane id=":600_4_0" index="0" speed="1.00" length="1.98" width="0.15" shape="14.60,5.24 14.51,4.97 14.43,4.74 14.37,4.55 14.33,4.38 14.30,4.22 14.28,4.04 14.27,3.85 14.26,3.61 14.25,3.31"/>
    </edge>
    <edge id=":600_5" function="internal">
        <lane id=":600_5_0" index="0" speed="1.00" length="1.64" width="0.15" shape="14.60,5.24 14.54,5.03 14.52,4.83 14.53,4.66 14.57,4.52 14.65,4.39 14.77,4.29 14.92,4.22 15.11,4.17 15.34,4.14"/>
    </edge>
    <edge id=":600_6" function="internal">
        <lane id=":600_6_0" index="0" speed="1.00" length="1.05" width="0.15" shape="15.36,4.44 15.21,4.46 15.09,4.49 14.99,4.54 14.92,4.60 14.87,4.68 14.84,4.77 14.83,4.88 14.85,5.01 14.89,5.15"/>
    </edge>
    <edge id=":600_7" function="internal">
        <lane id=":600_7_0" index="0" speed="1.00" length="2.01" width="0.15" shape="15.36,4.44 15.06,4.46 14.81,4.47 14.61,4.48 14.44,4.48 14.27,4.47 14.09,4.45 13.89,4.42 13.65,4.38 13.36,4.33"/>
    </edge>
    <edge id=":600_8" function="internal">
        <lane id=":600_8_0" index="0" speed="1.00" length="0.70" width="0.15" shape="15.36,4.44 15.10,4.44 14.87,4.41 14.67,4.35"/>
    </edge>
    <edge id=":600_9" function="internal">
        <lane id=":600_9_0" index="0" speed="1.00" length="0.49" width="0.15" shape="15.35,4.29 15.16,4.31 15.01,4.36 14.88,4.42"/>
    </edge>
    <edge id=":600_10" function="internal">
        <lane id=":600_10_0" index="0" speed="1.00" length="1.98" width="0.15" shape="15.35,4.29 15.05,4.31 14.81,4.32 14.62,4.33 14.44,4.33 14.28,4.32 14.10,4.30 13.91,4.27 13.67,4.23 13.38,4.18"/>
    </edge>
    <edge id=":600_11" function="internal">
        <lane id=":600_11_0" index="0" speed="1.00" length="0.61" width="0.15" shape="15.35,4.29 15.12,4.29 14.92,4.27 14.75,4.21"/>
    </edge>
    <edge id=":600_24" function="internal">
        <lane id=":600_24_0" index="0" speed="1.00" length="1.26" width="0.15" shape="14.67,4.35 14.50,4.26 14.36,4.13 14.25,3.98 14.17,3.79 14.12,3.57 14.10,3.32"/>
    </edge>
    <edge id=":600_25" function="internal">
        <lane id=":600_25_0" index="0" speed="1.00" length="0.86" width="0.15" shape="14.88,4.42 14.79,4.50 14.72,4.60 14.68,4.72 14.67,4.86 14.70,5.02 14.75,5.19"/>
    </edge>
    <edge id=":600_26" function="internal">
        <lane id=":600_26_0" index="0" speed="1.00" length="1.09" width="0.15" shape="14.75,4.21 14.60,4.13 14.48,4.02 14.38,3.89 14.31,3.72 14.27,3.53 14.25,3.31"/>
    </edge>
    <edge id=":600_12" function="internal">
        <lane id=":600_12_0" index="0" speed="1.00" length="1.20" width="0.15" shape="14.55,3.30 14.56,3.46 14.59,3.59 14.64,3.71 14.71,3.80 14.80,3.88 14.90,3.94 15.03,3.97 15.17,3.99 15.33,3.99"/>
    </edge>
    <edge id=":600_13" function="internal">
        <lane id=":600_13_0" index="0" speed="1.00" length="1.89" width="0.15" shape="14.55,3.30 14.55,3.58 14.56,3.81 14.58,4.00 14.60,4.17 14.63,4.32 14.67,4.48 14.72,4.66 14.80,4.88 14.89,5.15"/>
    </edge>
    <edge id=":600_14" function="internal">
        <lane id=":600_14_0" index="0" speed="1.00" length="1.90" width="0.15" shape="14.55,3.30 14.54,3.56 14.50,3.79 14.43,3.97 14.33,4.12 14.20,4.24 14.03,4.31 13.84,4.36 13.61,4.36 13.36,4.33"/>
    </edge>
    <edge id=":600_15" function="internal">
        <lane id=":600_15_0" index="0" speed="1.00" length="1.45" width="0.15" shape="14.40,3.31 14.41,3.49 14.45,3.66 14.51,3.80 14.59,3.91 14.70,4.01 14.83,4.07 14.97,4.12 15.14,4.14 15.34,4.14"/>
    </edge>
    <edge id=":600_16" function="internal">
        <lane id=":600_16_0" index="0" speed="1.00" length="1.93" width="0.15" shape="14.40,3.31 14.40,3.60 14.42,3.83 14.43,4.02 14.45,4.19 14.48,4.35 14.52,4.52 14.58,4.70 14.65,4.92 14.75,5.19"/>
    </edge>
    <edge id=":600_17" function="internal">
        <lane id=":600_17_0" index="0" speed="1.00" length="1.62" width="0.15" shape="14.40,3.31 14.39,3.53 14.36,3.72 14.30,3.88 14.21,4.01 14.10,4.10 13.96,4.17 13.79,4.20 13.60,4.21 13.38,4.18"/>
    </edge>
    <edge id=":600_18" function="internal">
        <lane id=":600_18_0" index="0" speed="1.00" length="1.06" width="0.15" shape="13.44,3.89 13.58,3.90 13.70,3.90 13.81,3.88 13.90,3.84 13.98,3.77 14.03,3.69 14.07,3.58 14.09,3.46 14.10,3.32"/>
    </edge>
    <edge id=":600_19" function="internal">
        <lane id=":600_19_0" index="0" speed="1.00" length="1.90" width="0.15" shape="13.44,3.89 13.71,3.94 13.94,3.98 14.13,4.00 14.30,4.02 14.46,4.03 14.62,4.03 14.81,4.02 15.04,4.01 15.33,3.99"/>
    </edge>
    <edge id=":600_20" function="internal">
        <lane id=":600_20_0" index="0" speed="1.00" length="0.68" width="0.15" shape="13.44,3.89 13.67,3.94 13.88,4.02 14.08,4.11"/>
    </edge>
    <edge id=":600_21" function="internal">
        <lane id=":600_21_0" index="0" speed="1.00" length="0.48" width="0.15" shape="13.41,4.04 13.59,4.06 13.75,4.05 13.89,4.02"/>
    </edge>
    <edge id=":600_22" function="internal">
        <lane id=":600_22_0" index="0" speed="1.00" length="1.94" width="0.15" shape="13.41,4.04 13.69,4.09 13.92,4.12 14.12,4.15 14.29,4.17 14.45,4.18 14.62,4.18 14.81,4.17 15.05,4.16 15.34,4.14"/>
    </edge>
    <edge id=":600_23" function="internal">
        <lane id=":600_23_0" index="0" speed="1.00" length="0.63" width="0.15" shape="13.41,4.04 13.62,4.08 13.82,4.15 14.00,4.24"/>
    </edge>
    <edge id=":600_27" function="internal">
        <lane id=":600_27_0" index="0" speed="1.00" length="1.34" width="0.15" shape="14.08,4.11 14.26,4.23 14.42,4.37 14.56,4.53 14.69,4.72 14.80,4.92 14.89,5.15"/>
    </edge>
    <edge id=":600_28" function="internal">
        <lane id=":600_28_0" index="0" speed="1.00" length="0.86" width="0.15" shape="13.89,4.02 14.00,3.97 14.09,3.89 14.16,3.78 14.21,3.65 14.24,3.50 14.25,3.31"/>
    </edge>
    <edge id=":600_29" function="internal">
        <lane id=":600_29_0" index="0" speed="1.00" length="1.23" width="0.15" shape="14.00,4.24 14.17,4.35 14.31,4.48 14.45,4.63 14.56,4.80 14.66,4.99 14.75,5.19"/>
    </edge>
    <edge id=":79_0" function="internal">
        <lane id=":79_0_0" index="0" speed="1.00" length="1.59" width="0.15" shape="15.38,13.46 15.20,13.30 15.06,13.18 14.93,13.09 14.80,13.02 14.68,12.97 14.55,12.92 14.40,12.87 14.21,12.82 13.98,12.77"/>
    </edge>
    <edge id=":79_1" function="internal">
        <lane id=":79_1_0" index="0" speed="1.00" length="0.56" width="0.15" shape="15.38,13.46 15.25,13.32 15.13,13.18 15.03,13.02"/>
    </edge>
    <edge id=":79_2" function="internal">
        <lane id=":79_2_0" index="0" speed="1.00" length="1.66" width="0.15" shape="15.48,13.34 15.29,13.18 15.14,13.06 15.00,12.96 14.88,12.89 14.75,12.83 14.61,12.78 14.45,12.73 14.26,12.68 14.02,12.62"/>
    </edge>
    <edge id=":79_3" function="internal">
        <lane id=":79_3_0" index="0" speed="1.00" length="0.52" width="0.15" shape="15.48,13.34 15.36,13.22 15.25,13.09 15.16,12.94"/>
    </edge>
    <edge id=":79_12" function="internal">
        <lane id=":79_12_0" index="0" speed="1.00" length="1.23" width="0.15" shape="15.03,13.02 14.95,12.85 14.89,12.67 14.84,12.47 14.82,12.27 14.82,12.05 14.83,11.82"/>
    </edge>
    <edge id=":79_13" function="internal">
        <lane id=":79_13_0" index="0" speed="1.00" length="1.14" width="0.15" shape="15.16,12.94 15.09,12.79 15.03,12.62 14.99,12.44 14.97,12.25 14.97,12.05 14.98,11.84"/>
    </edge>
    <edge id=":79_4" function="internal">
        <lane id=":79_4_0" index="0" speed="1.00" length="1.40" width="0.15" shape="15.28,11.87 15.26,12.07 15.25,12.24 15.24,12.38 15.25,12.51 15.29,12.63 15.34,12.75 15.42,12.86 15.53,12.98 15.68,13.12"/>
    </edge>
    <edge id=":79_5" function="internal">
        <lane id=":79_5_0" index="0" speed="1.00" length="1.88" width="0.15" shape="15.28,11.87 15.24,12.12 15.17,12.33 15.08,12.50 14.96,12.64 14.82,12.74 14.65,12.80 14.45,12.83 14.23,12.82 13.98,12.77"/>
    </edge>
    <edge id=":79_6" function="internal">
        <lane id=":79_6_0" index="0" speed="1.00" length="1.55" width="0.15" shape="15.13,11.85 15.11,12.07 15.09,12.26 15.09,12.42 15.11,12.57 15.14,12.70 15.20,12.82 15.29,12.95 15.42,13.08 15.58,13.23"/>
    </edge>
    <edge id=":79_7" function="internal">
        <lane id=":79_7_0" index="0" speed="1.00" length="1.61" width="0.15" shape="15.13,11.85 15.09,12.06 15.04,12.25 14.96,12.40 14.86,12.51 14.74,12.60 14.59,12.65 14.42,12.67 14.23,12.66 14.02,12.62"/>
    </edge>
    <edge id=":79_8" function="internal">
        <lane id=":79_8_0" index="0" speed="1.00" length="1.07" width="0.15" shape="14.10,12.33 14.24,12.36 14.36,12.37 14.47,12.35 14.57,12.32 14.65,12.26 14.72,12.18 14.77,12.08 14.81,11.96 14.83,11.82"/>
    </edge>
    <edge id=":79_9" function="internal">
        <lane id=":79_9_0" index="0" speed="1.00" length="1.79" width="0.15" shape="14.10,12.33 14.35,12.40 14.56,12.45 14.74,12.51 14.89,12.56 15.03,12.62 15.16,12.70 15.31,12.81 15.48,12.94 15.68,13.12"/>
    </edge>
    <edge id=":79_10" function="internal">
        <lane id=":79_10_0" index="0" speed="1.00" length="0.48" width="0.15" shape="14.06,12.48 14.24,12.51 14.39,12.52 14.53,12.50"/>
    </edge>
    <edge id=":79_11" function="internal">
        <lane id=":79_11_0" index="0" speed="1.00" length="1.72" width="0.15" shape="14.06,12.48 14.31,12.54 14.51,12.59 14.68,12.64 14.82,12.70 14.95,12.76 15.08,12.83 15.22,12.93 15.39,13.06 15.58,13.23"/>
    </edge>
    <edge id=":79_14" function="internal">
        <lane id=":79_14_0" index="0" speed="1.00" length="0.86" width="0.15" shape="14.53,12.50 14.65,12.46 14.76,12.39 14.84,12.29 14.90,12.16 14.95,12.01 14.98,11.84"/>
    </edge>
    <edge id=":83_0" function="internal">
        <lane id=":83_0_0" index="0" speed="1.00" length="1.35" width="0.15" shape="27.96,13.19 27.77,13.24 27.61,13.30 27.47,13.37 27.34,13.45 27.24,13.55 27.16,13.65 27.10,13.77 27.06,13.90 27.04,14.04"/>
    </edge>
    <edge id=":83_1" function="internal">
        <lane id=":83_1_0" index="0" speed="1.00" length="2.20" width="0.15" shape="27.96,13.19 27.71,13.23 27.46,13.25 27.22,13.25 26.98,13.22 26.75,13.17 26.53,13.10 26.30,13.00 26.09,12.88 25.88,12.74"/>
    </edge>
    <edge id=":83_2" function="internal">
        <lane id=":83_2_0" index="0" speed="1.00" length="2.02" width="0.15" shape="27.96,13.19 27.67,13.23 27.43,13.24 27.22,13.20 27.06,13.13 26.94,13.00 26.86,12.84 26.82,12.64 26.82,12.39 26.86,12.10"/>
    </edge>
    <edge id=":83_3" function="internal">
        <lane id=":83_3_0" index="0" speed="1.00" length="1.55" width="0.15" shape="27.92,13.04 27.72,13.10 27.53,13.17 27.37,13.25 27.23,13.34 27.12,13.45 27.03,13.58 26.96,13.71 26.91,13.86 26.89,14.03"/>
    </edge>
    <edge id=":83_4" function="internal">
        <lane id=":83_4_0" index="0" speed="1.00" length="2.07" width="0.15" shape="27.92,13.04 27.69,13.08 27.46,13.10 27.23,13.10 27.01,13.08 26.79,13.03 26.58,12.96 26.37,12.87 26.16,12.75 25.97,12.62"/>
    </edge>
    <edge id=":83_5" function="internal">
        <lane id=":83_5_0" index="0" speed="1.00" length="1.69" width="0.15" shape="27.92,13.04 27.69,13.08 27.48,13.08 27.31,13.05 27.18,12.99 27.07,12.89 27.01,12.75 26.97,12.58 26.97,12.37 27.01,12.13"/>
    </edge>
    <edge id=":83_6" function="internal">
        <lane id=":83_6_0" index="0" speed="1.00" length="1.87" width="0.15" shape="27.30,12.19 27.25,12.47 27.20,12.69 27.17,12.87 27.14,13.03 27.11,13.19 27.09,13.35 27.08,13.53 27.06,13.76 27.04,14.04"/>
    </edge>
    <edge id=":83_7" function="internal">
        <lane id=":83_7_0" index="0" speed="1.00" length="0.75" width="0.15" shape="27.30,12.19 27.23,12.48 27.14,12.70 27.02,12.88"/>
    </edge>
    <edge id=":83_8" function="internal">
        <lane id=":83_8_0" index="0" speed="1.00" length="1.89" width="0.15" shape="27.16,12.16 27.10,12.44 27.06,12.66 27.02,12.85 26.99,13.01 26.97,13.17 26.95,13.33 26.93,13.52 26.91,13.75 26.89,14.03"/>
    </edge>
    <edge id=":83_9" function="internal">
        <lane id=":83_9_0" index="0" speed="1.00" length="0.62" width="0.15" shape="27.16,12.16 27.10,12.40 27.02,12.59 26.92,12.73"/>
    </edge>
    <edge id=":83_20" function="internal">
        <lane id=":83_20_0" index="0" speed="1.00" length="1.28" width="0.15" shape="27.02,12.88 26.88,12.99 26.72,13.05 26.54,13.06 26.34,13.01 26.12,12.90 25.88,12.74"/>
    </edge>
    <edge id=":83_21" function="internal">
        <lane id=":83_21_0" index="0" speed="1.00" length="1.07" width="0.15" shape="26.92,12.73 26.80,12.83 26.67,12.88 26.52,12.88 26.35,12.84 26.17,12.75 25.97,12.62"/>
    </edge>
    <edge id=":83_10" function="internal">
        <lane id=":83_10_0" index="0" speed="1.00" length="1.81" width="0.15" shape="26.14,12.38 26.32,12.50 26.50,12.60 26.68,12.68 26.87,12.74 27.06,12.78 27.25,12.80 27.45,12.80 27.65,12.78 27.86,12.75"/>
    </edge>
    <edge id=":83_11" function="internal">
        <lane id=":83_11_0" index="0" speed="1.00" length="1.97" width="0.15" shape="26.14,12.38 26.35,12.54 26.52,12.71 26.67,12.88 26.79,13.06 26.89,13.24 26.97,13.43 27.02,13.63 27.04,13.83 27.04,14.04"/>
    </edge>
    <edge id=":83_12" function="internal">
        <lane id=":83_12_0" index="0" speed="1.00" length="1.94" width="0.15" shape="26.06,12.50 26.24,12.62 26.43,12.73 26.63,12.82 26.83,12.88 27.03,12.93 27.24,12.95 27.45,12.95 27.67,12.93 27.89,12.89"/>
    </edge>
    <edge id=":83_13" function="internal">
        <lane id=":83_13_0" index="0" speed="1.00" length="1.87" width="0.15" shape="26.06,12.50 26.27,12.66 26.45,12.80 26.59,12.93 26.71,13.06 26.80,13.20 26.85,13.36 26.89,13.54 26.90,13.76 26.89,14.03"/>
    </edge>
    <edge id=":83_14" function="internal">
        <lane id=":83_14_0" index="0" speed="1.00" length="1.57" width="0.15" shape="26.59,14.01 26.60,13.79 26.59,13.60 26.56,13.45 26.50,13.32 26.43,13.21 26.33,13.10 26.21,12.99 26.06,12.87 25.88,12.74"/>
    </edge>
    <edge id=":83_15" function="internal">
        <lane id=":83_15_0" index="0" speed="1.00" length="1.93" width="0.15" shape="26.59,14.01 26.61,13.72 26.63,13.49 26.65,13.30 26.67,13.13 26.69,12.97 26.72,12.80 26.76,12.61 26.81,12.38 26.86,12.10"/>
    </edge>
    <edge id=":83_16" function="internal">
        <lane id=":83_16_0" index="0" speed="1.00" length="0.61" width="0.15" shape="26.59,14.01 26.62,13.80 26.68,13.60 26.76,13.43"/>
    </edge>
    <edge id=":83_17" function="internal">
        <lane id=":83_17_0" index="0" speed="1.00" length="0.77" width="0.15" shape="26.74,14.02 26.75,13.77 26.74,13.57 26.71,13.41 26.65,13.26"/>
    </edge>
    <edge id=":83_18" function="internal">
        <lane id=":83_18_0" index="0" speed="1.00" length="1.91" width="0.15" shape="26.74,14.02 26.76,13.73 26.78,13.50 26.80,13.31 26.82,13.15 26.84,12.99 26.87,12.82 26.91,12.64 26.95,12.41 27.01,12.13"/>
    </edge>
    <edge id=":83_19" function="internal">
        <lane id=":83_19_0" index="0" speed="1.00" length="0.54" width="0.15" shape="26.74,14.02 26.77,13.83 26.82,13.66 26.89,13.50"/>
    </edge>
    <edge id=":83_22" function="internal">
        <lane id=":83_22_0" index="0" speed="1.00" length="1.33" width="0.15" shape="26.76,13.43 26.87,13.27 27.01,13.13 27.18,13.01 27.38,12.90 27.61,12.82 27.86,12.75"/>
    </edge>
    <edge id=":83_23" function="internal">
        <lane id=":83_23_0" index="0" speed="1.00" length="0.95" width="0.15" shape="26.65,13.26 26.57,13.14 26.46,13.02 26.33,12.89 26.16,12.76 25.97,12.62"/>
    </edge>
    <edge id=":83_24" function="internal">
        <lane id=":83_24_0" index="0" speed="1.00" length="1.20" width="0.15" shape="26.89,13.50 27.00,13.36 27.12,13.24 27.28,13.13 27.46,13.03 27.66,12.96 27.89,12.89"/>
    </edge>
    <edge id=":91_0" function="internal">
        <lane id=":91_0_0" index="0" speed="1.00" length="1.30" width="0.15" shape="16.24,10.19 16.07,10.23 15.91,10.29 15.78,10.35 15.66,10.43 15.57,10.52 15.49,10.63 15.43,10.74 15.39,10.87 15.36,11.01"/>
    </edge>
    <edge id=":91_1" function="internal">
        <lane id=":91_1_0" index="0" speed="1.00" length="2.18" width="0.15" shape="16.24,10.19 15.93,10.25 15.67,10.29 15.45,10.31 15.25,10.30 15.07,10.27 14.88,10.20 14.68,10.11 14.45,9.99 14.17,9.84"/>
    </edge>
    <edge id=":91_2" function="internal">
        <lane id=":91_2_0" index="0" speed="1.00" length="2.00" width="0.15" shape="16.24,10.19 15.97,10.23 15.74,10.22 15.55,10.18 15.38,10.10 15.25,9.98 15.15,9.81 15.09,9.61 15.06,9.36 15.06,9.08"/>
    </edge>
    <edge id=":91_3" function="internal">
        <lane id=":91_3_0" index="0" speed="1.00" length="1.49" width="0.15" shape="16.21,10.04 16.01,10.09 15.84,10.15 15.69,10.23 15.56,10.32 15.45,10.43 15.36,10.55 15.29,10.68 15.24,10.83 15.21,10.99"/>
    </edge>
    <edge id=":91_4" function="internal">
        <lane id=":91_4_0" index="0" speed="1.00" length="2.07" width="0.15" shape="16.21,10.04 15.91,10.10 15.67,10.14 15.46,10.15 15.27,10.15 15.10,10.11 14.92,10.06 14.73,9.97 14.51,9.85 14.24,9.71"/>
    </edge>
    <edge id=":91_5" function="internal">
        <lane id=":91_5_0" index="0" speed="1.00" length="1.70" width="0.15" shape="16.21,10.04 15.98,10.07 15.79,10.07 15.62,10.03 15.48,9.96 15.37,9.86 15.29,9.72 15.23,9.54 15.21,9.33 15.21,9.09"/>
    </edge>
    <edge id=":91_6" function="internal">
        <lane id=":91_6_0" index="0" speed="1.00" length="1.11" width="0.15" shape="15.51,9.11 15.51,9.27 15.52,9.41 15.56,9.53 15.61,9.62 15.68,9.69 15.77,9.74 15.88,9.77 16.00,9.77 16.15,9.75"/>
    </edge>
    <edge id=":91_7" function="internal">
        <lane id=":91_7_0" index="0" speed="1.00" length="1.91" width="0.15" shape="15.51,9.11 15.36,11.01"/>
    </edge>
    <edge id=":91_8" function="internal">
        <lane id=":91_8_0" index="0" speed="1.00" length="0.75" width="0.15" shape="15.51,9.11 15.47,9.40 15.41,9.64 15.32,9.83"/>
    </edge>
    <edge id=":91_9" function="internal">
        <lane id=":91_9_0" index="0" speed="1.00" length="0.53" width="0.15" shape="15.36,9.10 15.36,9.30 15.38,9.48 15.42,9.62"/>
    </edge>
    <edge id=":91_10" function="internal">
        <lane id=":91_10_0" index="0" speed="1.00" length="1.90" width="0.15" shape="15.36,9.10 15.21,10.99"/>
    </edge>
    <edge id=":91_11" function="internal">
        <lane id=":91_11_0" index="0" speed="1.00" length="0.63" width="0.15" shape="15.36,9.10 15.33,9.34 15.28,9.54 15.20,9.70"/>
    </edge>
    <edge id=":91_22" function="internal">
        <lane id=":91_22_0" index="0" speed="1.00" length="1.28" width="0.15" shape="15.32,9.83 15.20,9.96 15.05,10.04 14.88,10.07 14.67,10.05 14.43,9.97 14.17,9.84"/>
    </edge>
    <edge id=":91_23" function="internal">
        <lane id=":91_23_0" index="0" speed="1.00" length="0.88" width="0.15" shape="15.42,9.62 15.49,9.74 15.58,9.83 15.70,9.89 15.83,9.92 15.99,9.92 16.18,9.89"/>
    </edge>
    <edge id=":91_24" function="internal">
        <lane id=":91_24_0" index="0" speed="1.00" length="1.07" width="0.15" shape="15.20,9.70 15.10,9.81 14.98,9.88 14.83,9.90 14.66,9.88 14.46,9.82 14.24,9.71"/>
    </edge>
    <edge id=":91_12" function="internal">
        <lane id=":91_12_0" index="0" speed="1.00" length="1.85" width="0.15" shape="14.39,9.45 14.62,9.58 14.82,9.68 15.00,9.76 15.15,9.81 15.31,9.84 15.47,9.85 15.66,9.83 15.88,9.80 16.15,9.75"/>
    </edge>
    <edge id=":91_13" function="internal">
        <lane id=":91_13_0" index="0" speed="1.00" length="1.96" width="0.15" shape="14.39,9.45 14.61,9.58 14.81,9.73 14.97,9.89 15.11,10.05 15.22,10.22 15.30,10.41 15.35,10.60 15.37,10.80 15.36,11.01"/>
    </edge>
    <edge id=":91_14" function="internal">
        <lane id=":91_14_0" index="0" speed="1.00" length="1.96" width="0.15" shape="14.32,9.58 14.57,9.72 14.78,9.83 14.96,9.91 15.13,9.96 15.29,9.99 15.47,10.00 15.66,9.99 15.90,9.95 16.18,9.89"/>
    </edge>
    <edge id=":91_15" function="internal">
        <lane id=":91_15_0" index="0" speed="1.00" length="1.79" width="0.15" shape="14.32,9.58 14.52,9.70 14.70,9.84 14.85,9.98 14.98,10.13 15.08,10.29 15.15,10.45 15.20,10.62 15.22,10.81 15.21,10.99"/>
    </edge>
    <edge id=":91_16" function="internal">
        <lane id=":91_16_0" index="0" speed="1.00" length="1.48" width="0.15" shape="14.92,10.96 14.93,10.76 14.92,10.59 14.88,10.45 14.83,10.33 14.74,10.22 14.64,10.13 14.51,10.04 14.35,9.94 14.17,9.84"/>
    </edge>
    <edge id=":91_17" function="internal">
        <lane id=":91_17_0" index="0" speed="1.00" length="1.89" width="0.15" shape="14.92,10.96 15.06,9.08"/>
    </edge>
    <edge id=":91_18" function="internal">
        <lane id=":91_18_0" index="0" speed="1.00" length="0.60" width="0.15" shape="14.92,10.96 14.95,10.76 15.01,10.56 15.10,10.39"/>
    </edge>
    <edge id=":91_19" function="internal">
        <lane id=":91_19_0" index="0" speed="1.00" length="0.65" width="0.15" shape="15.06,10.98 15.07,10.81 15.05,10.65 15.01,10.50 14.94,10.35"/>
    </edge>
    <edge id=":91_20" function="internal">
        <lane id=":91_20_0" index="0" speed="1.00" length="1.90" width="0.15" shape="15.06,10.98 15.21,9.09"/>
    </edge>
    <edge id=":91_21" function="internal">
        <lane id=":91_21_0" index="0" speed="1.00" length="0.54" width="0.15" shape="15.06,10.98 15.10,10.79 15.15,10.62 15.23,10.47"/>
    </edge>
    <edge id=":91_25" function="internal">
        <lane id=":91_25_0" index="0" speed="1.00" length="1.27" width="0.15" shape="15.10,10.39 15.21,10.24 15.34,10.10 15.51,9.99 15.69,9.89 15.91,9.81 16.15,9.75"/>
    </edge>
    <edge id=":91_26" function="internal">
        <lane id=":91_26_0" index="0" speed="1.00" length="0.96" width="0.15" shape="14.94,10.35 14.85,10.21 14.73,10.07 14.59,9.94 14.43,9.82 14.24,9.71"/>
    </edge>
    <edge id=":91_27" function="internal">
        <lane id=":91_27_0" index="0" speed="1.00" length="1.14" width="0.15" shape="15.23,10.47 15.33,10.33 15.45,10.21 15.60,10.11 15.77,10.02 15.96,9.95 16.18,9.89"/>
    </edge>
    <edge id=":99_0" function="internal">
        <lane id=":99_0_0" index="0" speed="1.00" length="2.06" width="0.15" shape="11.15,12.02 10.85,11.94 10.62,11.87 10.42,11.80 10.26,11.72 10.11,11.64 9.95,11.54 9.79,11.41 9.59,11.26 9.35,11.07"/>
    </edge>
    <edge id=":99_1" function="internal">
        <lane id=":99_1_0" index="0" speed="1.00" length="0.64" width="0.15" shape="11.15,12.02 10.93,11.95 10.75,11.85 10.59,11.72"/>
    </edge>
    <edge id=":99_2" function="internal">
        <lane id=":99_2_0" index="0" speed="1.00" length="2.00" width="0.15" shape="11.19,11.87 10.90,11.80 10.67,11.73 10.48,11.66 10.32,11.59 10.18,11.51 10.03,11.41 9.87,11.29 9.68,11.14 9.44,10.95"/>
    </edge>
    <edge id=":99_3" function="internal">
        <lane id=":99_3_0" index="0" speed="1.00" length="0.56" width="0.15" shape="11.19,11.87 11.00,11.81 10.84,11.72 10.70,11.61"/>
    </edge>
    <edge id=":99_10" function="internal">
        <lane id=":99_10_0" index="0" speed="1.00" length="1.35" width="0.15" shape="10.59,11.72 10.47,11.57 10.38,11.40 10.32,11.20 10.29,10.98 10.29,10.73 10.32,10.45"/>
    </edge>
    <edge id=":99_11" function="internal">
        <lane id=":99_11_0" index="0" speed="1.00" length="1.21" width="0.15" shape="10.70,11.61 10.59,11.48 10.51,11.32 10.46,11.15 10.44,10.95 10.44,10.72 10.47,10.48"/>
    </edge>
    <edge id=":99_4" function="internal">
        <lane id=":99_4_0" index="0" speed="1.00" length="1.31" width="0.15" shape="10.76,10.52 10.74,10.71 10.74,10.88 10.75,11.04 10.79,11.17 10.84,11.29 10.92,11.39 11.01,11.47 11.13,11.54 11.26,11.58"/>
    </edge>
    <edge id=":99_5" function="internal">
        <lane id=":99_5_0" index="0" speed="1.00" length="2.06" width="0.15" shape="10.76,10.52 10.70,10.82 10.61,11.06 10.50,11.24 10.36,11.36 10.21,11.42 10.03,11.42 9.82,11.36 9.60,11.25 9.35,11.07"/>
    </edge>
    <edge id=":99_6" function="internal">
        <lane id=":99_6_0" index="0" speed="1.00" length="1.54" width="0.15" shape="10.62,10.50 10.59,10.72 10.59,10.91 10.61,11.09 10.65,11.25 10.72,11.39 10.81,11.50 10.92,11.60 11.06,11.67 11.22,11.73"/>
    </edge>
    <edge id=":99_7" function="internal">
        <lane id=":99_7_0" index="0" speed="1.00" length="1.71" width="0.15" shape="10.62,10.50 10.56,10.75 10.49,10.94 10.40,11.09 10.28,11.19 10.15,11.24 10.01,11.24 9.84,11.19 9.65,11.10 9.44,10.95"/>
    </edge>
    <edge id=":99_8" function="internal">
        <lane id=":99_8_0" index="0" speed="1.00" length="1.90" width="0.15" shape="9.63,10.72 9.85,10.89 10.03,11.03 10.18,11.14 10.31,11.24 10.45,11.31 10.60,11.38 10.78,11.45 10.99,11.51 11.26,11.58"/>
        <lane id=":99_8_1" index="1" speed="1.00" length="1.90" width="0.15" shape="9.54,10.83 9.76,11.01 9.95,11.16 10.10,11.28 10.24,11.37 10.39,11.45 10.54,11.52 10.73,11.59 10.95,11.65 11.22,11.73"/>
    </edge>

    <edge id="-100" from="99" to="79" priority="-1">
        <lane id="-100_0" index="0" speed="1.00" length="2.93" width="0.15" shape="11.26,11.58 14.10,12.33"/>
        <lane id="-100_1" index="1" speed="1.00" length="2.93" width="0.15" shape="11.22,11.73 14.06,12.48"/>
    </edge>
    <edge id="-11" from="10" to="1" priority="-1">
        <lane id="-11_0" index="0" speed="1.00" length="1.67" width="0.15" shape="20.93,17.57 22.20,16.49"/>
        <lane id="-11_1" index="1" speed="1.00" length="1.67" width="0.15" shape="21.03,17.69 22.30,16.61"/>
    </edge>
    <edge id="-122" from="121" to="83" priority="-1">
        <lane id="-122_0" index="0" speed="1.00" length="3.32" width="0.15" shape="31.19,12.46 27.96,13.19"/>
        <lane id="-122_1" index="1" speed="1.00" length="3.32" width="0.15" shape="31.16,12.31 27.92,13.04"/>
    </edge>
    <edge id="-17" from="16" to="1" priority="-1">
        <lane id="-17_0" index="0" speed="1.00" length="1.52" width="0.15" shape="22.42,13.75 23.02,15.15"/>
        <lane id="-17_1" index="1" speed="1.00" length="1.52" width="0.15" shape="22.28,13.81 22.88,15.21"/>
    </edge>
    <edge id="-200" from="199" to="83" priority="-1">
        <lane id="-200_0" index="0" speed="1.00" length="1.69" width="0.15" shape="27.64,10.53 27.30,12.19"/>
        <lane id="-200_1" index="1" speed="1.00" length="1.69" width="0.15" shape="27.49,10.50 27.16,12.16"/>
    </edge>
    <edge id="-209" from="208" to="91" priority="-1">
        <lane id="-209_0" index="0" speed="1.00" length="2.25" width="0.15" shape="18.44,9.73 16.24,10.19"/>
        <lane id="-209_1" index="1" speed="1.00" length="2.25" width="0.15" shape="18.41,9.58 16.21,10.04"/>
    </edge>
    <edge id="-217" from="216" to="91" priority="-1">
        <lane id="-217_0" index="0" speed="1.00" length="2.74" width="0.15" shape="12.00,8.11 14.39,9.45"/>
        <lane id="-217_1" index="1" speed="1.00" length="2.74" width="0.15" shape="11.92,8.24 14.32,9.58"/>
    </edge>
    <edge id="-227" from="226" to="91" priority="-1">
        <lane id="-227_0" index="0" speed="1.00" length="1.81" width="0.15" shape="15.61,7.30 15.51,9.11"/>
        <lane id="-227_1" index="1" speed="1.00" length="1.81" width="0.15" shape="15.46,7.29 15.36,9.10"/>
    </edge>
    <edge id="-228" from="216" to="99" priority="-1">
        <lane id="-228_0" index="0" speed="1.00" length="1.70" width="0.15" shape="11.04,8.85 10.76,10.52"/>
        <lane id="-228_1" index="1" speed="1.00" length="1.70" width="0.15" shape="10.90,8.83 10.62,10.50"/>
    </edge>
    <edge id="-232" from="231" to="99" priority="-1">
        <lane id="-232_0" index="0" speed="1.00" length="2.32" width="0.15" shape="7.81,9.28 9.63,10.72"/>
        <lane id="-232_1" index="1" speed="1.00" length="2.32" width="0.15" shape="7.71,9.39 9.54,10.83"/>
    </edge>
    <edge id="-246" from="245" to="2" priority="-1">
        <lane id="-246_0" index="0" speed="1.00" length="1.24" width="0.15" shape="28.47,16.96 27.34,16.45"/>
        <lane id="-246_1" index="1" speed="1.00" length="1.24" width="0.15" shape="28.53,16.82 27.40,16.32"/>
    </edge>
    <edge id="-261" from="260" to="245" priority="-1">
        <lane id="-261_0" index="0" speed="1.00" length="1.19" width="0.15" shape="31.19,16.43 30.10,16.93"/>
        <lane id="-261_1" index="1" speed="1.00" length="1.19" width="0.15" shape="31.12,16.30 30.04,16.80"/>
    </edge>
    <edge id="-275" from="274" to="245" priority="-1">
        <lane id="-275_0" index="0" speed="1.00" length="1.76" width="0.15" shape="29.30,19.65 29.13,17.90"/>
        <lane id="-275_1" index="1" speed="1.00" length="1.76" width="0.15" shape="29.45,19.64 29.28,17.89"/>
    </edge>
    <edge id="-3" from="2" to="1" priority="-1">
        <lane id="-3_0" index="0" speed="1.00" length="1.66" width="0.15" shape="25.82,16.16 24.16,16.20"/>
        <lane id="-3_1" index="1" speed="1.00" length="1.66" width="0.15" shape="25.82,16.01 24.15,16.05"/>
    </edge>
    <edge id="-388" from="121" to="260" priority="-1">
        <lane id="-388_0" index="0" speed="1.00" length="2.37" width="0.15" shape="31.73,12.46 32.06,14.80"/>
        <lane id="-388_1" index="1" speed="1.00" length="2.37" width="0.15" shape="31.58,12.48 31.91,14.83"/>
    </edge>
    <edge id="-390" from="389" to="260" priority="-1">
        <lane id="-390_0" index="0" speed="1.00" length="2.87" width="0.15" shape="35.61,14.49 32.98,15.63"/>
        <lane id="-390_1" index="1" speed="1.00" length="2.87" width="0.15" shape="35.55,14.35 32.92,15.49"/>
    </edge>
    <edge id="-450" from="449" to="260" priority="-1">
        <lane id="-450_0" index="0" speed="1.00" length="2.45" width="0.15" shape="32.46,19.23 31.96,16.82"/>
        <lane id="-450_1" index="1" speed="1.00" length="2.45" width="0.15" shape="32.60,19.20 32.11,16.79"/>
    </edge>
    <edge id="-451" from="449" to="274" priority="-1">
        <lane id="-451_0" index="0" speed="1.00" length="2.08" width="0.15" shape="32.57,19.73 30.63,20.48"/>
        <lane id="-451_1" index="1" speed="1.00" length="2.08" width="0.15" shape="32.52,19.59 30.57,20.34"/>
    </edge>
    <edge id="-459" from="458" to="274" priority="-1">
        <lane id="-459_0" index="0" speed="1.00" length="1.76" width="0.15" shape="29.90,23.48 29.59,21.75"/>
        <lane id="-459_1" index="1" speed="1.00" length="1.76" width="0.15" shape="30.05,23.45 29.74,21.72"/>
    </edge>
    <edge id="-465" from="464" to="274" priority="-1">
        <lane id="-465_0" index="0" speed="1.00" length="1.32" width="0.15" shape="27.59,21.95 28.62,21.13"/>
        <lane id="-465_1" index="1" speed="1.00" length="1.32" width="0.15" shape="27.68,22.07 28.71,21.25"/>
    </edge>
    <edge id="-47" from="46" to="1" priority="-1">
        <lane id="-47_0" index="0" speed="1.00" length="2.79" width="0.15" shape="24.17,19.68 23.26,17.05"/>
        <lane id="-47_1" index="1" speed="1.00" length="2.79" width="0.15" shape="24.31,19.63 23.41,17.00"/>
    </edge>
    <edge id="-476" from="464" to="46" priority="-1">
        <lane id="-476_0" index="0" speed="1.00" length="2.98" width="0.15" shape="26.16,22.01 24.21,19.76"/>
        <lane id="-476_1" index="1" speed="1.00" length="2.98" width="0.15" shape="26.27,21.91 24.32,19.66"/>
    </edge>
    <edge id="-479" from="478" to="389" priority="-1">
        <lane id="-479_0" index="0" speed="1.00" length="2.28" width="0.15" shape="38.85,16.05 36.99,14.73"/>
        <lane id="-479_1" index="1" speed="1.00" length="2.28" width="0.15" shape="38.94,15.93 37.08,14.60"/>
    </edge>
    <edge id="-481" from="480" to="389" priority="-1">
        <lane id="-481_0" index="0" speed="1.00" length="3.05" width="0.15" shape="35.83,9.84 36.33,12.85"/>
        <lane id="-481_1" index="1" speed="1.00" length="3.05" width="0.15" shape="35.68,9.87 36.19,12.87"/>
    </edge>
    <edge id="-503" from="502" to="389" priority="-1">
        <lane id="-503_0" index="0" speed="1.00" length="2.19" width="0.15" shape="39.08,12.23 37.30,13.50"/>
        <lane id="-503_1" index="1" speed="1.00" length="2.19" width="0.15" shape="39.00,12.11 37.21,13.38"/>
    </edge>
    <edge id="-51" from="50" to="16" priority="-1">
        <lane id="-51_0" index="0" speed="1.00" length="1.90" width="0.15" shape="20.94,10.25 21.68,12.01"/>
        <lane id="-51_1" index="1" speed="1.00" length="1.90" width="0.15" shape="20.80,10.31 21.54,12.06"/>
    </edge>
    <edge id="-513" from="512" to="464" priority="-1">
        <lane id="-513_0" index="0" speed="1.00" length="1.76" width="0.15" shape="24.23,23.20 25.93,22.74"/>
        <lane id="-513_1" index="1" speed="1.00" length="1.76" width="0.15" shape="24.27,23.35 25.97,22.89"/>
    </edge>
    <edge id="-53" from="52" to="16" priority="-1">
        <lane id="-53_0" index="0" speed="1.00" length="2.63" width="0.15" shape="18.67,14.65 20.92,13.27"/>
        <lane id="-53_1" index="1" speed="1.00" length="2.63" width="0.15" shape="18.75,14.78 20.99,13.40"/>
    </edge>
    <edge id="-542" from="541" to="216" priority="-1">
        <lane id="-542_0" index="0" speed="1.00" length="2.32" width="0.15" shape="11.22,4.70 11.22,7.02"/>
        <lane id="-542_1" index="1" speed="1.00" length="2.32" width="0.15" shape="11.07,4.70 11.07,7.02"/>
    </edge>
    <edge id="-547" from="546" to="231" priority="-1">
        <lane id="-547_0" index="0" speed="1.00" length="2.60" width="0.15" shape="3.19,9.33 5.73,8.77"/>
        <lane id="-547_1" index="1" speed="1.00" length="2.60" width="0.15" shape="3.22,9.47 5.76,8.92"/>
    </edge>
    <edge id="-549" from="548" to="231" priority="-1">
        <lane id="-549_0" index="0" speed="1.00" length="2.75" width="0.15" shape="8.09,5.44 7.26,8.07"/>
        <lane id="-549_1" index="1" speed="1.00" length="2.75" width="0.15" shape="7.94,5.40 7.11,8.02"/>
    </edge>
    <edge id="-583" from="582" to="231" priority="-1">
        <lane id="-583_0" index="0" speed="1.00" length="3.51" width="0.15" shape="5.79,13.28 6.39,9.82"/>
        <lane id="-583_1" index="1" speed="1.00" length="3.51" width="0.15" shape="5.94,13.31 6.54,9.84"/>
    </edge>
    <edge id="-599" from="548" to="541" priority="-1">
        <lane id="-599_0" index="0" speed="1.00" length="1.10" width="0.15" shape="8.92,4.15 9.96,3.79"/>
        <lane id="-599_1" index="1" speed="1.00" length="1.10" width="0.15" shape="8.97,4.29 10.01,3.94"/>
    </edge>
    <edge id="-601" from="600" to="541" priority="-1">
        <lane id="-601_0" index="0" speed="1.00" length="1.48" width="0.15" shape="13.36,4.33 11.90,4.07"/>
        <lane id="-601_1" index="1" speed="1.00" length="1.48" width="0.15" shape="13.38,4.18 11.93,3.92"/>
    </edge>
    <edge id="-605" from="604" to="541" priority="-1">
        <lane id="-605_0" index="0" speed="1.00" length="2.61" width="0.15" shape="11.15,0.22 11.21,2.83"/>
        <lane id="-605_1" index="1" speed="1.00" length="2.61" width="0.15" shape="11.00,0.22 11.06,2.83"/>
    </edge>
    <edge id="-608" from="607" to="546" priority="-1">
        <lane id="-608_0" index="0" speed="1.00" length="3.51" width="0.15" shape="0.11,7.53 3.13,9.32"/>
        <lane id="-608_1" index="1" speed="1.00" length="3.51" width="0.15" shape="0.04,7.66 3.06,9.45"/>
    </edge>
    <edge id="-619" from="618" to="548" priority="-1">
        <lane id="-619_0" index="0" speed="1.00" length="1.87" width="0.15" shape="7.77,1.86 8.14,3.69"/>
        <lane id="-619_1" index="1" speed="1.00" length="1.87" width="0.15" shape="7.62,1.89 7.99,3.72"/>
    </edge>
    <edge id="-628" from="627" to="502" priority="-1">
        <lane id="-628_0" index="0" speed="1.00" length="4.31" width="0.15" shape="42.87,9.68 39.29,12.08"/>
        <lane id="-628_1" index="1" speed="1.00" length="4.31" width="0.15" shape="42.78,9.55 39.21,11.96"/>
    </edge>
    <edge id="-638" from="226" to="600" priority="-1">
        <lane id="-638_0" index="0" speed="1.00" length="2.19" width="0.15" shape="15.18,7.36 14.46,5.29"/>
        <lane id="-638_1" index="1" speed="1.00" length="2.19" width="0.15" shape="15.32,7.31 14.60,5.24"/>
    </edge>
    <edge id="-642" from="641" to="600" priority="-1">
        <lane id="-642_0" index="0" speed="1.00" length="2.89" width="0.15" shape="18.24,4.25 15.36,4.44"/>
        <lane id="-642_1" index="1" speed="1.00" length="2.89" width="0.15" shape="18.23,4.10 15.35,4.29"/>
    </edge>
    <edge id="-644" from="643" to="600" priority="-1">
        <lane id="-644_0" index="0" speed="1.00" length="3.31" width="0.15" shape="14.44,-0.01 14.55,3.30"/>
        <lane id="-644_1" index="1" speed="1.00" length="3.31" width="0.15" shape="14.29,-0.00 14.40,3.31"/>
    </edge>
    <edge id="-73" from="72" to="16" priority="-1">
        <lane id="-73_0" index="0" speed="1.00" length="1.87" width="0.15" shape="24.36,11.66 22.77,12.66"/>
        <lane id="-73_1" index="1" speed="1.00" length="1.87" width="0.15" shape="24.28,11.53 22.69,12.53"/>
    </edge>
    <edge id="-76" from="52" to="10" priority="-1">
        <lane id="-76_0" index="0" speed="1.00" length="2.63" width="0.15" shape="18.84,15.86 20.83,17.57"/>
        <lane id="-76_1" index="1" speed="1.00" length="2.63" width="0.15" shape="18.74,15.97 20.73,17.69"/>
    </edge>
    <edge id="-80" from="79" to="52" priority="-1">
        <lane id="-80_0" index="0" speed="1.00" length="2.36" width="0.15" shape="15.68,13.12 17.46,14.66"/>
        <lane id="-80_1" index="1" speed="1.00" length="2.36" width="0.15" shape="15.58,13.23 17.36,14.78"/>
    </edge>
    <edge id="-84" from="83" to="72" priority="-1">
        <lane id="-84_0" index="0" speed="1.00" length="1.79" width="0.15" shape="25.88,12.74 24.44,11.66"/>
        <lane id="-84_1" index="1" speed="1.00" length="1.79" width="0.15" shape="25.97,12.62 24.53,11.54"/>
    </edge>
    <edge id="-87" from="83" to="2" priority="-1">
        <lane id="-87_0" index="0" speed="1.00" length="1.03" width="0.15" shape="27.04,14.04 26.97,15.06"/>
        <lane id="-87_1" index="1" speed="1.00" length="1.03" width="0.15" shape="26.89,14.03 26.82,15.05"/>
    </edge>
    <edge id="-92" from="91" to="79" priority="-1">
        <lane id="-92_0" index="0" speed="1.00" length="0.86" width="0.15" shape="15.36,11.01 15.28,11.87"/>
        <lane id="-92_1" index="1" speed="1.00" length="0.86" width="0.15" shape="15.21,10.99 15.13,11.85"/>
    </edge>
    <edge id="100" from="79" to="99" priority="-1">
        <lane id="100_0" index="0" speed="1.00" length="2.93" width="0.15" shape="13.98,12.77 11.15,12.02"/>
        <lane id="100_1" index="1" speed="1.00" length="2.93" width="0.15" shape="14.02,12.62 11.19,11.87"/>
    </edge>
    <edge id="11" from="1" to="10" priority="-1">
        <lane id="11_0" index="0" speed="1.00" length="1.67" width="0.15" shape="22.49,16.83 21.22,17.92"/>
        <lane id="11_1" index="1" speed="1.00" length="1.67" width="0.15" shape="22.40,16.72 21.12,17.80"/>
    </edge>
    <edge id="122" from="83" to="121" priority="-1">
        <lane id="122_0" index="0" speed="1.00" length="3.32" width="0.15" shape="27.86,12.75 31.09,12.02"/>
        <lane id="122_1" index="1" speed="1.00" length="3.32" width="0.15" shape="27.89,12.89 31.13,12.17"/>
    </edge>
    <edge id="17" from="1" to="16" priority="-1">
        <lane id="17_0" index="0" speed="1.00" length="1.52" width="0.15" shape="22.61,15.32 22.01,13.93"/>
        <lane id="17_1" index="1" speed="1.00" length="1.52" width="0.15" shape="22.75,15.26 22.15,13.87"/>
    </edge>
    <edge id="200" from="83" to="199" priority="-1">
        <lane id="200_0" index="0" speed="1.00" length="1.69" width="0.15" shape="26.86,12.10 27.20,10.45"/>
        <lane id="200_1" index="1" speed="1.00" length="1.69" width="0.15" shape="27.01,12.13 27.35,10.48"/>
    </edge>
    <edge id="209" from="91" to="208" priority="-1">
        <lane id="209_0" index="0" speed="1.00" length="2.25" width="0.15" shape="16.15,9.75 18.34,9.29"/>
        <lane id="209_1" index="1" speed="1.00" length="2.25" width="0.15" shape="16.18,9.89 18.37,9.44"/>
    </edge>
    <edge id="217" from="91" to="216" priority="-1">
        <lane id="217_0" index="0" speed="1.00" length="2.74" width="0.15" shape="14.17,9.84 11.78,8.50"/>
        <lane id="217_1" index="1" speed="1.00" length="2.74" width="0.15" shape="14.24,9.71 11.85,8.37"/>
    </edge>
    <edge id="227" from="91" to="226" priority="-1">
        <lane id="227_0" index="0" speed="1.00" length="1.81" width="0.15" shape="15.06,9.08 15.17,7.28"/>
        <lane id="227_1" index="1" speed="1.00" length="1.81" width="0.15" shape="15.21,9.09 15.32,7.29"/>
    </edge>
    <edge id="228" from="99" to="216" priority="-1">
        <lane id="228_0" index="0" speed="1.00" length="1.70" width="0.15" shape="10.32,10.45 10.60,8.78"/>
        <lane id="228_1" index="1" speed="1.00" length="1.70" width="0.15" shape="10.47,10.48 10.75,8.80"/>
    </edge>
    <edge id="232" from="99" to="231" priority="-1">
        <lane id="232_0" index="0" speed="1.00" length="2.32" width="0.15" shape="9.35,11.07 7.53,9.63"/>
        <lane id="232_1" index="1" speed="1.00" length="2.32" width="0.15" shape="9.44,10.95 7.62,9.51"/>
    </edge>
    <edge id="246" from="2" to="245" priority="-1">
        <lane id="246_0" index="0" speed="1.00" length="1.24" width="0.15" shape="27.52,16.04 28.65,16.55"/>
        <lane id="246_1" index="1" speed="1.00" length="1.24" width="0.15" shape="27.46,16.18 28.59,16.69"/>
    </edge>
    <edge id="261" from="245" to="260" priority="-1">
        <lane id="261_0" index="0" speed="1.00" length="1.19" width="0.15" shape="29.91,16.52 31.00,16.03"/>
        <lane id="261_1" index="1" speed="1.00" length="1.19" width="0.15" shape="29.98,16.66 31.06,16.16"/>
    </edge>
    <edge id="275" from="245" to="274" priority="-1">
        <lane id="275_0" index="0" speed="1.00" length="1.76" width="0.15" shape="29.57,17.86 29.75,19.61"/>
        <lane id="275_1" index="1" speed="1.00" length="1.76" width="0.15" shape="29.42,17.87 29.60,19.62"/>
    </edge>
    <edge id="3" from="1" to="2" priority="-1">
        <lane id="3_0" index="0" speed="1.00" length="1.66" width="0.15" shape="24.15,15.75 25.81,15.71"/>
        <lane id="3_1" index="1" speed="1.00" length="1.66" width="0.15" shape="24.15,15.90 25.81,15.86"/>
    </edge>
    <edge id="388" from="260" to="121" priority="-1">
        <lane id="388_0" index="0" speed="1.00" length="2.37" width="0.15" shape="31.62,14.87 31.28,12.52"/>
        <lane id="388_1" index="1" speed="1.00" length="2.37" width="0.15" shape="31.77,14.85 31.43,12.50"/>
    </edge>
    <edge id="390" from="260" to="389" priority="-1">
        <lane id="390_0" index="0" speed="1.00" length="2.87" width="0.15" shape="32.80,15.22 35.43,14.08"/>
        <lane id="390_1" index="1" speed="1.00" length="2.87" width="0.15" shape="32.86,15.36 35.49,14.21"/>
    </edge>
    <edge id="450" from="260" to="449" priority="-1">
        <lane id="450_0" index="0" speed="1.00" length="2.45" width="0.15" shape="32.40,16.73 32.90,19.13"/>
        <lane id="450_1" index="1" speed="1.00" length="2.45" width="0.15" shape="32.25,16.76 32.75,19.16"/>
    </edge>
    <edge id="451" from="274" to="449" priority="-1">
        <lane id="451_0" index="0" speed="1.00" length="2.08" width="0.15" shape="30.47,20.05 32.41,19.31"/>
        <lane id="451_1" index="1" speed="1.00" length="2.08" width="0.15" shape="30.52,20.20 32.46,19.45"/>
    </edge>
    <edge id="459" from="274" to="458" priority="-1">
        <lane id="459_0" index="0" speed="1.00" length="1.76" width="0.15" shape="30.03,21.67 30.34,23.40"/>
        <lane id="459_1" index="1" speed="1.00" length="1.76" width="0.15" shape="29.89,21.69 30.19,23.43"/>
    </edge>
    <edge id="465" from="274" to="464" priority="-1">
        <lane id="465_0" index="0" speed="1.00" length="1.32" width="0.15" shape="28.90,21.48 27.87,22.30"/>
        <lane id="465_1" index="1" speed="1.00" length="1.32" width="0.15" shape="28.80,21.37 27.77,22.19"/>
    </edge>
    <edge id="47" from="1" to="46" priority="-1">
        <lane id="47_0" index="0" speed="1.00" length="2.79" width="0.15" shape="23.69,16.90 24.59,19.54"/>
        <lane id="47_1" index="1" speed="1.00" length="2.79" width="0.15" shape="23.55,16.95 24.45,19.59"/>
    </edge>
    <edge id="476" from="46" to="464" priority="-1">
        <lane id="476_0" index="0" speed="1.00" length="2.98" width="0.15" shape="24.55,19.46 26.50,21.72"/>
        <lane id="476_1" index="1" speed="1.00" length="2.98" width="0.15" shape="24.44,19.56 26.38,21.82"/>
    </edge>
    <edge id="479" from="389" to="478" priority="-1">
        <lane id="479_0" index="0" speed="1.00" length="2.28" width="0.15" shape="37.25,14.36 39.11,15.69"/>
        <lane id="479_1" index="1" speed="1.00" length="2.28" width="0.15" shape="37.16,14.48 39.02,15.81"/>
    </edge>
    <edge id="481" from="389" to="480" priority="-1">
        <lane id="481_0" index="0" speed="1.00" length="3.05" width="0.15" shape="35.89,12.92 35.39,9.92"/>
        <lane id="481_1" index="1" speed="1.00" length="3.05" width="0.15" shape="36.04,12.90 35.54,9.89"/>
    </edge>
    <edge id="503" from="389" to="502" priority="-1">
        <lane id="503_0" index="0" speed="1.00" length="2.19" width="0.15" shape="37.04,13.14 38.82,11.86"/>
        <lane id="503_1" index="1" speed="1.00" length="2.19" width="0.15" shape="37.13,13.26 38.91,11.99"/>
    </edge>
    <edge id="51" from="16" to="50" priority="-1">
        <lane id="51_0" index="0" speed="1.00" length="1.90" width="0.15" shape="21.26,12.18 20.52,10.43"/>
        <lane id="51_1" index="1" speed="1.00" length="1.90" width="0.15" shape="21.40,12.12 20.66,10.37"/>
    </edge>
    <edge id="513" from="464" to="512" priority="-1">
        <lane id="513_0" index="0" speed="1.00" length="1.76" width="0.15" shape="26.05,23.18 24.35,23.64"/>
        <lane id="513_1" index="1" speed="1.00" length="1.76" width="0.15" shape="26.01,23.03 24.31,23.49"/>
    </edge>
    <edge id="53" from="16" to="52" priority="-1">
        <lane id="53_0" index="0" speed="1.00" length="2.63" width="0.15" shape="21.15,13.66 18.91,15.03"/>
        <lane id="53_1" index="1" speed="1.00" length="2.63" width="0.15" shape="21.07,13.53 18.83,14.91"/>
    </edge>
    <edge id="542" from="216" to="541" priority="-1">
        <lane id="542_0" index="0" speed="1.00" length="2.32" width="0.15" shape="10.77,7.02 10.77,4.70"/>
        <lane id="542_1" index="1" speed="1.00" length="2.32" width="0.15" shape="10.92,7.02 10.92,4.70"/>
    </edge>
    <edge id="547" from="231" to="546" priority="-1">
        <lane id="547_0" index="0" speed="1.00" length="2.60" width="0.15" shape="5.83,9.21 3.28,9.76"/>
        <lane id="547_1" index="1" speed="1.00" length="2.60" width="0.15" shape="5.79,9.07 3.25,9.62"/>
    </edge>
    <edge id="549" from="231" to="548" priority="-1">
        <lane id="549_0" index="0" speed="1.00" length="2.75" width="0.15" shape="6.83,7.93 7.66,5.31"/>
        <lane id="549_1" index="1" speed="1.00" length="2.75" width="0.15" shape="6.97,7.98 7.80,5.35"/>
    </edge>
    <edge id="583" from="231" to="582" priority="-1">
        <lane id="583_0" index="0" speed="1.00" length="3.51" width="0.15" shape="6.83,9.90 6.23,13.36"/>
        <lane id="583_1" index="1" speed="1.00" length="3.51" width="0.15" shape="6.69,9.87 6.08,13.33"/>
    </edge>
    <edge id="599" from="541" to="548" priority="-1">
        <lane id="599_0" index="0" speed="1.00" length="1.10" width="0.15" shape="10.11,4.22 9.06,4.57"/>
        <lane id="599_1" index="1" speed="1.00" length="1.10" width="0.15" shape="10.06,4.08 9.02,4.43"/>
    </edge>
    <edge id="601" from="541" to="600" priority="-1">
        <lane id="601_0" index="0" speed="1.00" length="1.48" width="0.15" shape="11.98,3.63 13.44,3.89"/>
        <lane id="601_1" index="1" speed="1.00" length="1.48" width="0.15" shape="11.96,3.78 13.41,4.04"/>
    </edge>
    <edge id="605" from="541" to="604" priority="-1">
        <lane id="605_0" index="0" speed="1.00" length="2.61" width="0.15" shape="10.76,2.84 10.71,0.22"/>
        <lane id="605_1" index="1" speed="1.00" length="2.61" width="0.15" shape="10.91,2.84 10.86,0.22"/>
    </edge>
    <edge id="608" from="546" to="607" priority="-1">
        <lane id="608_0" index="0" speed="1.00" length="3.51" width="0.15" shape="2.90,9.70 -0.11,7.91"/>
        <lane id="608_1" index="1" speed="1.00" length="3.51" width="0.15" shape="2.98,9.57 -0.04,7.78"/>
    </edge>
    <edge id="619" from="548" to="618" priority="-1">
        <lane id="619_0" index="0" speed="1.00" length="1.87" width="0.15" shape="7.70,3.78 7.33,1.94"/>
        <lane id="619_1" index="1" speed="1.00" length="1.87" width="0.15" shape="7.84,3.75 7.48,1.91"/>
    </edge>
    <edge id="628" from="502" to="627" priority="-1">
        <lane id="628_0" index="0" speed="1.00" length="4.31" width="0.15" shape="39.04,11.71 42.61,9.30"/>
        <lane id="628_1" index="1" speed="1.00" length="4.31" width="0.15" shape="39.13,11.83 42.70,9.43"/>
    </edge>
    <edge id="638" from="600" to="226" priority="-1">
        <lane id="638_0" index="0" speed="1.00" length="2.19" width="0.15" shape="14.89,5.15 15.60,7.22"/>
        <lane id="638_1" index="1" speed="1.00" length="2.19" width="0.15" shape="14.75,5.19 15.46,7.27"/>
    </edge>
    <edge id="642" from="600" to="641" priority="-1">
        <lane id="642_0" index="0" speed="1.00" length="2.89" width="0.15" shape="15.33,3.99 18.22,3.81"/>
        <lane id="642_1" index="1" speed="1.00" length="2.89" width="0.15" shape="15.34,4.14 18.23,3.96"/>
    </edge>
    <edge id="644" from="600" to="643" priority="-1">
        <lane id="644_0" index="0" speed="1.00" length="3.31" width="0.15" shape="14.10,3.32 14.00,0.01"/>
        <lane id="644_1" index="1" speed="1.00" length="3.31" width="0.15" shape="14.25,3.31 14.15,0.00"/>
    </edge>
    <edge id="73" from="16" to="72" priority="-1">
        <lane id="73_0" index="0" speed="1.00" length="1.87" width="0.15" shape="22.53,12.27 24.12,11.28"/>
        <lane id="73_1" index="1" speed="1.00" length="1.87" width="0.15" shape="22.61,12.40 24.20,11.41"/>
    </edge>
    <edge id="76" from="10" to="52" priority="-1">
        <lane id="76_0" index="0" speed="1.00" length="2.63" width="0.15" shape="20.54,17.91 18.55,16.20"/>
        <lane id="76_1" index="1" speed="1.00" length="2.63" width="0.15" shape="20.64,17.80 18.65,16.09"/>
    </edge>
    <edge id="80" from="52" to="79" priority="-1">
        <lane id="80_0" index="0" speed="1.00" length="2.36" width="0.15" shape="17.16,15.00 15.38,13.46"/>
        <lane id="80_1" index="1" speed="1.00" length="2.36" width="0.15" shape="17.26,14.89 15.48,13.34"/>
    </edge>
    <edge id="84" from="72" to="83" priority="-1">
        <lane id="84_0" index="0" speed="1.00" length="1.79" width="0.15" shape="24.71,11.30 26.14,12.38"/>
        <lane id="84_1" index="1" speed="1.00" length="1.79" width="0.15" shape="24.62,11.42 26.06,12.50"/>
    </edge>
    <edge id="87" from="2" to="83" priority="-1">
        <lane id="87_0" index="0" speed="1.00" length="1.03" width="0.15" shape="26.52,15.03 26.59,14.01"/>
        <lane id="87_1" index="1" speed="1.00" length="1.03" width="0.15" shape="26.67,15.04 26.74,14.02"/>
    </edge>
    <edge id="92" from="79" to="91" priority="-1">
        <lane id="92_0" index="0" speed="1.00" length="0.86" width="0.15" shape="14.83,11.82 14.92,10.96"/>
        <lane id="92_1" index="1" speed="1.00" length="0.86" width="0.15" shape="14.98,11.84 15.06,10.98"/>
    </edge>

    <junction id="1" type="priority" x="23.14" y="15.99" incLanes="-47_0 -47_1 -3_0 -3_1 -17_0 -17_1 -11_0 -11_1" intLanes=":1_0_0 :1_1_0 :1_22_0 :1_23_0 :1_4_0 :1_24_0 :1_6_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0 :1_11_0 :1_25_0 :1_13_0 :1_14_0 :1_26_0 :1_16_0 :1_17_0 :1_18_0 :1_19_0 :1_20_0 :1_21_0" shape="23.19,17.07 23.76,16.88 23.71,16.68 23.71,16.60 23.72,16.52 23.74,16.46 23.78,16.40 23.83,16.36 23.89,16.32 23.97,16.29 24.05,16.28 24.16,16.27 24.15,15.67 23.87,15.66 23.75,15.64 23.63,15.60 23.53,15.56 23.43,15.51 23.34,15.45 23.27,15.38 23.20,15.30 23.14,15.22 23.09,15.12 22.54,15.35 22.60,15.55 22.60,15.65 22.60,15.75 22.58,15.85 22.54,15.95 22.49,16.05 22.43,16.14 22.35,16.24 22.26,16.34 22.15,16.43 22.54,16.89 22.70,16.78 22.77,16.75 22.84,16.74 22.90,16.74 22.96,16.75 23.02,16.78 23.07,16.83 23.11,16.90 23.16,16.98" radius="0.60">
        <request index="0"  response="0000000000000000000000" foes="0000001001000101000000" cont="0"/>
        <request index="1"  response="0000000000000000000000" foes="1111111001001111001000" cont="0"/>
        <request index="2"  response="0000000110110000010000" foes="1101100110111111011000" cont="1"/>
        <request index="3"  response="0000000000000000000110" foes="0000001001000101000110" cont="1"/>
        <request index="4"  response="0000000000000000000000" foes="1111111001001111000100" cont="0"/>
        <request index="5"  response="0000000110110000000000" foes="1101100110111111000000" cont="1"/>
        <request index="6"  response="0000001101100000111111" foes="1001001101100000111111" cont="0"/>
        <request index="7"  response="0110111101100100110110" foes="0110111101100100110110" cont="0"/>
        <request index="8"  response="0000001101100000111111" foes="1001001101100010111111" cont="0"/>
        <request index="9"  response="0110111101100000110110" foes="0110111101100000110110" cont="0"/>
        <request index="10" response="0000000000000000000000" foes="0100100000000000100100" cont="0"/>
        <request index="11" response="0000000000000000000000" foes="1101100010001111100100" cont="0"/>
        <request index="12" response="0000000100000000011011" foes="1101100110001111011011" cont="1"/>
        <request index="13" response="0000000001100000000000" foes="0100100001100000100100" cont="0"/>
        <request index="14" response="0000000000000000000000" foes="1101100001001111100100" cont="0"/>
        <request index="15" response="0000000000000000011011" foes="1101100000001111011011" cont="1"/>
        <request index="16" response="0000000000000000010010" foes="0000000000001010010010" cont="0"/>
        <request index="17" response="0000001111110000110110" foes="0010001111111010110110" cont="0"/>
        <request index="18" response="0100001101100101110110" foes="0110001101100101110110" cont="0"/>
        <request index="19" response="0001100000000000010010" foes="0001100000001010010010" cont="0"/>
        <request index="20" response="0000001111110000110110" foes="0001001111111010110110" cont="0"/>
        <request index="21" response="0000001101100101110110" foes="0000001101100101110110" cont="0"/>
    </junction>
    <junction id="10" type="priority" x="20.88" y="17.91" incLanes="11_0 11_1 -76_0 -76_1" intLanes=":10_0_0 :10_0_1" shape="21.27,17.97 20.88,17.52 20.49,17.97 20.63,18.07 20.70,18.10 20.77,18.13 20.84,18.14 20.91,18.14 20.99,18.13 21.06,18.10 21.13,18.07 21.20,18.03" radius="0.60">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="121" type="priority" x="31.46" y="12.17" incLanes="388_0 388_1 122_0 122_1" intLanes=":121_0_0 :121_0_1" shape="31.21,12.53 31.80,12.45 31.75,12.24 31.71,12.16 31.66,12.09 31.61,12.03 31.54,11.98 31.47,11.95 31.38,11.93 31.29,11.92 31.19,11.93 31.08,11.95" radius="0.60">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="16" type="priority" x="21.84" y="12.97" incLanes="17_0 17_1 -73_0 -73_1 -51_0 -51_1 -53_0 -53_1" intLanes=":16_0_0 :16_1_0 :16_24_0 :16_25_0 :16_4_0 :16_26_0 :16_6_0 :16_7_0 :16_8_0 :16_9_0 :16_10_0 :16_11_0 :16_12_0 :16_13_0 :16_27_0 :16_28_0 :16_16_0 :16_29_0 :16_18_0 :16_19_0 :16_20_0 :16_21_0 :16_22_0 :16_23_0" shape="21.94,13.96 22.49,13.72 22.42,13.50 22.41,13.40 22.41,13.30 22.42,13.20 22.45,13.11 22.49,13.02 22.55,12.94 22.62,12.86 22.71,12.79 22.81,12.72 22.49,12.21 22.31,12.30 22.23,12.32 22.15,12.33 22.08,12.32 22.02,12.30 21.95,12.26 21.89,12.21 21.84,12.15 21.79,12.07 21.75,11.98 21.19,12.21 21.26,12.43 21.28,12.54 21.28,12.64 21.26,12.73 21.23,12.82 21.19,12.91 21.13,12.99 21.06,13.07 20.98,13.14 20.88,13.21 21.19,13.72 21.37,13.64 21.45,13.61 21.53,13.61 21.60,13.61 21.67,13.64 21.73,13.67 21.79,13.72 21.84,13.79 21.89,13.87" radius="0.60">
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
    <junction id="199" type="dead_end" x="27.42" y="10.49" incLanes="200_0 200_1" intLanes="" shape="27.42,10.49 27.13,10.43 27.42,10.49"/>
    <junction id="2" type="priority" x="26.69" y="15.92" incLanes="-246_0 -246_1 -87_0 -87_1 3_0 3_1" intLanes=":2_0_0 :2_12_0 :2_2_0 :2_13_0 :2_4_0 :2_5_0 :2_6_0 :2_7_0 :2_8_0 :2_9_0 :2_14_0 :2_11_0" shape="27.31,16.52 27.55,15.98 27.37,15.87 27.30,15.81 27.23,15.74 27.18,15.67 27.13,15.58 27.09,15.49 27.07,15.40 27.05,15.29 27.04,15.18 27.05,15.07 26.45,15.03 26.42,15.23 26.39,15.31 26.35,15.38 26.30,15.45 26.24,15.51 26.17,15.55 26.09,15.59 26.01,15.61 25.91,15.63 25.81,15.64 25.82,16.24 26.17,16.23 26.31,16.23 26.43,16.24 26.54,16.25 26.64,16.27 26.75,16.30 26.86,16.34 26.99,16.38 27.13,16.45" radius="0.60">
        <request index="0"  response="000000000000" foes="000010100000" cont="0"/>
        <request index="1"  response="111100000100" foes="111110100100" cont="1"/>
        <request index="2"  response="000000000000" foes="000010100010" cont="0"/>
        <request index="3"  response="111100000000" foes="111110100000" cont="1"/>
        <request index="4"  response="101000000000" foes="101000000000" cont="0"/>
        <request index="5"  response="101000001111" foes="101001001111" cont="0"/>
        <request index="6"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="7"  response="101000001111" foes="101000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000001010" cont="0"/>
        <request index="9"  response="000000000000" foes="010011111010" cont="0"/>
        <request index="10" response="001000000000" foes="001000001010" cont="1"/>
        <request index="11" response="000000000000" foes="000011111010" cont="0"/>
    </junction>
    <junction id="208" type="dead_end" x="18.39" y="9.51" incLanes="209_0 209_1" intLanes="" shape="18.39,9.51 18.33,9.22 18.39,9.51"/>
    <junction id="216" type="priority" x="10.99" y="7.80" incLanes="217_0 217_1 -542_0 -542_1 228_0 228_1" intLanes=":216_0_0 :216_1_0 :216_2_0 :216_3_0 :216_4_0 :216_5_0 :216_12_0 :216_7_0 :216_8_0 :216_13_0 :216_10_0 :216_14_0" shape="11.74,8.56 12.03,8.04 11.77,7.89 11.66,7.82 11.57,7.76 11.49,7.69 11.43,7.61 11.38,7.53 11.34,7.43 11.31,7.32 11.30,7.18 11.29,7.02 10.69,7.02 10.69,7.42 10.68,7.58 10.68,7.71 10.67,7.84 10.65,7.96 10.64,8.08 10.53,8.76 11.12,8.86 11.17,8.68 11.20,8.61 11.25,8.55 11.29,8.51 11.35,8.48 11.41,8.47 11.49,8.47 11.56,8.49 11.65,8.52" radius="0.60">
        <request index="0"  response="000010100000" foes="000010100000" cont="0"/>
        <request index="1"  response="111110100000" foes="111110100100" cont="0"/>
        <request index="2"  response="000010100010" foes="000010100010" cont="0"/>
        <request index="3"  response="111110100000" foes="111110100000" cont="0"/>
        <request index="4"  response="000000000000" foes="101000000000" cont="0"/>
        <request index="5"  response="000000000000" foes="101001001111" cont="0"/>
        <request index="6"  response="000000100000" foes="101000100000" cont="1"/>
        <request index="7"  response="000000000000" foes="101000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000001010" cont="0"/>
        <request index="9"  response="010011110000" foes="010011111010" cont="1"/>
        <request index="10" response="000000000000" foes="001000001010" cont="0"/>
        <request index="11" response="000011110000" foes="000011111010" cont="1"/>
    </junction>
    <junction id="226" type="priority" x="15.39" y="7.29" incLanes="638_0 638_1 227_0 227_1" intLanes=":226_0_0 :226_0_1 :226_2_0 :226_2_1" shape="15.65,7.14 15.09,7.33 15.69,7.37 15.69,7.27 15.69,7.24 15.67,7.19" radius="0.60">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="231" type="priority" x="6.80" y="8.77" incLanes="232_0 232_1 -549_0 -549_1 -547_0 -547_1 -583_0 -583_1" intLanes=":231_0_0 :231_1_0 :231_2_0 :231_3_0 :231_4_0 :231_5_0 :231_22_0 :231_23_0 :231_8_0 :231_24_0 :231_10_0 :231_11_0 :231_12_0 :231_13_0 :231_14_0 :231_15_0 :231_16_0 :231_17_0 :231_25_0 :231_26_0 :231_20_0 :231_27_0" shape="7.48,9.69 7.85,9.22 7.61,9.03 7.52,8.94 7.43,8.86 7.37,8.78 7.31,8.69 7.28,8.59 7.26,8.49 7.27,8.37 7.29,8.24 7.33,8.09 6.76,7.91 6.65,8.20 6.59,8.30 6.52,8.39 6.44,8.46 6.36,8.51 6.26,8.56 6.15,8.60 6.02,8.63 5.71,8.70 5.84,9.29 6.03,9.26 6.11,9.27 6.18,9.30 6.23,9.33 6.27,9.38 6.31,9.44 6.33,9.51 6.33,9.60 6.33,9.69 6.32,9.81 6.91,9.91 6.96,9.73 6.99,9.66 7.03,9.61 7.08,9.57 7.13,9.55 7.19,9.55 7.25,9.56 7.32,9.59 7.40,9.63" radius="0.60">
        <request index="0"  response="1111110000001101100000" foes="1111111001001101100000" cont="0"/>
        <request index="1"  response="1101100110111101100100" foes="1101100110111101100100" cont="0"/>
        <request index="2"  response="1111110000001101100010" foes="1111111001001101100010" cont="0"/>
        <request index="3"  response="1101100110111101100000" foes="1101100110111101100000" cont="0"/>
        <request index="4"  response="0000000000000000000000" foes="1001000100100000000000" cont="0"/>
        <request index="5"  response="0000000000000000000000" foes="1001001101100010001111" cont="0"/>
        <request index="6"  response="0110110000000100000000" foes="0110111101100110001111" cont="1"/>
        <request index="7"  response="0000000000000001100000" foes="1001000100100001100000" cont="1"/>
        <request index="8"  response="0000000000000000000000" foes="1001001101100001001111" cont="0"/>
        <request index="9"  response="0110110000000000000000" foes="0110111101100000001111" cont="1"/>
        <request index="10" response="0100100000000000000000" foes="0100100000000000001010" cont="0"/>
        <request index="11" response="1101100000001111110000" foes="1101100010001111111010" cont="0"/>
        <request index="12" response="1101100100001101100101" foes="1101100110001101100101" cont="0"/>
        <request index="13" response="0100100001100000000000" foes="0100100001100000001010" cont="0"/>
        <request index="14" response="1101100000001111110000" foes="1101100001001111111010" cont="0"/>
        <request index="15" response="1101100000001101100101" foes="1101100000001101100101" cont="0"/>
        <request index="16" response="0000000000000000000000" foes="0000000000001001000101" cont="0"/>
        <request index="17" response="0000000000000000000000" foes="0010001111111001001111" cont="0"/>
        <request index="18" response="0100000000000110110000" foes="0110001101100110111111" cont="1"/>
        <request index="19" response="0001100000000000000000" foes="0001100000001001000101" cont="1"/>
        <request index="20" response="0000000000000000000000" foes="0001001111111001001111" cont="0"/>
        <request index="21" response="0000000000000110110000" foes="0000001101100110111111" cont="1"/>
    </junction>
    <junction id="245" type="priority" x="29.27" y="17.07" incLanes="-275_0 -275_1 -261_0 -261_1 246_0 246_1" intLanes=":245_0_0 :245_1_0 :245_2_0 :245_3_0 :245_4_0 :245_5_0 :245_6_0 :245_7_0 :245_8_0 :245_12_0 :245_10_0 :245_13_0" shape="29.05,17.91 29.65,17.85 29.65,17.64 29.66,17.55 29.69,17.46 29.72,17.38 29.76,17.30 29.82,17.23 29.88,17.16 29.96,17.10 30.04,17.05 30.13,17.00 29.88,16.46 29.66,16.54 29.55,16.57 29.44,16.59 29.33,16.60 29.22,16.60 29.11,16.60 29.01,16.58 28.90,16.56 28.79,16.52 28.68,16.48 28.44,17.03 28.62,17.13 28.70,17.19 28.77,17.26 28.84,17.33 28.89,17.41 28.94,17.50 28.98,17.59 29.01,17.69 29.04,17.80" radius="0.60">
        <request index="0"  response="000010100000" foes="000010100000" cont="0"/>
        <request index="1"  response="111110100000" foes="111110100100" cont="0"/>
        <request index="2"  response="000010100010" foes="000010100010" cont="0"/>
        <request index="3"  response="111110100000" foes="111110100000" cont="0"/>
        <request index="4"  response="000000000000" foes="101000000000" cont="0"/>
        <request index="5"  response="000000000000" foes="101001001111" cont="0"/>
        <request index="6"  response="000000100000" foes="101000100000" cont="0"/>
        <request index="7"  response="000000000000" foes="101000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000001010" cont="0"/>
        <request index="9"  response="000011110000" foes="010011111010" cont="1"/>
        <request index="10" response="001000000000" foes="001000001010" cont="0"/>
        <request index="11" response="000011110000" foes="000011111010" cont="1"/>
    </junction>
    <junction id="260" type="priority" x="31.98" y="15.82" incLanes="-450_0 -450_1 -390_0 -390_1 -388_0 -388_1 261_0 261_1" intLanes=":260_0_0 :260_1_0 :260_2_0 :260_3_0 :260_4_0 :260_5_0 :260_6_0 :260_7_0 :260_24_0 :260_25_0 :260_10_0 :260_26_0 :260_12_0 :260_13_0 :260_14_0 :260_15_0 :260_16_0 :260_17_0 :260_18_0 :260_19_0 :260_27_0 :260_28_0 :260_22_0 :260_29_0" shape="31.89,16.84 32.47,16.72 32.45,16.47 32.45,16.36 32.47,16.25 32.51,16.15 32.56,16.06 32.62,15.97 32.70,15.89 32.79,15.82 32.89,15.76 33.01,15.70 32.77,15.15 32.59,15.21 32.51,15.22 32.43,15.21 32.37,15.19 32.31,15.16 32.26,15.12 32.22,15.06 32.18,14.98 32.16,14.90 32.14,14.79 31.54,14.88 31.56,15.14 31.54,15.26 31.52,15.37 31.48,15.48 31.43,15.58 31.36,15.67 31.28,15.75 31.19,15.83 31.08,15.90 30.97,15.96 31.22,16.50 31.40,16.44 31.48,16.43 31.56,16.43 31.63,16.45 31.69,16.48 31.74,16.52 31.79,16.58 31.83,16.65 31.86,16.74" radius="0.60">
        <request index="0"  response="000000000000010010000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="111111000000110110000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="110110011011110110010000" foes="110110011011110110011000" cont="0"/>
        <request index="3"  response="000000000000010010000110" foes="000000100100010010000110" cont="0"/>
        <request index="4"  response="111111000000110110000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="110110011011110110000000" foes="110110011011110110000000" cont="0"/>
        <request index="6"  response="000000000000000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000000000000000000000" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011011000000010000000000" foes="011011110110011000110110" cont="1"/>
        <request index="9"  response="000000000000000110000000" foes="100100010010000110000000" cont="1"/>
        <request index="10" response="000000000000000000000000" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011000000000000000000" foes="011011110110000000110110" cont="1"/>
        <request index="12" response="010010000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="110110000000111111000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="110110010000110110011011" foes="110110011000110110011011" cont="0"/>
        <request index="15" response="010010000110000000000000" foes="010010000110000000100100" cont="0"/>
        <request index="16" response="110110000000111111000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="110110000000110110011011" foes="110110000000110110011011" cont="0"/>
        <request index="18" response="000000000000000000000000" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000000000000000000000" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000000000011011000000" foes="011000110110011011110110" cont="1"/>
        <request index="21" response="000110000000000000000000" foes="000110000000100100010010" cont="1"/>
        <request index="22" response="000000000000000000000000" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000000000011011000000" foes="000000110110011011110110" cont="1"/>
    </junction>
    <junction id="274" type="priority" x="29.62" y="20.62" incLanes="-459_0 -459_1 -451_0 -451_1 275_0 275_1 -465_0 -465_1" intLanes=":274_0_0 :274_22_0 :274_2_0 :274_23_0 :274_4_0 :274_5_0 :274_6_0 :274_7_0 :274_8_0 :274_9_0 :274_10_0 :274_11_0 :274_24_0 :274_25_0 :274_14_0 :274_26_0 :274_16_0 :274_17_0 :274_18_0 :274_19_0 :274_20_0 :274_21_0" shape="29.52,21.76 30.11,21.65 30.08,21.37 30.09,21.24 30.11,21.12 30.15,21.01 30.20,20.91 30.26,20.82 30.34,20.73 30.43,20.66 30.54,20.60 30.65,20.55 30.44,19.98 30.25,20.04 30.17,20.04 30.10,20.03 30.03,20.01 29.98,19.98 29.93,19.93 29.89,19.87 29.86,19.79 29.84,19.70 29.82,19.60 29.22,19.66 29.23,19.95 29.21,20.09 29.18,20.23 29.13,20.36 29.07,20.49 29.00,20.61 28.91,20.74 28.81,20.85 28.70,20.96 28.57,21.07 28.94,21.54 29.10,21.44 29.17,21.41 29.24,21.40 29.29,21.40 29.35,21.42 29.39,21.46 29.43,21.51 29.47,21.58 29.50,21.66" radius="0.60">
        <request index="0"  response="0000000000000000000000" foes="1111111001001101100000" cont="0"/>
        <request index="1"  response="0000000111110000000100" foes="1101100111111101100100" cont="1"/>
        <request index="2"  response="0000000000000000000000" foes="1111111001001101100010" cont="0"/>
        <request index="3"  response="0000000110110000000000" foes="1101100110111101100000" cont="1"/>
        <request index="4"  response="0000000100100000000000" foes="1001000100100000000000" cont="0"/>
        <request index="5"  response="0000001101100000001111" foes="1001001101100010001111" cont="0"/>
        <request index="6"  response="0110111101100100001111" foes="0110111101100110001111" cont="0"/>
        <request index="7"  response="0000000100100001100000" foes="1001000100100001100000" cont="0"/>
        <request index="8"  response="0000001101100000001111" foes="1001001101100001001111" cont="0"/>
        <request index="9"  response="0110111101100000001111" foes="0110111101100000001111" cont="0"/>
        <request index="10" response="0000000000000000000000" foes="0100100000000000001010" cont="0"/>
        <request index="11" response="0000000000000000000000" foes="1101100010001111111010" cont="0"/>
        <request index="12" response="0000000100000000000101" foes="1101100110001101100111" cont="1"/>
        <request index="13" response="0000000001100000000000" foes="0100100001100000001010" cont="1"/>
        <request index="14" response="0000000000000000000000" foes="1101100001001111111010" cont="0"/>
        <request index="15" response="0000000000000000000101" foes="1101100000001101100101" cont="1"/>
        <request index="16" response="0000000000000000000101" foes="0000000000001001000101" cont="0"/>
        <request index="17" response="0000001111110000001111" foes="0010001111111001001111" cont="0"/>
        <request index="18" response="0100001101100110111111" foes="0110001101100110111111" cont="0"/>
        <request index="19" response="0001100000000000000101" foes="0001100000001001000101" cont="0"/>
        <request index="20" response="0000001111110000001111" foes="0001001111111001001111" cont="0"/>
        <request index="21" response="0000001101100110111111" foes="0000001101100110111111" cont="0"/>
    </junction>
    <junction id="389" type="priority" x="36.29" y="13.95" incLanes="-479_0 -479_1 -503_0 -503_1 -481_0 -481_1 390_0 390_1" intLanes=":389_0_0 :389_1_0 :389_2_0 :389_3_0 :389_4_0 :389_5_0 :389_6_0 :389_22_0 :389_8_0 :389_23_0 :389_10_0 :389_11_0 :389_12_0 :389_13_0 :389_14_0 :389_15_0 :389_16_0 :389_17_0 :389_24_0 :389_25_0 :389_20_0 :389_26_0" shape="36.95,14.79 37.29,14.30 37.15,14.17 37.10,14.11 37.07,14.04 37.06,13.97 37.07,13.91 37.09,13.84 37.13,13.77 37.18,13.70 37.25,13.64 37.34,13.57 36.99,13.08 36.83,13.17 36.76,13.20 36.69,13.21 36.63,13.20 36.58,13.18 36.53,13.14 36.49,13.09 36.46,13.02 36.43,12.93 36.41,12.83 35.82,12.93 35.84,13.22 35.84,13.34 35.83,13.46 35.80,13.57 35.76,13.67 35.71,13.75 35.65,13.83 35.58,13.90 35.50,13.96 35.41,14.01 35.64,14.56 35.87,14.49 35.98,14.47 36.10,14.47 36.22,14.47 36.33,14.49 36.45,14.53 36.57,14.57 36.70,14.63 36.82,14.70" radius="0.60">
        <request index="0"  response="0000000000000101000000" foes="0000001001000101000000" cont="0"/>
        <request index="1"  response="1111110000001111000000" foes="1111111001001111001000" cont="0"/>
        <request index="2"  response="1101100110111111010000" foes="1101100110111111011000" cont="0"/>
        <request index="3"  response="0000000000000101000110" foes="0000001001000101000110" cont="0"/>
        <request index="4"  response="1111110000001111000000" foes="1111111001001111000100" cont="0"/>
        <request index="5"  response="1101100110111111000000" foes="1101100110111111000000" cont="0"/>
        <request index="6"  response="0000000000000000000000" foes="1001001101100000111111" cont="0"/>
        <request index="7"  response="0110110000000100000000" foes="0110111101100100110110" cont="1"/>
        <request index="8"  response="0000000000000000000000" foes="1001001101100010111111" cont="0"/>
        <request index="9"  response="0110110000000000000000" foes="0110111101100000110110" cont="1"/>
        <request index="10" response="0100100000000000000000" foes="0100100000000000100100" cont="0"/>
        <request index="11" response="1101100000001111000000" foes="1101100010001111100100" cont="0"/>
        <request index="12" response="1101100100001111011011" foes="1101100110001111011011" cont="0"/>
        <request index="13" response="0100100001100000000000" foes="0100100001100000100100" cont="0"/>
        <request index="14" response="1101100001001111000000" foes="1101100001001111100100" cont="0"/>
        <request index="15" response="1101100000001111011011" foes="1101100000001111011011" cont="0"/>
        <request index="16" response="0000000000000000000000" foes="0000000000001010010010" cont="0"/>
        <request index="17" response="0000000000000000000000" foes="0010001111111010110110" cont="0"/>
        <request index="18" response="0100000000000101000000" foes="0110001101100101110110" cont="1"/>
        <request index="19" response="0001100000000000000000" foes="0001100000001010010010" cont="1"/>
        <request index="20" response="0000000000000000000000" foes="0001001111111010110110" cont="0"/>
        <request index="21" response="0000000000000101000000" foes="0000001101100101110110" cont="1"/>
    </junction>
    <junction id="449" type="priority" x="32.73" y="19.43" incLanes="450_0 450_1 451_0 451_1" intLanes=":449_0_0 :449_0_1" shape="32.97,19.12 32.38,19.24 32.60,19.80 32.75,19.72 32.82,19.68 32.87,19.63 32.91,19.57 32.95,19.51 32.97,19.44 32.99,19.37 32.99,19.29 32.99,19.21" radius="0.60">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="458" type="dead_end" x="30.12" y="23.44" incLanes="459_0 459_1" intLanes="" shape="30.12,23.44 30.42,23.39 30.12,23.44"/>
    <junction id="46" type="priority" x="24.38" y="19.61" incLanes="-476_0 -476_1 47_0 47_1" intLanes=":46_0_0 :46_0_1 :46_2_0 :46_2_1" shape="24.19,19.85 24.65,19.46 24.08,19.65 24.11,19.74 24.12,19.77 24.16,19.81" radius="0.60">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="464" type="priority" x="27.03" y="22.68" incLanes="465_0 465_1 476_0 476_1 -513_0 -513_1" intLanes=":464_0_0 :464_10_0 :464_2_0 :464_11_0 :464_4_0 :464_5_0 :464_6_0 :464_7_0 :464_8_0 :464_8_1" shape="27.91,22.36 27.54,21.89 27.37,22.00 27.28,22.02 27.19,22.04 27.10,22.03 27.01,22.01 26.92,21.97 26.83,21.92 26.74,21.85 26.65,21.77 26.55,21.67 26.10,22.06 26.21,22.22 26.24,22.29 26.26,22.35 26.25,22.41 26.24,22.47 26.20,22.52 26.16,22.56 26.09,22.60 26.01,22.64 25.91,22.67 26.07,23.25 26.52,23.13 26.70,23.08 26.86,23.03 26.99,22.97 27.12,22.91 27.25,22.84 27.39,22.76 27.54,22.65 27.71,22.52" radius="0.60">
        <request index="0" response="0000000000" foes="0010100000" cont="0"/>
        <request index="1" response="1100000100" foes="1110100100" cont="1"/>
        <request index="2" response="0000000000" foes="0010100010" cont="0"/>
        <request index="3" response="1100000000" foes="1110100000" cont="1"/>
        <request index="4" response="1100000000" foes="1100000000" cont="0"/>
        <request index="5" response="1100001111" foes="1101001111" cont="0"/>
        <request index="6" response="1100100000" foes="1100100000" cont="0"/>
        <request index="7" response="1100001111" foes="1100001111" cont="0"/>
        <request index="8" response="0000000000" foes="0011111010" cont="0"/>
        <request index="9" response="0000000000" foes="0011111010" cont="0"/>
    </junction>
    <junction id="478" type="dead_end" x="38.98" y="15.87" incLanes="479_0 479_1" intLanes="" shape="38.98,15.87 39.15,15.63 38.98,15.87"/>
    <junction id="480" type="dead_end" x="35.61" y="9.88" incLanes="481_0 481_1" intLanes="" shape="35.61,9.88 35.31,9.93 35.61,9.88"/>
    <junction id="50" type="dead_end" x="20.73" y="10.34" incLanes="51_0 51_1" intLanes="" shape="20.73,10.34 20.45,10.46 20.73,10.34"/>
    <junction id="502" type="priority" x="39.06" y="11.97" incLanes="-628_0 -628_1 503_0 503_1" intLanes=":502_0_0 :502_0_1 :502_2_0 :502_2_1" shape="39.34,12.15 39.00,11.65 38.78,11.80 39.13,12.29" radius="0.60">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="512" type="dead_end" x="24.29" y="23.42" incLanes="513_0 513_1" intLanes="" shape="24.29,23.42 24.37,23.71 24.29,23.42"/>
    <junction id="52" type="priority" x="17.93" y="15.37" incLanes="76_0 76_1 53_0 53_1 -80_0 -80_1" intLanes=":52_0_0 :52_12_0 :52_2_0 :52_13_0 :52_4_0 :52_5_0 :52_6_0 :52_7_0 :52_8_0 :52_9_0 :52_14_0 :52_11_0" shape="18.50,16.26 18.89,15.80 18.76,15.66 18.72,15.59 18.69,15.53 18.68,15.46 18.68,15.40 18.70,15.34 18.74,15.27 18.79,15.21 18.86,15.15 18.95,15.10 18.63,14.59 18.40,14.71 18.28,14.75 18.17,14.78 18.07,14.79 17.97,14.80 17.87,14.79 17.77,14.76 17.68,14.72 17.59,14.67 17.51,14.61 17.11,15.06" radius="0.60">
        <request index="0"  response="000000000000" foes="000010100000" cont="0"/>
        <request index="1"  response="111100000100" foes="111110100100" cont="1"/>
        <request index="2"  response="000000000000" foes="000010100010" cont="0"/>
        <request index="3"  response="111100000000" foes="111110100000" cont="1"/>
        <request index="4"  response="101000000000" foes="101000000000" cont="0"/>
        <request index="5"  response="101000001111" foes="101001001111" cont="0"/>
        <request index="6"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="7"  response="101000001111" foes="101000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000001010" cont="0"/>
        <request index="9"  response="000000000000" foes="010011111010" cont="0"/>
        <request index="10" response="001000000000" foes="001000001010" cont="1"/>
        <request index="11" response="000000000000" foes="000011111010" cont="0"/>
    </junction>
    <junction id="541" type="priority" x="11.00" y="3.68" incLanes="-601_0 -601_1 -605_0 -605_1 -599_0 -599_1 542_0 542_1" intLanes=":541_0_0 :541_1_0 :541_2_0 :541_3_0 :541_4_0 :541_5_0 :541_6_0 :541_7_0 :541_22_0 :541_23_0 :541_10_0 :541_24_0 :541_12_0 :541_13_0 :541_14_0 :541_15_0 :541_16_0 :541_17_0 :541_18_0 :541_25_0 :541_20_0 :541_26_0" shape="11.89,4.14 12.00,3.55 11.76,3.49 11.66,3.45 11.58,3.40 11.50,3.34 11.44,3.28 11.38,3.20 11.34,3.12 11.31,3.03 11.29,2.93 11.28,2.83 10.68,2.84 10.66,3.06 10.63,3.15 10.59,3.25 10.54,3.33 10.47,3.41 10.39,3.49 10.29,3.55 10.19,3.62 10.07,3.67 9.94,3.72 10.13,4.29 10.32,4.25 10.40,4.24 10.47,4.26 10.53,4.28 10.58,4.32 10.62,4.37 10.66,4.43 10.68,4.51 10.69,4.60 10.70,4.70 11.30,4.70 11.32,4.48 11.34,4.40 11.38,4.32 11.42,4.26 11.47,4.21 11.54,4.17 11.61,4.14 11.69,4.13 11.79,4.13" radius="0.60">
        <request index="0"  response="0000000000010010000000" foes="0000100100010010000000" cont="0"/>
        <request index="1"  response="1111000000110110000000" foes="1111100100110110001000" cont="0"/>
        <request index="2"  response="1111011011110110010000" foes="1111011011110110011000" cont="0"/>
        <request index="3"  response="0000000000010010000110" foes="0000100100010010000110" cont="0"/>
        <request index="4"  response="1111000000110110000000" foes="1111100100110110000100" cont="0"/>
        <request index="5"  response="1111011011110110000000" foes="1111011011110110000000" cont="0"/>
        <request index="6"  response="0000000000000000000000" foes="1010010010000000000000" cont="0"/>
        <request index="7"  response="0000000000000000000000" foes="1010110110001000111111" cont="0"/>
        <request index="8"  response="0101000000010000000000" foes="0101110110011000110110" cont="1"/>
        <request index="9"  response="0000000000000110000000" foes="1010010010000110000000" cont="1"/>
        <request index="10" response="0000000000000000000000" foes="1010110110000100111111" cont="0"/>
        <request index="11" response="0101000000000000000000" foes="0101110110000000110110" cont="1"/>
        <request index="12" response="0101000000000000000000" foes="0101000000000000100100" cont="0"/>
        <request index="13" response="1111000000111111000000" foes="1111001000111111100100" cont="0"/>
        <request index="14" response="1111010000110110011011" foes="1111011000110110011011" cont="0"/>
        <request index="15" response="0101000110000000000000" foes="0101000110000000100100" cont="0"/>
        <request index="16" response="1111000000111111000000" foes="1111000100111111100100" cont="0"/>
        <request index="17" response="1111000000110110011011" foes="1111000000110110011011" cont="0"/>
        <request index="18" response="0000000000000000000000" foes="0000111111100100110110" cont="0"/>
        <request index="19" response="0100000000011011000000" foes="0100110110011011110110" cont="1"/>
        <request index="20" response="0000000000000000000000" foes="0010111111100100110110" cont="0"/>
        <request index="21" response="0000000000011011000000" foes="0000110110011011110110" cont="1"/>
    </junction>
    <junction id="546" type="dead_end" x="3.12" y="9.57" incLanes="547_0 547_1 -608_0 -608_1" intLanes="" shape="3.30,9.84 3.17,9.25 2.87,9.77 2.95,9.82 2.99,9.84 3.03,9.85 3.06,9.86 3.09,9.86 3.12,9.87 3.16,9.86 3.20,9.86" radius="0.60"/>
    <junction id="548" type="priority" x="8.10" y="4.66" incLanes="599_0 599_1 -619_0 -619_1 549_0 549_1" intLanes=":548_0_0 :548_1_0 :548_2_0 :548_3_0 :548_4_0 :548_5_0 :548_12_0 :548_7_0 :548_8_0 :548_13_0 :548_10_0 :548_14_0" shape="9.09,4.64 8.90,4.07 8.70,4.12 8.62,4.12 8.54,4.11 8.47,4.09 8.41,4.05 8.36,4.00 8.31,3.94 8.27,3.87 8.24,3.78 8.21,3.68 7.62,3.80 7.69,4.13 7.72,4.27 7.73,4.39 7.74,4.50 7.74,4.60 7.73,4.71 7.71,4.83 7.68,4.96 7.64,5.11 7.59,5.29 8.16,5.47 8.26,5.20 8.31,5.09 8.37,5.01 8.44,4.94 8.51,4.88 8.60,4.83 8.69,4.78 8.81,4.74" radius="0.60">
        <request index="0"  response="000010100000" foes="000010100000" cont="0"/>
        <request index="1"  response="111110100000" foes="111110100100" cont="0"/>
        <request index="2"  response="000010100010" foes="000010100010" cont="0"/>
        <request index="3"  response="111110100000" foes="111110100000" cont="0"/>
        <request index="4"  response="000000000000" foes="101000000000" cont="0"/>
        <request index="5"  response="000000000000" foes="101001001111" cont="0"/>
        <request index="6"  response="000000100000" foes="101000100000" cont="1"/>
        <request index="7"  response="000000000000" foes="101000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000001010" cont="0"/>
        <request index="9"  response="010011110000" foes="010011111010" cont="1"/>
        <request index="10" response="000000000000" foes="001000001010" cont="0"/>
        <request index="11" response="000011110000" foes="000011111010" cont="1"/>
    </junction>
    <junction id="582" type="dead_end" x="6.01" y="13.32" incLanes="583_0 583_1" intLanes="" shape="6.01,13.32 6.31,13.37 6.01,13.32"/>
    <junction id="600" type="priority" x="14.35" y="4.28" incLanes="-638_0 -638_1 -642_0 -642_1 -644_0 -644_1 601_0 601_1" intLanes=":600_0_0 :600_1_0 :600_2_0 :600_3_0 :600_4_0 :600_5_0 :600_6_0 :600_7_0 :600_24_0 :600_25_0 :600_10_0 :600_26_0 :600_12_0 :600_13_0 :600_14_0 :600_15_0 :600_16_0 :600_17_0 :600_18_0 :600_19_0 :600_27_0 :600_28_0 :600_22_0 :600_29_0" shape="14.39,5.32 14.96,5.12 14.91,4.93 14.91,4.85 14.92,4.78 14.94,4.71 14.98,4.66 15.03,4.61 15.09,4.58 15.17,4.55 15.26,4.53 15.36,4.52 15.32,3.92 15.10,3.91 15.00,3.89 14.91,3.86 14.84,3.81 14.78,3.76 14.72,3.69 14.68,3.61 14.65,3.52 14.63,3.42 14.62,3.30 14.02,3.32 14.01,3.51 13.99,3.59 13.95,3.66 13.91,3.72 13.86,3.76 13.80,3.80 13.73,3.82 13.64,3.83 13.55,3.83 13.45,3.81 13.34,4.40 13.61,4.48 13.73,4.53 13.84,4.59 13.95,4.66 14.04,4.75 14.13,4.84 14.21,4.94 14.28,5.06 14.34,5.18" radius="0.60">
        <request index="0"  response="000000000000010010000000" foes="000000100100010010000000" cont="0"/>
        <request index="1"  response="111111000000110110000000" foes="111111100100110110001000" cont="0"/>
        <request index="2"  response="110110011011110110010000" foes="110110011011110110011000" cont="0"/>
        <request index="3"  response="000000000000010010000110" foes="000000100100010010000110" cont="0"/>
        <request index="4"  response="111111000000110110000000" foes="111111100100110110000100" cont="0"/>
        <request index="5"  response="110110011011110110000000" foes="110110011011110110000000" cont="0"/>
        <request index="6"  response="000000000000000000000000" foes="100100010010000000000000" cont="0"/>
        <request index="7"  response="000000000000000000000000" foes="100100110110001000111111" cont="0"/>
        <request index="8"  response="011111000000010000000000" foes="011111110110011000110110" cont="1"/>
        <request index="9"  response="000000000000000110000000" foes="100100010010000110000000" cont="1"/>
        <request index="10" response="000000000000000000000000" foes="100100110110000100111111" cont="0"/>
        <request index="11" response="011011000000000000000000" foes="011011110110000000110110" cont="1"/>
        <request index="12" response="010010000000000000000000" foes="010010000000000000100100" cont="0"/>
        <request index="13" response="110110000000111111000000" foes="110110001000111111100100" cont="0"/>
        <request index="14" response="110110010000110110011011" foes="110110011000110110011011" cont="0"/>
        <request index="15" response="010010000110000000000000" foes="010010000110000000100100" cont="0"/>
        <request index="16" response="110110000000111111000000" foes="110110000100111111100100" cont="0"/>
        <request index="17" response="110110000000110110011011" foes="110110000000110110011011" cont="0"/>
        <request index="18" response="000000000000000000000000" foes="000000000000100100010010" cont="0"/>
        <request index="19" response="000000000000000000000000" foes="001000111111100100110110" cont="0"/>
        <request index="20" response="010000000000011011000000" foes="011000110110011111110110" cont="1"/>
        <request index="21" response="000110000000000000000000" foes="000110000000100100010010" cont="1"/>
        <request index="22" response="000000000000000000000000" foes="000100111111100100110110" cont="0"/>
        <request index="23" response="000000000000011011000000" foes="000000110110011011110110" cont="1"/>
    </junction>
    <junction id="604" type="dead_end" x="10.93" y="0.22" incLanes="605_0 605_1" intLanes="" shape="10.93,0.22 10.63,0.23 10.93,0.22"/>
    <junction id="607" type="dead_end" x="0.00" y="7.72" incLanes="608_0 608_1" intLanes="" shape="0.00,7.72 -0.15,7.98 0.00,7.72"/>
    <junction id="618" type="dead_end" x="7.55" y="1.90" incLanes="619_0 619_1" intLanes="" shape="7.55,1.90 7.26,1.96 7.55,1.90"/>
    <junction id="627" type="dead_end" x="42.74" y="9.49" incLanes="628_0 628_1" intLanes="" shape="42.74,9.49 42.57,9.24 42.74,9.49"/>
    <junction id="641" type="dead_end" x="18.23" y="4.03" incLanes="642_0 642_1" intLanes="" shape="18.23,4.03 18.21,3.73 18.23,4.03"/>
    <junction id="643" type="dead_end" x="14.22" y="0.00" incLanes="644_0 644_1" intLanes="" shape="14.22,0.00 13.92,0.01 14.22,0.00"/>
    <junction id="72" type="dead_end" x="24.41" y="11.36" incLanes="-84_0 -84_1 73_0 73_1" intLanes="" shape="24.39,11.72 24.75,11.24 24.63,11.17 24.57,11.14 24.51,11.13 24.45,11.11 24.39,11.11 24.33,11.12 24.27,11.13 24.20,11.15 24.14,11.18" radius="0.60"/>
    <junction id="79" type="priority" x="14.96" y="12.79" incLanes="80_0 80_1 -92_0 -92_1 -100_0 -100_1" intLanes=":79_0_0 :79_12_0 :79_2_0 :79_13_0 :79_4_0 :79_5_0 :79_6_0 :79_7_0 :79_8_0 :79_9_0 :79_14_0 :79_11_0" shape="15.33,13.51 15.73,13.06 15.52,12.86 15.45,12.77 15.39,12.68 15.35,12.59 15.33,12.50 15.32,12.40 15.32,12.29 15.32,12.17 15.35,11.87 14.76,11.81 14.72,12.01 14.68,12.08 14.64,12.15 14.59,12.20 14.54,12.24 14.47,12.27 14.39,12.29 14.31,12.29 14.22,12.28 14.12,12.26 13.96,12.84 14.31,12.93 14.44,12.96 14.56,13.00 14.66,13.04 14.76,13.08 14.85,13.14 14.95,13.20 15.06,13.29 15.19,13.39" radius="0.60">
        <request index="0"  response="000000000000" foes="000010100000" cont="0"/>
        <request index="1"  response="111100000100" foes="111110100100" cont="1"/>
        <request index="2"  response="000000000000" foes="000010100010" cont="0"/>
        <request index="3"  response="111100000000" foes="111110100000" cont="1"/>
        <request index="4"  response="101000000000" foes="101000000000" cont="0"/>
        <request index="5"  response="101000001111" foes="101001001111" cont="0"/>
        <request index="6"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="7"  response="101000001111" foes="101000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000001010" cont="0"/>
        <request index="9"  response="000000000000" foes="010011111010" cont="0"/>
        <request index="10" response="001000000000" foes="001000001010" cont="1"/>
        <request index="11" response="000000000000" foes="000011111010" cont="0"/>
    </junction>
    <junction id="83" type="priority" x="26.87" y="13.20" incLanes="-122_0 -122_1 -200_0 -200_1 84_0 84_1 87_0 87_1" intLanes=":83_0_0 :83_1_0 :83_2_0 :83_3_0 :83_4_0 :83_5_0 :83_6_0 :83_20_0 :83_8_0 :83_21_0 :83_10_0 :83_11_0 :83_12_0 :83_13_0 :83_14_0 :83_15_0 :83_22_0 :83_23_0 :83_18_0 :83_24_0" shape="27.97,13.26 27.84,12.67 27.65,12.70 27.57,12.69 27.51,12.67 27.46,12.64 27.41,12.60 27.38,12.55 27.36,12.48 27.36,12.40 27.36,12.31 27.38,12.21 26.79,12.09 26.73,12.27 26.70,12.34 26.66,12.39 26.61,12.43 26.55,12.45 26.49,12.45 26.42,12.44 26.35,12.42 26.27,12.37 26.19,12.32 25.83,12.80 26.10,13.00 26.20,13.08 26.29,13.17 26.37,13.25 26.43,13.34 26.47,13.44 26.50,13.55 26.52,13.68 26.52,13.83 26.52,14.00 27.11,14.04 27.16,13.84 27.19,13.75 27.25,13.66 27.31,13.58 27.39,13.51 27.48,13.45 27.58,13.39 27.70,13.34 27.83,13.30" radius="0.60">
        <request index="0"  response="00000000000101000000" foes="00000010100101000000" cont="0"/>
        <request index="1"  response="11111100001111000000" foes="11111110101111001000" cont="0"/>
        <request index="2"  response="11011001011111010000" foes="11011001011111011000" cont="0"/>
        <request index="3"  response="00000000000101000110" foes="00000010100101000110" cont="0"/>
        <request index="4"  response="11111100001111000000" foes="11111110101111000100" cont="0"/>
        <request index="5"  response="11011001011111000000" foes="11011001011111000000" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10010011110000111111" cont="0"/>
        <request index="7"  response="01101100000100000000" foes="01101111110100110110" cont="1"/>
        <request index="8"  response="00000000000000000000" foes="10010011110010111111" cont="0"/>
        <request index="9"  response="01101100000000000000" foes="01101111110000110110" cont="1"/>
        <request index="10" response="11011000001111000000" foes="11011000001111100100" cont="0"/>
        <request index="11" response="11011001001111011011" foes="11011001001111011011" cont="0"/>
        <request index="12" response="11011000101111000000" foes="11011000101111100100" cont="0"/>
        <request index="13" response="11011000001111011011" foes="11011000001111011011" cont="0"/>
        <request index="14" response="00000000000000000000" foes="00000000001010010010" cont="0"/>
        <request index="15" response="00000000000000000000" foes="00100011111010110110" cont="0"/>
        <request index="16" response="01000000000101000000" foes="01100011110101110110" cont="1"/>
        <request index="17" response="00011000000000000000" foes="00011000001010010010" cont="1"/>
        <request index="18" response="00000000000000000000" foes="00010011111010110110" cont="0"/>
        <request index="19" response="00000000000101000000" foes="00000011110101110110" cont="1"/>
    </junction>
    <junction id="91" type="priority" x="15.22" y="10.17" incLanes="-209_0 -209_1 -227_0 -227_1 -217_0 -217_1 92_0 92_1" intLanes=":91_0_0 :91_1_0 :91_2_0 :91_3_0 :91_4_0 :91_5_0 :91_6_0 :91_7_0 :91_22_0 :91_23_0 :91_10_0 :91_24_0 :91_12_0 :91_13_0 :91_14_0 :91_15_0 :91_16_0 :91_17_0 :91_25_0 :91_26_0 :91_20_0 :91_27_0" shape="16.25,10.26 16.13,9.67 15.94,9.69 15.86,9.68 15.79,9.66 15.73,9.62 15.68,9.57 15.64,9.50 15.61,9.42 15.59,9.33 15.58,9.23 15.58,9.11 14.98,9.08 14.96,9.26 14.93,9.34 14.89,9.39 14.85,9.44 14.80,9.46 14.74,9.48 14.67,9.47 14.60,9.46 14.52,9.43 14.43,9.38 14.13,9.90 14.40,10.06 14.51,10.13 14.61,10.20 14.68,10.27 14.75,10.35 14.79,10.44 14.83,10.54 14.85,10.66 14.85,10.80 14.84,10.96 15.44,11.02 15.48,10.81 15.52,10.72 15.57,10.64 15.64,10.56 15.71,10.50 15.79,10.43 15.89,10.38 16.00,10.33 16.12,10.29" radius="0.60">
        <request index="0"  response="0000000000010010000000" foes="0000001010010010000000" cont="0"/>
        <request index="1"  response="1111110000110110000000" foes="1111111010110110001000" cont="0"/>
        <request index="2"  response="1101100101110110010000" foes="1101100101110110011000" cont="0"/>
        <request index="3"  response="0000000000010010000110" foes="0000001010010010000110" cont="0"/>
        <request index="4"  response="1111110000110110000000" foes="1111111010110110000100" cont="0"/>
        <request index="5"  response="1101100101110110000000" foes="1101100101110110000000" cont="0"/>
        <request index="6"  response="0000000000000000000000" foes="1001000101000000000000" cont="0"/>
        <request index="7"  response="0000000000000000000000" foes="1001001111001000111111" cont="0"/>
        <request index="8"  response="0110110000010000000000" foes="0110111111011000110110" cont="1"/>
        <request index="9"  response="0000000000000110000000" foes="1001000101000110000000" cont="1"/>
        <request index="10" response="0000000000000000000000" foes="1001001111000100111111" cont="0"/>
        <request index="11" response="0110110000000000000000" foes="0110111111000000110110" cont="1"/>
        <request index="12" response="1101100000111111000000" foes="1101100000111111100100" cont="0"/>
        <request index="13" response="1101100100110110011011" foes="1101100100110110011011" cont="0"/>
        <request index="14" response="1101100000111111000000" foes="1101100010111111100100" cont="0"/>
        <request index="15" response="1101100000110110011011" foes="1101100000110110011011" cont="0"/>
        <request index="16" response="0000000000000000000000" foes="0000000000100100010010" cont="0"/>
        <request index="17" response="0000000000000000000000" foes="0010001111100100110110" cont="0"/>
        <request index="18" response="0100000000011011000000" foes="0110001111011011110110" cont="1"/>
        <request index="19" response="0001100000000000000000" foes="0001100000100100010010" cont="1"/>
        <request index="20" response="0000000000000000000000" foes="0001001111100100110110" cont="0"/>
        <request index="21" response="0000000000011011000000" foes="0000001111011011110110" cont="1"/>
    </junction>
    <junction id="99" type="priority" x="10.36" y="11.58" incLanes="100_0 100_1 -228_0 -228_1 -232_0 -232_1" intLanes=":99_0_0 :99_10_0 :99_2_0 :99_11_0 :99_4_0 :99_5_0 :99_6_0 :99_7_0 :99_8_0 :99_8_1" shape="11.13,12.09 11.28,11.51 11.09,11.43 11.02,11.38 10.95,11.31 10.90,11.23 10.86,11.15 10.83,11.05 10.82,10.94 10.81,10.81 10.82,10.68 10.84,10.54 10.25,10.44 10.20,10.62 10.16,10.69 10.13,10.74 10.08,10.78 10.03,10.80 9.97,10.80 9.91,10.79 9.84,10.76 9.76,10.72 9.68,10.66 9.30,11.13 9.68,11.43 9.83,11.54 9.96,11.63 10.08,11.72 10.21,11.79 10.34,11.85 10.50,11.91 10.67,11.96 10.88,12.03" radius="0.60">
        <request index="0" response="0000000000" foes="0010100000" cont="0"/>
        <request index="1" response="1100000100" foes="1110100100" cont="1"/>
        <request index="2" response="0000000000" foes="0010100010" cont="0"/>
        <request index="3" response="1100000000" foes="1110100000" cont="1"/>
        <request index="4" response="1100000000" foes="1100000000" cont="0"/>
        <request index="5" response="1100001111" foes="1101001111" cont="0"/>
        <request index="6" response="1100100000" foes="1100100000" cont="0"/>
        <request index="7" response="1100001111" foes="1100001111" cont="0"/>
        <request index="8" response="0000000000" foes="0011111010" cont="0"/>
        <request index="9" response="0000000000" foes="0011111010" cont="0"/>
    </junction>

    <junction id=":1_22_0" type="internal" x="23.17" y="16.34" incLanes=":1_2_0 -17_0 -17_1" intLanes=":1_4_0 :1_6_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0 :1_11_0 :1_13_0 :1_14_0 :1_17_0 :1_18_0 :1_20_0 :1_21_0"/>
    <junction id=":1_23_0" type="internal" x="23.16" y="16.58" incLanes=":1_3_0 -47_0" intLanes=":1_1_0 :1_2_0 :1_6_0 :1_8_0 :1_12_0 :1_15_0"/>
    <junction id=":1_24_0" type="internal" x="23.32" y="16.40" incLanes=":1_5_0 -17_0 -17_1" intLanes=":1_6_0 :1_7_0 :1_8_0 :1_9_0 :1_10_0 :1_11_0 :1_13_0 :1_14_0 :1_17_0 :1_18_0 :1_20_0 :1_21_0"/>
    <junction id=":1_25_0" type="internal" x="23.14" y="15.74" incLanes=":1_12_0 -47_0 -47_1" intLanes=":1_0_0 :1_1_0 :1_3_0 :1_4_0 :1_6_0 :1_7_0 :1_8_0 :1_9_0 :1_14_0 :1_17_0 :1_18_0 :1_20_0 :1_21_0"/>
    <junction id=":1_26_0" type="internal" x="22.98" y="15.73" incLanes=":1_15_0 -47_0 -47_1" intLanes=":1_0_0 :1_1_0 :1_3_0 :1_4_0 :1_6_0 :1_7_0 :1_8_0 :1_9_0 :1_17_0 :1_18_0 :1_20_0 :1_21_0"/>
    <junction id=":16_24_0" type="internal" x="21.87" y="13.28" incLanes=":16_2_0 -51_0 -51_1" intLanes=":16_4_0 :16_7_0 :16_8_0 :16_10_0 :16_11_0 :16_12_0 :16_13_0 :16_15_0 :16_16_0 :16_19_0 :16_20_0 :16_22_0 :16_23_0"/>
    <junction id=":16_25_0" type="internal" x="21.88" y="13.48" incLanes=":16_3_0 17_0" intLanes=":16_1_0 :16_2_0 :16_7_0 :16_10_0 :16_14_0 :16_17_0"/>
    <junction id=":16_26_0" type="internal" x="22.02" y="13.29" incLanes=":16_5_0 -51_0 -51_1" intLanes=":16_7_0 :16_8_0 :16_10_0 :16_11_0 :16_12_0 :16_13_0 :16_15_0 :16_16_0 :16_19_0 :16_20_0 :16_22_0 :16_23_0"/>
    <junction id=":16_27_0" type="internal" x="21.82" y="12.66" incLanes=":16_14_0 17_0 17_1" intLanes=":16_0_0 :16_1_0 :16_3_0 :16_4_0 :16_7_0 :16_8_0 :16_10_0 :16_11_0 :16_16_0 :16_19_0 :16_20_0 :16_22_0 :16_23_0"/>
    <junction id=":16_28_0" type="internal" x="21.81" y="12.45" incLanes=":16_15_0 -51_0" intLanes=":16_2_0 :16_5_0 :16_13_0 :16_14_0 :16_19_0 :16_22_0"/>
    <junction id=":16_29_0" type="internal" x="21.66" y="12.64" incLanes=":16_17_0 17_0 17_1" intLanes=":16_0_0 :16_1_0 :16_3_0 :16_4_0 :16_7_0 :16_8_0 :16_10_0 :16_11_0 :16_19_0 :16_20_0 :16_22_0 :16_23_0"/>
    <junction id=":2_12_0" type="internal" x="26.85" y="16.12" incLanes=":2_1_0 3_0 3_1" intLanes=":2_2_0 :2_5_0 :2_7_0 :2_8_0 :2_9_0 :2_10_0 :2_11_0"/>
    <junction id=":2_13_0" type="internal" x="26.97" y="16.02" incLanes=":2_3_0 3_0 3_1" intLanes=":2_5_0 :2_7_0 :2_8_0 :2_9_0 :2_10_0 :2_11_0"/>
    <junction id=":2_14_0" type="internal" x="26.27" y="15.76" incLanes=":2_10_0 3_0" intLanes=":2_1_0 :2_3_0 :2_9_0"/>
    <junction id=":216_12_0" type="internal" x="11.21" y="7.72" incLanes=":216_6_0 -542_0" intLanes=":216_5_0 :216_9_0 :216_11_0"/>
    <junction id=":216_13_0" type="internal" x="10.85" y="8.11" incLanes=":216_9_0 -542_0 -542_1" intLanes=":216_1_0 :216_3_0 :216_4_0 :216_5_0 :216_6_0 :216_7_0 :216_10_0"/>
    <junction id=":216_14_0" type="internal" x="10.96" y="8.24" incLanes=":216_11_0 -542_0 -542_1" intLanes=":216_1_0 :216_3_0 :216_4_0 :216_5_0 :216_6_0 :216_7_0"/>
    <junction id=":231_22_0" type="internal" x="6.97" y="8.59" incLanes=":231_6_0 -583_0 -583_1" intLanes=":231_0_0 :231_1_0 :231_2_0 :231_3_0 :231_8_0 :231_11_0 :231_12_0 :231_14_0 :231_15_0 :231_16_0 :231_17_0 :231_19_0 :231_20_0"/>
    <junction id=":231_23_0" type="internal" x="7.08" y="8.50" incLanes=":231_7_0 -549_0" intLanes=":231_5_0 :231_6_0 :231_11_0 :231_14_0 :231_18_0 :231_21_0"/>
    <junction id=":231_24_0" type="internal" x="6.85" y="8.50" incLanes=":231_9_0 -583_0 -583_1" intLanes=":231_0_0 :231_1_0 :231_2_0 :231_3_0 :231_11_0 :231_12_0 :231_14_0 :231_15_0 :231_16_0 :231_17_0 :231_19_0 :231_20_0"/>
    <junction id=":231_25_0" type="internal" x="6.66" y="9.11" incLanes=":231_18_0 -549_0 -549_1" intLanes=":231_0_0 :231_1_0 :231_2_0 :231_3_0 :231_4_0 :231_5_0 :231_7_0 :231_8_0 :231_11_0 :231_12_0 :231_14_0 :231_15_0 :231_20_0"/>
    <junction id=":231_26_0" type="internal" x="6.53" y="9.32" incLanes=":231_19_0 -583_0" intLanes=":231_0_0 :231_2_0 :231_6_0 :231_9_0 :231_17_0 :231_18_0"/>
    <junction id=":231_27_0" type="internal" x="6.76" y="9.26" incLanes=":231_21_0 -549_0 -549_1" intLanes=":231_0_0 :231_1_0 :231_2_0 :231_3_0 :231_4_0 :231_5_0 :231_7_0 :231_8_0 :231_11_0 :231_12_0 :231_14_0 :231_15_0"/>
    <junction id=":245_12_0" type="internal" x="29.12" y="16.86" incLanes=":245_9_0 -261_0 -261_1" intLanes=":245_1_0 :245_3_0 :245_4_0 :245_5_0 :245_6_0 :245_7_0"/>
    <junction id=":245_13_0" type="internal" x="29.02" y="16.97" incLanes=":245_11_0 -261_0 -261_1" intLanes=":245_1_0 :245_3_0 :245_4_0 :245_5_0 :245_6_0 :245_7_0"/>
    <junction id=":260_24_0" type="internal" x="32.30" y="15.77" incLanes=":260_8_0 261_0 261_1" intLanes=":260_1_0 :260_2_0 :260_4_0 :260_5_0 :260_10_0 :260_13_0 :260_14_0 :260_16_0 :260_17_0 :260_18_0 :260_19_0 :260_21_0 :260_22_0"/>
    <junction id=":260_25_0" type="internal" x="32.37" y="15.93" incLanes=":260_9_0 -390_0" intLanes=":260_7_0 :260_8_0 :260_13_0 :260_16_0 :260_20_0 :260_23_0"/>
    <junction id=":260_26_0" type="internal" x="32.35" y="15.61" incLanes=":260_11_0 261_0 261_1" intLanes=":260_1_0 :260_2_0 :260_4_0 :260_5_0 :260_13_0 :260_14_0 :260_16_0 :260_17_0 :260_18_0 :260_19_0 :260_21_0 :260_22_0"/>
    <junction id=":260_27_0" type="internal" x="31.66" y="15.87" incLanes=":260_20_0 -390_0 -390_1" intLanes=":260_1_0 :260_2_0 :260_4_0 :260_5_0 :260_6_0 :260_7_0 :260_9_0 :260_10_0 :260_13_0 :260_14_0 :260_16_0 :260_17_0 :260_22_0"/>
    <junction id=":260_28_0" type="internal" x="31.51" y="15.84" incLanes=":260_21_0 261_0" intLanes=":260_1_0 :260_4_0 :260_8_0 :260_11_0 :260_19_0 :260_20_0"/>
    <junction id=":260_29_0" type="internal" x="31.63" y="16.03" incLanes=":260_23_0 -390_0 -390_1" intLanes=":260_1_0 :260_2_0 :260_4_0 :260_5_0 :260_6_0 :260_7_0 :260_9_0 :260_10_0 :260_13_0 :260_14_0 :260_16_0 :260_17_0"/>
    <junction id=":274_22_0" type="internal" x="29.59" y="20.99" incLanes=":274_1_0 275_0 275_1" intLanes=":274_2_0 :274_5_0 :274_6_0 :274_8_0 :274_9_0 :274_10_0 :274_11_0 :274_13_0 :274_14_0 :274_17_0 :274_18_0 :274_20_0 :274_21_0"/>
    <junction id=":274_23_0" type="internal" x="29.79" y="20.85" incLanes=":274_3_0 275_0 275_1" intLanes=":274_5_0 :274_6_0 :274_8_0 :274_9_0 :274_10_0 :274_11_0 :274_13_0 :274_14_0 :274_17_0 :274_18_0 :274_20_0 :274_21_0"/>
    <junction id=":274_24_0" type="internal" x="29.70" y="20.31" incLanes=":274_12_0 -459_0 -459_1" intLanes=":274_0_0 :274_2_0 :274_5_0 :274_6_0 :274_8_0 :274_9_0 :274_14_0 :274_17_0 :274_18_0 :274_20_0 :274_21_0"/>
    <junction id=":274_25_0" type="internal" x="29.82" y="20.18" incLanes=":274_13_0 275_0" intLanes=":274_1_0 :274_3_0 :274_11_0 :274_12_0 :274_17_0 :274_20_0"/>
    <junction id=":274_26_0" type="internal" x="29.55" y="20.28" incLanes=":274_15_0 -459_0 -459_1" intLanes=":274_0_0 :274_2_0 :274_5_0 :274_6_0 :274_8_0 :274_9_0 :274_17_0 :274_18_0 :274_20_0 :274_21_0"/>
    <junction id=":389_22_0" type="internal" x="36.62" y="13.81" incLanes=":389_7_0 390_0 390_1" intLanes=":389_1_0 :389_2_0 :389_4_0 :389_5_0 :389_8_0 :389_11_0 :389_12_0 :389_14_0 :389_15_0 :389_16_0 :389_17_0 :389_19_0 :389_20_0"/>
    <junction id=":389_23_0" type="internal" x="36.65" y="13.64" incLanes=":389_9_0 390_0 390_1" intLanes=":389_1_0 :389_2_0 :389_4_0 :389_5_0 :389_11_0 :389_12_0 :389_14_0 :389_15_0 :389_16_0 :389_17_0 :389_19_0 :389_20_0"/>
    <junction id=":389_24_0" type="internal" x="36.03" y="13.94" incLanes=":389_18_0 -503_0 -503_1" intLanes=":389_1_0 :389_2_0 :389_4_0 :389_5_0 :389_6_0 :389_8_0 :389_11_0 :389_12_0 :389_14_0 :389_15_0 :389_20_0"/>
    <junction id=":389_25_0" type="internal" x="35.87" y="13.93" incLanes=":389_19_0 390_0" intLanes=":389_1_0 :389_4_0 :389_7_0 :389_9_0 :389_17_0 :389_18_0"/>
    <junction id=":389_26_0" type="internal" x="36.04" y="14.09" incLanes=":389_21_0 -503_0 -503_1" intLanes=":389_1_0 :389_2_0 :389_4_0 :389_5_0 :389_6_0 :389_8_0 :389_11_0 :389_12_0 :389_14_0 :389_15_0"/>
    <junction id=":464_10_0" type="internal" x="27.29" y="22.58" incLanes=":464_1_0 -513_0 -513_1" intLanes=":464_2_0 :464_5_0 :464_7_0 :464_8_0 :464_8_1"/>
    <junction id=":464_11_0" type="internal" x="27.27" y="22.42" incLanes=":464_3_0 -513_0 -513_1" intLanes=":464_5_0 :464_7_0 :464_8_0 :464_8_1"/>
    <junction id=":52_12_0" type="internal" x="18.12" y="15.65" incLanes=":52_1_0 -80_0 -80_1" intLanes=":52_2_0 :52_5_0 :52_7_0 :52_8_0 :52_9_0 :52_10_0 :52_11_0"/>
    <junction id=":52_13_0" type="internal" x="18.28" y="15.62" incLanes=":52_3_0 -80_0 -80_1" intLanes=":52_5_0 :52_7_0 :52_8_0 :52_9_0 :52_10_0 :52_11_0"/>
    <junction id=":52_14_0" type="internal" x="17.77" y="15.00" incLanes=":52_10_0 -80_0" intLanes=":52_1_0 :52_3_0 :52_9_0"/>
    <junction id=":541_22_0" type="internal" x="11.09" y="3.43" incLanes=":541_8_0 542_0 542_1" intLanes=":541_1_0 :541_2_0 :541_4_0 :541_5_0 :541_10_0 :541_13_0 :541_14_0 :541_16_0 :541_17_0 :541_18_0 :541_20_0"/>
    <junction id=":541_23_0" type="internal" x="11.16" y="3.29" incLanes=":541_9_0 -605_0" intLanes=":541_7_0 :541_8_0 :541_13_0 :541_16_0 :541_19_0 :541_21_0"/>
    <junction id=":541_24_0" type="internal" x="10.95" y="3.37" incLanes=":541_11_0 542_0 542_1" intLanes=":541_1_0 :541_2_0 :541_4_0 :541_5_0 :541_13_0 :541_14_0 :541_16_0 :541_17_0 :541_18_0 :541_20_0"/>
    <junction id=":541_25_0" type="internal" x="10.91" y="4.01" incLanes=":541_19_0 -605_0 -605_1" intLanes=":541_1_0 :541_2_0 :541_4_0 :541_5_0 :541_6_0 :541_7_0 :541_9_0 :541_10_0 :541_13_0 :541_14_0 :541_16_0 :541_17_0 :541_20_0"/>
    <junction id=":541_26_0" type="internal" x="11.04" y="4.10" incLanes=":541_21_0 -605_0 -605_1" intLanes=":541_1_0 :541_2_0 :541_4_0 :541_5_0 :541_6_0 :541_7_0 :541_9_0 :541_10_0 :541_13_0 :541_14_0 :541_16_0 :541_17_0"/>
    <junction id=":548_12_0" type="internal" x="8.17" y="4.16" incLanes=":548_6_0 -619_0" intLanes=":548_5_0 :548_9_0 :548_11_0"/>
    <junction id=":548_13_0" type="internal" x="7.91" y="4.81" incLanes=":548_9_0 -619_0 -619_1" intLanes=":548_1_0 :548_3_0 :548_4_0 :548_5_0 :548_6_0 :548_7_0 :548_10_0"/>
    <junction id=":548_14_0" type="internal" x="8.14" y="4.68" incLanes=":548_11_0 -619_0 -619_1" intLanes=":548_1_0 :548_3_0 :548_4_0 :548_5_0 :548_6_0 :548_7_0"/>
    <junction id=":600_24_0" type="internal" x="14.67" y="4.35" incLanes=":600_8_0 601_0 601_1" intLanes=":600_1_0 :600_2_0 :600_4_0 :600_5_0 :600_10_0 :600_13_0 :600_14_0 :600_16_0 :600_17_0 :600_18_0 :600_19_0 :600_21_0 :600_22_0"/>
    <junction id=":600_25_0" type="internal" x="14.88" y="4.42" incLanes=":600_9_0 -642_0" intLanes=":600_7_0 :600_8_0 :600_13_0 :600_16_0 :600_20_0 :600_23_0"/>
    <junction id=":600_26_0" type="internal" x="14.75" y="4.21" incLanes=":600_11_0 601_0 601_1" intLanes=":600_1_0 :600_2_0 :600_4_0 :600_5_0 :600_13_0 :600_14_0 :600_16_0 :600_17_0 :600_18_0 :600_19_0 :600_21_0 :600_22_0"/>
    <junction id=":600_27_0" type="internal" x="14.08" y="4.11" incLanes=":600_20_0 -642_0 -642_1" intLanes=":600_1_0 :600_2_0 :600_4_0 :600_5_0 :600_6_0 :600_7_0 :600_9_0 :600_10_0 :600_13_0 :600_14_0 :600_16_0 :600_17_0 :600_22_0"/>
    <junction id=":600_28_0" type="internal" x="13.89" y="4.02" incLanes=":600_21_0 601_0" intLanes=":600_1_0 :600_4_0 :600_8_0 :600_11_0 :600_19_0 :600_20_0"/>
    <junction id=":600_29_0" type="internal" x="14.00" y="4.24" incLanes=":600_23_0 -642_0 -642_1" intLanes=":600_1_0 :600_2_0 :600_4_0 :600_5_0 :600_6_0 :600_7_0 :600_9_0 :600_10_0 :600_13_0 :600_14_0 :600_16_0 :600_17_0"/>
    <junction id=":79_12_0" type="internal" x="15.03" y="13.02" incLanes=":79_1_0 -100_0 -100_1" intLanes=":79_2_0 :79_5_0 :79_7_0 :79_8_0 :79_9_0 :79_10_0 :79_11_0"/>
    <junction id=":79_13_0" type="internal" x="15.16" y="12.94" incLanes=":79_3_0 -100_0 -100_1" intLanes=":79_5_0 :79_7_0 :79_8_0 :79_9_0 :79_10_0 :79_11_0"/>
    <junction id=":79_14_0" type="internal" x="14.53" y="12.50" incLanes=":79_10_0 -100_0" intLanes=":79_1_0 :79_3_0 :79_9_0"/>
    <junction id=":83_20_0" type="internal" x="27.02" y="12.88" incLanes=":83_7_0 87_0 87_1" intLanes=":83_1_0 :83_2_0 :83_4_0 :83_5_0 :83_8_0 :83_10_0 :83_11_0 :83_12_0 :83_13_0 :83_14_0 :83_15_0 :83_17_0 :83_18_0"/>
    <junction id=":83_21_0" type="internal" x="26.92" y="12.73" incLanes=":83_9_0 87_0 87_1" intLanes=":83_1_0 :83_2_0 :83_4_0 :83_5_0 :83_10_0 :83_11_0 :83_12_0 :83_13_0 :83_14_0 :83_15_0 :83_17_0 :83_18_0"/>
    <junction id=":83_22_0" type="internal" x="26.76" y="13.43" incLanes=":83_16_0 -200_0 -200_1" intLanes=":83_1_0 :83_2_0 :83_4_0 :83_5_0 :83_6_0 :83_8_0 :83_10_0 :83_11_0 :83_12_0 :83_13_0 :83_18_0"/>
    <junction id=":83_23_0" type="internal" x="26.65" y="13.26" incLanes=":83_17_0 87_0" intLanes=":83_1_0 :83_4_0 :83_7_0 :83_9_0 :83_15_0 :83_16_0"/>
    <junction id=":83_24_0" type="internal" x="26.89" y="13.50" incLanes=":83_19_0 -200_0 -200_1" intLanes=":83_1_0 :83_2_0 :83_4_0 :83_5_0 :83_6_0 :83_8_0 :83_10_0 :83_11_0 :83_12_0 :83_13_0"/>
    <junction id=":91_22_0" type="internal" x="15.32" y="9.83" incLanes=":91_8_0 92_0 92_1" intLanes=":91_1_0 :91_2_0 :91_4_0 :91_5_0 :91_10_0 :91_12_0 :91_13_0 :91_14_0 :91_15_0 :91_16_0 :91_17_0 :91_19_0 :91_20_0"/>
    <junction id=":91_23_0" type="internal" x="15.42" y="9.62" incLanes=":91_9_0 -227_0" intLanes=":91_7_0 :91_8_0 :91_12_0 :91_14_0 :91_18_0 :91_21_0"/>
    <junction id=":91_24_0" type="internal" x="15.20" y="9.70" incLanes=":91_11_0 92_0 92_1" intLanes=":91_1_0 :91_2_0 :91_4_0 :91_5_0 :91_12_0 :91_13_0 :91_14_0 :91_15_0 :91_16_0 :91_17_0 :91_19_0 :91_20_0"/>
    <junction id=":91_25_0" type="internal" x="15.10" y="10.39" incLanes=":91_18_0 -227_0 -227_1" intLanes=":91_1_0 :91_2_0 :91_4_0 :91_5_0 :91_6_0 :91_7_0 :91_9_0 :91_10_0 :91_12_0 :91_13_0 :91_14_0 :91_15_0 :91_20_0"/>
    <junction id=":91_26_0" type="internal" x="14.94" y="10.35" incLanes=":91_19_0 92_0" intLanes=":91_1_0 :91_4_0 :91_8_0 :91_11_0 :91_17_0 :91_18_0"/>
    <junction id=":91_27_0" type="internal" x="15.23" y="10.47" incLanes=":91_21_0 -227_0 -227_1" intLanes=":91_1_0 :91_2_0 :91_4_0 :91_5_0 :91_6_0 :91_7_0 :91_9_0 :91_10_0 :91_12_0 :91_13_0 :91_14_0 :91_15_0"/>
    <junction id=":99_10_0" type="internal" x="10.59" y="11.72" incLanes=":99_1_0 -232_0 -232_1" intLanes=":99_2_0 :99_5_0 :99_7_0 :99_8_0 :99_8_1"/>
    <junction id=":99_11_0" type="internal" x="10.70" y="11.61" incLanes=":99_3_0 -232_0 -232_1" intLanes=":99_5_0 :99_7_0 :99_8_0 :99_8_1"/>

    <connection from="-100" to="92" fromLane="0" toLane="0" via=":79_8_0" dir="r" state="M"/>
    <connection from="-100" to="-80" fromLane="0" toLane="0" via=":79_9_0" dir="s" state="M"/>
    <connection from="-100" to="92" fromLane="1" toLane="1" via=":79_10_0" dir="r" state="m"/>
    <connection from="-100" to="-80" fromLane="1" toLane="1" via=":79_11_0" dir="s" state="M"/>
    <connection from="-11" to="17" fromLane="0" toLane="0" via=":1_16_0" dir="r" state="m"/>
    <connection from="-11" to="3" fromLane="0" toLane="0" via=":1_17_0" dir="s" state="m"/>
    <connection from="-11" to="47" fromLane="0" toLane="0" via=":1_18_0" dir="l" state="m"/>
    <connection from="-11" to="17" fromLane="1" toLane="1" via=":1_19_0" dir="r" state="m"/>
    <connection from="-11" to="3" fromLane="1" toLane="1" via=":1_20_0" dir="s" state="m"/>
    <connection from="-11" to="47" fromLane="1" toLane="1" via=":1_21_0" dir="l" state="m"/>
    <connection from="-122" to="-87" fromLane="0" toLane="0" via=":83_0_0" dir="r" state="m"/>
    <connection from="-122" to="-84" fromLane="0" toLane="0" via=":83_1_0" dir="L" state="m"/>
    <connection from="-122" to="200" fromLane="0" toLane="0" via=":83_2_0" dir="l" state="m"/>
    <connection from="-122" to="-87" fromLane="1" toLane="1" via=":83_3_0" dir="r" state="m"/>
    <connection from="-122" to="-84" fromLane="1" toLane="1" via=":83_4_0" dir="L" state="m"/>
    <connection from="-122" to="200" fromLane="1" toLane="1" via=":83_5_0" dir="l" state="m"/>
    <connection from="-17" to="3" fromLane="0" toLane="0" via=":1_10_0" dir="r" state="M"/>
    <connection from="-17" to="47" fromLane="0" toLane="0" via=":1_11_0" dir="s" state="M"/>
    <connection from="-17" to="11" fromLane="0" toLane="0" via=":1_12_0" dir="l" state="m"/>
    <connection from="-17" to="3" fromLane="1" toLane="1" via=":1_13_0" dir="r" state="m"/>
    <connection from="-17" to="47" fromLane="1" toLane="1" via=":1_14_0" dir="s" state="M"/>
    <connection from="-17" to="11" fromLane="1" toLane="1" via=":1_15_0" dir="l" state="m"/>
    <connection from="-200" to="-87" fromLane="0" toLane="0" via=":83_6_0" dir="s" state="M"/>
    <connection from="-200" to="-84" fromLane="0" toLane="0" via=":83_7_0" dir="l" state="m"/>
    <connection from="-200" to="-87" fromLane="1" toLane="1" via=":83_8_0" dir="s" state="M"/>
    <connection from="-200" to="-84" fromLane="1" toLane="1" via=":83_9_0" dir="l" state="m"/>
    <connection from="-209" to="-92" fromLane="0" toLane="0" via=":91_0_0" dir="r" state="m"/>
    <connection from="-209" to="217" fromLane="0" toLane="0" via=":91_1_0" dir="s" state="m"/>
    <connection from="-209" to="227" fromLane="0" toLane="0" via=":91_2_0" dir="l" state="m"/>
    <connection from="-209" to="-92" fromLane="1" toLane="1" via=":91_3_0" dir="r" state="m"/>
    <connection from="-209" to="217" fromLane="1" toLane="1" via=":91_4_0" dir="s" state="m"/>
    <connection from="-209" to="227" fromLane="1" toLane="1" via=":91_5_0" dir="l" state="m"/>
    <connection from="-217" to="209" fromLane="0" toLane="0" via=":91_12_0" dir="s" state="m"/>
    <connection from="-217" to="-92" fromLane="0" toLane="0" via=":91_13_0" dir="l" state="m"/>
    <connection from="-217" to="209" fromLane="1" toLane="1" via=":91_14_0" dir="s" state="m"/>
    <connection from="-217" to="-92" fromLane="1" toLane="1" via=":91_15_0" dir="l" state="m"/>
    <connection from="-227" to="209" fromLane="0" toLane="0" via=":91_6_0" dir="r" state="M"/>
    <connection from="-227" to="-92" fromLane="0" toLane="0" via=":91_7_0" dir="s" state="M"/>
    <connection from="-227" to="217" fromLane="0" toLane="0" via=":91_8_0" dir="l" state="m"/>
    <connection from="-227" to="209" fromLane="1" toLane="1" via=":91_9_0" dir="r" state="m"/>
    <connection from="-227" to="-92" fromLane="1" toLane="1" via=":91_10_0" dir="s" state="M"/>
    <connection from="-227" to="217" fromLane="1" toLane="1" via=":91_11_0" dir="l" state="m"/>
    <connection from="-228" to="-100" fromLane="0" toLane="0" via=":99_4_0" dir="r" state="m"/>
    <connection from="-228" to="232" fromLane="0" toLane="0" via=":99_5_0" dir="l" state="m"/>
    <connection from="-228" to="-100" fromLane="1" toLane="1" via=":99_6_0" dir="r" state="m"/>
    <connection from="-228" to="232" fromLane="1" toLane="1" via=":99_7_0" dir="l" state="m"/>
    <connection from="-232" to="-100" fromLane="0" toLane="0" via=":99_8_0" dir="s" state="M"/>
    <connection from="-232" to="-100" fromLane="1" toLane="1" via=":99_8_1" dir="s" state="M"/>
    <connection from="-246" to="-3" fromLane="0" toLane="0" via=":2_0_0" dir="s" state="M"/>
    <connection from="-246" to="87" fromLane="0" toLane="0" via=":2_1_0" dir="l" state="m"/>
    <connection from="-246" to="-3" fromLane="1" toLane="1" via=":2_2_0" dir="s" state="M"/>
    <connection from="-246" to="87" fromLane="1" toLane="1" via=":2_3_0" dir="l" state="m"/>
    <connection from="-261" to="275" fromLane="0" toLane="0" via=":245_4_0" dir="r" state="M"/>
    <connection from="-261" to="-246" fromLane="0" toLane="0" via=":245_5_0" dir="l" state="M"/>
    <connection from="-261" to="275" fromLane="1" toLane="1" via=":245_6_0" dir="r" state="m"/>
    <connection from="-261" to="-246" fromLane="1" toLane="1" via=":245_7_0" dir="l" state="M"/>
    <connection from="-275" to="-246" fromLane="0" toLane="0" via=":245_0_0" dir="r" state="m"/>
    <connection from="-275" to="261" fromLane="0" toLane="0" via=":245_1_0" dir="l" state="m"/>
    <connection from="-275" to="-246" fromLane="1" toLane="1" via=":245_2_0" dir="r" state="m"/>
    <connection from="-275" to="261" fromLane="1" toLane="1" via=":245_3_0" dir="l" state="m"/>
    <connection from="-3" to="11" fromLane="0" toLane="0" via=":1_6_0" dir="s" state="m"/>
    <connection from="-3" to="17" fromLane="0" toLane="0" via=":1_7_0" dir="l" state="m"/>
    <connection from="-3" to="11" fromLane="1" toLane="1" via=":1_8_0" dir="s" state="m"/>
    <connection from="-3" to="17" fromLane="1" toLane="1" via=":1_9_0" dir="l" state="m"/>
    <connection from="-388" to="390" fromLane="0" toLane="0" via=":260_12_0" dir="r" state="m"/>
    <connection from="-388" to="450" fromLane="0" toLane="0" via=":260_13_0" dir="s" state="m"/>
    <connection from="-388" to="-261" fromLane="0" toLane="0" via=":260_14_0" dir="l" state="m"/>
    <connection from="-388" to="390" fromLane="1" toLane="1" via=":260_15_0" dir="r" state="m"/>
    <connection from="-388" to="450" fromLane="1" toLane="1" via=":260_16_0" dir="s" state="m"/>
    <connection from="-388" to="-261" fromLane="1" toLane="1" via=":260_17_0" dir="l" state="m"/>
    <connection from="-390" to="450" fromLane="0" toLane="0" via=":260_6_0" dir="r" state="M"/>
    <connection from="-390" to="-261" fromLane="0" toLane="0" via=":260_7_0" dir="s" state="M"/>
    <connection from="-390" to="388" fromLane="0" toLane="0" via=":260_8_0" dir="l" state="m"/>
    <connection from="-390" to="450" fromLane="1" toLane="1" via=":260_9_0" dir="r" state="m"/>
    <connection from="-390" to="-261" fromLane="1" toLane="1" via=":260_10_0" dir="s" state="M"/>
    <connection from="-390" to="388" fromLane="1" toLane="1" via=":260_11_0" dir="l" state="m"/>
    <connection from="-450" to="-261" fromLane="0" toLane="0" via=":260_0_0" dir="r" state="m"/>
    <connection from="-450" to="388" fromLane="0" toLane="0" via=":260_1_0" dir="s" state="m"/>
    <connection from="-450" to="390" fromLane="0" toLane="0" via=":260_2_0" dir="l" state="m"/>
    <connection from="-450" to="-261" fromLane="1" toLane="1" via=":260_3_0" dir="r" state="m"/>
    <connection from="-450" to="388" fromLane="1" toLane="1" via=":260_4_0" dir="s" state="m"/>
    <connection from="-450" to="390" fromLane="1" toLane="1" via=":260_5_0" dir="l" state="m"/>
    <connection from="-451" to="459" fromLane="0" toLane="0" via=":274_4_0" dir="r" state="m"/>
    <connection from="-451" to="465" fromLane="0" toLane="0" via=":274_5_0" dir="s" state="m"/>
    <connection from="-451" to="-275" fromLane="0" toLane="0" via=":274_6_0" dir="l" state="m"/>
    <connection from="-451" to="459" fromLane="1" toLane="1" via=":274_7_0" dir="r" state="m"/>
    <connection from="-451" to="465" fromLane="1" toLane="1" via=":274_8_0" dir="s" state="m"/>
    <connection from="-451" to="-275" fromLane="1" toLane="1" via=":274_9_0" dir="l" state="m"/>
    <connection from="-459" to="-275" fromLane="0" toLane="0" via=":274_0_0" dir="s" state="M"/>
    <connection from="-459" to="451" fromLane="0" toLane="0" via=":274_1_0" dir="l" state="m"/>
    <connection from="-459" to="-275" fromLane="1" toLane="1" via=":274_2_0" dir="s" state="M"/>
    <connection from="-459" to="451" fromLane="1" toLane="1" via=":274_3_0" dir="l" state="m"/>
    <connection from="-465" to="-275" fromLane="0" toLane="0" via=":274_16_0" dir="r" state="m"/>
    <connection from="-465" to="451" fromLane="0" toLane="0" via=":274_17_0" dir="s" state="m"/>
    <connection from="-465" to="459" fromLane="0" toLane="0" via=":274_18_0" dir="l" state="m"/>
    <connection from="-465" to="-275" fromLane="1" toLane="1" via=":274_19_0" dir="r" state="m"/>
    <connection from="-465" to="451" fromLane="1" toLane="1" via=":274_20_0" dir="s" state="m"/>
    <connection from="-465" to="459" fromLane="1" toLane="1" via=":274_21_0" dir="l" state="m"/>
    <connection from="-47" to="11" fromLane="0" toLane="0" via=":1_0_0" dir="r" state="M"/>
    <connection from="-47" to="17" fromLane="0" toLane="0" via=":1_1_0" dir="s" state="M"/>
    <connection from="-47" to="3" fromLane="0" toLane="0" via=":1_2_0" dir="l" state="m"/>
    <connection from="-47" to="11" fromLane="1" toLane="1" via=":1_3_0" dir="r" state="m"/>
    <connection from="-47" to="17" fromLane="1" toLane="1" via=":1_4_0" dir="s" state="M"/>
    <connection from="-47" to="3" fromLane="1" toLane="1" via=":1_5_0" dir="l" state="m"/>
    <connection from="-476" to="-47" fromLane="0" toLane="0" via=":46_0_0" dir="s" state="M"/>
    <connection from="-476" to="-47" fromLane="1" toLane="1" via=":46_0_1" dir="s" state="M"/>
    <connection from="-479" to="-390" fromLane="0" toLane="0" via=":389_0_0" dir="r" state="m"/>
    <connection from="-479" to="481" fromLane="0" toLane="0" via=":389_1_0" dir="L" state="m"/>
    <connection from="-479" to="503" fromLane="0" toLane="0" via=":389_2_0" dir="l" state="m"/>
    <connection from="-479" to="-390" fromLane="1" toLane="1" via=":389_3_0" dir="r" state="m"/>
    <connection from="-479" to="481" fromLane="1" toLane="1" via=":389_4_0" dir="L" state="m"/>
    <connection from="-479" to="503" fromLane="1" toLane="1" via=":389_5_0" dir="l" state="m"/>
    <connection from="-481" to="503" fromLane="0" toLane="0" via=":389_10_0" dir="r" state="m"/>
    <connection from="-481" to="479" fromLane="0" toLane="0" via=":389_11_0" dir="R" state="m"/>
    <connection from="-481" to="-390" fromLane="0" toLane="0" via=":389_12_0" dir="l" state="m"/>
    <connection from="-481" to="503" fromLane="1" toLane="1" via=":389_13_0" dir="r" state="m"/>
    <connection from="-481" to="479" fromLane="1" toLane="1" via=":389_14_0" dir="R" state="m"/>
    <connection from="-481" to="-390" fromLane="1" toLane="1" via=":389_15_0" dir="l" state="m"/>
    <connection from="-503" to="-390" fromLane="0" toLane="0" via=":389_6_0" dir="s" state="M"/>
    <connection from="-503" to="481" fromLane="0" toLane="0" via=":389_7_0" dir="l" state="m"/>
    <connection from="-503" to="-390" fromLane="1" toLane="1" via=":389_8_0" dir="s" state="M"/>
    <connection from="-503" to="481" fromLane="1" toLane="1" via=":389_9_0" dir="l" state="m"/>
    <connection from="-51" to="73" fromLane="0" toLane="0" via=":16_12_0" dir="r" state="M"/>
    <connection from="-51" to="-17" fromLane="0" toLane="0" via=":16_13_0" dir="s" state="M"/>
    <connection from="-51" to="53" fromLane="0" toLane="0" via=":16_14_0" dir="l" state="m"/>
    <connection from="-51" to="73" fromLane="1" toLane="1" via=":16_15_0" dir="r" state="m"/>
    <connection from="-51" to="-17" fromLane="1" toLane="1" via=":16_16_0" dir="s" state="M"/>
    <connection from="-51" to="53" fromLane="1" toLane="1" via=":16_17_0" dir="l" state="m"/>
    <connection from="-513" to="-465" fromLane="0" toLane="0" via=":464_8_0" dir="s" state="M"/>
    <connection from="-513" to="-465" fromLane="1" toLane="1" via=":464_8_1" dir="s" state="M"/>
    <connection from="-53" to="51" fromLane="0" toLane="0" via=":16_18_0" dir="r" state="m"/>
    <connection from="-53" to="73" fromLane="0" toLane="0" via=":16_19_0" dir="s" state="m"/>
    <connection from="-53" to="-17" fromLane="0" toLane="0" via=":16_20_0" dir="l" state="m"/>
    <connection from="-53" to="51" fromLane="1" toLane="1" via=":16_21_0" dir="r" state="m"/>
    <connection from="-53" to="73" fromLane="1" toLane="1" via=":16_22_0" dir="s" state="m"/>
    <connection from="-53" to="-17" fromLane="1" toLane="1" via=":16_23_0" dir="l" state="m"/>
    <connection from="-542" to="-217" fromLane="0" toLane="0" via=":216_4_0" dir="r" state="M"/>
    <connection from="-542" to="-228" fromLane="0" toLane="0" via=":216_5_0" dir="s" state="M"/>
    <connection from="-542" to="-217" fromLane="1" toLane="1" via=":216_6_0" dir="r" state="m"/>
    <connection from="-542" to="-228" fromLane="1" toLane="1" via=":216_7_0" dir="s" state="M"/>
    <connection from="-547" to="549" fromLane="0" toLane="0" via=":231_10_0" dir="r" state="m"/>
    <connection from="-547" to="-232" fromLane="0" toLane="0" via=":231_11_0" dir="L" state="m"/>
    <connection from="-547" to="583" fromLane="0" toLane="0" via=":231_12_0" dir="l" state="m"/>
    <connection from="-547" to="549" fromLane="1" toLane="1" via=":231_13_0" dir="r" state="m"/>
    <connection from="-547" to="-232" fromLane="1" toLane="1" via=":231_14_0" dir="L" state="m"/>
    <connection from="-547" to="583" fromLane="1" toLane="1" via=":231_15_0" dir="l" state="m"/>
    <connection from="-549" to="-232" fromLane="0" toLane="0" via=":231_4_0" dir="r" state="M"/>
    <connection from="-549" to="583" fromLane="0" toLane="0" via=":231_5_0" dir="s" state="M"/>
    <connection from="-549" to="547" fromLane="0" toLane="0" via=":231_6_0" dir="l" state="m"/>
    <connection from="-549" to="-232" fromLane="1" toLane="1" via=":231_7_0" dir="r" state="m"/>
    <connection from="-549" to="583" fromLane="1" toLane="1" via=":231_8_0" dir="s" state="M"/>
    <connection from="-549" to="547" fromLane="1" toLane="1" via=":231_9_0" dir="l" state="m"/>
    <connection from="-583" to="547" fromLane="0" toLane="0" via=":231_16_0" dir="r" state="M"/>
    <connection from="-583" to="549" fromLane="0" toLane="0" via=":231_17_0" dir="s" state="M"/>
    <connection from="-583" to="-232" fromLane="0" toLane="0" via=":231_18_0" dir="l" state="m"/>
    <connection from="-583" to="547" fromLane="1" toLane="1" via=":231_19_0" dir="r" state="m"/>
    <connection from="-583" to="549" fromLane="1" toLane="1" via=":231_20_0" dir="s" state="M"/>
    <connection from="-583" to="-232" fromLane="1" toLane="1" via=":231_21_0" dir="l" state="m"/>
    <connection from="-599" to="605" fromLane="0" toLane="0" via=":541_12_0" dir="r" state="m"/>
    <connection from="-599" to="601" fromLane="0" toLane="0" via=":541_13_0" dir="s" state="m"/>
    <connection from="-599" to="-542" fromLane="0" toLane="0" via=":541_14_0" dir="l" state="m"/>
    <connection from="-599" to="605" fromLane="1" toLane="1" via=":541_15_0" dir="r" state="m"/>
    <connection from="-599" to="601" fromLane="1" toLane="1" via=":541_16_0" dir="s" state="m"/>
    <connection from="-599" to="-542" fromLane="1" toLane="1" via=":541_17_0" dir="l" state="m"/>
    <connection from="-601" to="-542" fromLane="0" toLane="0" via=":541_0_0" dir="r" state="m"/>
    <connection from="-601" to="599" fromLane="0" toLane="0" via=":541_1_0" dir="s" state="m"/>
    <connection from="-601" to="605" fromLane="0" toLane="0" via=":541_2_0" dir="l" state="m"/>
    <connection from="-601" to="-542" fromLane="1" toLane="1" via=":541_3_0" dir="r" state="m"/>
    <connection from="-601" to="599" fromLane="1" toLane="1" via=":541_4_0" dir="s" state="m"/>
    <connection from="-601" to="605" fromLane="1" toLane="1" via=":541_5_0" dir="l" state="m"/>
    <connection from="-605" to="601" fromLane="0" toLane="0" via=":541_6_0" dir="r" state="M"/>
    <connection from="-605" to="-542" fromLane="0" toLane="0" via=":541_7_0" dir="s" state="M"/>
    <connection from="-605" to="599" fromLane="0" toLane="0" via=":541_8_0" dir="l" state="m"/>
    <connection from="-605" to="601" fromLane="1" toLane="1" via=":541_9_0" dir="r" state="m"/>
    <connection from="-605" to="-542" fromLane="1" toLane="1" via=":541_10_0" dir="s" state="M"/>
    <connection from="-605" to="599" fromLane="1" toLane="1" via=":541_11_0" dir="l" state="m"/>
    <connection from="-619" to="-599" fromLane="0" toLane="0" via=":548_4_0" dir="r" state="M"/>
    <connection from="-619" to="-549" fromLane="0" toLane="0" via=":548_5_0" dir="s" state="M"/>
    <connection from="-619" to="-599" fromLane="1" toLane="1" via=":548_6_0" dir="r" state="m"/>
    <connection from="-619" to="-549" fromLane="1" toLane="1" via=":548_7_0" dir="s" state="M"/>
    <connection from="-628" to="-503" fromLane="0" toLane="0" via=":502_0_0" dir="s" state="M"/>
    <connection from="-628" to="-503" fromLane="1" toLane="1" via=":502_0_1" dir="s" state="M"/>
    <connection from="-638" to="-601" fromLane="0" toLane="0" via=":600_0_0" dir="r" state="m"/>
    <connection from="-638" to="644" fromLane="0" toLane="0" via=":600_1_0" dir="s" state="m"/>
    <connection from="-638" to="642" fromLane="0" toLane="0" via=":600_2_0" dir="l" state="m"/>
    <connection from="-638" to="-601" fromLane="1" toLane="1" via=":600_3_0" dir="r" state="m"/>
    <connection from="-638" to="644" fromLane="1" toLane="1" via=":600_4_0" dir="s" state="m"/>
    <connection from="-638" to="642" fromLane="1" toLane="1" via=":600_5_0" dir="l" state="m"/>
    <connection from="-642" to="638" fromLane="0" toLane="0" via=":600_6_0" dir="r" state="M"/>
    <connection from="-642" to="-601" fromLane="0" toLane="0" via=":600_7_0" dir="s" state="M"/>
    <connection from="-642" to="644" fromLane="0" toLane="0" via=":600_8_0" dir="l" state="m"/>
    <connection from="-642" to="638" fromLane="1" toLane="1" via=":600_9_0" dir="r" state="m"/>
    <connection from="-642" to="-601" fromLane="1" toLane="1" via=":600_10_0" dir="s" state="M"/>
    <connection from="-642" to="644" fromLane="1" toLane="1" via=":600_11_0" dir="l" state="m"/>
    <connection from="-644" to="642" fromLane="0" toLane="0" via=":600_12_0" dir="r" state="m"/>
    <connection from="-644" to="638" fromLane="0" toLane="0" via=":600_13_0" dir="s" state="m"/>
    <connection from="-644" to="-601" fromLane="0" toLane="0" via=":600_14_0" dir="l" state="m"/>
    <connection from="-644" to="642" fromLane="1" toLane="1" via=":600_15_0" dir="r" state="m"/>
    <connection from="-644" to="638" fromLane="1" toLane="1" via=":600_16_0" dir="s" state="m"/>
    <connection from="-644" to="-601" fromLane="1" toLane="1" via=":600_17_0" dir="l" state="m"/>
    <connection from="-73" to="-17" fromLane="0" toLane="0" via=":16_6_0" dir="r" state="m"/>
    <connection from="-73" to="53" fromLane="0" toLane="0" via=":16_7_0" dir="s" state="m"/>
    <connection from="-73" to="51" fromLane="0" toLane="0" via=":16_8_0" dir="l" state="m"/>
    <connection from="-73" to="-17" fromLane="1" toLane="1" via=":16_9_0" dir="r" state="m"/>
    <connection from="-73" to="53" fromLane="1" toLane="1" via=":16_10_0" dir="s" state="m"/>
    <connection from="-73" to="51" fromLane="1" toLane="1" via=":16_11_0" dir="l" state="m"/>
    <connection from="-80" to="-53" fromLane="0" toLane="0" via=":52_8_0" dir="r" state="M"/>
    <connection from="-80" to="-76" fromLane="0" toLane="0" via=":52_9_0" dir="s" state="M"/>
    <connection from="-80" to="-53" fromLane="1" toLane="1" via=":52_10_0" dir="r" state="m"/>
    <connection from="-80" to="-76" fromLane="1" toLane="1" via=":52_11_0" dir="s" state="M"/>
    <connection from="-87" to="246" fromLane="0" toLane="0" via=":2_4_0" dir="r" state="m"/>
    <connection from="-87" to="-3" fromLane="0" toLane="0" via=":2_5_0" dir="l" state="m"/>
    <connection from="-87" to="246" fromLane="1" toLane="1" via=":2_6_0" dir="r" state="m"/>
    <connection from="-87" to="-3" fromLane="1" toLane="1" via=":2_7_0" dir="l" state="m"/>
    <connection from="-92" to="-80" fromLane="0" toLane="0" via=":79_4_0" dir="r" state="m"/>
    <connection from="-92" to="100" fromLane="0" toLane="0" via=":79_5_0" dir="l" state="m"/>
    <connection from="-92" to="-80" fromLane="1" toLane="1" via=":79_6_0" dir="r" state="m"/>
    <connection from="-92" to="100" fromLane="1" toLane="1" via=":79_7_0" dir="l" state="m"/>
    <connection from="100" to="232" fromLane="0" toLane="0" via=":99_0_0" dir="s" state="M"/>
    <connection from="100" to="228" fromLane="0" toLane="0" via=":99_1_0" dir="l" state="m"/>
    <connection from="100" to="232" fromLane="1" toLane="1" via=":99_2_0" dir="s" state="M"/>
    <connection from="100" to="228" fromLane="1" toLane="1" via=":99_3_0" dir="l" state="m"/>
    <connection from="11" to="76" fromLane="0" toLane="0" via=":10_0_0" dir="l" state="M"/>
    <connection from="11" to="76" fromLane="1" toLane="1" via=":10_0_1" dir="l" state="M"/>
    <connection from="122" to="-388" fromLane="0" toLane="0" via=":121_0_0" dir="l" state="M"/>
    <connection from="122" to="-388" fromLane="1" toLane="1" via=":121_0_1" dir="l" state="M"/>
    <connection from="17" to="53" fromLane="0" toLane="0" via=":16_0_0" dir="r" state="M"/>
    <connection from="17" to="51" fromLane="0" toLane="0" via=":16_1_0" dir="s" state="M"/>
    <connection from="17" to="73" fromLane="0" toLane="0" via=":16_2_0" dir="l" state="m"/>
    <connection from="17" to="53" fromLane="1" toLane="1" via=":16_3_0" dir="r" state="m"/>
    <connection from="17" to="51" fromLane="1" toLane="1" via=":16_4_0" dir="s" state="M"/>
    <connection from="17" to="73" fromLane="1" toLane="1" via=":16_5_0" dir="l" state="m"/>
    <connection from="217" to="-228" fromLane="0" toLane="0" via=":216_0_0" dir="r" state="m"/>
    <connection from="217" to="542" fromLane="0" toLane="0" via=":216_1_0" dir="l" state="m"/>
    <connection from="217" to="-228" fromLane="1" toLane="1" via=":216_2_0" dir="r" state="m"/>
    <connection from="217" to="542" fromLane="1" toLane="1" via=":216_3_0" dir="l" state="m"/>
    <connection from="227" to="-638" fromLane="0" toLane="0" via=":226_2_0" dir="s" state="M"/>
    <connection from="227" to="-638" fromLane="1" toLane="1" via=":226_2_1" dir="s" state="M"/>
    <connection from="228" to="542" fromLane="0" toLane="0" via=":216_8_0" dir="s" state="M"/>
    <connection from="228" to="-217" fromLane="0" toLane="0" via=":216_9_0" dir="l" state="m"/>
    <connection from="228" to="542" fromLane="1" toLane="1" via=":216_10_0" dir="s" state="M"/>
    <connection from="228" to="-217" fromLane="1" toLane="1" via=":216_11_0" dir="l" state="m"/>
    <connection from="232" to="547" fromLane="0" toLane="0" via=":231_0_0" dir="R" state="m"/>
    <connection from="232" to="549" fromLane="0" toLane="0" via=":231_1_0" dir="l" state="m"/>
    <connection from="232" to="547" fromLane="1" toLane="1" via=":231_2_0" dir="R" state="m"/>
    <connection from="232" to="549" fromLane="1" toLane="1" via=":231_3_0" dir="l" state="m"/>
    <connection from="246" to="261" fromLane="0" toLane="0" via=":245_8_0" dir="r" state="M"/>
    <connection from="246" to="275" fromLane="0" toLane="0" via=":245_9_0" dir="l" state="m"/>
    <connection from="246" to="261" fromLane="1" toLane="1" via=":245_10_0" dir="r" state="m"/>
    <connection from="246" to="275" fromLane="1" toLane="1" via=":245_11_0" dir="l" state="m"/>
    <connection from="261" to="388" fromLane="0" toLane="0" via=":260_18_0" dir="r" state="M"/>
    <connection from="261" to="390" fromLane="0" toLane="0" via=":260_19_0" dir="s" state="M"/>
    <connection from="261" to="450" fromLane="0" toLane="0" via=":260_20_0" dir="l" state="m"/>
    <connection from="261" to="388" fromLane="1" toLane="1" via=":260_21_0" dir="r" state="m"/>
    <connection from="261" to="390" fromLane="1" toLane="1" via=":260_22_0" dir="s" state="M"/>
    <connection from="261" to="450" fromLane="1" toLane="1" via=":260_23_0" dir="l" state="m"/>
    <connection from="275" to="451" fromLane="0" toLane="0" via=":274_10_0" dir="r" state="M"/>
    <connection from="275" to="459" fromLane="0" toLane="0" via=":274_11_0" dir="s" state="M"/>
    <connection from="275" to="465" fromLane="0" toLane="0" via=":274_12_0" dir="l" state="m"/>
    <connection from="275" to="451" fromLane="1" toLane="1" via=":274_13_0" dir="r" state="m"/>
    <connection from="275" to="459" fromLane="1" toLane="1" via=":274_14_0" dir="s" state="M"/>
    <connection from="275" to="465" fromLane="1" toLane="1" via=":274_15_0" dir="l" state="m"/>
    <connection from="3" to="87" fromLane="0" toLane="0" via=":2_8_0" dir="r" state="M"/>
    <connection from="3" to="246" fromLane="0" toLane="0" via=":2_9_0" dir="s" state="M"/>
    <connection from="3" to="87" fromLane="1" toLane="1" via=":2_10_0" dir="r" state="m"/>
    <connection from="3" to="246" fromLane="1" toLane="1" via=":2_11_0" dir="s" state="M"/>
    <connection from="390" to="481" fromLane="0" toLane="0" via=":389_16_0" dir="r" state="M"/>
    <connection from="390" to="503" fromLane="0" toLane="0" via=":389_17_0" dir="s" state="M"/>
    <connection from="390" to="479" fromLane="0" toLane="0" via=":389_18_0" dir="l" state="m"/>
    <connection from="390" to="481" fromLane="1" toLane="1" via=":389_19_0" dir="r" state="m"/>
    <connection from="390" to="503" fromLane="1" toLane="1" via=":389_20_0" dir="s" state="M"/>
    <connection from="390" to="479" fromLane="1" toLane="1" via=":389_21_0" dir="l" state="m"/>
    <connection from="450" to="-451" fromLane="0" toLane="0" via=":449_0_0" dir="l" state="M"/>
    <connection from="450" to="-451" fromLane="1" toLane="1" via=":449_0_1" dir="l" state="M"/>
    <connection from="465" to="513" fromLane="0" toLane="0" via=":464_0_0" dir="s" state="M"/>
    <connection from="465" to="-476" fromLane="0" toLane="0" via=":464_1_0" dir="l" state="m"/>
    <connection from="465" to="513" fromLane="1" toLane="1" via=":464_2_0" dir="s" state="M"/>
    <connection from="465" to="-476" fromLane="1" toLane="1" via=":464_3_0" dir="l" state="m"/>
    <connection from="47" to="476" fromLane="0" toLane="0" via=":46_2_0" dir="s" state="M"/>
    <connection from="47" to="476" fromLane="1" toLane="1" via=":46_2_1" dir="s" state="M"/>
    <connection from="476" to="-465" fromLane="0" toLane="0" via=":464_4_0" dir="r" state="m"/>
    <connection from="476" to="513" fromLane="0" toLane="0" via=":464_5_0" dir="l" state="m"/>
    <connection from="476" to="-465" fromLane="1" toLane="1" via=":464_6_0" dir="r" state="m"/>
    <connection from="476" to="513" fromLane="1" toLane="1" via=":464_7_0" dir="l" state="m"/>
    <connection from="503" to="628" fromLane="0" toLane="0" via=":502_2_0" dir="s" state="M"/>
    <connection from="503" to="628" fromLane="1" toLane="1" via=":502_2_1" dir="s" state="M"/>
    <connection from="53" to="-76" fromLane="0" toLane="0" via=":52_4_0" dir="r" state="m"/>
    <connection from="53" to="80" fromLane="0" toLane="0" via=":52_5_0" dir="l" state="m"/>
    <connection from="53" to="-76" fromLane="1" toLane="1" via=":52_6_0" dir="r" state="m"/>
    <connection from="53" to="80" fromLane="1" toLane="1" via=":52_7_0" dir="l" state="m"/>
    <connection from="542" to="605" fromLane="0" toLane="0" via=":541_18_0" dir="s" state="M"/>
    <connection from="542" to="601" fromLane="0" toLane="0" via=":541_19_0" dir="l" state="m"/>
    <connection from="542" to="605" fromLane="1" toLane="1" via=":541_20_0" dir="s" state="M"/>
    <connection from="542" to="601" fromLane="1" toLane="1" via=":541_21_0" dir="l" state="m"/>
    <connection from="549" to="619" fromLane="0" toLane="0" via=":548_8_0" dir="s" state="M"/>
    <connection from="549" to="-599" fromLane="0" toLane="0" via=":548_9_0" dir="l" state="m"/>
    <connection from="549" to="619" fromLane="1" toLane="1" via=":548_10_0" dir="s" state="M"/>
    <connection from="549" to="-599" fromLane="1" toLane="1" via=":548_11_0" dir="l" state="m"/>
    <connection from="599" to="-549" fromLane="0" toLane="0" via=":548_0_0" dir="r" state="m"/>
    <connection from="599" to="619" fromLane="0" toLane="0" via=":548_1_0" dir="l" state="m"/>
    <connection from="599" to="-549" fromLane="1" toLane="1" via=":548_2_0" dir="r" state="m"/>
    <connection from="599" to="619" fromLane="1" toLane="1" via=":548_3_0" dir="l" state="m"/>
    <connection from="601" to="644" fromLane="0" toLane="0" via=":600_18_0" dir="r" state="M"/>
    <connection from="601" to="642" fromLane="0" toLane="0" via=":600_19_0" dir="s" state="M"/>
    <connection from="601" to="638" fromLane="0" toLane="0" via=":600_20_0" dir="l" state="m"/>
    <connection from="601" to="644" fromLane="1" toLane="1" via=":600_21_0" dir="r" state="m"/>
    <connection from="601" to="642" fromLane="1" toLane="1" via=":600_22_0" dir="s" state="M"/>
    <connection from="601" to="638" fromLane="1" toLane="1" via=":600_23_0" dir="l" state="m"/>
    <connection from="638" to="-227" fromLane="0" toLane="0" via=":226_0_0" dir="s" state="M"/>
    <connection from="638" to="-227" fromLane="1" toLane="1" via=":226_0_1" dir="s" state="M"/>
    <connection from="76" to="80" fromLane="0" toLane="0" via=":52_0_0" dir="s" state="M"/>
    <connection from="76" to="-53" fromLane="0" toLane="0" via=":52_1_0" dir="l" state="m"/>
    <connection from="76" to="80" fromLane="1" toLane="1" via=":52_2_0" dir="s" state="M"/>
    <connection from="76" to="-53" fromLane="1" toLane="1" via=":52_3_0" dir="l" state="m"/>
    <connection from="80" to="100" fromLane="0" toLane="0" via=":79_0_0" dir="s" state="M"/>
    <connection from="80" to="92" fromLane="0" toLane="0" via=":79_1_0" dir="l" state="m"/>
    <connection from="80" to="100" fromLane="1" toLane="1" via=":79_2_0" dir="s" state="M"/>
    <connection from="80" to="92" fromLane="1" toLane="1" via=":79_3_0" dir="l" state="m"/>
    <connection from="84" to="122" fromLane="0" toLane="0" via=":83_10_0" dir="R" state="m"/>
    <connection from="84" to="-87" fromLane="0" toLane="0" via=":83_11_0" dir="l" state="m"/>
    <connection from="84" to="122" fromLane="1" toLane="1" via=":83_12_0" dir="R" state="m"/>
    <connection from="84" to="-87" fromLane="1" toLane="1" via=":83_13_0" dir="l" state="m"/>
    <connection from="87" to="-84" fromLane="0" toLane="0" via=":83_14_0" dir="r" state="M"/>
    <connection from="87" to="200" fromLane="0" toLane="0" via=":83_15_0" dir="s" state="M"/>
    <connection from="87" to="122" fromLane="0" toLane="0" via=":83_16_0" dir="l" state="m"/>
    <connection from="87" to="-84" fromLane="1" toLane="1" via=":83_17_0" dir="r" state="m"/>
    <connection from="87" to="200" fromLane="1" toLane="1" via=":83_18_0" dir="s" state="M"/>
    <connection from="87" to="122" fromLane="1" toLane="1" via=":83_19_0" dir="l" state="m"/>
    <connection from="92" to="217" fromLane="0" toLane="0" via=":91_16_0" dir="r" state="M"/>
    <connection from="92" to="227" fromLane="0" toLane="0" via=":91_17_0" dir="s" state="M"/>
    <connection from="92" to="209" fromLane="0" toLane="0" via=":91_18_0" dir="l" state="m"/>
    <connection from="92" to="217" fromLane="1" toLane="1" via=":91_19_0" dir="r" state="m"/>
    <connection from="92" to="227" fromLane="1" toLane="1" via=":91_20_0" dir="s" state="M"/>
    <connection from="92" to="209" fromLane="1" toLane="1" via=":91_21_0" dir="l" state="m"/>

    <connection from=":1_0" to="11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_1" to="17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_2" to="3" fromLane="0" toLane="0" via=":1_22_0" dir="l" state="m"/>
    <connection from=":1_22" to="3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_3" to="11" fromLane="0" toLane="1" via=":1_23_0" dir="r" state="m"/>
    <connection from=":1_23" to="11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1_4" to="17" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_5" to="3" fromLane="0" toLane="1" via=":1_24_0" dir="l" state="m"/>
    <connection from=":1_24" to="3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_6" to="11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_7" to="17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_8" to="11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_9" to="17" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_10" to="3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_11" to="47" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_12" to="11" fromLane="0" toLane="0" via=":1_25_0" dir="l" state="m"/>
    <connection from=":1_25" to="11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_13" to="3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1_14" to="47" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_15" to="11" fromLane="0" toLane="1" via=":1_26_0" dir="l" state="m"/>
    <connection from=":1_26" to="11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_16" to="17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1_17" to="3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_18" to="47" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1_19" to="17" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1_20" to="3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_21" to="47" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":10_0" to="76" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":10_0" to="76" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":121_0" to="-388" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":121_0" to="-388" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":16_0" to="53" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_1" to="51" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_2" to="73" fromLane="0" toLane="0" via=":16_24_0" dir="l" state="m"/>
    <connection from=":16_24" to="73" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_3" to="53" fromLane="0" toLane="1" via=":16_25_0" dir="r" state="m"/>
    <connection from=":16_25" to="53" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":16_4" to="51" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_5" to="73" fromLane="0" toLane="1" via=":16_26_0" dir="l" state="m"/>
    <connection from=":16_26" to="73" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_6" to="-17" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_7" to="53" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_8" to="51" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_9" to="-17" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":16_10" to="53" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_11" to="51" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_12" to="73" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_13" to="-17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_14" to="53" fromLane="0" toLane="0" via=":16_27_0" dir="l" state="m"/>
    <connection from=":16_27" to="53" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_15" to="73" fromLane="0" toLane="1" via=":16_28_0" dir="r" state="m"/>
    <connection from=":16_28" to="73" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":16_16" to="-17" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_17" to="53" fromLane="0" toLane="1" via=":16_29_0" dir="l" state="m"/>
    <connection from=":16_29" to="53" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_18" to="51" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":16_19" to="73" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_20" to="-17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":16_21" to="51" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":16_22" to="73" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_23" to="-17" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_0" to="-3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_1" to="87" fromLane="0" toLane="0" via=":2_12_0" dir="l" state="m"/>
    <connection from=":2_12" to="87" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_2" to="-3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_3" to="87" fromLane="0" toLane="1" via=":2_13_0" dir="l" state="m"/>
    <connection from=":2_13" to="87" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_4" to="246" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_5" to="-3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_6" to="246" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_7" to="-3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_8" to="87" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_9" to="246" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_10" to="87" fromLane="0" toLane="1" via=":2_14_0" dir="r" state="m"/>
    <connection from=":2_14" to="87" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_11" to="246" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":216_0" to="-228" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":216_1" to="542" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":216_2" to="-228" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":216_3" to="542" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":216_4" to="-217" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":216_5" to="-228" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":216_6" to="-217" fromLane="0" toLane="1" via=":216_12_0" dir="r" state="m"/>
    <connection from=":216_12" to="-217" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":216_7" to="-228" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":216_8" to="542" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":216_9" to="-217" fromLane="0" toLane="0" via=":216_13_0" dir="l" state="m"/>
    <connection from=":216_13" to="-217" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":216_10" to="542" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":216_11" to="-217" fromLane="0" toLane="1" via=":216_14_0" dir="l" state="m"/>
    <connection from=":216_14" to="-217" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":226_0" to="-227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":226_0" to="-227" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":226_2" to="-638" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":226_2" to="-638" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":231_0" to="547" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":231_1" to="549" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":231_2" to="547" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":231_3" to="549" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":231_4" to="-232" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":231_5" to="583" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_6" to="547" fromLane="0" toLane="0" via=":231_22_0" dir="l" state="m"/>
    <connection from=":231_22" to="547" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":231_7" to="-232" fromLane="0" toLane="1" via=":231_23_0" dir="r" state="m"/>
    <connection from=":231_23" to="-232" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":231_8" to="583" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":231_9" to="547" fromLane="0" toLane="1" via=":231_24_0" dir="l" state="m"/>
    <connection from=":231_24" to="547" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":231_10" to="549" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":231_11" to="-232" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":231_12" to="583" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":231_13" to="549" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":231_14" to="-232" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":231_15" to="583" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":231_16" to="547" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":231_17" to="549" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":231_18" to="-232" fromLane="0" toLane="0" via=":231_25_0" dir="l" state="m"/>
    <connection from=":231_25" to="-232" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":231_19" to="547" fromLane="0" toLane="1" via=":231_26_0" dir="r" state="m"/>
    <connection from=":231_26" to="547" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":231_20" to="549" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":231_21" to="-232" fromLane="0" toLane="1" via=":231_27_0" dir="l" state="m"/>
    <connection from=":231_27" to="-232" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":245_0" to="-246" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":245_1" to="261" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":245_2" to="-246" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":245_3" to="261" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":245_4" to="275" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":245_5" to="-246" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":245_6" to="275" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":245_7" to="-246" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":245_8" to="261" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":245_9" to="275" fromLane="0" toLane="0" via=":245_12_0" dir="l" state="m"/>
    <connection from=":245_12" to="275" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":245_10" to="261" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":245_11" to="275" fromLane="0" toLane="1" via=":245_13_0" dir="l" state="m"/>
    <connection from=":245_13" to="275" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":260_0" to="-261" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260_1" to="388" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260_2" to="390" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260_3" to="-261" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":260_4" to="388" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":260_5" to="390" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":260_6" to="450" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260_7" to="-261" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260_8" to="388" fromLane="0" toLane="0" via=":260_24_0" dir="l" state="m"/>
    <connection from=":260_24" to="388" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260_9" to="450" fromLane="0" toLane="1" via=":260_25_0" dir="r" state="m"/>
    <connection from=":260_25" to="450" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":260_10" to="-261" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":260_11" to="388" fromLane="0" toLane="1" via=":260_26_0" dir="l" state="m"/>
    <connection from=":260_26" to="388" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":260_12" to="390" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260_13" to="450" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260_14" to="-261" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260_15" to="390" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":260_16" to="450" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":260_17" to="-261" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":260_18" to="388" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260_19" to="390" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260_20" to="450" fromLane="0" toLane="0" via=":260_27_0" dir="l" state="m"/>
    <connection from=":260_27" to="450" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260_21" to="388" fromLane="0" toLane="1" via=":260_28_0" dir="r" state="m"/>
    <connection from=":260_28" to="388" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":260_22" to="390" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":260_23" to="450" fromLane="0" toLane="1" via=":260_29_0" dir="l" state="m"/>
    <connection from=":260_29" to="450" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":274_0" to="-275" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_1" to="451" fromLane="0" toLane="0" via=":274_22_0" dir="l" state="m"/>
    <connection from=":274_22" to="451" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":274_2" to="-275" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":274_3" to="451" fromLane="0" toLane="1" via=":274_23_0" dir="l" state="m"/>
    <connection from=":274_23" to="451" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":274_4" to="459" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":274_5" to="465" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_6" to="-275" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":274_7" to="459" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":274_8" to="465" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":274_9" to="-275" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":274_10" to="451" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":274_11" to="459" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_12" to="465" fromLane="0" toLane="0" via=":274_24_0" dir="l" state="m"/>
    <connection from=":274_24" to="465" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":274_13" to="451" fromLane="0" toLane="1" via=":274_25_0" dir="r" state="m"/>
    <connection from=":274_25" to="451" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":274_14" to="459" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":274_15" to="465" fromLane="0" toLane="1" via=":274_26_0" dir="l" state="m"/>
    <connection from=":274_26" to="465" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":274_16" to="-275" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":274_17" to="451" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":274_18" to="459" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":274_19" to="-275" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":274_20" to="451" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":274_21" to="459" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":389_0" to="-390" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":389_1" to="481" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":389_2" to="503" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":389_3" to="-390" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":389_4" to="481" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":389_5" to="503" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":389_6" to="-390" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":389_7" to="481" fromLane="0" toLane="0" via=":389_22_0" dir="l" state="m"/>
    <connection from=":389_22" to="481" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":389_8" to="-390" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":389_9" to="481" fromLane="0" toLane="1" via=":389_23_0" dir="l" state="m"/>
    <connection from=":389_23" to="481" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":389_10" to="503" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":389_11" to="479" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":389_12" to="-390" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":389_13" to="503" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":389_14" to="479" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":389_15" to="-390" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":389_16" to="481" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":389_17" to="503" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":389_18" to="479" fromLane="0" toLane="0" via=":389_24_0" dir="l" state="m"/>
    <connection from=":389_24" to="479" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":389_19" to="481" fromLane="0" toLane="1" via=":389_25_0" dir="r" state="m"/>
    <connection from=":389_25" to="481" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":389_20" to="503" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":389_21" to="479" fromLane="0" toLane="1" via=":389_26_0" dir="l" state="m"/>
    <connection from=":389_26" to="479" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":449_0" to="-451" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":449_0" to="-451" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":46_0" to="-47" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":46_0" to="-47" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":46_2" to="476" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":46_2" to="476" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":464_0" to="513" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":464_1" to="-476" fromLane="0" toLane="0" via=":464_10_0" dir="l" state="m"/>
    <connection from=":464_10" to="-476" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":464_2" to="513" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":464_3" to="-476" fromLane="0" toLane="1" via=":464_11_0" dir="l" state="m"/>
    <connection from=":464_11" to="-476" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":464_4" to="-465" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":464_5" to="513" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":464_6" to="-465" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":464_7" to="513" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":464_8" to="-465" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":464_8" to="-465" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":502_0" to="-503" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":502_0" to="-503" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":502_2" to="628" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":502_2" to="628" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":52_0" to="80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":52_1" to="-53" fromLane="0" toLane="0" via=":52_12_0" dir="l" state="m"/>
    <connection from=":52_12" to="-53" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":52_2" to="80" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":52_3" to="-53" fromLane="0" toLane="1" via=":52_13_0" dir="l" state="m"/>
    <connection from=":52_13" to="-53" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":52_4" to="-76" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":52_5" to="80" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":52_6" to="-76" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":52_7" to="80" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":52_8" to="-53" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":52_9" to="-76" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":52_10" to="-53" fromLane="0" toLane="1" via=":52_14_0" dir="r" state="m"/>
    <connection from=":52_14" to="-53" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":52_11" to="-76" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":541_0" to="-542" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":541_1" to="599" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":541_2" to="605" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":541_3" to="-542" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":541_4" to="599" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":541_5" to="605" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":541_6" to="601" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":541_7" to="-542" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":541_8" to="599" fromLane="0" toLane="0" via=":541_22_0" dir="l" state="m"/>
    <connection from=":541_22" to="599" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":541_9" to="601" fromLane="0" toLane="1" via=":541_23_0" dir="r" state="m"/>
    <connection from=":541_23" to="601" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":541_10" to="-542" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":541_11" to="599" fromLane="0" toLane="1" via=":541_24_0" dir="l" state="m"/>
    <connection from=":541_24" to="599" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":541_12" to="605" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":541_13" to="601" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":541_14" to="-542" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":541_15" to="605" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":541_16" to="601" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":541_17" to="-542" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":541_18" to="605" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":541_19" to="601" fromLane="0" toLane="0" via=":541_25_0" dir="l" state="m"/>
    <connection from=":541_25" to="601" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":541_20" to="605" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":541_21" to="601" fromLane="0" toLane="1" via=":541_26_0" dir="l" state="m"/>
    <connection from=":541_26" to="601" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":548_0" to="-549" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":548_1" to="619" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":548_2" to="-549" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":548_3" to="619" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":548_4" to="-599" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":548_5" to="-549" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":548_6" to="-599" fromLane="0" toLane="1" via=":548_12_0" dir="r" state="m"/>
    <connection from=":548_12" to="-599" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":548_7" to="-549" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":548_8" to="619" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":548_9" to="-599" fromLane="0" toLane="0" via=":548_13_0" dir="l" state="m"/>
    <connection from=":548_13" to="-599" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":548_10" to="619" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":548_11" to="-599" fromLane="0" toLane="1" via=":548_14_0" dir="l" state="m"/>
    <connection from=":548_14" to="-599" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":600_0" to="-601" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":600_1" to="644" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":600_2" to="642" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":600_3" to="-601" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":600_4" to="644" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":600_5" to="642" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":600_6" to="638" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":600_7" to="-601" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":600_8" to="644" fromLane="0" toLane="0" via=":600_24_0" dir="l" state="m"/>
    <connection from=":600_24" to="644" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":600_9" to="638" fromLane="0" toLane="1" via=":600_25_0" dir="r" state="m"/>
    <connection from=":600_25" to="638" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":600_10" to="-601" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":600_11" to="644" fromLane="0" toLane="1" via=":600_26_0" dir="l" state="m"/>
    <connection from=":600_26" to="644" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":600_12" to="642" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":600_13" to="638" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":600_14" to="-601" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":600_15" to="642" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":600_16" to="638" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":600_17" to="-601" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":600_18" to="644" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":600_19" to="642" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":600_20" to="638" fromLane="0" toLane="0" via=":600_27_0" dir="l" state="m"/>
    <connection from=":600_27" to="638" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":600_21" to="644" fromLane="0" toLane="1" via=":600_28_0" dir="r" state="m"/>
    <connection from=":600_28" to="644" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":600_22" to="642" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":600_23" to="638" fromLane="0" toLane="1" via=":600_29_0" dir="l" state="m"/>
    <connection from=":600_29" to="638" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":79_0" to="100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":79_1" to="92" fromLane="0" toLane="0" via=":79_12_0" dir="l" state="m"/>
    <connection from=":79_12" to="92" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":79_2" to="100" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":79_3" to="92" fromLane="0" toLane="1" via=":79_13_0" dir="l" state="m"/>
    <connection from=":79_13" to="92" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":79_4" to="-80" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":79_5" to="100" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":79_6" to="-80" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":79_7" to="100" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":79_8" to="92" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":79_9" to="-80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":79_10" to="92" fromLane="0" toLane="1" via=":79_14_0" dir="r" state="m"/>
    <connection from=":79_14" to="92" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":79_11" to="-80" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":83_0" to="-87" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":83_1" to="-84" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":83_2" to="200" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":83_3" to="-87" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":83_4" to="-84" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":83_5" to="200" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":83_6" to="-87" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":83_7" to="-84" fromLane="0" toLane="0" via=":83_20_0" dir="l" state="m"/>
    <connection from=":83_20" to="-84" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":83_8" to="-87" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":83_9" to="-84" fromLane="0" toLane="1" via=":83_21_0" dir="l" state="m"/>
    <connection from=":83_21" to="-84" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":83_10" to="122" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":83_11" to="-87" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":83_12" to="122" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":83_13" to="-87" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":83_14" to="-84" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":83_15" to="200" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":83_16" to="122" fromLane="0" toLane="0" via=":83_22_0" dir="l" state="m"/>
    <connection from=":83_22" to="122" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":83_17" to="-84" fromLane="0" toLane="1" via=":83_23_0" dir="r" state="m"/>
    <connection from=":83_23" to="-84" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":83_18" to="200" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":83_19" to="122" fromLane="0" toLane="1" via=":83_24_0" dir="l" state="m"/>
    <connection from=":83_24" to="122" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":91_0" to="-92" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_1" to="217" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_2" to="227" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_3" to="-92" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":91_4" to="217" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":91_5" to="227" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":91_6" to="209" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_7" to="-92" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_8" to="217" fromLane="0" toLane="0" via=":91_22_0" dir="l" state="m"/>
    <connection from=":91_22" to="217" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_9" to="209" fromLane="0" toLane="1" via=":91_23_0" dir="r" state="m"/>
    <connection from=":91_23" to="209" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":91_10" to="-92" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":91_11" to="217" fromLane="0" toLane="1" via=":91_24_0" dir="l" state="m"/>
    <connection from=":91_24" to="217" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":91_12" to="209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_13" to="-92" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_14" to="209" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":91_15" to="-92" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":91_16" to="217" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":91_17" to="227" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":91_18" to="209" fromLane="0" toLane="0" via=":91_25_0" dir="l" state="m"/>
    <connection from=":91_25" to="209" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":91_19" to="217" fromLane="0" toLane="1" via=":91_26_0" dir="r" state="m"/>
    <connection from=":91_26" to="217" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":91_20" to="227" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":91_21" to="209" fromLane="0" toLane="1" via=":91_27_0" dir="l" state="m"/>
    <connection from=":91_27" to="209" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":99_0" to="232" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":99_1" to="228" fromLane="0" toLane="0" via=":99_10_0" dir="l" state="m"/>
    <connection from=":99_10" to="228" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":99_2" to="232" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":99_3" to="228" fromLane="0" toLane="1" via=":99_11_0" dir="l" state="m"/>
    <connection from=":99_11" to="228" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":99_4" to="-100" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":99_5" to="232" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":99_6" to="-100" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":99_7" to="232" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":99_8" to="-100" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":99_8" to="-100" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
