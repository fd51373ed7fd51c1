<?xml version="1.0" encoding="UTF-8"?>
<!-- written by xpmarl-generate: CAV reference paths -->
<routes>
    <route id="cav_0" edges="B6C6 C6C1 C1C2 C2B2 B2B3 B3C3"/>
    <route id="cav_1" edges="D5D6 D6E6 E6E1"/>
    <route id="cav_2" edges="C3B3 B3B2 B2C2 C2D2 D2E2 E2E3"/>
    <route id="cav_3" edges="E4E5 E5D5"/>
    <route id="cav_4" edges="D4E4 E4E5"/>
    <route id="cav_5" edges="C3D3 D3D4 D4D5"/>
    <route id="cav_6" edges="B2B1 B1B6 B6B5 B5B4 B4C4 C4C5 C5D5 D5D6"/>
    <route id="cav_7" edges="E1E2 E2D2"/>
    <route id="cav_8" edges="D4D5 D5D6"/>
    <route id="cav_9" edges="E2E1 E1E6"/>
    <route id="cav_10" edges="D1D6 D6D5"/>
    <route id="cav_11" edges="C3C4 C4C5 C5C6"/>
    <route id="cav_12" edges="B1C1 C1D1 D1D2 D2C2 C2C3"/>
    <route id="cav_13" edges="B6B1 B1C1 C1D1 D1D2 D2D3"/>
    <route id="cav_14" edges="C5C6 C6D6 D6E6 E6E1"/>
    <route id="cav_15" edges="E4D4 D4C4 C4C3 C3C2 C2D2 D2E2 E2E3"/>
    <route id="cav_16" edges="D2C2 C2C3 C3D3 D3E3 E3E4"/>
    <route id="cav_17" edges="D4D5 D5E5 E5E6"/>
    <route id="cav_18" edges="C1C6 C6D6 D6E6 E6E1"/>
    <route id="cav_19" edges="B2B1 B1C1 C1C2 C2D2 D2E2 E2E3"/>
    <route id="cav_20" edges="C1D1 D1D2 D2C2 C2B2 B2B1"/>
    <route id="cav_21" edges="D3D2 D2E2 E2E3"/>
    <route id="cav_22" edges="D5C5 C5C4 C4C3 C3D3 D3D4"/>
    <route id="cav_23" edges="E1D1 D1D6 D6D5"/>
    <route id="cav_24" edges="D4C4 C4B4 B4B5 B5C5 C5C6 C6D6 D6E6 E6E1"/>
    <route id="cav_25" edges="D1E1 E1E2"/>
    <route id="cav_26" edges="D1D6 D6D5"/>
    <route id="cav_27" edges="E1E6 E6E5"/>
    <route id="cav_28" edges="D5C5 C5C6 C6B6 B6B1 B1B2 B2B3 B3B4 B4C4"/>
    <route id="cav_29" edges="B2B3 B3B4 B4B5 B5B6 B6C6 C6C1 C1C2"/>
    <route id="cav_30" edges="C4C3 C3D3 D3D4"/>
    <route id="cav_31" edges="E5E4 E4E3"/>
    <route id="cav_32" edges="D1D6 D6E6 E6E1"/>
    <route id="cav_33" edges="C1D1 D1D2 D2D3"/>
    <route id="cav_34" edges="E1E2 E2D2"/>
    <route id="cav_35" edges="C5B5 B5B6 B6C6 C6D6 D6E6 E6E1"/>
    <route id="cav_36" edges="B5C5 C5C6 C6C1 C1C2"/>
    <route id="cav_37" edges="D1D2 D2D3"/>
    <route id="cav_38" edges="C2C3 C3C4 C4B4 B4B5 B5B6"/>
    <route id="cav_39" edges="E4E5 E5E6"/>
</routes>
