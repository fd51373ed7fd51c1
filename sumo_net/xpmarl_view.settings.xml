<!-- sumo-gui settings of the live view (xpmarl-sumo with gui on, controllers/live_view.h): a plain map, so that the CAVs
     priority colours and the propagation lines stand out. Unlisted settings keep the defaults of sumo-gui. -->
<viewsettings>
    <scheme name="xpmarl">
        <background backgroundColor="1.00,1.00,1.00" showGrid="0"/>
        <edges laneEdgeMode="0" laneShowBorders="0" showLinkDecals="0" showLinkRules="0" showRails="0"
               hideConnectors="1" edgeName_show="0" internalEdgeName_show="0">
            <colorScheme name="uniform">
                <entry color="0.30,0.30,0.30"/>
            </colorScheme>
        </edges>
        <vehicles vehicleMode="0" vehicleQuality="2" vehicleExaggeration="1.00" showBlinker="0"/>
        <junctions junctionMode="0" drawShape="1" drawCrossingsAndWalkingareas="0" showLane2Lane="0">
            <colorScheme name="uniform">
                <entry color="0.30,0.30,0.30"/>
            </colorScheme>
        </junctions>
    </scheme>
</viewsettings>
