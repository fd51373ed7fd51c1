<?xml version="1.0" encoding="UTF-8"?>
<!-- written by xpmarl-generate: CAV reference paths -->
<routes>
    <route id="cav_0" edges="D3C3 C3B3 B3B2 B2C2 C2D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0left0"/>
    <route id="cav_1" edges="A2A3 A3B3 B3B2 B2C2 C2C1 C1C0 C0B0 B0B1 B1A1 A1A0 A0left0"/>
    <route id="cav_2" edges="right0D0 D0C0 C0C1 C1C2 C2B2 B2B1 B1A1 A1A2 A2left2"/>
    <route id="cav_3" edges="left1A1 A1B1 B1B2 B2C2 C2C3 C3D3 D3D2 D2D1 D1D0 D0C0 C0B0"/>
    <route id="cav_4" edges="right1D1 D1D2 D2D3 D3C3 C3C2 C2C1 C1B1 B1B0 B0A0 A0bottom0"/>
    <route id="cav_5" edges="bottom1B0 B0C0 C0D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    <route id="cav_6" edges="left2A2 A2B2 B2C2 C2C1 C1B1 B1B0 B0C0 C0D0 D0D1 D1D2 D2right2"/>
    <route id="cav_7" edges="B0A0 A0A1 A1B1 B1C1 C1C2 C2D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    <route id="cav_8" edges="bottom1B0 B0C0 C0D0 D0D1 D1C1 C1C2 C2C3 C3B3 B3top1"/>
    <route id="cav_9" edges="left0A0 A0B0 B0B1 B1C1 C1C2 C2C3 C3B3 B3B2 B2A2 A2A1 A1left1"/>
    <route id="cav_10" edges="right3D3 D3D2 D2C2 C2C1 C1B1 B1B2 B2B3 B3A3 A3A2 A2A1 A1A0"/>
    <route id="cav_11" edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0C1 C1B1 B1A1 A1left1"/>
    <route id="cav_12" edges="C1D1 D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    <route id="cav_13" edges="right0D0 D0D1 D1D2 D2C2 C2B2 B2B1 B1C1 C1C0 C0B0 B0A0 A0left0"/>
    <route id="cav_14" edges="bottom3D0 D0C0 C0B0 B0B1 B1A1 A1A2 A2A3 A3B3 B3B2 B2C2 C2D2"/>
    <route id="cav_15" edges="top2C3 C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0 A0B0 B0bottom1"/>
    <route id="cav_16" edges="bottom1B0 B0B1 B1C1 C1C2 C2B2 B2B3 B3A3 A3A2 A2A1 A1left1"/>
    <route id="cav_17" edges="D2D1 D1C1 C1C2 C2C3 C3B3 B3B2 B2B1 B1A1 A1A2 A2A3 A3top0"/>
    <route id="cav_18" edges="D3D2 D2D1 D1C1 C1C0 C0B0 B0A0 A0A1 A1B1 B1B2 B2A2 A2left2"/>
    <route id="cav_19" edges="bottom2C0 C0C1 C1B1 B1A1 A1A2 A2B2 B2B3 B3A3 A3top0"/>
    <route id="cav_20" edges="C1C2 C2B2 B2B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1 B1A1"/>
    <route id="cav_21" edges="left0A0 A0B0 B0B1 B1C1 C1C2 C2B2 B2B3 B3A3 A3left3"/>
    <route id="cav_22" edges="D2D3 D3C3 C3C2 C2B2 B2B1 B1C1 C1D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    <route id="cav_23" edges="left1A1 A1A0 A0B0 B0C0 C0D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3C3"/>
    <route id="cav_24" edges="left1A1 A1B1 B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3right3"/>
    <route id="cav_25" edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2B2 B2C2 C2C3 C3B3 B3A3"/>
    <route id="cav_26" edges="A0B0 B0C0 C0C1 C1D1 D1D2 D2C2 C2B2 B2B1 B1A1 A1A2 A2left2"/>
    <route id="cav_27" edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1 B1A1 A1A0 A0left0"/>
    <route id="cav_28" edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0B0 B0B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    <route id="cav_29" edges="top1B3 B3C3 C3C2 C2B2 B2B1 B1C1 C1D1 D1D0 D0right0"/>
    <route id="cav_30" edges="A3B3 B3B2 B2B1 B1A1 A1A0 A0B0 B0C0 C0C1 C1D1 D1D0 D0bottom3"/>
    <route id="cav_31" edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0D1 D1D2 D2D3 D3right3"/>
    <route id="cav_32" edges="left0A0 A0B0 B0C0 C0C1 C1B1 B1B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    <route id="cav_33" edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0D1 D1C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    <route id="cav_34" edges="bottom1B0 B0C0 C0C1 C1B1 B1B2 B2C2 C2C3 C3B3 B3top1"/>
    <route id="cav_35" edges="B1A1 A1A2 A2A3 A3B3 B3B2 B2C2 C2C3 C3D3 D3D2 D2D1 D1C1 C1C0"/>
    <route id="cav_36" edges="top0A3 A3B3 B3C3 C3C2 C2C1 C1D1 D1D0 D0C0 C0bottom2"/>
    <route id="cav_37" edges="A3B3 B3C3 C3C2 C2C1 C1B1 B1A1 A1A0 A0B0 B0C0 C0D0 D0D1 D1D2"/>
    <route id="cav_38" edges="right2D2 D2D3 D3C3 C3B3 B3B2 B2B1 B1A1 A1A2 A2A3 A3left3"/>
    <route id="cav_39" edges="top2C3 C3B3 B3B2 B2B1 B1C1 C1C0 C0B0 B0A0 A0bottom0"/>
</routes>
