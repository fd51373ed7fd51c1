<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24 11:51:25 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/tmp/tmp4y21vcoc/raw.nod.xml"/>
        <edge-files value="/tmp/tmp4y21vcoc/raw.edg.xml"/>
        <connection-files value="/tmp/tmp4y21vcoc/xpmarl.con.xml"/>
    </input>

    <output>
        <output-file value="/tmp/tmp4y21vcoc/net.xml"/>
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

    <location netOffset="10.00,8.66" convBoundary="0.00,0.00,20.00,17.32" origBoundary="-10.00,-8.66,10.00,8.66" projParameter="!"/>

    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="1.00" length="1.17" width="0.15" shape="13.27,8.88 13.13,8.89 13.00,8.91 12.88,8.95 12.77,9.00 12.66,9.06 12.56,9.13 12.47,9.22 12.38,9.33 12.31,9.44"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="1.00" length="1.65" width="0.15" shape="13.27,8.88 13.08,8.88 12.89,8.85 12.72,8.80 12.56,8.73 12.41,8.64 12.27,8.54 12.14,8.41 12.02,8.27 11.92,8.10"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" speed="1.00" length="1.33" width="0.15" shape="13.27,8.73 13.12,8.74 12.97,8.77 12.83,8.81 12.70,8.86 12.58,8.93 12.46,9.02 12.36,9.12 12.26,9.23 12.18,9.37"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="1.00" length="1.49" width="0.15" shape="13.27,8.73 13.10,8.73 12.93,8.70 12.77,8.66 12.63,8.60 12.49,8.52 12.37,8.42 12.25,8.31 12.14,8.18 12.05,8.03"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="1.00" length="1.17" width="0.15" shape="12.31,7.88 12.38,7.99 12.47,8.10 12.56,8.19 12.66,8.26 12.76,8.32 12.88,8.37 13.00,8.41 13.13,8.43 13.27,8.44"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="1.00" length="0.56" width="0.15" shape="12.31,7.88 12.40,8.05 12.46,8.23 12.51,8.40"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" speed="1.00" length="1.33" width="0.15" shape="12.18,7.95 12.26,8.09 12.36,8.20 12.46,8.30 12.57,8.39 12.70,8.46 12.83,8.51 12.97,8.55 13.12,8.58 13.27,8.59"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="1.00" length="0.51" width="0.15" shape="12.18,7.95 12.26,8.11 12.32,8.27 12.36,8.42"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="12.51,8.40 12.53,8.57 12.53,8.75 12.51,8.92 12.46,9.09 12.40,9.27 12.31,9.44"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="1.00" length="0.98" width="0.15" shape="12.36,8.42 12.38,8.58 12.38,8.74 12.36,8.90 12.32,9.05 12.26,9.21 12.18,9.37"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="1.00" length="1.17" width="0.15" shape="11.92,9.22 11.98,9.09 12.03,8.97 12.06,8.85 12.08,8.72 12.08,8.60 12.06,8.47 12.03,8.35 11.98,8.23 11.92,8.10"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="1.00" length="1.65" width="0.15" shape="11.92,9.22 12.02,9.05 12.14,8.91 12.27,8.78 12.41,8.68 12.56,8.59 12.72,8.52 12.89,8.47 13.08,8.44 13.27,8.44"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" speed="1.00" length="1.33" width="0.15" shape="12.05,9.29 12.12,9.15 12.17,9.01 12.21,8.87 12.23,8.73 12.23,8.59 12.21,8.45 12.17,8.31 12.12,8.17 12.05,8.03"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="1.00" length="1.49" width="0.15" shape="12.05,9.29 12.14,9.14 12.25,9.01 12.37,8.90 12.49,8.80 12.63,8.72 12.77,8.66 12.93,8.62 13.10,8.59 13.27,8.59"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="1.00" length="1.17" width="0.15" shape="11.44,11.61 11.37,11.50 11.28,11.39 11.19,11.30 11.09,11.23 10.99,11.17 10.87,11.12 10.75,11.08 10.62,11.06 10.48,11.05"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" speed="1.00" length="0.56" width="0.15" shape="11.44,11.61 11.35,11.44 11.29,11.26 11.24,11.09"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="1.00" length="1.33" width="0.15" shape="11.57,11.54 11.49,11.40 11.39,11.29 11.29,11.19 11.18,11.10 11.05,11.03 10.92,10.98 10.78,10.94 10.63,10.91 10.48,10.90"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="1.00" length="0.51" width="0.15" shape="11.57,11.54 11.49,11.38 11.43,11.22 11.39,11.07"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="11.24,11.09 11.22,10.92 11.22,10.74 11.24,10.57 11.29,10.40 11.35,10.22 11.44,10.05"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" speed="1.00" length="0.98" width="0.15" shape="11.39,11.07 11.37,10.91 11.37,10.75 11.39,10.59 11.43,10.44 11.49,10.28 11.57,10.12"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="1.00" length="1.17" width="0.15" shape="11.83,10.27 11.77,10.40 11.72,10.52 11.69,10.64 11.67,10.77 11.67,10.89 11.69,11.02 11.72,11.14 11.77,11.26 11.83,11.39"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="1.00" length="1.65" width="0.15" shape="11.83,10.27 11.73,10.44 11.61,10.58 11.48,10.71 11.34,10.81 11.19,10.90 11.03,10.97 10.86,11.02 10.67,11.05 10.48,11.05"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="1.00" length="1.33" width="0.15" shape="11.70,10.20 11.63,10.34 11.58,10.48 11.54,10.62 11.52,10.76 11.52,10.90 11.54,11.04 11.58,11.18 11.63,11.32 11.70,11.46"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" speed="1.00" length="1.49" width="0.15" shape="11.70,10.20 11.61,10.35 11.50,10.48 11.38,10.59 11.26,10.69 11.12,10.77 10.98,10.83 10.82,10.87 10.65,10.90 10.48,10.90"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="1.00" length="1.17" width="0.15" shape="10.48,10.61 10.62,10.60 10.75,10.58 10.87,10.54 10.98,10.49 11.09,10.43 11.19,10.36 11.28,10.27 11.37,10.16 11.44,10.05"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" speed="1.00" length="1.65" width="0.15" shape="10.48,10.61 10.67,10.61 10.86,10.64 11.03,10.69 11.19,10.76 11.34,10.85 11.48,10.95 11.61,11.08 11.73,11.22 11.83,11.39"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" speed="1.00" length="1.33" width="0.15" shape="10.48,10.76 10.63,10.75 10.78,10.72 10.92,10.68 11.05,10.63 11.17,10.56 11.29,10.47 11.39,10.37 11.49,10.26 11.57,10.12"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" speed="1.00" length="1.49" width="0.15" shape="10.48,10.76 10.65,10.76 10.82,10.79 10.98,10.83 11.12,10.89 11.26,10.97 11.38,11.07 11.50,11.18 11.61,11.31 11.70,11.46"/>
    </edge>
    <edge id=":B3_0" function="internal">
        <lane id=":B3_0_0" index="0" speed="1.00" length="1.17" width="0.15" shape="9.52,11.05 9.38,11.06 9.25,11.08 9.13,11.12 9.01,11.17 8.91,11.23 8.81,11.30 8.72,11.39 8.63,11.50 8.56,11.61"/>
    </edge>
    <edge id=":B3_1" function="internal">
        <lane id=":B3_1_0" index="0" speed="1.00" length="0.56" width="0.15" shape="9.52,11.05 9.33,11.05 9.14,11.02 8.97,10.97"/>
    </edge>
    <edge id=":B3_2" function="internal">
        <lane id=":B3_2_0" index="0" speed="1.00" length="1.33" width="0.15" shape="9.52,10.90 9.37,10.91 9.22,10.94 9.08,10.98 8.95,11.03 8.82,11.10 8.71,11.19 8.61,11.29 8.51,11.40 8.43,11.54"/>
    </edge>
    <edge id=":B3_3" function="internal">
        <lane id=":B3_3_0" index="0" speed="1.00" length="0.51" width="0.15" shape="9.52,10.90 9.35,10.90 9.18,10.87 9.02,10.83"/>
    </edge>
    <edge id=":B3_12" function="internal">
        <lane id=":B3_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="8.97,10.97 8.81,10.90 8.66,10.81 8.52,10.71 8.39,10.58 8.27,10.44 8.17,10.27"/>
    </edge>
    <edge id=":B3_13" function="internal">
        <lane id=":B3_13_0" index="0" speed="1.00" length="0.98" width="0.15" shape="9.02,10.83 8.88,10.77 8.74,10.69 8.62,10.59 8.50,10.48 8.39,10.35 8.30,10.20"/>
    </edge>
    <edge id=":B3_4" function="internal">
        <lane id=":B3_4_0" index="0" speed="1.00" length="1.17" width="0.15" shape="8.56,10.05 8.63,10.16 8.72,10.27 8.81,10.36 8.91,10.43 9.02,10.49 9.13,10.54 9.25,10.58 9.38,10.60 9.52,10.61"/>
    </edge>
    <edge id=":B3_5" function="internal">
        <lane id=":B3_5_0" index="0" speed="1.00" length="1.65" width="0.15" shape="8.56,10.05 8.65,10.22 8.71,10.40 8.76,10.57 8.78,10.74 8.78,10.92 8.76,11.09 8.71,11.26 8.65,11.44 8.56,11.61"/>
    </edge>
    <edge id=":B3_6" function="internal">
        <lane id=":B3_6_0" index="0" speed="1.00" length="1.33" width="0.15" shape="8.43,10.12 8.51,10.26 8.61,10.37 8.71,10.47 8.83,10.56 8.95,10.63 9.08,10.68 9.22,10.72 9.37,10.75 9.52,10.76"/>
    </edge>
    <edge id=":B3_7" function="internal">
        <lane id=":B3_7_0" index="0" speed="1.00" length="1.49" width="0.15" shape="8.43,10.12 8.51,10.28 8.57,10.44 8.61,10.59 8.63,10.75 8.63,10.91 8.61,11.07 8.57,11.22 8.51,11.38 8.43,11.54"/>
    </edge>
    <edge id=":B3_8" function="internal">
        <lane id=":B3_8_0" index="0" speed="1.00" length="1.17" width="0.15" shape="8.17,11.39 8.23,11.26 8.28,11.14 8.31,11.02 8.33,10.89 8.33,10.77 8.31,10.64 8.28,10.52 8.23,10.40 8.17,10.27"/>
    </edge>
    <edge id=":B3_9" function="internal">
        <lane id=":B3_9_0" index="0" speed="1.00" length="1.65" width="0.15" shape="8.17,11.39 8.27,11.22 8.39,11.08 8.52,10.95 8.66,10.85 8.81,10.76 8.97,10.69 9.14,10.64 9.33,10.61 9.52,10.61"/>
    </edge>
    <edge id=":B3_10" function="internal">
        <lane id=":B3_10_0" index="0" speed="1.00" length="1.33" width="0.15" shape="8.30,11.46 8.37,11.32 8.42,11.18 8.46,11.04 8.48,10.90 8.48,10.76 8.46,10.62 8.42,10.48 8.37,10.34 8.30,10.20"/>
    </edge>
    <edge id=":B3_11" function="internal">
        <lane id=":B3_11_0" index="0" speed="1.00" length="1.49" width="0.15" shape="8.30,11.46 8.39,11.31 8.50,11.18 8.62,11.07 8.74,10.97 8.88,10.89 9.02,10.83 9.18,10.79 9.35,10.76 9.52,10.76"/>
    </edge>
    <edge id=":B4_0" function="internal">
        <lane id=":B4_0_0" index="0" speed="1.00" length="1.17" width="0.15" shape="7.69,9.44 7.62,9.33 7.53,9.22 7.44,9.13 7.34,9.06 7.23,9.00 7.12,8.95 7.00,8.91 6.87,8.89 6.73,8.88"/>
    </edge>
    <edge id=":B4_1" function="internal">
        <lane id=":B4_1_0" index="0" speed="1.00" length="1.65" width="0.15" shape="7.69,9.44 7.60,9.27 7.54,9.09 7.49,8.92 7.47,8.75 7.47,8.57 7.49,8.40 7.54,8.23 7.60,8.05 7.69,7.88"/>
    </edge>
    <edge id=":B4_2" function="internal">
        <lane id=":B4_2_0" index="0" speed="1.00" length="1.33" width="0.15" shape="7.82,9.37 7.74,9.23 7.64,9.12 7.54,9.02 7.42,8.93 7.30,8.86 7.17,8.81 7.03,8.77 6.88,8.74 6.73,8.73"/>
    </edge>
    <edge id=":B4_3" function="internal">
        <lane id=":B4_3_0" index="0" speed="1.00" length="1.49" width="0.15" shape="7.82,9.37 7.74,9.21 7.68,9.05 7.64,8.90 7.62,8.74 7.62,8.58 7.64,8.42 7.68,8.27 7.74,8.11 7.82,7.95"/>
    </edge>
    <edge id=":B4_4" function="internal">
        <lane id=":B4_4_0" index="0" speed="1.00" length="1.17" width="0.15" shape="8.08,8.10 8.02,8.23 7.97,8.35 7.94,8.47 7.92,8.60 7.92,8.72 7.94,8.85 7.97,8.97 8.02,9.09 8.08,9.22"/>
    </edge>
    <edge id=":B4_5" function="internal">
        <lane id=":B4_5_0" index="0" speed="1.00" length="1.65" width="0.15" shape="8.08,8.10 7.98,8.27 7.86,8.41 7.73,8.54 7.59,8.64 7.44,8.73 7.28,8.80 7.11,8.85 6.92,8.88 6.73,8.88"/>
    </edge>
    <edge id=":B4_6" function="internal">
        <lane id=":B4_6_0" index="0" speed="1.00" length="1.33" width="0.15" shape="7.95,8.03 7.88,8.17 7.83,8.31 7.79,8.45 7.77,8.59 7.77,8.73 7.79,8.87 7.83,9.01 7.88,9.15 7.95,9.29"/>
    </edge>
    <edge id=":B4_7" function="internal">
        <lane id=":B4_7_0" index="0" speed="1.00" length="1.49" width="0.15" shape="7.95,8.03 7.86,8.18 7.75,8.31 7.63,8.42 7.51,8.52 7.37,8.60 7.23,8.66 7.07,8.70 6.90,8.73 6.73,8.73"/>
    </edge>
    <edge id=":B4_8" function="internal">
        <lane id=":B4_8_0" index="0" speed="1.00" length="1.17" width="0.15" shape="6.73,8.44 6.87,8.43 7.00,8.41 7.12,8.37 7.24,8.32 7.34,8.26 7.44,8.19 7.53,8.10 7.62,7.99 7.69,7.88"/>
    </edge>
    <edge id=":B4_9" function="internal">
        <lane id=":B4_9_0" index="0" speed="1.00" length="0.56" width="0.15" shape="6.73,8.44 6.92,8.44 7.11,8.47 7.28,8.52"/>
    </edge>
    <edge id=":B4_10" function="internal">
        <lane id=":B4_10_0" index="0" speed="1.00" length="1.33" width="0.15" shape="6.73,8.59 6.88,8.58 7.03,8.55 7.17,8.51 7.30,8.46 7.43,8.39 7.54,8.30 7.64,8.20 7.74,8.09 7.82,7.95"/>
    </edge>
    <edge id=":B4_11" function="internal">
        <lane id=":B4_11_0" index="0" speed="1.00" length="0.51" width="0.15" shape="6.73,8.59 6.90,8.59 7.07,8.62 7.23,8.66"/>
    </edge>
    <edge id=":B4_12" function="internal">
        <lane id=":B4_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="7.28,8.52 7.44,8.59 7.59,8.68 7.73,8.78 7.86,8.91 7.98,9.05 8.08,9.22"/>
    </edge>
    <edge id=":B4_13" function="internal">
        <lane id=":B4_13_0" index="0" speed="1.00" length="0.98" width="0.15" shape="7.23,8.66 7.37,8.72 7.51,8.80 7.63,8.90 7.75,9.01 7.86,9.14 7.95,9.29"/>
    </edge>
    <edge id=":B5_0" function="internal">
        <lane id=":B5_0_0" index="0" speed="1.00" length="1.17" width="0.15" shape="9.52,6.72 9.38,6.73 9.25,6.75 9.13,6.79 9.01,6.84 8.91,6.90 8.81,6.97 8.72,7.06 8.63,7.17 8.56,7.28"/>
    </edge>
    <edge id=":B5_1" function="internal">
        <lane id=":B5_1_0" index="0" speed="1.00" length="0.56" width="0.15" shape="9.52,6.72 9.33,6.72 9.14,6.69 8.97,6.64"/>
    </edge>
    <edge id=":B5_2" function="internal">
        <lane id=":B5_2_0" index="0" speed="1.00" length="1.33" width="0.15" shape="9.52,6.58 9.37,6.58 9.22,6.61 9.08,6.65 8.95,6.70 8.82,6.77 8.71,6.86 8.61,6.96 8.51,7.07 8.43,7.21"/>
    </edge>
    <edge id=":B5_3" function="internal">
        <lane id=":B5_3_0" index="0" speed="1.00" length="0.51" width="0.15" shape="9.52,6.58 9.35,6.57 9.18,6.54 9.02,6.50"/>
    </edge>
    <edge id=":B5_12" function="internal">
        <lane id=":B5_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="8.97,6.64 8.81,6.57 8.66,6.48 8.52,6.38 8.39,6.25 8.27,6.11 8.17,5.94"/>
    </edge>
    <edge id=":B5_13" function="internal">
        <lane id=":B5_13_0" index="0" speed="1.00" length="0.98" width="0.15" shape="9.02,6.50 8.88,6.44 8.74,6.36 8.62,6.26 8.50,6.15 8.39,6.02 8.30,5.87"/>
    </edge>
    <edge id=":B5_4" function="internal">
        <lane id=":B5_4_0" index="0" speed="1.00" length="1.17" width="0.15" shape="8.56,5.72 8.63,5.83 8.72,5.94 8.81,6.03 8.91,6.10 9.02,6.16 9.13,6.21 9.25,6.25 9.38,6.27 9.52,6.28"/>
    </edge>
    <edge id=":B5_5" function="internal">
        <lane id=":B5_5_0" index="0" speed="1.00" length="1.65" width="0.15" shape="8.56,5.72 8.65,5.89 8.71,6.07 8.76,6.24 8.78,6.41 8.78,6.59 8.76,6.76 8.71,6.93 8.65,7.11 8.56,7.28"/>
    </edge>
    <edge id=":B5_6" function="internal">
        <lane id=":B5_6_0" index="0" speed="1.00" length="1.33" width="0.15" shape="8.43,5.79 8.51,5.93 8.61,6.04 8.71,6.14 8.83,6.23 8.95,6.30 9.08,6.35 9.22,6.39 9.37,6.42 9.52,6.42"/>
    </edge>
    <edge id=":B5_7" function="internal">
        <lane id=":B5_7_0" index="0" speed="1.00" length="1.49" width="0.15" shape="8.43,5.79 8.51,5.95 8.57,6.11 8.61,6.26 8.63,6.42 8.63,6.58 8.61,6.74 8.57,6.89 8.51,7.05 8.43,7.21"/>
    </edge>
    <edge id=":B5_8" function="internal">
        <lane id=":B5_8_0" index="0" speed="1.00" length="1.17" width="0.15" shape="8.17,7.06 8.23,6.93 8.28,6.81 8.31,6.69 8.33,6.56 8.33,6.44 8.31,6.31 8.28,6.19 8.23,6.07 8.17,5.94"/>
    </edge>
    <edge id=":B5_9" function="internal">
        <lane id=":B5_9_0" index="0" speed="1.00" length="1.65" width="0.15" shape="8.17,7.06 8.27,6.89 8.39,6.75 8.52,6.62 8.66,6.52 8.81,6.43 8.97,6.36 9.14,6.31 9.33,6.28 9.52,6.28"/>
    </edge>
    <edge id=":B5_10" function="internal">
        <lane id=":B5_10_0" index="0" speed="1.00" length="1.33" width="0.15" shape="8.30,7.13 8.37,6.99 8.42,6.85 8.46,6.71 8.48,6.57 8.48,6.43 8.46,6.29 8.42,6.15 8.37,6.01 8.30,5.87"/>
    </edge>
    <edge id=":B5_11" function="internal">
        <lane id=":B5_11_0" index="0" speed="1.00" length="1.49" width="0.15" shape="8.30,7.13 8.39,6.98 8.50,6.85 8.62,6.74 8.74,6.64 8.88,6.56 9.02,6.50 9.18,6.46 9.35,6.43 9.52,6.42"/>
    </edge>
    <edge id=":B6_0" function="internal">
        <lane id=":B6_0_0" index="0" speed="1.00" length="1.17" width="0.15" shape="11.44,7.28 11.37,7.17 11.28,7.06 11.19,6.97 11.09,6.90 10.99,6.84 10.87,6.79 10.75,6.75 10.62,6.73 10.48,6.72"/>
    </edge>
    <edge id=":B6_1" function="internal">
        <lane id=":B6_1_0" index="0" speed="1.00" length="0.56" width="0.15" shape="11.44,7.28 11.35,7.11 11.29,6.93 11.24,6.76"/>
    </edge>
    <edge id=":B6_2" function="internal">
        <lane id=":B6_2_0" index="0" speed="1.00" length="1.33" width="0.15" shape="11.57,7.21 11.49,7.07 11.39,6.96 11.29,6.86 11.18,6.77 11.05,6.70 10.92,6.65 10.78,6.61 10.63,6.58 10.48,6.58"/>
    </edge>
    <edge id=":B6_3" function="internal">
        <lane id=":B6_3_0" index="0" speed="1.00" length="0.51" width="0.15" shape="11.57,7.21 11.49,7.05 11.43,6.89 11.39,6.74"/>
    </edge>
    <edge id=":B6_12" function="internal">
        <lane id=":B6_12_0" index="0" speed="1.00" length="1.09" width="0.15" shape="11.24,6.76 11.22,6.59 11.22,6.41 11.24,6.24 11.29,6.07 11.35,5.89 11.44,5.72"/>
    </edge>
    <edge id=":B6_13" function="internal">
        <lane id=":B6_13_0" index="0" speed="1.00" length="0.98" width="0.15" shape="11.39,6.74 11.37,6.58 11.37,6.42 11.39,6.26 11.43,6.11 11.49,5.95 11.57,5.79"/>
    </edge>
    <edge id=":B6_4" function="internal">
        <lane id=":B6_4_0" index="0" speed="1.00" length="1.17" width="0.15" shape="11.83,5.94 11.77,6.07 11.72,6.19 11.69,6.31 11.67,6.44 11.67,6.56 11.69,6.69 11.72,6.81 11.77,6.93 11.83,7.06"/>
    </edge>
    <edge id=":B6_5" function="internal">
        <lane id=":B6_5_0" index="0" speed="1.00" length="1.65" width="0.15" shape="11.83,5.94 11.73,6.11 11.61,6.25 11.48,6.38 11.34,6.48 11.19,6.57 11.03,6.64 10.86,6.69 10.67,6.72 10.48,6.72"/>
    </edge>
    <edge id=":B6_6" function="internal">
        <lane id=":B6_6_0" index="0" speed="1.00" length="1.33" width="0.15" shape="11.70,5.87 11.63,6.01 11.58,6.15 11.54,6.29 11.52,6.43 11.52,6.57 11.54,6.71 11.58,6.85 11.63,6.99 11.70,7.13"/>
    </edge>
    <edge id=":B6_7" function="internal">
        <lane id=":B6_7_0" index="0" speed="1.00" length="1.49" width="0.15" shape="11.70,5.87 11.61,6.02 11.50,6.15 11.38,6.26 11.26,6.36 11.12,6.44 10.98,6.50 10.82,6.54 10.65,6.57 10.48,6.58"/>
    </edge>
    <edge id=":B6_8" function="internal">
        <lane id=":B6_8_0" index="0" speed="1.00" length="1.17" width="0.15" shape="10.48,6.28 10.62,6.27 10.75,6.25 10.87,6.21 10.98,6.16 11.09,6.10 11.19,6.03 11.28,5.94 11.37,5.83 11.44,5.72"/>
    </edge>
    <edge id=":B6_9" function="internal">
        <lane id=":B6_9_0" index="0" speed="1.00" length="1.65" width="0.15" shape="10.48,6.28 10.67,6.28 10.86,6.31 11.03,6.36 11.19,6.43 11.34,6.52 11.48,6.62 11.61,6.75 11.73,6.89 11.83,7.06"/>
    </edge>
    <edge id=":B6_10" function="internal">
        <lane id=":B6_10_0" index="0" speed="1.00" length="1.33" width="0.15" shape="10.48,6.42 10.63,6.42 10.78,6.39 10.92,6.35 11.05,6.30 11.17,6.23 11.29,6.14 11.39,6.04 11.49,5.93 11.57,5.79"/>
    </edge>
    <edge id=":B6_11" function="internal">
        <lane id=":B6_11_0" index="0" speed="1.00" length="1.49" width="0.15" shape="10.48,6.42 10.65,6.43 10.82,6.46 10.98,6.50 11.12,6.56 11.26,6.64 11.38,6.74 11.50,6.85 11.61,6.98 11.70,7.13"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="1.00" length="1.54" width="0.15" shape="15.77,8.88 15.56,8.89 15.38,8.92 15.24,8.97 15.12,9.04 15.02,9.13 14.93,9.25 14.84,9.39 14.74,9.55 14.64,9.74"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="1.00" length="1.89" width="0.15" shape="15.77,8.88 13.88,8.88"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" speed="1.00" length="0.72" width="0.15" shape="15.77,8.88 15.49,8.87 15.26,8.84 15.07,8.78"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="1.00" length="0.75" width="0.15" shape="15.77,8.73 15.54,8.74 15.34,8.77 15.18,8.83 15.05,8.90"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="1.00" length="1.89" width="0.15" shape="15.77,8.73 13.88,8.73"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="1.00" length="0.83" width="0.15" shape="15.77,8.73 15.51,8.73 15.30,8.69 15.12,8.64 14.98,8.56"/>
    </edge>
    <edge id=":C1_20" function="internal">
        <lane id=":C1_20_0" index="0" speed="1.00" length="1.30" width="0.15" shape="15.07,8.78 14.90,8.70 14.77,8.59 14.64,8.44 14.52,8.27 14.39,8.05 14.25,7.80"/>
    </edge>
    <edge id=":C1_21" function="internal">
        <lane id=":C1_21_0" index="0" speed="1.00" length="0.95" width="0.15" shape="15.05,8.90 14.94,9.00 14.83,9.12 14.73,9.27 14.63,9.46 14.51,9.67"/>
    </edge>
    <edge id=":C1_22" function="internal">
        <lane id=":C1_22_0" index="0" speed="1.00" length="1.04" width="0.15" shape="14.98,8.56 14.85,8.45 14.74,8.32 14.63,8.16 14.51,7.96 14.38,7.73"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="1.00" length="1.54" width="0.15" shape="14.64,7.58 14.74,7.77 14.84,7.93 14.93,8.07 15.02,8.19 15.12,8.28 15.24,8.35 15.38,8.40 15.56,8.43 15.77,8.44"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="1.00" length="2.28" width="0.15" shape="14.64,7.58 14.76,7.82 14.85,8.06 14.91,8.30 14.94,8.54 14.94,8.78 14.91,9.02 14.85,9.26 14.76,9.50 14.64,9.74"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="1.00" length="2.08" width="0.15" shape="14.64,7.58 14.77,7.85 14.86,8.09 14.89,8.30 14.86,8.48 14.77,8.63 14.64,8.74 14.44,8.82 14.19,8.87 13.88,8.88"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="1.00" length="1.70" width="0.15" shape="14.51,7.65 14.63,7.86 14.73,8.05 14.83,8.20 14.94,8.32 15.05,8.42 15.18,8.49 15.34,8.55 15.54,8.58 15.77,8.59"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" speed="1.00" length="2.12" width="0.15" shape="14.51,7.65 14.62,7.88 14.71,8.10 14.76,8.32 14.79,8.55 14.79,8.77 14.76,9.00 14.71,9.22 14.62,9.44 14.51,9.67"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="1.00" length="1.72" width="0.15" shape="14.51,7.65 14.62,7.88 14.69,8.08 14.71,8.25 14.69,8.40 14.62,8.52 14.51,8.61 14.34,8.68 14.13,8.72 13.88,8.73"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="1.00" length="1.89" width="0.15" shape="13.88,8.44 15.77,8.44"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="1.00" length="0.78" width="0.15" shape="13.88,8.44 14.19,8.45 14.44,8.50 14.64,8.58"/>
    </edge>
    <edge id=":C1_14" function="internal">
        <lane id=":C1_14_0" index="0" speed="1.00" length="1.89" width="0.15" shape="13.88,8.59 15.77,8.59"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="1.00" length="0.64" width="0.15" shape="13.88,8.59 14.13,8.60 14.34,8.64 14.51,8.71"/>
    </edge>
    <edge id=":C1_23" function="internal">
        <lane id=":C1_23_0" index="0" speed="1.00" length="1.30" width="0.15" shape="14.64,8.58 14.77,8.69 14.86,8.84 14.89,9.02 14.86,9.23 14.77,9.47 14.64,9.74"/>
    </edge>
    <edge id=":C1_24" function="internal">
        <lane id=":C1_24_0" index="0" speed="1.00" length="1.08" width="0.15" shape="14.51,8.71 14.62,8.80 14.69,8.92 14.71,9.07 14.69,9.24 14.62,9.44 14.51,9.67"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="14.25,9.52 14.34,9.33 14.42,9.14 14.47,8.95 14.49,8.76 14.49,8.56 14.47,8.37 14.42,8.18 14.34,7.99 14.25,7.80"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="1.00" length="2.02" width="0.15" shape="14.25,9.52 14.39,9.27 14.52,9.05 14.64,8.88 14.77,8.73 14.90,8.62 15.07,8.54 15.26,8.48 15.49,8.45 15.77,8.44"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="1.00" length="1.96" width="0.15" shape="14.38,9.59 14.48,9.38 14.56,9.18 14.61,8.97 14.64,8.76 14.64,8.56 14.61,8.35 14.56,8.14 14.48,7.94 14.38,7.73"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="1.00" length="1.86" width="0.15" shape="14.38,9.59 14.51,9.36 14.63,9.16 14.74,9.00 14.85,8.87 14.98,8.76 15.12,8.68 15.30,8.63 15.51,8.59 15.77,8.59"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="1.00" length="1.54" width="0.15" shape="12.69,13.77 12.58,13.59 12.46,13.45 12.35,13.35 12.23,13.29 12.10,13.24 11.96,13.22 11.79,13.21 11.60,13.21 11.38,13.21"/>
    </edge>
    <edge id=":C2_1" function="internal">
        <lane id=":C2_1_0" index="0" speed="1.00" length="1.89" width="0.15" shape="12.69,13.77 11.74,12.13"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="1.00" length="0.72" width="0.15" shape="12.69,13.77 12.56,13.52 12.47,13.30 12.42,13.11"/>
    </edge>
    <edge id=":C2_3" function="internal">
        <lane id=":C2_3_0" index="0" speed="1.00" length="0.75" width="0.15" shape="12.82,13.70 12.69,13.50 12.57,13.34 12.45,13.23 12.32,13.15"/>
    </edge>
    <edge id=":C2_4" function="internal">
        <lane id=":C2_4_0" index="0" speed="1.00" length="1.89" width="0.15" shape="12.82,13.70 11.87,12.06"/>
    </edge>
    <edge id=":C2_5" function="internal">
        <lane id=":C2_5_0" index="0" speed="1.00" length="0.66" width="0.15" shape="12.82,13.70 12.70,13.47 12.62,13.27 12.58,13.09"/>
    </edge>
    <edge id=":C2_20" function="internal">
        <lane id=":C2_20_0" index="0" speed="1.00" length="1.30" width="0.15" shape="12.42,13.11 12.42,12.93 12.45,12.75 12.51,12.57 12.60,12.38 12.72,12.16 12.86,11.91"/>
    </edge>
    <edge id=":C2_21" function="internal">
        <lane id=":C2_21_0" index="0" speed="1.00" length="0.95" width="0.15" shape="12.32,13.15 12.18,13.10 12.02,13.08 11.83,13.07 11.62,13.06 11.38,13.06"/>
    </edge>
    <edge id=":C2_22" function="internal">
        <lane id=":C2_22_0" index="0" speed="1.00" length="1.20" width="0.15" shape="12.58,13.09 12.57,12.92 12.60,12.76 12.66,12.59 12.75,12.41 12.86,12.21 12.99,11.98"/>
    </edge>
    <edge id=":C2_6" function="internal">
        <lane id=":C2_6_0" index="0" speed="1.00" length="1.54" width="0.15" shape="13.25,12.13 13.14,12.32 13.05,12.49 12.97,12.64 12.92,12.77 12.89,12.91 12.89,13.04 12.92,13.19 12.98,13.36 13.08,13.55"/>
    </edge>
    <edge id=":C2_7" function="internal">
        <lane id=":C2_7_0" index="0" speed="1.00" length="2.28" width="0.15" shape="13.25,12.13 13.11,12.36 12.95,12.56 12.77,12.73 12.58,12.88 12.37,13.00 12.14,13.09 11.90,13.16 11.65,13.20 11.38,13.21"/>
    </edge>
    <edge id=":C2_8" function="internal">
        <lane id=":C2_8_0" index="0" speed="1.00" length="2.08" width="0.15" shape="13.25,12.13 13.09,12.39 12.92,12.58 12.75,12.71 12.58,12.78 12.42,12.78 12.25,12.71 12.08,12.58 11.91,12.39 11.74,12.13"/>
    </edge>
    <edge id=":C2_9" function="internal">
        <lane id=":C2_9_0" index="0" speed="1.00" length="1.70" width="0.15" shape="13.12,12.06 13.00,12.27 12.90,12.45 12.82,12.62 12.76,12.77 12.73,12.91 12.73,13.07 12.77,13.23 12.84,13.41 12.95,13.62"/>
    </edge>
    <edge id=":C2_10" function="internal">
        <lane id=":C2_10_0" index="0" speed="1.00" length="2.12" width="0.15" shape="13.12,12.06 12.99,12.27 12.84,12.46 12.67,12.62 12.49,12.75 12.30,12.87 12.09,12.95 11.87,13.02 11.63,13.05 11.38,13.06"/>
    </edge>
    <edge id=":C2_11" function="internal">
        <lane id=":C2_11_0" index="0" speed="1.00" length="1.72" width="0.15" shape="13.12,12.06 12.99,12.27 12.85,12.43 12.71,12.54 12.57,12.59 12.43,12.59 12.29,12.54 12.15,12.43 12.01,12.27 11.87,12.06"/>
    </edge>
    <edge id=":C2_12" function="internal">
        <lane id=":C2_12_0" index="0" speed="1.00" length="1.89" width="0.15" shape="12.13,11.91 13.08,13.55"/>
    </edge>
    <edge id=":C2_13" function="internal">
        <lane id=":C2_13_0" index="0" speed="1.00" length="0.78" width="0.15" shape="12.13,11.91 12.27,12.18 12.36,12.42 12.39,12.63"/>
    </edge>
    <edge id=":C2_14" function="internal">
        <lane id=":C2_14_0" index="0" speed="1.00" length="1.89" width="0.15" shape="12.00,11.98 12.95,13.62"/>
    </edge>
    <edge id=":C2_15" function="internal">
        <lane id=":C2_15_0" index="0" speed="1.00" length="0.64" width="0.15" shape="12.00,11.98 12.12,12.21 12.19,12.41 12.21,12.58"/>
    </edge>
    <edge id=":C2_23" function="internal">
        <lane id=":C2_23_0" index="0" speed="1.00" length="1.30" width="0.15" shape="12.39,12.63 12.36,12.81 12.27,12.96 12.13,13.07 11.94,13.15 11.69,13.20 11.38,13.21"/>
    </edge>
    <edge id=":C2_24" function="internal">
        <lane id=":C2_24_0" index="0" speed="1.00" length="1.08" width="0.15" shape="12.21,12.58 12.19,12.73 12.12,12.85 12.00,12.94 11.84,13.01 11.63,13.05 11.38,13.06"/>
    </edge>
    <edge id=":C2_16" function="internal">
        <lane id=":C2_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="11.38,12.77 11.59,12.75 11.80,12.72 11.98,12.67 12.16,12.60 12.33,12.50 12.48,12.38 12.62,12.25 12.75,12.09 12.86,11.91"/>
    </edge>
    <edge id=":C2_17" function="internal">
        <lane id=":C2_17_0" index="0" speed="1.00" length="2.02" width="0.15" shape="11.38,12.77 11.67,12.77 11.92,12.77 12.13,12.79 12.32,12.82 12.49,12.89 12.64,12.98 12.79,13.12 12.93,13.31 13.08,13.55"/>
    </edge>
    <edge id=":C2_18" function="internal">
        <lane id=":C2_18_0" index="0" speed="1.00" length="1.96" width="0.15" shape="11.38,12.92 11.61,12.90 11.83,12.87 12.04,12.81 12.23,12.73 12.41,12.63 12.58,12.50 12.73,12.35 12.87,12.18 12.99,11.98"/>
    </edge>
    <edge id=":C2_19" function="internal">
        <lane id=":C2_19_0" index="0" speed="1.00" length="1.86" width="0.15" shape="11.38,12.92 11.65,12.91 11.88,12.92 12.07,12.93 12.25,12.96 12.40,13.02 12.54,13.11 12.68,13.23 12.81,13.40 12.95,13.62"/>
    </edge>
    <edge id=":C3_0" function="internal">
        <lane id=":C3_0_0" index="0" speed="1.00" length="1.54" width="0.15" shape="8.62,13.21 8.40,13.21 8.21,13.21 8.04,13.22 7.90,13.24 7.77,13.29 7.65,13.35 7.54,13.45 7.42,13.59 7.31,13.77"/>
    </edge>
    <edge id=":C3_1" function="internal">
        <lane id=":C3_1_0" index="0" speed="1.00" length="2.28" width="0.15" shape="8.62,13.21 8.35,13.20 8.10,13.16 7.86,13.09 7.63,13.00 7.42,12.88 7.23,12.73 7.05,12.56 6.89,12.36 6.75,12.13"/>
    </edge>
    <edge id=":C3_2" function="internal">
        <lane id=":C3_2_0" index="0" speed="1.00" length="2.08" width="0.15" shape="8.62,13.21 8.31,13.20 8.06,13.15 7.87,13.07 7.73,12.96 7.64,12.81 7.61,12.63 7.64,12.42 7.73,12.18 7.87,11.91"/>
    </edge>
    <edge id=":C3_3" function="internal">
        <lane id=":C3_3_0" index="0" speed="1.00" length="1.70" width="0.15" shape="8.62,13.06 8.38,13.06 8.17,13.07 7.98,13.08 7.82,13.10 7.68,13.15 7.55,13.23 7.43,13.34 7.31,13.50 7.18,13.70"/>
    </edge>
    <edge id=":C3_4" function="internal">
        <lane id=":C3_4_0" index="0" speed="1.00" length="2.12" width="0.15" shape="8.62,13.06 8.37,13.05 8.13,13.02 7.91,12.95 7.70,12.87 7.51,12.75 7.33,12.62 7.16,12.46 7.01,12.27 6.88,12.06"/>
    </edge>
    <edge id=":C3_5" function="internal">
        <lane id=":C3_5_0" index="0" speed="1.00" length="1.72" width="0.15" shape="8.62,13.06 8.37,13.05 8.16,13.01 8.00,12.94 7.88,12.85 7.81,12.73 7.79,12.58 7.81,12.41 7.88,12.21 8.00,11.98"/>
    </edge>
    <edge id=":C3_6" function="internal">
        <lane id=":C3_6_0" index="0" speed="1.00" length="1.89" width="0.15" shape="8.26,12.13 7.31,13.77"/>
    </edge>
    <edge id=":C3_7" function="internal">
        <lane id=":C3_7_0" index="0" speed="1.00" length="0.78" width="0.15" shape="8.26,12.13 8.09,12.39 7.92,12.58 7.75,12.71"/>
    </edge>
    <edge id=":C3_8" function="internal">
        <lane id=":C3_8_0" index="0" speed="1.00" length="1.89" width="0.15" shape="8.13,12.06 7.18,13.70"/>
    </edge>
    <edge id=":C3_9" function="internal">
        <lane id=":C3_9_0" index="0" speed="1.00" length="0.64" width="0.15" shape="8.13,12.06 7.99,12.27 7.85,12.43 7.71,12.54"/>
    </edge>
    <edge id=":C3_20" function="internal">
        <lane id=":C3_20_0" index="0" speed="1.00" length="1.30" width="0.15" shape="7.75,12.71 7.58,12.78 7.42,12.78 7.25,12.71 7.08,12.58 6.91,12.39 6.75,12.13"/>
    </edge>
    <edge id=":C3_21" function="internal">
        <lane id=":C3_21_0" index="0" speed="1.00" length="1.08" width="0.15" shape="7.71,12.54 7.57,12.59 7.43,12.59 7.29,12.54 7.15,12.43 7.01,12.27 6.88,12.06"/>
    </edge>
    <edge id=":C3_10" function="internal">
        <lane id=":C3_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.14,11.91 7.25,12.09 7.38,12.25 7.52,12.38 7.67,12.50 7.84,12.60 8.02,12.67 8.20,12.72 8.41,12.75 8.62,12.77"/>
    </edge>
    <edge id=":C3_11" function="internal">
        <lane id=":C3_11_0" index="0" speed="1.00" length="2.02" width="0.15" shape="7.14,11.91 7.28,12.16 7.40,12.38 7.49,12.57 7.55,12.75 7.58,12.93 7.58,13.11 7.53,13.30 7.44,13.52 7.31,13.77"/>
    </edge>
    <edge id=":C3_12" function="internal">
        <lane id=":C3_12_0" index="0" speed="1.00" length="1.96" width="0.15" shape="7.01,11.98 7.13,12.18 7.27,12.35 7.42,12.50 7.59,12.63 7.77,12.73 7.96,12.81 8.17,12.87 8.39,12.90 8.62,12.92"/>
    </edge>
    <edge id=":C3_13" function="internal">
        <lane id=":C3_13_0" index="0" speed="1.00" length="1.86" width="0.15" shape="7.01,11.98 7.14,12.21 7.25,12.41 7.34,12.59 7.40,12.76 7.43,12.92 7.42,13.09 7.38,13.27 7.30,13.47 7.18,13.70"/>
    </edge>
    <edge id=":C3_14" function="internal">
        <lane id=":C3_14_0" index="0" speed="1.00" length="1.54" width="0.15" shape="6.92,13.55 7.02,13.36 7.08,13.19 7.11,13.04 7.11,12.91 7.08,12.77 7.03,12.64 6.95,12.49 6.86,12.32 6.75,12.13"/>
    </edge>
    <edge id=":C3_15" function="internal">
        <lane id=":C3_15_0" index="0" speed="1.00" length="1.89" width="0.15" shape="6.92,13.55 7.87,11.91"/>
    </edge>
    <edge id=":C3_16" function="internal">
        <lane id=":C3_16_0" index="0" speed="1.00" length="0.72" width="0.15" shape="6.92,13.55 7.07,13.31 7.21,13.12 7.36,12.98"/>
    </edge>
    <edge id=":C3_17" function="internal">
        <lane id=":C3_17_0" index="0" speed="1.00" length="0.75" width="0.15" shape="7.05,13.62 7.16,13.41 7.23,13.23 7.27,13.07 7.27,12.91"/>
    </edge>
    <edge id=":C3_18" function="internal">
        <lane id=":C3_18_0" index="0" speed="1.00" length="1.89" width="0.15" shape="7.05,13.62 8.00,11.98"/>
    </edge>
    <edge id=":C3_19" function="internal">
        <lane id=":C3_19_0" index="0" speed="1.00" length="0.83" width="0.15" shape="7.05,13.62 7.19,13.40 7.32,13.23 7.46,13.11 7.60,13.02"/>
    </edge>
    <edge id=":C3_22" function="internal">
        <lane id=":C3_22_0" index="0" speed="1.00" length="1.30" width="0.15" shape="7.36,12.98 7.51,12.89 7.68,12.82 7.87,12.79 8.08,12.77 8.33,12.77 8.62,12.77"/>
    </edge>
    <edge id=":C3_23" function="internal">
        <lane id=":C3_23_0" index="0" speed="1.00" length="0.95" width="0.15" shape="7.27,12.91 7.24,12.77 7.18,12.62 7.10,12.45 7.00,12.27 6.88,12.06"/>
    </edge>
    <edge id=":C3_24" function="internal">
        <lane id=":C3_24_0" index="0" speed="1.00" length="1.04" width="0.15" shape="7.60,13.02 7.75,12.96 7.93,12.93 8.12,12.92 8.35,12.91 8.62,12.92"/>
    </edge>
    <edge id=":C4_0" function="internal">
        <lane id=":C4_0_0" index="0" speed="1.00" length="1.54" width="0.15" shape="5.36,9.74 5.26,9.55 5.16,9.39 5.07,9.25 4.98,9.13 4.88,9.04 4.76,8.97 4.62,8.92 4.44,8.89 4.23,8.88"/>
    </edge>
    <edge id=":C4_1" function="internal">
        <lane id=":C4_1_0" index="0" speed="1.00" length="2.28" width="0.15" shape="5.36,9.74 5.24,9.50 5.15,9.26 5.09,9.02 5.06,8.78 5.06,8.54 5.09,8.30 5.15,8.06 5.24,7.82 5.36,7.58"/>
    </edge>
    <edge id=":C4_2" function="internal">
        <lane id=":C4_2_0" index="0" speed="1.00" length="2.08" width="0.15" shape="5.36,9.74 5.23,9.47 5.14,9.23 5.11,9.02 5.14,8.84 5.23,8.69 5.36,8.58 5.56,8.50 5.81,8.45 6.12,8.44"/>
    </edge>
    <edge id=":C4_3" function="internal">
        <lane id=":C4_3_0" index="0" speed="1.00" length="1.70" width="0.15" shape="5.49,9.67 5.37,9.46 5.27,9.27 5.17,9.12 5.06,9.00 4.95,8.90 4.82,8.83 4.66,8.77 4.46,8.74 4.23,8.73"/>
    </edge>
    <edge id=":C4_4" function="internal">
        <lane id=":C4_4_0" index="0" speed="1.00" length="2.12" width="0.15" shape="5.49,9.67 5.38,9.44 5.29,9.22 5.24,9.00 5.21,8.77 5.21,8.55 5.24,8.32 5.29,8.10 5.38,7.88 5.49,7.65"/>
    </edge>
    <edge id=":C4_5" function="internal">
        <lane id=":C4_5_0" index="0" speed="1.00" length="1.72" width="0.15" shape="5.49,9.67 5.38,9.44 5.31,9.24 5.29,9.07 5.31,8.92 5.38,8.80 5.49,8.71 5.66,8.64 5.87,8.60 6.12,8.59"/>
    </edge>
    <edge id=":C4_6" function="internal">
        <lane id=":C4_6_0" index="0" speed="1.00" length="1.89" width="0.15" shape="6.12,8.88 4.23,8.88"/>
    </edge>
    <edge id=":C4_7" function="internal">
        <lane id=":C4_7_0" index="0" speed="1.00" length="0.78" width="0.15" shape="6.12,8.88 5.81,8.87 5.56,8.82 5.36,8.74"/>
    </edge>
    <edge id=":C4_8" function="internal">
        <lane id=":C4_8_0" index="0" speed="1.00" length="1.89" width="0.15" shape="6.12,8.73 4.23,8.73"/>
    </edge>
    <edge id=":C4_9" function="internal">
        <lane id=":C4_9_0" index="0" speed="1.00" length="0.64" width="0.15" shape="6.12,8.73 5.87,8.72 5.66,8.68 5.49,8.61"/>
    </edge>
    <edge id=":C4_20" function="internal">
        <lane id=":C4_20_0" index="0" speed="1.00" length="1.30" width="0.15" shape="5.36,8.74 5.23,8.63 5.14,8.48 5.11,8.30 5.14,8.09 5.23,7.85 5.36,7.58"/>
    </edge>
    <edge id=":C4_21" function="internal">
        <lane id=":C4_21_0" index="0" speed="1.00" length="1.08" width="0.15" shape="5.49,8.61 5.38,8.52 5.31,8.40 5.29,8.25 5.31,8.08 5.38,7.88 5.49,7.65"/>
    </edge>
    <edge id=":C4_10" function="internal">
        <lane id=":C4_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.75,7.80 5.66,7.99 5.58,8.18 5.53,8.37 5.51,8.56 5.51,8.76 5.53,8.95 5.58,9.14 5.66,9.33 5.75,9.52"/>
    </edge>
    <edge id=":C4_11" function="internal">
        <lane id=":C4_11_0" index="0" speed="1.00" length="2.02" width="0.15" shape="5.75,7.80 5.61,8.05 5.48,8.27 5.36,8.44 5.23,8.59 5.10,8.70 4.93,8.78 4.74,8.84 4.51,8.87 4.23,8.88"/>
    </edge>
    <edge id=":C4_12" function="internal">
        <lane id=":C4_12_0" index="0" speed="1.00" length="1.96" width="0.15" shape="5.62,7.73 5.52,7.94 5.44,8.14 5.39,8.35 5.36,8.56 5.36,8.76 5.39,8.97 5.44,9.18 5.52,9.38 5.62,9.59"/>
    </edge>
    <edge id=":C4_13" function="internal">
        <lane id=":C4_13_0" index="0" speed="1.00" length="1.86" width="0.15" shape="5.62,7.73 5.49,7.96 5.37,8.16 5.26,8.32 5.15,8.45 5.02,8.56 4.88,8.64 4.70,8.69 4.49,8.73 4.23,8.73"/>
    </edge>
    <edge id=":C4_14" function="internal">
        <lane id=":C4_14_0" index="0" speed="1.00" length="1.54" width="0.15" shape="4.23,8.44 4.44,8.43 4.62,8.40 4.76,8.35 4.88,8.28 4.98,8.19 5.07,8.07 5.16,7.93 5.26,7.77 5.36,7.58"/>
    </edge>
    <edge id=":C4_15" function="internal">
        <lane id=":C4_15_0" index="0" speed="1.00" length="1.89" width="0.15" shape="4.23,8.44 6.12,8.44"/>
    </edge>
    <edge id=":C4_16" function="internal">
        <lane id=":C4_16_0" index="0" speed="1.00" length="0.72" width="0.15" shape="4.23,8.44 4.51,8.45 4.74,8.48 4.93,8.54"/>
    </edge>
    <edge id=":C4_17" function="internal">
        <lane id=":C4_17_0" index="0" speed="1.00" length="0.75" width="0.15" shape="4.23,8.59 4.46,8.58 4.66,8.55 4.82,8.49 4.95,8.42"/>
    </edge>
    <edge id=":C4_18" function="internal">
        <lane id=":C4_18_0" index="0" speed="1.00" length="1.89" width="0.15" shape="4.23,8.59 6.12,8.59"/>
    </edge>
    <edge id=":C4_19" function="internal">
        <lane id=":C4_19_0" index="0" speed="1.00" length="0.83" width="0.15" shape="4.23,8.59 4.49,8.59 4.70,8.63 4.88,8.68 5.02,8.76"/>
    </edge>
    <edge id=":C4_22" function="internal">
        <lane id=":C4_22_0" index="0" speed="1.00" length="1.30" width="0.15" shape="4.93,8.54 5.10,8.62 5.23,8.73 5.36,8.88 5.48,9.05 5.61,9.27 5.75,9.52"/>
    </edge>
    <edge id=":C4_23" function="internal">
        <lane id=":C4_23_0" index="0" speed="1.00" length="0.95" width="0.15" shape="4.95,8.42 5.06,8.32 5.17,8.20 5.27,8.05 5.37,7.86 5.49,7.65"/>
    </edge>
    <edge id=":C4_24" function="internal">
        <lane id=":C4_24_0" index="0" speed="1.00" length="1.04" width="0.15" shape="5.02,8.76 5.15,8.87 5.26,9.00 5.37,9.16 5.49,9.36 5.62,9.59"/>
    </edge>
    <edge id=":C5_0" function="internal">
        <lane id=":C5_0_0" index="0" speed="1.00" length="1.89" width="0.15" shape="7.86,5.41 6.92,3.77"/>
    </edge>
    <edge id=":C5_1" function="internal">
        <lane id=":C5_1_0" index="0" speed="1.00" length="0.78" width="0.15" shape="7.86,5.41 7.72,5.14 7.64,4.90 7.61,4.69"/>
    </edge>
    <edge id=":C5_2" function="internal">
        <lane id=":C5_2_0" index="0" speed="1.00" length="1.89" width="0.15" shape="7.99,5.34 7.05,3.70"/>
    </edge>
    <edge id=":C5_3" function="internal">
        <lane id=":C5_3_0" index="0" speed="1.00" length="0.64" width="0.15" shape="7.99,5.34 7.88,5.11 7.81,4.91 7.79,4.74"/>
    </edge>
    <edge id=":C5_20" function="internal">
        <lane id=":C5_20_0" index="0" speed="1.00" length="1.30" width="0.15" shape="7.61,4.69 7.64,4.51 7.73,4.36 7.86,4.25 8.06,4.17 8.31,4.12 8.62,4.11"/>
    </edge>
    <edge id=":C5_21" function="internal">
        <lane id=":C5_21_0" index="0" speed="1.00" length="1.08" width="0.15" shape="7.79,4.74 7.81,4.59 7.88,4.47 7.99,4.38 8.16,4.31 8.36,4.27 8.62,4.25"/>
    </edge>
    <edge id=":C5_4" function="internal">
        <lane id=":C5_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="8.62,4.55 8.41,4.57 8.20,4.60 8.01,4.65 7.84,4.72 7.67,4.82 7.52,4.94 7.38,5.07 7.25,5.23 7.13,5.41"/>
    </edge>
    <edge id=":C5_5" function="internal">
        <lane id=":C5_5_0" index="0" speed="1.00" length="2.02" width="0.15" shape="8.62,4.55 8.33,4.55 8.08,4.55 7.87,4.53 7.68,4.50 7.51,4.43 7.36,4.34 7.21,4.20 7.07,4.01 6.92,3.77"/>
    </edge>
    <edge id=":C5_6" function="internal">
        <lane id=":C5_6_0" index="0" speed="1.00" length="1.96" width="0.15" shape="8.62,4.41 8.39,4.42 8.17,4.45 7.96,4.51 7.77,4.59 7.59,4.69 7.42,4.82 7.27,4.97 7.13,5.14 7.00,5.34"/>
    </edge>
    <edge id=":C5_7" function="internal">
        <lane id=":C5_7_0" index="0" speed="1.00" length="1.86" width="0.15" shape="8.62,4.41 8.35,4.41 8.12,4.40 7.92,4.39 7.75,4.36 7.60,4.30 7.46,4.21 7.32,4.09 7.19,3.92 7.05,3.70"/>
    </edge>
    <edge id=":C5_8" function="internal">
        <lane id=":C5_8_0" index="0" speed="1.00" length="1.54" width="0.15" shape="7.31,3.55 7.42,3.73 7.53,3.87 7.65,3.97 7.77,4.03 7.90,4.08 8.04,4.10 8.21,4.11 8.40,4.11 8.62,4.11"/>
    </edge>
    <edge id=":C5_9" function="internal">
        <lane id=":C5_9_0" index="0" speed="1.00" length="1.89" width="0.15" shape="7.31,3.55 8.25,5.19"/>
    </edge>
    <edge id=":C5_10" function="internal">
        <lane id=":C5_10_0" index="0" speed="1.00" length="0.72" width="0.15" shape="7.31,3.55 7.44,3.80 7.53,4.02 7.58,4.21"/>
    </edge>
    <edge id=":C5_11" function="internal">
        <lane id=":C5_11_0" index="0" speed="1.00" length="0.75" width="0.15" shape="7.18,3.62 7.30,3.82 7.43,3.98 7.55,4.09 7.68,4.17"/>
    </edge>
    <edge id=":C5_12" function="internal">
        <lane id=":C5_12_0" index="0" speed="1.00" length="1.89" width="0.15" shape="7.18,3.62 8.12,5.26"/>
    </edge>
    <edge id=":C5_13" function="internal">
        <lane id=":C5_13_0" index="0" speed="1.00" length="0.83" width="0.15" shape="7.18,3.62 7.30,3.85 7.38,4.05 7.42,4.23 7.42,4.40"/>
    </edge>
    <edge id=":C5_22" function="internal">
        <lane id=":C5_22_0" index="0" speed="1.00" length="1.30" width="0.15" shape="7.58,4.21 7.58,4.39 7.55,4.57 7.49,4.75 7.40,4.94 7.28,5.16 7.13,5.41"/>
    </edge>
    <edge id=":C5_23" function="internal">
        <lane id=":C5_23_0" index="0" speed="1.00" length="0.95" width="0.15" shape="7.68,4.17 7.82,4.22 7.98,4.24 8.17,4.25 8.38,4.26 8.62,4.25"/>
    </edge>
    <edge id=":C5_24" function="internal">
        <lane id=":C5_24_0" index="0" speed="1.00" length="1.04" width="0.15" shape="7.42,4.40 7.40,4.56 7.34,4.73 7.25,4.91 7.14,5.11 7.00,5.34"/>
    </edge>
    <edge id=":C5_14" function="internal">
        <lane id=":C5_14_0" index="0" speed="1.00" length="1.54" width="0.15" shape="6.75,5.19 6.86,5.00 6.95,4.83 7.03,4.68 7.08,4.55 7.11,4.41 7.11,4.28 7.08,4.13 7.02,3.96 6.92,3.77"/>
    </edge>
    <edge id=":C5_15" function="internal">
        <lane id=":C5_15_0" index="0" speed="1.00" length="2.28" width="0.15" shape="6.75,5.19 6.89,4.96 7.05,4.76 7.23,4.59 7.42,4.44 7.63,4.32 7.86,4.23 8.09,4.16 8.35,4.12 8.62,4.11"/>
    </edge>
    <edge id=":C5_16" function="internal">
        <lane id=":C5_16_0" index="0" speed="1.00" length="2.08" width="0.15" shape="6.75,5.19 6.91,4.93 7.08,4.74 7.25,4.61 7.42,4.54 7.58,4.54 7.75,4.61 7.92,4.74 8.09,4.93 8.25,5.19"/>
    </edge>
    <edge id=":C5_17" function="internal">
        <lane id=":C5_17_0" index="0" speed="1.00" length="1.70" width="0.15" shape="6.87,5.26 7.00,5.05 7.10,4.87 7.18,4.71 7.24,4.55 7.27,4.41 7.27,4.26 7.23,4.09 7.16,3.91 7.05,3.70"/>
    </edge>
    <edge id=":C5_18" function="internal">
        <lane id=":C5_18_0" index="0" speed="1.00" length="2.12" width="0.15" shape="6.87,5.26 7.01,5.05 7.16,4.86 7.33,4.70 7.51,4.57 7.70,4.45 7.91,4.37 8.13,4.30 8.37,4.27 8.62,4.25"/>
    </edge>
    <edge id=":C5_19" function="internal">
        <lane id=":C5_19_0" index="0" speed="1.00" length="1.72" width="0.15" shape="6.87,5.26 7.01,5.05 7.15,4.89 7.29,4.78 7.43,4.73 7.57,4.73 7.71,4.78 7.85,4.89 7.99,5.05 8.12,5.26"/>
    </edge>
    <edge id=":C6_0" function="internal">
        <lane id=":C6_0_0" index="0" speed="1.00" length="1.80" width="0.15" shape="12.87,5.41 12.75,5.23 12.62,5.07 12.48,4.94 12.33,4.82 12.16,4.72 11.99,4.65 11.80,4.60 11.59,4.57 11.38,4.55"/>
    </edge>
    <edge id=":C6_1" function="internal">
        <lane id=":C6_1_0" index="0" speed="1.00" length="2.02" width="0.15" shape="12.87,5.41 12.72,5.16 12.60,4.94 12.51,4.75 12.45,4.57 12.42,4.39 12.42,4.21 12.47,4.02 12.56,3.80 12.69,3.55"/>
    </edge>
    <edge id=":C6_2" function="internal">
        <lane id=":C6_2_0" index="0" speed="1.00" length="1.96" width="0.15" shape="13.00,5.34 12.87,5.14 12.73,4.97 12.58,4.82 12.41,4.69 12.23,4.59 12.04,4.51 11.83,4.45 11.61,4.42 11.38,4.41"/>
    </edge>
    <edge id=":C6_3" function="internal">
        <lane id=":C6_3_0" index="0" speed="1.00" length="1.86" width="0.15" shape="13.00,5.34 12.86,5.11 12.75,4.91 12.66,4.73 12.60,4.56 12.58,4.40 12.58,4.23 12.62,4.05 12.70,3.85 12.82,3.62"/>
    </edge>
    <edge id=":C6_4" function="internal">
        <lane id=":C6_4_0" index="0" speed="1.00" length="1.54" width="0.15" shape="13.08,3.77 12.98,3.96 12.92,4.13 12.89,4.28 12.89,4.41 12.92,4.55 12.97,4.68 13.05,4.83 13.14,5.00 13.25,5.19"/>
    </edge>
    <edge id=":C6_5" function="internal">
        <lane id=":C6_5_0" index="0" speed="1.00" length="1.89" width="0.15" shape="13.08,3.77 12.14,5.41"/>
    </edge>
    <edge id=":C6_6" function="internal">
        <lane id=":C6_6_0" index="0" speed="1.00" length="0.72" width="0.15" shape="13.08,3.77 12.93,4.01 12.79,4.20 12.64,4.34"/>
    </edge>
    <edge id=":C6_7" function="internal">
        <lane id=":C6_7_0" index="0" speed="1.00" length="0.75" width="0.15" shape="12.95,3.70 12.84,3.91 12.77,4.09 12.73,4.26 12.73,4.41"/>
    </edge>
    <edge id=":C6_8" function="internal">
        <lane id=":C6_8_0" index="0" speed="1.00" length="1.89" width="0.15" shape="12.95,3.70 12.01,5.34"/>
    </edge>
    <edge id=":C6_9" function="internal">
        <lane id=":C6_9_0" index="0" speed="1.00" length="0.66" width="0.15" shape="12.95,3.70 12.81,3.92 12.68,4.09 12.54,4.21"/>
    </edge>
    <edge id=":C6_20" function="internal">
        <lane id=":C6_20_0" index="0" speed="1.00" length="1.30" width="0.15" shape="12.64,4.34 12.49,4.43 12.32,4.50 12.13,4.53 11.92,4.55 11.67,4.55 11.38,4.55"/>
    </edge>
    <edge id=":C6_21" function="internal">
        <lane id=":C6_21_0" index="0" speed="1.00" length="0.95" width="0.15" shape="12.73,4.41 12.76,4.55 12.82,4.71 12.90,4.87 13.00,5.05 13.13,5.26"/>
    </edge>
    <edge id=":C6_22" function="internal">
        <lane id=":C6_22_0" index="0" speed="1.00" length="1.20" width="0.15" shape="12.54,4.21 12.40,4.30 12.25,4.36 12.08,4.39 11.88,4.40 11.65,4.41 11.38,4.41"/>
    </edge>
    <edge id=":C6_10" function="internal">
        <lane id=":C6_10_0" index="0" speed="1.00" length="1.54" width="0.15" shape="11.38,4.11 11.60,4.11 11.79,4.11 11.96,4.10 12.10,4.08 12.23,4.03 12.35,3.97 12.47,3.87 12.58,3.73 12.69,3.55"/>
    </edge>
    <edge id=":C6_11" function="internal">
        <lane id=":C6_11_0" index="0" speed="1.00" length="2.28" width="0.15" shape="11.38,4.11 11.65,4.12 11.91,4.16 12.14,4.23 12.37,4.32 12.58,4.44 12.77,4.59 12.95,4.76 13.11,4.96 13.25,5.19"/>
    </edge>
    <edge id=":C6_12" function="internal">
        <lane id=":C6_12_0" index="0" speed="1.00" length="2.08" width="0.15" shape="11.38,4.11 11.69,4.12 11.94,4.17 12.14,4.25 12.27,4.36 12.36,4.51 12.39,4.69 12.36,4.90 12.28,5.14 12.14,5.41"/>
    </edge>
    <edge id=":C6_13" function="internal">
        <lane id=":C6_13_0" index="0" speed="1.00" length="1.70" width="0.15" shape="11.38,4.25 11.62,4.26 11.83,4.25 12.02,4.24 12.18,4.22 12.32,4.17 12.45,4.09 12.57,3.98 12.70,3.82 12.82,3.62"/>
    </edge>
    <edge id=":C6_14" function="internal">
        <lane id=":C6_14_0" index="0" speed="1.00" length="2.12" width="0.15" shape="11.38,4.25 11.63,4.27 11.87,4.30 12.09,4.37 12.30,4.45 12.49,4.57 12.67,4.70 12.84,4.86 12.99,5.05 13.13,5.26"/>
    </edge>
    <edge id=":C6_15" function="internal">
        <lane id=":C6_15_0" index="0" speed="1.00" length="1.72" width="0.15" shape="11.38,4.25 11.64,4.27 11.84,4.31 12.01,4.38 12.12,4.47 12.19,4.59 12.21,4.74 12.19,4.91 12.12,5.11 12.01,5.34"/>
    </edge>
    <edge id=":C6_16" function="internal">
        <lane id=":C6_16_0" index="0" speed="1.00" length="1.89" width="0.15" shape="11.75,5.19 12.69,3.55"/>
    </edge>
    <edge id=":C6_17" function="internal">
        <lane id=":C6_17_0" index="0" speed="1.00" length="0.78" width="0.15" shape="11.75,5.19 11.91,4.93 12.08,4.74 12.25,4.61"/>
    </edge>
    <edge id=":C6_18" function="internal">
        <lane id=":C6_18_0" index="0" speed="1.00" length="1.89" width="0.15" shape="11.88,5.26 12.82,3.62"/>
    </edge>
    <edge id=":C6_19" function="internal">
        <lane id=":C6_19_0" index="0" speed="1.00" length="0.64" width="0.15" shape="11.88,5.26 12.01,5.05 12.15,4.89 12.29,4.78"/>
    </edge>
    <edge id=":C6_23" function="internal">
        <lane id=":C6_23_0" index="0" speed="1.00" length="1.30" width="0.15" shape="12.25,4.61 12.42,4.54 12.58,4.54 12.75,4.61 12.92,4.74 13.09,4.93 13.25,5.19"/>
    </edge>
    <edge id=":C6_24" function="internal">
        <lane id=":C6_24_0" index="0" speed="1.00" length="1.08" width="0.15" shape="12.29,4.78 12.43,4.73 12.57,4.73 12.71,4.78 12.85,4.89 12.99,5.05 13.13,5.26"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="1.00" length="1.54" width="0.15" shape="18.27,8.88 18.06,8.89 17.88,8.92 17.74,8.97 17.62,9.04 17.52,9.13 17.43,9.25 17.34,9.39 17.24,9.55 17.14,9.74"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="1.00" length="1.89" width="0.15" shape="18.27,8.88 16.38,8.88"/>
    </edge>
    <edge id=":D1_2" function="internal">
        <lane id=":D1_2_0" index="0" speed="1.00" length="0.72" width="0.15" shape="18.27,8.88 17.99,8.87 17.76,8.84 17.56,8.78"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="1.00" length="0.75" width="0.15" shape="18.27,8.73 18.04,8.74 17.84,8.77 17.68,8.83 17.55,8.90"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="1.00" length="1.89" width="0.15" shape="18.27,8.73 16.38,8.73"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="1.00" length="0.83" width="0.15" shape="18.27,8.73 18.01,8.73 17.80,8.69 17.62,8.64 17.48,8.56"/>
    </edge>
    <edge id=":D1_20" function="internal">
        <lane id=":D1_20_0" index="0" speed="1.00" length="1.30" width="0.15" shape="17.56,8.78 17.40,8.70 17.27,8.59 17.14,8.44 17.02,8.27 16.89,8.05 16.74,7.80"/>
    </edge>
    <edge id=":D1_21" function="internal">
        <lane id=":D1_21_0" index="0" speed="1.00" length="0.95" width="0.15" shape="17.55,8.90 17.44,9.00 17.33,9.12 17.23,9.27 17.13,9.46 17.01,9.67"/>
    </edge>
    <edge id=":D1_22" function="internal">
        <lane id=":D1_22_0" index="0" speed="1.00" length="1.04" width="0.15" shape="17.48,8.56 17.35,8.45 17.24,8.32 17.13,8.16 17.01,7.96 16.87,7.73"/>
    </edge>
    <edge id=":D1_6" function="internal">
        <lane id=":D1_6_0" index="0" speed="1.00" length="1.54" width="0.15" shape="17.13,7.58 17.24,7.77 17.34,7.93 17.43,8.07 17.52,8.19 17.62,8.28 17.74,8.35 17.88,8.40 18.06,8.43 18.27,8.44"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="1.00" length="2.28" width="0.15" shape="17.13,7.58 17.26,7.82 17.35,8.06 17.41,8.30 17.44,8.54 17.44,8.78 17.41,9.02 17.35,9.26 17.26,9.50 17.14,9.74"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="1.00" length="2.08" width="0.15" shape="17.13,7.58 17.27,7.85 17.36,8.09 17.39,8.30 17.36,8.48 17.27,8.63 17.13,8.74 16.94,8.82 16.69,8.87 16.38,8.88"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="1.00" length="1.70" width="0.15" shape="17.00,7.65 17.13,7.86 17.23,8.05 17.33,8.20 17.44,8.32 17.55,8.42 17.68,8.49 17.84,8.55 18.04,8.58 18.27,8.59"/>
    </edge>
    <edge id=":D1_10" function="internal">
        <lane id=":D1_10_0" index="0" speed="1.00" length="2.12" width="0.15" shape="17.00,7.65 17.12,7.88 17.21,8.10 17.26,8.32 17.29,8.55 17.29,8.77 17.26,9.00 17.21,9.22 17.12,9.44 17.01,9.67"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="1.00" length="1.72" width="0.15" shape="17.00,7.65 17.12,7.88 17.19,8.08 17.21,8.25 17.19,8.40 17.12,8.52 17.01,8.61 16.84,8.68 16.63,8.72 16.38,8.73"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="1.00" length="1.89" width="0.15" shape="16.38,8.44 18.27,8.44"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="1.00" length="0.78" width="0.15" shape="16.38,8.44 16.69,8.45 16.94,8.50 17.13,8.58"/>
    </edge>
    <edge id=":D1_14" function="internal">
        <lane id=":D1_14_0" index="0" speed="1.00" length="1.89" width="0.15" shape="16.38,8.59 18.27,8.59"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="1.00" length="0.64" width="0.15" shape="16.38,8.59 16.63,8.60 16.84,8.64 17.01,8.71"/>
    </edge>
    <edge id=":D1_23" function="internal">
        <lane id=":D1_23_0" index="0" speed="1.00" length="1.30" width="0.15" shape="17.13,8.58 17.27,8.69 17.36,8.84 17.39,9.02 17.36,9.23 17.28,9.47 17.14,9.74"/>
    </edge>
    <edge id=":D1_24" function="internal">
        <lane id=":D1_24_0" index="0" speed="1.00" length="1.08" width="0.15" shape="17.01,8.71 17.12,8.80 17.19,8.92 17.21,9.07 17.19,9.24 17.12,9.44 17.01,9.67"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="16.75,9.52 16.84,9.33 16.92,9.14 16.97,8.95 16.99,8.76 16.99,8.56 16.97,8.37 16.92,8.18 16.84,7.99 16.74,7.80"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="1.00" length="2.02" width="0.15" shape="16.75,9.52 16.89,9.27 17.02,9.05 17.14,8.88 17.27,8.73 17.41,8.62 17.57,8.54 17.76,8.48 17.99,8.45 18.27,8.44"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="1.00" length="1.96" width="0.15" shape="16.88,9.59 16.98,9.39 17.06,9.18 17.11,8.97 17.14,8.76 17.14,8.56 17.11,8.35 17.06,8.14 16.98,7.94 16.87,7.73"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="1.00" length="1.86" width="0.15" shape="16.88,9.59 17.01,9.36 17.13,9.16 17.24,9.00 17.35,8.87 17.48,8.76 17.62,8.68 17.80,8.63 18.01,8.59 18.27,8.59"/>
    </edge>
    <edge id=":D2_0" function="internal">
        <lane id=":D2_0_0" index="0" speed="1.00" length="1.54" width="0.15" shape="13.94,15.94 13.83,15.76 13.72,15.62 13.60,15.52 13.48,15.46 13.35,15.41 13.21,15.39 13.04,15.38 12.85,15.38 12.63,15.38"/>
    </edge>
    <edge id=":D2_1" function="internal">
        <lane id=":D2_1_0" index="0" speed="1.00" length="1.89" width="0.15" shape="13.94,15.94 13.00,14.30"/>
    </edge>
    <edge id=":D2_2" function="internal">
        <lane id=":D2_2_0" index="0" speed="1.00" length="0.72" width="0.15" shape="13.94,15.94 13.81,15.69 13.72,15.47 13.67,15.28"/>
    </edge>
    <edge id=":D2_3" function="internal">
        <lane id=":D2_3_0" index="0" speed="1.00" length="0.75" width="0.15" shape="14.07,15.87 13.95,15.67 13.82,15.51 13.70,15.40 13.57,15.32"/>
    </edge>
    <edge id=":D2_4" function="internal">
        <lane id=":D2_4_0" index="0" speed="1.00" length="1.89" width="0.15" shape="14.07,15.87 13.13,14.23"/>
    </edge>
    <edge id=":D2_5" function="internal">
        <lane id=":D2_5_0" index="0" speed="1.00" length="0.83" width="0.15" shape="14.07,15.87 13.95,15.64 13.87,15.44 13.83,15.26 13.82,15.09"/>
    </edge>
    <edge id=":D2_20" function="internal">
        <lane id=":D2_20_0" index="0" speed="1.00" length="1.30" width="0.15" shape="13.67,15.28 13.67,15.10 13.70,14.92 13.76,14.74 13.85,14.55 13.97,14.33 14.11,14.08"/>
    </edge>
    <edge id=":D2_21" function="internal">
        <lane id=":D2_21_0" index="0" speed="1.00" length="0.95" width="0.15" shape="13.57,15.32 13.43,15.27 13.27,15.25 13.08,15.24 12.87,15.23 12.63,15.23"/>
    </edge>
    <edge id=":D2_22" function="internal">
        <lane id=":D2_22_0" index="0" speed="1.00" length="1.04" width="0.15" shape="13.82,15.09 13.85,14.93 13.91,14.76 14.00,14.58 14.11,14.38 14.24,14.15"/>
    </edge>
    <edge id=":D2_6" function="internal">
        <lane id=":D2_6_0" index="0" speed="1.00" length="1.54" width="0.15" shape="14.50,14.30 14.39,14.49 14.30,14.66 14.22,14.81 14.17,14.94 14.14,15.08 14.14,15.21 14.17,15.36 14.23,15.53 14.33,15.72"/>
    </edge>
    <edge id=":D2_7" function="internal">
        <lane id=":D2_7_0" index="0" speed="1.00" length="2.28" width="0.15" shape="14.50,14.30 14.36,14.53 14.20,14.73 14.02,14.90 13.83,15.05 13.62,15.17 13.39,15.26 13.16,15.33 12.90,15.37 12.63,15.38"/>
    </edge>
    <edge id=":D2_8" function="internal">
        <lane id=":D2_8_0" index="0" speed="1.00" length="2.08" width="0.15" shape="14.50,14.30 14.34,14.56 14.17,14.75 14.00,14.88 13.83,14.95 13.67,14.95 13.50,14.88 13.33,14.75 13.16,14.56 13.00,14.30"/>
    </edge>
    <edge id=":D2_9" function="internal">
        <lane id=":D2_9_0" index="0" speed="1.00" length="1.70" width="0.15" shape="14.37,14.23 14.25,14.44 14.15,14.62 14.07,14.78 14.01,14.94 13.98,15.08 13.98,15.23 14.02,15.40 14.09,15.58 14.20,15.79"/>
    </edge>
    <edge id=":D2_10" function="internal">
        <lane id=":D2_10_0" index="0" speed="1.00" length="2.12" width="0.15" shape="14.37,14.23 14.24,14.44 14.09,14.63 13.92,14.79 13.74,14.92 13.55,15.04 13.34,15.12 13.12,15.19 12.88,15.22 12.63,15.23"/>
    </edge>
    <edge id=":D2_11" function="internal">
        <lane id=":D2_11_0" index="0" speed="1.00" length="1.72" width="0.15" shape="14.37,14.23 14.24,14.44 14.10,14.60 13.96,14.71 13.82,14.76 13.68,14.76 13.54,14.71 13.40,14.60 13.26,14.44 13.13,14.23"/>
    </edge>
    <edge id=":D2_12" function="internal">
        <lane id=":D2_12_0" index="0" speed="1.00" length="1.89" width="0.15" shape="13.39,14.08 14.33,15.72"/>
    </edge>
    <edge id=":D2_13" function="internal">
        <lane id=":D2_13_0" index="0" speed="1.00" length="0.78" width="0.15" shape="13.39,14.08 13.53,14.35 13.61,14.59 13.64,14.80"/>
    </edge>
    <edge id=":D2_14" function="internal">
        <lane id=":D2_14_0" index="0" speed="1.00" length="1.89" width="0.15" shape="13.26,14.15 14.20,15.79"/>
    </edge>
    <edge id=":D2_15" function="internal">
        <lane id=":D2_15_0" index="0" speed="1.00" length="0.64" width="0.15" shape="13.26,14.15 13.37,14.38 13.44,14.58 13.46,14.75"/>
    </edge>
    <edge id=":D2_23" function="internal">
        <lane id=":D2_23_0" index="0" speed="1.00" length="1.30" width="0.15" shape="13.64,14.80 13.61,14.98 13.52,15.13 13.39,15.24 13.19,15.32 12.94,15.37 12.63,15.38"/>
    </edge>
    <edge id=":D2_24" function="internal">
        <lane id=":D2_24_0" index="0" speed="1.00" length="1.08" width="0.15" shape="13.46,14.75 13.44,14.90 13.37,15.02 13.26,15.11 13.09,15.18 12.89,15.22 12.63,15.23"/>
    </edge>
    <edge id=":D2_16" function="internal">
        <lane id=":D2_16_0" index="0" speed="1.00" length="1.80" width="0.15" shape="12.63,14.94 12.84,14.92 13.05,14.89 13.24,14.84 13.41,14.77 13.58,14.67 13.73,14.55 13.87,14.42 14.00,14.26 14.11,14.08"/>
    </edge>
    <edge id=":D2_17" function="internal">
        <lane id=":D2_17_0" index="0" speed="1.00" length="2.02" width="0.15" shape="12.63,14.94 12.92,14.94 13.17,14.94 13.38,14.96 13.57,14.99 13.74,15.06 13.89,15.15 14.04,15.29 14.18,15.48 14.33,15.72"/>
    </edge>
    <edge id=":D2_18" function="internal">
        <lane id=":D2_18_0" index="0" speed="1.00" length="1.96" width="0.15" shape="12.63,15.09 12.86,15.07 13.08,15.04 13.29,14.98 13.48,14.90 13.66,14.80 13.83,14.67 13.98,14.52 14.12,14.35 14.24,14.15"/>
    </edge>
    <edge id=":D2_19" function="internal">
        <lane id=":D2_19_0" index="0" speed="1.00" length="1.86" width="0.15" shape="12.63,15.09 12.90,15.08 13.13,15.09 13.33,15.10 13.50,15.13 13.65,15.19 13.79,15.28 13.93,15.40 14.06,15.57 14.20,15.79"/>
    </edge>
    <edge id=":D3_0" function="internal">
        <lane id=":D3_0_0" index="0" speed="1.00" length="1.54" width="0.15" shape="7.37,15.38 7.15,15.38 6.96,15.38 6.79,15.39 6.65,15.41 6.52,15.46 6.40,15.52 6.28,15.62 6.17,15.76 6.06,15.94"/>
    </edge>
    <edge id=":D3_1" function="internal">
        <lane id=":D3_1_0" index="0" speed="1.00" length="2.28" width="0.15" shape="7.37,15.38 7.10,15.37 6.84,15.33 6.61,15.26 6.38,15.17 6.17,15.05 5.98,14.90 5.80,14.73 5.64,14.53 5.50,14.30"/>
    </edge>
    <edge id=":D3_2" function="internal">
        <lane id=":D3_2_0" index="0" speed="1.00" length="2.08" width="0.15" shape="7.37,15.38 7.06,15.37 6.81,15.32 6.61,15.24 6.48,15.13 6.39,14.98 6.36,14.80 6.39,14.59 6.47,14.35 6.61,14.08"/>
    </edge>
    <edge id=":D3_3" function="internal">
        <lane id=":D3_3_0" index="0" speed="1.00" length="1.70" width="0.15" shape="7.37,15.23 7.13,15.23 6.92,15.24 6.73,15.25 6.57,15.27 6.43,15.32 6.30,15.40 6.18,15.51 6.05,15.67 5.93,15.87"/>
    </edge>
    <edge id=":D3_4" function="internal">
        <lane id=":D3_4_0" index="0" speed="1.00" length="2.12" width="0.15" shape="7.37,15.23 7.12,15.22 6.88,15.19 6.66,15.12 6.45,15.04 6.26,14.92 6.08,14.79 5.91,14.63 5.76,14.44 5.63,14.23"/>
    </edge>
    <edge id=":D3_5" function="internal">
        <lane id=":D3_5_0" index="0" speed="1.00" length="1.72" width="0.15" shape="7.37,15.23 7.11,15.22 6.91,15.18 6.74,15.11 6.63,15.02 6.56,14.90 6.54,14.75 6.56,14.58 6.63,14.38 6.74,14.15"/>
    </edge>
    <edge id=":D3_6" function="internal">
        <lane id=":D3_6_0" index="0" speed="1.00" length="1.89" width="0.15" shape="7.00,14.30 6.06,15.94"/>
    </edge>
    <edge id=":D3_7" function="internal">
        <lane id=":D3_7_0" index="0" speed="1.00" length="0.78" width="0.15" shape="7.00,14.30 6.84,14.56 6.67,14.75 6.50,14.88"/>
    </edge>
    <edge id=":D3_8" function="internal">
        <lane id=":D3_8_0" index="0" speed="1.00" length="1.89" width="0.15" shape="6.87,14.23 5.93,15.87"/>
    </edge>
    <edge id=":D3_9" function="internal">
        <lane id=":D3_9_0" index="0" speed="1.00" length="0.64" width="0.15" shape="6.87,14.23 6.74,14.44 6.60,14.60 6.46,14.71"/>
    </edge>
    <edge id=":D3_20" function="internal">
        <lane id=":D3_20_0" index="0" speed="1.00" length="1.30" width="0.15" shape="6.50,14.88 6.33,14.95 6.17,14.95 6.00,14.88 5.83,14.75 5.66,14.56 5.50,14.30"/>
    </edge>
    <edge id=":D3_21" function="internal">
        <lane id=":D3_21_0" index="0" speed="1.00" length="1.08" width="0.15" shape="6.46,14.71 6.32,14.76 6.18,14.76 6.04,14.71 5.90,14.60 5.76,14.44 5.63,14.23"/>
    </edge>
    <edge id=":D3_10" function="internal">
        <lane id=":D3_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="5.89,14.08 6.00,14.26 6.13,14.42 6.27,14.55 6.42,14.67 6.59,14.77 6.76,14.84 6.95,14.89 7.16,14.92 7.37,14.94"/>
    </edge>
    <edge id=":D3_11" function="internal">
        <lane id=":D3_11_0" index="0" speed="1.00" length="2.02" width="0.15" shape="5.89,14.08 6.03,14.33 6.15,14.55 6.24,14.74 6.30,14.92 6.33,15.10 6.33,15.28 6.28,15.47 6.19,15.69 6.06,15.94"/>
    </edge>
    <edge id=":D3_12" function="internal">
        <lane id=":D3_12_0" index="0" speed="1.00" length="1.96" width="0.15" shape="5.76,14.15 5.88,14.35 6.02,14.52 6.17,14.67 6.34,14.80 6.52,14.90 6.71,14.98 6.92,15.04 7.14,15.07 7.37,15.09"/>
    </edge>
    <edge id=":D3_13" function="internal">
        <lane id=":D3_13_0" index="0" speed="1.00" length="1.86" width="0.15" shape="5.76,14.15 5.89,14.38 6.00,14.58 6.09,14.76 6.15,14.93 6.18,15.09 6.17,15.26 6.13,15.44 6.05,15.64 5.93,15.87"/>
    </edge>
    <edge id=":D3_14" function="internal">
        <lane id=":D3_14_0" index="0" speed="1.00" length="1.54" width="0.15" shape="5.67,15.72 5.77,15.53 5.83,15.36 5.86,15.21 5.86,15.08 5.83,14.94 5.78,14.81 5.70,14.66 5.61,14.49 5.50,14.30"/>
    </edge>
    <edge id=":D3_15" function="internal">
        <lane id=":D3_15_0" index="0" speed="1.00" length="1.89" width="0.15" shape="5.67,15.72 6.61,14.08"/>
    </edge>
    <edge id=":D3_16" function="internal">
        <lane id=":D3_16_0" index="0" speed="1.00" length="0.72" width="0.15" shape="5.67,15.72 5.82,15.48 5.96,15.29 6.11,15.15"/>
    </edge>
    <edge id=":D3_17" function="internal">
        <lane id=":D3_17_0" index="0" speed="1.00" length="0.75" width="0.15" shape="5.80,15.79 5.91,15.58 5.98,15.40 6.02,15.23 6.02,15.08"/>
    </edge>
    <edge id=":D3_18" function="internal">
        <lane id=":D3_18_0" index="0" speed="1.00" length="1.89" width="0.15" shape="5.80,15.79 6.74,14.15"/>
    </edge>
    <edge id=":D3_19" function="internal">
        <lane id=":D3_19_0" index="0" speed="1.00" length="0.66" width="0.15" shape="5.80,15.79 5.94,15.57 6.07,15.40 6.21,15.28"/>
    </edge>
    <edge id=":D3_22" function="internal">
        <lane id=":D3_22_0" index="0" speed="1.00" length="1.30" width="0.15" shape="6.11,15.15 6.26,15.06 6.43,14.99 6.62,14.96 6.83,14.94 7.08,14.94 7.37,14.94"/>
    </edge>
    <edge id=":D3_23" function="internal">
        <lane id=":D3_23_0" index="0" speed="1.00" length="0.95" width="0.15" shape="6.02,15.08 5.99,14.94 5.93,14.78 5.85,14.62 5.75,14.44 5.63,14.23"/>
    </edge>
    <edge id=":D3_24" function="internal">
        <lane id=":D3_24_0" index="0" speed="1.00" length="1.20" width="0.15" shape="6.21,15.28 6.35,15.19 6.50,15.13 6.67,15.10 6.87,15.09 7.10,15.08 7.37,15.09"/>
    </edge>
    <edge id=":D4_0" function="internal">
        <lane id=":D4_0_0" index="0" speed="1.00" length="1.54" width="0.15" shape="2.86,9.74 2.76,9.55 2.66,9.39 2.57,9.25 2.48,9.13 2.38,9.04 2.26,8.97 2.12,8.92 1.94,8.89 1.73,8.88"/>
    </edge>
    <edge id=":D4_1" function="internal">
        <lane id=":D4_1_0" index="0" speed="1.00" length="2.28" width="0.15" shape="2.86,9.74 2.74,9.50 2.65,9.26 2.59,9.02 2.56,8.78 2.56,8.54 2.59,8.30 2.65,8.06 2.74,7.82 2.87,7.58"/>
    </edge>
    <edge id=":D4_2" function="internal">
        <lane id=":D4_2_0" index="0" speed="1.00" length="2.08" width="0.15" shape="2.86,9.74 2.72,9.47 2.64,9.23 2.61,9.02 2.64,8.84 2.73,8.69 2.87,8.58 3.06,8.50 3.31,8.45 3.62,8.44"/>
    </edge>
    <edge id=":D4_3" function="internal">
        <lane id=":D4_3_0" index="0" speed="1.00" length="1.70" width="0.15" shape="2.99,9.67 2.87,9.46 2.77,9.27 2.67,9.12 2.56,9.00 2.45,8.90 2.32,8.83 2.16,8.77 1.96,8.74 1.73,8.73"/>
    </edge>
    <edge id=":D4_4" function="internal">
        <lane id=":D4_4_0" index="0" speed="1.00" length="2.12" width="0.15" shape="2.99,9.67 2.88,9.44 2.79,9.22 2.74,9.00 2.71,8.77 2.71,8.55 2.74,8.32 2.79,8.10 2.88,7.88 3.00,7.65"/>
    </edge>
    <edge id=":D4_5" function="internal">
        <lane id=":D4_5_0" index="0" speed="1.00" length="1.72" width="0.15" shape="2.99,9.67 2.88,9.44 2.81,9.24 2.79,9.07 2.81,8.92 2.88,8.80 2.99,8.71 3.16,8.64 3.37,8.60 3.62,8.59"/>
    </edge>
    <edge id=":D4_6" function="internal">
        <lane id=":D4_6_0" index="0" speed="1.00" length="1.89" width="0.15" shape="3.62,8.88 1.73,8.88"/>
    </edge>
    <edge id=":D4_7" function="internal">
        <lane id=":D4_7_0" index="0" speed="1.00" length="0.78" width="0.15" shape="3.62,8.88 3.31,8.87 3.06,8.82 2.87,8.74"/>
    </edge>
    <edge id=":D4_8" function="internal">
        <lane id=":D4_8_0" index="0" speed="1.00" length="1.89" width="0.15" shape="3.62,8.73 1.73,8.73"/>
    </edge>
    <edge id=":D4_9" function="internal">
        <lane id=":D4_9_0" index="0" speed="1.00" length="0.64" width="0.15" shape="3.62,8.73 3.37,8.72 3.16,8.68 2.99,8.61"/>
    </edge>
    <edge id=":D4_20" function="internal">
        <lane id=":D4_20_0" index="0" speed="1.00" length="1.30" width="0.15" shape="2.87,8.74 2.73,8.63 2.64,8.48 2.61,8.30 2.64,8.09 2.73,7.85 2.87,7.58"/>
    </edge>
    <edge id=":D4_21" function="internal">
        <lane id=":D4_21_0" index="0" speed="1.00" length="1.08" width="0.15" shape="2.99,8.61 2.88,8.52 2.81,8.40 2.79,8.25 2.81,8.08 2.88,7.88 3.00,7.65"/>
    </edge>
    <edge id=":D4_10" function="internal">
        <lane id=":D4_10_0" index="0" speed="1.00" length="1.80" width="0.15" shape="3.26,7.80 3.16,7.99 3.08,8.18 3.03,8.37 3.01,8.56 3.01,8.76 3.03,8.95 3.08,9.14 3.16,9.33 3.25,9.52"/>
    </edge>
    <edge id=":D4_11" function="internal">
        <lane id=":D4_11_0" index="0" speed="1.00" length="2.02" width="0.15" shape="3.26,7.80 3.11,8.05 2.98,8.27 2.86,8.44 2.73,8.59 2.60,8.70 2.44,8.78 2.24,8.84 2.01,8.87 1.73,8.88"/>
    </edge>
    <edge id=":D4_12" function="internal">
        <lane id=":D4_12_0" index="0" speed="1.00" length="1.96" width="0.15" shape="3.13,7.73 3.02,7.94 2.94,8.14 2.89,8.35 2.86,8.56 2.86,8.76 2.89,8.97 2.94,9.18 3.02,9.39 3.12,9.59"/>
    </edge>
    <edge id=":D4_13" function="internal">
        <lane id=":D4_13_0" index="0" speed="1.00" length="1.86" width="0.15" shape="3.13,7.73 2.99,7.96 2.87,8.16 2.76,8.32 2.65,8.45 2.52,8.56 2.38,8.64 2.20,8.69 1.99,8.73 1.73,8.73"/>
    </edge>
    <edge id=":D4_14" function="internal">
        <lane id=":D4_14_0" index="0" speed="1.00" length="1.54" width="0.15" shape="1.73,8.44 1.94,8.43 2.12,8.40 2.26,8.35 2.38,8.28 2.48,8.19 2.57,8.07 2.66,7.93 2.76,7.77 2.87,7.58"/>
    </edge>
    <edge id=":D4_15" function="internal">
        <lane id=":D4_15_0" index="0" speed="1.00" length="1.89" width="0.15" shape="1.73,8.44 3.62,8.44"/>
    </edge>
    <edge id=":D4_16" function="internal">
        <lane id=":D4_16_0" index="0" speed="1.00" length="0.72" width="0.15" shape="1.73,8.44 2.01,8.45 2.24,8.48 2.43,8.54"/>
    </edge>
    <edge id=":D4_17" function="internal">
        <lane id=":D4_17_0" index="0" speed="1.00" length="0.75" width="0.15" shape="1.73,8.59 1.96,8.58 2.16,8.55 2.32,8.49 2.45,8.42"/>
    </edge>
    <edge id=":D4_18" function="internal">
        <lane id=":D4_18_0" index="0" speed="1.00" length="1.89" width="0.15" shape="1.73,8.59 3.62,8.59"/>
    </edge>
    <edge id=":D4_19" function="internal">
        <lane id=":D4_19_0" index="0" speed="1.00" length="0.83" width="0.15" shape="1.73,8.59 1.99,8.59 2.20,8.63 2.38,8.68 2.52,8.76"/>
    </edge>
    <edge id=":D4_22" function="internal">
        <lane id=":D4_22_0" index="0" speed="1.00" length="1.30" width="0.15" shape="2.43,8.54 2.59,8.62 2.73,8.73 2.86,8.88 2.98,9.05 3.11,9.27 3.25,9.52"/>
    </edge>
    <edge id=":D4_23" function="internal">
        <lane id=":D4_23_0" index="0" speed="1.00" length="0.95" width="0.15" shape="2.45,8.42 2.56,8.32 2.67,8.20 2.77,8.05 2.87,7.86 3.00,7.65"/>
    </edge>
    <edge id=":D4_24" function="internal">
        <lane id=":D4_24_0" index="0" speed="1.00" length="1.04" width="0.15" shape="2.52,8.76 2.65,8.87 2.76,9.00 2.87,9.16 2.99,9.36 3.12,9.59"/>
    </edge>
    <edge id=":D5_0" function="internal">
        <lane id=":D5_0_0" index="0" speed="1.00" length="1.89" width="0.15" shape="6.62,3.25 5.67,1.61"/>
    </edge>
    <edge id=":D5_1" function="internal">
        <lane id=":D5_1_0" index="0" speed="1.00" length="0.78" width="0.15" shape="6.62,3.25 6.48,2.98 6.39,2.74 6.36,2.53"/>
    </edge>
    <edge id=":D5_2" function="internal">
        <lane id=":D5_2_0" index="0" speed="1.00" length="1.89" width="0.15" shape="6.75,3.18 5.80,1.54"/>
    </edge>
    <edge id=":D5_3" function="internal">
        <lane id=":D5_3_0" index="0" speed="1.00" length="0.64" width="0.15" shape="6.75,3.18 6.63,2.95 6.56,2.75 6.54,2.58"/>
    </edge>
    <edge id=":D5_20" function="internal">
        <lane id=":D5_20_0" index="0" speed="1.00" length="1.30" width="0.15" shape="6.36,2.53 6.39,2.35 6.48,2.20 6.62,2.09 6.81,2.01 7.06,1.96 7.37,1.94"/>
    </edge>
    <edge id=":D5_21" function="internal">
        <lane id=":D5_21_0" index="0" speed="1.00" length="1.08" width="0.15" shape="6.54,2.58 6.56,2.43 6.63,2.31 6.75,2.22 6.91,2.15 7.12,2.11 7.37,2.09"/>
    </edge>
    <edge id=":D5_4" function="internal">
        <lane id=":D5_4_0" index="0" speed="1.00" length="1.80" width="0.15" shape="7.37,2.40 7.16,2.41 6.95,2.44 6.77,2.49 6.59,2.56 6.42,2.66 6.27,2.78 6.13,2.91 6.00,3.07 5.89,3.25"/>
    </edge>
    <edge id=":D5_5" function="internal">
        <lane id=":D5_5_0" index="0" speed="1.00" length="2.02" width="0.15" shape="7.37,2.40 7.08,2.39 6.83,2.39 6.62,2.37 6.43,2.34 6.26,2.27 6.11,2.18 5.96,2.04 5.82,1.85 5.67,1.61"/>
    </edge>
    <edge id=":D5_6" function="internal">
        <lane id=":D5_6_0" index="0" speed="1.00" length="1.96" width="0.15" shape="7.37,2.25 7.14,2.26 6.92,2.29 6.71,2.35 6.52,2.43 6.34,2.53 6.17,2.66 6.02,2.81 5.88,2.98 5.76,3.18"/>
    </edge>
    <edge id=":D5_7" function="internal">
        <lane id=":D5_7_0" index="0" speed="1.00" length="1.86" width="0.15" shape="7.37,2.25 7.10,2.25 6.87,2.24 6.68,2.23 6.50,2.20 6.35,2.14 6.21,2.05 6.07,1.93 5.94,1.76 5.80,1.54"/>
    </edge>
    <edge id=":D5_8" function="internal">
        <lane id=":D5_8_0" index="0" speed="1.00" length="1.54" width="0.15" shape="6.06,1.39 6.17,1.57 6.29,1.71 6.40,1.81 6.52,1.87 6.65,1.92 6.79,1.94 6.96,1.95 7.15,1.95 7.37,1.94"/>
    </edge>
    <edge id=":D5_9" function="internal">
        <lane id=":D5_9_0" index="0" speed="1.00" length="1.89" width="0.15" shape="6.06,1.39 7.01,3.03"/>
    </edge>
    <edge id=":D5_10" function="internal">
        <lane id=":D5_10_0" index="0" speed="1.00" length="0.72" width="0.15" shape="6.06,1.39 6.19,1.64 6.28,1.86 6.33,2.05"/>
    </edge>
    <edge id=":D5_11" function="internal">
        <lane id=":D5_11_0" index="0" speed="1.00" length="0.75" width="0.15" shape="5.93,1.46 6.06,1.66 6.18,1.82 6.30,1.93 6.43,2.01"/>
    </edge>
    <edge id=":D5_12" function="internal">
        <lane id=":D5_12_0" index="0" speed="1.00" length="1.89" width="0.15" shape="5.93,1.46 6.88,3.10"/>
    </edge>
    <edge id=":D5_13" function="internal">
        <lane id=":D5_13_0" index="0" speed="1.00" length="0.66" width="0.15" shape="5.93,1.46 6.05,1.69 6.13,1.89 6.17,2.07"/>
    </edge>
    <edge id=":D5_22" function="internal">
        <lane id=":D5_22_0" index="0" speed="1.00" length="1.30" width="0.15" shape="6.33,2.05 6.33,2.23 6.30,2.41 6.24,2.59 6.15,2.78 6.03,3.00 5.89,3.25"/>
    </edge>
    <edge id=":D5_23" function="internal">
        <lane id=":D5_23_0" index="0" speed="1.00" length="0.95" width="0.15" shape="6.43,2.01 6.57,2.06 6.73,2.08 6.92,2.09 7.13,2.10 7.37,2.09"/>
    </edge>
    <edge id=":D5_24" function="internal">
        <lane id=":D5_24_0" index="0" speed="1.00" length="1.20" width="0.15" shape="6.17,2.07 6.18,2.24 6.15,2.40 6.09,2.57 6.00,2.75 5.89,2.95 5.76,3.18"/>
    </edge>
    <edge id=":D5_14" function="internal">
        <lane id=":D5_14_0" index="0" speed="1.00" length="1.54" width="0.15" shape="5.50,3.03 5.61,2.84 5.70,2.67 5.78,2.52 5.83,2.39 5.86,2.25 5.86,2.12 5.83,1.97 5.77,1.80 5.67,1.61"/>
    </edge>
    <edge id=":D5_15" function="internal">
        <lane id=":D5_15_0" index="0" speed="1.00" length="2.28" width="0.15" shape="5.50,3.03 5.64,2.80 5.80,2.60 5.98,2.43 6.17,2.28 6.38,2.16 6.61,2.07 6.85,2.00 7.10,1.96 7.37,1.94"/>
    </edge>
    <edge id=":D5_16" function="internal">
        <lane id=":D5_16_0" index="0" speed="1.00" length="2.08" width="0.15" shape="5.50,3.03 5.66,2.77 5.83,2.57 6.00,2.45 6.17,2.38 6.33,2.38 6.50,2.45 6.67,2.58 6.84,2.77 7.01,3.03"/>
    </edge>
    <edge id=":D5_17" function="internal">
        <lane id=":D5_17_0" index="0" speed="1.00" length="1.70" width="0.15" shape="5.63,3.10 5.75,2.89 5.85,2.71 5.93,2.54 5.99,2.39 6.02,2.25 6.02,2.09 5.98,1.93 5.91,1.75 5.80,1.54"/>
    </edge>
    <edge id=":D5_18" function="internal">
        <lane id=":D5_18_0" index="0" speed="1.00" length="2.12" width="0.15" shape="5.63,3.10 5.76,2.89 5.91,2.70 6.08,2.54 6.26,2.41 6.45,2.29 6.66,2.21 6.88,2.14 7.12,2.11 7.37,2.09"/>
    </edge>
    <edge id=":D5_19" function="internal">
        <lane id=":D5_19_0" index="0" speed="1.00" length="1.72" width="0.15" shape="5.63,3.10 5.76,2.89 5.90,2.73 6.04,2.62 6.18,2.57 6.32,2.57 6.46,2.62 6.60,2.73 6.74,2.89 6.88,3.10"/>
    </edge>
    <edge id=":D6_0" function="internal">
        <lane id=":D6_0_0" index="0" speed="1.00" length="1.80" width="0.15" shape="14.11,3.25 14.00,3.07 13.87,2.91 13.73,2.78 13.58,2.66 13.41,2.56 13.23,2.49 13.05,2.44 12.84,2.41 12.63,2.40"/>
    </edge>
    <edge id=":D6_1" function="internal">
        <lane id=":D6_1_0" index="0" speed="1.00" length="2.02" width="0.15" shape="14.11,3.25 13.97,3.00 13.85,2.78 13.76,2.59 13.70,2.41 13.67,2.23 13.67,2.05 13.72,1.86 13.81,1.64 13.94,1.39"/>
    </edge>
    <edge id=":D6_2" function="internal">
        <lane id=":D6_2_0" index="0" speed="1.00" length="1.96" width="0.15" shape="14.24,3.18 14.12,2.98 13.98,2.81 13.83,2.66 13.66,2.53 13.48,2.43 13.29,2.35 13.08,2.29 12.86,2.26 12.63,2.25"/>
    </edge>
    <edge id=":D6_3" function="internal">
        <lane id=":D6_3_0" index="0" speed="1.00" length="1.86" width="0.15" shape="14.24,3.18 14.11,2.95 14.00,2.75 13.91,2.57 13.85,2.40 13.82,2.24 13.83,2.07 13.87,1.89 13.95,1.69 14.07,1.46"/>
    </edge>
    <edge id=":D6_4" function="internal">
        <lane id=":D6_4_0" index="0" speed="1.00" length="1.54" width="0.15" shape="14.33,1.61 14.23,1.80 14.17,1.97 14.14,2.12 14.14,2.25 14.17,2.39 14.22,2.52 14.30,2.67 14.39,2.84 14.50,3.03"/>
    </edge>
    <edge id=":D6_5" function="internal">
        <lane id=":D6_5_0" index="0" speed="1.00" length="1.89" width="0.15" shape="14.33,1.61 13.38,3.25"/>
    </edge>
    <edge id=":D6_6" function="internal">
        <lane id=":D6_6_0" index="0" speed="1.00" length="0.72" width="0.15" shape="14.33,1.61 14.18,1.85 14.04,2.04 13.89,2.18"/>
    </edge>
    <edge id=":D6_7" function="internal">
        <lane id=":D6_7_0" index="0" speed="1.00" length="0.75" width="0.15" shape="14.20,1.54 14.09,1.75 14.02,1.93 13.98,2.09 13.98,2.25"/>
    </edge>
    <edge id=":D6_8" function="internal">
        <lane id=":D6_8_0" index="0" speed="1.00" length="1.89" width="0.15" shape="14.20,1.54 13.25,3.18"/>
    </edge>
    <edge id=":D6_9" function="internal">
        <lane id=":D6_9_0" index="0" speed="1.00" length="0.83" width="0.15" shape="14.20,1.54 14.06,1.76 13.93,1.93 13.79,2.05 13.65,2.14"/>
    </edge>
    <edge id=":D6_20" function="internal">
        <lane id=":D6_20_0" index="0" speed="1.00" length="1.30" width="0.15" shape="13.89,2.18 13.74,2.27 13.57,2.34 13.38,2.37 13.17,2.39 12.92,2.39 12.63,2.40"/>
    </edge>
    <edge id=":D6_21" function="internal">
        <lane id=":D6_21_0" index="0" speed="1.00" length="0.95" width="0.15" shape="13.98,2.25 14.01,2.39 14.07,2.54 14.15,2.71 14.25,2.89 14.37,3.10"/>
    </edge>
    <edge id=":D6_22" function="internal">
        <lane id=":D6_22_0" index="0" speed="1.00" length="1.04" width="0.15" shape="13.65,2.14 13.50,2.20 13.32,2.23 13.13,2.24 12.90,2.25 12.63,2.25"/>
    </edge>
    <edge id=":D6_10" function="internal">
        <lane id=":D6_10_0" index="0" speed="1.00" length="1.54" width="0.15" shape="12.63,1.94 12.85,1.95 13.04,1.95 13.21,1.94 13.35,1.92 13.48,1.87 13.60,1.81 13.71,1.71 13.83,1.57 13.94,1.39"/>
    </edge>
    <edge id=":D6_11" function="internal">
        <lane id=":D6_11_0" index="0" speed="1.00" length="2.28" width="0.15" shape="12.63,1.94 12.90,1.96 13.15,2.00 13.39,2.07 13.62,2.16 13.83,2.28 14.02,2.43 14.20,2.60 14.36,2.80 14.50,3.03"/>
    </edge>
    <edge id=":D6_12" function="internal">
        <lane id=":D6_12_0" index="0" speed="1.00" length="2.08" width="0.15" shape="12.63,1.94 12.94,1.96 13.19,2.01 13.38,2.09 13.52,2.20 13.61,2.35 13.64,2.53 13.61,2.74 13.52,2.98 13.38,3.25"/>
    </edge>
    <edge id=":D6_13" function="internal">
        <lane id=":D6_13_0" index="0" speed="1.00" length="1.70" width="0.15" shape="12.63,2.09 12.87,2.10 13.08,2.09 13.27,2.08 13.43,2.06 13.57,2.01 13.70,1.93 13.82,1.82 13.94,1.66 14.07,1.46"/>
    </edge>
    <edge id=":D6_14" function="internal">
        <lane id=":D6_14_0" index="0" speed="1.00" length="2.12" width="0.15" shape="12.63,2.09 12.88,2.11 13.12,2.14 13.34,2.21 13.55,2.29 13.74,2.41 13.92,2.54 14.09,2.70 14.24,2.89 14.37,3.10"/>
    </edge>
    <edge id=":D6_15" function="internal">
        <lane id=":D6_15_0" index="0" speed="1.00" length="1.72" width="0.15" shape="12.63,2.09 12.88,2.11 13.09,2.15 13.25,2.22 13.37,2.31 13.44,2.43 13.46,2.58 13.44,2.75 13.37,2.95 13.25,3.18"/>
    </edge>
    <edge id=":D6_16" function="internal">
        <lane id=":D6_16_0" index="0" speed="1.00" length="1.89" width="0.15" shape="12.99,3.03 13.94,1.39"/>
    </edge>
    <edge id=":D6_17" function="internal">
        <lane id=":D6_17_0" index="0" speed="1.00" length="0.78" width="0.15" shape="12.99,3.03 13.16,2.77 13.33,2.58 13.50,2.45"/>
    </edge>
    <edge id=":D6_18" function="internal">
        <lane id=":D6_18_0" index="0" speed="1.00" length="1.89" width="0.15" shape="13.12,3.10 14.07,1.46"/>
    </edge>
    <edge id=":D6_19" function="internal">
        <lane id=":D6_19_0" index="0" speed="1.00" length="0.64" width="0.15" shape="13.12,3.10 13.26,2.89 13.40,2.73 13.54,2.62"/>
    </edge>
    <edge id=":D6_23" function="internal">
        <lane id=":D6_23_0" index="0" speed="1.00" length="1.30" width="0.15" shape="13.50,2.45 13.67,2.38 13.83,2.38 14.00,2.45 14.17,2.57 14.34,2.77 14.50,3.03"/>
    </edge>
    <edge id=":D6_24" function="internal">
        <lane id=":D6_24_0" index="0" speed="1.00" length="1.08" width="0.15" shape="13.54,2.62 13.68,2.57 13.82,2.57 13.96,2.62 14.10,2.73 14.24,2.89 14.37,3.10"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="1.00" length="2.28" width="0.15" shape="19.64,7.58 19.76,7.82 19.85,8.06 19.91,8.30 19.94,8.54 19.94,8.78 19.91,9.02 19.85,9.26 19.76,9.50 19.64,9.74"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="1.00" length="0.96" width="0.15" shape="19.64,7.58 19.77,7.85 19.86,8.09 19.89,8.30 19.86,8.48"/>
    </edge>
    <edge id=":E1_2" function="internal">
        <lane id=":E1_2_0" index="0" speed="1.00" length="2.12" width="0.15" shape="19.51,7.65 19.62,7.88 19.71,8.10 19.76,8.32 19.79,8.55 19.79,8.77 19.76,9.00 19.71,9.22 19.62,9.44 19.51,9.67"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="1.00" length="0.79" width="0.15" shape="19.51,7.65 19.62,7.88 19.69,8.08 19.71,8.25 19.69,8.40"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="1.00" length="1.12" width="0.15" shape="19.86,8.48 19.77,8.63 19.64,8.74 19.44,8.82 19.19,8.87 18.88,8.88"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="1.00" length="0.93" width="0.15" shape="19.69,8.40 19.62,8.52 19.51,8.61 19.34,8.68 19.13,8.72 18.88,8.73"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="1.00" length="2.08" width="0.15" shape="18.88,8.44 19.19,8.45 19.44,8.50 19.64,8.58 19.77,8.69 19.86,8.84 19.89,9.02 19.86,9.23 19.77,9.47 19.64,9.74"/>
        <lane id=":E1_4_1" index="1" speed="1.00" length="1.72" width="0.15" shape="18.88,8.59 19.13,8.60 19.34,8.64 19.51,8.71 19.62,8.80 19.69,8.92 19.71,9.07 19.69,9.24 19.62,9.44 19.51,9.67"/>
    </edge>
    <edge id=":E1_6" function="internal">
        <lane id=":E1_6_0" index="0" speed="1.00" length="1.80" width="0.15" shape="19.25,9.52 19.34,9.33 19.42,9.14 19.47,8.95 19.49,8.76 19.49,8.56 19.47,8.37 19.42,8.18 19.34,7.99 19.25,7.80"/>
        <lane id=":E1_6_1" index="1" speed="1.00" length="1.96" width="0.15" shape="19.38,9.59 19.48,9.38 19.56,9.18 19.61,8.97 19.64,8.76 19.64,8.56 19.61,8.35 19.56,8.14 19.48,7.94 19.38,7.73"/>
    </edge>
    <edge id=":E2_0" function="internal">
        <lane id=":E2_0_0" index="0" speed="1.00" length="2.28" width="0.15" shape="15.75,16.46 15.61,16.69 15.45,16.89 15.27,17.06 15.08,17.21 14.87,17.33 14.64,17.42 14.40,17.49 14.15,17.53 13.88,17.55"/>
    </edge>
    <edge id=":E2_1" function="internal">
        <lane id=":E2_1_0" index="0" speed="1.00" length="0.95" width="0.15" shape="15.75,16.46 15.59,16.72 15.42,16.91 15.25,17.04 15.08,17.11"/>
    </edge>
    <edge id=":E2_2" function="internal">
        <lane id=":E2_2_0" index="0" speed="1.00" length="2.12" width="0.15" shape="15.62,16.39 15.49,16.60 15.34,16.79 15.17,16.95 14.99,17.08 14.80,17.20 14.59,17.28 14.37,17.35 14.13,17.38 13.88,17.39"/>
    </edge>
    <edge id=":E2_3" function="internal">
        <lane id=":E2_3_0" index="0" speed="1.00" length="0.79" width="0.15" shape="15.62,16.39 15.49,16.60 15.35,16.76 15.21,16.87 15.07,16.92"/>
    </edge>
    <edge id=":E2_8" function="internal">
        <lane id=":E2_8_0" index="0" speed="1.00" length="1.12" width="0.15" shape="15.08,17.11 14.92,17.11 14.75,17.04 14.58,16.91 14.41,16.72 14.24,16.46"/>
    </edge>
    <edge id=":E2_9" function="internal">
        <lane id=":E2_9_0" index="0" speed="1.00" length="0.93" width="0.15" shape="15.07,16.92 14.93,16.92 14.79,16.87 14.65,16.76 14.51,16.60 14.37,16.39"/>
    </edge>
    <edge id=":E2_4" function="internal">
        <lane id=":E2_4_0" index="0" speed="1.00" length="2.08" width="0.15" shape="14.63,16.24 14.77,16.51 14.86,16.75 14.89,16.96 14.86,17.14 14.77,17.29 14.63,17.40 14.44,17.48 14.19,17.53 13.88,17.55"/>
        <lane id=":E2_4_1" index="1" speed="1.00" length="1.72" width="0.15" shape="14.50,16.31 14.62,16.54 14.69,16.74 14.71,16.91 14.69,17.06 14.62,17.18 14.50,17.27 14.34,17.34 14.13,17.38 13.88,17.39"/>
    </edge>
    <edge id=":E2_6" function="internal">
        <lane id=":E2_6_0" index="0" speed="1.00" length="1.80" width="0.15" shape="13.88,17.09 14.09,17.08 14.30,17.05 14.48,17.00 14.66,16.93 14.83,16.83 14.98,16.71 15.12,16.58 15.25,16.42 15.36,16.24"/>
        <lane id=":E2_6_1" index="1" speed="1.00" length="1.96" width="0.15" shape="13.88,17.25 14.11,17.23 14.33,17.20 14.54,17.14 14.73,17.06 14.91,16.96 15.08,16.83 15.23,16.68 15.37,16.51 15.49,16.31"/>
    </edge>
    <edge id=":E3_0" function="internal">
        <lane id=":E3_0_0" index="0" speed="1.00" length="2.28" width="0.15" shape="6.12,17.55 5.85,17.53 5.60,17.49 5.36,17.42 5.13,17.33 4.92,17.21 4.73,17.06 4.55,16.89 4.39,16.69 4.25,16.46"/>
    </edge>
    <edge id=":E3_1" function="internal">
        <lane id=":E3_1_0" index="0" speed="1.00" length="0.96" width="0.15" shape="6.12,17.55 5.81,17.53 5.56,17.48 5.37,17.40 5.23,17.29"/>
    </edge>
    <edge id=":E3_2" function="internal">
        <lane id=":E3_2_0" index="0" speed="1.00" length="2.12" width="0.15" shape="6.12,17.39 5.87,17.38 5.63,17.35 5.41,17.28 5.20,17.20 5.01,17.08 4.83,16.95 4.66,16.79 4.51,16.60 4.38,16.39"/>
    </edge>
    <edge id=":E3_3" function="internal">
        <lane id=":E3_3_0" index="0" speed="1.00" length="0.79" width="0.15" shape="6.12,17.39 5.87,17.38 5.66,17.34 5.50,17.27 5.38,17.18"/>
    </edge>
    <edge id=":E3_8" function="internal">
        <lane id=":E3_8_0" index="0" speed="1.00" length="1.12" width="0.15" shape="5.23,17.29 5.14,17.14 5.11,16.96 5.14,16.75 5.23,16.51 5.37,16.24"/>
    </edge>
    <edge id=":E3_9" function="internal">
        <lane id=":E3_9_0" index="0" speed="1.00" length="0.93" width="0.15" shape="5.38,17.18 5.31,17.06 5.29,16.91 5.31,16.74 5.38,16.54 5.50,16.31"/>
    </edge>
    <edge id=":E3_4" function="internal">
        <lane id=":E3_4_0" index="0" speed="1.00" length="2.08" width="0.15" shape="5.76,16.46 5.59,16.72 5.42,16.91 5.25,17.04 5.08,17.11 4.92,17.11 4.75,17.04 4.58,16.91 4.41,16.72 4.25,16.46"/>
        <lane id=":E3_4_1" index="1" speed="1.00" length="1.72" width="0.15" shape="5.63,16.39 5.49,16.60 5.35,16.76 5.21,16.87 5.07,16.92 4.93,16.92 4.79,16.87 4.65,16.76 4.51,16.60 4.38,16.39"/>
    </edge>
    <edge id=":E3_6" function="internal">
        <lane id=":E3_6_0" index="0" speed="1.00" length="1.80" width="0.15" shape="4.64,16.24 4.75,16.42 4.88,16.58 5.02,16.71 5.17,16.83 5.34,16.93 5.52,17.00 5.70,17.05 5.91,17.08 6.12,17.09"/>
        <lane id=":E3_6_1" index="1" speed="1.00" length="1.96" width="0.15" shape="4.51,16.31 4.63,16.51 4.77,16.68 4.92,16.83 5.09,16.96 5.27,17.06 5.46,17.14 5.67,17.20 5.89,17.23 6.12,17.25"/>
    </edge>
    <edge id=":E4_0" function="internal">
        <lane id=":E4_0_0" index="0" speed="1.00" length="2.28" width="0.15" shape="0.36,9.74 0.24,9.50 0.15,9.26 0.09,9.02 0.06,8.78 0.06,8.54 0.09,8.30 0.15,8.06 0.24,7.82 0.36,7.58"/>
    </edge>
    <edge id=":E4_1" function="internal">
        <lane id=":E4_1_0" index="0" speed="1.00" length="0.96" width="0.15" shape="0.36,9.74 0.23,9.47 0.14,9.23 0.11,9.02 0.14,8.84"/>
    </edge>
    <edge id=":E4_2" function="internal">
        <lane id=":E4_2_0" index="0" speed="1.00" length="2.12" width="0.15" shape="0.49,9.67 0.38,9.44 0.29,9.22 0.24,9.00 0.21,8.77 0.21,8.55 0.24,8.32 0.29,8.10 0.38,7.88 0.49,7.65"/>
    </edge>
    <edge id=":E4_3" function="internal">
        <lane id=":E4_3_0" index="0" speed="1.00" length="0.79" width="0.15" shape="0.49,9.67 0.38,9.44 0.31,9.24 0.29,9.07 0.31,8.92"/>
    </edge>
    <edge id=":E4_8" function="internal">
        <lane id=":E4_8_0" index="0" speed="1.00" length="1.12" width="0.15" shape="0.14,8.84 0.23,8.69 0.36,8.58 0.56,8.50 0.81,8.45 1.12,8.44"/>
    </edge>
    <edge id=":E4_9" function="internal">
        <lane id=":E4_9_0" index="0" speed="1.00" length="0.93" width="0.15" shape="0.31,8.92 0.38,8.80 0.49,8.71 0.66,8.64 0.87,8.60 1.12,8.59"/>
    </edge>
    <edge id=":E4_4" function="internal">
        <lane id=":E4_4_0" index="0" speed="1.00" length="2.08" width="0.15" shape="1.12,8.88 0.81,8.87 0.56,8.82 0.36,8.74 0.23,8.63 0.14,8.48 0.11,8.30 0.14,8.09 0.23,7.85 0.36,7.58"/>
        <lane id=":E4_4_1" index="1" speed="1.00" length="1.72" width="0.15" shape="1.12,8.73 0.87,8.72 0.66,8.68 0.49,8.61 0.38,8.52 0.31,8.40 0.29,8.25 0.31,8.08 0.38,7.88 0.49,7.65"/>
    </edge>
    <edge id=":E4_6" function="internal">
        <lane id=":E4_6_0" index="0" speed="1.00" length="1.80" width="0.15" shape="0.75,7.80 0.66,7.99 0.58,8.18 0.53,8.37 0.51,8.56 0.51,8.76 0.53,8.95 0.58,9.14 0.66,9.33 0.75,9.52"/>
        <lane id=":E4_6_1" index="1" speed="1.00" length="1.96" width="0.15" shape="0.62,7.73 0.52,7.94 0.44,8.14 0.39,8.35 0.36,8.56 0.36,8.76 0.39,8.97 0.44,9.18 0.52,9.38 0.62,9.59"/>
    </edge>
    <edge id=":E5_0" function="internal">
        <lane id=":E5_0_0" index="0" speed="1.00" length="2.08" width="0.15" shape="5.36,1.08 5.22,0.81 5.14,0.57 5.11,0.36 5.14,0.18 5.23,0.03 5.36,-0.08 5.56,-0.16 5.81,-0.21 6.12,-0.22"/>
        <lane id=":E5_0_1" index="1" speed="1.00" length="1.72" width="0.15" shape="5.49,1.01 5.38,0.78 5.31,0.58 5.29,0.41 5.31,0.26 5.38,0.14 5.49,0.05 5.66,-0.02 5.86,-0.06 6.12,-0.07"/>
    </edge>
    <edge id=":E5_2" function="internal">
        <lane id=":E5_2_0" index="0" speed="1.00" length="1.80" width="0.15" shape="6.12,0.22 5.91,0.24 5.70,0.27 5.51,0.32 5.34,0.39 5.17,0.49 5.02,0.61 4.88,0.74 4.75,0.90 4.63,1.08"/>
        <lane id=":E5_2_1" index="1" speed="1.00" length="1.96" width="0.15" shape="6.12,0.07 5.89,0.09 5.67,0.12 5.46,0.18 5.27,0.26 5.09,0.36 4.92,0.49 4.77,0.64 4.63,0.81 4.50,1.01"/>
    </edge>
    <edge id=":E5_4" function="internal">
        <lane id=":E5_4_0" index="0" speed="1.00" length="2.28" width="0.15" shape="4.25,0.86 4.39,0.63 4.55,0.43 4.73,0.26 4.92,0.11 5.13,-0.01 5.36,-0.10 5.59,-0.17 5.85,-0.21 6.12,-0.22"/>
    </edge>
    <edge id=":E5_5" function="internal">
        <lane id=":E5_5_0" index="0" speed="1.00" length="0.96" width="0.15" shape="4.25,0.86 4.41,0.60 4.58,0.41 4.75,0.28 4.92,0.21"/>
    </edge>
    <edge id=":E5_6" function="internal">
        <lane id=":E5_6_0" index="0" speed="1.00" length="2.12" width="0.15" shape="4.37,0.93 4.51,0.72 4.66,0.53 4.83,0.37 5.01,0.24 5.20,0.12 5.41,0.04 5.63,-0.03 5.87,-0.06 6.12,-0.07"/>
    </edge>
    <edge id=":E5_7" function="internal">
        <lane id=":E5_7_0" index="0" speed="1.00" length="0.79" width="0.15" shape="4.37,0.93 4.51,0.72 4.65,0.56 4.79,0.45 4.93,0.40"/>
    </edge>
    <edge id=":E5_8" function="internal">
        <lane id=":E5_8_0" index="0" speed="1.00" length="1.12" width="0.15" shape="4.92,0.21 5.08,0.21 5.25,0.28 5.42,0.41 5.59,0.60 5.75,0.86"/>
    </edge>
    <edge id=":E5_9" function="internal">
        <lane id=":E5_9_0" index="0" speed="1.00" length="0.93" width="0.15" shape="4.93,0.40 5.07,0.40 5.21,0.45 5.35,0.56 5.49,0.72 5.62,0.93"/>
    </edge>
    <edge id=":E6_0" function="internal">
        <lane id=":E6_0_0" index="0" speed="1.00" length="1.80" width="0.15" shape="15.37,1.08 15.25,0.90 15.12,0.74 14.98,0.61 14.83,0.49 14.66,0.39 14.49,0.32 14.30,0.27 14.09,0.24 13.88,0.22"/>
        <lane id=":E6_0_1" index="1" speed="1.00" length="1.96" width="0.15" shape="15.50,1.01 15.37,0.81 15.23,0.64 15.08,0.49 14.91,0.36 14.73,0.26 14.54,0.18 14.33,0.12 14.11,0.09 13.88,0.07"/>
    </edge>
    <edge id=":E6_2" function="internal">
        <lane id=":E6_2_0" index="0" speed="1.00" length="2.28" width="0.15" shape="13.88,-0.22 14.15,-0.21 14.41,-0.17 14.64,-0.10 14.87,-0.01 15.08,0.11 15.27,0.26 15.45,0.43 15.61,0.63 15.75,0.86"/>
    </edge>
    <edge id=":E6_3" function="internal">
        <lane id=":E6_3_0" index="0" speed="1.00" length="0.96" width="0.15" shape="13.88,-0.22 14.19,-0.21 14.44,-0.16 14.64,-0.08 14.77,0.03"/>
    </edge>
    <edge id=":E6_4" function="internal">
        <lane id=":E6_4_0" index="0" speed="1.00" length="2.12" width="0.15" shape="13.88,-0.07 14.13,-0.06 14.37,-0.03 14.59,0.04 14.80,0.12 14.99,0.24 15.17,0.37 15.34,0.53 15.49,0.72 15.63,0.93"/>
    </edge>
    <edge id=":E6_5" function="internal">
        <lane id=":E6_5_0" index="0" speed="1.00" length="0.79" width="0.15" shape="13.88,-0.07 14.14,-0.06 14.34,-0.02 14.51,0.05 14.62,0.14"/>
    </edge>
    <edge id=":E6_8" function="internal">
        <lane id=":E6_8_0" index="0" speed="1.00" length="1.12" width="0.15" shape="14.77,0.03 14.86,0.18 14.89,0.36 14.86,0.57 14.78,0.81 14.64,1.08"/>
    </edge>
    <edge id=":E6_9" function="internal">
        <lane id=":E6_9_0" index="0" speed="1.00" length="0.93" width="0.15" shape="14.62,0.14 14.69,0.26 14.71,0.41 14.69,0.58 14.62,0.78 14.51,1.01"/>
    </edge>
    <edge id=":E6_6" function="internal">
        <lane id=":E6_6_0" index="0" speed="1.00" length="2.08" width="0.15" shape="14.25,0.86 14.41,0.60 14.58,0.41 14.75,0.28 14.92,0.21 15.08,0.21 15.25,0.28 15.42,0.41 15.59,0.60 15.75,0.86"/>
        <lane id=":E6_6_1" index="1" speed="1.00" length="1.72" width="0.15" shape="14.38,0.93 14.51,0.72 14.65,0.56 14.79,0.45 14.93,0.40 15.07,0.40 15.21,0.45 15.35,0.56 15.49,0.72 15.63,0.93"/>
    </edge>

    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="1.00" length="0.96" width="0.15" shape="12.31,9.44 11.83,10.27"/>
        <lane id="B1B2_1" index="1" speed="1.00" length="0.96" width="0.15" shape="12.18,9.37 11.70,10.20"/>
    </edge>
    <edge id="B1B6" from="B1" to="B6" priority="-1">
        <lane id="B1B6_0" index="0" speed="1.00" length="0.95" width="0.15" shape="11.92,8.10 11.44,7.28"/>
        <lane id="B1B6_1" index="1" speed="1.00" length="0.95" width="0.15" shape="12.05,8.03 11.57,7.21"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="1.00" length="0.61" width="0.15" shape="13.27,8.44 13.88,8.44"/>
        <lane id="B1C1_1" index="1" speed="1.00" length="0.61" width="0.15" shape="13.27,8.59 13.88,8.59"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="1.00" length="0.96" width="0.15" shape="11.44,10.05 11.92,9.22"/>
        <lane id="B2B1_1" index="1" speed="1.00" length="0.96" width="0.15" shape="11.57,10.12 12.05,9.29"/>
    </edge>
    <edge id="B2B3" from="B2" to="B3" priority="-1">
        <lane id="B2B3_0" index="0" speed="1.00" length="0.95" width="0.15" shape="10.48,11.05 9.52,11.05"/>
        <lane id="B2B3_1" index="1" speed="1.00" length="0.95" width="0.15" shape="10.48,10.90 9.52,10.90"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="1.00" length="0.60" width="0.15" shape="11.83,11.39 12.13,11.91"/>
        <lane id="B2C2_1" index="1" speed="1.00" length="0.60" width="0.15" shape="11.70,11.46 12.00,11.98"/>
    </edge>
    <edge id="B3B2" from="B3" to="B2" priority="-1">
        <lane id="B3B2_0" index="0" speed="1.00" length="0.95" width="0.15" shape="9.52,10.61 10.48,10.61"/>
        <lane id="B3B2_1" index="1" speed="1.00" length="0.95" width="0.15" shape="9.52,10.76 10.48,10.76"/>
    </edge>
    <edge id="B3B4" from="B3" to="B4" priority="-1">
        <lane id="B3B4_0" index="0" speed="1.00" length="0.96" width="0.15" shape="8.17,10.27 7.69,9.44"/>
        <lane id="B3B4_1" index="1" speed="1.00" length="0.96" width="0.15" shape="8.30,10.20 7.82,9.37"/>
    </edge>
    <edge id="B3C3" from="B3" to="C3" priority="-1">
        <lane id="B3C3_0" index="0" speed="1.00" length="0.60" width="0.15" shape="8.56,11.61 8.26,12.13"/>
        <lane id="B3C3_1" index="1" speed="1.00" length="0.60" width="0.15" shape="8.43,11.54 8.13,12.06"/>
    </edge>
    <edge id="B4B3" from="B4" to="B3" priority="-1">
        <lane id="B4B3_0" index="0" speed="1.00" length="0.96" width="0.15" shape="8.08,9.22 8.56,10.05"/>
        <lane id="B4B3_1" index="1" speed="1.00" length="0.96" width="0.15" shape="7.95,9.29 8.43,10.12"/>
    </edge>
    <edge id="B4B5" from="B4" to="B5" priority="-1">
        <lane id="B4B5_0" index="0" speed="1.00" length="0.95" width="0.15" shape="7.69,7.88 8.17,7.06"/>
        <lane id="B4B5_1" index="1" speed="1.00" length="0.95" width="0.15" shape="7.82,7.95 8.30,7.13"/>
    </edge>
    <edge id="B4C4" from="B4" to="C4" priority="-1">
        <lane id="B4C4_0" index="0" speed="1.00" length="0.61" width="0.15" shape="6.73,8.88 6.12,8.88"/>
        <lane id="B4C4_1" index="1" speed="1.00" length="0.61" width="0.15" shape="6.73,8.73 6.12,8.73"/>
    </edge>
    <edge id="B5B4" from="B5" to="B4" priority="-1">
        <lane id="B5B4_0" index="0" speed="1.00" length="0.95" width="0.15" shape="8.56,7.28 8.08,8.10"/>
        <lane id="B5B4_1" index="1" speed="1.00" length="0.95" width="0.15" shape="8.43,7.21 7.95,8.03"/>
    </edge>
    <edge id="B5B6" from="B5" to="B6" priority="-1">
        <lane id="B5B6_0" index="0" speed="1.00" length="0.95" width="0.15" shape="9.52,6.28 10.48,6.28"/>
        <lane id="B5B6_1" index="1" speed="1.00" length="0.95" width="0.15" shape="9.52,6.42 10.48,6.42"/>
    </edge>
    <edge id="B5C5" from="B5" to="C5" priority="-1">
        <lane id="B5C5_0" index="0" speed="1.00" length="0.61" width="0.15" shape="8.17,5.94 7.86,5.41"/>
        <lane id="B5C5_1" index="1" speed="1.00" length="0.61" width="0.15" shape="8.30,5.87 7.99,5.34"/>
    </edge>
    <edge id="B6B1" from="B6" to="B1" priority="-1">
        <lane id="B6B1_0" index="0" speed="1.00" length="0.95" width="0.15" shape="11.83,7.06 12.31,7.88"/>
        <lane id="B6B1_1" index="1" speed="1.00" length="0.95" width="0.15" shape="11.70,7.13 12.18,7.95"/>
    </edge>
    <edge id="B6B5" from="B6" to="B5" priority="-1">
        <lane id="B6B5_0" index="0" speed="1.00" length="0.95" width="0.15" shape="10.48,6.72 9.52,6.72"/>
        <lane id="B6B5_1" index="1" speed="1.00" length="0.95" width="0.15" shape="10.48,6.58 9.52,6.58"/>
    </edge>
    <edge id="B6C6" from="B6" to="C6" priority="-1">
        <lane id="B6C6_0" index="0" speed="1.00" length="0.61" width="0.15" shape="11.44,5.72 11.75,5.19"/>
        <lane id="B6C6_1" index="1" speed="1.00" length="0.61" width="0.15" shape="11.57,5.79 11.88,5.26"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="1.00" length="0.61" width="0.15" shape="13.88,8.88 13.27,8.88"/>
        <lane id="C1B1_1" index="1" speed="1.00" length="0.61" width="0.15" shape="13.88,8.73 13.27,8.73"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="1.00" length="2.76" width="0.15" shape="14.64,9.74 13.25,12.13"/>
        <lane id="C1C2_1" index="1" speed="1.00" length="2.76" width="0.15" shape="14.51,9.67 13.12,12.06"/>
    </edge>
    <edge id="C1C6" from="C1" to="C6" priority="-1">
        <lane id="C1C6_0" index="0" speed="1.00" length="2.76" width="0.15" shape="14.25,7.80 12.87,5.41"/>
        <lane id="C1C6_1" index="1" speed="1.00" length="2.76" width="0.15" shape="14.38,7.73 13.00,5.34"/>
    </edge>
    <edge id="C1D1" from="C1" to="D1" priority="-1">
        <lane id="C1D1_0" index="0" speed="1.00" length="0.61" width="0.15" shape="15.77,8.44 16.38,8.44"/>
        <lane id="C1D1_1" index="1" speed="1.00" length="0.61" width="0.15" shape="15.77,8.59 16.38,8.59"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="1.00" length="0.60" width="0.15" shape="11.74,12.13 11.44,11.61"/>
        <lane id="C2B2_1" index="1" speed="1.00" length="0.60" width="0.15" shape="11.87,12.06 11.57,11.54"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="1.00" length="2.76" width="0.15" shape="12.86,11.91 14.25,9.52"/>
        <lane id="C2C1_1" index="1" speed="1.00" length="2.76" width="0.15" shape="12.99,11.98 14.38,9.59"/>
    </edge>
    <edge id="C2C3" from="C2" to="C3" priority="-1">
        <lane id="C2C3_0" index="0" speed="1.00" length="2.76" width="0.15" shape="11.38,13.21 8.62,13.21"/>
        <lane id="C2C3_1" index="1" speed="1.00" length="2.76" width="0.15" shape="11.38,13.06 8.62,13.06"/>
    </edge>
    <edge id="C2D2" from="C2" to="D2" priority="-1">
        <lane id="C2D2_0" index="0" speed="1.00" length="0.61" width="0.15" shape="13.08,13.55 13.39,14.08"/>
        <lane id="C2D2_1" index="1" speed="1.00" length="0.61" width="0.15" shape="12.95,13.62 13.26,14.15"/>
    </edge>
    <edge id="C3B3" from="C3" to="B3" priority="-1">
        <lane id="C3B3_0" index="0" speed="1.00" length="0.60" width="0.15" shape="7.87,11.91 8.17,11.39"/>
        <lane id="C3B3_1" index="1" speed="1.00" length="0.60" width="0.15" shape="8.00,11.98 8.30,11.46"/>
    </edge>
    <edge id="C3C2" from="C3" to="C2" priority="-1">
        <lane id="C3C2_0" index="0" speed="1.00" length="2.76" width="0.15" shape="8.62,12.77 11.38,12.77"/>
        <lane id="C3C2_1" index="1" speed="1.00" length="2.76" width="0.15" shape="8.62,12.92 11.38,12.92"/>
    </edge>
    <edge id="C3C4" from="C3" to="C4" priority="-1">
        <lane id="C3C4_0" index="0" speed="1.00" length="2.76" width="0.15" shape="6.75,12.13 5.36,9.74"/>
        <lane id="C3C4_1" index="1" speed="1.00" length="2.76" width="0.15" shape="6.88,12.06 5.49,9.67"/>
    </edge>
    <edge id="C3D3" from="C3" to="D3" priority="-1">
        <lane id="C3D3_0" index="0" speed="1.00" length="0.61" width="0.15" shape="7.31,13.77 7.00,14.30"/>
        <lane id="C3D3_1" index="1" speed="1.00" length="0.61" width="0.15" shape="7.18,13.70 6.87,14.23"/>
    </edge>
    <edge id="C4B4" from="C4" to="B4" priority="-1">
        <lane id="C4B4_0" index="0" speed="1.00" length="0.61" width="0.15" shape="6.12,8.44 6.73,8.44"/>
        <lane id="C4B4_1" index="1" speed="1.00" length="0.61" width="0.15" shape="6.12,8.59 6.73,8.59"/>
    </edge>
    <edge id="C4C3" from="C4" to="C3" priority="-1">
        <lane id="C4C3_0" index="0" speed="1.00" length="2.76" width="0.15" shape="5.75,9.52 7.14,11.91"/>
        <lane id="C4C3_1" index="1" speed="1.00" length="2.76" width="0.15" shape="5.62,9.59 7.01,11.98"/>
    </edge>
    <edge id="C4C5" from="C4" to="C5" priority="-1">
        <lane id="C4C5_0" index="0" speed="1.00" length="2.76" width="0.15" shape="5.36,7.58 6.75,5.19"/>
        <lane id="C4C5_1" index="1" speed="1.00" length="2.76" width="0.15" shape="5.49,7.65 6.87,5.26"/>
    </edge>
    <edge id="C4D4" from="C4" to="D4" priority="-1">
        <lane id="C4D4_0" index="0" speed="1.00" length="0.61" width="0.15" shape="4.23,8.88 3.62,8.88"/>
        <lane id="C4D4_1" index="1" speed="1.00" length="0.61" width="0.15" shape="4.23,8.73 3.62,8.73"/>
    </edge>
    <edge id="C5B5" from="C5" to="B5" priority="-1">
        <lane id="C5B5_0" index="0" speed="1.00" length="0.61" width="0.15" shape="8.25,5.19 8.56,5.72"/>
        <lane id="C5B5_1" index="1" speed="1.00" length="0.61" width="0.15" shape="8.12,5.26 8.43,5.79"/>
    </edge>
    <edge id="C5C4" from="C5" to="C4" priority="-1">
        <lane id="C5C4_0" index="0" speed="1.00" length="2.76" width="0.15" shape="7.13,5.41 5.75,7.80"/>
        <lane id="C5C4_1" index="1" speed="1.00" length="2.76" width="0.15" shape="7.00,5.34 5.62,7.73"/>
    </edge>
    <edge id="C5C6" from="C5" to="C6" priority="-1">
        <lane id="C5C6_0" index="0" speed="1.00" length="2.76" width="0.15" shape="8.62,4.11 11.38,4.11"/>
        <lane id="C5C6_1" index="1" speed="1.00" length="2.76" width="0.15" shape="8.62,4.25 11.38,4.25"/>
    </edge>
    <edge id="C5D5" from="C5" to="D5" priority="-1">
        <lane id="C5D5_0" index="0" speed="1.00" length="0.60" width="0.15" shape="6.92,3.77 6.62,3.25"/>
        <lane id="C5D5_1" index="1" speed="1.00" length="0.60" width="0.15" shape="7.05,3.70 6.75,3.18"/>
    </edge>
    <edge id="C6B6" from="C6" to="B6" priority="-1">
        <lane id="C6B6_0" index="0" speed="1.00" length="0.61" width="0.15" shape="12.14,5.41 11.83,5.94"/>
        <lane id="C6B6_1" index="1" speed="1.00" length="0.61" width="0.15" shape="12.01,5.34 11.70,5.87"/>
    </edge>
    <edge id="C6C1" from="C6" to="C1" priority="-1">
        <lane id="C6C1_0" index="0" speed="1.00" length="2.76" width="0.15" shape="13.25,5.19 14.64,7.58"/>
        <lane id="C6C1_1" index="1" speed="1.00" length="2.76" width="0.15" shape="13.13,5.26 14.51,7.65"/>
    </edge>
    <edge id="C6C5" from="C6" to="C5" priority="-1">
        <lane id="C6C5_0" index="0" speed="1.00" length="2.76" width="0.15" shape="11.38,4.55 8.62,4.55"/>
        <lane id="C6C5_1" index="1" speed="1.00" length="2.76" width="0.15" shape="11.38,4.41 8.62,4.41"/>
    </edge>
    <edge id="C6D6" from="C6" to="D6" priority="-1">
        <lane id="C6D6_0" index="0" speed="1.00" length="0.60" width="0.15" shape="12.69,3.55 12.99,3.03"/>
        <lane id="C6D6_1" index="1" speed="1.00" length="0.60" width="0.15" shape="12.82,3.62 13.12,3.10"/>
    </edge>
    <edge id="D1C1" from="D1" to="C1" priority="-1">
        <lane id="D1C1_0" index="0" speed="1.00" length="0.61" width="0.15" shape="16.38,8.88 15.77,8.88"/>
        <lane id="D1C1_1" index="1" speed="1.00" length="0.61" width="0.15" shape="16.38,8.73 15.77,8.73"/>
    </edge>
    <edge id="D1D2" from="D1" to="D2" priority="-1">
        <lane id="D1D2_0" index="0" speed="1.00" length="5.26" width="0.15" shape="17.14,9.74 14.50,14.30"/>
        <lane id="D1D2_1" index="1" speed="1.00" length="5.26" width="0.15" shape="17.01,9.67 14.37,14.23"/>
    </edge>
    <edge id="D1D6" from="D1" to="D6" priority="-1">
        <lane id="D1D6_0" index="0" speed="1.00" length="5.26" width="0.15" shape="16.74,7.80 14.11,3.25"/>
        <lane id="D1D6_1" index="1" speed="1.00" length="5.26" width="0.15" shape="16.87,7.73 14.24,3.18"/>
    </edge>
    <edge id="D1E1" from="D1" to="E1" priority="-1">
        <lane id="D1E1_0" index="0" speed="1.00" length="0.61" width="0.15" shape="18.27,8.44 18.88,8.44"/>
        <lane id="D1E1_1" index="1" speed="1.00" length="0.61" width="0.15" shape="18.27,8.59 18.88,8.59"/>
    </edge>
    <edge id="D2C2" from="D2" to="C2" priority="-1">
        <lane id="D2C2_0" index="0" speed="1.00" length="0.61" width="0.15" shape="13.00,14.30 12.69,13.77"/>
        <lane id="D2C2_1" index="1" speed="1.00" length="0.61" width="0.15" shape="13.13,14.23 12.82,13.70"/>
    </edge>
    <edge id="D2D1" from="D2" to="D1" priority="-1">
        <lane id="D2D1_0" index="0" speed="1.00" length="5.26" width="0.15" shape="14.11,14.08 16.75,9.52"/>
        <lane id="D2D1_1" index="1" speed="1.00" length="5.26" width="0.15" shape="14.24,14.15 16.88,9.59"/>
    </edge>
    <edge id="D2D3" from="D2" to="D3" priority="-1">
        <lane id="D2D3_0" index="0" speed="1.00" length="5.26" width="0.15" shape="12.63,15.38 7.37,15.38"/>
        <lane id="D2D3_1" index="1" speed="1.00" length="5.26" width="0.15" shape="12.63,15.23 7.37,15.23"/>
    </edge>
    <edge id="D2E2" from="D2" to="E2" priority="-1">
        <lane id="D2E2_0" index="0" speed="1.00" length="0.60" width="0.15" shape="14.33,15.72 14.63,16.24"/>
        <lane id="D2E2_1" index="1" speed="1.00" length="0.60" width="0.15" shape="14.20,15.79 14.50,16.31"/>
    </edge>
    <edge id="D3C3" from="D3" to="C3" priority="-1">
        <lane id="D3C3_0" index="0" speed="1.00" length="0.61" width="0.15" shape="6.61,14.08 6.92,13.55"/>
        <lane id="D3C3_1" index="1" speed="1.00" length="0.61" width="0.15" shape="6.74,14.15 7.05,13.62"/>
    </edge>
    <edge id="D3D2" from="D3" to="D2" priority="-1">
        <lane id="D3D2_0" index="0" speed="1.00" length="5.26" width="0.15" shape="7.37,14.94 12.63,14.94"/>
        <lane id="D3D2_1" index="1" speed="1.00" length="5.26" width="0.15" shape="7.37,15.09 12.63,15.09"/>
    </edge>
    <edge id="D3D4" from="D3" to="D4" priority="-1">
        <lane id="D3D4_0" index="0" speed="1.00" length="5.26" width="0.15" shape="5.50,14.30 2.86,9.74"/>
        <lane id="D3D4_1" index="1" speed="1.00" length="5.26" width="0.15" shape="5.63,14.23 2.99,9.67"/>
    </edge>
    <edge id="D3E3" from="D3" to="E3" priority="-1">
        <lane id="D3E3_0" index="0" speed="1.00" length="0.60" width="0.15" shape="6.06,15.94 5.76,16.46"/>
        <lane id="D3E3_1" index="1" speed="1.00" length="0.60" width="0.15" shape="5.93,15.87 5.63,16.39"/>
    </edge>
    <edge id="D4C4" from="D4" to="C4" priority="-1">
        <lane id="D4C4_0" index="0" speed="1.00" length="0.61" width="0.15" shape="3.62,8.44 4.23,8.44"/>
        <lane id="D4C4_1" index="1" speed="1.00" length="0.61" width="0.15" shape="3.62,8.59 4.23,8.59"/>
    </edge>
    <edge id="D4D3" from="D4" to="D3" priority="-1">
        <lane id="D4D3_0" index="0" speed="1.00" length="5.26" width="0.15" shape="3.25,9.52 5.89,14.08"/>
        <lane id="D4D3_1" index="1" speed="1.00" length="5.26" width="0.15" shape="3.12,9.59 5.76,14.15"/>
    </edge>
    <edge id="D4D5" from="D4" to="D5" priority="-1">
        <lane id="D4D5_0" index="0" speed="1.00" length="5.26" width="0.15" shape="2.87,7.58 5.50,3.03"/>
        <lane id="D4D5_1" index="1" speed="1.00" length="5.26" width="0.15" shape="3.00,7.65 5.63,3.10"/>
    </edge>
    <edge id="D4E4" from="D4" to="E4" priority="-1">
        <lane id="D4E4_0" index="0" speed="1.00" length="0.61" width="0.15" shape="1.73,8.88 1.12,8.88"/>
        <lane id="D4E4_1" index="1" speed="1.00" length="0.61" width="0.15" shape="1.73,8.73 1.12,8.73"/>
    </edge>
    <edge id="D5C5" from="D5" to="C5" priority="-1">
        <lane id="D5C5_0" index="0" speed="1.00" length="0.60" width="0.15" shape="7.01,3.03 7.31,3.55"/>
        <lane id="D5C5_1" index="1" speed="1.00" length="0.60" width="0.15" shape="6.88,3.10 7.18,3.62"/>
    </edge>
    <edge id="D5D4" from="D5" to="D4" priority="-1">
        <lane id="D5D4_0" index="0" speed="1.00" length="5.26" width="0.15" shape="5.89,3.25 3.26,7.80"/>
        <lane id="D5D4_1" index="1" speed="1.00" length="5.26" width="0.15" shape="5.76,3.18 3.13,7.73"/>
    </edge>
    <edge id="D5D6" from="D5" to="D6" priority="-1">
        <lane id="D5D6_0" index="0" speed="1.00" length="5.26" width="0.15" shape="7.37,1.94 12.63,1.94"/>
        <lane id="D5D6_1" index="1" speed="1.00" length="5.26" width="0.15" shape="7.37,2.09 12.63,2.09"/>
    </edge>
    <edge id="D5E5" from="D5" to="E5" priority="-1">
        <lane id="D5E5_0" index="0" speed="1.00" length="0.61" width="0.15" shape="5.67,1.61 5.36,1.08"/>
        <lane id="D5E5_1" index="1" speed="1.00" length="0.61" width="0.15" shape="5.80,1.54 5.49,1.01"/>
    </edge>
    <edge id="D6C6" from="D6" to="C6" priority="-1">
        <lane id="D6C6_0" index="0" speed="1.00" length="0.60" width="0.15" shape="13.38,3.25 13.08,3.77"/>
        <lane id="D6C6_1" index="1" speed="1.00" length="0.60" width="0.15" shape="13.25,3.18 12.95,3.70"/>
    </edge>
    <edge id="D6D1" from="D6" to="D1" priority="-1">
        <lane id="D6D1_0" index="0" speed="1.00" length="5.26" width="0.15" shape="14.50,3.03 17.13,7.58"/>
        <lane id="D6D1_1" index="1" speed="1.00" length="5.26" width="0.15" shape="14.37,3.10 17.00,7.65"/>
    </edge>
    <edge id="D6D5" from="D6" to="D5" priority="-1">
        <lane id="D6D5_0" index="0" speed="1.00" length="5.26" width="0.15" shape="12.63,2.40 7.37,2.40"/>
        <lane id="D6D5_1" index="1" speed="1.00" length="5.26" width="0.15" shape="12.63,2.25 7.37,2.25"/>
    </edge>
    <edge id="D6E6" from="D6" to="E6" priority="-1">
        <lane id="D6E6_0" index="0" speed="1.00" length="0.61" width="0.15" shape="13.94,1.39 14.25,0.86"/>
        <lane id="D6E6_1" index="1" speed="1.00" length="0.61" width="0.15" shape="14.07,1.46 14.38,0.93"/>
    </edge>
    <edge id="E1D1" from="E1" to="D1" priority="-1">
        <lane id="E1D1_0" index="0" speed="1.00" length="0.61" width="0.15" shape="18.88,8.88 18.27,8.88"/>
        <lane id="E1D1_1" index="1" speed="1.00" length="0.61" width="0.15" shape="18.88,8.73 18.27,8.73"/>
    </edge>
    <edge id="E1E2" from="E1" to="E2" priority="-1">
        <lane id="E1E2_0" index="0" speed="1.00" length="7.76" width="0.15" shape="19.64,9.74 15.75,16.46"/>
        <lane id="E1E2_1" index="1" speed="1.00" length="7.76" width="0.15" shape="19.51,9.67 15.62,16.39"/>
    </edge>
    <edge id="E1E6" from="E1" to="E6" priority="-1">
        <lane id="E1E6_0" index="0" speed="1.00" length="7.76" width="0.15" shape="19.25,7.80 15.37,1.08"/>
        <lane id="E1E6_1" index="1" speed="1.00" length="7.76" width="0.15" shape="19.38,7.73 15.50,1.01"/>
    </edge>
    <edge id="E2D2" from="E2" to="D2" priority="-1">
        <lane id="E2D2_0" index="0" speed="1.00" length="0.60" width="0.15" shape="14.24,16.46 13.94,15.94"/>
        <lane id="E2D2_1" index="1" speed="1.00" length="0.60" width="0.15" shape="14.37,16.39 14.07,15.87"/>
    </edge>
    <edge id="E2E1" from="E2" to="E1" priority="-1">
        <lane id="E2E1_0" index="0" speed="1.00" length="7.76" width="0.15" shape="15.36,16.24 19.25,9.52"/>
        <lane id="E2E1_1" index="1" speed="1.00" length="7.76" width="0.15" shape="15.49,16.31 19.38,9.59"/>
    </edge>
    <edge id="E2E3" from="E2" to="E3" priority="-1">
        <lane id="E2E3_0" index="0" speed="1.00" length="7.76" width="0.15" shape="13.88,17.55 6.12,17.55"/>
        <lane id="E2E3_1" index="1" speed="1.00" length="7.76" width="0.15" shape="13.88,17.39 6.12,17.39"/>
    </edge>
    <edge id="E3D3" from="E3" to="D3" priority="-1">
        <lane id="E3D3_0" index="0" speed="1.00" length="0.60" width="0.15" shape="5.37,16.24 5.67,15.72"/>
        <lane id="E3D3_1" index="1" speed="1.00" length="0.60" width="0.15" shape="5.50,16.31 5.80,15.79"/>
    </edge>
    <edge id="E3E2" from="E3" to="E2" priority="-1">
        <lane id="E3E2_0" index="0" speed="1.00" length="7.76" width="0.15" shape="6.12,17.09 13.88,17.09"/>
        <lane id="E3E2_1" index="1" speed="1.00" length="7.76" width="0.15" shape="6.12,17.25 13.88,17.25"/>
    </edge>
    <edge id="E3E4" from="E3" to="E4" priority="-1">
        <lane id="E3E4_0" index="0" speed="1.00" length="7.76" width="0.15" shape="4.25,16.46 0.36,9.74"/>
        <lane id="E3E4_1" index="1" speed="1.00" length="7.76" width="0.15" shape="4.38,16.39 0.49,9.67"/>
    </edge>
    <edge id="E4D4" from="E4" to="D4" priority="-1">
        <lane id="E4D4_0" index="0" speed="1.00" length="0.61" width="0.15" shape="1.12,8.44 1.73,8.44"/>
        <lane id="E4D4_1" index="1" speed="1.00" length="0.61" width="0.15" shape="1.12,8.59 1.73,8.59"/>
    </edge>
    <edge id="E4E3" from="E4" to="E3" priority="-1">
        <lane id="E4E3_0" index="0" speed="1.00" length="7.76" width="0.15" shape="0.75,9.52 4.64,16.24"/>
        <lane id="E4E3_1" index="1" speed="1.00" length="7.76" width="0.15" shape="0.62,9.59 4.51,16.31"/>
    </edge>
    <edge id="E4E5" from="E4" to="E5" priority="-1">
        <lane id="E4E5_0" index="0" speed="1.00" length="7.76" width="0.15" shape="0.36,7.58 4.25,0.86"/>
        <lane id="E4E5_1" index="1" speed="1.00" length="7.76" width="0.15" shape="0.49,7.65 4.37,0.93"/>
    </edge>
    <edge id="E5D5" from="E5" to="D5" priority="-1">
        <lane id="E5D5_0" index="0" speed="1.00" length="0.61" width="0.15" shape="5.75,0.86 6.06,1.39"/>
        <lane id="E5D5_1" index="1" speed="1.00" length="0.61" width="0.15" shape="5.62,0.93 5.93,1.46"/>
    </edge>
    <edge id="E5E4" from="E5" to="E4" priority="-1">
        <lane id="E5E4_0" index="0" speed="1.00" length="7.76" width="0.15" shape="4.63,1.08 0.75,7.80"/>
        <lane id="E5E4_1" index="1" speed="1.00" length="7.76" width="0.15" shape="4.50,1.01 0.62,7.73"/>
    </edge>
    <edge id="E5E6" from="E5" to="E6" priority="-1">
        <lane id="E5E6_0" index="0" speed="1.00" length="7.76" width="0.15" shape="6.12,-0.22 13.88,-0.22"/>
        <lane id="E5E6_1" index="1" speed="1.00" length="7.76" width="0.15" shape="6.12,-0.07 13.88,-0.07"/>
    </edge>
    <edge id="E6D6" from="E6" to="D6" priority="-1">
        <lane id="E6D6_0" index="0" speed="1.00" length="0.61" width="0.15" shape="14.64,1.08 14.33,1.61"/>
        <lane id="E6D6_1" index="1" speed="1.00" length="0.61" width="0.15" shape="14.51,1.01 14.20,1.54"/>
    </edge>
    <edge id="E6E1" from="E6" to="E1" priority="-1">
        <lane id="E6E1_0" index="0" speed="1.00" length="7.76" width="0.15" shape="15.75,0.86 19.64,7.58"/>
        <lane id="E6E1_1" index="1" speed="1.00" length="7.76" width="0.15" shape="15.63,0.93 19.51,7.65"/>
    </edge>
    <edge id="E6E5" from="E6" to="E5" priority="-1">
        <lane id="E6E5_0" index="0" speed="1.00" length="7.76" width="0.15" shape="13.88,0.22 6.12,0.22"/>
        <lane id="E6E5_1" index="1" speed="1.00" length="7.76" width="0.15" shape="13.88,0.07 6.12,0.07"/>
    </edge>

    <junction id="B1" type="priority" x="12.50" y="8.66" incLanes="C1B1_0 C1B1_1 B6B1_0 B6B1_1 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_12_0 :B1_6_0 :B1_13_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_11_0" shape="13.27,8.96 13.27,8.36 13.06,8.34 12.97,8.32 12.88,8.29 12.79,8.25 12.71,8.21 12.63,8.15 12.56,8.09 12.49,8.01 12.43,7.93 12.37,7.84 11.85,8.14 11.94,8.33 11.97,8.42 11.99,8.52 12.00,8.61 12.00,8.71 11.99,8.80 11.97,8.90 11.94,8.99 11.90,9.09 11.85,9.18 12.37,9.48 12.49,9.31 12.56,9.23 12.63,9.17 12.71,9.11 12.79,9.07 12.88,9.03 12.97,9.00 13.07,8.98 13.17,8.96" radius="0.60">
        <request index="0"  response="000000000000" foes="000010100000" cont="0"/>
        <request index="1"  response="000000000000" foes="111110100100" cont="0"/>
        <request index="2"  response="000000000010" foes="000010100010" cont="0"/>
        <request index="3"  response="000000000000" foes="111110100000" cont="0"/>
        <request index="4"  response="000000000000" foes="101000000000" cont="0"/>
        <request index="5"  response="000000001111" foes="101001001111" cont="1"/>
        <request index="6"  response="000000100000" foes="101000100000" cont="0"/>
        <request index="7"  response="000000001111" foes="101000001111" cont="1"/>
        <request index="8"  response="000000001010" foes="000000001010" cont="0"/>
        <request index="9"  response="000011111010" foes="010011111010" cont="0"/>
        <request index="10" response="001000001010" foes="001000001010" cont="0"/>
        <request index="11" response="000011111010" foes="000011111010" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="11.25" y="10.83" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 B3B2_0 B3B2_1" intLanes=":B2_0_0 :B2_12_0 :B2_2_0 :B2_13_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0" shape="11.38,11.65 11.90,11.35 11.81,11.16 11.78,11.07 11.76,10.97 11.75,10.88 11.75,10.78 11.76,10.69 11.78,10.59 11.81,10.50 11.85,10.40 11.90,10.31 11.38,10.01 11.26,10.18 11.19,10.26 11.12,10.32 11.04,10.38 10.96,10.42 10.87,10.46 10.78,10.49 10.68,10.51 10.58,10.53 10.48,10.53 10.48,11.13 10.69,11.15 10.78,11.17 10.87,11.20 10.96,11.24 11.04,11.28 11.12,11.34 11.19,11.40 11.26,11.48 11.32,11.56" radius="0.60">
        <request index="0"  response="000000000000" foes="000010100000" cont="0"/>
        <request index="1"  response="111100000000" foes="111110100100" cont="1"/>
        <request index="2"  response="000000000010" foes="000010100010" cont="0"/>
        <request index="3"  response="111100000000" foes="111110100000" cont="1"/>
        <request index="4"  response="101000000000" foes="101000000000" cont="0"/>
        <request index="5"  response="101000001111" foes="101001001111" cont="0"/>
        <request index="6"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="7"  response="101000001111" foes="101000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000001010" cont="0"/>
        <request index="9"  response="000000000000" foes="010011111010" cont="0"/>
        <request index="10" response="001000000000" foes="001000001010" cont="0"/>
        <request index="11" response="000000000000" foes="000011111010" cont="0"/>
    </junction>
    <junction id="B3" type="priority" x="8.75" y="10.83" incLanes="B2B3_0 B2B3_1 B4B3_0 B4B3_1 C3B3_0 C3B3_1" intLanes=":B3_0_0 :B3_12_0 :B3_2_0 :B3_13_0 :B3_4_0 :B3_5_0 :B3_6_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0" shape="9.52,11.13 9.52,10.53 9.32,10.51 9.22,10.49 9.13,10.46 9.04,10.42 8.96,10.38 8.88,10.32 8.81,10.26 8.74,10.18 8.68,10.10 8.62,10.01 8.10,10.31 8.19,10.50 8.22,10.59 8.24,10.69 8.25,10.78 8.25,10.88 8.24,10.97 8.22,11.07 8.19,11.16 8.15,11.25 8.10,11.35 8.62,11.65 8.74,11.48 8.81,11.40 8.88,11.34 8.96,11.28 9.04,11.24 9.13,11.20 9.22,11.17 9.31,11.15 9.42,11.13" radius="0.60">
        <request index="0"  response="000000000000" foes="000010100000" cont="0"/>
        <request index="1"  response="111100000000" foes="111110100100" cont="1"/>
        <request index="2"  response="000000000010" foes="000010100010" cont="0"/>
        <request index="3"  response="111100000000" foes="111110100000" cont="1"/>
        <request index="4"  response="101000000000" foes="101000000000" cont="0"/>
        <request index="5"  response="101000001111" foes="101001001111" cont="0"/>
        <request index="6"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="7"  response="101000001111" foes="101000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000001010" cont="0"/>
        <request index="9"  response="000000000000" foes="010011111010" cont="0"/>
        <request index="10" response="001000000000" foes="001000001010" cont="0"/>
        <request index="11" response="000000000000" foes="000011111010" cont="0"/>
    </junction>
    <junction id="B4" type="priority" x="7.50" y="8.66" incLanes="B3B4_0 B3B4_1 B5B4_0 B5B4_1 C4B4_0 C4B4_1" intLanes=":B4_0_0 :B4_1_0 :B4_2_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0 :B4_8_0 :B4_12_0 :B4_10_0 :B4_13_0" shape="7.63,9.48 8.15,9.18 8.06,8.99 8.03,8.90 8.01,8.80 8.00,8.71 8.00,8.61 8.01,8.52 8.03,8.42 8.06,8.33 8.10,8.24 8.15,8.14 7.63,7.84 7.51,8.01 7.44,8.09 7.37,8.15 7.29,8.21 7.21,8.25 7.12,8.29 7.03,8.32 6.94,8.34 6.83,8.36 6.73,8.36 6.73,8.96 6.93,8.98 7.03,9.00 7.12,9.03 7.21,9.07 7.29,9.11 7.37,9.17 7.44,9.23 7.51,9.31 7.57,9.39" radius="0.60">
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
    <junction id="B5" type="priority" x="8.75" y="6.50" incLanes="B6B5_0 B6B5_1 C5B5_0 C5B5_1 B4B5_0 B4B5_1" intLanes=":B5_0_0 :B5_12_0 :B5_2_0 :B5_13_0 :B5_4_0 :B5_5_0 :B5_6_0 :B5_7_0 :B5_8_0 :B5_9_0 :B5_10_0 :B5_11_0" shape="9.52,6.80 9.52,6.20 9.32,6.18 9.22,6.16 9.13,6.13 9.04,6.09 8.96,6.05 8.88,5.99 8.81,5.93 8.74,5.85 8.68,5.77 8.62,5.68 8.10,5.98 8.19,6.17 8.22,6.26 8.24,6.36 8.25,6.45 8.25,6.55 8.24,6.64 8.22,6.74 8.19,6.83 8.15,6.92 8.10,7.02 8.62,7.32 8.74,7.15 8.81,7.07 8.88,7.01 8.96,6.95 9.04,6.91 9.13,6.87 9.22,6.84 9.31,6.82 9.42,6.80" radius="0.60">
        <request index="0"  response="000000000000" foes="000010100000" cont="0"/>
        <request index="1"  response="111100000000" foes="111110100100" cont="1"/>
        <request index="2"  response="000000000010" foes="000010100010" cont="0"/>
        <request index="3"  response="111100000000" foes="111110100000" cont="1"/>
        <request index="4"  response="101000000000" foes="101000000000" cont="0"/>
        <request index="5"  response="101000001111" foes="101001001111" cont="0"/>
        <request index="6"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="7"  response="101000001111" foes="101000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000001010" cont="0"/>
        <request index="9"  response="000000000000" foes="010011111010" cont="0"/>
        <request index="10" response="001000000000" foes="001000001010" cont="0"/>
        <request index="11" response="000000000000" foes="000011111010" cont="0"/>
    </junction>
    <junction id="B6" type="priority" x="11.25" y="6.50" incLanes="B1B6_0 B1B6_1 C6B6_0 C6B6_1 B5B6_0 B5B6_1" intLanes=":B6_0_0 :B6_12_0 :B6_2_0 :B6_13_0 :B6_4_0 :B6_5_0 :B6_6_0 :B6_7_0 :B6_8_0 :B6_9_0 :B6_10_0 :B6_11_0" shape="11.38,7.32 11.90,7.02 11.81,6.83 11.78,6.74 11.76,6.64 11.75,6.55 11.75,6.45 11.76,6.36 11.78,6.26 11.81,6.17 11.85,6.07 11.90,5.98 11.38,5.68 11.26,5.85 11.19,5.93 11.12,5.99 11.04,6.05 10.96,6.09 10.87,6.13 10.78,6.16 10.68,6.18 10.58,6.20 10.48,6.20 10.48,6.80 10.69,6.82 10.78,6.84 10.87,6.87 10.96,6.91 11.04,6.95 11.12,7.01 11.19,7.07 11.26,7.15 11.32,7.23" radius="0.60">
        <request index="0"  response="000000000000" foes="000010100000" cont="0"/>
        <request index="1"  response="111100000000" foes="111110100100" cont="1"/>
        <request index="2"  response="000000000010" foes="000010100010" cont="0"/>
        <request index="3"  response="111100000000" foes="111110100000" cont="1"/>
        <request index="4"  response="101000000000" foes="101000000000" cont="0"/>
        <request index="5"  response="101000001111" foes="101001001111" cont="0"/>
        <request index="6"  response="101000100000" foes="101000100000" cont="0"/>
        <request index="7"  response="101000001111" foes="101000001111" cont="0"/>
        <request index="8"  response="000000000000" foes="000000001010" cont="0"/>
        <request index="9"  response="000000000000" foes="010011111010" cont="0"/>
        <request index="10" response="001000000000" foes="001000001010" cont="0"/>
        <request index="11" response="000000000000" foes="000011111010" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="15.00" y="8.66" incLanes="D1C1_0 D1C1_1 C6C1_0 C6C1_1 B1C1_0 B1C1_1 C2C1_0 C2C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_20_0 :C1_21_0 :C1_4_0 :C1_22_0 :C1_6_0 :C1_7_0 :C1_8_0 :C1_9_0 :C1_10_0 :C1_11_0 :C1_12_0 :C1_23_0 :C1_14_0 :C1_24_0 :C1_16_0 :C1_17_0 :C1_18_0 :C1_19_0" shape="15.77,8.96 15.77,8.36 15.46,8.34 15.34,8.31 15.24,8.26 15.15,8.20 15.07,8.13 15.00,8.05 14.93,7.94 14.86,7.83 14.70,7.54 14.18,7.84 14.26,8.01 14.28,8.09 14.28,8.15 14.27,8.21 14.24,8.25 14.20,8.29 14.14,8.32 14.07,8.34 13.98,8.36 13.88,8.36 13.88,8.96 14.07,8.98 14.14,9.00 14.20,9.03 14.24,9.07 14.27,9.11 14.28,9.17 14.28,9.23 14.26,9.31 14.23,9.39 14.18,9.48 14.70,9.78 14.86,9.49 14.93,9.38 15.00,9.27 15.07,9.19 15.15,9.12 15.24,9.06 15.34,9.01 15.46,8.98 15.60,8.97" radius="0.60">
        <request index="0"  response="00000000000000000000" foes="00001010010010000000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="11111010110110001000" cont="0"/>
        <request index="2"  response="00000101000000010000" foes="11110111110110011000" cont="1"/>
        <request index="3"  response="00000000000000000110" foes="00001010010010000110" cont="1"/>
        <request index="4"  response="00000000000000000000" foes="11111010110110000100" cont="0"/>
        <request index="5"  response="00000101000000000000" foes="11110101110110000000" cont="1"/>
        <request index="6"  response="00000101000000000000" foes="10100101000000000000" cont="0"/>
        <request index="7"  response="00001111000000111111" foes="10101111001000111111" cont="0"/>
        <request index="8"  response="01011111010000110110" foes="01111111011000110110" cont="0"/>
        <request index="9"  response="00000101000110000000" foes="10100101000110000000" cont="0"/>
        <request index="10" response="00001111000000111111" foes="10101111000100111111" cont="0"/>
        <request index="11" response="01011111000000110110" foes="01011111000000110110" cont="0"/>
        <request index="12" response="00000000000000000000" foes="11110000111111100100" cont="0"/>
        <request index="13" response="00000100000000011111" foes="11110100110110011111" cont="1"/>
        <request index="14" response="00000000000000000000" foes="11110010111111100100" cont="0"/>
        <request index="15" response="00000000000000011011" foes="11110000110110011011" cont="1"/>
        <request index="16" response="00001111000000110110" foes="00001111100100110110" cont="0"/>
        <request index="17" response="01001111011111110110" foes="01001111011111110110" cont="0"/>
        <request index="18" response="00101111000000110110" foes="00101111100100110110" cont="0"/>
        <request index="19" response="00001111011011110110" foes="00001111011011110110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="12.50" y="12.99" incLanes="D2C2_0 D2C2_1 C1C2_0 C1C2_1 B2C2_0 B2C2_1 C3C2_0 C3C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_20_0 :C2_21_0 :C2_4_0 :C2_22_0 :C2_6_0 :C2_7_0 :C2_8_0 :C2_9_0 :C2_10_0 :C2_11_0 :C2_12_0 :C2_23_0 :C2_14_0 :C2_24_0 :C2_16_0 :C2_17_0 :C2_18_0 :C2_19_0" shape="12.63,13.81 13.15,13.51 13.01,13.23 12.98,13.11 12.96,13.00 12.97,12.89 12.99,12.79 13.03,12.68 13.09,12.57 13.15,12.45 13.32,12.17 12.80,11.87 12.69,12.03 12.64,12.08 12.58,12.11 12.53,12.13 12.47,12.13 12.42,12.11 12.36,12.08 12.31,12.03 12.25,11.96 12.20,11.87 11.68,12.17 11.76,12.34 11.78,12.42 11.78,12.48 11.77,12.54 11.74,12.58 11.70,12.62 11.64,12.65 11.57,12.67 11.48,12.69 11.38,12.69 11.38,13.29 11.71,13.29 11.84,13.29 11.97,13.30 12.08,13.32 12.18,13.35 12.27,13.40 12.36,13.46 12.45,13.55 12.54,13.67" radius="0.60">
        <request index="0"  response="00000000000000000000" foes="00001010010010000000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="11111010110110001000" cont="0"/>
        <request index="2"  response="00000101000000010000" foes="11110111110110011000" cont="1"/>
        <request index="3"  response="00000000000000000110" foes="00001010010010000110" cont="1"/>
        <request index="4"  response="00000000000000000000" foes="11111010110110000100" cont="0"/>
        <request index="5"  response="00000101000000000000" foes="11110101110110000000" cont="1"/>
        <request index="6"  response="00000101000000000000" foes="10100101000000000000" cont="0"/>
        <request index="7"  response="00001111000000111111" foes="10101111001000111111" cont="0"/>
        <request index="8"  response="01111111010000110110" foes="01111111011000110110" cont="0"/>
        <request index="9"  response="00000101000110000000" foes="10100101000110000000" cont="0"/>
        <request index="10" response="00001111000000111111" foes="10101111000100111111" cont="0"/>
        <request index="11" response="01011111000000110110" foes="01011111000000110110" cont="0"/>
        <request index="12" response="00000000000000000000" foes="11110000111111100100" cont="0"/>
        <request index="13" response="00000100000000011111" foes="11110100110110011111" cont="1"/>
        <request index="14" response="00000000000000000000" foes="11110010111111100100" cont="0"/>
        <request index="15" response="00000000000000011011" foes="11110000110110011011" cont="1"/>
        <request index="16" response="00001111000000110110" foes="00001111100100110110" cont="0"/>
        <request index="17" response="01001111011011110110" foes="01001111011111110110" cont="0"/>
        <request index="18" response="00101111000000110110" foes="00101111100100110110" cont="0"/>
        <request index="19" response="00001111011011110110" foes="00001111011011110110" cont="0"/>
    </junction>
    <junction id="C3" type="priority" x="7.50" y="12.99" incLanes="C2C3_0 C2C3_1 B3C3_0 B3C3_1 C4C3_0 C4C3_1 D3C3_0 D3C3_1" intLanes=":C3_0_0 :C3_1_0 :C3_2_0 :C3_3_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_20_0 :C3_8_0 :C3_21_0 :C3_10_0 :C3_11_0 :C3_12_0 :C3_13_0 :C3_14_0 :C3_15_0 :C3_22_0 :C3_23_0 :C3_18_0 :C3_24_0" shape="8.62,13.29 8.62,12.69 8.43,12.67 8.36,12.65 8.30,12.62 8.26,12.58 8.23,12.54 8.22,12.48 8.22,12.42 8.24,12.34 8.27,12.26 8.32,12.17 7.80,11.87 7.69,12.03 7.64,12.08 7.58,12.11 7.53,12.13 7.47,12.13 7.42,12.11 7.36,12.08 7.31,12.03 7.25,11.96 7.20,11.87 6.68,12.17 6.85,12.45 6.91,12.57 6.97,12.68 7.01,12.79 7.03,12.89 7.04,13.00 7.02,13.11 6.99,13.23 6.93,13.36 6.85,13.51 7.37,13.81 7.55,13.55 7.64,13.46 7.73,13.40 7.82,13.35 7.92,13.32 8.03,13.30 8.16,13.29 8.29,13.29" radius="0.60">
        <request index="0"  response="00000000000101000000" foes="00000010100101000000" cont="0"/>
        <request index="1"  response="11111100001111000000" foes="11111110101111001000" cont="0"/>
        <request index="2"  response="11011001111111010000" foes="11011001111111011000" cont="0"/>
        <request index="3"  response="00000000000101000110" foes="00000010100101000110" cont="0"/>
        <request index="4"  response="11111100001111000000" foes="11111110101111000100" cont="0"/>
        <request index="5"  response="11011001011111000000" foes="11011001011111000000" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10010011110000111111" cont="0"/>
        <request index="7"  response="01111100000100000000" foes="01111111110100110110" cont="1"/>
        <request index="8"  response="00000000000000000000" foes="10010011110010111111" cont="0"/>
        <request index="9"  response="01101100000000000000" foes="01101111110000110110" cont="1"/>
        <request index="10" response="11011000001111000000" foes="11011000001111100100" cont="0"/>
        <request index="11" response="11011001001111011011" foes="11011001001111011111" cont="0"/>
        <request index="12" response="11011000101111000000" foes="11011000101111100100" cont="0"/>
        <request index="13" response="11011000001111011011" foes="11011000001111011011" cont="0"/>
        <request index="14" response="00000000000000000000" foes="00000000001010010010" cont="0"/>
        <request index="15" response="00000000000000000000" foes="00100011111010110110" cont="0"/>
        <request index="16" response="01000000000101000000" foes="01100011110111110110" cont="1"/>
        <request index="17" response="00011000000000000000" foes="00011000001010010010" cont="1"/>
        <request index="18" response="00000000000000000000" foes="00010011111010110110" cont="0"/>
        <request index="19" response="00000000000101000000" foes="00000011110101110110" cont="1"/>
    </junction>
    <junction id="C4" type="priority" x="5.00" y="8.66" incLanes="C3C4_0 C3C4_1 B4C4_0 B4C4_1 C5C4_0 C5C4_1 D4C4_0 D4C4_1" intLanes=":C4_0_0 :C4_1_0 :C4_2_0 :C4_3_0 :C4_4_0 :C4_5_0 :C4_6_0 :C4_20_0 :C4_8_0 :C4_21_0 :C4_10_0 :C4_11_0 :C4_12_0 :C4_13_0 :C4_14_0 :C4_15_0 :C4_22_0 :C4_23_0 :C4_18_0 :C4_24_0" shape="5.30,9.78 5.82,9.48 5.74,9.31 5.72,9.23 5.72,9.17 5.73,9.11 5.76,9.07 5.80,9.03 5.86,9.00 5.93,8.98 6.02,8.96 6.12,8.96 6.12,8.36 5.93,8.34 5.86,8.32 5.80,8.29 5.76,8.25 5.73,8.21 5.72,8.15 5.72,8.09 5.74,8.01 5.77,7.93 5.82,7.84 5.30,7.54 5.14,7.83 5.07,7.94 5.00,8.05 4.93,8.13 4.85,8.20 4.76,8.26 4.66,8.31 4.54,8.34 4.40,8.35 4.23,8.36 4.23,8.96 4.54,8.98 4.66,9.01 4.76,9.06 4.85,9.12 4.93,9.19 5.00,9.27 5.07,9.38 5.14,9.49" radius="0.60">
        <request index="0"  response="00000000000101000000" foes="00000010100101000000" cont="0"/>
        <request index="1"  response="11111100001111000000" foes="11111110101111001000" cont="0"/>
        <request index="2"  response="11011001111111010000" foes="11011001111111011000" cont="0"/>
        <request index="3"  response="00000000000101000110" foes="00000010100101000110" cont="0"/>
        <request index="4"  response="11111100001111000000" foes="11111110101111000100" cont="0"/>
        <request index="5"  response="11011001011111000000" foes="11011001011111000000" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10010011110000111111" cont="0"/>
        <request index="7"  response="01111100000100000000" foes="01111111110100110110" cont="1"/>
        <request index="8"  response="00000000000000000000" foes="10010011110010111111" cont="0"/>
        <request index="9"  response="01101100000000000000" foes="01101111110000110110" cont="1"/>
        <request index="10" response="11011000001111000000" foes="11011000001111100100" cont="0"/>
        <request index="11" response="11011001001111011011" foes="11011001001111011111" cont="0"/>
        <request index="12" response="11011000101111000000" foes="11011000101111100100" cont="0"/>
        <request index="13" response="11011000001111011011" foes="11011000001111011011" cont="0"/>
        <request index="14" response="00000000000000000000" foes="00000000001010010010" cont="0"/>
        <request index="15" response="00000000000000000000" foes="00100011111010110110" cont="0"/>
        <request index="16" response="01000000000101000000" foes="01100011110111110110" cont="1"/>
        <request index="17" response="00011000000000000000" foes="00011000001010010010" cont="1"/>
        <request index="18" response="00000000000000000000" foes="00010011111010110110" cont="0"/>
        <request index="19" response="00000000000101000000" foes="00000011110101110110" cont="1"/>
    </junction>
    <junction id="C5" type="priority" x="7.50" y="4.33" incLanes="B5C5_0 B5C5_1 C6C5_0 C6C5_1 D5C5_0 D5C5_1 C4C5_0 C4C5_1" intLanes=":C5_0_0 :C5_20_0 :C5_2_0 :C5_21_0 :C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_8_0 :C5_9_0 :C5_22_0 :C5_23_0 :C5_12_0 :C5_24_0 :C5_14_0 :C5_15_0 :C5_16_0 :C5_17_0 :C5_18_0 :C5_19_0" shape="7.80,5.45 8.32,5.15 8.24,4.98 8.22,4.91 8.22,4.84 8.23,4.78 8.26,4.74 8.30,4.70 8.36,4.67 8.43,4.65 8.52,4.63 8.62,4.63 8.62,4.03 8.29,4.03 8.15,4.03 8.03,4.02 7.92,4.00 7.82,3.97 7.73,3.92 7.64,3.86 7.55,3.77 7.46,3.65 7.37,3.51 6.85,3.81 6.99,4.09 7.02,4.21 7.04,4.32 7.03,4.43 7.01,4.53 6.97,4.64 6.91,4.75 6.85,4.87 6.68,5.15 7.20,5.45 7.31,5.30 7.36,5.24 7.42,5.21 7.47,5.19 7.53,5.19 7.58,5.21 7.64,5.24 7.69,5.30 7.74,5.36" radius="0.60">
        <request index="0"  response="00000000000000000000" foes="11111110010011110000" cont="0"/>
        <request index="1"  response="00000001111100000100" foes="11011001111111110100" cont="1"/>
        <request index="2"  response="00000000000000000000" foes="11111110010011110010" cont="0"/>
        <request index="3"  response="00000001101100000000" foes="11011001101111110000" cont="1"/>
        <request index="4"  response="00000011011000001111" foes="10010011011000001111" cont="0"/>
        <request index="5"  response="01101111011001001111" foes="01111111011001001111" cont="0"/>
        <request index="6"  response="00000011011000101111" foes="10010011011000101111" cont="0"/>
        <request index="7"  response="01101111011000001111" foes="01101111011000001111" cont="0"/>
        <request index="8"  response="00000000000000000000" foes="01001000000000001010" cont="0"/>
        <request index="9"  response="00000000000000000000" foes="11011000100011111010" cont="0"/>
        <request index="10" response="00000001000000000101" foes="11011001100011110111" cont="1"/>
        <request index="11" response="00000000011000000000" foes="01001000011000001010" cont="1"/>
        <request index="12" response="00000000000000000000" foes="11011000010011111010" cont="0"/>
        <request index="13" response="00000000000000000101" foes="11011000000011110101" cont="1"/>
        <request index="14" response="00000000000000000101" foes="00000000000010100101" cont="0"/>
        <request index="15" response="00000011111100001111" foes="00100011111110101111" cont="0"/>
        <request index="16" response="01000011011001111111" foes="01100011011001111111" cont="0"/>
        <request index="17" response="00011000000000000101" foes="00011000000010100101" cont="0"/>
        <request index="18" response="00000011111100001111" foes="00010011111110101111" cont="0"/>
        <request index="19" response="00000011011001011111" foes="00000011011001011111" cont="0"/>
    </junction>
    <junction id="C6" type="priority" x="12.50" y="4.33" incLanes="C1C6_0 C1C6_1 D6C6_0 D6C6_1 C5C6_0 C5C6_1 B6C6_0 B6C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_2_0 :C6_3_0 :C6_4_0 :C6_5_0 :C6_20_0 :C6_21_0 :C6_8_0 :C6_22_0 :C6_10_0 :C6_11_0 :C6_12_0 :C6_13_0 :C6_14_0 :C6_15_0 :C6_16_0 :C6_23_0 :C6_18_0 :C6_24_0" shape="12.80,5.45 13.32,5.15 13.15,4.87 13.09,4.75 13.03,4.64 12.99,4.53 12.97,4.43 12.96,4.32 12.98,4.21 13.01,4.09 13.07,3.96 13.15,3.81 12.63,3.51 12.45,3.77 12.36,3.86 12.27,3.92 12.18,3.97 12.08,4.00 11.97,4.02 11.85,4.03 11.71,4.03 11.38,4.03 11.38,4.63 11.57,4.65 11.64,4.67 11.70,4.70 11.74,4.74 11.77,4.78 11.78,4.84 11.78,4.91 11.76,4.98 11.73,5.06 11.68,5.15 12.20,5.45 12.31,5.30 12.36,5.24 12.42,5.21 12.47,5.19 12.53,5.19 12.58,5.21 12.64,5.24 12.69,5.30 12.75,5.36" radius="0.60">
        <request index="0"  response="11110000001101100000" foes="11111001001101100000" cont="0"/>
        <request index="1"  response="11110111111101100100" foes="11110111111101100100" cont="0"/>
        <request index="2"  response="11110000001101100010" foes="11111001001101100010" cont="0"/>
        <request index="3"  response="11110110111101100000" foes="11110110111101100000" cont="0"/>
        <request index="4"  response="00000000000000000000" foes="10100100100000000000" cont="0"/>
        <request index="5"  response="00000000000000000000" foes="10101101100010001111" cont="0"/>
        <request index="6"  response="01010000000100000000" foes="01111101100110001111" cont="1"/>
        <request index="7"  response="00000000000001100000" foes="10100100100001100000" cont="1"/>
        <request index="8"  response="00000000000000000000" foes="10101101100001001111" cont="0"/>
        <request index="9"  response="01010000000000000000" foes="01011101100000001111" cont="1"/>
        <request index="10" response="01010000000000000000" foes="01010000000000001010" cont="0"/>
        <request index="11" response="11110000001111110000" foes="11110010001111111010" cont="0"/>
        <request index="12" response="11110100001101100101" foes="11110110001101100111" cont="0"/>
        <request index="13" response="01010001100000000000" foes="01010001100000001010" cont="0"/>
        <request index="14" response="11110000001111110000" foes="11110001001111111010" cont="0"/>
        <request index="15" response="11110000001101100101" foes="11110000001101100101" cont="0"/>
        <request index="16" response="00000000000000000000" foes="00001111111001001111" cont="0"/>
        <request index="17" response="01000000000111110000" foes="01001101100111111111" cont="1"/>
        <request index="18" response="00000000000000000000" foes="00101111111001001111" cont="0"/>
        <request index="19" response="00000000000110110000" foes="00001101100110111111" cont="1"/>
    </junction>
    <junction id="D1" type="priority" x="17.50" y="8.66" incLanes="E1D1_0 E1D1_1 D6D1_0 D6D1_1 C1D1_0 C1D1_1 D2D1_0 D2D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_20_0 :D1_21_0 :D1_4_0 :D1_22_0 :D1_6_0 :D1_7_0 :D1_8_0 :D1_9_0 :D1_10_0 :D1_11_0 :D1_12_0 :D1_23_0 :D1_14_0 :D1_24_0 :D1_16_0 :D1_17_0 :D1_18_0 :D1_19_0" shape="18.27,8.96 18.27,8.36 17.96,8.34 17.84,8.31 17.74,8.26 17.65,8.20 17.57,8.13 17.50,8.05 17.43,7.94 17.36,7.83 17.20,7.54 16.68,7.84 16.76,8.01 16.78,8.09 16.78,8.15 16.77,8.21 16.74,8.25 16.70,8.29 16.64,8.32 16.57,8.34 16.48,8.36 16.38,8.36 16.38,8.96 16.57,8.98 16.64,9.00 16.70,9.03 16.74,9.07 16.77,9.11 16.78,9.17 16.78,9.23 16.76,9.31 16.73,9.39 16.68,9.48 17.20,9.78 17.36,9.49 17.43,9.38 17.50,9.27 17.57,9.19 17.65,9.12 17.74,9.06 17.84,9.01 17.96,8.98 18.10,8.97" radius="0.60">
        <request index="0"  response="00000000000000000000" foes="00001010010010000000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="11111010110110001000" cont="0"/>
        <request index="2"  response="00000101000000010000" foes="11110111110110011000" cont="1"/>
        <request index="3"  response="00000000000000000110" foes="00001010010010000110" cont="1"/>
        <request index="4"  response="00000000000000000000" foes="11111010110110000100" cont="0"/>
        <request index="5"  response="00000101000000000000" foes="11110101110110000000" cont="1"/>
        <request index="6"  response="00000101000000000000" foes="10100101000000000000" cont="0"/>
        <request index="7"  response="00001111000000111111" foes="10101111001000111111" cont="0"/>
        <request index="8"  response="01011111010000110110" foes="01111111011000110110" cont="0"/>
        <request index="9"  response="00000101000110000000" foes="10100101000110000000" cont="0"/>
        <request index="10" response="00001111000000111111" foes="10101111000100111111" cont="0"/>
        <request index="11" response="01011111000000110110" foes="01011111000000110110" cont="0"/>
        <request index="12" response="00000000000000000000" foes="11110000111111100100" cont="0"/>
        <request index="13" response="00000100000000011111" foes="11110100110110011111" cont="1"/>
        <request index="14" response="00000000000000000000" foes="11110010111111100100" cont="0"/>
        <request index="15" response="00000000000000011011" foes="11110000110110011011" cont="1"/>
        <request index="16" response="00001111000000110110" foes="00001111100100110110" cont="0"/>
        <request index="17" response="01001111011111110110" foes="01001111011111110110" cont="0"/>
        <request index="18" response="00101111000000110110" foes="00101111100100110110" cont="0"/>
        <request index="19" response="00001111011011110110" foes="00001111011011110110" cont="0"/>
    </junction>
    <junction id="D2" type="priority" x="13.75" y="15.16" incLanes="E2D2_0 E2D2_1 D1D2_0 D1D2_1 C2D2_0 C2D2_1 D3D2_0 D3D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_20_0 :D2_21_0 :D2_4_0 :D2_22_0 :D2_6_0 :D2_7_0 :D2_8_0 :D2_9_0 :D2_10_0 :D2_11_0 :D2_12_0 :D2_23_0 :D2_14_0 :D2_24_0 :D2_16_0 :D2_17_0 :D2_18_0 :D2_19_0" shape="13.88,15.98 14.40,15.68 14.26,15.40 14.23,15.28 14.21,15.17 14.22,15.06 14.24,14.96 14.28,14.85 14.34,14.74 14.40,14.62 14.57,14.34 14.05,14.04 13.94,14.19 13.89,14.25 13.83,14.28 13.78,14.30 13.72,14.30 13.67,14.28 13.61,14.25 13.56,14.19 13.51,14.13 13.45,14.04 12.93,14.34 13.01,14.51 13.03,14.58 13.03,14.65 13.02,14.70 12.99,14.75 12.95,14.79 12.89,14.82 12.82,14.84 12.73,14.86 12.63,14.86 12.63,15.46 12.96,15.46 13.10,15.46 13.22,15.47 13.33,15.49 13.43,15.52 13.52,15.57 13.61,15.63 13.70,15.72 13.79,15.84" radius="0.60">
        <request index="0"  response="00000000000000000000" foes="00001010010010000000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="11111010110110001000" cont="0"/>
        <request index="2"  response="00000101000000010000" foes="11110111110110011000" cont="1"/>
        <request index="3"  response="00000000000000000110" foes="00001010010010000110" cont="1"/>
        <request index="4"  response="00000000000000000000" foes="11111010110110000100" cont="0"/>
        <request index="5"  response="00000101000000000000" foes="11110101110110000000" cont="1"/>
        <request index="6"  response="00000101000000000000" foes="10100101000000000000" cont="0"/>
        <request index="7"  response="00001111000000111111" foes="10101111001000111111" cont="0"/>
        <request index="8"  response="01111111010000110110" foes="01111111011000110110" cont="0"/>
        <request index="9"  response="00000101000110000000" foes="10100101000110000000" cont="0"/>
        <request index="10" response="00001111000000111111" foes="10101111000100111111" cont="0"/>
        <request index="11" response="01011111000000110110" foes="01011111000000110110" cont="0"/>
        <request index="12" response="00000000000000000000" foes="11110000111111100100" cont="0"/>
        <request index="13" response="00000100000000011111" foes="11110100110110011111" cont="1"/>
        <request index="14" response="00000000000000000000" foes="11110010111111100100" cont="0"/>
        <request index="15" response="00000000000000011011" foes="11110000110110011011" cont="1"/>
        <request index="16" response="00001111000000110110" foes="00001111100100110110" cont="0"/>
        <request index="17" response="01001111011011110110" foes="01001111011111110110" cont="0"/>
        <request index="18" response="00101111000000110110" foes="00101111100100110110" cont="0"/>
        <request index="19" response="00001111011011110110" foes="00001111011011110110" cont="0"/>
    </junction>
    <junction id="D3" type="priority" x="6.25" y="15.16" incLanes="D2D3_0 D2D3_1 C3D3_0 C3D3_1 D4D3_0 D4D3_1 E3D3_0 E3D3_1" intLanes=":D3_0_0 :D3_1_0 :D3_2_0 :D3_3_0 :D3_4_0 :D3_5_0 :D3_6_0 :D3_20_0 :D3_8_0 :D3_21_0 :D3_10_0 :D3_11_0 :D3_12_0 :D3_13_0 :D3_14_0 :D3_15_0 :D3_22_0 :D3_23_0 :D3_18_0 :D3_24_0" shape="7.37,15.46 7.37,14.86 7.18,14.84 7.11,14.82 7.05,14.79 7.01,14.75 6.98,14.70 6.97,14.65 6.97,14.58 6.99,14.51 7.02,14.43 7.07,14.34 6.55,14.04 6.44,14.19 6.39,14.25 6.33,14.28 6.28,14.30 6.22,14.30 6.17,14.28 6.11,14.25 6.06,14.19 6.00,14.13 5.95,14.04 5.43,14.34 5.60,14.62 5.66,14.74 5.72,14.85 5.76,14.96 5.78,15.06 5.79,15.17 5.77,15.28 5.74,15.40 5.68,15.53 5.60,15.68 6.12,15.98 6.30,15.72 6.39,15.63 6.48,15.57 6.57,15.52 6.67,15.49 6.78,15.47 6.90,15.46 7.04,15.46" radius="0.60">
        <request index="0"  response="00000000000101000000" foes="00000010100101000000" cont="0"/>
        <request index="1"  response="11111100001111000000" foes="11111110101111001000" cont="0"/>
        <request index="2"  response="11011001111111010000" foes="11011001111111011000" cont="0"/>
        <request index="3"  response="00000000000101000110" foes="00000010100101000110" cont="0"/>
        <request index="4"  response="11111100001111000000" foes="11111110101111000100" cont="0"/>
        <request index="5"  response="11011001011111000000" foes="11011001011111000000" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10010011110000111111" cont="0"/>
        <request index="7"  response="01111100000100000000" foes="01111111110100110110" cont="1"/>
        <request index="8"  response="00000000000000000000" foes="10010011110010111111" cont="0"/>
        <request index="9"  response="01101100000000000000" foes="01101111110000110110" cont="1"/>
        <request index="10" response="11011000001111000000" foes="11011000001111100100" cont="0"/>
        <request index="11" response="11011001001111011011" foes="11011001001111011111" cont="0"/>
        <request index="12" response="11011000101111000000" foes="11011000101111100100" cont="0"/>
        <request index="13" response="11011000001111011011" foes="11011000001111011011" cont="0"/>
        <request index="14" response="00000000000000000000" foes="00000000001010010010" cont="0"/>
        <request index="15" response="00000000000000000000" foes="00100011111010110110" cont="0"/>
        <request index="16" response="01000000000101000000" foes="01100011110111110110" cont="1"/>
        <request index="17" response="00011000000000000000" foes="00011000001010010010" cont="1"/>
        <request index="18" response="00000000000000000000" foes="00010011111010110110" cont="0"/>
        <request index="19" response="00000000000101000000" foes="00000011110101110110" cont="1"/>
    </junction>
    <junction id="D4" type="priority" x="2.50" y="8.66" incLanes="D3D4_0 D3D4_1 C4D4_0 C4D4_1 D5D4_0 D5D4_1 E4D4_0 E4D4_1" intLanes=":D4_0_0 :D4_1_0 :D4_2_0 :D4_3_0 :D4_4_0 :D4_5_0 :D4_6_0 :D4_20_0 :D4_8_0 :D4_21_0 :D4_10_0 :D4_11_0 :D4_12_0 :D4_13_0 :D4_14_0 :D4_15_0 :D4_22_0 :D4_23_0 :D4_18_0 :D4_24_0" shape="2.80,9.78 3.32,9.48 3.24,9.31 3.22,9.23 3.22,9.17 3.23,9.11 3.26,9.07 3.30,9.03 3.36,9.00 3.43,8.98 3.52,8.96 3.62,8.96 3.62,8.36 3.43,8.34 3.36,8.32 3.30,8.29 3.26,8.25 3.23,8.21 3.22,8.15 3.22,8.09 3.24,8.01 3.27,7.93 3.32,7.84 2.80,7.54 2.64,7.83 2.57,7.94 2.50,8.05 2.43,8.13 2.35,8.20 2.26,8.26 2.16,8.31 2.04,8.34 1.90,8.35 1.73,8.36 1.73,8.96 2.04,8.98 2.16,9.01 2.26,9.06 2.35,9.12 2.43,9.19 2.50,9.27 2.57,9.38 2.64,9.49" radius="0.60">
        <request index="0"  response="00000000000101000000" foes="00000010100101000000" cont="0"/>
        <request index="1"  response="11111100001111000000" foes="11111110101111001000" cont="0"/>
        <request index="2"  response="11011001111111010000" foes="11011001111111011000" cont="0"/>
        <request index="3"  response="00000000000101000110" foes="00000010100101000110" cont="0"/>
        <request index="4"  response="11111100001111000000" foes="11111110101111000100" cont="0"/>
        <request index="5"  response="11011001011111000000" foes="11011001011111000000" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10010011110000111111" cont="0"/>
        <request index="7"  response="01111100000100000000" foes="01111111110100110110" cont="1"/>
        <request index="8"  response="00000000000000000000" foes="10010011110010111111" cont="0"/>
        <request index="9"  response="01101100000000000000" foes="01101111110000110110" cont="1"/>
        <request index="10" response="11011000001111000000" foes="11011000001111100100" cont="0"/>
        <request index="11" response="11011001001111011011" foes="11011001001111011111" cont="0"/>
        <request index="12" response="11011000101111000000" foes="11011000101111100100" cont="0"/>
        <request index="13" response="11011000001111011011" foes="11011000001111011011" cont="0"/>
        <request index="14" response="00000000000000000000" foes="00000000001010010010" cont="0"/>
        <request index="15" response="00000000000000000000" foes="00100011111010110110" cont="0"/>
        <request index="16" response="01000000000101000000" foes="01100011110111110110" cont="1"/>
        <request index="17" response="00011000000000000000" foes="00011000001010010010" cont="1"/>
        <request index="18" response="00000000000000000000" foes="00010011111010110110" cont="0"/>
        <request index="19" response="00000000000101000000" foes="00000011110101110110" cont="1"/>
    </junction>
    <junction id="D5" type="priority" x="6.25" y="2.17" incLanes="C5D5_0 C5D5_1 D6D5_0 D6D5_1 E5D5_0 E5D5_1 D4D5_0 D4D5_1" intLanes=":D5_0_0 :D5_20_0 :D5_2_0 :D5_21_0 :D5_4_0 :D5_5_0 :D5_6_0 :D5_7_0 :D5_8_0 :D5_9_0 :D5_22_0 :D5_23_0 :D5_12_0 :D5_24_0 :D5_14_0 :D5_15_0 :D5_16_0 :D5_17_0 :D5_18_0 :D5_19_0" shape="6.55,3.29 7.07,2.99 6.99,2.82 6.97,2.74 6.97,2.68 6.98,2.62 7.01,2.58 7.05,2.54 7.11,2.51 7.18,2.49 7.27,2.47 7.37,2.47 7.37,1.87 7.04,1.87 6.91,1.87 6.78,1.86 6.67,1.84 6.57,1.81 6.48,1.76 6.39,1.70 6.30,1.61 6.21,1.49 6.12,1.35 5.60,1.65 5.74,1.93 5.77,2.05 5.79,2.16 5.78,2.27 5.76,2.37 5.72,2.48 5.66,2.59 5.60,2.71 5.43,2.99 5.95,3.29 6.06,3.13 6.11,3.08 6.17,3.05 6.22,3.03 6.28,3.03 6.33,3.05 6.39,3.08 6.44,3.13 6.50,3.20" radius="0.60">
        <request index="0"  response="00000000000000000000" foes="11111110010011110000" cont="0"/>
        <request index="1"  response="00000001111100000100" foes="11011001111111110100" cont="1"/>
        <request index="2"  response="00000000000000000000" foes="11111110010011110010" cont="0"/>
        <request index="3"  response="00000001101100000000" foes="11011001101111110000" cont="1"/>
        <request index="4"  response="00000011011000001111" foes="10010011011000001111" cont="0"/>
        <request index="5"  response="01101111011001001111" foes="01111111011001001111" cont="0"/>
        <request index="6"  response="00000011011000101111" foes="10010011011000101111" cont="0"/>
        <request index="7"  response="01101111011000001111" foes="01101111011000001111" cont="0"/>
        <request index="8"  response="00000000000000000000" foes="01001000000000001010" cont="0"/>
        <request index="9"  response="00000000000000000000" foes="11011000100011111010" cont="0"/>
        <request index="10" response="00000001000000000101" foes="11011001100011110111" cont="1"/>
        <request index="11" response="00000000011000000000" foes="01001000011000001010" cont="1"/>
        <request index="12" response="00000000000000000000" foes="11011000010011111010" cont="0"/>
        <request index="13" response="00000000000000000101" foes="11011000000011110101" cont="1"/>
        <request index="14" response="00000000000000000101" foes="00000000000010100101" cont="0"/>
        <request index="15" response="00000011111100001111" foes="00100011111110101111" cont="0"/>
        <request index="16" response="01000011011001111111" foes="01100011011001111111" cont="0"/>
        <request index="17" response="00011000000000000101" foes="00011000000010100101" cont="0"/>
        <request index="18" response="00000011111100001111" foes="00010011111110101111" cont="0"/>
        <request index="19" response="00000011011001011111" foes="00000011011001011111" cont="0"/>
    </junction>
    <junction id="D6" type="priority" x="13.75" y="2.17" incLanes="D1D6_0 D1D6_1 E6D6_0 E6D6_1 D5D6_0 D5D6_1 C6D6_0 C6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_2_0 :D6_3_0 :D6_4_0 :D6_5_0 :D6_20_0 :D6_21_0 :D6_8_0 :D6_22_0 :D6_10_0 :D6_11_0 :D6_12_0 :D6_13_0 :D6_14_0 :D6_15_0 :D6_16_0 :D6_23_0 :D6_18_0 :D6_24_0" shape="14.05,3.29 14.57,2.99 14.40,2.71 14.34,2.59 14.28,2.48 14.24,2.37 14.22,2.27 14.21,2.16 14.23,2.05 14.26,1.93 14.32,1.80 14.40,1.65 13.88,1.35 13.70,1.61 13.61,1.70 13.52,1.76 13.43,1.81 13.33,1.84 13.22,1.86 13.09,1.87 12.96,1.87 12.63,1.87 12.63,2.47 12.82,2.49 12.89,2.51 12.95,2.54 12.99,2.58 13.02,2.62 13.03,2.68 13.03,2.74 13.01,2.82 12.98,2.90 12.93,2.99 13.45,3.29 13.56,3.13 13.61,3.08 13.67,3.05 13.72,3.03 13.78,3.03 13.83,3.05 13.89,3.08 13.94,3.13 14.00,3.20" radius="0.60">
        <request index="0"  response="11110000001101100000" foes="11111001001101100000" cont="0"/>
        <request index="1"  response="11110111111101100100" foes="11110111111101100100" cont="0"/>
        <request index="2"  response="11110000001101100010" foes="11111001001101100010" cont="0"/>
        <request index="3"  response="11110110111101100000" foes="11110110111101100000" cont="0"/>
        <request index="4"  response="00000000000000000000" foes="10100100100000000000" cont="0"/>
        <request index="5"  response="00000000000000000000" foes="10101101100010001111" cont="0"/>
        <request index="6"  response="01010000000100000000" foes="01111101100110001111" cont="1"/>
        <request index="7"  response="00000000000001100000" foes="10100100100001100000" cont="1"/>
        <request index="8"  response="00000000000000000000" foes="10101101100001001111" cont="0"/>
        <request index="9"  response="01010000000000000000" foes="01011101100000001111" cont="1"/>
        <request index="10" response="01010000000000000000" foes="01010000000000001010" cont="0"/>
        <request index="11" response="11110000001111110000" foes="11110010001111111010" cont="0"/>
        <request index="12" response="11110100001101100101" foes="11110110001101100111" cont="0"/>
        <request index="13" response="01010001100000000000" foes="01010001100000001010" cont="0"/>
        <request index="14" response="11110000001111110000" foes="11110001001111111010" cont="0"/>
        <request index="15" response="11110000001101100101" foes="11110000001101100101" cont="0"/>
        <request index="16" response="00000000000000000000" foes="00001111111001001111" cont="0"/>
        <request index="17" response="01000000000111110000" foes="01001101100111111111" cont="1"/>
        <request index="18" response="00000000000000000000" foes="00101111111001001111" cont="0"/>
        <request index="19" response="00000000000110110000" foes="00001101100110111111" cont="1"/>
    </junction>
    <junction id="E1" type="priority" x="20.00" y="8.66" incLanes="E6E1_0 E6E1_1 D1E1_0 D1E1_1 E2E1_0 E2E1_1" intLanes=":E1_0_0 :E1_8_0 :E1_2_0 :E1_9_0 :E1_4_0 :E1_4_1 :E1_6_0 :E1_6_1" shape="19.70,7.54 19.18,7.84 19.26,8.01 19.28,8.09 19.28,8.15 19.27,8.21 19.24,8.25 19.20,8.29 19.14,8.32 19.07,8.34 18.98,8.36 18.88,8.36 18.88,8.96 19.07,8.98 19.14,9.00 19.20,9.03 19.24,9.07 19.27,9.11 19.28,9.17 19.28,9.23 19.26,9.31 19.23,9.39 19.18,9.48 19.70,9.78 19.89,9.37 19.96,9.17 20.00,8.97 20.02,8.76 20.02,8.56 20.00,8.35 19.96,8.15 19.89,7.95 19.81,7.74" radius="0.60">
        <request index="0" response="00000000" foes="00110000" cont="0"/>
        <request index="1" response="11000100" foes="11110100" cont="1"/>
        <request index="2" response="00000000" foes="00110010" cont="0"/>
        <request index="3" response="11000000" foes="11110000" cont="1"/>
        <request index="4" response="11001111" foes="11001111" cont="0"/>
        <request index="5" response="11001111" foes="11001111" cont="0"/>
        <request index="6" response="00000000" foes="00111010" cont="0"/>
        <request index="7" response="00000000" foes="00111010" cont="0"/>
    </junction>
    <junction id="E2" type="priority" x="15.00" y="17.32" incLanes="E1E2_0 E1E2_1 D2E2_0 D2E2_1 E3E2_0 E3E2_1" intLanes=":E2_0_0 :E2_8_0 :E2_2_0 :E2_9_0 :E2_4_0 :E2_4_1 :E2_6_0 :E2_6_1" shape="15.82,16.50 15.30,16.20 15.19,16.36 15.14,16.41 15.08,16.44 15.03,16.46 14.97,16.46 14.92,16.44 14.86,16.41 14.81,16.36 14.75,16.29 14.70,16.20 14.18,16.50 14.26,16.67 14.28,16.75 14.28,16.81 14.27,16.87 14.24,16.91 14.20,16.95 14.14,16.98 14.07,17.00 13.98,17.02 13.88,17.02 13.88,17.62 14.33,17.58 14.54,17.54 14.73,17.47 14.92,17.39 15.10,17.29 15.26,17.17 15.42,17.03 15.56,16.87 15.70,16.70" radius="0.60">
        <request index="0" response="00000000" foes="00110000" cont="0"/>
        <request index="1" response="11000100" foes="11110100" cont="1"/>
        <request index="2" response="00000000" foes="00110010" cont="0"/>
        <request index="3" response="11000000" foes="11110000" cont="1"/>
        <request index="4" response="11001111" foes="11001111" cont="0"/>
        <request index="5" response="11001111" foes="11001111" cont="0"/>
        <request index="6" response="00000000" foes="00111010" cont="0"/>
        <request index="7" response="00000000" foes="00111010" cont="0"/>
    </junction>
    <junction id="E3" type="priority" x="5.00" y="17.32" incLanes="E2E3_0 E2E3_1 D3E3_0 D3E3_1 E4E3_0 E4E3_1" intLanes=":E3_0_0 :E3_8_0 :E3_2_0 :E3_9_0 :E3_4_0 :E3_4_1 :E3_6_0 :E3_6_1" shape="6.12,17.62 6.12,17.02 5.93,17.00 5.86,16.98 5.80,16.95 5.76,16.91 5.73,16.87 5.72,16.81 5.72,16.75 5.74,16.67 5.77,16.59 5.82,16.50 5.30,16.20 5.19,16.36 5.14,16.41 5.08,16.44 5.03,16.46 4.97,16.46 4.92,16.44 4.86,16.41 4.81,16.36 4.75,16.29 4.70,16.20 4.18,16.50 4.44,16.87 4.58,17.03 4.74,17.17 4.90,17.29 5.08,17.39 5.27,17.47 5.46,17.54 5.67,17.58 5.89,17.61" radius="0.60">
        <request index="0" response="00000000" foes="00110000" cont="0"/>
        <request index="1" response="11000100" foes="11110100" cont="1"/>
        <request index="2" response="00000000" foes="00110010" cont="0"/>
        <request index="3" response="11000000" foes="11110000" cont="1"/>
        <request index="4" response="11001111" foes="11001111" cont="0"/>
        <request index="5" response="11001111" foes="11001111" cont="0"/>
        <request index="6" response="00000000" foes="00111010" cont="0"/>
        <request index="7" response="00000000" foes="00111010" cont="0"/>
    </junction>
    <junction id="E4" type="priority" x="0.00" y="8.66" incLanes="E3E4_0 E3E4_1 D4E4_0 D4E4_1 E5E4_0 E5E4_1" intLanes=":E4_0_0 :E4_8_0 :E4_2_0 :E4_9_0 :E4_4_0 :E4_4_1 :E4_6_0 :E4_6_1" shape="0.30,9.78 0.82,9.48 0.74,9.31 0.72,9.23 0.72,9.17 0.73,9.11 0.76,9.07 0.80,9.03 0.86,9.00 0.93,8.98 1.02,8.96 1.12,8.96 1.12,8.36 0.93,8.34 0.86,8.32 0.80,8.29 0.76,8.25 0.73,8.21 0.72,8.15 0.72,8.09 0.74,8.01 0.77,7.93 0.82,7.84 0.30,7.54 0.11,7.95 0.04,8.15 0.00,8.35 -0.02,8.56 -0.02,8.76 0.00,8.97 0.04,9.17 0.11,9.37 0.19,9.58" radius="0.60">
        <request index="0" response="00000000" foes="00110000" cont="0"/>
        <request index="1" response="11000100" foes="11110100" cont="1"/>
        <request index="2" response="00000000" foes="00110010" cont="0"/>
        <request index="3" response="11000000" foes="11110000" cont="1"/>
        <request index="4" response="11001111" foes="11001111" cont="0"/>
        <request index="5" response="11001111" foes="11001111" cont="0"/>
        <request index="6" response="00000000" foes="00111010" cont="0"/>
        <request index="7" response="00000000" foes="00111010" cont="0"/>
    </junction>
    <junction id="E5" type="priority" x="5.00" y="0.00" incLanes="D5E5_0 D5E5_1 E6E5_0 E6E5_1 E4E5_0 E4E5_1" intLanes=":E5_0_0 :E5_0_1 :E5_2_0 :E5_2_1 :E5_4_0 :E5_8_0 :E5_6_0 :E5_9_0" shape="5.30,1.12 5.82,0.82 5.74,0.65 5.72,0.58 5.72,0.51 5.73,0.45 5.76,0.41 5.80,0.37 5.86,0.34 5.93,0.32 6.02,0.30 6.12,0.30 6.12,-0.30 5.67,-0.26 5.46,-0.22 5.26,-0.15 5.08,-0.07 4.90,0.03 4.74,0.15 4.58,0.29 4.44,0.45 4.30,0.63 4.18,0.82 4.70,1.12 4.81,0.97 4.86,0.91 4.92,0.88 4.97,0.86 5.03,0.86 5.08,0.88 5.14,0.91 5.19,0.97 5.24,1.03" radius="0.60">
        <request index="0" response="11111100" foes="11111100" cont="0"/>
        <request index="1" response="11111100" foes="11111100" cont="0"/>
        <request index="2" response="00000000" foes="10100011" cont="0"/>
        <request index="3" response="00000000" foes="10100011" cont="0"/>
        <request index="4" response="00000000" foes="00000011" cont="0"/>
        <request index="5" response="01001100" foes="01001111" cont="1"/>
        <request index="6" response="00000000" foes="00100011" cont="0"/>
        <request index="7" response="00001100" foes="00001111" cont="1"/>
    </junction>
    <junction id="E6" type="priority" x="15.00" y="0.00" incLanes="E1E6_0 E1E6_1 E5E6_0 E5E6_1 D6E6_0 D6E6_1" intLanes=":E6_0_0 :E6_0_1 :E6_2_0 :E6_8_0 :E6_4_0 :E6_9_0 :E6_6_0 :E6_6_1" shape="15.30,1.12 15.82,0.82 15.56,0.45 15.42,0.29 15.26,0.15 15.10,0.03 14.92,-0.07 14.74,-0.15 14.54,-0.22 14.33,-0.26 14.11,-0.29 13.88,-0.30 13.88,0.30 14.07,0.32 14.14,0.34 14.20,0.37 14.24,0.41 14.27,0.45 14.28,0.51 14.28,0.58 14.26,0.65 14.23,0.73 14.18,0.82 14.70,1.12 14.81,0.97 14.86,0.91 14.92,0.88 14.97,0.86 15.03,0.86 15.08,0.88 15.14,0.91 15.19,0.97 15.25,1.03" radius="0.60">
        <request index="0" response="00000000" foes="11101000" cont="0"/>
        <request index="1" response="00000000" foes="11101000" cont="0"/>
        <request index="2" response="00000000" foes="11000000" cont="0"/>
        <request index="3" response="00010011" foes="11010011" cont="1"/>
        <request index="4" response="00000000" foes="11001000" cont="0"/>
        <request index="5" response="00000011" foes="11000011" cont="1"/>
        <request index="6" response="00111111" foes="00111111" cont="0"/>
        <request index="7" response="00111111" foes="00111111" cont="0"/>
    </junction>

    <junction id=":B1_12_0" type="internal" x="12.51" y="8.40" incLanes=":B1_5_0 C1B1_0 C1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_3_0 :B1_9_0 :B1_11_0"/>
    <junction id=":B1_13_0" type="internal" x="12.36" y="8.42" incLanes=":B1_7_0 C1B1_0 C1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_3_0 :B1_9_0 :B1_11_0"/>
    <junction id=":B2_12_0" type="internal" x="11.24" y="11.09" incLanes=":B2_1_0 B3B2_0 B3B2_1" intLanes=":B2_5_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B2_13_0" type="internal" x="11.39" y="11.07" incLanes=":B2_3_0 B3B2_0 B3B2_1" intLanes=":B2_5_0 :B2_7_0 :B2_8_0 :B2_9_0 :B2_10_0 :B2_11_0"/>
    <junction id=":B3_12_0" type="internal" x="8.97" y="10.97" incLanes=":B3_1_0 C3B3_0 C3B3_1" intLanes=":B3_5_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B3_13_0" type="internal" x="9.02" y="10.83" incLanes=":B3_3_0 C3B3_0 C3B3_1" intLanes=":B3_5_0 :B3_7_0 :B3_8_0 :B3_9_0 :B3_10_0 :B3_11_0"/>
    <junction id=":B4_12_0" type="internal" x="7.28" y="8.52" incLanes=":B4_9_0 B5B4_0 B5B4_1" intLanes=":B4_1_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0"/>
    <junction id=":B4_13_0" type="internal" x="7.23" y="8.66" incLanes=":B4_11_0 B5B4_0 B5B4_1" intLanes=":B4_1_0 :B4_3_0 :B4_4_0 :B4_5_0 :B4_6_0 :B4_7_0"/>
    <junction id=":B5_12_0" type="internal" x="8.97" y="6.64" incLanes=":B5_1_0 B4B5_0 B4B5_1" intLanes=":B5_5_0 :B5_7_0 :B5_8_0 :B5_9_0 :B5_10_0 :B5_11_0"/>
    <junction id=":B5_13_0" type="internal" x="9.02" y="6.50" incLanes=":B5_3_0 B4B5_0 B4B5_1" intLanes=":B5_5_0 :B5_7_0 :B5_8_0 :B5_9_0 :B5_10_0 :B5_11_0"/>
    <junction id=":B6_12_0" type="internal" x="11.24" y="6.76" incLanes=":B6_1_0 B5B6_0 B5B6_1" intLanes=":B6_5_0 :B6_7_0 :B6_8_0 :B6_9_0 :B6_10_0 :B6_11_0"/>
    <junction id=":B6_13_0" type="internal" x="11.39" y="6.74" incLanes=":B6_3_0 B5B6_0 B5B6_1" intLanes=":B6_5_0 :B6_7_0 :B6_8_0 :B6_9_0 :B6_10_0 :B6_11_0"/>
    <junction id=":C1_20_0" type="internal" x="15.07" y="8.78" incLanes=":C1_2_0 B1C1_0 B1C1_1" intLanes=":C1_4_0 :C1_7_0 :C1_8_0 :C1_10_0 :C1_11_0 :C1_12_0 :C1_14_0 :C1_16_0 :C1_17_0 :C1_18_0 :C1_19_0"/>
    <junction id=":C1_21_0" type="internal" x="15.05" y="8.90" incLanes=":C1_3_0 D1C1_0" intLanes=":C1_1_0 :C1_2_0 :C1_7_0 :C1_10_0 :C1_13_0 :C1_15_0"/>
    <junction id=":C1_22_0" type="internal" x="14.98" y="8.56" incLanes=":C1_5_0 B1C1_0 B1C1_1" intLanes=":C1_7_0 :C1_8_0 :C1_10_0 :C1_11_0 :C1_12_0 :C1_14_0 :C1_16_0 :C1_17_0 :C1_18_0 :C1_19_0"/>
    <junction id=":C1_23_0" type="internal" x="14.64" y="8.58" incLanes=":C1_13_0 D1C1_0 D1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_3_0 :C1_4_0 :C1_7_0 :C1_8_0 :C1_10_0 :C1_11_0 :C1_14_0 :C1_16_0 :C1_17_0 :C1_18_0 :C1_19_0"/>
    <junction id=":C1_24_0" type="internal" x="14.51" y="8.71" incLanes=":C1_15_0 D1C1_0 D1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_3_0 :C1_4_0 :C1_7_0 :C1_8_0 :C1_10_0 :C1_11_0 :C1_16_0 :C1_17_0 :C1_18_0 :C1_19_0"/>
    <junction id=":C2_20_0" type="internal" x="12.42" y="13.11" incLanes=":C2_2_0 B2C2_0 B2C2_1" intLanes=":C2_4_0 :C2_7_0 :C2_8_0 :C2_10_0 :C2_11_0 :C2_12_0 :C2_14_0 :C2_16_0 :C2_17_0 :C2_18_0 :C2_19_0"/>
    <junction id=":C2_21_0" type="internal" x="12.32" y="13.15" incLanes=":C2_3_0 D2C2_0" intLanes=":C2_1_0 :C2_2_0 :C2_7_0 :C2_10_0 :C2_13_0 :C2_15_0"/>
    <junction id=":C2_22_0" type="internal" x="12.58" y="13.09" incLanes=":C2_5_0 B2C2_0 B2C2_1" intLanes=":C2_7_0 :C2_8_0 :C2_10_0 :C2_11_0 :C2_12_0 :C2_14_0 :C2_16_0 :C2_17_0 :C2_18_0 :C2_19_0"/>
    <junction id=":C2_23_0" type="internal" x="12.39" y="12.63" incLanes=":C2_13_0 D2C2_0 D2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0 :C2_10_0 :C2_11_0 :C2_14_0 :C2_16_0 :C2_17_0 :C2_18_0 :C2_19_0"/>
    <junction id=":C2_24_0" type="internal" x="12.21" y="12.58" incLanes=":C2_15_0 D2C2_0 D2C2_1" intLanes=":C2_0_0 :C2_1_0 :C2_3_0 :C2_4_0 :C2_7_0 :C2_8_0 :C2_10_0 :C2_11_0 :C2_16_0 :C2_17_0 :C2_18_0 :C2_19_0"/>
    <junction id=":C3_20_0" type="internal" x="7.75" y="12.71" incLanes=":C3_7_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_4_0 :C3_5_0 :C3_8_0 :C3_10_0 :C3_11_0 :C3_12_0 :C3_13_0 :C3_14_0 :C3_15_0 :C3_17_0 :C3_18_0"/>
    <junction id=":C3_21_0" type="internal" x="7.71" y="12.54" incLanes=":C3_9_0 D3C3_0 D3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_4_0 :C3_5_0 :C3_10_0 :C3_11_0 :C3_12_0 :C3_13_0 :C3_14_0 :C3_15_0 :C3_17_0 :C3_18_0"/>
    <junction id=":C3_22_0" type="internal" x="7.36" y="12.98" incLanes=":C3_16_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_8_0 :C3_10_0 :C3_11_0 :C3_12_0 :C3_13_0 :C3_18_0"/>
    <junction id=":C3_23_0" type="internal" x="7.27" y="12.91" incLanes=":C3_17_0 D3C3_0" intLanes=":C3_1_0 :C3_4_0 :C3_7_0 :C3_9_0 :C3_15_0 :C3_16_0"/>
    <junction id=":C3_24_0" type="internal" x="7.60" y="13.02" incLanes=":C3_19_0 B3C3_0 B3C3_1" intLanes=":C3_1_0 :C3_2_0 :C3_4_0 :C3_5_0 :C3_6_0 :C3_8_0 :C3_10_0 :C3_11_0 :C3_12_0 :C3_13_0"/>
    <junction id=":C4_20_0" type="internal" x="5.36" y="8.74" incLanes=":C4_7_0 D4C4_0 D4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_4_0 :C4_5_0 :C4_8_0 :C4_10_0 :C4_11_0 :C4_12_0 :C4_13_0 :C4_14_0 :C4_15_0 :C4_17_0 :C4_18_0"/>
    <junction id=":C4_21_0" type="internal" x="5.49" y="8.61" incLanes=":C4_9_0 D4C4_0 D4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_4_0 :C4_5_0 :C4_10_0 :C4_11_0 :C4_12_0 :C4_13_0 :C4_14_0 :C4_15_0 :C4_17_0 :C4_18_0"/>
    <junction id=":C4_22_0" type="internal" x="4.93" y="8.54" incLanes=":C4_16_0 B4C4_0 B4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_4_0 :C4_5_0 :C4_6_0 :C4_8_0 :C4_10_0 :C4_11_0 :C4_12_0 :C4_13_0 :C4_18_0"/>
    <junction id=":C4_23_0" type="internal" x="4.95" y="8.42" incLanes=":C4_17_0 D4C4_0" intLanes=":C4_1_0 :C4_4_0 :C4_7_0 :C4_9_0 :C4_15_0 :C4_16_0"/>
    <junction id=":C4_24_0" type="internal" x="5.02" y="8.76" incLanes=":C4_19_0 B4C4_0 B4C4_1" intLanes=":C4_1_0 :C4_2_0 :C4_4_0 :C4_5_0 :C4_6_0 :C4_8_0 :C4_10_0 :C4_11_0 :C4_12_0 :C4_13_0"/>
    <junction id=":C5_20_0" type="internal" x="7.61" y="4.69" incLanes=":C5_1_0 D5C5_0 D5C5_1" intLanes=":C5_2_0 :C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_8_0 :C5_9_0 :C5_11_0 :C5_12_0 :C5_15_0 :C5_16_0 :C5_18_0 :C5_19_0"/>
    <junction id=":C5_21_0" type="internal" x="7.79" y="4.74" incLanes=":C5_3_0 D5C5_0 D5C5_1" intLanes=":C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_8_0 :C5_9_0 :C5_11_0 :C5_12_0 :C5_15_0 :C5_16_0 :C5_18_0 :C5_19_0"/>
    <junction id=":C5_22_0" type="internal" x="7.58" y="4.21" incLanes=":C5_10_0 B5C5_0 B5C5_1" intLanes=":C5_0_0 :C5_2_0 :C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_12_0 :C5_15_0 :C5_16_0 :C5_18_0 :C5_19_0"/>
    <junction id=":C5_23_0" type="internal" x="7.68" y="4.17" incLanes=":C5_11_0 D5C5_0" intLanes=":C5_1_0 :C5_3_0 :C5_9_0 :C5_10_0 :C5_15_0 :C5_18_0"/>
    <junction id=":C5_24_0" type="internal" x="7.42" y="4.40" incLanes=":C5_13_0 B5C5_0 B5C5_1" intLanes=":C5_0_0 :C5_2_0 :C5_4_0 :C5_5_0 :C5_6_0 :C5_7_0 :C5_15_0 :C5_16_0 :C5_18_0 :C5_19_0"/>
    <junction id=":C6_20_0" type="internal" x="12.64" y="4.34" incLanes=":C6_6_0 B6C6_0 B6C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_2_0 :C6_3_0 :C6_8_0 :C6_11_0 :C6_12_0 :C6_14_0 :C6_15_0 :C6_16_0 :C6_18_0"/>
    <junction id=":C6_21_0" type="internal" x="12.73" y="4.41" incLanes=":C6_7_0 D6C6_0" intLanes=":C6_5_0 :C6_6_0 :C6_11_0 :C6_14_0 :C6_17_0 :C6_19_0"/>
    <junction id=":C6_22_0" type="internal" x="12.54" y="4.21" incLanes=":C6_9_0 B6C6_0 B6C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_2_0 :C6_3_0 :C6_11_0 :C6_12_0 :C6_14_0 :C6_15_0 :C6_16_0 :C6_18_0"/>
    <junction id=":C6_23_0" type="internal" x="12.25" y="4.61" incLanes=":C6_17_0 D6C6_0 D6C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_2_0 :C6_3_0 :C6_4_0 :C6_5_0 :C6_7_0 :C6_8_0 :C6_11_0 :C6_12_0 :C6_14_0 :C6_15_0 :C6_18_0"/>
    <junction id=":C6_24_0" type="internal" x="12.29" y="4.78" incLanes=":C6_19_0 D6C6_0 D6C6_1" intLanes=":C6_0_0 :C6_1_0 :C6_2_0 :C6_3_0 :C6_4_0 :C6_5_0 :C6_7_0 :C6_8_0 :C6_11_0 :C6_12_0 :C6_14_0 :C6_15_0"/>
    <junction id=":D1_20_0" type="internal" x="17.56" y="8.78" incLanes=":D1_2_0 C1D1_0 C1D1_1" intLanes=":D1_4_0 :D1_7_0 :D1_8_0 :D1_10_0 :D1_11_0 :D1_12_0 :D1_14_0 :D1_16_0 :D1_17_0 :D1_18_0 :D1_19_0"/>
    <junction id=":D1_21_0" type="internal" x="17.55" y="8.90" incLanes=":D1_3_0 E1D1_0" intLanes=":D1_1_0 :D1_2_0 :D1_7_0 :D1_10_0 :D1_13_0 :D1_15_0"/>
    <junction id=":D1_22_0" type="internal" x="17.48" y="8.56" incLanes=":D1_5_0 C1D1_0 C1D1_1" intLanes=":D1_7_0 :D1_8_0 :D1_10_0 :D1_11_0 :D1_12_0 :D1_14_0 :D1_16_0 :D1_17_0 :D1_18_0 :D1_19_0"/>
    <junction id=":D1_23_0" type="internal" x="17.13" y="8.58" incLanes=":D1_13_0 E1D1_0 E1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_3_0 :D1_4_0 :D1_7_0 :D1_8_0 :D1_10_0 :D1_11_0 :D1_14_0 :D1_16_0 :D1_17_0 :D1_18_0 :D1_19_0"/>
    <junction id=":D1_24_0" type="internal" x="17.01" y="8.71" incLanes=":D1_15_0 E1D1_0 E1D1_1" intLanes=":D1_0_0 :D1_1_0 :D1_3_0 :D1_4_0 :D1_7_0 :D1_8_0 :D1_10_0 :D1_11_0 :D1_16_0 :D1_17_0 :D1_18_0 :D1_19_0"/>
    <junction id=":D2_20_0" type="internal" x="13.67" y="15.28" incLanes=":D2_2_0 C2D2_0 C2D2_1" intLanes=":D2_4_0 :D2_7_0 :D2_8_0 :D2_10_0 :D2_11_0 :D2_12_0 :D2_14_0 :D2_16_0 :D2_17_0 :D2_18_0 :D2_19_0"/>
    <junction id=":D2_21_0" type="internal" x="13.57" y="15.32" incLanes=":D2_3_0 E2D2_0" intLanes=":D2_1_0 :D2_2_0 :D2_7_0 :D2_10_0 :D2_13_0 :D2_15_0"/>
    <junction id=":D2_22_0" type="internal" x="13.82" y="15.09" incLanes=":D2_5_0 C2D2_0 C2D2_1" intLanes=":D2_7_0 :D2_8_0 :D2_10_0 :D2_11_0 :D2_12_0 :D2_14_0 :D2_16_0 :D2_17_0 :D2_18_0 :D2_19_0"/>
    <junction id=":D2_23_0" type="internal" x="13.64" y="14.80" incLanes=":D2_13_0 E2D2_0 E2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_3_0 :D2_4_0 :D2_7_0 :D2_8_0 :D2_10_0 :D2_11_0 :D2_14_0 :D2_16_0 :D2_17_0 :D2_18_0 :D2_19_0"/>
    <junction id=":D2_24_0" type="internal" x="13.46" y="14.75" incLanes=":D2_15_0 E2D2_0 E2D2_1" intLanes=":D2_0_0 :D2_1_0 :D2_3_0 :D2_4_0 :D2_7_0 :D2_8_0 :D2_10_0 :D2_11_0 :D2_16_0 :D2_17_0 :D2_18_0 :D2_19_0"/>
    <junction id=":D3_20_0" type="internal" x="6.50" y="14.88" incLanes=":D3_7_0 E3D3_0 E3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_4_0 :D3_5_0 :D3_8_0 :D3_10_0 :D3_11_0 :D3_12_0 :D3_13_0 :D3_14_0 :D3_15_0 :D3_17_0 :D3_18_0"/>
    <junction id=":D3_21_0" type="internal" x="6.46" y="14.71" incLanes=":D3_9_0 E3D3_0 E3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_4_0 :D3_5_0 :D3_10_0 :D3_11_0 :D3_12_0 :D3_13_0 :D3_14_0 :D3_15_0 :D3_17_0 :D3_18_0"/>
    <junction id=":D3_22_0" type="internal" x="6.11" y="15.15" incLanes=":D3_16_0 C3D3_0 C3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_4_0 :D3_5_0 :D3_6_0 :D3_8_0 :D3_10_0 :D3_11_0 :D3_12_0 :D3_13_0 :D3_18_0"/>
    <junction id=":D3_23_0" type="internal" x="6.02" y="15.08" incLanes=":D3_17_0 E3D3_0" intLanes=":D3_1_0 :D3_4_0 :D3_7_0 :D3_9_0 :D3_15_0 :D3_16_0"/>
    <junction id=":D3_24_0" type="internal" x="6.21" y="15.28" incLanes=":D3_19_0 C3D3_0 C3D3_1" intLanes=":D3_1_0 :D3_2_0 :D3_4_0 :D3_5_0 :D3_6_0 :D3_8_0 :D3_10_0 :D3_11_0 :D3_12_0 :D3_13_0"/>
    <junction id=":D4_20_0" type="internal" x="2.87" y="8.74" incLanes=":D4_7_0 E4D4_0 E4D4_1" intLanes=":D4_1_0 :D4_2_0 :D4_4_0 :D4_5_0 :D4_8_0 :D4_10_0 :D4_11_0 :D4_12_0 :D4_13_0 :D4_14_0 :D4_15_0 :D4_17_0 :D4_18_0"/>
    <junction id=":D4_21_0" type="internal" x="2.99" y="8.61" incLanes=":D4_9_0 E4D4_0 E4D4_1" intLanes=":D4_1_0 :D4_2_0 :D4_4_0 :D4_5_0 :D4_10_0 :D4_11_0 :D4_12_0 :D4_13_0 :D4_14_0 :D4_15_0 :D4_17_0 :D4_18_0"/>
    <junction id=":D4_22_0" type="internal" x="2.43" y="8.54" incLanes=":D4_16_0 C4D4_0 C4D4_1" intLanes=":D4_1_0 :D4_2_0 :D4_4_0 :D4_5_0 :D4_6_0 :D4_8_0 :D4_10_0 :D4_11_0 :D4_12_0 :D4_13_0 :D4_18_0"/>
    <junction id=":D4_23_0" type="internal" x="2.45" y="8.42" incLanes=":D4_17_0 E4D4_0" intLanes=":D4_1_0 :D4_4_0 :D4_7_0 :D4_9_0 :D4_15_0 :D4_16_0"/>
    <junction id=":D4_24_0" type="internal" x="2.52" y="8.76" incLanes=":D4_19_0 C4D4_0 C4D4_1" intLanes=":D4_1_0 :D4_2_0 :D4_4_0 :D4_5_0 :D4_6_0 :D4_8_0 :D4_10_0 :D4_11_0 :D4_12_0 :D4_13_0"/>
    <junction id=":D5_20_0" type="internal" x="6.36" y="2.53" incLanes=":D5_1_0 E5D5_0 E5D5_1" intLanes=":D5_2_0 :D5_4_0 :D5_5_0 :D5_6_0 :D5_7_0 :D5_8_0 :D5_9_0 :D5_11_0 :D5_12_0 :D5_15_0 :D5_16_0 :D5_18_0 :D5_19_0"/>
    <junction id=":D5_21_0" type="internal" x="6.54" y="2.58" incLanes=":D5_3_0 E5D5_0 E5D5_1" intLanes=":D5_4_0 :D5_5_0 :D5_6_0 :D5_7_0 :D5_8_0 :D5_9_0 :D5_11_0 :D5_12_0 :D5_15_0 :D5_16_0 :D5_18_0 :D5_19_0"/>
    <junction id=":D5_22_0" type="internal" x="6.33" y="2.05" incLanes=":D5_10_0 C5D5_0 C5D5_1" intLanes=":D5_0_0 :D5_2_0 :D5_4_0 :D5_5_0 :D5_6_0 :D5_7_0 :D5_12_0 :D5_15_0 :D5_16_0 :D5_18_0 :D5_19_0"/>
    <junction id=":D5_23_0" type="internal" x="6.43" y="2.01" incLanes=":D5_11_0 E5D5_0" intLanes=":D5_1_0 :D5_3_0 :D5_9_0 :D5_10_0 :D5_15_0 :D5_18_0"/>
    <junction id=":D5_24_0" type="internal" x="6.17" y="2.07" incLanes=":D5_13_0 C5D5_0 C5D5_1" intLanes=":D5_0_0 :D5_2_0 :D5_4_0 :D5_5_0 :D5_6_0 :D5_7_0 :D5_15_0 :D5_16_0 :D5_18_0 :D5_19_0"/>
    <junction id=":D6_20_0" type="internal" x="13.89" y="2.18" incLanes=":D6_6_0 C6D6_0 C6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_2_0 :D6_3_0 :D6_8_0 :D6_11_0 :D6_12_0 :D6_14_0 :D6_15_0 :D6_16_0 :D6_18_0"/>
    <junction id=":D6_21_0" type="internal" x="13.98" y="2.25" incLanes=":D6_7_0 E6D6_0" intLanes=":D6_5_0 :D6_6_0 :D6_11_0 :D6_14_0 :D6_17_0 :D6_19_0"/>
    <junction id=":D6_22_0" type="internal" x="13.65" y="2.14" incLanes=":D6_9_0 C6D6_0 C6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_2_0 :D6_3_0 :D6_11_0 :D6_12_0 :D6_14_0 :D6_15_0 :D6_16_0 :D6_18_0"/>
    <junction id=":D6_23_0" type="internal" x="13.50" y="2.45" incLanes=":D6_17_0 E6D6_0 E6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_2_0 :D6_3_0 :D6_4_0 :D6_5_0 :D6_7_0 :D6_8_0 :D6_11_0 :D6_12_0 :D6_14_0 :D6_15_0 :D6_18_0"/>
    <junction id=":D6_24_0" type="internal" x="13.54" y="2.62" incLanes=":D6_19_0 E6D6_0 E6D6_1" intLanes=":D6_0_0 :D6_1_0 :D6_2_0 :D6_3_0 :D6_4_0 :D6_5_0 :D6_7_0 :D6_8_0 :D6_11_0 :D6_12_0 :D6_14_0 :D6_15_0"/>
    <junction id=":E1_8_0" type="internal" x="19.86" y="8.48" incLanes=":E1_1_0 E2E1_0 E2E1_1" intLanes=":E1_2_0 :E1_4_0 :E1_4_1 :E1_6_0 :E1_6_1"/>
    <junction id=":E1_9_0" type="internal" x="19.69" y="8.40" incLanes=":E1_3_0 E2E1_0 E2E1_1" intLanes=":E1_4_0 :E1_4_1 :E1_6_0 :E1_6_1"/>
    <junction id=":E2_8_0" type="internal" x="15.08" y="17.11" incLanes=":E2_1_0 E3E2_0 E3E2_1" intLanes=":E2_2_0 :E2_4_0 :E2_4_1 :E2_6_0 :E2_6_1"/>
    <junction id=":E2_9_0" type="internal" x="15.07" y="16.92" incLanes=":E2_3_0 E3E2_0 E3E2_1" intLanes=":E2_4_0 :E2_4_1 :E2_6_0 :E2_6_1"/>
    <junction id=":E3_8_0" type="internal" x="5.23" y="17.29" incLanes=":E3_1_0 E4E3_0 E4E3_1" intLanes=":E3_2_0 :E3_4_0 :E3_4_1 :E3_6_0 :E3_6_1"/>
    <junction id=":E3_9_0" type="internal" x="5.38" y="17.18" incLanes=":E3_3_0 E4E3_0 E4E3_1" intLanes=":E3_4_0 :E3_4_1 :E3_6_0 :E3_6_1"/>
    <junction id=":E4_8_0" type="internal" x="0.14" y="8.84" incLanes=":E4_1_0 E5E4_0 E5E4_1" intLanes=":E4_2_0 :E4_4_0 :E4_4_1 :E4_6_0 :E4_6_1"/>
    <junction id=":E4_9_0" type="internal" x="0.31" y="8.92" incLanes=":E4_3_0 E5E4_0 E5E4_1" intLanes=":E4_4_0 :E4_4_1 :E4_6_0 :E4_6_1"/>
    <junction id=":E5_8_0" type="internal" x="4.92" y="0.21" incLanes=":E5_5_0 E6E5_0 E6E5_1" intLanes=":E5_0_0 :E5_0_1 :E5_2_0 :E5_2_1 :E5_6_0"/>
    <junction id=":E5_9_0" type="internal" x="4.93" y="0.40" incLanes=":E5_7_0 E6E5_0 E6E5_1" intLanes=":E5_0_0 :E5_0_1 :E5_2_0 :E5_2_1"/>
    <junction id=":E6_8_0" type="internal" x="14.77" y="0.03" incLanes=":E6_3_0 E1E6_0 E1E6_1" intLanes=":E6_0_0 :E6_0_1 :E6_4_0 :E6_6_0 :E6_6_1"/>
    <junction id=":E6_9_0" type="internal" x="14.62" y="0.14" incLanes=":E6_5_0 E1E6_0 E1E6_1" intLanes=":E6_0_0 :E6_0_1 :E6_6_0 :E6_6_1"/>

    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_4_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="0" toLane="0" via=":B2_5_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_6_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2B3" fromLane="1" toLane="1" via=":B2_7_0" dir="l" state="m"/>
    <connection from="B1B6" to="B6B5" fromLane="0" toLane="0" via=":B6_0_0" dir="r" state="M"/>
    <connection from="B1B6" to="B6C6" fromLane="0" toLane="0" via=":B6_1_0" dir="l" state="m"/>
    <connection from="B1B6" to="B6B5" fromLane="1" toLane="1" via=":B6_2_0" dir="r" state="m"/>
    <connection from="B1B6" to="B6C6" fromLane="1" toLane="1" via=":B6_3_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="0" toLane="0" via=":C1_12_0" dir="s" state="M"/>
    <connection from="B1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_13_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1D1" fromLane="1" toLane="1" via=":C1_14_0" dir="s" state="M"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_15_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1B6" fromLane="0" toLane="0" via=":B1_8_0" dir="r" state="m"/>
    <connection from="B2B1" to="B1C1" fromLane="0" toLane="0" via=":B1_9_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1B6" fromLane="1" toLane="1" via=":B1_10_0" dir="r" state="m"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_11_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="0" toLane="0" via=":B3_0_0" dir="r" state="M"/>
    <connection from="B2B3" to="B3B4" fromLane="0" toLane="0" via=":B3_1_0" dir="l" state="m"/>
    <connection from="B2B3" to="B3C3" fromLane="1" toLane="1" via=":B3_2_0" dir="r" state="m"/>
    <connection from="B2B3" to="B3B4" fromLane="1" toLane="1" via=":B3_3_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="0" toLane="0" via=":C2_12_0" dir="s" state="M"/>
    <connection from="B2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_13_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2D2" fromLane="1" toLane="1" via=":C2_14_0" dir="s" state="M"/>
    <connection from="B2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_15_0" dir="l" state="m"/>
    <connection from="B3B2" to="B2B1" fromLane="0" toLane="0" via=":B2_8_0" dir="r" state="M"/>
    <connection from="B3B2" to="B2C2" fromLane="0" toLane="0" via=":B2_9_0" dir="l" state="M"/>
    <connection from="B3B2" to="B2B1" fromLane="1" toLane="1" via=":B2_10_0" dir="r" state="m"/>
    <connection from="B3B2" to="B2C2" fromLane="1" toLane="1" via=":B2_11_0" dir="l" state="M"/>
    <connection from="B3B4" to="B4C4" fromLane="0" toLane="0" via=":B4_0_0" dir="r" state="m"/>
    <connection from="B3B4" to="B4B5" fromLane="0" toLane="0" via=":B4_1_0" dir="l" state="m"/>
    <connection from="B3B4" to="B4C4" fromLane="1" toLane="1" via=":B4_2_0" dir="r" state="m"/>
    <connection from="B3B4" to="B4B5" fromLane="1" toLane="1" via=":B4_3_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="0" toLane="0" via=":C3_6_0" dir="s" state="M"/>
    <connection from="B3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_7_0" dir="l" state="m"/>
    <connection from="B3C3" to="C3D3" fromLane="1" toLane="1" via=":C3_8_0" dir="s" state="M"/>
    <connection from="B3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_9_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3B2" fromLane="0" toLane="0" via=":B3_4_0" dir="r" state="m"/>
    <connection from="B4B3" to="B3C3" fromLane="0" toLane="0" via=":B3_5_0" dir="l" state="m"/>
    <connection from="B4B3" to="B3B2" fromLane="1" toLane="1" via=":B3_6_0" dir="r" state="m"/>
    <connection from="B4B3" to="B3C3" fromLane="1" toLane="1" via=":B3_7_0" dir="l" state="m"/>
    <connection from="B4B5" to="B5C5" fromLane="0" toLane="0" via=":B5_8_0" dir="r" state="M"/>
    <connection from="B4B5" to="B5B6" fromLane="0" toLane="0" via=":B5_9_0" dir="l" state="M"/>
    <connection from="B4B5" to="B5C5" fromLane="1" toLane="1" via=":B5_10_0" dir="r" state="m"/>
    <connection from="B4B5" to="B5B6" fromLane="1" toLane="1" via=":B5_11_0" dir="l" state="M"/>
    <connection from="B4C4" to="C4D4" fromLane="0" toLane="0" via=":C4_6_0" dir="s" state="M"/>
    <connection from="B4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_7_0" dir="l" state="m"/>
    <connection from="B4C4" to="C4D4" fromLane="1" toLane="1" via=":C4_8_0" dir="s" state="M"/>
    <connection from="B4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_9_0" dir="l" state="m"/>
    <connection from="B5B4" to="B4B3" fromLane="0" toLane="0" via=":B4_4_0" dir="r" state="M"/>
    <connection from="B5B4" to="B4C4" fromLane="0" toLane="0" via=":B4_5_0" dir="l" state="M"/>
    <connection from="B5B4" to="B4B3" fromLane="1" toLane="1" via=":B4_6_0" dir="r" state="m"/>
    <connection from="B5B4" to="B4C4" fromLane="1" toLane="1" via=":B4_7_0" dir="l" state="M"/>
    <connection from="B5B6" to="B6C6" fromLane="0" toLane="0" via=":B6_8_0" dir="r" state="M"/>
    <connection from="B5B6" to="B6B1" fromLane="0" toLane="0" via=":B6_9_0" dir="l" state="M"/>
    <connection from="B5B6" to="B6C6" fromLane="1" toLane="1" via=":B6_10_0" dir="r" state="m"/>
    <connection from="B5B6" to="B6B1" fromLane="1" toLane="1" via=":B6_11_0" dir="l" state="M"/>
    <connection from="B5C5" to="C5D5" fromLane="0" toLane="0" via=":C5_0_0" dir="s" state="M"/>
    <connection from="B5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_1_0" dir="l" state="m"/>
    <connection from="B5C5" to="C5D5" fromLane="1" toLane="1" via=":C5_2_0" dir="s" state="M"/>
    <connection from="B5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_3_0" dir="l" state="m"/>
    <connection from="B6B1" to="B1C1" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="M"/>
    <connection from="B6B1" to="B1B2" fromLane="0" toLane="0" via=":B1_5_0" dir="l" state="m"/>
    <connection from="B6B1" to="B1C1" fromLane="1" toLane="1" via=":B1_6_0" dir="r" state="m"/>
    <connection from="B6B1" to="B1B2" fromLane="1" toLane="1" via=":B1_7_0" dir="l" state="m"/>
    <connection from="B6B5" to="B5B4" fromLane="0" toLane="0" via=":B5_0_0" dir="r" state="M"/>
    <connection from="B6B5" to="B5C5" fromLane="0" toLane="0" via=":B5_1_0" dir="l" state="m"/>
    <connection from="B6B5" to="B5B4" fromLane="1" toLane="1" via=":B5_2_0" dir="r" state="m"/>
    <connection from="B6B5" to="B5C5" fromLane="1" toLane="1" via=":B5_3_0" dir="l" state="m"/>
    <connection from="B6C6" to="C6D6" fromLane="0" toLane="0" via=":C6_16_0" dir="s" state="M"/>
    <connection from="B6C6" to="C6C1" fromLane="0" toLane="0" via=":C6_17_0" dir="l" state="m"/>
    <connection from="B6C6" to="C6D6" fromLane="1" toLane="1" via=":C6_18_0" dir="s" state="M"/>
    <connection from="B6C6" to="C6C1" fromLane="1" toLane="1" via=":C6_19_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="C1B1" to="B1B6" fromLane="0" toLane="0" via=":B1_1_0" dir="l" state="M"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_2_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1B6" fromLane="1" toLane="1" via=":B1_3_0" dir="l" state="M"/>
    <connection from="C1C2" to="C2D2" fromLane="0" toLane="0" via=":C2_6_0" dir="r" state="m"/>
    <connection from="C1C2" to="C2C3" fromLane="0" toLane="0" via=":C2_7_0" dir="L" state="m"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_8_0" dir="l" state="m"/>
    <connection from="C1C2" to="C2D2" fromLane="1" toLane="1" via=":C2_9_0" dir="r" state="m"/>
    <connection from="C1C2" to="C2C3" fromLane="1" toLane="1" via=":C2_10_0" dir="L" state="m"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_11_0" dir="l" state="m"/>
    <connection from="C1C6" to="C6C5" fromLane="0" toLane="0" via=":C6_0_0" dir="R" state="m"/>
    <connection from="C1C6" to="C6D6" fromLane="0" toLane="0" via=":C6_1_0" dir="l" state="m"/>
    <connection from="C1C6" to="C6C5" fromLane="1" toLane="1" via=":C6_2_0" dir="R" state="m"/>
    <connection from="C1C6" to="C6D6" fromLane="1" toLane="1" via=":C6_3_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1E1" fromLane="0" toLane="0" via=":D1_12_0" dir="s" state="M"/>
    <connection from="C1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_13_0" dir="l" state="m"/>
    <connection from="C1D1" to="D1E1" fromLane="1" toLane="1" via=":D1_14_0" dir="s" state="M"/>
    <connection from="C1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_15_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="0" toLane="0" via=":B2_0_0" dir="r" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_1_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2B3" fromLane="1" toLane="1" via=":B2_2_0" dir="r" state="m"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_3_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1C6" fromLane="0" toLane="0" via=":C1_16_0" dir="R" state="m"/>
    <connection from="C2C1" to="C1D1" fromLane="0" toLane="0" via=":C1_17_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1C6" fromLane="1" toLane="1" via=":C1_18_0" dir="R" state="m"/>
    <connection from="C2C1" to="C1D1" fromLane="1" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="0" toLane="0" via=":C3_0_0" dir="r" state="m"/>
    <connection from="C2C3" to="C3C4" fromLane="0" toLane="0" via=":C3_1_0" dir="L" state="m"/>
    <connection from="C2C3" to="C3B3" fromLane="0" toLane="0" via=":C3_2_0" dir="l" state="m"/>
    <connection from="C2C3" to="C3D3" fromLane="1" toLane="1" via=":C3_3_0" dir="r" state="m"/>
    <connection from="C2C3" to="C3C4" fromLane="1" toLane="1" via=":C3_4_0" dir="L" state="m"/>
    <connection from="C2C3" to="C3B3" fromLane="1" toLane="1" via=":C3_5_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2E2" fromLane="0" toLane="0" via=":D2_12_0" dir="s" state="M"/>
    <connection from="C2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_13_0" dir="l" state="m"/>
    <connection from="C2D2" to="D2E2" fromLane="1" toLane="1" via=":D2_14_0" dir="s" state="M"/>
    <connection from="C2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_15_0" dir="l" state="m"/>
    <connection from="C3B3" to="B3B4" fromLane="0" toLane="0" via=":B3_8_0" dir="r" state="M"/>
    <connection from="C3B3" to="B3B2" fromLane="0" toLane="0" via=":B3_9_0" dir="l" state="M"/>
    <connection from="C3B3" to="B3B4" fromLane="1" toLane="1" via=":B3_10_0" dir="r" state="m"/>
    <connection from="C3B3" to="B3B2" fromLane="1" toLane="1" via=":B3_11_0" dir="l" state="M"/>
    <connection from="C3C2" to="C2C1" fromLane="0" toLane="0" via=":C2_16_0" dir="R" state="m"/>
    <connection from="C3C2" to="C2D2" fromLane="0" toLane="0" via=":C2_17_0" dir="l" state="m"/>
    <connection from="C3C2" to="C2C1" fromLane="1" toLane="1" via=":C2_18_0" dir="R" state="m"/>
    <connection from="C3C2" to="C2D2" fromLane="1" toLane="1" via=":C2_19_0" dir="l" state="m"/>
    <connection from="C3C4" to="C4D4" fromLane="0" toLane="0" via=":C4_0_0" dir="r" state="m"/>
    <connection from="C3C4" to="C4C5" fromLane="0" toLane="0" via=":C4_1_0" dir="L" state="m"/>
    <connection from="C3C4" to="C4B4" fromLane="0" toLane="0" via=":C4_2_0" dir="l" state="m"/>
    <connection from="C3C4" to="C4D4" fromLane="1" toLane="1" via=":C4_3_0" dir="r" state="m"/>
    <connection from="C3C4" to="C4C5" fromLane="1" toLane="1" via=":C4_4_0" dir="L" state="m"/>
    <connection from="C3C4" to="C4B4" fromLane="1" toLane="1" via=":C4_5_0" dir="l" state="m"/>
    <connection from="C3D3" to="D3E3" fromLane="0" toLane="0" via=":D3_6_0" dir="s" state="M"/>
    <connection from="C3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_7_0" dir="l" state="m"/>
    <connection from="C3D3" to="D3E3" fromLane="1" toLane="1" via=":D3_8_0" dir="s" state="M"/>
    <connection from="C3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_9_0" dir="l" state="m"/>
    <connection from="C4B4" to="B4B5" fromLane="0" toLane="0" via=":B4_8_0" dir="r" state="M"/>
    <connection from="C4B4" to="B4B3" fromLane="0" toLane="0" via=":B4_9_0" dir="l" state="m"/>
    <connection from="C4B4" to="B4B5" fromLane="1" toLane="1" via=":B4_10_0" dir="r" state="m"/>
    <connection from="C4B4" to="B4B3" fromLane="1" toLane="1" via=":B4_11_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3C2" fromLane="0" toLane="0" via=":C3_10_0" dir="R" state="m"/>
    <connection from="C4C3" to="C3D3" fromLane="0" toLane="0" via=":C3_11_0" dir="l" state="m"/>
    <connection from="C4C3" to="C3C2" fromLane="1" toLane="1" via=":C3_12_0" dir="R" state="m"/>
    <connection from="C4C3" to="C3D3" fromLane="1" toLane="1" via=":C3_13_0" dir="l" state="m"/>
    <connection from="C4C5" to="C5D5" fromLane="0" toLane="0" via=":C5_14_0" dir="r" state="m"/>
    <connection from="C4C5" to="C5C6" fromLane="0" toLane="0" via=":C5_15_0" dir="L" state="m"/>
    <connection from="C4C5" to="C5B5" fromLane="0" toLane="0" via=":C5_16_0" dir="l" state="m"/>
    <connection from="C4C5" to="C5D5" fromLane="1" toLane="1" via=":C5_17_0" dir="r" state="m"/>
    <connection from="C4C5" to="C5C6" fromLane="1" toLane="1" via=":C5_18_0" dir="L" state="m"/>
    <connection from="C4C5" to="C5B5" fromLane="1" toLane="1" via=":C5_19_0" dir="l" state="m"/>
    <connection from="C4D4" to="D4E4" fromLane="0" toLane="0" via=":D4_6_0" dir="s" state="M"/>
    <connection from="C4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_7_0" dir="l" state="m"/>
    <connection from="C4D4" to="D4E4" fromLane="1" toLane="1" via=":D4_8_0" dir="s" state="M"/>
    <connection from="C4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_9_0" dir="l" state="m"/>
    <connection from="C5B5" to="B5B6" fromLane="0" toLane="0" via=":B5_4_0" dir="r" state="m"/>
    <connection from="C5B5" to="B5B4" fromLane="0" toLane="0" via=":B5_5_0" dir="l" state="m"/>
    <connection from="C5B5" to="B5B6" fromLane="1" toLane="1" via=":B5_6_0" dir="r" state="m"/>
    <connection from="C5B5" to="B5B4" fromLane="1" toLane="1" via=":B5_7_0" dir="l" state="m"/>
    <connection from="C5C4" to="C4C3" fromLane="0" toLane="0" via=":C4_10_0" dir="R" state="m"/>
    <connection from="C5C4" to="C4D4" fromLane="0" toLane="0" via=":C4_11_0" dir="l" state="m"/>
    <connection from="C5C4" to="C4C3" fromLane="1" toLane="1" via=":C4_12_0" dir="R" state="m"/>
    <connection from="C5C4" to="C4D4" fromLane="1" toLane="1" via=":C4_13_0" dir="l" state="m"/>
    <connection from="C5C6" to="C6D6" fromLane="0" toLane="0" via=":C6_10_0" dir="r" state="m"/>
    <connection from="C5C6" to="C6C1" fromLane="0" toLane="0" via=":C6_11_0" dir="L" state="m"/>
    <connection from="C5C6" to="C6B6" fromLane="0" toLane="0" via=":C6_12_0" dir="l" state="m"/>
    <connection from="C5C6" to="C6D6" fromLane="1" toLane="1" via=":C6_13_0" dir="r" state="m"/>
    <connection from="C5C6" to="C6C1" fromLane="1" toLane="1" via=":C6_14_0" dir="L" state="m"/>
    <connection from="C5C6" to="C6B6" fromLane="1" toLane="1" via=":C6_15_0" dir="l" state="m"/>
    <connection from="C5D5" to="D5E5" fromLane="0" toLane="0" via=":D5_0_0" dir="s" state="M"/>
    <connection from="C5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_1_0" dir="l" state="m"/>
    <connection from="C5D5" to="D5E5" fromLane="1" toLane="1" via=":D5_2_0" dir="s" state="M"/>
    <connection from="C5D5" to="D5D6" fromLane="1" toLane="1" via=":D5_3_0" dir="l" state="m"/>
    <connection from="C6B6" to="B6B1" fromLane="0" toLane="0" via=":B6_4_0" dir="r" state="m"/>
    <connection from="C6B6" to="B6B5" fromLane="0" toLane="0" via=":B6_5_0" dir="l" state="m"/>
    <connection from="C6B6" to="B6B1" fromLane="1" toLane="1" via=":B6_6_0" dir="r" state="m"/>
    <connection from="C6B6" to="B6B5" fromLane="1" toLane="1" via=":B6_7_0" dir="l" state="m"/>
    <connection from="C6C1" to="C1D1" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="m"/>
    <connection from="C6C1" to="C1C2" fromLane="0" toLane="0" via=":C1_7_0" dir="L" state="m"/>
    <connection from="C6C1" to="C1B1" fromLane="0" toLane="0" via=":C1_8_0" dir="l" state="m"/>
    <connection from="C6C1" to="C1D1" fromLane="1" toLane="1" via=":C1_9_0" dir="r" state="m"/>
    <connection from="C6C1" to="C1C2" fromLane="1" toLane="1" via=":C1_10_0" dir="L" state="m"/>
    <connection from="C6C1" to="C1B1" fromLane="1" toLane="1" via=":C1_11_0" dir="l" state="m"/>
    <connection from="C6C5" to="C5C4" fromLane="0" toLane="0" via=":C5_4_0" dir="R" state="m"/>
    <connection from="C6C5" to="C5D5" fromLane="0" toLane="0" via=":C5_5_0" dir="l" state="m"/>
    <connection from="C6C5" to="C5C4" fromLane="1" toLane="1" via=":C5_6_0" dir="R" state="m"/>
    <connection from="C6C5" to="C5D5" fromLane="1" toLane="1" via=":C5_7_0" dir="l" state="m"/>
    <connection from="C6D6" to="D6E6" fromLane="0" toLane="0" via=":D6_16_0" dir="s" state="M"/>
    <connection from="C6D6" to="D6D1" fromLane="0" toLane="0" via=":D6_17_0" dir="l" state="m"/>
    <connection from="C6D6" to="D6E6" fromLane="1" toLane="1" via=":D6_18_0" dir="s" state="M"/>
    <connection from="C6D6" to="D6D1" fromLane="1" toLane="1" via=":D6_19_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="D1C1" to="C1B1" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="D1C1" to="C1C6" fromLane="0" toLane="0" via=":C1_2_0" dir="l" state="m"/>
    <connection from="D1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_3_0" dir="r" state="m"/>
    <connection from="D1C1" to="C1B1" fromLane="1" toLane="1" via=":C1_4_0" dir="s" state="M"/>
    <connection from="D1C1" to="C1C6" fromLane="1" toLane="1" via=":C1_5_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2E2" fromLane="0" toLane="0" via=":D2_6_0" dir="r" state="m"/>
    <connection from="D1D2" to="D2D3" fromLane="0" toLane="0" via=":D2_7_0" dir="L" state="m"/>
    <connection from="D1D2" to="D2C2" fromLane="0" toLane="0" via=":D2_8_0" dir="l" state="m"/>
    <connection from="D1D2" to="D2E2" fromLane="1" toLane="1" via=":D2_9_0" dir="r" state="m"/>
    <connection from="D1D2" to="D2D3" fromLane="1" toLane="1" via=":D2_10_0" dir="L" state="m"/>
    <connection from="D1D2" to="D2C2" fromLane="1" toLane="1" via=":D2_11_0" dir="l" state="m"/>
    <connection from="D1D6" to="D6D5" fromLane="0" toLane="0" via=":D6_0_0" dir="R" state="m"/>
    <connection from="D1D6" to="D6E6" fromLane="0" toLane="0" via=":D6_1_0" dir="l" state="m"/>
    <connection from="D1D6" to="D6D5" fromLane="1" toLane="1" via=":D6_2_0" dir="R" state="m"/>
    <connection from="D1D6" to="D6E6" fromLane="1" toLane="1" via=":D6_3_0" dir="l" state="m"/>
    <connection from="D1E1" to="E1E2" fromLane="0" toLane="0" via=":E1_4_0" dir="l" state="m"/>
    <connection from="D1E1" to="E1E2" fromLane="1" toLane="1" via=":E1_4_1" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="0" toLane="0" via=":C2_0_0" dir="r" state="M"/>
    <connection from="D2C2" to="C2B2" fromLane="0" toLane="0" via=":C2_1_0" dir="s" state="M"/>
    <connection from="D2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_2_0" dir="l" state="m"/>
    <connection from="D2C2" to="C2C3" fromLane="1" toLane="1" via=":C2_3_0" dir="r" state="m"/>
    <connection from="D2C2" to="C2B2" fromLane="1" toLane="1" via=":C2_4_0" dir="s" state="M"/>
    <connection from="D2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_5_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1D6" fromLane="0" toLane="0" via=":D1_16_0" dir="R" state="m"/>
    <connection from="D2D1" to="D1E1" fromLane="0" toLane="0" via=":D1_17_0" dir="l" state="m"/>
    <connection from="D2D1" to="D1D6" fromLane="1" toLane="1" via=":D1_18_0" dir="R" state="m"/>
    <connection from="D2D1" to="D1E1" fromLane="1" toLane="1" via=":D1_19_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3E3" fromLane="0" toLane="0" via=":D3_0_0" dir="r" state="m"/>
    <connection from="D2D3" to="D3D4" fromLane="0" toLane="0" via=":D3_1_0" dir="L" state="m"/>
    <connection from="D2D3" to="D3C3" fromLane="0" toLane="0" via=":D3_2_0" dir="l" state="m"/>
    <connection from="D2D3" to="D3E3" fromLane="1" toLane="1" via=":D3_3_0" dir="r" state="m"/>
    <connection from="D2D3" to="D3D4" fromLane="1" toLane="1" via=":D3_4_0" dir="L" state="m"/>
    <connection from="D2D3" to="D3C3" fromLane="1" toLane="1" via=":D3_5_0" dir="l" state="m"/>
    <connection from="D2E2" to="E2E3" fromLane="0" toLane="0" via=":E2_4_0" dir="l" state="m"/>
    <connection from="D2E2" to="E2E3" fromLane="1" toLane="1" via=":E2_4_1" dir="l" state="m"/>
    <connection from="D3C3" to="C3C4" fromLane="0" toLane="0" via=":C3_14_0" dir="r" state="M"/>
    <connection from="D3C3" to="C3B3" fromLane="0" toLane="0" via=":C3_15_0" dir="s" state="M"/>
    <connection from="D3C3" to="C3C2" fromLane="0" toLane="0" via=":C3_16_0" dir="l" state="m"/>
    <connection from="D3C3" to="C3C4" fromLane="1" toLane="1" via=":C3_17_0" dir="r" state="m"/>
    <connection from="D3C3" to="C3B3" fromLane="1" toLane="1" via=":C3_18_0" dir="s" state="M"/>
    <connection from="D3C3" to="C3C2" fromLane="1" toLane="1" via=":C3_19_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2D1" fromLane="0" toLane="0" via=":D2_16_0" dir="R" state="m"/>
    <connection from="D3D2" to="D2E2" fromLane="0" toLane="0" via=":D2_17_0" dir="l" state="m"/>
    <connection from="D3D2" to="D2D1" fromLane="1" toLane="1" via=":D2_18_0" dir="R" state="m"/>
    <connection from="D3D2" to="D2E2" fromLane="1" toLane="1" via=":D2_19_0" dir="l" state="m"/>
    <connection from="D3D4" to="D4E4" fromLane="0" toLane="0" via=":D4_0_0" dir="r" state="m"/>
    <connection from="D3D4" to="D4D5" fromLane="0" toLane="0" via=":D4_1_0" dir="L" state="m"/>
    <connection from="D3D4" to="D4C4" fromLane="0" toLane="0" via=":D4_2_0" dir="l" state="m"/>
    <connection from="D3D4" to="D4E4" fromLane="1" toLane="1" via=":D4_3_0" dir="r" state="m"/>
    <connection from="D3D4" to="D4D5" fromLane="1" toLane="1" via=":D4_4_0" dir="L" state="m"/>
    <connection from="D3D4" to="D4C4" fromLane="1" toLane="1" via=":D4_5_0" dir="l" state="m"/>
    <connection from="D3E3" to="E3E4" fromLane="0" toLane="0" via=":E3_4_0" dir="l" state="m"/>
    <connection from="D3E3" to="E3E4" fromLane="1" toLane="1" via=":E3_4_1" dir="l" state="m"/>
    <connection from="D4C4" to="C4C5" fromLane="0" toLane="0" via=":C4_14_0" dir="r" state="M"/>
    <connection from="D4C4" to="C4B4" fromLane="0" toLane="0" via=":C4_15_0" dir="s" state="M"/>
    <connection from="D4C4" to="C4C3" fromLane="0" toLane="0" via=":C4_16_0" dir="l" state="m"/>
    <connection from="D4C4" to="C4C5" fromLane="1" toLane="1" via=":C4_17_0" dir="r" state="m"/>
    <connection from="D4C4" to="C4B4" fromLane="1" toLane="1" via=":C4_18_0" dir="s" state="M"/>
    <connection from="D4C4" to="C4C3" fromLane="1" toLane="1" via=":C4_19_0" dir="l" state="m"/>
    <connection from="D4D3" to="D3D2" fromLane="0" toLane="0" via=":D3_10_0" dir="R" state="m"/>
    <connection from="D4D3" to="D3E3" fromLane="0" toLane="0" via=":D3_11_0" dir="l" state="m"/>
    <connection from="D4D3" to="D3D2" fromLane="1" toLane="1" via=":D3_12_0" dir="R" state="m"/>
    <connection from="D4D3" to="D3E3" fromLane="1" toLane="1" via=":D3_13_0" dir="l" state="m"/>
    <connection from="D4D5" to="D5E5" fromLane="0" toLane="0" via=":D5_14_0" dir="r" state="m"/>
    <connection from="D4D5" to="D5D6" fromLane="0" toLane="0" via=":D5_15_0" dir="L" state="m"/>
    <connection from="D4D5" to="D5C5" fromLane="0" toLane="0" via=":D5_16_0" dir="l" state="m"/>
    <connection from="D4D5" to="D5E5" fromLane="1" toLane="1" via=":D5_17_0" dir="r" state="m"/>
    <connection from="D4D5" to="D5D6" fromLane="1" toLane="1" via=":D5_18_0" dir="L" state="m"/>
    <connection from="D4D5" to="D5C5" fromLane="1" toLane="1" via=":D5_19_0" dir="l" state="m"/>
    <connection from="D4E4" to="E4E5" fromLane="0" toLane="0" via=":E4_4_0" dir="l" state="m"/>
    <connection from="D4E4" to="E4E5" fromLane="1" toLane="1" via=":E4_4_1" dir="l" state="m"/>
    <connection from="D5C5" to="C5C6" fromLane="0" toLane="0" via=":C5_8_0" dir="r" state="M"/>
    <connection from="D5C5" to="C5B5" fromLane="0" toLane="0" via=":C5_9_0" dir="s" state="M"/>
    <connection from="D5C5" to="C5C4" fromLane="0" toLane="0" via=":C5_10_0" dir="l" state="m"/>
    <connection from="D5C5" to="C5C6" fromLane="1" toLane="1" via=":C5_11_0" dir="r" state="m"/>
    <connection from="D5C5" to="C5B5" fromLane="1" toLane="1" via=":C5_12_0" dir="s" state="M"/>
    <connection from="D5C5" to="C5C4" fromLane="1" toLane="1" via=":C5_13_0" dir="l" state="m"/>
    <connection from="D5D4" to="D4D3" fromLane="0" toLane="0" via=":D4_10_0" dir="R" state="m"/>
    <connection from="D5D4" to="D4E4" fromLane="0" toLane="0" via=":D4_11_0" dir="l" state="m"/>
    <connection from="D5D4" to="D4D3" fromLane="1" toLane="1" via=":D4_12_0" dir="R" state="m"/>
    <connection from="D5D4" to="D4E4" fromLane="1" toLane="1" via=":D4_13_0" dir="l" state="m"/>
    <connection from="D5D6" to="D6E6" fromLane="0" toLane="0" via=":D6_10_0" dir="r" state="m"/>
    <connection from="D5D6" to="D6D1" fromLane="0" toLane="0" via=":D6_11_0" dir="L" state="m"/>
    <connection from="D5D6" to="D6C6" fromLane="0" toLane="0" via=":D6_12_0" dir="l" state="m"/>
    <connection from="D5D6" to="D6E6" fromLane="1" toLane="1" via=":D6_13_0" dir="r" state="m"/>
    <connection from="D5D6" to="D6D1" fromLane="1" toLane="1" via=":D6_14_0" dir="L" state="m"/>
    <connection from="D5D6" to="D6C6" fromLane="1" toLane="1" via=":D6_15_0" dir="l" state="m"/>
    <connection from="D5E5" to="E5E6" fromLane="0" toLane="0" via=":E5_0_0" dir="l" state="m"/>
    <connection from="D5E5" to="E5E6" fromLane="1" toLane="1" via=":E5_0_1" dir="l" state="m"/>
    <connection from="D6C6" to="C6C1" fromLane="0" toLane="0" via=":C6_4_0" dir="r" state="M"/>
    <connection from="D6C6" to="C6B6" fromLane="0" toLane="0" via=":C6_5_0" dir="s" state="M"/>
    <connection from="D6C6" to="C6C5" fromLane="0" toLane="0" via=":C6_6_0" dir="l" state="m"/>
    <connection from="D6C6" to="C6C1" fromLane="1" toLane="1" via=":C6_7_0" dir="r" state="m"/>
    <connection from="D6C6" to="C6B6" fromLane="1" toLane="1" via=":C6_8_0" dir="s" state="M"/>
    <connection from="D6C6" to="C6C5" fromLane="1" toLane="1" via=":C6_9_0" dir="l" state="m"/>
    <connection from="D6D1" to="D1E1" fromLane="0" toLane="0" via=":D1_6_0" dir="r" state="m"/>
    <connection from="D6D1" to="D1D2" fromLane="0" toLane="0" via=":D1_7_0" dir="L" state="m"/>
    <connection from="D6D1" to="D1C1" fromLane="0" toLane="0" via=":D1_8_0" dir="l" state="m"/>
    <connection from="D6D1" to="D1E1" fromLane="1" toLane="1" via=":D1_9_0" dir="r" state="m"/>
    <connection from="D6D1" to="D1D2" fromLane="1" toLane="1" via=":D1_10_0" dir="L" state="m"/>
    <connection from="D6D1" to="D1C1" fromLane="1" toLane="1" via=":D1_11_0" dir="l" state="m"/>
    <connection from="D6D5" to="D5D4" fromLane="0" toLane="0" via=":D5_4_0" dir="R" state="m"/>
    <connection from="D6D5" to="D5E5" fromLane="0" toLane="0" via=":D5_5_0" dir="l" state="m"/>
    <connection from="D6D5" to="D5D4" fromLane="1" toLane="1" via=":D5_6_0" dir="R" state="m"/>
    <connection from="D6D5" to="D5E5" fromLane="1" toLane="1" via=":D5_7_0" dir="l" state="m"/>
    <connection from="D6E6" to="E6E1" fromLane="0" toLane="0" via=":E6_6_0" dir="l" state="m"/>
    <connection from="D6E6" to="E6E1" fromLane="1" toLane="1" via=":E6_6_1" dir="l" state="m"/>
    <connection from="E1D1" to="D1D2" fromLane="0" toLane="0" via=":D1_0_0" dir="r" state="M"/>
    <connection from="E1D1" to="D1C1" fromLane="0" toLane="0" via=":D1_1_0" dir="s" state="M"/>
    <connection from="E1D1" to="D1D6" fromLane="0" toLane="0" via=":D1_2_0" dir="l" state="m"/>
    <connection from="E1D1" to="D1D2" fromLane="1" toLane="1" via=":D1_3_0" dir="r" state="m"/>
    <connection from="E1D1" to="D1C1" fromLane="1" toLane="1" via=":D1_4_0" dir="s" state="M"/>
    <connection from="E1D1" to="D1D6" fromLane="1" toLane="1" via=":D1_5_0" dir="l" state="m"/>
    <connection from="E1E2" to="E2E3" fromLane="0" toLane="0" via=":E2_0_0" dir="L" state="M"/>
    <connection from="E1E2" to="E2D2" fromLane="0" toLane="0" via=":E2_1_0" dir="l" state="m"/>
    <connection from="E1E2" to="E2E3" fromLane="1" toLane="1" via=":E2_2_0" dir="L" state="M"/>
    <connection from="E1E2" to="E2D2" fromLane="1" toLane="1" via=":E2_3_0" dir="l" state="m"/>
    <connection from="E1E6" to="E6E5" fromLane="0" toLane="0" via=":E6_0_0" dir="R" state="M"/>
    <connection from="E1E6" to="E6E5" fromLane="1" toLane="1" via=":E6_0_1" dir="R" state="M"/>
    <connection from="E2D2" to="D2D3" fromLane="0" toLane="0" via=":D2_0_0" dir="r" state="M"/>
    <connection from="E2D2" to="D2C2" fromLane="0" toLane="0" via=":D2_1_0" dir="s" state="M"/>
    <connection from="E2D2" to="D2D1" fromLane="0" toLane="0" via=":D2_2_0" dir="l" state="m"/>
    <connection from="E2D2" to="D2D3" fromLane="1" toLane="1" via=":D2_3_0" dir="r" state="m"/>
    <connection from="E2D2" to="D2C2" fromLane="1" toLane="1" via=":D2_4_0" dir="s" state="M"/>
    <connection from="E2D2" to="D2D1" fromLane="1" toLane="1" via=":D2_5_0" dir="l" state="m"/>
    <connection from="E2E1" to="E1E6" fromLane="0" toLane="0" via=":E1_6_0" dir="R" state="M"/>
    <connection from="E2E1" to="E1E6" fromLane="1" toLane="1" via=":E1_6_1" dir="R" state="M"/>
    <connection from="E2E3" to="E3E4" fromLane="0" toLane="0" via=":E3_0_0" dir="L" state="M"/>
    <connection from="E2E3" to="E3D3" fromLane="0" toLane="0" via=":E3_1_0" dir="l" state="m"/>
    <connection from="E2E3" to="E3E4" fromLane="1" toLane="1" via=":E3_2_0" dir="L" state="M"/>
    <connection from="E2E3" to="E3D3" fromLane="1" toLane="1" via=":E3_3_0" dir="l" state="m"/>
    <connection from="E3D3" to="D3D4" fromLane="0" toLane="0" via=":D3_14_0" dir="r" state="M"/>
    <connection from="E3D3" to="D3C3" fromLane="0" toLane="0" via=":D3_15_0" dir="s" state="M"/>
    <connection from="E3D3" to="D3D2" fromLane="0" toLane="0" via=":D3_16_0" dir="l" state="m"/>
    <connection from="E3D3" to="D3D4" fromLane="1" toLane="1" via=":D3_17_0" dir="r" state="m"/>
    <connection from="E3D3" to="D3C3" fromLane="1" toLane="1" via=":D3_18_0" dir="s" state="M"/>
    <connection from="E3D3" to="D3D2" fromLane="1" toLane="1" via=":D3_19_0" dir="l" state="m"/>
    <connection from="E3E2" to="E2E1" fromLane="0" toLane="0" via=":E2_6_0" dir="R" state="M"/>
    <connection from="E3E2" to="E2E1" fromLane="1" toLane="1" via=":E2_6_1" dir="R" state="M"/>
    <connection from="E3E4" to="E4E5" fromLane="0" toLane="0" via=":E4_0_0" dir="L" state="M"/>
    <connection from="E3E4" to="E4D4" fromLane="0" toLane="0" via=":E4_1_0" dir="l" state="m"/>
    <connection from="E3E4" to="E4E5" fromLane="1" toLane="1" via=":E4_2_0" dir="L" state="M"/>
    <connection from="E3E4" to="E4D4" fromLane="1" toLane="1" via=":E4_3_0" dir="l" state="m"/>
    <connection from="E4D4" to="D4D5" fromLane="0" toLane="0" via=":D4_14_0" dir="r" state="M"/>
    <connection from="E4D4" to="D4C4" fromLane="0" toLane="0" via=":D4_15_0" dir="s" state="M"/>
    <connection from="E4D4" to="D4D3" fromLane="0" toLane="0" via=":D4_16_0" dir="l" state="m"/>
    <connection from="E4D4" to="D4D5" fromLane="1" toLane="1" via=":D4_17_0" dir="r" state="m"/>
    <connection from="E4D4" to="D4C4" fromLane="1" toLane="1" via=":D4_18_0" dir="s" state="M"/>
    <connection from="E4D4" to="D4D3" fromLane="1" toLane="1" via=":D4_19_0" dir="l" state="m"/>
    <connection from="E4E3" to="E3E2" fromLane="0" toLane="0" via=":E3_6_0" dir="R" state="M"/>
    <connection from="E4E3" to="E3E2" fromLane="1" toLane="1" via=":E3_6_1" dir="R" state="M"/>
    <connection from="E4E5" to="E5E6" fromLane="0" toLane="0" via=":E5_4_0" dir="L" state="M"/>
    <connection from="E4E5" to="E5D5" fromLane="0" toLane="0" via=":E5_5_0" dir="l" state="m"/>
    <connection from="E4E5" to="E5E6" fromLane="1" toLane="1" via=":E5_6_0" dir="L" state="M"/>
    <connection from="E4E5" to="E5D5" fromLane="1" toLane="1" via=":E5_7_0" dir="l" state="m"/>
    <connection from="E5D5" to="D5D6" fromLane="0" toLane="0" via=":D5_8_0" dir="r" state="M"/>
    <connection from="E5D5" to="D5C5" fromLane="0" toLane="0" via=":D5_9_0" dir="s" state="M"/>
    <connection from="E5D5" to="D5D4" fromLane="0" toLane="0" via=":D5_10_0" dir="l" state="m"/>
    <connection from="E5D5" to="D5D6" fromLane="1" toLane="1" via=":D5_11_0" dir="r" state="m"/>
    <connection from="E5D5" to="D5C5" fromLane="1" toLane="1" via=":D5_12_0" dir="s" state="M"/>
    <connection from="E5D5" to="D5D4" fromLane="1" toLane="1" via=":D5_13_0" dir="l" state="m"/>
    <connection from="E5E4" to="E4E3" fromLane="0" toLane="0" via=":E4_6_0" dir="R" state="M"/>
    <connection from="E5E4" to="E4E3" fromLane="1" toLane="1" via=":E4_6_1" dir="R" state="M"/>
    <connection from="E5E6" to="E6E1" fromLane="0" toLane="0" via=":E6_2_0" dir="L" state="M"/>
    <connection from="E5E6" to="E6D6" fromLane="0" toLane="0" via=":E6_3_0" dir="l" state="m"/>
    <connection from="E5E6" to="E6E1" fromLane="1" toLane="1" via=":E6_4_0" dir="L" state="M"/>
    <connection from="E5E6" to="E6D6" fromLane="1" toLane="1" via=":E6_5_0" dir="l" state="m"/>
    <connection from="E6D6" to="D6D1" fromLane="0" toLane="0" via=":D6_4_0" dir="r" state="M"/>
    <connection from="E6D6" to="D6C6" fromLane="0" toLane="0" via=":D6_5_0" dir="s" state="M"/>
    <connection from="E6D6" to="D6D5" fromLane="0" toLane="0" via=":D6_6_0" dir="l" state="m"/>
    <connection from="E6D6" to="D6D1" fromLane="1" toLane="1" via=":D6_7_0" dir="r" state="m"/>
    <connection from="E6D6" to="D6C6" fromLane="1" toLane="1" via=":D6_8_0" dir="s" state="M"/>
    <connection from="E6D6" to="D6D5" fromLane="1" toLane="1" via=":D6_9_0" dir="l" state="m"/>
    <connection from="E6E1" to="E1E2" fromLane="0" toLane="0" via=":E1_0_0" dir="L" state="M"/>
    <connection from="E6E1" to="E1D1" fromLane="0" toLane="0" via=":E1_1_0" dir="l" state="m"/>
    <connection from="E6E1" to="E1E2" fromLane="1" toLane="1" via=":E1_2_0" dir="L" state="M"/>
    <connection from="E6E1" to="E1D1" fromLane="1" toLane="1" via=":E1_3_0" dir="l" state="m"/>
    <connection from="E6E5" to="E5E4" fromLane="0" toLane="0" via=":E5_2_0" dir="R" state="M"/>
    <connection from="E6E5" to="E5E4" fromLane="1" toLane="1" via=":E5_2_1" dir="R" state="M"/>

    <connection from=":B1_0" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_2" to="B1B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_3" to="B1B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1B2" fromLane="0" toLane="0" via=":B1_12_0" dir="l" state="m"/>
    <connection from=":B1_12" to="B1B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_6" to="B1C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_7" to="B1B2" fromLane="0" toLane="1" via=":B1_13_0" dir="l" state="m"/>
    <connection from=":B1_13" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B1_10" to="B1B6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_11" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_1" to="B2B1" fromLane="0" toLane="0" via=":B2_12_0" dir="l" state="m"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_2" to="B2B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_3" to="B2B1" fromLane="0" toLane="1" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_4" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_5" to="B2B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_7" to="B2B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_9" to="B2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B2_10" to="B2B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_11" to="B2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_0" to="B3C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_1" to="B3B4" fromLane="0" toLane="0" via=":B3_12_0" dir="l" state="m"/>
    <connection from=":B3_12" to="B3B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_2" to="B3C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_3" to="B3B4" fromLane="0" toLane="1" via=":B3_13_0" dir="l" state="m"/>
    <connection from=":B3_13" to="B3B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_4" to="B3B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_5" to="B3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_6" to="B3B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_7" to="B3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B3_8" to="B3B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B3_9" to="B3B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B3_10" to="B3B4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B3_11" to="B3B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_0" to="B4C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_1" to="B4B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_2" to="B4C4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B4_3" to="B4B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_4" to="B4B3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_5" to="B4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_6" to="B4B3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B4_7" to="B4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B4_8" to="B4B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B4_9" to="B4B3" fromLane="0" toLane="0" via=":B4_12_0" dir="l" state="m"/>
    <connection from=":B4_12" to="B4B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B4_10" to="B4B5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B4_11" to="B4B3" fromLane="0" toLane="1" via=":B4_13_0" dir="l" state="m"/>
    <connection from=":B4_13" to="B4B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_0" to="B5B4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_1" to="B5C5" fromLane="0" toLane="0" via=":B5_12_0" dir="l" state="m"/>
    <connection from=":B5_12" to="B5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_2" to="B5B4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B5_3" to="B5C5" fromLane="0" toLane="1" via=":B5_13_0" dir="l" state="m"/>
    <connection from=":B5_13" to="B5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_4" to="B5B6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_5" to="B5B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_6" to="B5B6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B5_7" to="B5B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B5_8" to="B5C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B5_9" to="B5B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B5_10" to="B5C5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B5_11" to="B5B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_0" to="B6B5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_1" to="B6C6" fromLane="0" toLane="0" via=":B6_12_0" dir="l" state="m"/>
    <connection from=":B6_12" to="B6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_2" to="B6B5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B6_3" to="B6C6" fromLane="0" toLane="1" via=":B6_13_0" dir="l" state="m"/>
    <connection from=":B6_13" to="B6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_4" to="B6B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_5" to="B6B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_6" to="B6B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B6_7" to="B6B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B6_8" to="B6C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B6_9" to="B6B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":B6_10" to="B6C6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B6_11" to="B6B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_2" to="C1C6" fromLane="0" toLane="0" via=":C1_20_0" dir="l" state="m"/>
    <connection from=":C1_20" to="C1C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="1" via=":C1_21_0" dir="r" state="m"/>
    <connection from=":C1_21" to="C1C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_4" to="C1B1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1C6" fromLane="0" toLane="1" via=":C1_22_0" dir="l" state="m"/>
    <connection from=":C1_22" to="C1C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_6" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_9" to="C1D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_10" to="C1C2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1C2" fromLane="0" toLane="0" via=":C1_23_0" dir="l" state="m"/>
    <connection from=":C1_23" to="C1C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_14" to="C1D1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1C2" fromLane="0" toLane="1" via=":C1_24_0" dir="l" state="m"/>
    <connection from=":C1_24" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_16" to="C1C6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C1_17" to="C1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C1_18" to="C1C6" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C1_19" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2C3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_1" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="0" via=":C2_20_0" dir="l" state="m"/>
    <connection from=":C2_20" to="C2C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_3" to="C2C3" fromLane="0" toLane="1" via=":C2_21_0" dir="r" state="m"/>
    <connection from=":C2_21" to="C2C3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_4" to="C2B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_5" to="C2C1" fromLane="0" toLane="1" via=":C2_22_0" dir="l" state="m"/>
    <connection from=":C2_22" to="C2C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_6" to="C2D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_7" to="C2C3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C2_8" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_9" to="C2D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_10" to="C2C3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C2_11" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_12" to="C2D2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_13" to="C2C3" fromLane="0" toLane="0" via=":C2_23_0" dir="l" state="m"/>
    <connection from=":C2_23" to="C2C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_14" to="C2D2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C2_15" to="C2C3" fromLane="0" toLane="1" via=":C2_24_0" dir="l" state="m"/>
    <connection from=":C2_24" to="C2C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_16" to="C2C1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C2_17" to="C2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_18" to="C2C1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C2_19" to="C2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_0" to="C3D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_1" to="C3C4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C3_2" to="C3B3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_3" to="C3D3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_4" to="C3C4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C3_5" to="C3B3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_6" to="C3D3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_7" to="C3C4" fromLane="0" toLane="0" via=":C3_20_0" dir="l" state="m"/>
    <connection from=":C3_20" to="C3C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_8" to="C3D3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_9" to="C3C4" fromLane="0" toLane="1" via=":C3_21_0" dir="l" state="m"/>
    <connection from=":C3_21" to="C3C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_10" to="C3C2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C3_11" to="C3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_12" to="C3C2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C3_13" to="C3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C3_14" to="C3C4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C3_15" to="C3B3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C3_16" to="C3C2" fromLane="0" toLane="0" via=":C3_22_0" dir="l" state="m"/>
    <connection from=":C3_22" to="C3C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C3_17" to="C3C4" fromLane="0" toLane="1" via=":C3_23_0" dir="r" state="m"/>
    <connection from=":C3_23" to="C3C4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C3_18" to="C3B3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C3_19" to="C3C2" fromLane="0" toLane="1" via=":C3_24_0" dir="l" state="m"/>
    <connection from=":C3_24" to="C3C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_0" to="C4D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_1" to="C4C5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C4_2" to="C4B4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_3" to="C4D4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C4_4" to="C4C5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C4_5" to="C4B4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_6" to="C4D4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_7" to="C4C5" fromLane="0" toLane="0" via=":C4_20_0" dir="l" state="m"/>
    <connection from=":C4_20" to="C4C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_8" to="C4D4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_9" to="C4C5" fromLane="0" toLane="1" via=":C4_21_0" dir="l" state="m"/>
    <connection from=":C4_21" to="C4C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_10" to="C4C3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C4_11" to="C4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_12" to="C4C3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C4_13" to="C4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C4_14" to="C4C5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C4_15" to="C4B4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C4_16" to="C4C3" fromLane="0" toLane="0" via=":C4_22_0" dir="l" state="m"/>
    <connection from=":C4_22" to="C4C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C4_17" to="C4C5" fromLane="0" toLane="1" via=":C4_23_0" dir="r" state="m"/>
    <connection from=":C4_23" to="C4C5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C4_18" to="C4B4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C4_19" to="C4C3" fromLane="0" toLane="1" via=":C4_24_0" dir="l" state="m"/>
    <connection from=":C4_24" to="C4C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_0" to="C5D5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_1" to="C5C6" fromLane="0" toLane="0" via=":C5_20_0" dir="l" state="m"/>
    <connection from=":C5_20" to="C5C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_2" to="C5D5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C5_3" to="C5C6" fromLane="0" toLane="1" via=":C5_21_0" dir="l" state="m"/>
    <connection from=":C5_21" to="C5C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_4" to="C5C4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C5_5" to="C5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_6" to="C5C4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C5_7" to="C5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_8" to="C5C6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_9" to="C5B5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C5_10" to="C5C4" fromLane="0" toLane="0" via=":C5_22_0" dir="l" state="m"/>
    <connection from=":C5_22" to="C5C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_11" to="C5C6" fromLane="0" toLane="1" via=":C5_23_0" dir="r" state="m"/>
    <connection from=":C5_23" to="C5C6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C5_12" to="C5B5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C5_13" to="C5C4" fromLane="0" toLane="1" via=":C5_24_0" dir="l" state="m"/>
    <connection from=":C5_24" to="C5C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C5_14" to="C5D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C5_15" to="C5C6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C5_16" to="C5B5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C5_17" to="C5D5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C5_18" to="C5C6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C5_19" to="C5B5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_0" to="C6C5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":C6_1" to="C6D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_2" to="C6C5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":C6_3" to="C6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_4" to="C6C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_5" to="C6B6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_6" to="C6C5" fromLane="0" toLane="0" via=":C6_20_0" dir="l" state="m"/>
    <connection from=":C6_20" to="C6C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_7" to="C6C1" fromLane="0" toLane="1" via=":C6_21_0" dir="r" state="m"/>
    <connection from=":C6_21" to="C6C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C6_8" to="C6B6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C6_9" to="C6C5" fromLane="0" toLane="1" via=":C6_22_0" dir="l" state="m"/>
    <connection from=":C6_22" to="C6C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_10" to="C6D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C6_11" to="C6C1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":C6_12" to="C6B6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_13" to="C6D6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C6_14" to="C6C1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":C6_15" to="C6B6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C6_16" to="C6D6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C6_17" to="C6C1" fromLane="0" toLane="0" via=":C6_23_0" dir="l" state="m"/>
    <connection from=":C6_23" to="C6C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C6_18" to="C6D6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C6_19" to="C6C1" fromLane="0" toLane="1" via=":C6_24_0" dir="l" state="m"/>
    <connection from=":C6_24" to="C6C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_0" to="D1D2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_2" to="D1D6" fromLane="0" toLane="0" via=":D1_20_0" dir="l" state="m"/>
    <connection from=":D1_20" to="D1D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_3" to="D1D2" fromLane="0" toLane="1" via=":D1_21_0" dir="r" state="m"/>
    <connection from=":D1_21" to="D1D2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_4" to="D1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_5" to="D1D6" fromLane="0" toLane="1" via=":D1_22_0" dir="l" state="m"/>
    <connection from=":D1_22" to="D1D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_6" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_7" to="D1D2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D1_8" to="D1C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_9" to="D1E1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D1_10" to="D1D2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_13" to="D1D2" fromLane="0" toLane="0" via=":D1_23_0" dir="l" state="m"/>
    <connection from=":D1_23" to="D1D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_14" to="D1E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D1_15" to="D1D2" fromLane="0" toLane="1" via=":D1_24_0" dir="l" state="m"/>
    <connection from=":D1_24" to="D1D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_16" to="D1D6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D1_17" to="D1E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D1_18" to="D1D6" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":D1_19" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_0" to="D2D3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_1" to="D2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_2" to="D2D1" fromLane="0" toLane="0" via=":D2_20_0" dir="l" state="m"/>
    <connection from=":D2_20" to="D2D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_3" to="D2D3" fromLane="0" toLane="1" via=":D2_21_0" dir="r" state="m"/>
    <connection from=":D2_21" to="D2D3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_4" to="D2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_5" to="D2D1" fromLane="0" toLane="1" via=":D2_22_0" dir="l" state="m"/>
    <connection from=":D2_22" to="D2D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_6" to="D2E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D2_7" to="D2D3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D2_8" to="D2C2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_9" to="D2E2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D2_10" to="D2D3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D2_11" to="D2C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_12" to="D2E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D2_13" to="D2D3" fromLane="0" toLane="0" via=":D2_23_0" dir="l" state="m"/>
    <connection from=":D2_23" to="D2D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_14" to="D2E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D2_15" to="D2D3" fromLane="0" toLane="1" via=":D2_24_0" dir="l" state="m"/>
    <connection from=":D2_24" to="D2D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D2_16" to="D2D1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D2_17" to="D2E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D2_18" to="D2D1" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":D2_19" to="D2E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_0" to="D3E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_1" to="D3D4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D3_2" to="D3C3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_3" to="D3E3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_4" to="D3D4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D3_5" to="D3C3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_6" to="D3E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_7" to="D3D4" fromLane="0" toLane="0" via=":D3_20_0" dir="l" state="m"/>
    <connection from=":D3_20" to="D3D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_8" to="D3E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_9" to="D3D4" fromLane="0" toLane="1" via=":D3_21_0" dir="l" state="m"/>
    <connection from=":D3_21" to="D3D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_10" to="D3D2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D3_11" to="D3E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_12" to="D3D2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":D3_13" to="D3E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D3_14" to="D3D4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D3_15" to="D3C3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D3_16" to="D3D2" fromLane="0" toLane="0" via=":D3_22_0" dir="l" state="m"/>
    <connection from=":D3_22" to="D3D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D3_17" to="D3D4" fromLane="0" toLane="1" via=":D3_23_0" dir="r" state="m"/>
    <connection from=":D3_23" to="D3D4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D3_18" to="D3C3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D3_19" to="D3D2" fromLane="0" toLane="1" via=":D3_24_0" dir="l" state="m"/>
    <connection from=":D3_24" to="D3D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_0" to="D4E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_1" to="D4D5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D4_2" to="D4C4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_3" to="D4E4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D4_4" to="D4D5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D4_5" to="D4C4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_6" to="D4E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_7" to="D4D5" fromLane="0" toLane="0" via=":D4_20_0" dir="l" state="m"/>
    <connection from=":D4_20" to="D4D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_8" to="D4E4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_9" to="D4D5" fromLane="0" toLane="1" via=":D4_21_0" dir="l" state="m"/>
    <connection from=":D4_21" to="D4D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_10" to="D4D3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D4_11" to="D4E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_12" to="D4D3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":D4_13" to="D4E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D4_14" to="D4D5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D4_15" to="D4C4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D4_16" to="D4D3" fromLane="0" toLane="0" via=":D4_22_0" dir="l" state="m"/>
    <connection from=":D4_22" to="D4D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D4_17" to="D4D5" fromLane="0" toLane="1" via=":D4_23_0" dir="r" state="m"/>
    <connection from=":D4_23" to="D4D5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D4_18" to="D4C4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D4_19" to="D4D3" fromLane="0" toLane="1" via=":D4_24_0" dir="l" state="m"/>
    <connection from=":D4_24" to="D4D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_0" to="D5E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_1" to="D5D6" fromLane="0" toLane="0" via=":D5_20_0" dir="l" state="m"/>
    <connection from=":D5_20" to="D5D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_2" to="D5E5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D5_3" to="D5D6" fromLane="0" toLane="1" via=":D5_21_0" dir="l" state="m"/>
    <connection from=":D5_21" to="D5D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_4" to="D5D4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D5_5" to="D5E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_6" to="D5D4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":D5_7" to="D5E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_8" to="D5D6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_9" to="D5C5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D5_10" to="D5D4" fromLane="0" toLane="0" via=":D5_22_0" dir="l" state="m"/>
    <connection from=":D5_22" to="D5D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_11" to="D5D6" fromLane="0" toLane="1" via=":D5_23_0" dir="r" state="m"/>
    <connection from=":D5_23" to="D5D6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D5_12" to="D5C5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D5_13" to="D5D4" fromLane="0" toLane="1" via=":D5_24_0" dir="l" state="m"/>
    <connection from=":D5_24" to="D5D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D5_14" to="D5E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D5_15" to="D5D6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D5_16" to="D5C5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D5_17" to="D5E5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D5_18" to="D5D6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D5_19" to="D5C5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_0" to="D6D5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":D6_1" to="D6E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_2" to="D6D5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":D6_3" to="D6E6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_4" to="D6D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_5" to="D6C6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_6" to="D6D5" fromLane="0" toLane="0" via=":D6_20_0" dir="l" state="m"/>
    <connection from=":D6_20" to="D6D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_7" to="D6D1" fromLane="0" toLane="1" via=":D6_21_0" dir="r" state="m"/>
    <connection from=":D6_21" to="D6D1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D6_8" to="D6C6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D6_9" to="D6D5" fromLane="0" toLane="1" via=":D6_22_0" dir="l" state="m"/>
    <connection from=":D6_22" to="D6D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_10" to="D6E6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D6_11" to="D6D1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":D6_12" to="D6C6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_13" to="D6E6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":D6_14" to="D6D1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":D6_15" to="D6C6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D6_16" to="D6E6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D6_17" to="D6D1" fromLane="0" toLane="0" via=":D6_23_0" dir="l" state="m"/>
    <connection from=":D6_23" to="D6D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":D6_18" to="D6E6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":D6_19" to="D6D1" fromLane="0" toLane="1" via=":D6_24_0" dir="l" state="m"/>
    <connection from=":D6_24" to="D6D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_0" to="E1E2" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E1_1" to="E1D1" fromLane="0" toLane="0" via=":E1_8_0" dir="l" state="m"/>
    <connection from=":E1_8" to="E1D1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_2" to="E1E2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":E1_3" to="E1D1" fromLane="0" toLane="1" via=":E1_9_0" dir="l" state="m"/>
    <connection from=":E1_9" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E1_4" to="E1E2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":E1_6" to="E1E6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E1_6" to="E1E6" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E2_0" to="E2E3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E2_1" to="E2D2" fromLane="0" toLane="0" via=":E2_8_0" dir="l" state="m"/>
    <connection from=":E2_8" to="E2D2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_2" to="E2E3" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":E2_3" to="E2D2" fromLane="0" toLane="1" via=":E2_9_0" dir="l" state="m"/>
    <connection from=":E2_9" to="E2D2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E2_4" to="E2E3" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":E2_6" to="E2E1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E2_6" to="E2E1" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E3_0" to="E3E4" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E3_1" to="E3D3" fromLane="0" toLane="0" via=":E3_8_0" dir="l" state="m"/>
    <connection from=":E3_8" to="E3D3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_2" to="E3E4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":E3_3" to="E3D3" fromLane="0" toLane="1" via=":E3_9_0" dir="l" state="m"/>
    <connection from=":E3_9" to="E3D3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E3_4" to="E3E4" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":E3_6" to="E3E2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E3_6" to="E3E2" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E4_0" to="E4E5" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E4_1" to="E4D4" fromLane="0" toLane="0" via=":E4_8_0" dir="l" state="m"/>
    <connection from=":E4_8" to="E4D4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_2" to="E4E5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":E4_3" to="E4D4" fromLane="0" toLane="1" via=":E4_9_0" dir="l" state="m"/>
    <connection from=":E4_9" to="E4D4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E4_4" to="E4E5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E4_4" to="E4E5" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":E4_6" to="E4E3" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E4_6" to="E4E3" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E5_0" to="E5E6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_0" to="E5E6" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":E5_2" to="E5E4" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E5_2" to="E5E4" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E5_4" to="E5E6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E5_5" to="E5D5" fromLane="0" toLane="0" via=":E5_8_0" dir="l" state="m"/>
    <connection from=":E5_8" to="E5D5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E5_6" to="E5E6" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":E5_7" to="E5D5" fromLane="0" toLane="1" via=":E5_9_0" dir="l" state="m"/>
    <connection from=":E5_9" to="E5D5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_0" to="E6E5" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":E6_0" to="E6E5" fromLane="1" toLane="1" dir="R" state="M"/>
    <connection from=":E6_2" to="E6E1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":E6_3" to="E6D6" fromLane="0" toLane="0" via=":E6_8_0" dir="l" state="m"/>
    <connection from=":E6_8" to="E6D6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_4" to="E6E1" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":E6_5" to="E6D6" fromLane="0" toLane="1" via=":E6_9_0" dir="l" state="m"/>
    <connection from=":E6_9" to="E6D6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E6_6" to="E6E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":E6_6" to="E6E1" fromLane="1" toLane="1" dir="l" state="M"/>

</net>
