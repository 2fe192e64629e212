<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T17:00:05.220071+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <sumo-net-file value="/work/wt/i11/.venv/lib/python3.11/site-packages/sumo/tools/game/DRT/osm.net.xml"/>
    </input>

    <output>
        <output-file value="/work/wt/i11/sumo/city/city.net.xml"/>
        <output.street-names value="true"/>
    </output>

    <processing>
        <geometry.min-radius.fix.railways value="false"/>
        <geometry.avoid-overlap value="false"/>
        <geometry.max-grade.fix value="false"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.discard-loaded value="false"/>
    </tls_building>

    <edge_removal>
        <keep-edges.in-boundary value="1200,550,1620,880"/>
        <remove-edges.by-vclass value="rail_urban,rail,tram"/>
    </edge_removal>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <pedestrian>
        <walkingareas value="1"/>
    </pedestrian>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" avoidOverlap="0" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-398790.46,-5809246.45" convBoundary="1158.73,508.35,1706.25,891.51" origBoundary="13.453860,52.424406,13.575739,52.459757" projParameter="+proj=utm +zone=33 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.footway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.path" priority="1" numLanes="1" speed="2.78" allow="pedestrian bicycle" oneway="1" width="2.00"/>
    <type id="highway.residential" priority="4" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric ship" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.secondary" priority="7" numLanes="2" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric ship" oneway="0" sidewalkWidth="3.00"/>
    <type id="highway.service" priority="2" numLanes="1" speed="5.56" allow="pedestrian bus delivery bicycle" oneway="0"/>
    <type id="highway.steps" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.unclassified" priority="5" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric ship" oneway="0" sidewalkWidth="2.00"/>

    <edge id=":101343850_w0" function="walkingarea">
        <lane id=":101343850_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.10" width="2.00" shape="1538.05,794.94 1536.19,794.22 1538.05,794.94"/>
    </edge>
    <edge id=":1293775050_w0" function="walkingarea">
        <lane id=":1293775050_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.10" width="2.00" shape="1323.90,573.98 1322.31,572.76 1323.80,574.09"/>
    </edge>
    <edge id=":1293775053_0" function="internal">
        <lane id=":1293775053_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1347.44,548.14 1347.04,546.75 1347.26,545.88 1348.09,545.53 1349.52,545.71"/>
    </edge>
    <edge id=":1293775053_w0" function="walkingarea">
        <lane id=":1293775053_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.28" width="4.00" shape="1347.52,541.89 1350.56,544.49 1351.86,542.97 1341.46,549.75 1342.99,551.04 1345.09,550.87 1346.39,549.35 1343.36,546.75"/>
    </edge>
    <edge id=":1421174996_0" function="internal">
        <lane id=":1421174996_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="5.00" shape="1204.56,806.33 1200.78,803.05"/>
    </edge>
    <edge id=":1421174996_1" function="internal">
        <lane id=":1421174996_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="1.44" shape="1204.56,806.33 1204.18,804.93"/>
    </edge>
    <edge id=":1421174996_4" function="internal">
        <lane id=":1421174996_4_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="3.23" shape="1204.18,804.93 1204.40,804.07 1205.23,803.73 1206.66,803.91"/>
    </edge>
    <edge id=":1421174996_2" function="internal">
        <lane id=":1421174996_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="5.01" shape="1202.88,800.63 1206.66,803.91"/>
    </edge>
    <edge id=":1421174996_3" function="internal">
        <lane id=":1421174996_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="1.44" shape="1202.88,800.63 1203.26,802.02"/>
    </edge>
    <edge id=":1421174996_5" function="internal">
        <lane id=":1421174996_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="3.23" shape="1203.26,802.02 1203.04,802.89 1202.21,803.23 1200.78,803.05"/>
    </edge>
    <edge id=":1421174996_w0" function="walkingarea">
        <lane id=":1421174996_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.98" width="6.40" shape="1203.52,807.53 1207.71,802.70 1203.92,799.42 1199.74,804.26 1200.26,804.93 1200.34,805.28 1200.30,805.63 1200.15,805.99 1199.88,806.36 1201.37,807.69 1202.06,807.17 1202.41,807.08 1202.77,807.11 1203.14,807.27"/>
    </edge>
    <edge id=":1421174997_w0" function="walkingarea">
        <lane id=":1421174997_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.52" width="2.00" shape="1194.84,817.45 1196.10,815.90 1195.57,815.25 1195.48,814.91 1195.51,814.56 1195.66,814.20 1195.94,813.83 1194.44,812.50 1193.43,814.25 1193.35,815.08 1193.56,815.90 1194.06,816.68"/>
    </edge>
    <edge id=":1421187916_w0" function="walkingarea">
        <lane id=":1421187916_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.84" width="2.00" shape="1595.80,685.06 1593.72,683.86 1593.85,684.56 1593.57,684.94 1593.16,685.34 1592.73,685.74 1592.36,686.13 1593.91,687.39"/>
    </edge>
    <edge id=":1523542379_0" function="internal">
        <lane id=":1523542379_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="4.21" shape="1548.60,787.67 1551.55,790.63"/>
        <lane id=":1523542379_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="4.21" shape="1546.34,789.94 1549.33,792.93"/>
    </edge>
    <edge id=":1523542379_c0" function="crossing" crossingEdges="143308542#11">
        <lane id=":1523542379_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1546.68,792.54 1551.21,788.02" outlineShape="1545.20,791.20 1549.86,786.53 1552.66,789.48 1548.10,793.96"/>
    </edge>
    <edge id=":1523542379_w0" function="walkingarea">
        <lane id=":1523542379_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.07" width="4.00" shape="1552.66,789.48 1554.74,787.32 1551.85,784.42 1549.73,786.54 1552.62,789.43"/>
    </edge>
    <edge id=":1523542379_w1" function="walkingarea">
        <lane id=":1523542379_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.88" width="4.00" shape="1548.10,793.96 1545.27,791.13 1544.81,792.47 1545.26,794.42"/>
    </edge>
    <edge id=":1560223884_0" function="internal">
        <lane id=":1560223884_0_0" index="0" allow="bus delivery bicycle" speed="5.98" length="7.44" shape="1479.17,535.22 1477.76,534.47 1476.23,534.54 1474.59,535.43 1472.83,537.13"/>
    </edge>
    <edge id=":1560223884_1" function="internal">
        <lane id=":1560223884_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1479.17,535.22 1478.78,533.83 1478.99,532.96 1479.82,532.61 1481.25,532.78"/>
    </edge>
    <edge id=":1560223884_2" function="internal">
        <lane id=":1560223884_2_0" index="0" allow="bus delivery bicycle" speed="7.57" length="12.55" shape="1470.41,535.04 1473.22,532.41 1475.97,531.16 1478.65,531.28 1481.25,532.78"/>
    </edge>
    <edge id=":1560223884_3" function="internal">
        <lane id=":1560223884_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1470.41,535.04 1471.80,534.66 1472.66,534.87 1473.01,535.70 1472.83,537.13"/>
    </edge>
    <edge id=":1560223884_w0" function="walkingarea">
        <lane id=":1560223884_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.16" width="4.00" shape="1479.24,528.97 1482.29,531.56 1483.58,530.04 1469.19,534.00 1471.62,536.09 1474.04,538.17 1476.84,537.96 1478.14,536.43 1475.09,533.84"/>
    </edge>
    <edge id=":1560223912_w0" function="walkingarea">
        <lane id=":1560223912_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.10" width="2.00" shape="1298.93,552.48 1297.41,551.17 1297.27,551.34 1298.84,552.58"/>
    </edge>
    <edge id=":1560223964_w0" function="walkingarea">
        <lane id=":1560223964_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.10" width="2.00" shape="1326.73,570.28 1325.20,568.99 1325.06,569.16 1326.65,570.38"/>
    </edge>
    <edge id=":1560223979_0" function="internal">
        <lane id=":1560223979_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.52" length="9.07" shape="1384.99,580.38 1382.88,579.06 1380.85,578.72 1378.91,579.38 1377.06,581.03"/>
    </edge>
    <edge id=":1560223979_1" function="internal">
        <lane id=":1560223979_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.52" shape="1384.99,580.38 1373.98,570.92"/>
    </edge>
    <edge id=":1560223979_2" function="internal">
        <lane id=":1560223979_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.99" length="14.27" shape="1384.99,580.38 1382.39,577.46 1381.36,574.41 1381.90,571.24 1384.01,567.94"/>
    </edge>
    <edge id=":1560223979_3" function="internal">
        <lane id=":1560223979_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1384.99,580.38 1384.59,579.00 1384.80,578.13 1385.62,577.78 1387.05,577.94"/>
    </edge>
    <edge id=":1560223979_4" function="internal">
        <lane id=":1560223979_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.50" length="4.78" shape="1386.43,570.03 1385.09,572.13 1384.75,574.14 1384.82,574.38"/>
    </edge>
    <edge id=":1560223979_5" function="internal">
        <lane id=":1560223979_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.45" shape="1386.43,570.03 1377.06,581.03"/>
    </edge>
    <edge id=":1560223979_6" function="internal">
        <lane id=":1560223979_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.00" length="4.04" shape="1386.43,570.03 1383.48,572.61 1383.37,572.64"/>
    </edge>
    <edge id=":1560223979_7" function="internal">
        <lane id=":1560223979_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1386.43,570.03 1385.04,570.42"/>
    </edge>
    <edge id=":1560223979_16" function="internal">
        <lane id=":1560223979_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.50" length="4.28" shape="1384.82,574.38 1385.40,576.08 1387.05,577.94"/>
    </edge>
    <edge id=":1560223979_17" function="internal">
        <lane id=":1560223979_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.00" length="10.22" shape="1383.37,572.64 1380.42,573.61 1377.26,573.05 1373.98,570.92"/>
    </edge>
    <edge id=":1560223979_18" function="internal">
        <lane id=":1560223979_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1385.04,570.42 1384.17,570.20 1383.83,569.37 1384.01,567.94"/>
    </edge>
    <edge id=":1560223979_8" function="internal">
        <lane id=":1560223979_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.50" length="9.07" shape="1376.09,568.51 1378.17,569.86 1380.19,570.22 1382.13,569.58 1384.01,567.94"/>
    </edge>
    <edge id=":1560223979_9" function="internal">
        <lane id=":1560223979_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.46" shape="1376.09,568.51 1387.05,577.94"/>
    </edge>
    <edge id=":1560223979_10" function="internal">
        <lane id=":1560223979_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.08" length="14.26" shape="1376.09,568.51 1378.64,571.47 1379.65,574.54 1379.12,577.73 1377.06,581.03"/>
    </edge>
    <edge id=":1560223979_11" function="internal">
        <lane id=":1560223979_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1376.09,568.51 1376.47,569.90 1376.24,570.77 1375.41,571.11 1373.98,570.92"/>
    </edge>
    <edge id=":1560223979_12" function="internal">
        <lane id=":1560223979_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.60" length="4.91" shape="1374.61,578.97 1375.94,576.85 1376.27,574.80 1376.17,574.49"/>
    </edge>
    <edge id=":1560223979_13" function="internal">
        <lane id=":1560223979_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.49" shape="1374.61,578.97 1384.01,567.94"/>
    </edge>
    <edge id=":1560223979_14" function="internal">
        <lane id=":1560223979_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.01" length="4.11" shape="1374.61,578.97 1377.52,576.38 1377.72,576.31"/>
    </edge>
    <edge id=":1560223979_15" function="internal">
        <lane id=":1560223979_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1374.61,578.97 1376.00,578.57"/>
    </edge>
    <edge id=":1560223979_19" function="internal">
        <lane id=":1560223979_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.60" length="4.27" shape="1376.17,574.49 1375.62,572.82 1373.98,570.92"/>
    </edge>
    <edge id=":1560223979_20" function="internal">
        <lane id=":1560223979_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.01" length="10.13" shape="1377.72,576.31 1380.56,575.34 1383.74,575.86 1387.05,577.94"/>
    </edge>
    <edge id=":1560223979_21" function="internal">
        <lane id=":1560223979_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1376.00,578.57 1376.87,578.78 1377.22,579.60 1377.06,581.03"/>
    </edge>
    <edge id=":1560223979_c0" function="crossing" crossingEdges="-142575688#3 142575688#3">
        <lane id=":1560223979_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1386.56,575.43 1382.43,580.32" outlineShape="1388.09,576.72 1383.95,581.61 1383.89,581.68 1383.95,581.61 1382.94,580.89 1381.95,580.50 1380.99,580.42 1380.06,580.65 1379.78,580.83 1380.90,579.02 1385.03,574.14 1386.65,572.74 1386.52,573.06 1386.44,574.01 1386.67,574.94 1387.22,575.84"/>
    </edge>
    <edge id=":1560223979_c1" function="crossing" crossingEdges="142575691#2 -142575691#2">
        <lane id=":1560223979_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1381.49,568.41 1386.34,572.59" outlineShape="1382.80,566.90 1387.64,571.08 1387.72,571.14 1387.64,571.08 1386.93,572.08 1386.52,573.06 1386.44,574.01 1386.67,574.94 1386.85,575.23 1385.03,574.11 1380.18,569.93 1378.80,568.31 1379.11,568.44 1380.07,568.53 1381.00,568.30 1381.91,567.76"/>
    </edge>
    <edge id=":1560223979_c2" function="crossing" crossingEdges="142575688#4 -142575688#4">
        <lane id=":1560223979_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1374.43,573.44 1378.65,568.62" outlineShape="1372.93,572.12 1377.14,567.31 1377.21,567.23 1377.14,567.31 1378.14,568.03 1379.11,568.44 1380.07,568.53 1381.00,568.30 1381.29,568.13 1380.15,569.94 1375.94,574.76 1374.40,576.17 1374.50,575.91 1374.59,574.93 1374.35,573.97 1373.80,573.03"/>
    </edge>
    <edge id=":1560223979_c3" function="crossing" crossingEdges="-142575691#1 142575691#1">
        <lane id=":1560223979_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1379.57,580.53 1374.68,576.41" outlineShape="1378.29,582.06 1373.39,577.95 1374.10,576.92 1374.50,575.91 1374.59,574.93 1374.35,573.97 1374.21,573.73 1375.96,574.88 1380.86,579.00 1382.26,580.62 1381.95,580.50 1380.99,580.42 1380.06,580.65 1379.16,581.20"/>
    </edge>
    <edge id=":1560223979_w0" function="walkingarea">
        <lane id=":1560223979_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="1378.29,582.06 1379.82,583.35 1382.66,583.13 1383.95,581.61 1382.94,580.89 1381.95,580.50 1380.99,580.42 1380.06,580.65 1379.16,581.20"/>
    </edge>
    <edge id=":1560223979_w1" function="walkingarea">
        <lane id=":1560223979_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1388.09,576.72 1389.38,575.19 1389.16,572.39 1387.64,571.08 1386.93,572.08 1386.52,573.06 1386.44,574.01 1386.67,574.94 1387.22,575.84"/>
    </edge>
    <edge id=":1560223979_w2" function="walkingarea">
        <lane id=":1560223979_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="1382.80,566.90 1381.28,565.59 1378.46,565.80 1377.14,567.31 1378.14,568.03 1379.11,568.44 1380.07,568.53 1381.00,568.30 1381.91,567.76"/>
    </edge>
    <edge id=":1560223979_w3" function="walkingarea">
        <lane id=":1560223979_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.41" width="4.00" shape="1372.93,572.12 1371.61,573.63 1371.86,576.66 1373.39,577.95 1374.10,576.92 1374.50,575.91 1374.59,574.93 1374.35,573.97 1373.80,573.03"/>
    </edge>
    <edge id=":1560224004_0" function="internal">
        <lane id=":1560224004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.37" length="8.44" shape="1239.20,592.18 1237.38,591.39 1234.74,591.07 1231.28,591.22 1230.95,591.26"/>
    </edge>
    <edge id=":1560224004_1" function="internal">
        <lane id=":1560224004_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="9.63" shape="1239.20,592.18 1231.45,586.44"/>
        <lane id=":1560224004_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="9.63" shape="1241.09,589.60 1233.35,583.87"/>
    </edge>
    <edge id=":1560224004_3" function="internal">
        <lane id=":1560224004_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.37" length="4.00" shape="1230.95,591.26 1226.99,591.83"/>
    </edge>
    <edge id=":1560224004_c0" function="crossing" crossingEdges="142575692#0">
        <lane id=":1560224004_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="1229.24,593.05 1228.67,589.90" outlineShape="1227.28,593.41 1226.70,590.26 1228.42,589.90 1229.70,589.51 1230.55,589.10 1231.24,592.84 1230.00,592.97"/>
    </edge>
    <edge id=":1560224004_w0" function="walkingarea">
        <lane id=":1560224004_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.12" width="4.00" shape="1227.28,593.41 1226.59,593.68 1227.42,595.50 1236.49,595.90 1238.26,593.47 1237.33,593.01 1236.03,592.73 1234.38,592.63 1232.37,592.71 1230.00,592.97"/>
    </edge>
    <edge id=":1560224004_w1" function="walkingarea">
        <lane id=":1560224004_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.35" width="4.00" shape="1230.50,587.72 1228.72,590.14 1226.70,590.26 1228.42,589.90 1229.70,589.51 1230.55,589.10 1230.97,588.67 1230.95,588.21"/>
    </edge>
    <edge id=":1560224022_0" function="internal">
        <lane id=":1560224022_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.52" length="4.75" shape="1560.40,605.11 1558.33,603.77 1556.32,603.41 1556.09,603.48"/>
    </edge>
    <edge id=":1560224022_1" function="internal">
        <lane id=":1560224022_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.37" shape="1560.40,605.11 1549.61,595.61"/>
    </edge>
    <edge id=":1560224022_2" function="internal">
        <lane id=":1560224022_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1560.40,605.11 1560.02,603.72"/>
    </edge>
    <edge id=":1560224022_9" function="internal">
        <lane id=":1560224022_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.52" length="4.28" shape="1556.09,603.48 1554.38,604.03 1552.49,605.64"/>
    </edge>
    <edge id=":1560224022_10" function="internal">
        <lane id=":1560224022_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1560.02,603.72 1560.25,602.85 1561.08,602.51 1562.51,602.70"/>
    </edge>
    <edge id=":1560224022_3" function="internal">
        <lane id=":1560224022_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.35" shape="1551.74,593.22 1562.51,602.70"/>
    </edge>
    <edge id=":1560224022_4" function="internal">
        <lane id=":1560224022_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.00" length="4.04" shape="1551.74,593.22 1554.25,596.18 1554.30,596.33"/>
    </edge>
    <edge id=":1560224022_5" function="internal">
        <lane id=":1560224022_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1551.74,593.22 1552.10,594.61"/>
    </edge>
    <edge id=":1560224022_11" function="internal">
        <lane id=":1560224022_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.00" length="10.15" shape="1554.30,596.33 1555.22,599.24 1554.63,602.39 1552.49,605.64"/>
    </edge>
    <edge id=":1560224022_12" function="internal">
        <lane id=":1560224022_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1552.10,594.61 1551.87,595.48 1551.04,595.81 1549.61,595.61"/>
    </edge>
    <edge id=":1560224022_6" function="internal">
        <lane id=":1560224022_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.51" length="9.03" shape="1550.09,603.52 1551.45,601.45 1551.83,599.45 1551.21,597.50 1549.61,595.61"/>
    </edge>
    <edge id=":1560224022_7" function="internal">
        <lane id=":1560224022_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.01" length="14.17" shape="1550.09,603.52 1553.05,601.00 1556.11,600.02 1559.26,600.59 1562.51,602.70"/>
    </edge>
    <edge id=":1560224022_8" function="internal">
        <lane id=":1560224022_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1550.09,603.52 1551.49,603.15 1552.35,603.38 1552.68,604.21 1552.49,605.64"/>
    </edge>
    <edge id=":1560224022_c0" function="crossing" crossingEdges="-142575656#10 142575656#10">
        <lane id=":1560224022_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1562.05,600.18 1557.84,605.00" outlineShape="1563.56,601.50 1559.35,606.31 1553.68,606.70 1555.18,608.02 1558.03,607.82 1559.28,606.39 1553.70,606.69 1560.55,598.86 1563.56,601.50 1564.88,599.99 1554.13,590.53 1552.80,592.02 1555.79,594.68 1560.55,598.86"/>
    </edge>
    <edge id=":1560224022_c1" function="crossing" crossingEdges="142575656#11 -142575656#11">
        <lane id=":1560224022_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1550.05,598.14 1554.30,593.35" outlineShape="1548.55,596.81 1552.80,592.02 1555.79,594.68 1551.55,599.46 1549.90,600.82 1550.03,600.50 1550.13,599.55 1549.92,598.62 1549.39,597.70"/>
    </edge>
    <edge id=":1560224022_c2" function="crossing" crossingEdges="142575674#0 -142575674#0">
        <lane id=":1560224022_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1555.01,605.20 1550.22,600.96" outlineShape="1553.76,606.76 1548.82,602.39 1549.62,601.47 1550.03,600.50 1550.13,599.55 1549.92,598.62 1549.74,598.31 1551.55,599.46 1556.34,603.70 1557.71,605.33 1557.39,605.19 1556.43,605.10 1555.50,605.32 1554.58,605.85"/>
    </edge>
    <edge id=":1560224022_w0" function="walkingarea">
        <lane id=":1560224022_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="1553.68,606.70 1555.18,608.02 1558.03,607.82 1559.35,606.31 1558.36,605.60 1557.39,605.19 1556.43,605.10 1555.50,605.32 1554.58,605.85"/>
    </edge>
    <edge id=":1560224022_w1" function="walkingarea">
        <lane id=":1560224022_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.98" width="4.00" shape="1560.55,598.86 1563.56,601.50 1564.88,599.99 1554.13,590.53 1552.80,592.02 1555.79,594.68"/>
    </edge>
    <edge id=":1560224022_w2" function="walkingarea">
        <lane id=":1560224022_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1548.55,596.81 1547.23,598.31 1547.40,601.13 1548.89,602.45 1549.62,601.47 1550.03,600.50 1550.13,599.55 1549.92,598.62 1549.39,597.70"/>
    </edge>
    <edge id=":1560224026_0" function="internal">
        <lane id=":1560224026_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.37" shape="1416.99,607.45 1409.09,600.74"/>
    </edge>
    <edge id=":1560224026_1" function="internal">
        <lane id=":1560224026_1_0" index="0" allow="bus delivery bicycle" speed="7.57" length="3.14" shape="1416.99,607.45 1415.08,605.09 1415.06,604.99"/>
    </edge>
    <edge id=":1560224026_2" function="internal">
        <lane id=":1560224026_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1416.99,607.45 1416.60,606.06"/>
    </edge>
    <edge id=":1560224026_9" function="internal">
        <lane id=":1560224026_9_0" index="0" allow="bus delivery bicycle" speed="7.57" length="9.51" shape="1415.06,604.99 1414.53,602.45 1415.36,599.53 1417.55,596.33"/>
    </edge>
    <edge id=":1560224026_10" function="internal">
        <lane id=":1560224026_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1416.60,606.06 1416.81,605.20 1417.64,604.85 1419.07,605.01"/>
    </edge>
    <edge id=":1560224026_3" function="internal">
        <lane id=":1560224026_3_0" index="0" allow="bus delivery bicycle" speed="5.98" length="7.50" shape="1419.98,598.42 1418.55,600.42 1417.92,602.19 1418.09,603.72 1419.07,605.01"/>
    </edge>
    <edge id=":1560224026_4" function="internal">
        <lane id=":1560224026_4_0" index="0" allow="bus delivery bicycle" speed="7.60" length="12.61" shape="1419.98,598.42 1417.14,601.06 1414.38,602.33 1411.69,602.22 1409.09,600.74"/>
    </edge>
    <edge id=":1560224026_5" function="internal">
        <lane id=":1560224026_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1419.98,598.42 1418.59,598.80 1417.72,598.58 1417.38,597.76 1417.55,596.33"/>
    </edge>
    <edge id=":1560224026_6" function="internal">
        <lane id=":1560224026_6_0" index="0" allow="bus delivery bicycle" speed="6.02" length="7.51" shape="1411.15,598.29 1412.57,599.03 1414.11,598.95 1415.77,598.05 1417.55,596.33"/>
    </edge>
    <edge id=":1560224026_7" function="internal">
        <lane id=":1560224026_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.39" shape="1411.15,598.29 1419.07,605.01"/>
    </edge>
    <edge id=":1560224026_8" function="internal">
        <lane id=":1560224026_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1411.15,598.29 1411.55,599.68"/>
    </edge>
    <edge id=":1560224026_11" function="internal">
        <lane id=":1560224026_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1411.55,599.68 1411.34,600.55 1410.52,600.90 1409.09,600.74"/>
    </edge>
    <edge id=":1560224026_c0" function="crossing" crossingEdges="-142575688#1 142575688#1">
        <lane id=":1560224026_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1418.58,602.50 1414.43,607.37" outlineShape="1420.11,603.80 1415.96,608.67 1412.91,606.07 1417.06,601.20 1420.11,603.80 1421.40,602.27 1421.19,599.46 1418.76,597.37 1416.34,595.28 1413.48,595.54 1412.18,597.07 1417.06,601.20"/>
    </edge>
    <edge id=":1560224026_w0" function="walkingarea">
        <lane id=":1560224026_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.01" width="4.00" shape="1408.05,601.96 1406.76,603.49 1414.66,610.19 1415.96,608.67 1412.91,606.07"/>
    </edge>
    <edge id=":1560224026_w1" function="walkingarea">
        <lane id=":1560224026_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.91" width="4.00" shape="1417.06,601.20 1420.11,603.80 1421.40,602.27 1421.19,599.46 1418.76,597.37 1416.34,595.28 1413.48,595.54 1412.18,597.07"/>
    </edge>
    <edge id=":1560224076_0" function="internal">
        <lane id=":1560224076_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.44" length="9.40" shape="1335.74,629.39 1334.16,631.71 1333.67,633.83 1334.26,635.76 1335.93,637.49"/>
    </edge>
    <edge id=":1560224076_1" function="internal">
        <lane id=":1560224076_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1335.74,629.39 1334.34,629.77 1333.48,629.54 1333.14,628.71 1333.33,627.28"/>
    </edge>
    <edge id=":1560224076_2" function="internal">
        <lane id=":1560224076_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.76" length="4.99" shape="1325.55,629.95 1327.29,630.68 1329.17,630.47 1330.23,629.88"/>
    </edge>
    <edge id=":1560224076_3" function="internal">
        <lane id=":1560224076_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="12.80" shape="1325.55,629.95 1335.93,637.49"/>
        <lane id=":1560224076_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="12.80" shape="1323.70,632.56 1334.03,640.06"/>
    </edge>
    <edge id=":1560224076_5" function="internal">
        <lane id=":1560224076_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.76" length="4.07" shape="1330.23,629.88 1331.18,629.34 1333.33,627.28"/>
    </edge>
    <edge id=":1560224076_c0" function="crossing" crossingEdges="142575691#0 -142575691#0">
        <lane id=":1560224076_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1330.81,627.73 1335.62,631.95" outlineShape="1332.13,626.23 1336.94,630.45 1337.01,630.52 1336.94,630.45 1336.08,631.59 1335.56,632.65 1335.38,633.65 1335.53,634.54 1329.00,628.80 1329.96,628.26 1331.01,627.39"/>
    </edge>
    <edge id=":1560224076_w0" function="walkingarea">
        <lane id=":1560224076_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.28" width="4.00" shape="1336.88,636.20 1338.66,633.79 1338.44,631.77 1336.94,630.45 1336.08,631.59 1335.56,632.65 1335.38,633.65 1335.54,634.57 1336.04,635.42"/>
    </edge>
    <edge id=":1560224076_w1" function="walkingarea">
        <lane id=":1560224076_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.39" width="4.00" shape="1332.13,626.23 1330.63,624.91 1328.21,626.20 1326.48,628.65 1327.24,629.01 1328.07,629.06 1328.98,628.81 1329.96,628.26 1331.01,627.39"/>
    </edge>
    <edge id=":1560224186_0" function="internal">
        <lane id=":1560224186_0_0" index="0" allow="bus delivery bicycle" speed="7.55" length="12.46" shape="1500.24,680.16 1496.75,677.70 1493.76,676.53 1491.25,676.67 1489.25,678.10"/>
    </edge>
    <edge id=":1560224186_1" function="internal">
        <lane id=":1560224186_1_0" index="0" allow="bus delivery bicycle" speed="11.11" length="18.65" shape="1500.24,680.16 1486.09,668.02"/>
    </edge>
    <edge id=":1560224186_2" function="internal">
        <lane id=":1560224186_2_0" index="0" allow="bus delivery bicycle" speed="8.78" length="17.64" shape="1500.24,680.16 1496.25,676.11 1494.24,672.27 1494.21,668.62 1496.15,665.17"/>
    </edge>
    <edge id=":1560224186_3" function="internal">
        <lane id=":1560224186_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1500.24,680.16 1499.83,678.78 1500.04,677.91 1500.86,677.55 1502.29,677.70"/>
    </edge>
    <edge id=":1560224186_4" function="internal">
        <lane id=":1560224186_4_0" index="0" allow="bus delivery bicycle" speed="7.46" length="12.44" shape="1498.56,667.27 1497.41,669.51 1497.64,672.00 1499.27,674.73 1502.29,677.70"/>
    </edge>
    <edge id=":1560224186_5" function="internal">
        <lane id=":1560224186_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.28" shape="1498.56,667.27 1489.25,678.10"/>
    </edge>
    <edge id=":1560224186_6" function="internal">
        <lane id=":1560224186_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.99" length="4.02" shape="1498.56,667.27 1495.59,669.83 1495.49,669.86"/>
    </edge>
    <edge id=":1560224186_7" function="internal">
        <lane id=":1560224186_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1498.56,667.27 1497.17,667.65"/>
    </edge>
    <edge id=":1560224186_16" function="internal">
        <lane id=":1560224186_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.99" length="10.26" shape="1495.49,669.86 1492.52,670.80 1489.35,670.20 1486.09,668.02"/>
    </edge>
    <edge id=":1560224186_17" function="internal">
        <lane id=":1560224186_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1497.17,667.65 1496.30,667.42 1495.97,666.60 1496.15,665.17"/>
    </edge>
    <edge id=":1560224186_8" function="internal">
        <lane id=":1560224186_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.49" length="9.08" shape="1488.23,665.64 1490.30,667.03 1492.31,667.41 1494.26,666.79 1496.15,665.17"/>
    </edge>
    <edge id=":1560224186_9" function="internal">
        <lane id=":1560224186_9_0" index="0" allow="bus delivery bicycle" speed="11.11" length="18.52" shape="1488.23,665.64 1502.29,677.70"/>
    </edge>
    <edge id=":1560224186_10" function="internal">
        <lane id=":1560224186_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.08" length="14.16" shape="1488.23,665.64 1490.76,668.63 1491.77,671.70 1491.26,674.86 1489.25,678.10"/>
    </edge>
    <edge id=":1560224186_11" function="internal">
        <lane id=":1560224186_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1488.23,665.64 1488.59,667.04 1488.35,667.90 1487.52,668.23 1486.09,668.02"/>
    </edge>
    <edge id=":1560224186_12" function="internal">
        <lane id=":1560224186_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.61" length="4.87" shape="1486.80,676.04 1488.09,673.96 1488.40,671.93 1488.28,671.57"/>
    </edge>
    <edge id=":1560224186_13" function="internal">
        <lane id=":1560224186_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.34" shape="1486.80,676.04 1496.15,665.17"/>
    </edge>
    <edge id=":1560224186_14" function="internal">
        <lane id=":1560224186_14_0" index="0" allow="bus delivery bicycle" speed="8.86" length="3.59" shape="1486.80,676.04 1489.64,673.84"/>
    </edge>
    <edge id=":1560224186_15" function="internal">
        <lane id=":1560224186_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1486.80,676.04 1488.19,675.64"/>
    </edge>
    <edge id=":1560224186_18" function="internal">
        <lane id=":1560224186_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.61" length="4.24" shape="1488.28,671.57 1487.73,669.95 1486.09,668.02"/>
    </edge>
    <edge id=":1560224186_19" function="internal">
        <lane id=":1560224186_19_0" index="0" allow="bus delivery bicycle" speed="8.86" length="13.95" shape="1489.64,673.84 1489.86,673.67 1493.46,673.16 1497.60,674.50 1502.29,677.70"/>
    </edge>
    <edge id=":1560224186_20" function="internal">
        <lane id=":1560224186_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1488.19,675.64 1489.06,675.85 1489.41,676.67 1489.25,678.10"/>
    </edge>
    <edge id=":1560224186_c0" function="crossing" crossingEdges="-142575674#2 142575674#2">
        <lane id=":1560224186_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1493.63,665.62 1498.45,669.83" outlineShape="1494.95,664.11 1499.77,668.33 1497.13,671.34 1492.32,667.12 1490.95,665.47 1491.26,665.61 1492.21,665.71 1493.14,665.50 1494.06,664.96"/>
    </edge>
    <edge id=":1560224186_c1" function="crossing" crossingEdges="142575688#0 -142575688#0">
        <lane id=":1560224186_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1486.51,670.54 1490.79,665.79" outlineShape="1485.02,669.21 1489.30,664.45 1489.37,664.37 1490.29,665.19 1491.26,665.61 1492.21,665.71 1493.14,665.50 1493.43,665.33 1492.28,667.12 1488.00,671.88 1486.53,673.32 1486.65,673.02 1486.71,672.05 1486.46,671.09 1485.90,670.14"/>
    </edge>
    <edge id=":1560224186_c2" function="crossing" crossingEdges="142575674#3 -142575674#5">
        <lane id=":1560224186_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1491.76,677.61 1486.87,673.48" outlineShape="1490.47,679.13 1485.58,675.00 1486.27,674.01 1486.65,673.02 1486.71,672.05 1486.46,671.09 1485.90,670.14 1485.42,669.63 1493.05,676.08"/>
    </edge>
    <edge id=":1560224186_w0" function="walkingarea">
        <lane id=":1560224186_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.86" width="4.00" shape="1493.05,676.08 1490.47,679.13 1492.00,680.43 1499.22,681.39 1501.27,678.93 1503.32,676.47 1504.15,675.31 1503.63,673.38 1501.27,669.64 1499.77,668.33 1497.13,671.34"/>
    </edge>
    <edge id=":1560224186_w1" function="walkingarea">
        <lane id=":1560224186_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1494.95,664.11 1493.45,662.79 1490.64,662.96 1489.30,664.45 1490.29,665.19 1491.26,665.61 1492.21,665.71 1493.14,665.50 1494.06,664.96"/>
    </edge>
    <edge id=":1560224186_w2" function="walkingarea">
        <lane id=":1560224186_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.39" width="4.00" shape="1485.02,669.21 1483.69,670.69 1484.05,673.71 1485.58,675.00 1486.27,674.01 1486.65,673.02 1486.71,672.05 1486.46,671.09 1485.90,670.14"/>
    </edge>
    <edge id=":1560224207_0" function="internal">
        <lane id=":1560224207_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.10" length="11.25" shape="1652.01,677.60 1654.10,679.88 1654.93,682.27 1654.50,684.76 1652.80,687.35"/>
    </edge>
    <edge id=":1560224207_1" function="internal">
        <lane id=":1560224207_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1652.01,677.60 1652.43,678.97"/>
    </edge>
    <edge id=":1560224207_4" function="internal">
        <lane id=":1560224207_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1652.43,678.97 1652.23,679.85 1651.42,680.21 1649.98,680.07"/>
    </edge>
    <edge id=":1560224207_2" function="internal">
        <lane id=":1560224207_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="5.36" length="5.95" shape="1650.40,685.23 1651.30,683.86 1651.53,682.54 1651.09,681.28 1649.98,680.07"/>
    </edge>
    <edge id=":1560224207_3" function="internal">
        <lane id=":1560224207_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.30" shape="1650.40,685.23 1651.66,684.90"/>
    </edge>
    <edge id=":1560224207_5" function="internal">
        <lane id=":1560224207_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.37" shape="1651.66,684.90 1651.79,684.86 1652.66,685.09 1652.99,685.92 1652.80,687.35"/>
    </edge>
    <edge id=":1560224207_c0" function="crossing" crossingEdges="142575656#7 -142575656#7">
        <lane id=":1560224207_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1650.51,682.57 1654.57,677.63" outlineShape="1648.97,681.30 1653.03,676.36 1657.05,677.77 1656.64,677.13 1654.30,674.81 1653.09,676.28 1656.12,678.90 1652.06,683.84 1649.20,684.17 1649.57,683.66 1649.78,683.16 1649.83,682.68 1649.70,682.21 1649.42,681.75"/>
    </edge>
    <edge id=":1560224207_c1" function="crossing" crossingEdges="-142575704#1 142575704#1">
        <lane id=":1560224207_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1655.32,686.91 1650.52,682.67" outlineShape="1654.00,688.41 1649.20,684.17 1648.97,681.30 1647.70,682.85 1649.12,684.11 1651.84,681.17 1656.64,685.41 1656.12,684.95 1655.57,686.26"/>
    </edge>
    <edge id=":1560224207_w0" function="walkingarea">
        <lane id=":1560224207_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.36" width="4.00" shape="1654.00,688.41 1655.50,689.73 1657.44,687.07 1658.53,684.48 1658.76,681.96 1658.13,679.51 1656.64,677.13 1654.30,674.81 1653.03,676.36 1654.92,678.23 1656.12,680.15 1656.63,682.13 1656.45,684.17 1655.57,686.26"/>
    </edge>
    <edge id=":1560224207_w1" function="walkingarea">
        <lane id=":1560224207_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.76" width="4.00" shape="1648.97,681.30 1647.70,682.85 1649.20,684.17 1649.57,683.66 1649.78,683.16 1649.83,682.68 1649.70,682.21 1649.42,681.75"/>
    </edge>
    <edge id=":1560224383_0" function="internal">
        <lane id=":1560224383_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.72" length="9.27" shape="1561.28,791.12 1559.63,793.44 1558.95,795.59 1559.22,797.56 1560.46,799.35"/>
    </edge>
    <edge id=":1560224383_1" function="internal">
        <lane id=":1560224383_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1561.28,791.12 1559.88,791.49 1559.02,791.26 1558.68,790.43 1558.88,789.00"/>
    </edge>
    <edge id=":1560224383_2" function="internal">
        <lane id=":1560224383_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.21" length="4.31" shape="1551.69,790.77 1553.28,791.76 1555.01,791.79 1555.64,791.48"/>
    </edge>
    <edge id=":1560224383_3" function="internal">
        <lane id=":1560224383_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="12.24" shape="1551.69,790.77 1560.46,799.35"/>
        <lane id=":1560224383_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="12.24" shape="1549.47,793.07 1558.21,801.62"/>
    </edge>
    <edge id=":1560224383_5" function="internal">
        <lane id=":1560224383_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.21" length="4.12" shape="1555.64,791.48 1556.87,790.87 1558.88,789.00"/>
    </edge>
    <edge id=":1560224383_c0" function="crossing" crossingEdges="142575704#0 -142575704#0">
        <lane id=":1560224383_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1556.35,789.44 1561.15,793.68" outlineShape="1557.68,787.94 1562.48,792.18 1561.55,793.37 1560.93,794.49 1560.63,795.53 1560.63,795.88 1554.20,790.21 1554.94,790.08 1555.79,789.66 1556.70,788.95"/>
    </edge>
    <edge id=":1560224383_w0" function="walkingarea">
        <lane id=":1560224383_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.45" width="4.00" shape="1561.58,798.21 1563.70,796.08 1563.98,793.50 1562.48,792.18 1561.55,793.37 1560.93,794.49 1560.63,795.53 1560.63,796.50 1560.95,797.39"/>
    </edge>
    <edge id=":1560224383_w1" function="walkingarea">
        <lane id=":1560224383_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.74" width="4.00" shape="1557.68,787.94 1556.18,786.62 1554.89,787.46 1552.80,789.62 1553.45,790.06 1554.16,790.22 1554.94,790.08 1555.79,789.66 1556.70,788.95"/>
    </edge>
    <edge id=":1560224385_0" function="internal">
        <lane id=":1560224385_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="4.58" shape="1527.40,799.54 1524.22,796.26"/>
        <lane id=":1560224385_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="4.58" shape="1529.70,797.31 1526.50,794.02"/>
    </edge>
    <edge id=":1560224385_c0" function="crossing" crossingEdges="670062907#5">
        <lane id=":1560224385_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1529.26,794.56 1524.66,799.01" outlineShape="1530.66,795.99 1526.06,800.44 1523.27,797.57 1527.87,793.12"/>
    </edge>
    <edge id=":1560224385_w0" function="walkingarea">
        <lane id=":1560224385_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="1523.08,797.38 1520.94,799.48 1524.10,802.73 1526.25,800.65 1526.06,800.44 1523.27,797.57"/>
    </edge>
    <edge id=":1560224385_w1" function="walkingarea">
        <lane id=":1560224385_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.26" width="4.00" shape="1527.87,793.12 1530.66,795.99 1530.98,794.60 1529.65,793.11"/>
    </edge>
    <edge id=":1560224389_0" function="internal">
        <lane id=":1560224389_0_0" index="0" allow="bus delivery bicycle" speed="5.96" length="7.53" shape="1376.74,811.11 1374.81,809.57 1373.08,808.85 1371.54,808.96 1370.19,809.90"/>
    </edge>
    <edge id=":1560224389_1" function="internal">
        <lane id=":1560224389_1_0" index="0" allow="bus delivery bicycle" speed="7.60" length="12.67" shape="1376.74,811.11 1374.24,808.11 1373.13,805.27 1373.40,802.58 1375.06,800.06"/>
    </edge>
    <edge id=":1560224389_2" function="internal">
        <lane id=":1560224389_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1376.74,811.11 1376.44,809.70 1376.70,808.85 1377.55,808.55 1378.96,808.80"/>
    </edge>
    <edge id=":1560224389_3" function="internal">
        <lane id=":1560224389_3_0" index="0" allow="bus delivery bicycle" speed="6.01" length="7.55" shape="1377.37,802.27 1376.54,803.65 1376.52,805.20 1377.33,806.92 1378.96,808.80"/>
    </edge>
    <edge id=":1560224389_4" function="internal">
        <lane id=":1560224389_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.47" shape="1377.37,802.27 1370.19,809.90"/>
    </edge>
    <edge id=":1560224389_5" function="internal">
        <lane id=":1560224389_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1377.37,802.27 1375.96,802.59"/>
    </edge>
    <edge id=":1560224389_9" function="internal">
        <lane id=":1560224389_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1375.96,802.59 1375.11,802.32 1374.81,801.48 1375.06,800.06"/>
    </edge>
    <edge id=":1560224389_6" function="internal">
        <lane id=":1560224389_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.53" shape="1367.84,807.73 1375.06,800.06"/>
    </edge>
    <edge id=":1560224389_7" function="internal">
        <lane id=":1560224389_7_0" index="0" allow="bus delivery bicycle" speed="7.56" length="3.23" shape="1367.84,807.73 1370.30,805.88 1370.45,805.86"/>
    </edge>
    <edge id=":1560224389_8" function="internal">
        <lane id=":1560224389_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1367.84,807.73 1369.24,807.39"/>
    </edge>
    <edge id=":1560224389_10" function="internal">
        <lane id=":1560224389_10_0" index="0" allow="bus delivery bicycle" speed="7.56" length="9.52" shape="1370.45,805.86 1372.98,805.44 1375.87,806.42 1378.96,808.80"/>
    </edge>
    <edge id=":1560224389_11" function="internal">
        <lane id=":1560224389_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1369.24,807.39 1370.10,807.64 1370.42,808.47 1370.19,809.90"/>
    </edge>
    <edge id=":1560224389_c0" function="crossing" crossingEdges="-52081075#2 52081075#0">
        <lane id=":1560224389_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1372.52,800.39 1377.14,804.83" outlineShape="1373.91,798.95 1378.52,803.38 1375.75,806.27 1371.14,801.83 1373.84,798.88 1372.47,797.56 1369.72,800.48"/>
    </edge>
    <edge id=":1560224389_w0" function="walkingarea">
        <lane id=":1560224389_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.93" width="4.00" shape="1371.37,810.98 1372.84,812.34 1375.63,812.26 1377.85,809.96 1380.08,807.65 1379.97,804.77 1378.52,803.38 1375.75,806.27"/>
    </edge>
    <edge id=":1560224389_w1" function="walkingarea">
        <lane id=":1560224389_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.15" width="4.00" shape="1371.14,801.83 1373.91,798.95 1372.47,797.56 1365.20,805.29 1366.66,806.64"/>
    </edge>
    <edge id=":1560224468_0" function="internal">
        <lane id=":1560224468_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.00" shape="1586.56,825.22 1590.11,828.74"/>
        <lane id=":1560224468_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.00" shape="1584.30,827.50 1587.86,831.02"/>
    </edge>
    <edge id=":1560224468_c0" function="crossing" crossingEdges="143308542#14">
        <lane id=":1560224468_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1584.95,830.39 1589.46,825.85" outlineShape="1583.53,828.98 1588.04,824.44 1590.88,827.26 1586.38,831.80"/>
    </edge>
    <edge id=":1560224468_w0" function="walkingarea">
        <lane id=":1560224468_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.61" width="4.00" shape="1591.24,827.61 1593.35,825.48 1589.80,821.96 1587.68,824.09 1588.04,824.44 1590.88,827.26"/>
    </edge>
    <edge id=":1560224468_w1" function="walkingarea">
        <lane id=":1560224468_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.54" width="4.00" shape="1586.38,831.80 1583.53,828.98 1583.13,830.77 1584.57,832.16"/>
    </edge>
    <edge id=":1560224485_0" function="internal">
        <lane id=":1560224485_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="12.51" shape="1345.34,836.82 1336.77,845.93"/>
    </edge>
    <edge id=":1560224485_1" function="internal">
        <lane id=":1560224485_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.55" length="3.24" shape="1345.34,836.82 1342.86,838.68 1342.72,838.70"/>
    </edge>
    <edge id=":1560224485_2" function="internal">
        <lane id=":1560224485_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1345.34,836.82 1343.94,837.16"/>
    </edge>
    <edge id=":1560224485_9" function="internal">
        <lane id=":1560224485_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.55" length="9.56" shape="1342.72,838.70 1340.18,839.11 1337.29,838.12 1334.20,835.71"/>
    </edge>
    <edge id=":1560224485_10" function="internal">
        <lane id=":1560224485_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1343.94,837.16 1343.08,836.91 1342.76,836.07 1342.99,834.65"/>
    </edge>
    <edge id=":1560224485_3" function="internal">
        <lane id=":1560224485_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="5.95" length="7.55" shape="1336.44,833.42 1338.36,834.98 1340.09,835.70 1341.63,835.59 1342.99,834.65"/>
    </edge>
    <edge id=":1560224485_4" function="internal">
        <lane id=":1560224485_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.05" length="14.23" shape="1336.44,833.42 1338.84,836.53 1339.69,839.65 1339.00,842.79 1336.77,845.93"/>
    </edge>
    <edge id=":1560224485_5" function="internal">
        <lane id=":1560224485_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1336.44,833.42 1336.73,834.83 1336.46,835.68 1335.61,835.97 1334.20,835.71"/>
    </edge>
    <edge id=":1560224485_6" function="internal">
        <lane id=":1560224485_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.57" length="4.87" shape="1334.45,843.73 1335.87,841.72 1336.30,839.71 1336.21,839.37"/>
    </edge>
    <edge id=":1560224485_7" function="internal">
        <lane id=":1560224485_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="12.46" shape="1334.45,843.73 1342.99,834.65"/>
    </edge>
    <edge id=":1560224485_8" function="internal">
        <lane id=":1560224485_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1334.45,843.73 1335.86,843.41"/>
    </edge>
    <edge id=":1560224485_11" function="internal">
        <lane id=":1560224485_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.57" length="4.26" shape="1336.21,839.37 1335.75,837.71 1334.20,835.71"/>
    </edge>
    <edge id=":1560224485_12" function="internal">
        <lane id=":1560224485_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1335.86,843.41 1336.71,843.67 1337.02,844.51 1336.77,845.93"/>
    </edge>
    <edge id=":1560224485_c0" function="crossing" crossingEdges="-52081075#3 52081075#3">
        <lane id=":1560224485_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1340.45,835.03 1345.16,839.38" outlineShape="1341.81,833.56 1346.51,837.91 1345.24,842.18 1347.98,839.26 1346.51,837.91 1343.80,840.84 1339.10,836.50 1338.86,833.36 1339.30,833.66 1340.05,834.00 1340.72,834.09 1341.31,833.95"/>
    </edge>
    <edge id=":1560224485_c1" function="crossing" crossingEdges="142575689 -142575689">
        <lane id=":1560224485_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1334.51,838.25 1338.99,833.68" outlineShape="1333.08,836.85 1337.56,832.28 1338.47,833.09 1339.30,833.66 1340.05,834.00 1340.72,834.09 1341.31,833.95 1341.81,833.56 1340.41,835.08 1335.94,839.65 1334.36,840.99 1334.49,840.70 1334.61,839.74 1334.42,838.78 1333.91,837.81"/>
    </edge>
    <edge id=":1560224485_c2" function="crossing" crossingEdges="52081075#4 -52081075#4">
        <lane id=":1560224485_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1339.31,845.59 1334.67,841.17" outlineShape="1337.93,847.04 1333.29,842.62 1333.22,842.55 1333.29,842.62 1334.05,841.66 1334.49,840.70 1334.61,839.74 1334.42,838.78 1333.91,837.81 1333.27,837.07 1340.69,844.14"/>
    </edge>
    <edge id=":1560224485_w0" function="walkingarea">
        <lane id=":1560224485_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.79" width="4.00" shape="1340.69,844.14 1337.93,847.04 1339.37,848.42 1347.98,839.26 1346.51,837.91 1343.80,840.84"/>
    </edge>
    <edge id=":1560224485_w1" function="walkingarea">
        <lane id=":1560224485_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="1341.81,833.56 1340.34,832.21 1337.56,832.28 1338.47,833.09 1339.30,833.66 1340.05,834.00 1340.72,834.09 1341.31,833.95"/>
    </edge>
    <edge id=":1560224485_w2" function="walkingarea">
        <lane id=":1560224485_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="1333.08,836.85 1331.68,838.28 1331.85,841.24 1333.29,842.62 1334.05,841.66 1334.49,840.70 1334.61,839.74 1334.42,838.78 1333.91,837.81"/>
    </edge>
    <edge id=":1560224497_0" function="internal">
        <lane id=":1560224497_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.02" shape="1573.55,844.97 1569.95,841.46"/>
        <lane id=":1560224497_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.02" shape="1575.78,842.67 1572.19,839.17"/>
    </edge>
    <edge id=":1560224497_c0" function="crossing" crossingEdges="670062907#3">
        <lane id=":1560224497_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1575.09,839.77 1570.64,844.36" outlineShape="1576.53,841.17 1572.07,845.76 1569.20,842.97 1573.66,838.38"/>
    </edge>
    <edge id=":1560224497_w0" function="walkingarea">
        <lane id=":1560224497_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.63" width="4.00" shape="1568.83,842.60 1566.73,844.74 1570.35,848.27 1572.44,846.11 1572.07,845.76 1569.20,842.97"/>
    </edge>
    <edge id=":1560224497_w1" function="walkingarea">
        <lane id=":1560224497_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.59" width="4.00" shape="1573.66,838.38 1576.53,841.17 1576.95,839.50 1575.65,837.99"/>
    </edge>
    <edge id=":1560224501_0" function="internal">
        <lane id=":1560224501_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.00" shape="1604.59,843.10 1608.14,846.62"/>
        <lane id=":1560224501_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.00" shape="1602.33,845.37 1605.89,848.90"/>
    </edge>
    <edge id=":1560224501_w0" function="walkingarea">
        <lane id=":1560224501_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.28" width="3.00" shape="1609.27,845.48 1611.38,843.35 1611.38,841.26 1609.99,839.82 1607.83,839.83 1605.71,841.96"/>
    </edge>
    <edge id=":1560224502_0" function="internal">
        <lane id=":1560224502_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="6.68" shape="1428.44,860.77 1423.54,856.22"/>
    </edge>
    <edge id=":1560224502_1" function="internal">
        <lane id=":1560224502_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="1.44" shape="1428.44,860.77 1428.02,859.38"/>
    </edge>
    <edge id=":1560224502_4" function="internal">
        <lane id=":1560224502_4_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="3.23" shape="1428.02,859.38 1428.23,858.51 1429.04,858.15 1430.48,858.30"/>
    </edge>
    <edge id=":1560224502_2" function="internal">
        <lane id=":1560224502_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="6.44" shape="1425.76,853.92 1430.48,858.30"/>
    </edge>
    <edge id=":1560224502_3" function="internal">
        <lane id=":1560224502_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="1.44" shape="1425.76,853.92 1426.07,855.33"/>
    </edge>
    <edge id=":1560224502_5" function="internal">
        <lane id=":1560224502_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="3.23" shape="1426.07,855.33 1425.80,856.18 1424.96,856.48 1423.54,856.22"/>
    </edge>
    <edge id=":1560224502_w0" function="walkingarea">
        <lane id=":1560224502_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.93" width="6.40" shape="1427.42,862.00 1431.50,857.07 1426.87,852.76 1422.43,857.37 1422.87,857.98 1422.87,858.23 1422.74,858.43 1422.46,858.59 1422.04,858.70 1422.43,860.67 1424.19,860.57 1425.04,860.73 1425.86,861.02 1426.65,861.44"/>
    </edge>
    <edge id=":1560592828_0" function="internal">
        <lane id=":1560592828_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.49" shape="1338.00,691.97 1328.35,702.78"/>
    </edge>
    <edge id=":1560592828_1" function="internal">
        <lane id=":1560592828_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.97" length="4.16" shape="1338.00,691.97 1334.99,694.54 1334.80,694.60"/>
    </edge>
    <edge id=":1560592828_2" function="internal">
        <lane id=":1560592828_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1338.00,691.97 1336.61,692.34"/>
    </edge>
    <edge id=":1560592828_9" function="internal">
        <lane id=":1560592828_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.97" length="10.24" shape="1334.80,694.60 1331.89,695.50 1328.72,694.84 1325.48,692.58"/>
    </edge>
    <edge id=":1560592828_10" function="internal">
        <lane id=":1560592828_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1336.61,692.34 1335.75,692.12 1335.41,691.29 1335.60,689.86"/>
    </edge>
    <edge id=":1560592828_3" function="internal">
        <lane id=":1560592828_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.47" length="9.13" shape="1327.66,690.24 1329.72,691.68 1331.73,692.09 1333.69,691.49 1335.60,689.86"/>
    </edge>
    <edge id=":1560592828_4" function="internal">
        <lane id=":1560592828_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.07" length="14.27" shape="1327.66,690.24 1330.15,693.31 1331.09,696.42 1330.49,699.58 1328.35,702.78"/>
    </edge>
    <edge id=":1560592828_5" function="internal">
        <lane id=":1560592828_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1327.66,690.24 1327.99,691.64 1327.74,692.50 1326.90,692.81 1325.48,692.58"/>
    </edge>
    <edge id=":1560592828_6" function="internal">
        <lane id=":1560592828_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.59" length="4.92" shape="1325.97,700.63 1327.34,698.59 1327.71,696.56 1327.59,696.17"/>
    </edge>
    <edge id=":1560592828_7" function="internal">
        <lane id=":1560592828_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.45" shape="1325.97,700.63 1335.60,689.86"/>
    </edge>
    <edge id=":1560592828_8" function="internal">
        <lane id=":1560592828_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1325.97,700.63 1327.37,700.28"/>
    </edge>
    <edge id=":1560592828_11" function="internal">
        <lane id=":1560592828_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.59" length="4.25" shape="1327.59,696.17 1327.09,694.56 1325.48,692.58"/>
    </edge>
    <edge id=":1560592828_12" function="internal">
        <lane id=":1560592828_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1327.37,700.28 1328.23,700.52 1328.56,701.35 1328.35,702.78"/>
    </edge>
    <edge id=":1560592828_c0" function="crossing" crossingEdges="24733698#1 -24733698#1">
        <lane id=":1560592828_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1333.08,690.30 1337.88,694.53" outlineShape="1334.40,688.80 1339.20,693.03 1338.04,697.34 1340.70,694.36 1339.28,693.10 1336.56,696.03 1331.76,691.80 1330.41,690.14 1330.70,690.27 1331.65,690.39 1332.58,690.18 1333.50,689.65"/>
    </edge>
    <edge id=":1560592828_c1" function="crossing" crossingEdges="71028777#0 -71028777#0">
        <lane id=":1560592828_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1325.84,695.11 1330.22,690.44" outlineShape="1324.38,693.75 1328.75,689.07 1329.74,689.83 1330.70,690.27 1331.65,690.39 1332.58,690.18 1332.86,690.02 1331.68,691.80 1327.30,696.48 1325.81,697.88 1325.93,697.60 1326.02,696.63 1325.79,695.67 1325.25,694.70"/>
    </edge>
    <edge id=":1560592828_c2" function="crossing" crossingEdges="-24733698#0 24733698#0">
        <lane id=":1560592828_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1330.87,702.37 1326.13,698.07" outlineShape="1329.53,703.85 1324.79,699.56 1324.71,699.49 1324.79,699.56 1325.52,698.58 1325.93,697.60 1326.02,696.63 1325.79,695.67 1325.25,694.70 1324.62,694.00 1332.22,700.89 1329.61,703.92 1331.01,705.20 1340.70,694.36 1339.20,693.03 1336.56,696.03 1332.22,700.89"/>
    </edge>
    <edge id=":1560592828_w0" function="walkingarea">
        <lane id=":1560592828_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.11" width="4.00" shape="1332.22,700.89 1329.53,703.85 1331.01,705.20 1340.70,694.36 1339.20,693.03 1336.56,696.03"/>
    </edge>
    <edge id=":1560592828_w1" function="walkingarea">
        <lane id=":1560592828_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="1334.40,688.80 1332.90,687.48 1330.12,687.61 1328.75,689.07 1329.74,689.83 1330.70,690.27 1331.65,690.39 1332.58,690.18 1333.50,689.65"/>
    </edge>
    <edge id=":1560592828_w2" function="walkingarea">
        <lane id=":1560592828_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="1324.38,693.75 1323.02,695.21 1323.31,698.21 1324.79,699.56 1325.52,698.58 1325.93,697.60 1326.02,696.63 1325.79,695.67 1325.25,694.70"/>
    </edge>
    <edge id=":1568241433_0" function="internal">
        <lane id=":1568241433_0_0" index="0" allow="bus delivery bicycle" speed="5.98" length="7.42" shape="1543.37,535.87 1541.36,534.47 1539.61,533.86 1538.09,534.03 1536.82,534.99"/>
    </edge>
    <edge id=":1568241433_1" function="internal">
        <lane id=":1568241433_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1543.37,535.87 1542.96,534.48 1543.17,533.61 1543.99,533.26 1545.43,533.42"/>
    </edge>
    <edge id=":1568241433_2" function="internal">
        <lane id=":1568241433_2_0" index="0" allow="bus delivery bicycle" speed="7.57" length="12.52" shape="1534.39,532.91 1536.71,531.03 1539.33,530.48 1542.23,531.28 1545.43,533.42"/>
    </edge>
    <edge id=":1568241433_3" function="internal">
        <lane id=":1568241433_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1534.39,532.91 1535.77,532.52 1536.64,532.73 1536.99,533.55 1536.82,534.99"/>
    </edge>
    <edge id=":1568241433_w0" function="walkingarea">
        <lane id=":1568241433_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.12" width="3.20" shape="1538.04,536.03 1539.56,537.32 1542.34,537.09 1544.40,534.64 1546.46,532.19 1531.65,530.57 1533.17,531.87"/>
    </edge>
    <edge id=":1568241535_0" function="internal">
        <lane id=":1568241535_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.21" shape="1533.62,581.44 1525.89,574.77"/>
    </edge>
    <edge id=":1568241535_1" function="internal">
        <lane id=":1568241535_1_0" index="0" allow="bus delivery bicycle" speed="7.65" length="2.94" shape="1533.62,581.44 1531.82,579.11"/>
    </edge>
    <edge id=":1568241535_2" function="internal">
        <lane id=":1568241535_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1533.62,581.44 1533.26,580.04"/>
    </edge>
    <edge id=":1568241535_9" function="internal">
        <lane id=":1568241535_9_0" index="0" allow="bus delivery bicycle" speed="7.65" length="9.59" shape="1531.82,579.11 1531.34,576.48 1532.16,573.55 1534.29,570.32"/>
    </edge>
    <edge id=":1568241535_10" function="internal">
        <lane id=":1568241535_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1533.26,580.04 1533.49,579.18 1534.32,578.84 1535.75,579.04"/>
    </edge>
    <edge id=":1568241535_3" function="internal">
        <lane id=":1568241535_3_0" index="0" allow="bus delivery bicycle" speed="6.08" length="7.53" shape="1536.76,572.36 1535.34,574.42 1534.70,576.22 1534.83,577.76 1535.75,579.04"/>
    </edge>
    <edge id=":1568241535_4" function="internal">
        <lane id=":1568241535_4_0" index="0" allow="bus delivery bicycle" speed="7.57" length="12.66" shape="1536.76,572.36 1533.97,575.06 1531.23,576.37 1528.54,576.27 1525.89,574.77"/>
    </edge>
    <edge id=":1568241535_5" function="internal">
        <lane id=":1568241535_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1536.76,572.36 1535.38,572.77 1534.51,572.57 1534.15,571.75 1534.29,570.32"/>
    </edge>
    <edge id=":1568241535_6" function="internal">
        <lane id=":1568241535_6_0" index="0" allow="bus delivery bicycle" speed="5.98" length="7.50" shape="1527.94,572.32 1529.38,573.07 1530.92,572.98 1532.56,572.07 1534.29,570.32"/>
    </edge>
    <edge id=":1568241535_7" function="internal">
        <lane id=":1568241535_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.30" shape="1527.94,572.32 1535.75,579.04"/>
    </edge>
    <edge id=":1568241535_8" function="internal">
        <lane id=":1568241535_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1527.94,572.32 1528.35,573.70"/>
    </edge>
    <edge id=":1568241535_11" function="internal">
        <lane id=":1568241535_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1528.35,573.70 1528.14,574.58 1527.32,574.93 1525.89,574.77"/>
    </edge>
    <edge id=":1568241535_c0" function="crossing" crossingEdges="-142575656#11 142575656#11">
        <lane id=":1568241535_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1535.31,576.52 1531.06,581.31" outlineShape="1536.81,577.84 1532.56,582.63 1529.57,579.98 1533.81,575.19"/>
    </edge>
    <edge id=":1568241535_w0" function="walkingarea">
        <lane id=":1568241535_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.86" width="4.00" shape="1524.86,576.00 1523.58,577.54 1531.23,584.13 1532.56,582.63 1529.57,579.98"/>
    </edge>
    <edge id=":1568241535_w1" function="walkingarea">
        <lane id=":1568241535_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.93" width="4.00" shape="1533.81,575.19 1536.81,577.84 1538.13,576.35 1538.00,573.38 1535.53,571.34 1533.06,569.30 1530.25,569.56 1528.97,571.09"/>
    </edge>
    <edge id=":1568241572_0" function="internal">
        <lane id=":1568241572_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1608.23,593.75 1609.63,593.39 1610.49,593.63 1610.82,594.46 1610.61,595.89"/>
    </edge>
    <edge id=":1568241573_0" function="internal">
        <lane id=":1568241573_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.21" shape="1586.98,627.72 1579.13,621.18"/>
    </edge>
    <edge id=":1568241573_1" function="internal">
        <lane id=":1568241573_1_0" index="0" allow="bus delivery bicycle" speed="7.55" length="3.09" shape="1586.98,627.72 1585.03,625.32"/>
    </edge>
    <edge id=":1568241573_2" function="internal">
        <lane id=":1568241573_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1586.98,627.72 1586.59,626.33"/>
    </edge>
    <edge id=":1568241573_9" function="internal">
        <lane id=":1568241573_9_0" index="0" allow="bus delivery bicycle" speed="7.55" length="9.68" shape="1585.03,625.32 1584.50,622.65 1585.38,619.73 1587.66,616.55"/>
    </edge>
    <edge id=":1568241573_10" function="internal">
        <lane id=":1568241573_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1586.59,626.33 1586.80,625.46 1587.63,625.11 1589.06,625.29"/>
    </edge>
    <edge id=":1568241573_3" function="internal">
        <lane id=":1568241573_3_0" index="0" allow="bus delivery bicycle" speed="5.96" length="7.54" shape="1590.04,618.69 1588.56,620.68 1587.90,622.44 1588.07,623.97 1589.06,625.29"/>
    </edge>
    <edge id=":1568241573_4" function="internal">
        <lane id=":1568241573_4_0" index="0" allow="bus delivery bicycle" speed="7.70" length="12.52" shape="1590.04,618.69 1587.14,621.30 1584.36,622.58 1581.69,622.54 1579.13,621.18"/>
    </edge>
    <edge id=":1568241573_5" function="internal">
        <lane id=":1568241573_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1590.04,618.69 1588.64,619.05 1587.78,618.81 1587.45,617.98 1587.66,616.55"/>
    </edge>
    <edge id=":1568241573_6" function="internal">
        <lane id=":1568241573_6_0" index="0" allow="bus delivery bicycle" speed="6.14" length="7.60" shape="1581.15,618.69 1582.55,619.36 1584.10,619.23 1585.80,618.29 1587.66,616.55"/>
    </edge>
    <edge id=":1568241573_7" function="internal">
        <lane id=":1568241573_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.30" shape="1581.15,618.69 1589.06,625.29"/>
    </edge>
    <edge id=":1568241573_8" function="internal">
        <lane id=":1568241573_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1581.15,618.69 1581.58,620.07"/>
    </edge>
    <edge id=":1568241573_11" function="internal">
        <lane id=":1568241573_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1581.58,620.07 1581.39,620.94 1580.57,621.31 1579.13,621.18"/>
    </edge>
    <edge id=":1568241573_c0" function="crossing" crossingEdges="-142575656#8 142575656#8">
        <lane id=":1568241573_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1588.58,622.77 1584.42,627.63" outlineShape="1590.10,624.07 1585.94,628.93 1582.90,626.33 1587.06,621.47 1590.17,624.00 1591.40,622.55 1591.22,619.77 1588.85,617.62 1586.47,615.48 1583.41,615.89 1582.15,617.44 1587.06,621.47"/>
    </edge>
    <edge id=":1568241573_w0" function="walkingarea">
        <lane id=":1568241573_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.86" width="4.00" shape="1578.13,622.42 1576.87,623.97 1584.63,630.45 1585.94,628.93 1582.90,626.33"/>
    </edge>
    <edge id=":1568241573_w1" function="walkingarea">
        <lane id=":1568241573_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.94" width="4.00" shape="1587.06,621.47 1590.10,624.07 1591.40,622.55 1591.22,619.77 1588.85,617.62 1586.47,615.48 1583.41,615.89 1582.15,617.44"/>
    </edge>
    <edge id=":1568241634_0" function="internal">
        <lane id=":1568241634_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1195.22,707.99 1194.86,706.59 1195.10,705.73 1195.93,705.40 1197.36,705.61"/>
    </edge>
    <edge id=":1704693673_w0" function="walkingarea">
        <lane id=":1704693673_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.30" width="2.00" shape="1620.08,873.23 1618.62,871.86 1618.42,872.08 1619.88,873.44"/>
    </edge>
    <edge id=":2531797968_0" function="internal">
        <lane id=":2531797968_0_0" index="0" allow="bus delivery bicycle" speed="6.07" length="7.58" shape="1408.48,600.22 1407.07,599.50 1405.51,599.59 1403.82,600.51 1401.99,602.24"/>
    </edge>
    <edge id=":2531797968_1" function="internal">
        <lane id=":2531797968_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.40" shape="1408.48,600.22 1400.53,593.51"/>
    </edge>
    <edge id=":2531797968_2" function="internal">
        <lane id=":2531797968_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1408.48,600.22 1408.08,598.84"/>
    </edge>
    <edge id=":2531797968_9" function="internal">
        <lane id=":2531797968_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1408.08,598.84 1408.29,597.97 1409.11,597.62 1410.54,597.78"/>
    </edge>
    <edge id=":2531797968_3" function="internal">
        <lane id=":2531797968_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.41" shape="1402.59,591.06 1410.54,597.78"/>
    </edge>
    <edge id=":2531797968_4" function="internal">
        <lane id=":2531797968_4_0" index="0" allow="bus delivery bicycle" speed="7.55" length="3.09" shape="1402.59,591.06 1404.56,593.45"/>
    </edge>
    <edge id=":2531797968_5" function="internal">
        <lane id=":2531797968_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1402.59,591.06 1402.99,592.45"/>
    </edge>
    <edge id=":2531797968_10" function="internal">
        <lane id=":2531797968_10_0" index="0" allow="bus delivery bicycle" speed="7.55" length="9.69" shape="1404.56,593.45 1405.11,596.11 1404.25,599.04 1401.99,602.24"/>
    </edge>
    <edge id=":2531797968_11" function="internal">
        <lane id=":2531797968_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1402.99,592.45 1402.78,593.32 1401.96,593.67 1400.53,593.51"/>
    </edge>
    <edge id=":2531797968_6" function="internal">
        <lane id=":2531797968_6_0" index="0" allow="bus delivery bicycle" speed="5.96" length="7.54" shape="1399.60,600.11 1401.06,598.11 1401.71,596.35 1401.53,594.81 1400.53,593.51"/>
    </edge>
    <edge id=":2531797968_7" function="internal">
        <lane id=":2531797968_7_0" index="0" allow="bus delivery bicycle" speed="7.65" length="12.61" shape="1399.60,600.11 1402.49,597.48 1405.28,596.22 1407.96,596.32 1410.54,597.78"/>
    </edge>
    <edge id=":2531797968_8" function="internal">
        <lane id=":2531797968_8_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1399.60,600.11 1400.99,599.74 1401.86,599.98 1402.19,600.81 1401.99,602.24"/>
    </edge>
    <edge id=":2531797968_c0" function="crossing" crossingEdges="-142575688#2 142575688#2">
        <lane id=":2531797968_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1410.05,595.27 1405.92,600.15" outlineShape="1411.57,596.56 1407.44,601.44 1404.39,598.86 1408.52,593.97 1411.57,596.56"/>
    </edge>
    <edge id=":2531797968_w0" function="walkingarea">
        <lane id=":2531797968_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.95" width="4.00" shape="1399.50,594.73 1398.21,596.26 1398.40,599.04 1400.79,601.17 1403.18,603.30 1406.15,602.97 1407.44,601.44 1404.39,598.86"/>
    </edge>
    <edge id=":2531797968_w1" function="walkingarea">
        <lane id=":2531797968_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.04" width="4.00" shape="1408.52,593.97 1411.57,596.56 1412.87,595.03 1404.92,588.31 1403.63,589.84"/>
    </edge>
    <edge id=":2531797971_0" function="internal">
        <lane id=":2531797971_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1383.15,623.37 1381.76,623.74 1380.90,623.50 1380.56,622.67 1380.77,621.25"/>
    </edge>
    <edge id=":269366968_0" function="internal">
        <lane id=":269366968_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="9.03" shape="1243.75,751.67 1241.69,750.29 1239.69,749.91 1237.75,750.52 1235.86,752.14"/>
    </edge>
    <edge id=":269366968_1" function="internal">
        <lane id=":269366968_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="14.40" shape="1243.75,751.67 1233.05,742.04"/>
    </edge>
    <edge id=":269366968_2" function="internal">
        <lane id=":269366968_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1243.75,751.67 1243.39,750.28 1243.63,749.41 1244.46,749.09 1245.89,749.30"/>
    </edge>
    <edge id=":269366968_3" function="internal">
        <lane id=":269366968_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="14.40" shape="1235.19,739.66 1245.89,749.30"/>
    </edge>
    <edge id=":269366968_4" function="internal">
        <lane id=":269366968_4_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="14.21" shape="1235.19,739.66 1237.67,742.63 1238.61,745.70 1238.00,748.87 1235.86,752.14"/>
    </edge>
    <edge id=":269366968_5" function="internal">
        <lane id=":269366968_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1235.19,739.66 1235.54,741.06 1235.31,741.92 1234.47,742.25 1233.05,742.04"/>
    </edge>
    <edge id=":269366968_6" function="internal">
        <lane id=":269366968_6_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="9.09" shape="1233.46,750.02 1234.83,747.93 1235.22,745.90 1234.63,743.94 1233.05,742.04"/>
    </edge>
    <edge id=":269366968_7" function="internal">
        <lane id=":269366968_7_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="14.24" shape="1233.46,750.02 1236.43,747.48 1239.49,746.51 1242.64,747.12 1245.89,749.30"/>
    </edge>
    <edge id=":269366968_8" function="internal">
        <lane id=":269366968_8_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1233.46,750.02 1234.85,749.65 1235.72,749.88 1236.05,750.71 1235.86,752.14"/>
    </edge>
    <edge id=":269366968_w0" function="walkingarea">
        <lane id=":269366968_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.04" width="6.40" shape="1242.68,752.86 1246.96,748.11 1236.26,738.47 1231.98,743.23 1233.33,745.05 1233.53,746.00 1233.42,746.97 1233.00,747.96 1232.26,748.97 1237.07,753.19 1238.86,751.82 1239.79,751.61 1240.73,751.71 1241.70,752.13"/>
    </edge>
    <edge id=":269366969_0" function="internal">
        <lane id=":269366969_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="7.78" shape="1196.54,799.38 1195.14,797.77 1194.60,796.10 1194.91,794.37 1196.08,792.58"/>
    </edge>
    <edge id=":269366969_1" function="internal">
        <lane id=":269366969_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1196.54,799.38 1196.16,797.99 1196.38,797.12 1197.20,796.78 1198.64,796.96"/>
    </edge>
    <edge id=":269366969_2" function="internal">
        <lane id=":269366969_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.90" length="2.59" shape="1198.48,794.69 1198.09,795.29 1197.99,795.87 1198.17,796.42 1198.64,796.96"/>
    </edge>
    <edge id=":269366969_3" function="internal">
        <lane id=":269366969_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1198.48,794.69 1197.09,795.07 1196.22,794.84 1195.88,794.01 1196.08,792.58"/>
    </edge>
    <edge id=":269366969_w0" function="walkingarea">
        <lane id=":269366969_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.27" width="6.40" shape="1195.49,800.59 1199.68,795.75 1194.87,791.53 1193.05,794.69 1192.90,796.21 1193.26,797.71 1194.12,799.17"/>
    </edge>
    <edge id=":2697454308_0" function="internal">
        <lane id=":2697454308_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.56" shape="1229.67,584.82 1229.58,584.74 1229.51,584.69 1229.44,584.64 1229.34,584.57"/>
        <lane id=":2697454308_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.56" shape="1231.73,582.37 1231.57,582.24 1231.46,582.15 1231.34,582.06 1231.17,581.94"/>
    </edge>
    <edge id=":2697454308_w0" function="walkingarea">
        <lane id=":2697454308_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.13" width="3.00" shape="1228.43,585.88 1226.71,588.34 1228.64,586.05 1228.60,586.01 1228.56,585.98 1228.54,585.96 1228.51,585.94 1228.47,585.91"/>
    </edge>
    <edge id=":2697454313_w0" function="walkingarea">
        <lane id=":2697454313_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.30" width="2.00" shape="1539.37,791.55 1537.52,790.81 1537.40,791.10 1539.27,791.82"/>
    </edge>
    <edge id=":283719736_0" function="internal">
        <lane id=":283719736_0_0" index="0" allow="bus delivery bicycle" speed="6.06" length="7.54" shape="1607.62,645.27 1606.20,644.57 1604.66,644.68 1602.99,645.60 1601.20,647.34"/>
    </edge>
    <edge id=":283719736_1" function="internal">
        <lane id=":283719736_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.88" shape="1607.62,645.27 1600.81,639.58"/>
    </edge>
    <edge id=":283719736_2" function="internal">
        <lane id=":283719736_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1607.62,645.27 1607.20,643.89"/>
    </edge>
    <edge id=":283719736_9" function="internal">
        <lane id=":283719736_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1607.20,643.89 1607.40,643.02 1608.22,642.66 1609.65,642.80"/>
    </edge>
    <edge id=":283719736_3" function="internal">
        <lane id=":283719736_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.81" shape="1602.90,637.15 1609.65,642.80"/>
    </edge>
    <edge id=":283719736_4" function="internal">
        <lane id=":283719736_4_0" index="0" allow="bus delivery bicycle" speed="7.28" length="2.42" shape="1602.90,637.15 1604.32,639.10"/>
    </edge>
    <edge id=":283719736_5" function="internal">
        <lane id=":283719736_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1602.90,637.15 1603.29,638.54"/>
    </edge>
    <edge id=":283719736_10" function="internal">
        <lane id=":283719736_10_0" index="0" allow="bus delivery bicycle" speed="7.28" length="9.18" shape="1604.32,639.10 1604.51,641.45 1603.47,644.20 1601.20,647.34"/>
    </edge>
    <edge id=":283719736_11" function="internal">
        <lane id=":283719736_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1603.29,638.54 1603.07,639.41 1602.25,639.75 1600.81,639.58"/>
    </edge>
    <edge id=":283719736_6" function="internal">
        <lane id=":283719736_6_0" index="0" allow="bus delivery bicycle" speed="5.62" length="6.49" shape="1598.81,645.22 1600.30,643.28 1601.13,641.69 1601.31,640.46 1600.81,639.58"/>
    </edge>
    <edge id=":283719736_7" function="internal">
        <lane id=":283719736_7_0" index="0" allow="bus delivery bicycle" speed="7.62" length="12.54" shape="1598.81,645.22 1601.63,642.58 1604.38,641.30 1607.05,641.37 1609.65,642.80"/>
    </edge>
    <edge id=":283719736_8" function="internal">
        <lane id=":283719736_8_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1598.81,645.22 1600.20,644.85 1601.06,645.08 1601.40,645.91 1601.20,647.34"/>
    </edge>
    <edge id=":283719736_c0" function="crossing" crossingEdges="-142575656#7 142575656#7">
        <lane id=":283719736_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1609.12,640.30 1605.06,645.24" outlineShape="1610.67,641.57 1606.61,646.51 1603.52,643.97 1607.58,639.03"/>
    </edge>
    <edge id=":283719736_w0" function="walkingarea">
        <lane id=":283719736_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.94" width="4.00" shape="1599.77,640.79 1598.47,642.31 1598.58,644.84 1599.89,646.35 1597.59,644.17 1600.02,646.26 1602.41,648.39 1605.34,648.06 1606.61,646.51 1603.52,643.97"/>
    </edge>
    <edge id=":283719736_w1" function="walkingarea">
        <lane id=":283719736_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.94" width="4.00" shape="1607.58,639.03 1610.67,641.57 1611.94,640.02 1605.24,634.42 1603.94,635.93"/>
    </edge>
    <edge id=":283720461_0" function="internal">
        <lane id=":283720461_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="4.86" shape="1576.13,618.74 1572.41,615.61"/>
    </edge>
    <edge id=":283720461_1" function="internal">
        <lane id=":283720461_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1576.13,618.74 1575.70,617.37"/>
    </edge>
    <edge id=":283720461_4" function="internal">
        <lane id=":283720461_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1575.70,617.37 1575.89,616.49 1576.71,616.12 1578.14,616.26"/>
    </edge>
    <edge id=":283720461_2" function="internal">
        <lane id=":283720461_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="4.74" shape="1574.52,613.20 1578.14,616.26"/>
    </edge>
    <edge id=":283720461_3" function="internal">
        <lane id=":283720461_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1574.52,613.20 1574.89,614.59"/>
    </edge>
    <edge id=":283720461_5" function="internal">
        <lane id=":283720461_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1574.89,614.59 1574.67,615.46 1573.84,615.80 1572.41,615.61"/>
    </edge>
    <edge id=":283720461_c0" function="crossing" crossingEdges="-142575656#9 142575656#9">
        <lane id=":283720461_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1577.31,613.52 1573.28,618.50" outlineShape="1578.92,614.70 1574.77,619.83 1571.73,617.24 1575.75,612.26"/>
    </edge>
    <edge id=":283720461_w0" function="walkingarea">
        <lane id=":283720461_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.48" width="4.00" shape="1571.36,616.81 1570.04,618.32 1570.17,620.43 1571.67,621.76 1573.87,621.54 1575.12,619.99 1574.84,619.76 1571.73,617.24"/>
    </edge>
    <edge id=":283720461_w1" function="walkingarea">
        <lane id=":283720461_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.24" width="4.00" shape="1575.75,612.26 1578.86,614.78 1579.15,615.01 1580.41,613.46 1576.89,610.49 1575.57,612.00"/>
    </edge>
    <edge id=":283721344_w0" function="walkingarea">
        <lane id=":283721344_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.22" width="2.00" shape="1572.51,657.33 1574.36,656.57 1574.20,655.76 1574.29,655.43 1574.50,655.16 1574.81,654.94 1575.23,654.78 1574.69,652.85 1573.67,652.94 1573.25,652.81 1572.88,652.56 1572.56,652.20 1572.30,651.72 1570.47,652.52 1570.64,653.34 1570.56,653.66 1570.37,653.94 1570.06,654.16 1569.63,654.33 1570.21,656.25 1571.20,656.15 1571.61,656.27 1571.97,656.51 1572.27,656.86"/>
    </edge>
    <edge id=":283721348_0" function="internal">
        <lane id=":283721348_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.24" shape="1552.18,605.98 1548.73,609.92"/>
    </edge>
    <edge id=":283721348_1" function="internal">
        <lane id=":283721348_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1552.18,605.98 1550.79,606.35"/>
    </edge>
    <edge id=":283721348_4" function="internal">
        <lane id=":283721348_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1550.79,606.35 1549.93,606.12 1549.59,605.29 1549.79,603.86"/>
    </edge>
    <edge id=":283721348_2" function="internal">
        <lane id=":283721348_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.26" shape="1546.32,607.82 1549.79,603.86"/>
    </edge>
    <edge id=":283721348_3" function="internal">
        <lane id=":283721348_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1546.32,607.82 1547.72,607.44"/>
    </edge>
    <edge id=":283721348_5" function="internal">
        <lane id=":283721348_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1547.72,607.44 1548.58,607.67 1548.92,608.49 1548.73,609.92"/>
    </edge>
    <edge id=":283721348_c0" function="crossing" crossingEdges="-142575674#0 142575674#0">
        <lane id=":283721348_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1546.85,604.77 1551.64,609.01" outlineShape="1548.17,603.27 1552.96,607.51 1550.31,610.51 1545.52,606.26"/>
    </edge>
    <edge id=":283721348_w0" function="walkingarea">
        <lane id=":283721348_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.74" width="4.00" shape="1549.94,610.98 1551.44,612.29 1553.03,612.54 1554.86,611.74 1554.88,608.37 1553.38,607.04 1552.96,607.51 1550.31,610.51"/>
    </edge>
    <edge id=":283721348_w1" function="walkingarea">
        <lane id=":283721348_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.64" width="4.00" shape="1545.52,606.26 1548.17,603.27 1548.59,602.80 1547.09,601.47 1543.61,605.45 1545.12,606.76"/>
    </edge>
    <edge id=":283721473_0" function="internal">
        <lane id=":283721473_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="8.33" length="5.13" shape="1561.10,694.04 1557.71,697.89"/>
    </edge>
    <edge id=":283721473_1" function="internal">
        <lane id=":283721473_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="1.44" shape="1561.10,694.04 1559.71,694.43"/>
    </edge>
    <edge id=":283721473_4" function="internal">
        <lane id=":283721473_4_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="3.23" shape="1559.71,694.43 1558.84,694.22 1558.49,693.39 1558.66,691.96"/>
    </edge>
    <edge id=":283721473_2" function="internal">
        <lane id=":283721473_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="8.33" length="5.04" shape="1555.34,695.75 1558.66,691.96"/>
    </edge>
    <edge id=":283721473_3" function="internal">
        <lane id=":283721473_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="1.44" shape="1555.34,695.75 1556.73,695.40"/>
    </edge>
    <edge id=":283721473_5" function="internal">
        <lane id=":283721473_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="3.23" shape="1556.73,695.40 1557.60,695.63 1557.92,696.47 1557.71,697.89"/>
    </edge>
    <edge id=":283721473_w0" function="walkingarea">
        <lane id=":283721473_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.42" width="6.40" shape="1561.09,698.78 1562.42,697.29 1561.90,696.59 1561.83,696.23 1561.87,695.86 1562.03,695.47 1562.32,695.07 1557.45,690.92 1556.78,691.45 1556.43,691.53 1556.07,691.50 1555.70,691.34 1555.32,691.07 1554.02,692.59 1554.54,693.26 1554.62,693.60 1554.58,693.95 1554.42,694.31 1554.15,694.68 1558.90,698.97 1559.62,698.42 1559.98,698.33 1560.35,698.36 1560.72,698.51"/>
    </edge>
    <edge id=":283722835_w0" function="walkingarea">
        <lane id=":283722835_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.88" width="2.00" shape="1566.32,703.35 1567.58,701.80 1565.42,699.96 1564.09,701.46"/>
    </edge>
    <edge id=":283722837_w0" function="walkingarea">
        <lane id=":283722837_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.22" width="2.00" shape="1536.74,666.33 1536.17,664.41 1535.70,663.70 1534.18,662.41 1532.39,664.54 1531.68,665.23 1530.87,665.77 1529.80,666.23 1528.31,666.68 1528.84,668.62 1529.59,668.56 1529.81,668.68 1529.92,668.90 1529.93,669.23 1529.84,669.65 1531.75,670.25 1532.67,668.63 1533.41,667.94 1534.34,667.32 1535.45,666.79"/>
    </edge>
    <edge id=":287944368_w0" function="walkingarea">
        <lane id=":287944368_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.89" width="2.00" shape="1562.45,634.24 1564.28,633.44 1563.91,631.98 1563.94,631.29 1564.12,630.63 1564.44,629.99 1564.91,629.37 1563.41,628.04 1562.79,628.51 1562.51,628.54 1562.26,628.43 1562.03,628.18 1561.82,627.79 1559.98,628.58 1560.34,630.04 1560.31,630.74 1560.13,631.42 1559.81,632.08 1559.35,632.72 1560.88,634.01 1561.48,633.53 1561.76,633.50 1562.01,633.61 1562.24,633.85"/>
    </edge>
    <edge id=":287944369_0" function="internal">
        <lane id=":287944369_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="8.33" length="6.66" shape="1583.00,668.39 1578.66,673.44"/>
    </edge>
    <edge id=":287944369_1" function="internal">
        <lane id=":287944369_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="1.44" shape="1583.00,668.39 1581.61,668.77"/>
    </edge>
    <edge id=":287944369_4" function="internal">
        <lane id=":287944369_4_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="3.23" shape="1581.61,668.77 1580.75,668.55 1580.40,667.73 1580.58,666.30"/>
    </edge>
    <edge id=":287944369_2" function="internal">
        <lane id=":287944369_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="8.33" length="6.68" shape="1576.22,671.36 1580.58,666.30"/>
    </edge>
    <edge id=":287944369_3" function="internal">
        <lane id=":287944369_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="1.44" shape="1576.22,671.36 1577.61,670.97"/>
    </edge>
    <edge id=":287944369_5" function="internal">
        <lane id=":287944369_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="3.23" shape="1577.61,670.97 1578.48,671.18 1578.83,672.01 1578.66,673.44"/>
    </edge>
    <edge id=":287944369_w0" function="walkingarea">
        <lane id=":287944369_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.20" width="6.40" shape="1582.05,674.32 1583.31,672.77 1582.90,671.98 1582.96,671.46 1583.20,670.87 1583.62,670.19 1584.21,669.44 1579.37,665.25 1578.76,665.73 1578.49,665.75 1578.25,665.64 1578.02,665.39 1577.82,665.00 1575.97,665.76 1576.29,667.30 1576.21,668.06 1575.97,668.82 1575.57,669.57 1575.01,670.33 1579.88,674.48 1580.55,673.95 1580.91,673.87 1581.27,673.90 1581.65,674.05"/>
    </edge>
    <edge id=":294829881_0" function="internal">
        <lane id=":294829881_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.24" shape="1453.96,639.12 1446.26,632.39"/>
    </edge>
    <edge id=":294829881_1" function="internal">
        <lane id=":294829881_1_0" index="0" allow="bus delivery bicycle" speed="7.81" length="2.82" shape="1453.96,639.12 1452.28,636.86"/>
    </edge>
    <edge id=":294829881_2" function="internal">
        <lane id=":294829881_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1453.96,639.12 1453.61,637.72"/>
    </edge>
    <edge id=":294829881_9" function="internal">
        <lane id=":294829881_9_0" index="0" allow="bus delivery bicycle" speed="7.81" length="9.71" shape="1452.28,636.86 1451.83,634.23 1452.63,631.23 1454.67,627.86"/>
    </edge>
    <edge id=":294829881_10" function="internal">
        <lane id=":294829881_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1453.61,637.72 1453.84,636.86 1454.68,636.53 1456.10,636.74"/>
    </edge>
    <edge id=":294829881_3" function="internal">
        <lane id=":294829881_3_0" index="0" allow="bus delivery bicycle" speed="6.27" length="7.74" shape="1457.23,629.78 1455.82,632.00 1455.17,633.90 1455.26,635.48 1456.10,636.74"/>
    </edge>
    <edge id=":294829881_4" function="internal">
        <lane id=":294829881_4_0" index="0" allow="bus delivery bicycle" speed="7.51" length="13.00" shape="1457.23,629.78 1454.50,632.68 1451.76,634.08 1449.01,633.98 1446.26,632.39"/>
    </edge>
    <edge id=":294829881_5" function="internal">
        <lane id=":294829881_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1457.23,629.78 1455.87,630.26 1454.99,630.10 1454.59,629.30 1454.67,627.86"/>
    </edge>
    <edge id=":294829881_6" function="internal">
        <lane id=":294829881_6_0" index="0" allow="bus delivery bicycle" speed="5.91" length="7.62" shape="1448.33,629.95 1449.82,630.75 1451.37,630.67 1452.99,629.71 1454.67,627.86"/>
    </edge>
    <edge id=":294829881_7" function="internal">
        <lane id=":294829881_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.32" shape="1448.33,629.95 1456.10,636.74"/>
    </edge>
    <edge id=":294829881_8" function="internal">
        <lane id=":294829881_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1448.33,629.95 1448.73,631.34"/>
    </edge>
    <edge id=":294829881_11" function="internal">
        <lane id=":294829881_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1448.73,631.34 1448.51,632.21 1447.69,632.55 1446.26,632.39"/>
    </edge>
    <edge id=":294829881_c0" function="crossing" crossingEdges="-142575688#0 142575688#0">
        <lane id=":294829881_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1455.69,634.21 1451.41,638.97" outlineShape="1457.17,635.55 1452.89,640.31 1452.83,640.38 1449.92,637.63 1454.20,632.88 1457.17,635.55 1458.51,634.06 1458.51,630.74 1455.95,628.82 1453.39,626.90 1450.67,627.21 1449.37,628.73 1454.20,632.88"/>
    </edge>
    <edge id=":294829881_w0" function="walkingarea">
        <lane id=":294829881_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.88" width="4.00" shape="1445.22,633.60 1443.92,635.13 1451.56,641.80 1452.89,640.31 1449.92,637.63"/>
    </edge>
    <edge id=":294829881_w1" function="walkingarea">
        <lane id=":294829881_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.02" width="4.00" shape="1454.20,632.88 1457.17,635.55 1458.51,634.06 1458.51,630.74 1455.95,628.82 1453.39,626.90 1450.67,627.21 1449.37,628.73"/>
    </edge>
    <edge id=":294830185_0" function="internal">
        <lane id=":294830185_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1499.28,569.49 1500.66,569.06 1501.53,569.25 1501.91,570.07 1501.78,571.50"/>
    </edge>
    <edge id=":294830185_w0" function="walkingarea">
        <lane id=":294830185_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.19" width="6.40" shape="1501.62,570.61 1500.00,569.44 1496.60,570.28 1501.58,574.30"/>
    </edge>
    <edge id=":3188106061_0" function="internal">
        <lane id=":3188106061_0_0" index="0" allow="bicycle" speed="5.40" length="10.25" width="2.00" shape="1184.76,660.63 1183.63,663.65 1183.99,665.18 1185.81,665.20 1189.12,663.71"/>
    </edge>
    <edge id=":3188106061_w0" function="walkingarea">
        <lane id=":3188106061_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.81" width="2.00" shape="1189.61,664.59 1188.64,662.84 1187.99,662.22 1186.19,661.33"/>
    </edge>
    <edge id=":3351100946_0" function="internal">
        <lane id=":3351100946_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.81" shape="1203.41,567.72 1198.14,565.28"/>
        <lane id=":3351100946_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.81" shape="1204.75,564.82 1199.48,562.37"/>
    </edge>
    <edge id=":3351100946_2" function="internal">
        <lane id=":3351100946_2_0" index="0" allow="bicycle" speed="5.40" length="8.55" width="2.00" shape="1197.00,571.79 1199.19,569.73 1200.11,567.95 1199.76,566.47 1198.14,565.28"/>
    </edge>
    <edge id=":3351100946_w0" function="walkingarea">
        <lane id=":3351100946_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.93" width="3.00" shape="1197.46,566.73 1196.20,569.45 1196.38,571.01 1197.61,572.58 1201.48,571.90 1202.74,569.17"/>
    </edge>
    <edge id=":3352174125_0" function="internal">
        <lane id=":3352174125_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="5.01" shape="1462.44,549.19 1459.16,552.98"/>
    </edge>
    <edge id=":3352174125_1" function="internal">
        <lane id=":3352174125_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="1.44" shape="1462.44,549.19 1461.05,549.57"/>
    </edge>
    <edge id=":3352174125_4" function="internal">
        <lane id=":3352174125_4_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="3.23" shape="1461.05,549.57 1460.18,549.35 1459.83,548.53 1460.01,547.10"/>
    </edge>
    <edge id=":3352174125_2" function="internal">
        <lane id=":3352174125_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="5.00" shape="1456.74,550.88 1460.01,547.10"/>
    </edge>
    <edge id=":3352174125_3" function="internal">
        <lane id=":3352174125_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="1.44" shape="1456.74,550.88 1458.13,550.50"/>
    </edge>
    <edge id=":3352174125_5" function="internal">
        <lane id=":3352174125_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="3.23" shape="1458.13,550.50 1459.00,550.72 1459.34,551.55 1459.16,552.98"/>
    </edge>
    <edge id=":3352174125_w0" function="walkingarea">
        <lane id=":3352174125_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.99" width="6.40" shape="1463.65,550.23 1458.80,546.05 1458.13,546.57 1457.77,546.66 1457.40,546.62 1457.03,546.47 1456.64,546.20 1455.36,547.74 1455.89,548.40 1455.98,548.74 1455.95,549.10 1455.80,549.46 1455.53,549.84 1460.37,554.02"/>
    </edge>
    <edge id=":3352174126_0" function="internal">
        <lane id=":3352174126_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="5.00" shape="1457.79,554.56 1454.52,558.35"/>
    </edge>
    <edge id=":3352174126_1" function="internal">
        <lane id=":3352174126_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1457.79,554.56 1456.40,554.95 1455.53,554.73 1455.19,553.90 1455.37,552.47"/>
    </edge>
    <edge id=":3352174126_2" function="internal">
        <lane id=":3352174126_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="5.01" shape="1452.09,556.26 1455.37,552.47"/>
    </edge>
    <edge id=":3352174126_3" function="internal">
        <lane id=":3352174126_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1452.09,556.26 1453.48,555.88 1454.35,556.09 1454.69,556.92 1454.52,558.35"/>
    </edge>
    <edge id=":3352174126_w0" function="walkingarea">
        <lane id=":3352174126_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.99" width="6.40" shape="1457.86,559.24 1459.16,557.72 1458.63,557.05 1458.55,556.70 1458.58,556.35 1458.73,555.98 1459.00,555.61 1454.16,551.42 1450.88,555.22 1455.73,559.40 1456.40,558.87 1456.75,558.79 1457.11,558.82 1457.48,558.97"/>
    </edge>
    <edge id=":3352174129_0" function="internal">
        <lane id=":3352174129_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="5.00" shape="1434.45,581.64 1431.18,585.43"/>
    </edge>
    <edge id=":3352174129_1" function="internal">
        <lane id=":3352174129_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="1.44" shape="1434.45,581.64 1433.06,582.03"/>
    </edge>
    <edge id=":3352174129_4" function="internal">
        <lane id=":3352174129_4_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="3.23" shape="1433.06,582.03 1432.19,581.81 1431.84,580.98 1432.02,579.55"/>
    </edge>
    <edge id=":3352174129_2" function="internal">
        <lane id=":3352174129_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="5.00" shape="1428.76,583.34 1432.02,579.55"/>
    </edge>
    <edge id=":3352174129_3" function="internal">
        <lane id=":3352174129_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="1.44" shape="1428.76,583.34 1430.15,582.95"/>
    </edge>
    <edge id=":3352174129_5" function="internal">
        <lane id=":3352174129_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="3.23" shape="1430.15,582.95 1431.01,583.17 1431.36,584.00 1431.18,585.43"/>
    </edge>
    <edge id=":3352174129_w0" function="walkingarea">
        <lane id=":3352174129_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.98" width="6.40" shape="1435.66,582.68 1430.81,578.51 1430.14,579.03 1429.79,579.11 1429.43,579.08 1429.06,578.93 1428.68,578.66 1427.38,580.18 1427.91,580.85 1427.99,581.20 1427.96,581.55 1427.81,581.92 1427.54,582.29 1432.39,586.47"/>
    </edge>
    <edge id=":38919594_0" function="internal">
        <lane id=":38919594_0_0" index="0" allow="bus delivery bicycle" speed="9.72" length="14.22" shape="1269.88,775.44 1259.43,765.80"/>
    </edge>
    <edge id=":38919594_1" function="internal">
        <lane id=":38919594_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.62" length="12.52" shape="1269.88,775.44 1267.41,772.52 1266.29,769.72 1266.52,767.05 1268.10,764.50"/>
    </edge>
    <edge id=":38919594_2" function="internal">
        <lane id=":38919594_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1269.88,775.44 1269.56,774.04"/>
    </edge>
    <edge id=":38919594_9" function="internal">
        <lane id=":38919594_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1269.56,774.04 1269.82,773.18 1270.66,772.88 1272.08,773.12"/>
    </edge>
    <edge id=":38919594_3" function="internal">
        <lane id=":38919594_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.03" length="3.35" shape="1270.47,766.65 1269.67,768.05 1269.67,769.60 1269.75,769.77"/>
    </edge>
    <edge id=":38919594_4" function="internal">
        <lane id=":38919594_4_0" index="0" allow="bus delivery bicycle" speed="7.57" length="1.98" shape="1270.47,766.65 1268.90,767.85"/>
    </edge>
    <edge id=":38919594_5" function="internal">
        <lane id=":38919594_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.27" shape="1270.47,766.65 1269.24,766.96"/>
    </edge>
    <edge id=":38919594_10" function="internal">
        <lane id=":38919594_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.03" length="4.12" shape="1269.75,769.77 1270.47,771.29 1272.08,773.12"/>
    </edge>
    <edge id=":38919594_11" function="internal">
        <lane id=":38919594_11_0" index="0" allow="bus delivery bicycle" speed="7.57" length="10.58" shape="1268.90,767.85 1268.09,768.47 1265.45,768.93 1262.56,768.04 1259.43,765.80"/>
    </edge>
    <edge id=":38919594_12" function="internal">
        <lane id=":38919594_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.40" shape="1269.24,766.96 1269.08,767.00 1268.21,766.76 1267.89,765.92 1268.10,764.50"/>
    </edge>
    <edge id=":38919594_6" function="internal">
        <lane id=":38919594_6_0" index="0" allow="bus delivery bicycle" speed="5.98" length="7.44" shape="1261.57,763.42 1263.53,764.88 1265.27,765.55 1266.80,765.42 1268.10,764.50"/>
    </edge>
    <edge id=":38919594_7" function="internal">
        <lane id=":38919594_7_0" index="0" allow="bus delivery bicycle" speed="9.72" length="14.31" shape="1261.57,763.42 1272.08,773.12"/>
    </edge>
    <edge id=":38919594_8" function="internal">
        <lane id=":38919594_8_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1261.57,763.42 1261.92,764.81 1261.69,765.68 1260.86,766.01 1259.43,765.80"/>
    </edge>
    <edge id=":38919594_c0" function="crossing" crossingEdges="-142575689 142575689">
        <lane id=":38919594_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1271.73,770.59 1267.32,775.23" outlineShape="1273.18,771.97 1268.77,776.60 1266.66,774.28 1266.19,773.51 1271.59,767.84 1271.32,768.26 1271.22,768.86 1271.36,769.53 1271.73,770.28 1272.34,771.09"/>
    </edge>
    <edge id=":38919594_w0" function="walkingarea">
        <lane id=":38919594_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.99" width="4.00" shape="1266.92,763.42 1265.44,762.08 1262.63,762.23 1260.50,764.61 1258.36,766.99 1267.40,778.05 1268.77,776.60 1266.66,774.28 1265.27,772.01 1264.60,769.79 1264.65,767.61 1265.43,765.49"/>
    </edge>
    <edge id=":38919594_w1" function="walkingarea">
        <lane id=":38919594_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.29" width="4.00" shape="1273.18,771.97 1273.14,769.06 1271.66,767.72 1271.32,768.26 1271.22,768.86 1271.36,769.53 1271.73,770.28 1272.34,771.09"/>
    </edge>
    <edge id=":38919703_0" function="internal">
        <lane id=":38919703_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.50" shape="1218.70,577.15 1211.69,572.43"/>
        <lane id=":38919703_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.50" shape="1220.53,574.52 1213.43,569.74"/>
    </edge>
    <edge id=":38919703_2" function="internal">
        <lane id=":38919703_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.89" length="9.29" shape="1212.75,580.77 1213.75,578.07 1213.90,575.77 1213.22,573.90 1211.69,572.43"/>
    </edge>
    <edge id=":38919703_c0" function="crossing" crossingEdges="142575693#5">
        <lane id=":38919703_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="1215.06,579.67 1212.18,578.27" outlineShape="1214.19,581.47 1211.22,580.03 1211.91,578.63 1212.24,577.35 1212.30,576.22 1212.27,576.09 1216.78,578.29 1216.68,578.30 1216.09,578.66 1215.48,579.30 1214.85,580.24"/>
    </edge>
    <edge id=":38919703_w0" function="walkingarea">
        <lane id=":38919703_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.87" width="4.00" shape="1214.19,581.47 1216.07,580.92 1217.79,578.46 1217.24,578.23 1216.68,578.30 1216.09,578.66 1215.48,579.30 1214.85,580.24"/>
    </edge>
    <edge id=":38919703_w1" function="walkingarea">
        <lane id=":38919703_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.64" width="4.00" shape="1210.83,573.78 1209.20,576.30 1209.47,579.28 1211.27,580.15 1211.91,578.63 1212.24,577.35 1212.30,576.22 1212.08,575.25 1211.59,574.44"/>
    </edge>
    <edge id=":38920751_0" function="internal">
        <lane id=":38920751_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="4.56" shape="1208.44,570.33 1207.36,569.65 1206.59,569.21 1205.80,568.82 1204.63,568.29"/>
        <lane id=":38920751_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="4.56" shape="1210.18,567.65 1208.98,566.89 1208.14,566.40 1207.27,565.98 1205.98,565.38"/>
    </edge>
    <edge id=":38920751_c0" function="crossing" crossingEdges="143308546#13">
        <lane id=":38920751_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1209.23,565.13 1205.76,570.51" outlineShape="1210.96,566.13 1207.38,571.67 1203.27,571.23 1202.70,572.46 1205.95,574.20 1207.58,571.68 1207.44,571.59 1204.08,569.42 1207.55,564.04"/>
    </edge>
    <edge id=":38920751_w0" function="walkingarea">
        <lane id=":38920751_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.01" width="4.00" shape="1203.96,569.74 1202.70,572.46 1205.95,574.20 1207.58,571.68 1207.44,571.59 1206.84,571.21 1206.29,570.87 1205.82,570.61 1205.34,570.38 1204.76,570.10"/>
    </edge>
    <edge id=":38920751_w1" function="walkingarea">
        <lane id=":38920751_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.58" width="4.00" shape="1207.55,564.04 1210.91,566.21 1210.44,563.97 1208.60,563.18"/>
    </edge>
    <edge id=":443598344_0" function="internal">
        <lane id=":443598344_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="1.67" shape="1231.29,586.32 1232.56,587.25"/>
        <lane id=":443598344_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="1.67" shape="1233.19,583.75 1234.61,584.80"/>
    </edge>
    <edge id=":443598344_w0" function="walkingarea">
        <lane id=":443598344_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.38" width="3.00" shape="1231.53,588.47 1229.60,590.77 1228.56,590.02 1230.34,587.61"/>
    </edge>
    <edge id=":4931609738_0" function="internal">
        <lane id=":4931609738_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.15" shape="1351.86,610.98 1348.50,614.88"/>
    </edge>
    <edge id=":4931609738_1" function="internal">
        <lane id=":4931609738_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1351.86,610.98 1350.47,611.38"/>
    </edge>
    <edge id=":4931609738_4" function="internal">
        <lane id=":4931609738_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1350.47,611.38 1349.60,611.17 1349.25,610.35 1349.41,608.92"/>
    </edge>
    <edge id=":4931609738_2" function="internal">
        <lane id=":4931609738_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.08" shape="1346.09,612.77 1349.41,608.92"/>
    </edge>
    <edge id=":4931609738_3" function="internal">
        <lane id=":4931609738_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1346.09,612.77 1347.49,612.39"/>
    </edge>
    <edge id=":4931609738_5" function="internal">
        <lane id=":4931609738_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1347.49,612.39 1348.35,612.62 1348.69,613.45 1348.50,614.88"/>
    </edge>
    <edge id=":4931609738_c0" function="crossing" crossingEdges="142575691#1 -142575691#1">
        <lane id=":4931609738_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1346.55,609.83 1351.45,613.95" outlineShape="1347.84,608.30 1352.74,612.42 1351.65,616.74 1354.61,613.30 1353.08,612.01 1352.74,612.42 1350.16,615.48 1345.26,611.36 1347.84,608.30 1348.19,607.89 1346.66,606.60 1344.46,606.76 1343.21,608.32 1343.39,610.39 1344.89,611.71 1345.26,611.36"/>
    </edge>
    <edge id=":4931609738_w0" function="walkingarea">
        <lane id=":4931609738_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.59" width="4.00" shape="1349.70,615.94 1351.20,617.26 1354.61,613.30 1353.08,612.01 1352.74,612.42 1350.16,615.48"/>
    </edge>
    <edge id=":4931609738_w1" function="walkingarea">
        <lane id=":4931609738_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.52" width="4.00" shape="1345.26,611.36 1347.84,608.30 1348.19,607.89 1346.66,606.60 1344.46,606.76 1343.21,608.32 1343.39,610.39 1344.89,611.71"/>
    </edge>
    <edge id=":4934972809_0" function="internal">
        <lane id=":4934972809_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1520.59,591.87 1520.99,593.25 1520.78,594.12 1519.96,594.48 1518.53,594.31"/>
    </edge>
    <edge id=":4934972810_0" function="internal">
        <lane id=":4934972810_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="8.94" shape="1501.80,580.18 1499.73,578.88 1497.73,578.55 1495.81,579.18 1493.96,580.78"/>
    </edge>
    <edge id=":4934972810_1" function="internal">
        <lane id=":4934972810_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="12.23" shape="1501.80,580.18 1499.16,577.42 1497.83,574.75 1497.83,572.16 1499.16,569.65"/>
    </edge>
    <edge id=":4934972810_2" function="internal">
        <lane id=":4934972810_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1501.80,580.18 1501.40,578.79 1501.61,577.92 1502.44,577.57 1503.87,577.73"/>
    </edge>
    <edge id=":4934972810_3" function="internal">
        <lane id=":4934972810_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="7.20" shape="1501.65,571.66 1501.03,572.97 1501.20,574.43 1502.14,576.01 1503.87,577.73"/>
    </edge>
    <edge id=":4934972810_4" function="internal">
        <lane id=":4934972810_4_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="11.93" shape="1501.65,571.66 1493.96,580.78"/>
    </edge>
    <edge id=":4934972810_5" function="internal">
        <lane id=":4934972810_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1501.65,571.66 1500.27,572.09 1499.40,571.90 1499.03,571.09 1499.16,569.65"/>
    </edge>
    <edge id=":4934972810_6" function="internal">
        <lane id=":4934972810_6_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="11.82" shape="1491.54,578.68 1499.16,569.65"/>
    </edge>
    <edge id=":4934972810_7" function="internal">
        <lane id=":4934972810_7_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="14.05" shape="1491.54,578.68 1494.45,576.17 1497.47,575.17 1500.61,575.69 1503.87,577.73"/>
    </edge>
    <edge id=":4934972810_8" function="internal">
        <lane id=":4934972810_8_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1491.54,578.68 1492.93,578.30 1493.80,578.53 1494.14,579.35 1493.96,580.78"/>
    </edge>
    <edge id=":4934972810_w0" function="walkingarea">
        <lane id=":4934972810_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.94" width="6.40" shape="1500.77,581.40 1504.90,576.51 1504.34,570.87 1499.35,566.86 1490.34,577.63 1495.17,581.83 1496.94,580.46 1497.86,580.23 1498.81,580.32 1499.78,580.70"/>
    </edge>
    <edge id=":4934972811_0" function="internal">
        <lane id=":4934972811_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1510.79,602.97 1511.23,604.34 1511.04,605.22 1510.23,605.59 1508.79,605.47"/>
    </edge>
    <edge id=":4934972812_0" function="internal">
        <lane id=":4934972812_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="9.21" shape="1491.90,591.99 1489.70,590.67 1487.62,590.34 1485.65,590.99 1483.80,592.62"/>
    </edge>
    <edge id=":4934972812_1" function="internal">
        <lane id=":4934972812_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="14.35" shape="1491.90,591.99 1489.19,589.10 1488.10,586.07 1488.63,582.90 1490.77,579.57"/>
    </edge>
    <edge id=":4934972812_2" function="internal">
        <lane id=":4934972812_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1491.90,591.99 1491.47,590.61 1491.65,589.74 1492.46,589.36 1493.90,589.49"/>
    </edge>
    <edge id=":4934972812_3" function="internal">
        <lane id=":4934972812_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="9.04" shape="1493.19,581.67 1491.84,583.76 1491.51,585.76 1492.20,587.67 1493.90,589.49"/>
    </edge>
    <edge id=":4934972812_4" function="internal">
        <lane id=":4934972812_4_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="14.42" shape="1493.19,581.67 1483.80,592.62"/>
    </edge>
    <edge id=":4934972812_5" function="internal">
        <lane id=":4934972812_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1493.19,581.67 1491.80,582.05 1490.93,581.83 1490.59,581.00 1490.77,579.57"/>
    </edge>
    <edge id=":4934972812_6" function="internal">
        <lane id=":4934972812_6_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="14.46" shape="1481.36,590.55 1490.77,579.57"/>
    </edge>
    <edge id=":4934972812_7" function="internal">
        <lane id=":4934972812_7_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="14.27" shape="1481.36,590.55 1484.24,588.01 1487.29,586.98 1490.51,587.47 1493.90,589.49"/>
    </edge>
    <edge id=":4934972812_8" function="internal">
        <lane id=":4934972812_8_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1481.36,590.55 1482.74,590.15 1483.61,590.36 1483.96,591.19 1483.80,592.62"/>
    </edge>
    <edge id=":4934972812_w0" function="walkingarea">
        <lane id=":4934972812_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.08" width="6.40" shape="1490.91,593.24 1494.90,588.24 1493.45,586.51 1493.21,585.61 1493.29,584.68 1493.68,583.71 1494.40,582.72 1489.56,578.52 1480.13,589.52 1485.02,593.65 1486.82,592.25 1487.78,592.02 1488.78,592.11 1489.82,592.52"/>
    </edge>
    <edge id=":4934972813_0" function="internal">
        <lane id=":4934972813_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1500.71,614.50 1501.14,615.87 1500.94,616.75 1500.13,617.12 1498.69,616.98"/>
    </edge>
    <edge id=":4934972814_0" function="internal">
        <lane id=":4934972814_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="9.38" shape="1482.06,603.54 1479.63,602.03 1477.54,601.70 1475.79,602.54 1474.38,604.57"/>
    </edge>
    <edge id=":4934972814_1" function="internal">
        <lane id=":4934972814_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="14.29" shape="1482.06,603.54 1479.38,600.66 1478.29,597.63 1478.78,594.45 1480.87,591.12"/>
    </edge>
    <edge id=":4934972814_2" function="internal">
        <lane id=":4934972814_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1482.06,603.54 1481.63,602.16 1481.82,601.29 1482.63,600.92 1484.07,601.05"/>
    </edge>
    <edge id=":4934972814_3" function="internal">
        <lane id=":4934972814_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="9.05" shape="1483.31,593.19 1481.99,595.30 1481.68,597.31 1482.37,599.23 1484.07,601.05"/>
    </edge>
    <edge id=":4934972814_4" function="internal">
        <lane id=":4934972814_4_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="14.51" shape="1483.31,593.19 1480.85,595.94 1478.44,598.62 1476.23,601.42 1474.38,604.57"/>
    </edge>
    <edge id=":4934972814_5" function="internal">
        <lane id=":4934972814_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1483.31,593.19 1481.93,593.59 1481.06,593.38 1480.70,592.56 1480.87,591.12"/>
    </edge>
    <edge id=":4934972814_6" function="internal">
        <lane id=":4934972814_6_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="14.68" shape="1471.78,602.59 1473.65,599.43 1475.92,596.59 1478.39,593.89 1480.87,591.12"/>
    </edge>
    <edge id=":4934972814_7" function="internal">
        <lane id=":4934972814_7_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="15.00" shape="1471.78,602.59 1474.02,599.38 1476.82,598.06 1480.17,598.61 1484.07,601.05"/>
    </edge>
    <edge id=":4934972814_8" function="internal">
        <lane id=":4934972814_8_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.68" length="4.77" shape="1471.78,602.59 1473.17,602.11 1474.07,602.28 1474.47,603.09 1474.38,604.57"/>
    </edge>
    <edge id=":4934972814_w0" function="walkingarea">
        <lane id=":4934972814_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.03" width="6.40" shape="1481.05,604.78 1485.07,599.80 1483.62,598.06 1483.38,597.15 1483.44,596.20 1483.83,595.23 1484.53,594.23 1479.65,590.09 1477.54,592.43 1475.86,594.09 1474.46,595.46 1473.20,596.91 1471.92,598.83 1470.48,601.60 1475.68,605.55 1477.06,603.83 1477.90,603.52 1478.85,603.57 1479.90,603.99"/>
    </edge>
    <edge id=":5059158624_0" function="internal">
        <lane id=":5059158624_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.00" shape="1613.01,732.46 1609.70,736.21"/>
    </edge>
    <edge id=":5059158624_1" function="internal">
        <lane id=":5059158624_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1613.01,732.46 1611.61,732.84"/>
    </edge>
    <edge id=":5059158624_4" function="internal">
        <lane id=":5059158624_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1611.61,732.84 1610.75,732.61 1610.41,731.78 1610.61,730.35"/>
    </edge>
    <edge id=":5059158624_2" function="internal">
        <lane id=":5059158624_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.00" shape="1607.30,734.10 1610.61,730.35"/>
    </edge>
    <edge id=":5059158624_3" function="internal">
        <lane id=":5059158624_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1607.30,734.10 1608.69,733.73"/>
    </edge>
    <edge id=":5059158624_5" function="internal">
        <lane id=":5059158624_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1608.69,733.73 1609.56,733.96 1609.89,734.79 1609.70,736.21"/>
    </edge>
    <edge id=":5059158624_c0" function="crossing" crossingEdges="142575704#1 -142575704#1">
        <lane id=":5059158624_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1607.75,731.16 1612.55,735.40" outlineShape="1609.08,729.66 1613.88,733.90 1611.23,736.90 1606.43,732.66"/>
    </edge>
    <edge id=":5059158624_w0" function="walkingarea">
        <lane id=":5059158624_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="1610.90,737.27 1612.40,738.60 1614.51,738.47 1615.85,736.99 1615.71,734.85 1614.21,733.52 1613.88,733.90 1611.23,736.90"/>
    </edge>
    <edge id=":5059158624_w1" function="walkingarea">
        <lane id=":5059158624_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.46" width="4.00" shape="1606.43,732.66 1609.08,729.66 1609.41,729.29 1607.91,727.97 1604.60,731.72 1606.10,733.04"/>
    </edge>
    <edge id=":5383669304_0" function="internal">
        <lane id=":5383669304_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1225.64,701.97 1225.24,700.58 1225.45,699.72 1226.27,699.36 1227.70,699.53"/>
    </edge>
    <edge id=":5383669308_0" function="internal">
        <lane id=":5383669308_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1293.23,718.43 1293.53,719.84 1293.26,720.70 1292.41,720.99 1290.99,720.73"/>
    </edge>
    <edge id=":5383669309_0" function="internal">
        <lane id=":5383669309_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="8.88" shape="1287.22,717.06 1285.27,715.63 1283.31,715.16 1281.35,715.64 1279.40,717.08"/>
    </edge>
    <edge id=":5383669309_1" function="internal">
        <lane id=":5383669309_1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="12.92" shape="1287.22,717.06 1284.81,714.34 1283.08,711.55 1282.05,708.68 1281.70,705.75"/>
    </edge>
    <edge id=":5383669309_2" function="internal">
        <lane id=":5383669309_2_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1287.22,717.06 1286.92,715.65 1287.19,714.80 1288.04,714.50 1289.46,714.77"/>
    </edge>
    <edge id=":5383669309_3" function="internal">
        <lane id=":5383669309_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="10.36" shape="1284.90,705.75 1285.18,708.03 1286.04,710.30 1287.46,712.54 1289.46,714.77"/>
    </edge>
    <edge id=":5383669309_4" function="internal">
        <lane id=":5383669309_4_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="12.92" shape="1284.90,705.75 1284.56,708.68 1283.52,711.55 1281.81,714.35 1279.40,717.08"/>
    </edge>
    <edge id=":5383669309_5" function="internal">
        <lane id=":5383669309_5_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1284.90,705.75 1284.10,706.95 1283.30,707.35 1282.50,706.95 1281.70,705.75"/>
    </edge>
    <edge id=":5383669309_6" function="internal">
        <lane id=":5383669309_6_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="10.38" shape="1277.16,714.79 1279.15,712.56 1280.56,710.30 1281.42,708.04 1281.70,705.75"/>
    </edge>
    <edge id=":5383669309_7" function="internal">
        <lane id=":5383669309_7_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="13.95" shape="1277.16,714.79 1280.23,712.53 1283.30,711.78 1286.38,712.52 1289.46,714.77"/>
    </edge>
    <edge id=":5383669309_8" function="internal">
        <lane id=":5383669309_8_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1277.16,714.79 1278.58,714.52 1279.42,714.81 1279.70,715.66 1279.40,717.08"/>
    </edge>
    <edge id=":5383669309_w0" function="walkingarea">
        <lane id=":5383669309_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.51" width="6.40" shape="1286.11,718.21 1290.57,713.62 1288.31,710.98 1287.52,709.67 1286.95,708.36 1286.61,707.06 1286.50,705.75 1280.10,705.75 1279.65,708.37 1279.08,709.68 1278.29,711.00 1277.28,712.32 1276.04,713.65 1280.52,718.22 1282.38,717.00 1283.31,716.85 1284.24,717.00 1285.18,717.45"/>
    </edge>
    <edge id=":5750123851_0" function="internal">
        <lane id=":5750123851_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.36" shape="1517.03,646.17 1513.50,650.20"/>
    </edge>
    <edge id=":5750123851_1" function="internal">
        <lane id=":5750123851_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1517.03,646.17 1515.64,646.55"/>
    </edge>
    <edge id=":5750123851_4" function="internal">
        <lane id=":5750123851_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1515.64,646.55 1514.77,646.32 1514.43,645.49 1514.62,644.06"/>
    </edge>
    <edge id=":5750123851_2" function="internal">
        <lane id=":5750123851_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.36" shape="1511.10,648.10 1514.62,644.06"/>
    </edge>
    <edge id=":5750123851_3" function="internal">
        <lane id=":5750123851_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1511.10,648.10 1512.49,647.72"/>
    </edge>
    <edge id=":5750123851_5" function="internal">
        <lane id=":5750123851_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1512.49,647.72 1513.35,647.95 1513.69,648.77 1513.50,650.20"/>
    </edge>
    <edge id=":5750123851_c0" function="crossing" crossingEdges="-142575674#1 142575674#1">
        <lane id=":5750123851_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1511.65,645.03 1516.47,649.24" outlineShape="1512.97,643.52 1517.79,647.73 1515.15,650.75 1510.34,646.53"/>
    </edge>
    <edge id=":5750123851_w0" function="walkingarea">
        <lane id=":5750123851_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.69" width="4.00" shape="1514.71,651.26 1516.21,652.57 1519.74,648.54 1518.23,647.22 1517.79,647.73 1515.15,650.75"/>
    </edge>
    <edge id=":5750123851_w1" function="walkingarea">
        <lane id=":5750123851_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.83" width="4.00" shape="1510.34,646.53 1512.97,643.52 1513.42,643.01 1511.91,641.69 1510.42,641.31 1508.58,642.08 1508.39,645.72 1509.89,647.04"/>
    </edge>
    <edge id=":6124025681_w0" function="walkingarea">
        <lane id=":6124025681_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.03" width="2.00" shape="1555.22,872.37 1556.60,870.92 1556.11,870.23 1556.05,869.87 1556.10,869.52 1556.27,869.16 1556.56,868.80 1555.12,867.41 1554.42,867.90 1554.06,867.97 1553.70,867.92 1553.34,867.76 1552.97,867.48 1551.58,868.91 1552.08,869.60 1552.15,869.95 1552.10,870.30 1551.93,870.66 1551.65,871.02 1553.09,872.40 1553.79,871.92 1554.14,871.85 1554.50,871.91 1554.85,872.08"/>
    </edge>
    <edge id=":664166133_0" function="internal">
        <lane id=":664166133_0_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1214.77,810.94 1215.15,812.33 1214.93,813.20 1214.10,813.54 1212.67,813.36"/>
    </edge>
    <edge id=":671564318_0" function="internal">
        <lane id=":671564318_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.65" shape="1209.87,556.35 1217.78,560.08"/>
        <lane id=":671564318_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="8.65" shape="1208.63,559.30 1216.37,562.95"/>
    </edge>
    <edge id=":671564318_c0" function="crossing" crossingEdges="143308542#3">
        <lane id=":671564318_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1212.04,562.47 1214.52,556.57" outlineShape="1210.16,561.79 1212.71,555.70 1216.36,557.34 1213.88,563.24"/>
    </edge>
    <edge id=":671564318_w0" function="walkingarea">
        <lane id=":671564318_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.91" width="4.00" shape="1218.49,558.64 1219.81,555.95 1219.70,554.45 1218.58,552.79 1211.65,552.11 1210.49,554.87 1212.68,555.79 1216.36,557.34"/>
    </edge>
    <edge id=":671564318_w1" function="walkingarea">
        <lane id=":671564318_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.45" width="4.00" shape="1213.88,563.24 1210.20,561.69 1208.78,562.78 1210.61,563.57"/>
    </edge>
    <edge id=":671564357_0" function="internal">
        <lane id=":671564357_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.24" length="5.79" shape="1357.22,676.64 1355.31,676.00 1353.26,676.31 1351.79,677.16"/>
    </edge>
    <edge id=":671564357_1" function="internal">
        <lane id=":671564357_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="13.35" shape="1357.22,676.64 1345.88,669.50"/>
        <lane id=":671564357_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="13.35" shape="1358.88,673.90 1347.62,666.81"/>
    </edge>
    <edge id=":671564357_5" function="internal">
        <lane id=":671564357_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.24" length="4.05" shape="1351.79,677.16 1351.07,677.58 1348.74,679.80"/>
    </edge>
    <edge id=":671564357_3" function="internal">
        <lane id=":671564357_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.39" length="9.69" shape="1346.34,677.69 1347.98,675.30 1348.45,673.13 1347.75,671.20 1345.88,669.50"/>
    </edge>
    <edge id=":671564357_4" function="internal">
        <lane id=":671564357_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1346.34,677.69 1347.74,677.32 1348.60,677.55 1348.94,678.38 1348.74,679.80"/>
    </edge>
    <edge id=":671564357_c0" function="crossing" crossingEdges="-24733698#1 24733698#1">
        <lane id=":671564357_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1351.26,679.37 1346.47,675.13" outlineShape="1349.94,680.87 1345.15,676.62 1346.03,675.46 1346.56,674.37 1346.72,673.37 1346.52,672.50 1353.00,678.24 1352.39,678.59 1351.20,679.56"/>
    </edge>
    <edge id=":671564357_w0" function="walkingarea">
        <lane id=":671564357_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.00" width="4.00" shape="1349.94,680.86 1351.44,682.19 1354.84,680.57 1356.39,678.01 1355.51,677.66 1354.54,677.64 1353.51,677.95 1352.39,678.59 1351.20,679.56"/>
    </edge>
    <edge id=":671564357_w1" function="walkingarea">
        <lane id=":671564357_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1345.01,670.84 1343.38,673.36 1343.65,675.30 1345.14,676.63 1346.03,675.46 1346.56,674.37 1346.72,673.37 1346.51,672.45 1345.94,671.61"/>
    </edge>
    <edge id=":671564363_0" function="internal">
        <lane id=":671564363_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.51" length="4.88" shape="1536.63,808.81 1534.76,807.52 1532.82,807.22 1532.21,807.43"/>
    </edge>
    <edge id=":671564363_1" function="internal">
        <lane id=":671564363_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="12.84" shape="1536.63,808.81 1527.54,799.68"/>
        <lane id=":671564363_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="12.84" shape="1538.87,806.53 1529.84,797.46"/>
    </edge>
    <edge id=":671564363_5" function="internal">
        <lane id=":671564363_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.51" length="4.18" shape="1532.21,807.43 1530.81,807.92 1528.71,809.61"/>
    </edge>
    <edge id=":671564363_3" function="internal">
        <lane id=":671564363_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.48" length="8.76" shape="1526.42,807.37 1528.10,805.24 1528.85,803.25 1528.66,801.39 1527.54,799.68"/>
    </edge>
    <edge id=":671564363_4" function="internal">
        <lane id=":671564363_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1526.42,807.37 1527.83,807.07 1528.68,807.35 1528.98,808.19 1528.71,809.61"/>
    </edge>
    <edge id=":671564363_c0" function="crossing" crossingEdges="-143308493#3 143308493#3">
        <lane id=":671564363_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1531.25,809.29 1526.67,804.83" outlineShape="1529.93,810.80 1525.28,806.26 1526.20,805.19 1526.83,804.19 1527.16,803.24 1527.19,802.54 1533.77,808.95 1532.84,808.92 1531.88,809.21 1530.89,809.81"/>
    </edge>
    <edge id=":671564363_w0" function="walkingarea">
        <lane id=":671564363_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.26" width="4.00" shape="1529.86,810.73 1531.29,812.12 1533.41,812.10 1535.51,809.95 1534.66,809.29 1533.77,808.95 1532.84,808.92 1531.88,809.21 1530.89,809.81"/>
    </edge>
    <edge id=":671564363_w1" function="walkingarea">
        <lane id=":671564363_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.11" width="4.00" shape="1526.39,800.79 1524.24,802.88 1523.84,804.86 1525.28,806.26 1526.20,805.19 1526.83,804.19 1527.16,803.24 1527.20,802.36 1526.94,801.55"/>
    </edge>
    <edge id=":671564384_0" function="internal">
        <lane id=":671564384_0_0" index="0" allow="bus delivery bicycle" speed="7.58" length="12.59" shape="1462.02,880.76 1459.60,882.57 1456.96,883.01 1454.07,882.09 1450.96,879.80"/>
    </edge>
    <edge id=":671564384_1" function="internal">
        <lane id=":671564384_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1462.02,880.76 1460.62,881.10 1459.76,880.85 1459.44,880.01 1459.67,878.59"/>
    </edge>
    <edge id=":671564384_2" function="internal">
        <lane id=":671564384_2_0" index="0" allow="bus delivery bicycle" speed="5.99" length="7.47" shape="1453.12,877.44 1455.08,878.93 1456.82,879.62 1458.35,879.51 1459.67,878.59"/>
    </edge>
    <edge id=":671564384_3" function="internal">
        <lane id=":671564384_3_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1453.12,877.44 1453.47,878.84 1453.22,879.70 1452.38,880.02 1450.96,879.80"/>
    </edge>
    <edge id=":671564384_w0" function="walkingarea">
        <lane id=":671564384_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.17" width="4.00" shape="1455.78,880.44 1458.49,877.50 1457.02,876.15 1454.21,876.26 1452.04,878.62 1449.88,880.98 1464.66,883.20 1463.19,881.85 1460.48,884.79"/>
    </edge>
    <edge id=":702256915_w0" function="walkingarea">
        <lane id=":702256915_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.05" width="2.00" shape="1560.95,877.87 1562.32,876.41 1561.83,875.72 1561.76,875.38 1561.82,875.03 1562.00,874.68 1562.29,874.33 1560.89,872.91 1560.15,873.40 1559.78,873.47 1559.42,873.42 1559.06,873.25 1558.70,872.96 1557.31,874.40 1557.79,875.10 1557.85,875.46 1557.80,875.82 1557.63,876.19 1557.34,876.57 1558.81,877.92 1559.50,877.43 1559.85,877.36 1560.21,877.41 1560.58,877.58"/>
    </edge>
    <edge id=":702256918_w0" function="walkingarea">
        <lane id=":702256918_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.44" width="2.00" shape="1576.93,890.05 1575.42,888.73 1574.05,890.19 1575.04,890.80 1575.52,890.86 1576.00,890.76 1576.47,890.48"/>
    </edge>
    <edge id=":702256920_0" function="internal">
        <lane id=":702256920_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.28" shape="1597.81,869.02 1594.15,865.31"/>
        <lane id=":702256920_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.28" shape="1600.13,866.81 1596.37,863.01"/>
    </edge>
    <edge id=":702256920_c0" function="crossing" crossingEdges="670062907#1">
        <lane id=":702256920_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1599.91,864.26 1595.27,868.67" outlineShape="1601.29,865.71 1596.65,870.12 1593.89,867.23 1597.30,863.98 1601.29,865.71 1597.30,863.98"/>
    </edge>
    <edge id=":702256920_w0" function="walkingarea">
        <lane id=":702256920_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.93" width="4.00" shape="1593.04,866.47 1590.96,868.63 1590.95,870.92 1592.46,872.24 1594.48,872.19 1596.65,870.12 1593.89,867.23"/>
    </edge>
    <edge id=":702256920_w1" function="walkingarea">
        <lane id=":702256920_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.62" width="4.00" shape="1598.53,862.81 1601.29,865.71 1596.00,863.42 1594.58,864.84"/>
    </edge>
    <edge id=":702256921_0" function="internal">
        <lane id=":702256921_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.08" shape="1583.92,855.12 1580.34,851.55"/>
        <lane id=":702256921_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.08" shape="1586.17,852.86 1582.57,849.26"/>
    </edge>
    <edge id=":702256921_c0" function="crossing" crossingEdges="670062907#2">
        <lane id=":702256921_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1585.57,849.93 1581.01,854.42" outlineShape="1585.59,852.71 1582.34,855.91 1579.60,853.00 1584.16,848.50 1586.97,851.35 1584.37,854.67 1585.78,853.25"/>
    </edge>
    <edge id=":702256921_w0" function="walkingarea">
        <lane id=":702256921_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.88" width="4.00" shape="1579.22,852.70 1577.13,854.85 1577.14,856.95 1578.54,858.38 1580.65,858.37 1582.81,856.28 1582.41,855.84 1579.60,853.00"/>
    </edge>
    <edge id=":702256921_w1" function="walkingarea">
        <lane id=":702256921_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.07" width="4.00" shape="1584.16,848.50 1586.97,851.35 1584.37,854.67 1585.78,853.25"/>
    </edge>
    <edge id=":702256926_0" function="internal">
        <lane id=":702256926_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.10" shape="1511.78,826.98 1508.27,830.68"/>
    </edge>
    <edge id=":702256926_1" function="internal">
        <lane id=":702256926_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1511.78,826.98 1510.36,827.28"/>
    </edge>
    <edge id=":702256926_4" function="internal">
        <lane id=":702256926_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1510.36,827.28 1509.51,827.01 1509.22,826.17 1509.48,824.75"/>
    </edge>
    <edge id=":702256926_2" function="internal">
        <lane id=":702256926_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.18" shape="1505.92,828.51 1509.48,824.75"/>
    </edge>
    <edge id=":702256926_3" function="internal">
        <lane id=":702256926_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1505.92,828.51 1507.32,828.17"/>
    </edge>
    <edge id=":702256926_5" function="internal">
        <lane id=":702256926_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1507.32,828.17 1508.18,828.42 1508.49,829.25 1508.27,830.68"/>
    </edge>
    <edge id=":702256926_c0" function="crossing" crossingEdges="143308493#3 -143308493#3">
        <lane id=":702256926_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1506.53,825.49 1511.11,829.95" outlineShape="1507.85,823.98 1512.58,828.59 1509.72,831.39 1505.13,826.92 1507.92,824.05 1508.34,823.63 1506.91,822.23 1503.74,825.57"/>
    </edge>
    <edge id=":702256926_w0" function="walkingarea">
        <lane id=":702256926_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.51" width="4.00" shape="1509.44,831.76 1510.91,833.12 1513.02,833.05 1514.40,831.60 1514.35,829.49 1512.92,828.10 1512.51,828.52 1509.72,831.39"/>
    </edge>
    <edge id=":702256926_w1" function="walkingarea">
        <lane id=":702256926_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.62" width="4.00" shape="1505.13,826.92 1507.92,824.05 1508.34,823.63 1506.91,822.23 1503.27,826.07 1504.74,827.42"/>
    </edge>
    <edge id=":945141509_0" function="internal">
        <lane id=":945141509_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.23" shape="1313.15,646.25 1308.94,643.14"/>
        <lane id=":945141509_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.23" shape="1315.06,643.68 1310.84,640.56"/>
    </edge>
    <edge id=":945141509_2" function="internal">
        <lane id=":945141509_2_0" index="0" allow="bicycle" speed="5.73" length="7.20" width="2.00" shape="1307.32,649.53 1308.79,647.30 1309.56,645.49 1309.60,644.10 1308.94,643.14"/>
    </edge>
    <edge id=":945141509_c0" function="crossing" crossingEdges="143308546#6">
        <lane id=":945141509_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1314.41,641.20 1310.59,646.33" outlineShape="1316.01,642.39 1312.19,647.53 1308.98,645.14 1312.80,640.01"/>
    </edge>
    <edge id=":945141509_w0" function="walkingarea">
        <lane id=":945141509_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.97" width="4.00" shape="1307.99,644.43 1306.21,646.84 1306.52,648.93 1308.12,650.13 1310.40,649.93 1312.19,647.53 1308.98,645.14"/>
    </edge>
    <edge id=":945141509_w1" function="walkingarea">
        <lane id=":945141509_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.61" width="4.00" shape="1312.80,640.01 1316.01,642.39 1315.77,640.35 1314.25,639.06"/>
    </edge>
    <edge id=":945141561_0" function="internal">
        <lane id=":945141561_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="4.40" shape="1321.87,627.25 1325.39,629.83"/>
        <lane id=":945141561_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="4.40" shape="1319.96,629.82 1323.53,632.44"/>
    </edge>
    <edge id=":945141561_c0" function="crossing" crossingEdges="143308542#6">
        <lane id=":945141561_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1320.75,632.40 1324.58,627.27" outlineShape="1319.15,631.21 1322.97,626.08 1326.18,628.47 1322.36,633.60"/>
    </edge>
    <edge id=":945141561_w0" function="walkingarea">
        <lane id=":945141561_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.18" width="4.00" shape="1326.31,628.53 1328.05,626.08 1324.62,623.56 1322.83,625.97 1322.97,626.08 1326.18,628.47"/>
    </edge>
    <edge id=":945141561_w1" function="walkingarea">
        <lane id=":945141561_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.57" width="4.00" shape="1322.36,633.60 1319.15,631.21 1319.24,633.14 1320.77,634.44"/>
    </edge>
    <edge id=":945141676_w0" function="walkingarea">
        <lane id=":945141676_w0_0" index="0" allow="pedestrian" speed="2.78" length="0.29" width="2.00" shape="1339.42,605.28 1340.66,603.72 1340.43,603.53 1339.21,605.11"/>
    </edge>
    <edge id=":945141768_0" function="internal">
        <lane id=":945141768_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="6.21" shape="1262.54,609.17 1257.49,605.52"/>
        <lane id=":945141768_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="6.21" shape="1264.40,606.57 1259.38,602.94"/>
    </edge>
    <edge id=":945141768_2" function="internal">
        <lane id=":945141768_2_0" index="0" allow="bicycle" speed="5.56" length="7.59" width="2.00" shape="1255.61,611.89 1257.43,609.83 1258.36,608.09 1258.37,606.65 1257.49,605.52"/>
    </edge>
    <edge id=":945141768_c0" function="crossing" crossingEdges="143308546#7">
        <lane id=":945141768_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1263.69,604.10 1259.98,609.32" outlineShape="1265.32,605.26 1261.61,610.48 1261.55,610.56 1261.61,610.48 1258.35,608.16 1262.07,602.94"/>
    </edge>
    <edge id=":945141768_w0" function="walkingarea">
        <lane id=":945141768_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.56" width="4.00" shape="1256.55,606.82 1254.78,609.24 1254.91,611.17 1256.30,612.60 1259.87,612.92 1261.61,610.48 1258.35,608.16"/>
    </edge>
    <edge id=":945141768_w1" function="walkingarea">
        <lane id=":945141768_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.60" width="4.00" shape="1262.07,602.94 1265.32,605.26 1265.02,603.20 1263.43,601.99"/>
    </edge>
    <edge id=":945142160_w0" function="walkingarea">
        <lane id=":945142160_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.70" width="2.00" shape="1616.80,876.63 1615.47,875.14 1615.42,875.19 1615.40,875.21 1615.38,875.23 1615.36,875.25 1616.80,876.63"/>
    </edge>
    <edge id=":945142211_0" function="internal">
        <lane id=":945142211_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.93" shape="1270.40,589.80 1275.36,593.16"/>
        <lane id=":945142211_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.93" shape="1268.66,592.48 1273.51,595.77"/>
    </edge>
    <edge id=":945142211_c0" function="crossing" crossingEdges="143308542#4">
        <lane id=":945142211_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1270.30,595.45 1273.78,590.08" outlineShape="1268.57,594.45 1272.16,588.91 1272.11,589.00 1275.46,591.17 1271.98,596.54 1268.62,594.36 1268.14,595.83 1269.72,597.05 1270.59,596.85"/>
    </edge>
    <edge id=":945142211_w0" function="walkingarea">
        <lane id=":945142211_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.40" width="4.00" shape="1276.28,591.86 1278.02,589.41 1277.79,587.42 1276.29,586.09 1272.90,585.94 1271.27,588.45 1272.11,589.00 1275.46,591.17"/>
    </edge>
    <edge id=":945142211_w1" function="walkingarea">
        <lane id=":945142211_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.69" width="4.00" shape="1271.98,596.54 1268.62,594.36 1268.14,595.83 1269.72,597.05"/>
    </edge>
    <edge id=":945142252_0" function="internal">
        <lane id=":945142252_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.01" shape="1410.58,708.90 1406.28,706.31"/>
        <lane id=":945142252_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="5.01" shape="1412.23,706.16 1407.94,703.57"/>
    </edge>
    <edge id=":945142252_w0" function="walkingarea">
        <lane id=":945142252_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.38" width="3.00" shape="1405.45,707.68 1403.90,710.25 1404.19,712.14 1405.68,713.48 1408.22,712.85 1409.76,710.27"/>
    </edge>
    <edge id=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_0" function="internal">
        <lane id=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1434.67,509.12 1436.06,508.73 1436.93,508.95 1437.27,509.77 1437.10,511.21"/>
    </edge>
    <edge id=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_c0" function="crossing" crossingEdges="-142575691#2 142575691#2">
        <lane id=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1439.61,510.73 1434.76,506.56" outlineShape="1438.31,512.25 1433.46,508.07 1433.38,508.01 1436.07,505.04 1435.24,505.39 1436.07,505.04 1440.92,509.22 1438.38,512.31 1439.82,513.55 1440.70,510.09"/>
    </edge>
    <edge id=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_w0" function="walkingarea">
        <lane id=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="1440.92,509.22 1438.31,512.25 1439.82,513.55"/>
    </edge>
    <edge id=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_w1" function="walkingarea">
        <lane id=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="1431.94,506.77 1433.46,508.07 1436.07,505.04"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_0" function="internal">
        <lane id=":cluster_1560223947_2399724246_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.46" shape="1516.79,567.16 1505.75,557.84"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_1" function="internal">
        <lane id=":cluster_1560223947_2399724246_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.99" length="4.11" shape="1516.79,567.16 1514.18,564.25 1514.11,564.06"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_2" function="internal">
        <lane id=":cluster_1560223947_2399724246_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1516.79,567.16 1516.39,565.78"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_9" function="internal">
        <lane id=":cluster_1560223947_2399724246_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.99" length="10.15" shape="1514.11,564.06 1513.13,561.21 1513.66,558.03 1515.75,554.73"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_10" function="internal">
        <lane id=":cluster_1560223947_2399724246_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1516.39,565.78 1516.59,564.91 1517.41,564.55 1518.85,564.71"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_3" function="internal">
        <lane id=":cluster_1560223947_2399724246_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.50" length="9.06" shape="1518.19,556.80 1516.85,558.91 1516.52,560.92 1517.19,562.86 1518.85,564.71"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_4" function="internal">
        <lane id=":cluster_1560223947_2399724246_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.02" length="14.23" shape="1518.19,556.80 1515.25,559.39 1512.20,560.43 1509.03,559.91 1505.75,557.84"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_5" function="internal">
        <lane id=":cluster_1560223947_2399724246_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1518.19,556.80 1516.80,557.20 1515.93,556.98 1515.58,556.16 1515.75,554.73"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_6" function="internal">
        <lane id=":cluster_1560223947_2399724246_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.52" length="4.80" shape="1507.82,555.40 1509.91,556.72 1511.93,557.05 1512.20,556.95"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_7" function="internal">
        <lane id=":cluster_1560223947_2399724246_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.43" shape="1507.82,555.40 1518.85,564.71"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_8" function="internal">
        <lane id=":cluster_1560223947_2399724246_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1507.82,555.40 1508.22,556.79"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_11" function="internal">
        <lane id=":cluster_1560223947_2399724246_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.52" length="4.27" shape="1512.20,556.95 1513.88,556.38 1515.75,554.73"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_12" function="internal">
        <lane id=":cluster_1560223947_2399724246_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1508.22,556.79 1508.00,557.66 1507.18,558.01 1505.75,557.84"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_c0" function="crossing" crossingEdges="-142575656#12 142575656#12">
        <lane id=":cluster_1560223947_2399724246_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1518.34,562.20 1514.23,567.10" outlineShape="1519.87,563.48 1515.77,568.39 1512.70,565.82 1516.81,560.91 1518.42,559.51 1518.29,559.83 1518.22,560.78 1518.45,561.71 1519.00,562.61"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_c1" function="crossing" crossingEdges="143308505#0 -143308505#0">
        <lane id=":cluster_1560223947_2399724246_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1513.24,555.21 1518.10,559.36" outlineShape="1514.54,553.69 1519.40,557.84 1518.69,558.85 1518.29,559.83 1518.22,560.78 1518.45,561.71 1518.63,562.00 1516.80,560.89 1511.94,556.73 1510.53,555.15 1510.84,555.28 1511.80,555.35 1512.73,555.11 1513.65,554.56"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_c2" function="crossing" crossingEdges="142575656#14 -142575656#14">
        <lane id=":cluster_1560223947_2399724246_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1506.23,560.35 1510.38,555.48" outlineShape="1504.71,559.06 1508.86,554.18 1508.92,554.11 1508.86,554.18 1509.86,554.89 1510.84,555.28 1511.80,555.35 1512.73,555.11 1513.01,554.94 1511.90,556.77 1507.75,561.65 1504.64,559.13 1503.41,560.58 1504.25,563.51 1505.88,564.67 1514.48,569.92 1515.77,568.39 1512.70,565.82 1507.75,561.65"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_w0" function="walkingarea">
        <lane id=":cluster_1560223947_2399724246_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.37" width="4.00" shape="1507.75,561.65 1504.71,559.06 1503.41,560.58 1504.25,563.51 1505.88,564.67 1514.48,569.92 1515.77,568.39 1512.70,565.82"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_w1" function="walkingarea">
        <lane id=":cluster_1560223947_2399724246_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1519.87,563.48 1521.16,561.95 1520.92,559.14 1519.40,557.84 1518.69,558.85 1518.29,559.83 1518.22,560.78 1518.45,561.71 1519.00,562.61"/>
    </edge>
    <edge id=":cluster_1560223947_2399724246_w2" function="walkingarea">
        <lane id=":cluster_1560223947_2399724246_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="1514.54,553.69 1513.01,552.39 1510.15,552.66 1508.86,554.18 1509.86,554.89 1510.84,555.28 1511.80,555.35 1512.73,555.11 1513.65,554.56"/>
    </edge>
    <edge id=":cluster_1560224191_1560224195_2697454310_443598395_0" function="internal">
        <lane id=":cluster_1560224191_1560224195_2697454310_443598395_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1168.18,684.80 1166.96,684.02 1166.54,683.23 1166.92,682.42 1168.10,681.60"/>
    </edge>
    <edge id=":cluster_1560224191_1560224195_2697454310_443598395_c0" function="crossing" crossingEdges="-71028777#2 71028777#2">
        <lane id=":cluster_1560224191_1560224195_2697454310_443598395_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1166.07,680.04 1166.21,686.44" outlineShape="1168.07,680.00 1168.21,686.40 1164.21,686.49 1165.02,686.87 1164.21,686.49 1164.07,680.09 1168.07,679.90 1168.02,678.00 1164.86,679.67"/>
    </edge>
    <edge id=":cluster_1560224191_1560224195_2697454310_443598395_w0" function="walkingarea">
        <lane id=":cluster_1560224191_1560224195_2697454310_443598395_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="1164.07,680.09 1168.07,680.00 1168.02,678.00"/>
    </edge>
    <edge id=":cluster_1560224191_1560224195_2697454310_443598395_w1" function="walkingarea">
        <lane id=":cluster_1560224191_1560224195_2697454310_443598395_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="1168.26,688.39 1168.21,686.40 1164.21,686.49"/>
    </edge>
    <edge id=":cluster_1560224635_270506136_0" function="internal">
        <lane id=":cluster_1560224635_270506136_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="4.67" shape="1309.89,874.13 1308.48,874.45 1307.63,874.19 1307.32,873.35 1307.57,871.93"/>
    </edge>
    <edge id=":cluster_1560224635_270506136_w0" function="walkingarea">
        <lane id=":cluster_1560224635_270506136_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.04" width="4.00" shape="1303.65,873.72 1306.41,870.82 1304.97,869.44 1303.07,869.30 1301.43,870.45 1311.13,880.54 1312.33,878.95 1312.49,876.62 1311.05,875.24 1308.29,878.13"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_0" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.82" length="10.73" shape="1453.60,734.81 1449.55,732.88 1445.93,732.30 1443.43,732.90"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_1" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="19.34" shape="1453.60,734.81 1437.05,724.77"/>
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="19.34" shape="1455.22,732.04 1438.70,722.02"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_3" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.38" length="15.32" shape="1455.22,732.04 1453.10,727.67 1453.97,720.66 1455.17,717.48"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_4" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.66" length="17.39" shape="1455.22,732.04 1452.41,726.27 1452.68,722.30 1456.01,720.12 1459.02,719.95"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_18" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.82" length="4.18" shape="1443.43,732.90 1442.75,733.06 1439.99,735.17"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_19" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.38" length="12.22" shape="1455.17,717.48 1456.87,713.01 1460.85,706.73"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_20" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.66" length="3.41" shape="1459.02,719.95 1462.42,719.75"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_5" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.38" length="5.39" shape="1463.29,708.79 1461.69,711.25 1461.28,713.43 1461.36,713.65"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_6" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="35.20" shape="1463.29,708.79 1439.99,735.17"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_7" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.95" length="11.04" shape="1463.29,708.79 1457.61,714.07 1454.88,715.90"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_8" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1463.29,708.79 1461.91,709.19"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_21" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.38" length="4.41" shape="1461.36,713.65 1462.06,715.35 1464.04,716.99"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_22" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="11.95" length="17.75" shape="1454.88,715.90 1450.41,718.89 1443.51,721.97 1438.70,722.02"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_23" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1461.91,709.19 1461.04,708.98 1460.68,708.16 1460.85,706.73"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_9" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.81" length="10.57" shape="1447.36,707.55 1451.47,709.30 1455.08,709.75 1457.46,709.10"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_10" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="19.18" shape="1447.36,707.55 1464.04,716.99"/>
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_10_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="19.18" shape="1445.72,710.30 1462.42,719.75"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_12" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.09" length="15.09" shape="1445.72,710.30 1448.01,714.62 1447.12,721.55 1445.92,724.53"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_13" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.56" length="16.57" shape="1445.72,710.30 1448.36,715.86 1448.07,719.67 1444.85,721.72 1442.08,721.86"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_24" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_24_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="8.81" length="4.19" shape="1457.46,709.10 1458.21,708.89 1460.85,706.73"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_25" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="10.09" length="12.25" shape="1445.92,724.53 1444.10,729.07 1439.99,735.17"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_26" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_26_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.56" length="3.38" shape="1442.08,721.86 1438.70,722.02"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_14" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.37" length="5.51" shape="1437.63,733.02 1439.34,730.58 1439.82,728.40 1439.71,728.12"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_15" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="35.08" shape="1437.63,733.02 1460.85,706.73"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_16" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="12.20" length="10.02" shape="1437.63,733.02 1443.48,727.85 1445.33,726.64"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_17" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1437.63,733.02 1439.03,732.67"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_27" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_27_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="6.37" length="4.41" shape="1439.71,728.12 1439.05,726.46 1437.05,724.77"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_28" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_28_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="12.20" length="18.84" shape="1445.33,726.64 1450.80,723.06 1457.74,719.93 1462.42,719.75"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_29" function="internal">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_29_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1439.03,732.67 1439.89,732.91 1440.21,733.75 1439.99,735.17"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_c0" function="crossing" crossingEdges="670062907#6">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1454.35,729.64 1451.06,735.13" outlineShape="1456.06,730.66 1452.73,736.24 1450.39,734.92 1449.12,734.49 1452.63,728.61 1456.06,730.66 1452.63,728.61"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_c1" function="crossing" crossingEdges="143308542#11">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1463.12,714.60 1459.89,720.12" outlineShape="1464.90,715.52 1461.56,721.22 1456.06,730.66 1452.63,728.61 1457.16,720.84 1458.16,719.11 1461.40,713.59 1463.14,712.13 1463.01,713.14 1463.25,714.05 1463.87,714.88"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_c2" function="crossing" crossingEdges="-142575674#5 142575674#3">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1458.33,707.21 1463.21,711.35" outlineShape="1459.63,705.69 1464.51,709.83 1463.64,711.03 1463.14,712.13 1463.01,713.14 1463.24,714.00 1456.05,707.90 1456.60,707.80 1458.21,706.99"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_c3" function="crossing" crossingEdges="143308542#8">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1446.69,712.67 1449.89,707.12" outlineShape="1444.91,711.75 1448.15,706.12 1450.55,707.30 1451.87,707.69 1448.43,713.66 1444.96,711.67 1448.43,713.66"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_c4" function="crossing" crossingEdges="143308546#3">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_c4_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1437.95,727.17 1441.24,721.68" outlineShape="1436.23,726.14 1439.52,720.65 1444.96,711.67 1448.43,713.66 1442.95,722.70 1439.66,728.19 1437.91,729.66 1438.06,728.65 1437.84,727.73 1437.23,726.89"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_c5" function="crossing" crossingEdges="52081075#0 -52081075#2">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_c5_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1442.52,734.78 1437.79,730.46" outlineShape="1441.17,736.25 1436.44,731.94 1436.37,731.87 1436.44,731.94 1437.37,730.76 1437.91,729.66 1438.06,728.65 1437.86,727.82 1444.78,734.13 1444.32,734.20 1442.66,734.97"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_w0" function="walkingarea">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.12" width="4.00" shape="1441.17,736.25 1442.65,737.60 1451.26,738.76 1452.82,736.20 1450.39,734.92 1448.19,734.17 1446.17,733.93 1444.32,734.20 1442.66,734.97"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_w1" function="walkingarea">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.39" width="4.00" shape="1464.85,715.61 1466.37,713.02 1466.04,711.12 1464.52,709.82 1463.64,711.03 1463.14,712.13 1463.01,713.14 1463.25,714.05 1463.87,714.88"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_w2" function="walkingarea">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.98" width="4.00" shape="1459.62,705.70 1458.10,704.40 1449.68,703.58 1448.23,706.20 1448.15,706.12 1450.55,707.30 1452.77,707.95 1454.78,708.12 1456.60,707.80 1458.21,706.99"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_w3" function="walkingarea">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="1436.23,726.14 1434.69,728.71 1434.97,730.59 1436.44,731.94 1437.37,730.76 1437.91,729.66 1438.06,728.65 1437.84,727.73 1437.23,726.89"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_w4" function="walkingarea">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_w4_0" index="0" allow="pedestrian" speed="2.78" length="11.01" width="4.00" shape="1458.16,719.11 1461.62,721.13 1456.06,730.66 1452.63,728.61"/>
    </edge>
    <edge id=":cluster_1704693650_1866350919_38920778_671564358_w5" function="walkingarea">
        <lane id=":cluster_1704693650_1866350919_38920778_671564358_w5_0" index="0" allow="pedestrian" speed="2.78" length="10.53" width="4.00" shape="1442.95,722.70 1439.52,720.65 1444.96,711.67 1448.43,713.66"/>
    </edge>
    <edge id=":cluster_2697454309_945141621_w0" function="walkingarea">
        <lane id=":cluster_2697454309_945141621_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="2.00" shape="1319.81,635.57 1318.29,634.27 1316.16,636.80 1317.68,638.10"/>
    </edge>
    <edge id=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_0" function="internal">
        <lane id=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="7.28" length="25.16" shape="1622.65,865.51 1624.35,873.08 1622.94,877.68 1618.41,879.32 1610.76,877.98"/>
    </edge>
    <edge id=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_c0" function="crossing" crossingEdges="670062907#1">
        <lane id=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1608.66,882.73 1613.30,878.32" outlineShape="1607.28,881.29 1611.92,876.87 1614.68,879.77 1616.05,878.31 1614.68,879.77 1610.04,884.18 1615.62,878.03 1615.49,878.22 1613.86,880.21 1612.31,881.78 1610.76,882.68 1609.11,882.61"/>
    </edge>
    <edge id=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_c1" function="crossing" crossingEdges="143308542#16">
        <lane id=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1622.94,868.05 1627.45,863.51" outlineShape="1621.52,866.64 1626.03,862.10 1627.97,864.98 1627.91,865.88 1624.36,869.46 1621.52,866.64 1621.58,868.81 1623.06,870.15 1618.55,874.87 1617.09,873.51 1611.92,876.87 1614.68,879.77 1624.36,869.46"/>
    </edge>
    <edge id=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w0" function="walkingarea">
        <lane id=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.15" width="4.00" shape="1624.36,869.46 1621.52,866.64 1621.58,868.81 1623.06,870.15 1618.55,874.87 1617.09,873.51 1611.92,876.87 1614.68,879.77"/>
    </edge>
    <edge id=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w1" function="walkingarea">
        <lane id=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.70" width="4.00" shape="1607.28,881.29 1605.11,883.36 1614.95,875.61 1616.28,877.10 1615.49,878.22 1613.86,880.21 1612.31,881.78 1610.76,882.68 1609.11,882.61"/>
    </edge>
    <edge id=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w2" function="walkingarea">
        <lane id=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.17" width="4.00" shape="1617.28,876.12 1615.80,874.76 1628.14,859.97 1626.03,862.10 1627.97,864.98 1627.80,867.46 1626.04,869.72 1623.18,871.96 1619.76,874.35"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_0" function="internal">
        <lane id=":cluster_3351106797_5383669310_0_0" index="0" allow="bus delivery bicycle" speed="6.10" length="7.61" shape="1288.44,681.96 1286.92,682.36 1285.82,683.46 1285.15,685.28 1284.91,687.81"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_1" function="internal">
        <lane id=":cluster_3351106797_5383669310_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.40" shape="1288.44,681.96 1278.04,682.21"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_2" function="internal">
        <lane id=":cluster_3351106797_5383669310_2_0" index="0" allow="bicycle" speed="5.41" length="2.58" width="2.00" shape="1288.44,681.96 1286.69,680.93 1286.51,680.40"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_3" function="internal">
        <lane id=":cluster_3351106797_5383669310_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1288.44,681.96 1287.22,681.19"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_12" function="internal">
        <lane id=":cluster_3351106797_5383669310_12_0" index="0" allow="bicycle" speed="5.41" length="7.32" width="2.00" shape="1286.51,680.40 1285.81,678.44 1285.88,675.60 1286.97,673.47"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_13" function="internal">
        <lane id=":cluster_3351106797_5383669310_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1287.22,681.19 1286.80,680.40 1287.18,679.59 1288.36,678.76"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_4" function="internal">
        <lane id=":cluster_3351106797_5383669310_4_0" index="0" allow="bicycle" speed="8.34" length="10.98" width="2.00" shape="1277.97,679.01 1281.07,678.55 1283.03,677.42 1284.71,675.69 1286.97,673.47"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_5" function="internal">
        <lane id=":cluster_3351106797_5383669310_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="10.40" shape="1277.97,679.01 1288.36,678.76"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_6" function="internal">
        <lane id=":cluster_3351106797_5383669310_6_0" index="0" allow="bus delivery bicycle" speed="7.54" length="3.11" shape="1277.97,679.01 1281.04,679.50"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_7" function="internal">
        <lane id=":cluster_3351106797_5383669310_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="1.44" shape="1277.97,679.01 1279.18,679.78"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_14" function="internal">
        <lane id=":cluster_3351106797_5383669310_14_0" index="0" allow="bus delivery bicycle" speed="7.54" length="9.71" shape="1281.04,679.50 1283.22,681.12 1284.51,683.90 1284.91,687.81"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_15" function="internal">
        <lane id=":cluster_3351106797_5383669310_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="3.65" length="3.23" shape="1279.18,679.78 1279.60,680.57 1279.22,681.38 1278.04,682.21"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_8" function="internal">
        <lane id=":cluster_3351106797_5383669310_8_0" index="0" allow="bus delivery bicycle" speed="5.95" length="7.56" shape="1281.71,687.77 1281.50,685.31 1280.82,683.55 1279.67,682.52 1278.04,682.21"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_9" function="internal">
        <lane id=":cluster_3351106797_5383669310_9_0" index="0" allow="pedestrian bicycle" speed="4.17" length="15.69" width="2.00" shape="1281.71,687.77 1282.07,683.19 1283.07,679.28 1284.71,676.04 1286.97,673.47"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_10" function="internal">
        <lane id=":cluster_3351106797_5383669310_10_0" index="0" allow="bus delivery bicycle" speed="7.67" length="12.61" shape="1281.71,687.77 1282.16,683.89 1283.42,681.09 1285.48,679.38 1288.36,678.76"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_11" function="internal">
        <lane id=":cluster_3351106797_5383669310_11_0" index="0" allow="pedestrian bus delivery bicycle" speed="3.65" length="4.67" shape="1281.71,687.77 1282.52,686.58 1283.32,686.19 1284.12,686.60 1284.91,687.81"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_c0" function="crossing" crossingEdges="-71028777#0 71028777#0">
        <lane id=":cluster_3351106797_5383669310_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1286.33,677.21 1286.48,683.61" outlineShape="1288.33,677.16 1288.48,683.56 1284.48,683.65 1284.33,677.26 1288.33,677.16"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_w0" function="walkingarea">
        <lane id=":cluster_3351106797_5383669310_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.96" width="4.00" shape="1278.08,683.81 1278.13,685.81 1280.11,687.76 1283.31,687.79 1286.50,687.82 1288.53,685.56 1288.48,683.56 1284.48,683.65"/>
    </edge>
    <edge id=":cluster_3351106797_5383669310_w1" function="walkingarea">
        <lane id=":cluster_3351106797_5383669310_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.24" width="4.00" shape="1284.33,677.26 1288.33,677.16 1288.28,675.16 1287.63,674.22 1286.32,672.71 1277.88,675.41 1277.93,677.41"/>
    </edge>
    <edge id=":cluster_56231598_56242441_945141732_945141877_0" function="internal">
        <lane id=":cluster_56231598_56242441_945141732_945141877_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="4.71" length="9.29" shape="1158.44,546.05 1156.79,543.70 1156.62,541.93 1157.93,540.74 1160.73,540.12"/>
    </edge>
    <edge id=":cluster_56231598_56242441_945141732_945141877_c0" function="crossing" crossingEdges="143308542#3">
        <lane id=":cluster_56231598_56242441_945141732_945141877_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1160.61,534.91 1158.29,540.88" outlineShape="1162.41,535.81 1160.11,541.70 1159.01,544.55 1155.27,543.12 1155.70,542.02 1156.42,540.15 1158.75,534.19 1162.46,535.64 1163.55,532.84"/>
    </edge>
    <edge id=":cluster_56231598_56242441_945141732_945141877_c1" function="crossing" crossingEdges="143308546#15">
        <lane id=":cluster_56231598_56242441_945141732_945141877_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1157.14,543.84 1154.84,549.81" outlineShape="1159.04,544.46 1156.79,550.32 1155.62,553.32 1156.70,550.52 1152.97,549.09 1155.27,543.12 1159.01,544.55 1155.27,543.12"/>
    </edge>
    <edge id=":cluster_56231598_56242441_945141732_945141877_w0" function="walkingarea">
        <lane id=":cluster_56231598_56242441_945141732_945141877_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.51" width="4.00" shape="1158.75,534.19 1162.46,535.64 1163.55,532.84 1155.62,553.32 1156.70,550.52 1152.97,549.09"/>
    </edge>
    <edge id=":cluster_56231598_56242441_945141732_945141877_w1" function="walkingarea">
        <lane id=":cluster_56231598_56242441_945141732_945141877_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.17" width="4.00" shape="1156.42,540.15 1160.15,541.60 1159.01,544.55 1155.27,543.12"/>
    </edge>

    <edge id="-142575656#10" from="1560224022" to="283720461" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified">
        <lane id="-142575656#10_0" index="0" allow="pedestrian" speed="13.89" length="15.95" width="2.00" shape="1564.22,600.74 1576.23,611.24">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="-142575656#10_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="15.95" shape="1562.51,602.70 1574.52,613.20">
            <param key="origId" value="142575656"/>
        </lane>
    </edge>
    <edge id="-142575656#11" from="1568241535" to="1560224022" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified">
        <lane id="-142575656#11_0" index="0" allow="pedestrian" speed="13.89" length="21.37" width="2.00" shape="1537.47,577.10 1553.46,591.27">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="-142575656#11_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="21.37" shape="1535.75,579.04 1551.74,593.22">
            <param key="origId" value="142575656"/>
        </lane>
    </edge>
    <edge id="-142575656#12" from="cluster_1560223947_2399724246" to="1568241535" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified" shape="1512.26,561.28 1530.93,576.91">
        <lane id="-142575656#12_0" index="0" allow="pedestrian" speed="13.89" length="11.86" width="2.00" shape="1520.52,562.71 1529.61,570.33">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="-142575656#12_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="11.86" shape="1518.85,564.71 1527.94,572.32">
            <param key="origId" value="142575656"/>
        </lane>
        <param key="origFrom" value="1560223947"/>
    </edge>
    <edge id="-142575656#14" from="1560223884" to="cluster_1560223947_2399724246" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified" shape="1476.29,530.66 1509.04,558.54">
        <lane id="-142575656#14_0" index="0" allow="pedestrian" speed="13.89" length="34.90" width="2.00" shape="1482.93,530.80 1509.51,553.42">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="-142575656#14_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="34.90" shape="1481.25,532.78 1507.82,555.40">
            <param key="origId" value="142575656"/>
        </lane>
        <param key="origTo" value="2399724246"/>
    </edge>
    <edge id="-142575656#7" from="283719736" to="1560224207" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified">
        <lane id="-142575656#7_0" index="0" allow="pedestrian" speed="13.89" length="54.82" width="2.00" shape="1611.30,640.79 1653.66,675.59">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="-142575656#7_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="54.82" shape="1609.65,642.80 1652.01,677.60">
            <param key="origId" value="142575656"/>
        </lane>
    </edge>
    <edge id="-142575656#8" from="1568241573" to="283719736" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified">
        <lane id="-142575656#8_0" index="0" allow="pedestrian" speed="13.89" length="18.23" width="2.00" shape="1590.75,623.31 1604.59,635.18">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="-142575656#8_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="18.23" shape="1589.06,625.29 1602.90,637.15">
            <param key="origId" value="142575656"/>
        </lane>
    </edge>
    <edge id="-142575656#9" from="283720461" to="1568241573" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified">
        <lane id="-142575656#9_0" index="0" allow="pedestrian" speed="13.89" length="3.87" width="2.00" shape="1579.78,614.24 1582.78,616.67">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="-142575656#9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="3.87" shape="1578.14,616.26 1581.15,618.69">
            <param key="origId" value="142575656"/>
        </lane>
    </edge>
    <edge id="-142575674#0" from="283721348" to="1560224022" name="Gottfried-Leibniz-Straße" priority="5" type="highway.unclassified">
        <lane id="-142575674#0_0" index="0" allow="pedestrian" speed="13.89" length="0.46" width="2.00" shape="1547.84,602.13 1548.15,601.79">
            <param key="origId" value="142575674"/>
        </lane>
        <lane id="-142575674#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.46" shape="1549.79,603.86 1550.09,603.52">
            <param key="origId" value="142575674"/>
        </lane>
    </edge>
    <edge id="-142575674#1" from="5750123851" to="283721348" name="Gottfried-Leibniz-Straße" priority="5" type="highway.unclassified">
        <lane id="-142575674#1_0" index="0" allow="pedestrian" speed="13.89" length="48.16" width="2.00" shape="1512.66,642.35 1544.37,606.10">
            <param key="origId" value="142575674"/>
        </lane>
        <lane id="-142575674#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="48.16" shape="1514.62,644.06 1546.32,607.82">
            <param key="origId" value="142575674"/>
        </lane>
    </edge>
    <edge id="-142575674#2" from="1560224186" to="5750123851" name="Gottfried-Leibniz-Straße" priority="5" type="highway.unclassified">
        <lane id="-142575674#2_0" index="0" allow="pedestrian" speed="13.89" length="22.69" width="2.00" shape="1494.20,663.45 1509.14,646.38">
            <param key="origId" value="142575674"/>
        </lane>
        <lane id="-142575674#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="22.69" shape="1496.15,665.17 1511.10,648.10">
            <param key="origId" value="142575674"/>
        </lane>
    </edge>
    <edge id="-142575674#5" from="cluster_1704693650_1866350919_38920778_671564358" to="1560224186" name="Gottfried-Leibniz-Straße" priority="5" type="highway.unclassified" shape="1456.46,714.40 1461.96,707.89 1463.68,705.87 1492.57,671.69">
        <lane id="-142575674#5_0" index="0" allow="pedestrian" speed="13.89" length="40.20" width="2.00" shape="1458.86,705.05 1460.48,703.15 1484.82,674.36">
            <param key="origId" value="142575674"/>
        </lane>
        <lane id="-142575674#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="40.20" shape="1460.85,706.73 1462.46,704.83 1486.80,676.04">
            <param key="origId" value="142575674"/>
        </lane>
        <param key="origFrom" value="38920778"/>
    </edge>
    <edge id="-142575688#0" from="294829881" to="1560224186" name="Kekuléstraße" priority="5" type="highway.unclassified">
        <lane id="-142575688#0_0" index="0" allow="pedestrian" speed="13.89" length="43.21" width="2.00" shape="1457.84,634.81 1489.97,663.71">
            <param key="origId" value="142575688"/>
        </lane>
        <lane id="-142575688#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="43.21" shape="1456.10,636.74 1488.23,665.64">
            <param key="origId" value="142575688"/>
        </lane>
    </edge>
    <edge id="-142575688#1" from="1560224026" to="294829881" name="Kekuléstraße" priority="5" type="highway.unclassified">
        <lane id="-142575688#1_0" index="0" allow="pedestrian" speed="13.89" length="38.44" width="2.00" shape="1420.76,603.04 1450.02,627.97">
            <param key="origId" value="142575688"/>
        </lane>
        <lane id="-142575688#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="38.44" shape="1419.07,605.01 1448.33,629.95">
            <param key="origId" value="142575688"/>
        </lane>
    </edge>
    <edge id="-142575688#2" from="2531797968" to="1560224026" name="Kekuléstraße" priority="5" type="highway.unclassified">
        <lane id="-142575688#2_0" index="0" allow="pedestrian" speed="13.89" length="0.80" width="2.00" shape="1412.22,595.79 1412.83,596.31">
            <param key="origId" value="142575688"/>
        </lane>
        <lane id="-142575688#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.80" shape="1410.54,597.78 1411.15,598.29">
            <param key="origId" value="142575688"/>
        </lane>
    </edge>
    <edge id="-142575688#3" from="1560223979" to="2531797968" name="Kekuléstraße" priority="5" type="highway.unclassified" shape="1380.48,574.48 1386.94,579.94 1405.64,595.73">
        <lane id="-142575688#3_0" index="0" allow="pedestrian" speed="13.89" length="20.34" width="2.00" shape="1388.73,575.96 1389.65,576.73 1404.27,589.08">
            <param key="origId" value="142575688"/>
        </lane>
        <lane id="-142575688#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="20.34" shape="1387.05,577.94 1387.97,578.72 1402.59,591.06">
            <param key="origId" value="142575688"/>
        </lane>
    </edge>
    <edge id="-142575688#4" from="1293775053" to="1560223979" name="Kekuléstraße" priority="5" type="highway.unclassified" shape="1346.55,545.27 1372.78,567.74 1380.48,574.48">
        <lane id="-142575688#4_0" index="0" allow="pedestrian" speed="13.89" length="35.03" width="2.00" shape="1351.21,543.73 1375.53,564.56 1377.80,566.55">
            <param key="origId" value="142575688"/>
        </lane>
        <lane id="-142575688#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="35.03" shape="1349.52,545.71 1373.83,566.53 1376.09,568.51">
            <param key="origId" value="142575688"/>
        </lane>
    </edge>
    <edge id="-142575689" from="38919594" to="1560224485" name="Kroneckerstraße" priority="5" type="highway.unclassified" shape="1265.83,769.39 1271.70,774.97 1314.05,814.06 1319.45,819.02 1340.53,839.67">
        <lane id="-142575689_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="88.20" shape="1272.08,773.12 1272.79,773.80 1315.13,812.88 1320.55,817.86 1336.44,833.42">
            <param key="origId" value="142575689"/>
        </lane>
    </edge>
    <edge id="-142575691#0" from="4931609738" to="1560224076" name="Magnusstraße" priority="5" type="highway.unclassified" shape="1349.12,611.75 1337.01,625.52 1329.15,634.47">
        <lane id="-142575691#0_0" index="0" allow="pedestrian" speed="13.89" length="19.32" width="2.00" shape="1350.45,616.60 1340.16,628.29 1337.69,631.11">
            <param key="origId" value="142575691"/>
        </lane>
        <lane id="-142575691#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="19.32" shape="1348.50,614.88 1338.21,626.58 1335.74,629.39">
            <param key="origId" value="142575691"/>
        </lane>
    </edge>
    <edge id="-142575691#1" from="1560223979" to="4931609738" name="Magnusstraße" priority="5" type="highway.unclassified" shape="1380.48,574.48 1377.12,578.48 1349.12,611.75">
        <lane id="-142575691#1_0" index="0" allow="pedestrian" speed="13.89" length="39.14" width="2.00" shape="1379.05,582.71 1353.85,612.65">
            <param key="origId" value="142575691"/>
        </lane>
        <lane id="-142575691#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="39.14" shape="1377.06,581.03 1351.86,610.98">
            <param key="origId" value="142575691"/>
        </lane>
    </edge>
    <edge id="-142575691#2" from="cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410" to="1560223979" name="Magnusstraße" priority="5" type="highway.unclassified" shape="1423.69,524.32 1385.97,568.12 1380.48,574.48">
        <lane id="-142575691#2_0" index="0" allow="pedestrian" speed="13.89" length="77.64" width="2.00" shape="1439.07,512.90 1389.15,570.86 1388.40,571.73">
            <param key="origId" value="142575691"/>
        </lane>
        <lane id="-142575691#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="77.64" shape="1437.10,511.21 1387.18,569.16 1386.43,570.03">
            <param key="origId" value="142575691"/>
        </lane>
        <param key="origFrom" value="1292264930"/>
    </edge>
    <edge id="-142575704#0" from="5059158624" to="1560224383" name="Volmerstraße" priority="5" type="highway.unclassified">
        <lane id="-142575704#0_0" index="0" allow="pedestrian" speed="13.89" length="73.21" width="2.00" shape="1611.65,737.93 1563.23,792.84">
            <param key="origId" value="142575704"/>
        </lane>
        <lane id="-142575704#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="73.21" shape="1609.70,736.21 1561.28,791.12">
            <param key="origId" value="142575704"/>
        </lane>
    </edge>
    <edge id="-142575704#1" from="1560224207" to="5059158624" name="Volmerstraße" priority="5" type="highway.unclassified">
        <lane id="-142575704#1_0" index="0" allow="pedestrian" speed="13.89" length="60.16" width="2.00" shape="1654.75,689.07 1614.96,734.18">
            <param key="origId" value="142575704"/>
        </lane>
        <lane id="-142575704#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="60.16" shape="1652.80,687.35 1613.01,732.46">
            <param key="origId" value="142575704"/>
        </lane>
    </edge>
    <edge id="-143308493#2" from="702256926" to="671564384" name="Erich-Thilo-Straße" priority="4" type="highway.residential">
        <lane id="-143308493#2_0" index="0" allow="pedestrian" speed="13.89" length="68.17" width="2.00" shape="1510.18,832.44 1463.93,882.52">
            <param key="origId" value="143308493"/>
        </lane>
        <lane id="-143308493#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="68.17" shape="1508.27,830.68 1462.02,880.76">
            <param key="origId" value="143308493"/>
        </lane>
    </edge>
    <edge id="-143308493#3" from="671564363" to="702256926" name="Erich-Thilo-Straße" priority="4" type="highway.residential">
        <lane id="-143308493#3_0" index="0" allow="pedestrian" speed="13.89" length="24.26" width="2.00" shape="1530.57,811.42 1513.64,828.80">
            <param key="origId" value="143308493"/>
        </lane>
        <lane id="-143308493#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="24.26" shape="1528.71,809.61 1511.78,826.98">
            <param key="origId" value="143308493"/>
        </lane>
    </edge>
    <edge id="-143308505#0" from="1568241433" to="cluster_1560223947_2399724246" name="Gustav-Kirchhoff-Straße" priority="5" type="highway.unclassified" shape="1538.93,530.05 1512.26,561.28">
        <lane id="-143308505#0_0" index="0" allow="pedestrian" speed="13.89" length="28.69" width="2.00" shape="1538.80,536.67 1520.16,558.49">
            <param key="origId" value="143308505"/>
        </lane>
        <lane id="-143308505#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="28.69" shape="1536.82,534.99 1518.19,556.80">
            <param key="origId" value="143308505"/>
        </lane>
        <param key="origTo" value="1560223947"/>
    </edge>
    <edge id="-143308600#0" from="1421174996" to="664166133" name="Zum Trudelturm" priority="2" type="highway.service">
        <lane id="-143308600#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="10.73" shape="1206.66,803.91 1214.77,810.94">
            <param key="origId" value="143308600"/>
        </lane>
    </edge>
    <edge id="-143308600#1" from="269366969" to="1421174996" name="Zum Trudelturm" priority="2" type="highway.service">
        <lane id="-143308600#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="5.61" shape="1198.64,796.96 1202.88,800.63">
            <param key="origId" value="143308600"/>
        </lane>
    </edge>
    <edge id="-143308646" from="1568241572" to="1568241573" priority="2" type="highway.service">
        <lane id="-143308646_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="30.71" shape="1610.61,595.89 1590.04,618.69">
            <param key="origId" value="143308646"/>
        </lane>
    </edge>
    <edge id="-143308686" from="1568241535" to="1568241433" priority="2" type="highway.service" shape="1530.93,576.91 1555.03,547.70 1554.55,543.17 1538.93,530.05">
        <lane id="-143308686_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="45.82" shape="1534.29,570.32 1553.37,547.20 1553.03,543.98 1543.37,535.87">
            <param key="origId" value="143308686"/>
        </lane>
    </edge>
    <edge id="-246099078" from="2531797971" to="2531797968" priority="2" type="highway.service">
        <lane id="-246099078_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="28.31" shape="1380.77,621.25 1399.60,600.11">
            <param key="origId" value="246099078"/>
        </lane>
    </edge>
    <edge id="-24733697#0" from="269366968" to="38919594" name="Boveristraße" priority="2" type="highway.service" shape="1239.44,745.64 1258.88,763.15 1260.22,764.36 1265.83,769.39">
        <lane id="-24733697#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="21.10" shape="1245.89,749.30 1259.95,761.96 1261.29,763.17 1261.57,763.42">
            <param key="origId" value="24733697"/>
        </lane>
    </edge>
    <edge id="-24733697#1" from="1568241634" to="269366968" name="Boveristraße" priority="2" type="highway.service">
        <lane id="-24733697#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="50.89" shape="1197.36,705.61 1235.19,739.66">
            <param key="origId" value="24733697"/>
        </lane>
    </edge>
    <edge id="-24733698#0" from="1560592828" to="38919594" name="Brook-Taylor-Straße" priority="5" type="highway.unclassified">
        <lane id="-24733698#0_0" index="0" allow="pedestrian" speed="13.89" length="86.19" width="2.00" shape="1330.27,704.53 1272.40,768.39">
            <param key="origId" value="24733698"/>
        </lane>
        <lane id="-24733698#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="86.19" shape="1328.35,702.78 1270.47,766.65">
            <param key="origId" value="24733698"/>
        </lane>
    </edge>
    <edge id="-24733698#1" from="671564357" to="1560592828" name="Brook-Taylor-Straße" priority="5" type="highway.unclassified" shape="1353.21,672.34 1349.01,677.09 1347.35,678.96 1331.94,696.43">
        <lane id="-24733698#1_0" index="0" allow="pedestrian" speed="13.89" length="16.23" width="2.00" shape="1350.69,681.53 1350.50,681.74 1339.95,693.69">
            <param key="origId" value="24733698"/>
        </lane>
        <lane id="-24733698#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="16.23" shape="1348.74,679.80 1348.55,680.02 1338.00,691.97">
            <param key="origId" value="24733698"/>
        </lane>
    </edge>
    <edge id="-24791992" from="269366969" to="269366968" name="Brook-Taylor-Straße" priority="2" type="highway.service">
        <lane id="-24791992_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="56.65" shape="1196.08,792.58 1233.46,750.02">
            <param key="origId" value="24791992"/>
        </lane>
    </edge>
    <edge id="-25728863#0" from="1560224502" to="671564384" priority="2" type="highway.service" shape="1428.21,858.50 1447.69,874.62 1457.33,883.48">
        <lane id="-25728863#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="29.66" shape="1430.48,858.30 1448.74,873.41 1453.12,877.44">
            <param key="origId" value="25728863"/>
        </lane>
    </edge>
    <edge id="-25728863#1" from="1560224389" to="1560224502" priority="2" type="highway.service">
        <lane id="-25728863#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="65.00" shape="1378.96,808.80 1425.76,853.92">
            <param key="origId" value="25728863"/>
        </lane>
    </edge>
    <edge id="-26004868#0" from="287944369" to="283719736" name="Bunsenstraße" priority="2" type="highway.service">
        <lane id="-26004868#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="8.33" length="27.87" shape="1580.58,666.30 1598.81,645.22">
            <param key="origId" value="26004868"/>
        </lane>
    </edge>
    <edge id="-26004868#1" from="283721473" to="287944369" name="Bunsenstraße" priority="2" type="highway.service">
        <lane id="-26004868#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="8.33" length="27.07" shape="1558.66,691.96 1576.22,671.36">
            <param key="origId" value="26004868"/>
        </lane>
    </edge>
    <edge id="-26004868#2" from="1560224186" to="283721473" name="Bunsenstraße" priority="2" type="highway.service" shape="1492.57,671.69 1538.60,710.01 1545.24,709.34 1558.25,694.91">
        <lane id="-26004868#2_0" index="0" allow="pedestrian bus delivery bicycle" speed="8.33" length="69.52" shape="1502.29,677.70 1539.11,708.35 1544.47,707.81 1555.34,695.75">
            <param key="origId" value="26004868"/>
        </lane>
    </edge>
    <edge id="-26843019#0" from="3352174129" to="1560224026" priority="2" type="highway.service">
        <lane id="-26843019#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="17.15" shape="1431.18,585.43 1419.98,598.42">
            <param key="origId" value="26843019"/>
        </lane>
    </edge>
    <edge id="-26843019#1" from="3352174126" to="3352174129" priority="2" type="highway.service">
        <lane id="-26843019#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="30.74" shape="1454.52,558.35 1434.45,581.64">
            <param key="origId" value="26843019"/>
        </lane>
    </edge>
    <edge id="-26843019#2" from="3352174125" to="3352174126" priority="2" type="highway.service">
        <lane id="-26843019#2_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="2.10" shape="1459.16,552.98 1457.79,554.56">
            <param key="origId" value="26843019"/>
        </lane>
    </edge>
    <edge id="-26843019#3" from="1560223884" to="3352174125" priority="2" type="highway.service" shape="1476.29,530.66 1469.80,538.20 1459.63,549.99">
        <lane id="-26843019#3_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="15.92" shape="1472.83,537.13 1471.01,539.24 1462.44,549.19">
            <param key="origId" value="26843019"/>
        </lane>
    </edge>
    <edge id="-28888490#0" from="4934972814" to="294829881" priority="2" type="highway.service" shape="1477.39,597.71 1473.35,603.01 1470.06,609.94 1451.51,634.76">
        <lane id="-28888490#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="30.60" shape="1474.38,604.57 1471.44,610.77 1457.23,629.78">
            <param key="origId" value="28888490"/>
        </lane>
    </edge>
    <edge id="-28888490#1" from="4934972812" to="4934972814" priority="2" type="highway.service">
        <lane id="-28888490#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="0.75" shape="1483.80,592.62 1483.31,593.19">
            <param key="origId" value="28888490"/>
        </lane>
    </edge>
    <edge id="-28888490#2" from="4934972810" to="4934972812" priority="2" type="highway.service">
        <lane id="-28888490#2_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="1.18" shape="1493.96,580.78 1493.19,581.67">
            <param key="origId" value="28888490"/>
        </lane>
    </edge>
    <edge id="-28888490#3" from="294830185" to="4934972810" priority="2" type="highway.service">
        <lane id="-28888490#3_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="0.20" shape="1501.78,571.50 1501.65,571.66">
            <param key="origId" value="28888490"/>
        </lane>
    </edge>
    <edge id="-503159209" from="4934972809" to="4934972810" priority="2" type="highway.service">
        <lane id="-503159209_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="21.90" shape="1518.53,594.31 1501.80,580.18">
            <param key="origId" value="503159209"/>
        </lane>
    </edge>
    <edge id="-503159210" from="4934972811" to="4934972812" priority="2" type="highway.service">
        <lane id="-503159210_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="21.61" shape="1508.79,605.47 1491.90,591.99">
            <param key="origId" value="503159210"/>
        </lane>
    </edge>
    <edge id="-503159211" from="4934972813" to="4934972814" priority="2" type="highway.service">
        <lane id="-503159211_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="21.39" shape="1498.69,616.98 1482.06,603.54">
            <param key="origId" value="503159211"/>
        </lane>
    </edge>
    <edge id="-52081075#2" from="1560224389" to="cluster_1704693650_1866350919_38920778_671564358" name="Newtonstraße" priority="5" type="highway.unclassified" shape="1372.62,804.91 1404.99,771.21 1435.83,737.37 1438.53,734.40 1444.79,727.54">
        <lane id="-52081075#2_0" index="0" allow="pedestrian" speed="13.89" length="91.67" width="2.00" shape="1373.19,798.26 1401.92,768.34 1432.73,734.54 1435.43,731.57 1435.70,731.27">
            <param key="origId" value="52081075"/>
        </lane>
        <lane id="-52081075#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="91.67" shape="1375.06,800.06 1403.82,770.12 1434.65,736.29 1437.35,733.32 1437.63,733.02">
            <param key="origId" value="52081075"/>
        </lane>
        <param key="origTo" value="671564358"/>
    </edge>
    <edge id="-52081075#3" from="1560224485" to="1560224389" name="Newtonstraße" priority="5" type="highway.unclassified">
        <lane id="-52081075#3_0" index="0" allow="pedestrian" speed="13.89" length="36.64" width="2.00" shape="1341.08,832.89 1365.93,805.96">
            <param key="origId" value="52081075"/>
        </lane>
        <lane id="-52081075#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="36.64" shape="1342.99,834.65 1367.84,807.73">
            <param key="origId" value="52081075"/>
        </lane>
    </edge>
    <edge id="-52081075#4" from="cluster_1560224635_270506136" to="1560224485" name="Newtonstraße" priority="5" type="highway.unclassified" shape="1306.27,875.61 1340.53,839.67">
        <lane id="-52081075#4_0" index="0" allow="pedestrian" speed="13.89" length="38.96" width="2.00" shape="1305.69,870.13 1332.57,841.93">
            <param key="origId" value="52081075"/>
        </lane>
        <lane id="-52081075#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="38.96" shape="1307.57,871.93 1334.45,843.73">
            <param key="origId" value="52081075"/>
        </lane>
        <param key="origFrom" value="270506136"/>
    </edge>
    <edge id="-558307101" from="5383669304" to="5383669309" priority="2" type="highway.service" shape="1226.67,700.75 1257.46,726.86 1263.16,727.38 1267.87,726.14 1283.30,711.01">
        <lane id="-558307101_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="63.12" shape="1227.70,699.53 1258.11,725.31 1263.02,725.76 1267.05,724.70 1277.16,714.79">
            <param key="origId" value="558307101"/>
        </lane>
    </edge>
    <edge id="-558307102#0" from="5383669309" to="cluster_3351106797_5383669310" priority="2" type="highway.service" shape="1283.30,711.01 1283.30,688.29 1283.38,680.48">
        <lane id="-558307102#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="17.98" shape="1281.70,705.75 1281.70,688.29 1281.71,687.77">
            <param key="origId" value="558307102"/>
        </lane>
        <param key="origTo" value="5383669310"/>
    </edge>
    <edge id="-558307102#1" from="5383669308" to="5383669309" priority="2" type="highway.service">
        <lane id="-558307102#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="5.26" shape="1290.99,720.73 1287.22,717.06">
            <param key="origId" value="558307102"/>
        </lane>
    </edge>
    <edge id="-71028777#0" from="cluster_3351106797_5383669310" to="1560592828" name="Carl-Scheele-Straße" priority="5" type="highway.unclassified" shape="1283.38,680.48 1310.83,679.82 1316.45,681.94 1327.48,692.26 1331.94,696.43">
        <lane id="-71028777#0_0" index="0" allow="pedestrian" speed="13.89" length="44.58" width="2.00" shape="1288.30,676.16 1311.55,675.60 1318.71,678.30 1329.44,688.34">
            <param key="origId" value="71028777"/>
        </lane>
        <lane id="-71028777#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="44.58" shape="1288.36,678.76 1311.10,678.21 1317.31,680.55 1327.66,690.24">
            <param key="origId" value="71028777"/>
        </lane>
        <param key="origFrom" value="5383669310"/>
    </edge>
    <edge id="-71028777#2" from="cluster_1560224191_1560224195_2697454310_443598395" to="cluster_3351106797_5383669310" name="Carl-Scheele-Straße" priority="5" type="highway.unclassified" shape="1173.68,683.07 1182.04,682.88 1278.74,680.59">
        <lane id="-71028777#2_0" index="0" allow="pedestrian" speed="13.89" length="109.89" width="2.00" shape="1168.05,679.00 1181.94,678.68 1277.90,676.41">
            <param key="origId" value="71028777"/>
        </lane>
        <lane id="-71028777#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="109.89" shape="1168.10,681.60 1182.00,681.28 1277.97,679.01">
            <param key="origId" value="71028777"/>
        </lane>
        <param key="origFrom" value="1560224195"/>
        <param key="origTo" value="3351106797"/>
    </edge>
    <edge id="114188637" from="1293775032" to="1560223912" priority="1" type="highway.footway" spreadType="center">
        <lane id="114188637_0" index="0" allow="pedestrian" speed="2.78" length="7.91" width="2.00" shape="1293.24,558.12 1298.11,551.89">
            <param key="origId" value="114188637"/>
        </lane>
    </edge>
    <edge id="114188639" from="1293775049" to="1293775050" priority="1" type="highway.footway" spreadType="center">
        <lane id="114188639_0" index="0" allow="pedestrian" speed="2.78" length="7.59" width="2.00" shape="1318.04,579.07 1323.08,573.40">
            <param key="origId" value="114188639"/>
        </lane>
    </edge>
    <edge id="114188641" from="1293775050" to="1560223964" priority="1" type="highway.steps" spreadType="center">
        <lane id="114188641_0" index="0" allow="pedestrian" speed="1.39" length="4.66" width="2.00" shape="1323.08,573.40 1325.91,569.70">
            <param key="origId" value="114188641"/>
        </lane>
    </edge>
    <edge id="126520113" from="cluster_1560224635_270506136" to="1560224502" priority="1" type="highway.footway" spreadType="center" shape="1306.27,875.61 1313.68,881.22 1428.21,858.50">
        <lane id="126520113_0" index="0" allow="pedestrian" speed="2.78" length="113.11" width="2.00" shape="1311.73,879.74 1313.68,881.22 1422.23,859.69">
            <param key="origId" value="126520113"/>
        </lane>
        <param key="origFrom" value="270506136"/>
    </edge>
    <edge id="128643752" from="1421174997" to="1421174999" priority="1" type="highway.footway" spreadType="center">
        <lane id="128643752_0" index="0" allow="pedestrian" speed="2.78" length="10.39" width="2.00" shape="1195.47,816.67 1203.54,823.23">
            <param key="origId" value="128643752"/>
        </lane>
    </edge>
    <edge id="128643753#0" from="38920751" to="671564318" priority="1" type="highway.footway" spreadType="center">
        <lane id="128643753#0_0" index="0" allow="pedestrian" speed="2.78" length="0.44" width="2.00" shape="1209.52,563.58 1209.70,563.17">
            <param key="origId" value="128643753"/>
        </lane>
    </edge>
    <edge id="128643753#1" from="671564318" to="671564342" priority="1" type="highway.footway" spreadType="center" shape="1211.58,558.80 1215.75,555.93 1219.36,553.47 1221.06,552.30 1230.15,540.33">
        <lane id="128643753#1_0" index="0" allow="pedestrian" speed="2.78" length="17.36" width="2.00" shape="1219.14,553.62 1219.36,553.47 1221.06,552.30 1230.15,540.33">
            <param key="origId" value="128643753"/>
        </lane>
    </edge>
    <edge id="128648606" from="283722835" to="1421187927" priority="1" type="highway.steps" spreadType="center">
        <lane id="128648606_0" index="0" allow="pedestrian" speed="1.39" length="1.99" width="2.00" shape="1566.95,702.58 1568.50,703.83">
            <param key="origId" value="128648606"/>
        </lane>
    </edge>
    <edge id="128648607" from="1421187916" to="1421187922" priority="1" type="highway.steps" spreadType="center">
        <lane id="128648607_0" index="0" allow="pedestrian" speed="1.39" length="1.21" width="2.00" shape="1593.13,686.76 1592.37,687.70">
            <param key="origId" value="128648607"/>
        </lane>
    </edge>
    <edge id="142575656#10" from="283720461" to="1560224022" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified">
        <lane id="142575656#10_0" index="0" allow="pedestrian" speed="13.89" length="15.95" width="2.00" shape="1570.70,617.57 1558.69,607.07">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="142575656#10_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="15.95" shape="1572.41,615.61 1560.40,605.11">
            <param key="origId" value="142575656"/>
        </lane>
    </edge>
    <edge id="142575656#11" from="1560224022" to="1568241535" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified">
        <lane id="142575656#11_0" index="0" allow="pedestrian" speed="13.89" length="21.37" width="2.00" shape="1547.89,597.56 1531.90,583.38">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="142575656#11_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="21.37" shape="1549.61,595.61 1533.62,581.44">
            <param key="origId" value="142575656"/>
        </lane>
    </edge>
    <edge id="142575656#12" from="1568241535" to="cluster_1560223947_2399724246" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified" shape="1530.93,576.91 1512.26,561.28">
        <lane id="142575656#12_0" index="0" allow="pedestrian" speed="13.89" length="11.86" width="2.00" shape="1524.22,576.77 1515.12,569.16">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="142575656#12_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="11.86" shape="1525.89,574.77 1516.79,567.16">
            <param key="origId" value="142575656"/>
        </lane>
        <param key="origTo" value="1560223947"/>
    </edge>
    <edge id="142575656#14" from="cluster_1560223947_2399724246" to="1560223884" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified" shape="1509.04,558.54 1476.29,530.66">
        <lane id="142575656#14_0" index="0" allow="pedestrian" speed="13.89" length="34.90" width="2.00" shape="1504.06,559.82 1477.49,537.20">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="142575656#14_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="34.90" shape="1505.75,557.84 1479.17,535.22">
            <param key="origId" value="142575656"/>
        </lane>
        <param key="origFrom" value="2399724246"/>
    </edge>
    <edge id="142575656#7" from="1560224207" to="283719736" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified">
        <lane id="142575656#7_0" index="0" allow="pedestrian" speed="13.89" length="54.82" width="2.00" shape="1648.33,682.08 1605.97,647.28">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="142575656#7_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="54.82" shape="1649.98,680.07 1607.62,645.27">
            <param key="origId" value="142575656"/>
        </lane>
    </edge>
    <edge id="142575656#8" from="283719736" to="1568241573" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified">
        <lane id="142575656#8_0" index="0" allow="pedestrian" speed="13.89" length="18.23" width="2.00" shape="1599.12,641.55 1585.28,629.69">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="142575656#8_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="18.23" shape="1600.81,639.58 1586.98,627.72">
            <param key="origId" value="142575656"/>
        </lane>
    </edge>
    <edge id="142575656#9" from="1568241573" to="283720461" name="Albert-Einstein-Straße" priority="5" type="highway.unclassified">
        <lane id="142575656#9_0" index="0" allow="pedestrian" speed="13.89" length="3.87" width="2.00" shape="1577.50,623.20 1574.49,620.77">
            <param key="origId" value="142575656"/>
        </lane>
        <lane id="142575656#9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="3.87" shape="1579.13,621.18 1576.13,618.74">
            <param key="origId" value="142575656"/>
        </lane>
    </edge>
    <edge id="142575674#0" from="1560224022" to="283721348" name="Gottfried-Leibniz-Straße" priority="5" type="highway.unclassified">
        <lane id="142575674#0_0" index="0" allow="pedestrian" speed="13.89" length="0.46" width="2.00" shape="1554.43,607.36 1554.13,607.70">
            <param key="origId" value="142575674"/>
        </lane>
        <lane id="142575674#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.46" shape="1552.49,605.64 1552.18,605.98">
            <param key="origId" value="142575674"/>
        </lane>
    </edge>
    <edge id="142575674#1" from="283721348" to="5750123851" name="Gottfried-Leibniz-Straße" priority="5" type="highway.unclassified">
        <lane id="142575674#1_0" index="0" allow="pedestrian" speed="13.89" length="48.16" width="2.00" shape="1550.69,611.63 1518.99,647.88">
            <param key="origId" value="142575674"/>
        </lane>
        <lane id="142575674#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="48.16" shape="1548.73,609.92 1517.03,646.17">
            <param key="origId" value="142575674"/>
        </lane>
    </edge>
    <edge id="142575674#2" from="5750123851" to="1560224186" name="Gottfried-Leibniz-Straße" priority="5" type="highway.unclassified">
        <lane id="142575674#2_0" index="0" allow="pedestrian" speed="13.89" length="22.69" width="2.00" shape="1515.46,651.92 1500.52,668.99">
            <param key="origId" value="142575674"/>
        </lane>
        <lane id="142575674#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="22.69" shape="1513.50,650.20 1498.56,667.27">
            <param key="origId" value="142575674"/>
        </lane>
    </edge>
    <edge id="142575674#3" from="1560224186" to="cluster_1704693650_1866350919_38920778_671564358" name="Gottfried-Leibniz-Straße" priority="5" type="highway.unclassified" shape="1492.57,671.69 1463.68,705.87 1461.96,707.89 1456.46,714.40">
        <lane id="142575674#3_0" index="0" allow="pedestrian" speed="13.89" length="40.20" width="2.00" shape="1491.23,679.78 1466.89,708.58 1465.28,710.47">
            <param key="origId" value="142575674"/>
        </lane>
        <lane id="142575674#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="40.20" shape="1489.25,678.10 1464.90,706.90 1463.29,708.79">
            <param key="origId" value="142575674"/>
        </lane>
        <param key="origTo" value="38920778"/>
    </edge>
    <edge id="142575688#0" from="1560224186" to="294829881" name="Kekuléstraße" priority="5" type="highway.unclassified">
        <lane id="142575688#0_0" index="0" allow="pedestrian" speed="13.89" length="43.21" width="2.00" shape="1484.36,669.95 1452.23,641.05">
            <param key="origId" value="142575688"/>
        </lane>
        <lane id="142575688#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="43.21" shape="1486.09,668.02 1453.96,639.12">
            <param key="origId" value="142575688"/>
        </lane>
    </edge>
    <edge id="142575688#1" from="294829881" to="1560224026" name="Kekuléstraße" priority="5" type="highway.unclassified">
        <lane id="142575688#1_0" index="0" allow="pedestrian" speed="13.89" length="38.44" width="2.00" shape="1444.57,634.36 1415.31,609.43">
            <param key="origId" value="142575688"/>
        </lane>
        <lane id="142575688#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="38.44" shape="1446.26,632.39 1416.99,607.45">
            <param key="origId" value="142575688"/>
        </lane>
    </edge>
    <edge id="142575688#2" from="1560224026" to="2531797968" name="Kekuléstraße" priority="5" type="highway.unclassified">
        <lane id="142575688#2_0" index="0" allow="pedestrian" speed="13.89" length="0.80" width="2.00" shape="1407.41,602.72 1406.80,602.21">
            <param key="origId" value="142575688"/>
        </lane>
        <lane id="142575688#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.80" shape="1409.09,600.74 1408.48,600.22">
            <param key="origId" value="142575688"/>
        </lane>
    </edge>
    <edge id="142575688#3" from="2531797968" to="1560223979" name="Kekuléstraße" priority="5" type="highway.unclassified" shape="1405.64,595.73 1386.94,579.94 1380.48,574.48">
        <lane id="142575688#3_0" index="0" allow="pedestrian" speed="13.89" length="20.34" width="2.00" shape="1398.85,595.49 1384.23,583.15 1383.31,582.37">
            <param key="origId" value="142575688"/>
        </lane>
        <lane id="142575688#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="20.34" shape="1400.53,593.51 1385.91,581.16 1384.99,580.38">
            <param key="origId" value="142575688"/>
        </lane>
    </edge>
    <edge id="142575688#4" from="1560223979" to="1293775053" name="Kekuléstraße" priority="5" type="highway.unclassified" shape="1380.48,574.48 1372.78,567.74 1346.55,545.27">
        <lane id="142575688#4_0" index="0" allow="pedestrian" speed="13.89" length="34.97" width="2.00" shape="1372.27,572.87 1370.03,570.92 1345.74,550.11">
            <param key="origId" value="142575688"/>
        </lane>
        <lane id="142575688#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="34.97" shape="1373.98,570.92 1371.73,568.95 1347.44,548.14">
            <param key="origId" value="142575688"/>
        </lane>
    </edge>
    <edge id="142575689" from="1560224485" to="38919594" name="Kroneckerstraße" priority="5" type="highway.unclassified" shape="1340.53,839.67 1319.45,819.02 1314.05,814.06 1271.70,774.97 1265.83,769.39">
        <lane id="142575689_0" index="0" allow="pedestrian" speed="13.89" length="88.13" width="2.00" shape="1332.38,837.56 1316.56,822.07 1311.21,817.15 1268.83,778.04 1268.09,777.33">
            <param key="origId" value="142575689"/>
        </lane>
        <lane id="142575689_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="88.13" shape="1334.20,835.71 1318.35,820.18 1312.97,815.24 1270.61,776.14 1269.88,775.44">
            <param key="origId" value="142575689"/>
        </lane>
    </edge>
    <edge id="142575691#0" from="1560224076" to="4931609738" name="Magnusstraße" priority="5" type="highway.unclassified" shape="1329.15,634.47 1337.01,625.52 1349.12,611.75">
        <lane id="142575691#0_0" index="0" allow="pedestrian" speed="13.89" length="19.33" width="2.00" shape="1331.38,625.57 1333.86,622.75 1344.14,611.05">
            <param key="origId" value="142575691"/>
        </lane>
        <lane id="142575691#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="19.33" shape="1333.33,627.28 1335.81,624.46 1346.09,612.77">
            <param key="origId" value="142575691"/>
        </lane>
    </edge>
    <edge id="142575691#1" from="4931609738" to="1560223979" name="Magnusstraße" priority="5" type="highway.unclassified" shape="1349.12,611.75 1377.12,578.48 1380.48,574.48">
        <lane id="142575691#1_0" index="0" allow="pedestrian" speed="13.89" length="39.14" width="2.00" shape="1347.42,607.25 1372.62,577.30">
            <param key="origId" value="142575691"/>
        </lane>
        <lane id="142575691#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="39.14" shape="1349.41,608.92 1374.61,578.97">
            <param key="origId" value="142575691"/>
        </lane>
    </edge>
    <edge id="142575691#2" from="1560223979" to="cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410" name="Magnusstraße" priority="5" type="highway.unclassified" shape="1380.48,574.48 1385.97,568.12 1423.69,524.32">
        <lane id="142575691#2_0" index="0" allow="pedestrian" speed="13.89" length="77.63" width="2.00" shape="1382.04,566.24 1382.79,565.38 1432.70,507.42">
            <param key="origId" value="142575691"/>
        </lane>
        <lane id="142575691#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="77.63" shape="1384.01,567.94 1384.76,567.08 1434.67,509.12">
            <param key="origId" value="142575691"/>
        </lane>
        <param key="origTo" value="1292264930"/>
    </edge>
    <edge id="142575692#0" from="1560224004" to="3188106061" name="Max-Born-Straße" priority="5" type="highway.unclassified" spreadType="center" shape="1240.14,591.89 1232.50,591.85 1226.94,592.86 1223.53,594.42 1220.36,596.60 1216.63,600.42 1213.52,604.60 1181.92,668.64">
        <lane id="142575692#0_0" index="0" allow="pedestrian" speed="13.89" length="80.82" width="2.00" shape="1227.01,594.59 1224.32,595.82 1221.40,597.83 1217.85,601.46 1214.89,605.44 1187.09,661.78">
            <param key="origId" value="142575692"/>
        </lane>
        <lane id="142575692#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="80.82" shape="1226.99,591.83 1226.64,591.90 1223.03,593.55 1219.71,595.83 1215.87,599.77 1212.66,604.08 1184.76,660.63">
            <param key="origId" value="142575692"/>
        </lane>
    </edge>
    <edge id="142575693#5" from="1560224141" to="38919703" name="Max-Born-Straße" priority="5" type="highway.unclassified" spreadType="center" shape="1173.85,658.52 1209.47,585.23 1212.11,579.80 1215.15,572.95">
        <lane id="142575693#5_0" index="0" allow="pedestrian" speed="13.89" length="86.89" width="2.00" shape="1172.41,657.82 1208.03,584.53 1210.37,579.72">
            <param key="origId" value="142575693"/>
        </lane>
        <lane id="142575693#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="86.89" shape="1174.75,658.96 1210.37,585.67 1212.75,580.77">
            <param key="origId" value="142575693"/>
        </lane>
    </edge>
    <edge id="142575704#0" from="1560224383" to="5059158624" name="Volmerstraße" priority="5" type="highway.unclassified">
        <lane id="142575704#0_0" index="0" allow="pedestrian" speed="13.89" length="73.21" width="2.00" shape="1556.93,787.28 1605.35,732.38">
            <param key="origId" value="142575704"/>
        </lane>
        <lane id="142575704#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="73.21" shape="1558.88,789.00 1607.30,734.10">
            <param key="origId" value="142575704"/>
        </lane>
    </edge>
    <edge id="142575704#1" from="5059158624" to="1560224207" name="Volmerstraße" priority="5" type="highway.unclassified">
        <lane id="142575704#1_0" index="0" allow="pedestrian" speed="13.89" length="60.16" width="2.00" shape="1608.66,728.63 1648.45,683.51">
            <param key="origId" value="142575704"/>
        </lane>
        <lane id="142575704#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="60.16" shape="1610.61,730.35 1650.40,685.23">
            <param key="origId" value="142575704"/>
        </lane>
    </edge>
    <edge id="142575707" from="1560224501" to="1560224482" name="Walther-Nernst-Straße" priority="1" type="highway.footway" spreadType="center" shape="1605.19,845.94 1609.12,842.06 1620.11,831.39">
        <lane id="142575707_0" index="0" allow="pedestrian" speed="2.78" length="13.14" width="2.00" shape="1610.68,840.54 1620.11,831.39">
            <param key="origId" value="142575707"/>
        </lane>
    </edge>
    <edge id="142575713" from="1560223912" to="1293775033" priority="1" type="highway.steps" spreadType="center">
        <lane id="142575713_0" index="0" allow="pedestrian" speed="1.39" length="3.30" width="2.00" shape="1298.11,551.89 1300.27,549.39">
            <param key="origId" value="142575713"/>
        </lane>
    </edge>
    <edge id="142575718" from="1560223964" to="1293775053" priority="1" type="highway.footway" spreadType="center" shape="1325.91,569.70 1342.91,549.58 1346.55,545.27">
        <lane id="142575718_0" index="0" allow="pedestrian" speed="2.78" length="25.27" width="2.00" shape="1325.91,569.70 1342.22,550.39">
            <param key="origId" value="142575718"/>
        </lane>
    </edge>
    <edge id="142575735#0" from="1560224468" to="1560224497" priority="1" type="highway.footway" spreadType="center" shape="1587.31,828.21 1584.32,830.98 1581.73,833.66 1580.03,835.40 1577.65,837.58 1575.25,839.65 1572.68,841.88">
        <lane id="142575735#0_0" index="0" allow="pedestrian" speed="2.78" length="10.49" width="2.00" shape="1583.85,831.47 1581.73,833.66 1580.03,835.40 1577.65,837.58 1576.30,838.74">
            <param key="origId" value="142575735"/>
        </lane>
    </edge>
    <edge id="143308493#2" from="671564384" to="702256926" name="Erich-Thilo-Straße" priority="4" type="highway.residential">
        <lane id="143308493#2_0" index="0" allow="pedestrian" speed="13.89" length="68.17" width="2.00" shape="1457.76,876.83 1504.01,826.74">
            <param key="origId" value="143308493"/>
        </lane>
        <lane id="143308493#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="68.17" shape="1459.67,878.59 1505.92,828.51">
            <param key="origId" value="143308493"/>
        </lane>
    </edge>
    <edge id="143308493#3" from="702256926" to="671564363" name="Erich-Thilo-Straße" priority="4" type="highway.residential">
        <lane id="143308493#3_0" index="0" allow="pedestrian" speed="13.89" length="24.26" width="2.00" shape="1507.62,822.93 1524.56,805.56">
            <param key="origId" value="143308493"/>
        </lane>
        <lane id="143308493#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="24.26" shape="1509.48,824.75 1526.42,807.37">
            <param key="origId" value="143308493"/>
        </lane>
    </edge>
    <edge id="143308505#0" from="cluster_1560223947_2399724246" to="1568241433" name="Gustav-Kirchhoff-Straße" priority="5" type="highway.unclassified" shape="1512.26,561.28 1538.93,530.05">
        <lane id="143308505#0_0" index="0" allow="pedestrian" speed="13.89" length="28.69" width="2.00" shape="1513.78,553.04 1532.41,531.22">
            <param key="origId" value="143308505"/>
        </lane>
        <lane id="143308505#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="28.69" shape="1515.75,554.73 1534.39,532.91">
            <param key="origId" value="143308505"/>
        </lane>
        <param key="origFrom" value="1560223947"/>
    </edge>
    <edge id="143308542#11" from="cluster_1704693650_1866350919_38920778_671564358" to="1523542379" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1457.22,713.11 1467.24,718.98 1482.94,728.17 1499.51,739.97 1518.65,757.91 1551.83,791.04">
        <lane id="143308542#11_0" index="0" allow="pedestrian" speed="13.89" length="110.77" width="3.00" shape="1465.61,714.32 1468.86,716.22 1484.68,725.48 1501.54,737.49 1520.88,755.61 1550.79,785.48">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#11_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="110.77" shape="1464.04,716.99 1467.29,718.89 1482.99,728.09 1499.57,739.89 1518.72,757.84 1548.60,787.67">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#11_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="110.77" shape="1462.42,719.75 1465.67,721.66 1481.25,730.78 1497.54,742.37 1516.49,760.14 1546.34,789.94">
            <param key="origId" value="143308542"/>
        </lane>
        <param key="origFrom" value="38920778"/>
    </edge>
    <edge id="143308542#13" from="1523542379" to="1560224383" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1551.81,791.02 1555.87,794.94">
        <lane id="143308542#13_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="3.00" shape="1553.70,788.40 1553.85,788.54">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.20" shape="1551.55,790.63 1551.69,790.77">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#13_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.20" shape="1549.33,792.93 1549.47,793.07">
            <param key="origId" value="143308542"/>
        </lane>
    </edge>
    <edge id="143308542#14" from="1560224383" to="1560224468" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1555.88,794.95 1588.36,827.15">
        <lane id="143308542#14_0" index="0" allow="pedestrian" speed="13.89" length="36.75" width="3.00" shape="1562.64,797.15 1588.74,823.02">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#14_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="36.75" shape="1560.46,799.35 1586.56,825.22">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#14_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="36.75" shape="1558.21,801.62 1584.30,827.50">
            <param key="origId" value="143308542"/>
        </lane>
    </edge>
    <edge id="143308542#15" from="1560224468" to="1560224501" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1588.36,827.15 1606.24,844.88">
        <lane id="143308542#15_0" index="0" allow="pedestrian" speed="13.89" length="20.39" width="3.00" shape="1592.29,826.54 1606.77,840.90">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#15_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="20.39" shape="1590.11,828.74 1604.59,843.10">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#15_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="20.39" shape="1587.86,831.02 1602.33,845.37">
            <param key="origId" value="143308542"/>
        </lane>
    </edge>
    <edge id="143308542#16" from="1560224501" to="cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1606.24,844.88 1612.35,850.93 1623.07,861.56 1626.50,864.96">
        <lane id="143308542#16_0" index="0" allow="pedestrian" speed="13.89" length="23.60" width="3.00" shape="1610.32,844.42 1614.60,848.66 1625.32,859.29 1627.08,861.03">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#16_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="23.60" shape="1608.14,846.62 1612.42,850.86 1623.14,861.49 1624.90,863.23">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#16_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="23.60" shape="1605.89,848.90 1610.17,853.13 1620.89,863.76 1622.65,865.51">
            <param key="origId" value="143308542"/>
        </lane>
        <param key="origTo" value="567607201"/>
    </edge>
    <edge id="143308542#3" from="cluster_56231598_56242441_945141732_945141877" to="671564318" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1167.15,539.30 1194.88,550.16 1212.16,557.42">
        <lane id="143308542#3_0" index="0" allow="pedestrian" speed="13.89" length="51.69" width="3.00" shape="1163.01,534.24 1196.08,547.19 1211.07,553.49">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="51.69" shape="1161.89,537.13 1194.92,550.07 1209.87,556.35">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="51.69" shape="1160.73,540.12 1193.71,553.03 1208.63,559.30">
            <param key="origId" value="143308542"/>
        </lane>
        <param key="origFrom" value="56231598"/>
    </edge>
    <edge id="143308542#4" from="671564318" to="945142211" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1212.24,557.46 1236.55,569.43 1256.93,581.17 1267.88,588.28 1272.66,591.38">
        <lane id="143308542#4_0" index="0" allow="pedestrian" speed="13.89" length="60.49" width="3.00" shape="1219.15,557.30 1238.06,566.61 1258.60,578.44 1269.62,585.60 1272.09,587.19">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="60.49" shape="1217.78,560.08 1236.60,569.34 1256.98,581.08 1267.93,588.20 1270.40,589.80">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#4_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="60.49" shape="1216.37,562.95 1235.09,572.17 1255.31,583.81 1266.19,590.88 1268.66,592.48">
            <param key="origId" value="143308542"/>
        </lane>
    </edge>
    <edge id="143308542#6" from="945142211" to="945141561" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1272.71,591.41 1290.43,603.96 1323.97,628.94">
        <lane id="143308542#6_0" index="0" allow="pedestrian" speed="13.89" length="57.67" width="3.00" shape="1277.15,590.63 1292.31,601.37 1323.72,624.77">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="57.67" shape="1275.36,593.16 1290.49,603.88 1321.87,627.25">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#6_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="57.67" shape="1273.51,595.77 1288.61,606.47 1319.96,629.82">
            <param key="origId" value="143308542"/>
        </lane>
    </edge>
    <edge id="143308542#7" from="945141561" to="1560224076" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1323.94,628.93 1330.02,633.25">
        <lane id="143308542#7_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="3.00" shape="1327.18,627.31 1327.34,627.42">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#7_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.20" shape="1325.39,629.83 1325.55,629.95">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#7_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.20" shape="1323.53,632.44 1323.70,632.56">
            <param key="origId" value="143308542"/>
        </lane>
    </edge>
    <edge id="143308542#8" from="1560224076" to="cluster_1704693650_1866350919_38920778_671564358" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1330.04,633.27 1374.11,665.77 1395.69,679.09 1439.54,703.34 1443.39,705.47 1457.18,713.09">
        <lane id="143308542#8_0" index="0" allow="pedestrian" speed="13.89" length="131.86" width="3.00" shape="1337.77,634.99 1375.90,663.12 1397.31,676.33 1441.09,700.54 1444.94,702.67 1448.96,704.89">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#8_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="131.86" shape="1335.93,637.49 1374.17,665.69 1395.74,679.00 1439.59,703.25 1443.44,705.38 1447.36,707.55">
            <param key="origId" value="143308542"/>
        </lane>
        <lane id="143308542#8_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="131.86" shape="1334.03,640.06 1372.37,668.34 1394.12,681.77 1438.04,706.05 1441.89,708.18 1445.72,710.30">
            <param key="origId" value="143308542"/>
        </lane>
        <param key="origTo" value="38920778"/>
    </edge>
    <edge id="143308546#10" from="1560224004" to="443598344" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1239.26,592.09 1232.69,587.23">
        <lane id="143308546#10_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="3.00" shape="1229.61,588.93 1229.45,588.81">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#10_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.20" shape="1231.45,586.44 1231.29,586.32">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#10_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.20" shape="1233.35,583.87 1233.19,583.75">
            <param key="origId" value="143308546"/>
        </lane>
    </edge>
    <edge id="143308546#11" from="443598344" to="2697454308" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1232.62,587.17 1229.48,584.53">
        <lane id="143308546#11_0" index="0" allow="pedestrian" speed="13.89" length="3.77" width="3.00" shape="1230.56,589.62 1227.68,587.19">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#11_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="3.77" shape="1232.56,587.25 1229.67,584.82">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#11_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="3.77" shape="1234.61,584.80 1231.73,582.37">
            <param key="origId" value="143308546"/>
        </lane>
    </edge>
    <edge id="143308546#12" from="2697454308" to="38919703" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1229.59,584.62 1215.20,574.58">
        <lane id="143308546#12_0" index="0" allow="pedestrian" speed="13.89" length="12.97" width="3.00" shape="1227.57,587.11 1216.93,579.69">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#12_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="12.97" shape="1229.34,584.57 1218.70,577.15">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#12_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="12.97" shape="1231.17,581.94 1220.53,574.52">
            <param key="origId" value="143308546"/>
        </lane>
    </edge>
    <edge id="143308546#13" from="38919703" to="38920751" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1215.25,574.61 1206.84,569.18">
        <lane id="143308546#13_0" index="0" allow="pedestrian" speed="13.89" length="3.87" width="3.00" shape="1210.01,575.04 1206.76,572.94">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="3.87" shape="1211.69,572.43 1208.44,570.33">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#13_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="3.87" shape="1213.43,569.74 1210.18,567.65">
            <param key="origId" value="143308546"/>
        </lane>
    </edge>
    <edge id="143308546#14" from="38920751" to="3351100946" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1207.02,569.28 1203.45,567.63">
        <lane id="143308546#14_0" index="0" allow="pedestrian" speed="13.89" length="1.35" width="3.00" shape="1203.33,571.10 1202.11,570.53">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#14_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="1.35" shape="1204.63,568.29 1203.41,567.72">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#14_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="1.35" shape="1205.98,565.38 1204.75,564.82">
            <param key="origId" value="143308546"/>
        </lane>
    </edge>
    <edge id="143308546#15" from="3351100946" to="cluster_56231598_56242441_945141732_945141877" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1203.45,567.63 1199.48,565.79 1190.60,561.68 1163.15,551.17">
        <lane id="143308546#15_0" index="0" allow="pedestrian" speed="13.89" length="43.99" width="3.00" shape="1196.83,568.09 1189.35,564.63 1156.16,551.92">
            <param key="origId" value="143308546 670062902"/>
        </lane>
        <lane id="143308546#15_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="43.99" shape="1198.14,565.28 1190.56,561.77 1157.28,549.03">
            <param key="origId" value="143308546 670062902"/>
        </lane>
        <lane id="143308546#15_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="43.99" shape="1199.48,562.37 1191.81,558.82 1158.44,546.05">
            <param key="origId" value="143308546 670062902"/>
        </lane>
        <param key="origTo" value="56242441"/>
    </edge>
    <edge id="143308546#3" from="cluster_1704693650_1866350919_38920778_671564358" to="945142252" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1444.02,728.82 1433.88,722.75 1409.49,708.13">
        <lane id="143308546#3_0" index="0" allow="pedestrian" speed="13.89" length="30.86" width="3.00" shape="1435.46,727.43 1432.24,725.49 1408.99,711.56">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="30.86" shape="1437.05,724.77 1433.83,722.84 1410.58,708.90">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="30.86" shape="1438.70,722.02 1435.47,720.09 1412.23,706.16">
            <param key="origId" value="143308546"/>
        </lane>
        <param key="origFrom" value="671564358"/>
    </edge>
    <edge id="143308546#5" from="945142252" to="671564357" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1409.48,708.13 1352.43,673.62">
        <lane id="143308546#5_0" index="0" allow="pedestrian" speed="13.89" length="57.34" width="3.00" shape="1404.68,708.97 1355.62,679.29">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="57.34" shape="1406.28,706.31 1357.22,676.64">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#5_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="57.34" shape="1407.94,703.57 1358.88,673.90">
            <param key="origId" value="143308546"/>
        </lane>
    </edge>
    <edge id="143308546#6" from="671564357" to="945141509" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1352.40,673.60 1334.53,662.04 1311.05,644.56">
        <lane id="143308546#6_0" index="0" allow="pedestrian" speed="13.89" length="40.17" width="3.00" shape="1344.20,672.10 1332.70,664.67 1311.29,648.73">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="40.17" shape="1345.88,669.50 1334.47,662.12 1313.15,646.25">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#6_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="40.17" shape="1347.62,666.81 1336.30,659.49 1315.06,643.68">
            <param key="origId" value="143308546"/>
        </lane>
    </edge>
    <edge id="143308546#7" from="945141509" to="945141768" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1311.05,644.57 1273.29,616.73 1263.52,609.75 1260.46,607.57">
        <lane id="143308546#7_0" index="0" allow="pedestrian" speed="13.89" length="57.51" width="3.00" shape="1307.10,645.63 1271.41,619.32 1261.66,612.35 1260.74,611.70">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#7_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="57.51" shape="1308.94,643.14 1273.23,616.81 1263.46,609.83 1262.54,609.17">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#7_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="57.51" shape="1310.84,640.56 1275.11,614.22 1265.32,607.23 1264.40,606.57">
            <param key="origId" value="143308546"/>
        </lane>
    </edge>
    <edge id="143308546#9" from="945141768" to="1560224004" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1260.45,607.56 1239.26,592.10">
        <lane id="143308546#9_0" index="0" allow="pedestrian" speed="13.89" length="22.64" width="3.00" shape="1255.66,608.03 1237.37,594.69">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="22.64" shape="1257.49,605.52 1239.20,592.18">
            <param key="origId" value="143308546"/>
        </lane>
        <lane id="143308546#9_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="22.64" shape="1259.38,602.94 1241.09,589.60">
            <param key="origId" value="143308546"/>
        </lane>
    </edge>
    <edge id="143308600#0" from="664166133" to="1421174996" name="Zum Trudelturm" priority="2" type="highway.service">
        <lane id="143308600#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="10.73" shape="1212.67,813.36 1204.56,806.33">
            <param key="origId" value="143308600"/>
        </lane>
    </edge>
    <edge id="143308600#1" from="1421174996" to="269366969" name="Zum Trudelturm" priority="2" type="highway.service">
        <lane id="143308600#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="5.61" shape="1200.78,803.05 1196.54,799.38">
            <param key="origId" value="143308600"/>
        </lane>
    </edge>
    <edge id="143308646" from="1568241573" to="1568241572" priority="2" type="highway.service">
        <lane id="143308646_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="30.71" shape="1587.66,616.55 1608.23,593.75">
            <param key="origId" value="143308646"/>
        </lane>
    </edge>
    <edge id="143308686" from="1568241433" to="1568241535" priority="2" type="highway.service" shape="1538.93,530.05 1554.55,543.17 1555.03,547.70 1530.93,576.91">
        <lane id="143308686_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="51.09" shape="1545.43,533.42 1556.07,542.36 1556.69,548.20 1536.76,572.36">
            <param key="origId" value="143308686"/>
        </lane>
    </edge>
    <edge id="174657433#1" from="1421174997" to="1421174996" priority="1" type="highway.footway" spreadType="center">
        <lane id="174657433#1_0" index="0" allow="pedestrian" speed="2.78" length="8.20" width="2.00" shape="1195.19,813.17 1200.63,807.03">
            <param key="origId" value="174657433"/>
        </lane>
    </edge>
    <edge id="177149192" from="1876073550" to="1876073554" priority="1" type="highway.steps" spreadType="center" shape="1236.24,833.84 1237.43,831.95 1238.10,830.07 1237.75,827.27 1236.99,825.54 1235.90,824.11 1233.43,821.79">
        <lane id="177149192_0" index="0" allow="pedestrian" speed="1.39" length="14.13" width="2.00" shape="1236.24,833.84 1237.43,831.95 1238.10,830.07 1237.75,827.27 1236.99,825.54 1235.90,824.11 1233.43,821.79">
            <param key="origId" value="177149192"/>
        </lane>
    </edge>
    <edge id="231626696" from="cluster_1560223947_2399724246" to="294830185" priority="1" type="highway.steps" spreadType="center" shape="1509.04,558.54 1503.06,566.89 1499.98,571.18">
        <lane id="231626696_0" index="0" allow="pedestrian" speed="1.39" length="7.30" width="2.00" shape="1505.07,564.09 1503.06,566.89 1500.81,570.02">
            <param key="origId" value="231626696"/>
        </lane>
        <param key="origFrom" value="2399724246"/>
    </edge>
    <edge id="246099078" from="2531797968" to="2531797971" priority="2" type="highway.service">
        <lane id="246099078_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="28.31" shape="1401.99,602.24 1383.15,623.37">
            <param key="origId" value="246099078"/>
        </lane>
    </edge>
    <edge id="24733697#0" from="38919594" to="269366968" name="Boveristraße" priority="2" type="highway.service" shape="1265.83,769.39 1260.22,764.36 1258.88,763.15 1239.44,745.64">
        <lane id="24733697#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="21.10" shape="1259.43,765.80 1259.15,765.55 1257.81,764.34 1243.75,751.67">
            <param key="origId" value="24733697"/>
        </lane>
    </edge>
    <edge id="24733697#1" from="269366968" to="1568241634" name="Boveristraße" priority="2" type="highway.service">
        <lane id="24733697#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="50.89" shape="1233.05,742.04 1195.22,707.99">
            <param key="origId" value="24733697"/>
        </lane>
    </edge>
    <edge id="24733698#0" from="38919594" to="1560592828" name="Brook-Taylor-Straße" priority="5" type="highway.unclassified">
        <lane id="24733698#0_0" index="0" allow="pedestrian" speed="13.89" length="86.19" width="2.00" shape="1266.18,762.75 1324.05,698.89">
            <param key="origId" value="24733698"/>
        </lane>
        <lane id="24733698#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="86.19" shape="1268.10,764.50 1325.97,700.63">
            <param key="origId" value="24733698"/>
        </lane>
    </edge>
    <edge id="24733698#1" from="1560592828" to="671564357" name="Brook-Taylor-Straße" priority="5" type="highway.unclassified" shape="1331.94,696.43 1347.35,678.96 1349.01,677.09 1353.21,672.34">
        <lane id="24733698#1_0" index="0" allow="pedestrian" speed="13.89" length="16.23" width="2.00" shape="1333.65,688.14 1344.20,676.18 1344.39,675.96">
            <param key="origId" value="24733698"/>
        </lane>
        <lane id="24733698#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="16.23" shape="1335.60,689.86 1346.15,677.90 1346.34,677.69">
            <param key="origId" value="24733698"/>
        </lane>
    </edge>
    <edge id="24791992" from="269366968" to="269366969" name="Brook-Taylor-Straße" priority="2" type="highway.service">
        <lane id="24791992_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="56.65" shape="1235.86,752.14 1198.48,794.69">
            <param key="origId" value="24791992"/>
        </lane>
    </edge>
    <edge id="25728863#0" from="671564384" to="1560224502" priority="2" type="highway.service" shape="1457.33,883.48 1447.69,874.62 1428.21,858.50">
        <lane id="25728863#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="29.49" shape="1450.96,879.80 1446.64,875.83 1428.44,860.77">
            <param key="origId" value="25728863"/>
        </lane>
    </edge>
    <edge id="25728863#1" from="1560224502" to="1560224389" priority="2" type="highway.service">
        <lane id="25728863#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="65.00" shape="1423.54,856.22 1376.74,811.11">
            <param key="origId" value="25728863"/>
        </lane>
    </edge>
    <edge id="26004787#0" from="283719736" to="283721344" priority="1" type="highway.footway" spreadType="center" shape="1604.72,640.82 1596.98,647.56 1572.44,654.53">
        <lane id="26004787#0_0" index="0" allow="pedestrian" speed="2.78" length="25.88" width="2.00" shape="1599.23,645.60 1596.98,647.56 1574.96,653.81">
            <param key="origId" value="26004787"/>
        </lane>
    </edge>
    <edge id="26004787#1" from="283721344" to="283722837" priority="1" type="highway.footway" spreadType="center">
        <lane id="26004787#1_0" index="0" allow="pedestrian" speed="2.78" length="34.95" width="2.00" shape="1569.92,655.29 1536.46,665.37">
            <param key="origId" value="26004787"/>
        </lane>
    </edge>
    <edge id="26004787#2" from="283722837" to="1560224186" priority="1" type="highway.footway" spreadType="center" shape="1531.78,666.78 1502.78,674.65 1492.57,671.69">
        <lane id="26004787#2_0" index="0" allow="pedestrian" speed="2.78" length="25.58" width="2.00" shape="1528.57,667.65 1503.89,674.35">
            <param key="origId" value="26004787"/>
        </lane>
    </edge>
    <edge id="26004861#0" from="1421187916" to="287944369" priority="1" type="highway.footway" spreadType="center" shape="1594.08,685.60 1595.41,683.95 1579.02,670.55">
        <lane id="26004861#0_0" index="0" allow="pedestrian" speed="2.78" length="17.22" width="2.00" shape="1594.92,684.55 1595.41,683.95 1582.68,673.54">
            <param key="origId" value="26004861"/>
        </lane>
    </edge>
    <edge id="26004861#1" from="287944369" to="283721344" priority="1" type="highway.footway" spreadType="center">
        <lane id="26004861#1_0" index="0" allow="pedestrian" speed="2.78" length="9.11" width="2.00" shape="1576.90,665.38 1573.44,656.95">
            <param key="origId" value="26004861"/>
        </lane>
    </edge>
    <edge id="26004861#2" from="283721344" to="287944368" priority="1" type="highway.footway" spreadType="center">
        <lane id="26004861#2_0" index="0" allow="pedestrian" speed="2.78" length="19.96" width="2.00" shape="1571.38,652.12 1563.37,633.84">
            <param key="origId" value="26004861"/>
        </lane>
    </edge>
    <edge id="26004861#3" from="287944368" to="283721348" priority="1" type="highway.footway" spreadType="center">
        <lane id="26004861#3_0" index="0" allow="pedestrian" speed="2.78" length="17.49" width="2.00" shape="1560.90,628.19 1553.94,612.14">
            <param key="origId" value="26004861"/>
        </lane>
    </edge>
    <edge id="26004868#0" from="283719736" to="287944369" name="Bunsenstraße" priority="2" type="highway.service">
        <lane id="26004868#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="8.33" length="27.82" shape="1601.20,647.34 1583.00,668.39">
            <param key="origId" value="26004868"/>
        </lane>
    </edge>
    <edge id="26004868#1" from="287944369" to="283721473" name="Bunsenstraße" priority="2" type="highway.service">
        <lane id="26004868#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="8.33" length="27.07" shape="1578.66,673.44 1561.10,694.04">
            <param key="origId" value="26004868"/>
        </lane>
    </edge>
    <edge id="26004868#2" from="283721473" to="1560224186" name="Bunsenstraße" priority="2" type="highway.service" shape="1558.25,694.91 1545.24,709.34 1538.60,710.01 1492.57,671.69">
        <lane id="26004868#2_0" index="0" allow="pedestrian bus delivery bicycle" speed="8.33" length="74.68" shape="1557.71,697.89 1546.01,710.87 1538.09,711.67 1500.24,680.16">
            <param key="origId" value="26004868"/>
        </lane>
    </edge>
    <edge id="26004966#0" from="283722835" to="283721473" priority="1" type="highway.footway" spreadType="center">
        <lane id="26004966#0_0" index="0" allow="pedestrian" speed="2.78" length="4.02" width="2.00" shape="1564.75,700.71 1561.75,698.03">
            <param key="origId" value="26004966"/>
        </lane>
    </edge>
    <edge id="26004966#1" from="283721473" to="283722837" priority="1" type="highway.footway" spreadType="center" shape="1558.25,694.91 1530.46,671.02 1531.78,666.78">
        <lane id="26004966#1_0" index="0" allow="pedestrian" speed="2.78" length="33.04" width="2.00" shape="1554.67,691.83 1530.46,671.02 1530.79,669.95">
            <param key="origId" value="26004966"/>
        </lane>
    </edge>
    <edge id="26004966#2" from="283722837" to="287944368" priority="1" type="highway.footway" spreadType="center">
        <lane id="26004966#2_0" index="0" allow="pedestrian" speed="2.78" length="38.93" width="2.00" shape="1534.94,663.06 1560.11,633.37">
            <param key="origId" value="26004966"/>
        </lane>
    </edge>
    <edge id="26004966#3" from="287944368" to="283720461" priority="1" type="highway.footway" spreadType="center" shape="1562.12,631.00 1568.96,623.30 1575.38,616.08">
        <lane id="26004966#3_0" index="0" allow="pedestrian" speed="2.78" length="10.18" width="2.00" shape="1564.16,628.71 1568.96,623.30 1570.92,621.09">
            <param key="origId" value="26004966"/>
        </lane>
    </edge>
    <edge id="26843019#0" from="1560224026" to="3352174129" priority="2" type="highway.service">
        <lane id="26843019#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="17.15" shape="1417.55,596.33 1428.76,583.34">
            <param key="origId" value="26843019"/>
        </lane>
    </edge>
    <edge id="26843019#1" from="3352174129" to="3352174126" priority="2" type="highway.service">
        <lane id="26843019#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="30.74" shape="1432.02,579.55 1452.09,556.26">
            <param key="origId" value="26843019"/>
        </lane>
    </edge>
    <edge id="26843019#2" from="3352174126" to="3352174125" priority="2" type="highway.service">
        <lane id="26843019#2_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="2.10" shape="1455.37,552.47 1456.74,550.88">
            <param key="origId" value="26843019"/>
        </lane>
    </edge>
    <edge id="26843019#3" from="3352174125" to="1560223884" priority="2" type="highway.service" shape="1459.63,549.99 1469.80,538.20 1476.29,530.66">
        <lane id="26843019#3_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="15.92" shape="1460.01,547.10 1468.59,537.16 1470.41,535.04">
            <param key="origId" value="26843019"/>
        </lane>
    </edge>
    <edge id="28888490#0" from="294829881" to="4934972814" priority="2" type="highway.service" shape="1451.51,634.76 1470.06,609.94 1473.35,603.01 1477.39,597.71">
        <lane id="28888490#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="30.63" shape="1454.67,627.86 1468.68,609.11 1471.78,602.59">
            <param key="origId" value="28888490"/>
        </lane>
    </edge>
    <edge id="28888490#1" from="4934972814" to="4934972812" priority="2" type="highway.service">
        <lane id="28888490#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="0.75" shape="1480.87,591.12 1481.36,590.55">
            <param key="origId" value="28888490"/>
        </lane>
    </edge>
    <edge id="28888490#2" from="4934972812" to="4934972810" priority="2" type="highway.service">
        <lane id="28888490#2_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="1.18" shape="1490.77,579.57 1491.54,578.68">
            <param key="origId" value="28888490"/>
        </lane>
    </edge>
    <edge id="28888490#3" from="4934972810" to="294830185" priority="2" type="highway.service">
        <lane id="28888490#3_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="0.20" shape="1499.16,569.65 1499.28,569.49">
            <param key="origId" value="28888490"/>
        </lane>
    </edge>
    <edge id="312889498" from="3188106061" to="945141768" priority="1" type="highway.path" spreadType="center" shape="1181.02,668.20 1187.68,664.51 1197.58,659.04 1207.79,652.74 1227.36,634.03 1250.66,616.68 1255.81,611.69 1261.34,606.35">
        <lane id="312889498_0" index="0" allow="pedestrian bicycle" speed="2.78" length="84.67" width="2.00" shape="1189.12,663.71 1197.58,659.04 1207.79,652.74 1227.36,634.03 1250.66,616.68 1255.61,611.89">
            <param key="origId" value="312889498"/>
        </lane>
    </edge>
    <edge id="328287315" from="1370020154" to="3351100946" priority="1" type="highway.path" spreadType="center" shape="1158.73,612.76 1164.07,599.57 1177.80,586.79 1204.08,566.26">
        <lane id="328287315_0" index="0" allow="pedestrian bicycle" speed="2.78" length="57.35" width="2.00" shape="1158.73,612.76 1164.07,599.57 1177.80,586.79 1197.00,571.79">
            <param key="origId" value="328287315"/>
        </lane>
    </edge>
    <edge id="328287366" from="cluster_3351106797_5383669310" to="945141509" priority="1" type="highway.path" spreadType="center" shape="1278.74,680.59 1286.69,673.71 1299.64,662.51 1304.04,656.90 1307.18,649.72 1311.94,643.36">
        <lane id="328287366_0" index="0" allow="pedestrian bicycle" speed="2.78" length="31.95" width="2.00" shape="1286.97,673.47 1299.64,662.51 1304.04,656.90 1307.18,649.72 1307.32,649.53">
            <param key="origId" value="328287366"/>
        </lane>
        <param key="origFrom" value="3351106797"/>
    </edge>
    <edge id="328398944" from="3352174123" to="3352174125" priority="1" type="highway.footway" spreadType="center">
        <lane id="328398944_0" index="0" allow="pedestrian" speed="2.78" length="12.40" width="2.00" shape="1446.46,539.05 1456.00,546.97">
            <param key="origId" value="328398944"/>
        </lane>
    </edge>
    <edge id="328398946" from="3352174126" to="2271597417" priority="1" type="highway.footway" spreadType="center">
        <lane id="328398946_0" index="0" allow="pedestrian" speed="2.78" length="2.43" width="2.00" shape="1458.51,558.48 1460.36,560.05">
            <param key="origId" value="328398946"/>
        </lane>
    </edge>
    <edge id="328398947" from="1560592055" to="3352174129" priority="1" type="highway.footway" spreadType="center">
        <lane id="328398947_0" index="0" allow="pedestrian" speed="2.78" length="12.04" width="2.00" shape="1418.88,571.60 1428.03,579.42">
            <param key="origId" value="328398947"/>
        </lane>
    </edge>
    <edge id="37958340#0" from="1560224385" to="101343850" priority="1" type="highway.footway" spreadType="center" shape="1527.01,796.82 1530.49,793.70 1535.63,798.40 1537.12,794.58">
        <lane id="37958340#0_0" index="0" allow="pedestrian" speed="2.78" length="11.30" width="2.00" shape="1530.32,793.86 1530.49,793.70 1535.63,798.40 1537.12,794.58">
            <param key="origId" value="37958340"/>
        </lane>
    </edge>
    <edge id="37958340#1" from="101343850" to="2697454313" priority="1" type="highway.footway" spreadType="center">
        <lane id="37958340#1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="2.00" shape="1537.12,794.58 1538.34,791.46">
            <param key="origId" value="37958340"/>
        </lane>
    </edge>
    <edge id="37958340#2" from="2697454313" to="1523542379" priority="1" type="highway.footway" spreadType="center" shape="1538.39,791.32 1538.98,789.83 1544.41,793.59 1550.77,792.10">
        <lane id="37958340#2_0" index="0" allow="pedestrian" speed="2.78" length="8.70" width="2.00" shape="1538.44,791.18 1538.98,789.83 1544.41,793.59 1545.04,793.44">
            <param key="origId" value="37958340"/>
        </lane>
    </edge>
    <edge id="503159209" from="4934972810" to="4934972809" priority="2" type="highway.service">
        <lane id="503159209_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="21.90" shape="1503.87,577.73 1520.59,591.87">
            <param key="origId" value="503159209"/>
        </lane>
    </edge>
    <edge id="503159210" from="4934972812" to="4934972811" priority="2" type="highway.service">
        <lane id="503159210_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="21.61" shape="1493.90,589.49 1510.79,602.97">
            <param key="origId" value="503159210"/>
        </lane>
    </edge>
    <edge id="503159211" from="4934972814" to="4934972813" priority="2" type="highway.service">
        <lane id="503159211_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="21.39" shape="1484.07,601.05 1500.71,614.50">
            <param key="origId" value="503159211"/>
        </lane>
    </edge>
    <edge id="518680733" from="1560592888" to="5059158624" priority="1" type="highway.footway" spreadType="center" shape="1636.43,753.44 1634.71,755.33 1610.19,733.24">
        <lane id="518680733_0" index="0" allow="pedestrian" speed="2.78" length="28.85" width="2.00" shape="1636.43,753.44 1634.71,755.33 1615.18,737.73">
            <param key="origId" value="518680733"/>
        </lane>
    </edge>
    <edge id="52081075#0" from="cluster_1704693650_1866350919_38920778_671564358" to="1560224389" name="Newtonstraße" priority="5" type="highway.unclassified" shape="1444.79,727.54 1438.53,734.40 1435.83,737.37 1404.99,771.21 1372.62,804.91">
        <lane id="52081075#0_0" index="0" allow="pedestrian" speed="13.89" length="91.82" width="2.00" shape="1441.91,736.93 1441.63,737.23 1438.93,740.20 1408.06,774.08 1379.24,804.08">
            <param key="origId" value="52081075"/>
        </lane>
        <lane id="52081075#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="91.82" shape="1439.99,735.17 1439.71,735.48 1437.01,738.45 1406.16,772.30 1377.37,802.27">
            <param key="origId" value="52081075"/>
        </lane>
        <param key="origFrom" value="671564358"/>
    </edge>
    <edge id="52081075#3" from="1560224389" to="1560224485" name="Newtonstraße" priority="5" type="highway.unclassified">
        <lane id="52081075#3_0" index="0" allow="pedestrian" speed="13.89" length="36.64" width="2.00" shape="1372.10,811.66 1347.25,838.58">
            <param key="origId" value="52081075"/>
        </lane>
        <lane id="52081075#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="36.64" shape="1370.19,809.90 1345.34,836.82">
            <param key="origId" value="52081075"/>
        </lane>
    </edge>
    <edge id="52081075#4" from="1560224485" to="cluster_1560224635_270506136" name="Newtonstraße" priority="5" type="highway.unclassified" shape="1340.53,839.67 1306.27,875.61">
        <lane id="52081075#4_0" index="0" allow="pedestrian" speed="13.89" length="38.96" width="2.00" shape="1338.65,847.73 1311.77,875.93">
            <param key="origId" value="52081075"/>
        </lane>
        <lane id="52081075#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="38.96" shape="1336.77,845.93 1309.89,874.13">
            <param key="origId" value="52081075"/>
        </lane>
        <param key="origTo" value="270506136"/>
    </edge>
    <edge id="558307101" from="5383669309" to="5383669304" priority="2" type="highway.service" shape="1283.30,711.01 1267.87,726.14 1263.16,727.38 1257.46,726.86 1226.67,700.75">
        <lane id="558307101_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="67.97" shape="1279.40,717.08 1268.69,727.58 1263.30,729.00 1256.81,728.41 1225.64,701.97">
            <param key="origId" value="558307101"/>
        </lane>
    </edge>
    <edge id="558307102#0" from="cluster_3351106797_5383669310" to="5383669309" priority="2" type="highway.service" shape="1283.38,680.48 1283.30,688.29 1283.30,711.01">
        <lane id="558307102#0_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="17.94" shape="1284.91,687.81 1284.90,688.30 1284.90,705.75">
            <param key="origId" value="558307102"/>
        </lane>
        <param key="origFrom" value="5383669310"/>
    </edge>
    <edge id="558307102#1" from="5383669309" to="5383669308" priority="2" type="highway.service">
        <lane id="558307102#1_0" index="0" allow="pedestrian bus delivery bicycle" speed="5.56" length="5.26" shape="1289.46,714.77 1293.23,718.43">
            <param key="origId" value="558307102"/>
        </lane>
    </edge>
    <edge id="55939162#1" from="6124025681" to="702256915" priority="1" type="highway.footway" spreadType="center" shape="1554.10,869.91 1554.75,870.53 1559.78,875.40">
        <lane id="55939162#1_0" index="0" allow="pedestrian" speed="2.78" length="2.92" width="2.00" shape="1555.91,871.65 1558.00,873.68">
            <param key="origId" value="55939162 55939163"/>
        </lane>
    </edge>
    <edge id="55939165#0" from="702256918" to="702256920" priority="1" type="highway.footway" spreadType="center">
        <lane id="55939165#0_0" index="0" allow="pedestrian" speed="2.78" length="23.63" width="2.00" shape="1576.17,889.39 1591.71,871.58">
            <param key="origId" value="55939165"/>
        </lane>
    </edge>
    <edge id="55939165#1" from="702256920" to="702256921" priority="1" type="highway.footway" spreadType="center">
        <lane id="55939165#1_0" index="0" allow="pedestrian" speed="2.78" length="14.41" width="2.00" shape="1595.29,864.13 1585.07,853.96">
            <param key="origId" value="55939165"/>
        </lane>
    </edge>
    <edge id="55939165#2" from="702256921" to="702256915" priority="1" type="highway.footway" spreadType="center">
        <lane id="55939165#2_0" index="0" allow="pedestrian" speed="2.78" length="22.77" width="2.00" shape="1577.84,857.66 1561.59,873.62">
            <param key="origId" value="55939165"/>
        </lane>
    </edge>
    <edge id="55939165#3" from="702256915" to="702256918" priority="1" type="highway.footway" spreadType="center">
        <lane id="55939165#3_0" index="0" allow="pedestrian" speed="2.78" length="17.98" width="2.00" shape="1561.63,877.14 1574.73,889.46">
            <param key="origId" value="55939165"/>
        </lane>
    </edge>
    <edge id="55939167#2" from="6124025683" to="702256915" priority="1" type="highway.footway" spreadType="center">
        <lane id="55939167#2_0" index="0" allow="pedestrian" speed="2.78" length="19.41" width="2.00" shape="1544.91,891.51 1558.08,877.24">
            <param key="origId" value="55939167"/>
        </lane>
    </edge>
    <edge id="55939169" from="702256926" to="6124025681" priority="1" type="highway.footway" spreadType="center" shape="1508.83,827.71 1516.09,834.58 1523.00,841.21 1524.32,842.48 1553.41,869.24 1554.10,869.91">
        <lane id="55939169_0" index="0" allow="pedestrian" speed="2.78" length="52.67" width="2.00" shape="1513.71,832.33 1516.09,834.58 1523.00,841.21 1524.32,842.48 1552.28,868.20">
            <param key="origId" value="55939169 55939170 55939161 55939162"/>
        </lane>
    </edge>
    <edge id="579026183" from="5546254974" to="5546254978" priority="1" type="highway.path" spreadType="center" shape="1331.79,687.14 1327.96,672.90 1325.76,663.32">
        <lane id="579026183_0" index="0" allow="pedestrian bicycle" speed="2.78" length="24.58" width="2.00" shape="1331.79,687.14 1327.96,672.90 1325.76,663.32">
            <param key="origId" value="579026183"/>
        </lane>
    </edge>
    <edge id="583563975" from="5750123851" to="5579116832" priority="1" type="highway.footway" spreadType="center" shape="1511.94,649.56 1509.62,641.98 1500.67,620.55">
        <lane id="583563975_0" index="0" allow="pedestrian" speed="2.78" length="22.91" width="2.00" shape="1509.50,641.69 1500.67,620.55">
            <param key="origId" value="583563975"/>
        </lane>
    </edge>
    <edge id="583563976" from="5579116833" to="5579116840" priority="1" type="highway.footway" spreadType="center" shape="1618.49,608.96 1626.59,611.54 1635.92,615.43 1649.13,615.92 1666.57,615.72 1681.00,616.63 1689.54,619.04 1706.25,621.89">
        <lane id="583563976_0" index="0" allow="pedestrian" speed="2.78" length="89.55" width="2.00" shape="1618.49,608.96 1626.59,611.54 1635.92,615.43 1649.13,615.92 1666.57,615.72 1681.00,616.63 1689.54,619.04 1706.25,621.89">
            <param key="origId" value="583563976"/>
        </lane>
    </edge>
    <edge id="653450472#0" from="6124026725" to="6124025681" priority="1" type="highway.footway" spreadType="center">
        <lane id="653450472#0_0" index="0" allow="pedestrian" speed="2.78" length="0.50" width="2.00" shape="1552.02,872.07 1552.37,871.71">
            <param key="origId" value="653450472"/>
        </lane>
    </edge>
    <edge id="653450472#1" from="6124025681" to="6049706186" priority="1" type="highway.footway" spreadType="center">
        <lane id="653450472#1_0" index="0" allow="pedestrian" speed="2.78" length="0.36" width="2.00" shape="1555.84,868.11 1556.09,867.85">
            <param key="origId" value="653450472"/>
        </lane>
    </edge>
    <edge id="670062907#1" from="cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201" to="702256920" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1610.35,882.04 1595.76,866.72">
        <lane id="670062907#1_0" index="0" allow="pedestrian" speed="13.89" length="15.42" width="3.00" shape="1606.20,882.32 1595.57,871.16">
            <param key="origId" value="670062907"/>
        </lane>
        <lane id="670062907#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="15.42" shape="1608.44,880.18 1597.81,869.02">
            <param key="origId" value="670062907"/>
        </lane>
        <lane id="670062907#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="15.42" shape="1610.76,877.98 1600.13,866.81">
            <param key="origId" value="670062907"/>
        </lane>
        <param key="origFrom" value="945141958"/>
    </edge>
    <edge id="670062907#2" from="702256920" to="702256921" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1595.81,866.77 1588.82,860.05 1582.28,853.29">
        <lane id="670062907#2_0" index="0" allow="pedestrian" speed="13.89" length="14.44" width="3.00" shape="1592.00,867.55 1586.56,862.32 1581.73,857.32">
            <param key="origId" value="670062907"/>
        </lane>
        <lane id="670062907#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.44" shape="1594.15,865.31 1588.75,860.12 1583.92,855.12">
            <param key="origId" value="670062907"/>
        </lane>
        <lane id="670062907#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="14.44" shape="1596.37,863.01 1591.01,857.85 1586.17,852.86">
            <param key="origId" value="670062907"/>
        </lane>
    </edge>
    <edge id="670062907#3" from="702256921" to="1560224497" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1582.31,853.33 1571.63,842.96">
        <lane id="670062907#3_0" index="0" allow="pedestrian" speed="13.89" length="9.45" width="3.00" shape="1578.18,853.78 1571.39,847.19">
            <param key="origId" value="670062907"/>
        </lane>
        <lane id="670062907#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="9.45" shape="1580.34,851.55 1573.55,844.97">
            <param key="origId" value="670062907"/>
        </lane>
        <lane id="670062907#3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="9.45" shape="1582.57,849.26 1575.78,842.67">
            <param key="origId" value="670062907"/>
        </lane>
    </edge>
    <edge id="670062907#4" from="1560224497" to="671564363" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1571.63,842.96 1531.90,804.04">
        <lane id="670062907#4_0" index="0" allow="pedestrian" speed="13.89" length="46.65" width="3.00" shape="1567.78,843.67 1534.46,811.03">
            <param key="origId" value="670062907"/>
        </lane>
        <lane id="670062907#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="46.65" shape="1569.95,841.46 1536.63,808.81">
            <param key="origId" value="670062907"/>
        </lane>
        <lane id="670062907#4_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="46.65" shape="1572.19,839.17 1538.87,806.53">
            <param key="origId" value="670062907"/>
        </lane>
    </edge>
    <edge id="670062907#5" from="671564363" to="1560224385" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1531.87,804.01 1525.93,797.87">
        <lane id="670062907#5_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="3.00" shape="1525.31,801.84 1525.18,801.69">
            <param key="origId" value="670062907"/>
        </lane>
        <lane id="670062907#5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.20" shape="1527.54,799.68 1527.40,799.54">
            <param key="origId" value="670062907"/>
        </lane>
        <lane id="670062907#5_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="0.20" shape="1529.84,797.46 1529.70,797.31">
            <param key="origId" value="670062907"/>
        </lane>
    </edge>
    <edge id="670062907#6" from="1560224385" to="cluster_1704693650_1866350919_38920778_671564358" name="Rudower Chaussee" priority="7" type="highway.secondary" spreadType="center" shape="1525.94,797.87 1519.36,791.17 1505.77,777.33 1490.79,762.71 1478.04,751.11 1471.41,746.30 1464.96,741.62 1456.92,736.71 1453.59,734.68 1444.01,728.82">
        <lane id="670062907#6_0" index="0" allow="pedestrian" speed="13.89" length="93.99" width="3.00" shape="1522.01,798.43 1517.08,793.41 1503.51,779.60 1488.60,765.04 1476.02,753.60 1469.53,748.89 1463.18,744.28 1455.25,739.44 1452.04,737.48">
            <param key="origId" value="670062907 670062906 143308546"/>
        </lane>
        <lane id="670062907#6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="93.99" shape="1524.22,796.26 1519.29,791.24 1505.70,777.40 1490.72,762.78 1477.98,751.19 1471.35,746.38 1464.90,741.70 1456.87,736.80 1453.60,734.81">
            <param key="origId" value="670062907 670062906 143308546"/>
        </lane>
        <lane id="670062907#6_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="93.99" shape="1526.50,794.02 1521.57,789.00 1507.96,775.13 1492.92,760.45 1480.00,748.70 1473.23,743.79 1466.68,739.04 1458.54,734.06 1455.22,732.04">
            <param key="origId" value="670062907 670062906 143308546"/>
        </lane>
        <param key="origTo" value="671564358"/>
    </edge>
    <edge id="71028777#0" from="1560592828" to="cluster_3351106797_5383669310" name="Carl-Scheele-Straße" priority="5" type="highway.unclassified" shape="1331.94,696.43 1327.48,692.26 1316.45,681.94 1310.83,679.82 1283.38,680.48">
        <lane id="71028777#0_0" index="0" allow="pedestrian" speed="13.89" length="40.02" width="2.00" shape="1323.70,694.48 1314.19,685.58 1310.11,684.04 1288.50,684.56">
            <param key="origId" value="71028777"/>
        </lane>
        <lane id="71028777#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="40.02" shape="1325.48,692.58 1315.59,683.33 1310.56,681.43 1288.44,681.96">
            <param key="origId" value="71028777"/>
        </lane>
        <param key="origTo" value="5383669310"/>
    </edge>
    <edge id="71028777#2" from="cluster_3351106797_5383669310" to="cluster_1560224191_1560224195_2697454310_443598395" name="Carl-Scheele-Straße" priority="5" type="highway.unclassified" shape="1278.74,680.59 1182.04,682.88 1173.68,683.07">
        <lane id="71028777#2_0" index="0" allow="pedestrian" speed="13.89" length="109.90" width="2.00" shape="1278.10,684.81 1182.14,687.08 1168.24,687.39">
            <param key="origId" value="71028777"/>
        </lane>
        <lane id="71028777#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship cable_car subway" speed="13.89" length="109.90" shape="1278.04,682.21 1182.08,684.48 1168.18,684.80">
            <param key="origId" value="71028777"/>
        </lane>
        <param key="origFrom" value="3351106797"/>
        <param key="origTo" value="1560224195"/>
    </edge>
    <edge id="81096575" from="945141676" to="4931609738" priority="1" type="highway.footway" spreadType="center" shape="1339.93,604.41 1340.90,605.18 1345.65,609.00 1349.12,611.75">
        <lane id="81096575_0" index="0" allow="pedestrian" speed="2.78" length="4.86" width="2.00" shape="1340.04,604.50 1340.90,605.18 1343.83,607.54">
            <param key="origId" value="81096575"/>
        </lane>
    </edge>
    <edge id="81096580#0" from="945141509" to="cluster_2697454309_945141621" priority="1" type="highway.footway" spreadType="center" shape="1311.94,643.36 1313.78,641.17 1314.88,639.86 1316.92,637.45">
        <lane id="81096580#0_0" index="0" allow="pedestrian" speed="2.78" length="2.96" width="2.00" shape="1315.01,639.71 1316.92,637.45">
            <param key="origId" value="81096580"/>
        </lane>
        <param key="origTo" value="945141621"/>
    </edge>
    <edge id="81096580#2" from="cluster_2697454309_945141621" to="945141561" priority="1" type="highway.footway" spreadType="center" shape="1319.05,634.92 1320.05,633.74 1321.51,632.00 1323.07,630.15">
        <lane id="81096580#2_0" index="0" allow="pedestrian" speed="2.78" length="1.48" width="2.00" shape="1319.05,634.92 1320.01,633.79">
            <param key="origId" value="81096580"/>
        </lane>
        <param key="origFrom" value="2697454309"/>
    </edge>
    <edge id="81096584" from="945141826" to="945141676" priority="1" type="highway.steps" spreadType="center">
        <lane id="81096584_0" index="0" allow="pedestrian" speed="1.39" length="5.04" width="2.00" shape="1335.82,601.25 1339.82,604.32">
            <param key="origId" value="81096584"/>
        </lane>
    </edge>
    <edge id="81096589#0" from="945141768" to="945142211" priority="1" type="highway.footway" spreadType="center" shape="1261.34,606.35 1265.27,601.23 1267.80,597.90 1269.48,595.72 1271.84,592.63">
        <lane id="81096589#0_0" index="0" allow="pedestrian" speed="2.78" length="7.75" width="2.00" shape="1264.22,602.60 1265.27,601.23 1267.80,597.90 1268.93,596.44">
            <param key="origId" value="81096589"/>
        </lane>
    </edge>
    <edge id="81096589#1" from="945142211" to="1293775055" priority="1" type="highway.footway" spreadType="center" shape="1271.84,592.63 1278.05,585.61 1278.61,584.84 1280.24,582.97">
        <lane id="81096589#1_0" index="0" allow="pedestrian" speed="2.78" length="4.96" width="2.00" shape="1277.04,586.76 1278.05,585.61 1278.61,584.84 1280.24,582.97">
            <param key="origId" value="81096589 579026199"/>
        </lane>
    </edge>
    <edge id="81096599" from="945142252" to="945141619" priority="1" type="highway.footway" spreadType="center" shape="1410.26,706.84 1404.63,713.15 1391.87,727.45 1378.63,741.67">
        <lane id="81096599_0" index="0" allow="pedestrian" speed="2.78" length="39.05" width="2.00" shape="1404.93,712.81 1404.63,713.15 1391.87,727.45 1378.63,741.67">
            <param key="origId" value="81096599 81096615"/>
        </lane>
    </edge>
    <edge id="81096606#0" from="cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201" to="945142160" priority="1" type="highway.footway" spreadType="center" shape="1611.44,881.01 1614.13,878.07 1616.10,875.92">
        <lane id="81096606#0_0" index="0" allow="pedestrian" speed="2.78" length="0.20" width="2.00" shape="1616.54,875.44 1616.67,875.29">
            <param key="origId" value="81096606"/>
        </lane>
        <param key="origFrom" value="945141958"/>
    </edge>
    <edge id="81096606#2" from="945142160" to="cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201" priority="1" type="highway.footway" spreadType="center" shape="1616.10,875.92 1616.77,875.32">
        <lane id="81096606#2_0" index="0" allow="pedestrian" speed="2.78" length="0.20" width="2.00" shape="1615.47,876.49 1615.62,876.35">
            <param key="origId" value="81096606"/>
        </lane>
        <param key="origTo" value="3246050920"/>
    </edge>
    <edge id="81096606#3" from="cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201" to="1704693673" priority="1" type="highway.footway" spreadType="center" shape="1616.77,875.32 1619.25,872.65">
        <lane id="81096606#3_0" index="0" allow="pedestrian" speed="2.78" length="1.95" width="2.00" shape="1617.82,874.19 1619.15,872.76">
            <param key="origId" value="81096606"/>
        </lane>
        <param key="origFrom" value="3246050920"/>
    </edge>
    <edge id="81096606#4" from="1704693673" to="cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201" priority="1" type="highway.footway" spreadType="center" shape="1619.25,872.65 1619.92,871.94 1622.04,869.79 1625.45,866.03">
        <lane id="81096606#4_0" index="0" allow="pedestrian" speed="2.78" length="4.26" width="2.00" shape="1619.35,872.54 1619.92,871.94 1622.04,869.79 1622.32,869.48">
            <param key="origId" value="81096606"/>
        </lane>
        <param key="origTo" value="567607201"/>
    </edge>
    <edge id="92914084" from="664166177" to="cluster_1560224635_270506136" priority="1" type="highway.footway" spreadType="center" shape="1300.55,867.46 1304.04,872.42 1306.27,875.61">
        <lane id="92914084_0" index="0" allow="pedestrian" speed="2.78" length="2.95" width="2.00" shape="1300.55,867.46 1302.25,869.87">
            <param key="origId" value="92914084"/>
        </lane>
        <param key="origTo" value="270506136"/>
    </edge>

    <tlLogic id="945141768" type="actuated" programID="0" offset="0">
        <phase duration="42" state="GGrr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyrr"/>
        <phase duration="37" state="rrGG" minDur="5" maxDur="50"/>
        <phase duration="5"  state="rrGr"/>
        <phase duration="3"  state="rryr"/>
    </tlLogic>
    <tlLogic id="945142211" type="actuated" programID="0" offset="0">
        <phase duration="77" state="GGr" minDur="5" maxDur="50"/>
        <phase duration="3"  state="yyr"/>
        <phase duration="5"  state="rrG"/>
        <phase duration="5"  state="rrr"/>
    </tlLogic>
    <tlLogic id="GS_cluster_1704693650_1866350919_38920778_671564358" type="actuated" programID="0" offset="0">
        <phase duration="22" state="gGGggrrrrgGGggrrrrGrGrrGr"/>
        <phase duration="5"  state="gGGggrrrrgGGggrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrryyyyyrrrrrrrrrrr"/>
        <phase duration="22" state="rrrrrrrrrrrrrrrrrrrGGrGGG"/>
        <phase duration="8"  state="rrrrrrrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="22" state="rrrrrgGggrrrrrgGggGGrGGrG"/>
        <phase duration="5"  state="rrrrrgGggrrrrrgGggrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrryyyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="cluster_1560224191_1560224195_2697454310_443598395" type="actuated" programID="0" offset="0">
        <phase duration="22" state="rrrrgGggrrrrrgGggrGrGr" minDur="5" maxDur="50"/>
        <phase duration="5"  state="rrrrgGggrrrrrgGggrrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrrryyyyrrrrr"/>
        <phase duration="22" state="rrrrrrrrGrrrrrrrrGGrGr" minDur="1" maxDur="50"/>
        <phase duration="5"  state="rrrrrrrrGrrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrrryrrrrrrrryrrrr"/>
        <phase duration="22" state="gGggrrrrrgGggrrrrrrGrG" minDur="5" maxDur="50"/>
        <phase duration="5"  state="gGggrrrrrgGggrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="joinedS_1" type="actuated" programID="0" offset="0">
        <phase duration="13" state="GGrrrrGrrrrrrrrrrrGGrrGGG"/>
        <phase duration="5"  state="GGrrrrGrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyrrrryrrrrrrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrGGggrrrrrrrrGGGGrrGGGGG"/>
        <phase duration="5"  state="rrGGggrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rryyyyrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrggGrrrrGGGGGGGGGrG"/>
        <phase duration="5"  state="rrrrrrrggGrrrrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrryyyrrrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrrrgGGgGGGGGGGGrGr"/>
        <phase duration="5"  state="rrrrrrrrrrgGGgrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrryyyyrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="101343850" type="dead_end" x="1537.12" y="794.58" incLanes="37958340#0_0" intLanes="" shape="1538.05,794.94 1536.19,794.22 1538.05,794.94"/>
    <junction id="1293775032" type="dead_end" x="1293.24" y="558.12" incLanes="" intLanes="" shape="1294.03,558.74 1292.45,557.50"/>
    <junction id="1293775033" type="dead_end" x="1300.27" y="549.39" incLanes="142575713_0" intLanes="" shape="1299.51,548.74 1301.03,550.04"/>
    <junction id="1293775049" type="dead_end" x="1318.04" y="579.07" incLanes="" intLanes="" shape="1318.79,579.73 1317.29,578.41"/>
    <junction id="1293775050" type="dead_end" x="1323.08" y="573.40" incLanes="114188639_0" intLanes="" shape="1323.90,573.98 1322.31,572.76 1323.80,574.09"/>
    <junction id="1293775053" type="priority" x="1346.55" y="545.27" incLanes="142575688#4_0 142575688#4_1 142575718_0" intLanes=":1293775053_0_0" shape="1345.09,550.87 1351.86,542.97 1349.50,542.69 1347.90,543.50 1346.03,544.95 1343.88,547.03 1341.46,549.75 1342.99,551.04 1343.65,550.51 1344.00,550.42 1344.35,550.45 1344.72,550.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1293775055" type="dead_end" x="1280.24" y="582.97" incLanes="81096589#1_0" intLanes="" shape="1279.49,582.31 1280.99,583.63"/>
    <junction id="1370020154" type="dead_end" x="1158.73" y="612.76" incLanes="" intLanes="" shape="1159.66,613.14 1157.80,612.38"/>
    <junction id="1421174996" type="priority" x="1203.75" y="803.50" incLanes="143308600#0_0 -143308600#1_0 174657433#1_0" intLanes=":1421174996_0_0 :1421174996_4_0 :1421174996_2_0 :1421174996_5_0" shape="1203.52,807.53 1207.71,802.70 1203.92,799.42 1199.74,804.26 1200.26,804.93 1200.34,805.28 1200.30,805.63 1200.15,805.99 1199.88,806.36 1201.37,807.69 1202.06,807.17 1202.41,807.08 1202.77,807.11 1203.14,807.27">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="1421174997" type="dead_end" x="1193.50" y="815.07" incLanes="" intLanes="" shape="1194.84,817.45 1196.10,815.90 1195.57,815.25 1195.48,814.91 1195.51,814.56 1195.66,814.20 1195.94,813.83 1194.44,812.50 1193.43,814.25 1193.35,815.08 1193.56,815.90 1194.06,816.68"/>
    <junction id="1421174999" type="dead_end" x="1203.54" y="823.23" incLanes="128643752_0" intLanes="" shape="1204.17,822.45 1202.91,824.01"/>
    <junction id="1421187916" type="dead_end" x="1594.08" y="685.60" incLanes="" intLanes="" shape="1595.80,685.06 1593.72,683.86 1593.85,684.56 1593.57,684.94 1593.16,685.34 1592.73,685.74 1592.36,686.13 1593.91,687.39"/>
    <junction id="1421187922" type="dead_end" x="1592.37" y="687.70" incLanes="128648607_0" intLanes="" shape="1593.15,688.33 1591.59,687.07"/>
    <junction id="1421187927" type="dead_end" x="1568.50" y="703.83" incLanes="128648606_0" intLanes="" shape="1569.13,703.05 1567.87,704.61"/>
    <junction id="1523542379" type="priority" x="1550.77" y="792.10" incLanes="143308542#11_0 143308542#11_1 143308542#11_2 37958340#2_0 :1523542379_w1_0" intLanes=":1523542379_0_0 :1523542379_0_1 :1523542379_c0_0" shape="1549.00,794.84 1555.53,788.07 1551.85,784.42 1545.21,791.07 1545.63,791.69 1545.64,791.95 1545.50,792.16 1545.22,792.34 1544.81,792.47 1545.26,794.42 1546.86,794.19 1547.52,794.21 1548.10,794.33 1548.59,794.54">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1560223884" type="priority" x="1476.29" y="530.66" incLanes="142575656#14_0 142575656#14_1 26843019#3_0" intLanes=":1560223884_0_0 :1560223884_1_0 :1560223884_2_0 :1560223884_3_0" shape="1476.84,537.96 1483.58,530.04 1481.42,528.65 1479.17,528.08 1476.82,528.33 1474.37,529.40 1471.83,531.29 1469.19,534.00 1474.04,538.17 1474.93,537.48 1475.39,537.37 1475.86,537.41 1476.34,537.61">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="1560223912" type="dead_end" x="1298.11" y="551.89" incLanes="114188637_0" intLanes="" shape="1298.93,552.48 1297.41,551.17 1297.27,551.34 1298.84,552.58"/>
    <junction id="1560223964" type="dead_end" x="1325.91" y="569.70" incLanes="114188641_0" intLanes="" shape="1326.73,570.28 1325.20,568.99 1325.06,569.16 1326.65,570.38"/>
    <junction id="1560223979" type="priority" x="1380.48" y="574.48" incLanes="142575688#3_0 142575688#3_1 -142575691#2_0 -142575691#2_1 -142575688#4_0 -142575688#4_1 142575691#1_0 142575691#1_1 :1560223979_w1_0 :1560223979_w2_0 :1560223979_w3_0 :1560223979_w0_0" intLanes=":1560223979_0_0 :1560223979_1_0 :1560223979_2_0 :1560223979_3_0 :1560223979_16_0 :1560223979_5_0 :1560223979_17_0 :1560223979_18_0 :1560223979_8_0 :1560223979_9_0 :1560223979_10_0 :1560223979_11_0 :1560223979_19_0 :1560223979_13_0 :1560223979_20_0 :1560223979_21_0 :1560223979_c0_0 :1560223979_c1_0 :1560223979_c2_0 :1560223979_c3_0" shape="1382.66,583.13 1389.38,575.19 1388.67,574.31 1388.56,573.84 1388.60,573.37 1388.80,572.88 1389.16,572.39 1381.28,565.59 1380.38,566.29 1379.92,566.41 1379.44,566.36 1378.96,566.16 1378.46,565.80 1371.61,573.63 1372.35,574.59 1372.48,575.09 1372.44,575.60 1372.23,576.12 1371.86,576.66 1379.82,583.35 1380.71,582.64 1381.17,582.53 1381.66,582.57 1382.15,582.77">
        <request index="0"  response="10000000000000100000" foes="10011000010000100000" cont="0"/>
        <request index="1"  response="00000111000001100000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100110001101100000" foes="00110110011111100000" cont="0"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110100001000001000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000111000000000000" foes="01100111111000000110" cont="1"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="1"/>
        <request index="8"  response="00100010000000000000" foes="01100010000010000100" cont="0"/>
        <request index="9"  response="00000110000001110000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000110000001100111" foes="11001110000001100111" cont="0"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000100001000010" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000000000110000" foes="10010000011001111110" cont="1"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="1"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>
    <junction id="1560224004" type="priority" x="1240.15" y="590.89" incLanes="143308546#9_0 143308546#9_1 143308546#9_2 :1560224004_w0_0" intLanes=":1560224004_3_0 :1560224004_1_0 :1560224004_1_1 :1560224004_c0_0" shape="1236.49,595.90 1242.03,588.30 1232.84,581.49 1227.25,589.05 1226.98,590.21 1227.02,595.68 1230.58,594.56 1232.21,594.45 1233.73,594.63 1235.16,595.11">
        <request index="0" response="0000" foes="1000" cont="1"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="1560224022" type="priority" x="1556.06" y="599.19" incLanes="142575656#10_0 142575656#10_1 -142575656#11_0 -142575656#11_1 -142575674#0_0 -142575674#0_1 :1560224022_w1_0 :1560224022_w2_0 :1560224022_w0_0" intLanes=":1560224022_9_0 :1560224022_1_0 :1560224022_10_0 :1560224022_3_0 :1560224022_11_0 :1560224022_12_0 :1560224022_6_0 :1560224022_7_0 :1560224022_8_0 :1560224022_c0_0 :1560224022_c1_0 :1560224022_c2_0" shape="1558.03,607.82 1564.88,599.99 1554.13,590.53 1547.23,598.31 1547.91,599.21 1548.02,599.68 1547.97,600.15 1547.76,600.63 1547.40,601.13 1555.18,608.02 1556.10,607.33 1556.57,607.21 1557.05,607.26 1557.53,607.46">
        <request index="0"  response="100000000000" foes="101100010000" cont="1"/>
        <request index="1"  response="000000000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="1"/>
        <request index="3"  response="000000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100000000011" foes="110110000011" cont="1"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="1"/>
        <request index="6"  response="010000000010" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011010" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000001111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111010" foes="000001111010" cont="0"/>
        <request index="11" response="000111000000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="1560224026" type="priority" x="1414.05" y="602.84" incLanes="142575688#1_0 142575688#1_1 -26843019#0_0 -142575688#2_0 -142575688#2_1 :1560224026_w1_0" intLanes=":1560224026_0_0 :1560224026_9_0 :1560224026_10_0 :1560224026_3_0 :1560224026_4_0 :1560224026_5_0 :1560224026_6_0 :1560224026_7_0 :1560224026_11_0 :1560224026_c0_0" shape="1414.66,610.19 1421.40,602.27 1420.70,601.39 1420.59,600.92 1420.63,600.45 1420.83,599.96 1421.19,599.46 1416.34,595.28 1415.43,596.00 1414.96,596.12 1414.47,596.09 1413.98,595.90 1413.48,595.54 1406.76,603.49">
        <request index="0" response="0000000000" foes="1100010000" cont="0"/>
        <request index="1" response="0011000000" foes="1011110000" cont="1"/>
        <request index="2" response="0010001000" foes="1010001000" cont="1"/>
        <request index="3" response="1010000000" foes="1010000100" cont="0"/>
        <request index="4" response="0010000011" foes="0110000011" cont="0"/>
        <request index="5" response="0001000010" foes="0001000010" cont="0"/>
        <request index="6" response="0000000000" foes="0000100010" cont="0"/>
        <request index="7" response="0000000000" foes="1000011110" cont="0"/>
        <request index="8" response="0000010001" foes="0000010001" cont="1"/>
        <request index="9" response="0010000111" foes="0010001111" cont="0"/>
    </junction>
    <junction id="1560224076" type="priority" x="1329.15" y="634.47" incLanes="-142575691#0_0 -142575691#0_1 143308542#7_0 143308542#7_1 143308542#7_2 :1560224076_w1_0" intLanes=":1560224076_0_0 :1560224076_1_0 :1560224076_5_0 :1560224076_3_0 :1560224076_3_1 :1560224076_c0_0" shape="1333.08,641.35 1338.66,633.79 1338.10,633.17 1338.00,632.84 1338.03,632.49 1338.17,632.14 1338.44,631.77 1330.63,624.91 1329.59,625.84 1329.10,626.08 1328.64,626.17 1328.20,626.11 1327.78,625.89 1322.33,633.55">
        <request index="0" response="011000" foes="111000" cont="0"/>
        <request index="1" response="000100" foes="100100" cont="0"/>
        <request index="2" response="100000" foes="100010" cont="1"/>
        <request index="3" response="000000" foes="000001" cont="0"/>
        <request index="4" response="000000" foes="000001" cont="0"/>
        <request index="5" response="000011" foes="000111" cont="0"/>
    </junction>
    <junction id="1560224141" type="dead_end" x="1174.75" y="658.96" incLanes="" intLanes="" shape="1176.19,659.66 1171.51,657.39"/>
    <junction id="1560224186" type="priority" x="1492.57" y="671.69" incLanes="26004868#2_0 26004787#2_0 142575674#2_0 142575674#2_1 -142575688#0_0 -142575688#0_1 -142575674#5_0 -142575674#5_1 :1560224186_w1_0 :1560224186_w2_0 :1560224186_w0_0" intLanes=":1560224186_0_0 :1560224186_1_0 :1560224186_2_0 :1560224186_3_0 :1560224186_4_0 :1560224186_5_0 :1560224186_16_0 :1560224186_17_0 :1560224186_8_0 :1560224186_9_0 :1560224186_10_0 :1560224186_11_0 :1560224186_18_0 :1560224186_13_0 :1560224186_19_0 :1560224186_20_0 :1560224186_c0_0 :1560224186_c1_0 :1560224186_c2_0" shape="1499.22,681.39 1503.32,676.47 1502.97,676.05 1502.97,675.87 1503.07,675.71 1503.28,675.58 1503.61,675.46 1504.17,673.24 1501.89,673.73 1500.32,673.79 1499.48,673.41 1499.36,672.60 1499.96,671.34 1501.27,669.64 1493.45,662.79 1492.55,663.48 1492.09,663.59 1491.61,663.54 1491.13,663.33 1490.64,662.96 1483.69,670.69 1484.46,671.69 1484.61,672.19 1484.59,672.70 1484.40,673.20 1484.05,673.71 1492.00,680.43 1493.91,679.22 1495.05,679.18 1496.32,679.54 1497.71,680.27">
        <request index="0"  response="1000000000000100000" foes="1001000010000100000" cont="0"/>
        <request index="1"  response="0000111000001100000" foes="0100111110001100000" cont="0"/>
        <request index="2"  response="0010110001101100000" foes="0010110011111100000" cont="0"/>
        <request index="3"  response="0000100001000010000" foes="0000100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000000" foes="0010100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000000" foes="1011100011000000111" cont="0"/>
        <request index="6"  response="0100011000000000000" foes="0110111111000000110" cont="1"/>
        <request index="7"  response="0000010000100000100" foes="0010010000100000100" cont="1"/>
        <request index="8"  response="0010010000000000000" foes="0110010000010000100" cont="0"/>
        <request index="9"  response="0000110000001110000" foes="0100110000001111100" cont="0"/>
        <request index="10" response="1000110000001100111" foes="1101110000001100111" cont="0"/>
        <request index="11" response="0000001000001000010" foes="0100001000001000010" cont="0"/>
        <request index="12" response="0100000000000000000" foes="1100000100001000010" cont="1"/>
        <request index="13" response="0000000000000000000" foes="1010000011111000110" cont="0"/>
        <request index="14" response="0000000000001110000" foes="1000000011001111110" cont="1"/>
        <request index="15" response="0000000010000100001" foes="1000000010000100001" cont="1"/>
        <request index="16" response="0000010000011110000" foes="0000010000111110100" cont="0"/>
        <request index="17" response="0000000111100000010" foes="0000001111101000010" cont="0"/>
        <request index="18" response="0001111000000100000" foes="0001111010000100001" cont="0"/>
    </junction>
    <junction id="1560224207" type="priority" x="1655.16" y="682.25" incLanes="-142575656#7_0 -142575656#7_1 142575704#1_0 142575704#1_1 :1560224207_w1_0 :1560224207_w0_0" intLanes=":1560224207_0_0 :1560224207_4_0 :1560224207_2_0 :1560224207_5_0 :1560224207_c0_0 :1560224207_c1_0" shape="1654.30,674.81 1647.70,682.85 1655.50,689.73 1657.44,687.07 1658.53,684.48 1658.76,681.96 1658.13,679.51 1656.64,677.13">
        <request index="0" response="100000" foes="111000" cont="0"/>
        <request index="1" response="000100" foes="010100" cont="1"/>
        <request index="2" response="010000" foes="110010" cont="0"/>
        <request index="3" response="000001" foes="100001" cont="1"/>
        <request index="4" response="000011" foes="000111" cont="0"/>
        <request index="5" response="001100" foes="001101" cont="0"/>
    </junction>
    <junction id="1560224383" type="priority" x="1554.83" y="796.01" incLanes="-142575704#0_0 -142575704#0_1 143308542#13_0 143308542#13_1 143308542#13_2 :1560224383_w1_0" intLanes=":1560224383_0_0 :1560224383_1_0 :1560224383_5_0 :1560224383_3_0 :1560224383_3_1 :1560224383_c0_0" shape="1557.08,802.76 1563.70,796.08 1563.25,795.33 1563.23,794.91 1563.35,794.46 1563.60,794.00 1563.98,793.50 1556.18,786.62 1554.11,786.70 1547.58,793.47">
        <request index="0" response="011000" foes="111000" cont="0"/>
        <request index="1" response="000100" foes="100100" cont="0"/>
        <request index="2" response="100000" foes="100010" cont="1"/>
        <request index="3" response="000000" foes="000001" cont="0"/>
        <request index="4" response="000000" foes="000001" cont="0"/>
        <request index="5" response="000011" foes="000111" cont="0"/>
    </junction>
    <junction id="1560224385" type="priority" x="1527.01" y="796.82" incLanes="670062907#5_0 670062907#5_1 670062907#5_2 :1560224385_w1_0" intLanes=":1560224385_0_0 :1560224385_0_1 :1560224385_c0_0" shape="1524.37,803.02 1531.13,796.48 1531.20,795.70 1529.87,792.92 1529.10,793.38 1528.72,793.44 1528.36,793.37 1528.00,793.19 1527.64,792.90 1520.94,799.48">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1560224389" type="priority" x="1372.62" y="804.91" incLanes="25728863#1_0 52081075#0_0 52081075#0_1 -52081075#3_0 -52081075#3_1 :1560224389_w1_0" intLanes=":1560224389_0_0 :1560224389_1_0 :1560224389_2_0 :1560224389_3_0 :1560224389_4_0 :1560224389_9_0 :1560224389_6_0 :1560224389_10_0 :1560224389_11_0 :1560224389_c0_0" shape="1375.63,812.26 1380.08,807.65 1379.40,806.69 1379.30,806.21 1379.36,805.73 1379.58,805.25 1379.97,804.77 1372.47,797.56 1365.20,805.29 1372.84,812.34 1373.75,811.68 1374.21,811.59 1374.68,811.65 1375.16,811.88">
        <request index="0" response="0000010000" foes="0100010000" cont="0"/>
        <request index="1" response="1011010000" foes="1011110000" cont="0"/>
        <request index="2" response="0010001000" foes="0010001000" cont="0"/>
        <request index="3" response="0000000000" foes="1010000100" cont="0"/>
        <request index="4" response="0000000000" foes="1110000011" cont="0"/>
        <request index="5" response="0001000010" foes="1001000010" cont="1"/>
        <request index="6" response="0000000000" foes="1000100010" cont="0"/>
        <request index="7" response="0000011000" foes="0000011110" cont="1"/>
        <request index="8" response="0000010001" foes="0000010001" cont="1"/>
        <request index="9" response="0001111000" foes="0001111010" cont="0"/>
    </junction>
    <junction id="1560224468" type="priority" x="1587.31" y="828.21" incLanes="143308542#14_0 143308542#14_1 143308542#14_2 :1560224468_w1_0" intLanes=":1560224468_0_0 :1560224468_0_1 :1560224468_c0_0" shape="1586.73,832.15 1593.35,825.48 1589.80,821.96 1583.18,828.63 1583.64,829.32 1583.69,829.67 1583.63,830.02 1583.46,830.37 1583.17,830.73 1584.53,832.20 1585.26,831.69 1585.63,831.62 1586.00,831.67 1586.36,831.85">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1560224482" type="dead_end" x="1620.11" y="831.39" incLanes="142575707_0" intLanes="" shape="1619.41,830.67 1620.81,832.11"/>
    <junction id="1560224485" type="priority" x="1340.53" y="839.67" incLanes="52081075#3_0 52081075#3_1 -142575689_0 -52081075#4_0 -52081075#4_1 :1560224485_w1_0 :1560224485_w2_0 :1560224485_w0_0" intLanes=":1560224485_0_0 :1560224485_9_0 :1560224485_10_0 :1560224485_3_0 :1560224485_4_0 :1560224485_5_0 :1560224485_11_0 :1560224485_7_0 :1560224485_12_0 :1560224485_c0_0 :1560224485_c1_0 :1560224485_c2_0" shape="1347.98,839.26 1340.34,832.21 1339.43,832.87 1338.97,832.96 1338.50,832.89 1338.03,832.66 1337.56,832.28 1331.68,838.28 1332.39,839.28 1332.49,839.78 1332.44,840.27 1332.23,840.76 1331.85,841.24 1339.37,848.42">
        <request index="0"  response="000000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="1"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="1"/>
        <request index="3"  response="001010000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100010000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="010000000000" foes="110000100010" cont="1"/>
        <request index="7"  response="000000000000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="1"/>
        <request index="9"  response="000010000111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111000001" foes="000111010001" cont="0"/>
    </junction>
    <junction id="1560224497" type="priority" x="1572.68" y="841.88" incLanes="670062907#3_0 670062907#3_1 670062907#3_2 142575735#0_0 :1560224497_w1_0" intLanes=":1560224497_0_0 :1560224497_0_1 :1560224497_c0_0" shape="1570.35,848.27 1576.90,841.52 1576.43,840.83 1576.37,840.49 1576.45,840.16 1576.64,839.83 1576.96,839.50 1575.65,837.99 1574.83,838.48 1574.43,838.54 1574.05,838.49 1573.67,838.32 1573.31,838.03 1566.73,844.74">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1560224501" type="priority" x="1605.19" y="845.94" incLanes="143308542#15_0 143308542#15_1 143308542#15_2" intLanes=":1560224501_0_0 :1560224501_0_1" shape="1604.76,850.03 1611.38,843.35 1610.90,842.65 1610.85,842.30 1610.91,841.95 1611.09,841.60 1611.39,841.25 1609.98,839.83 1609.26,840.30 1608.90,840.36 1608.54,840.30 1608.18,840.13 1607.83,839.83 1601.21,846.51">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1560224502" type="priority" x="1428.21" y="858.50" incLanes="25728863#0_0 -25728863#1_0 126520113_0" intLanes=":1560224502_0_0 :1560224502_4_0 :1560224502_2_0 :1560224502_5_0" shape="1427.42,862.00 1431.50,857.07 1426.87,852.76 1422.43,857.37 1422.87,857.98 1422.87,858.23 1422.74,858.43 1422.46,858.59 1422.04,858.70 1422.43,860.67 1424.19,860.57 1425.04,860.73 1425.86,861.02 1426.65,861.44">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="1560592055" type="dead_end" x="1418.88" y="571.60" incLanes="" intLanes="" shape="1418.23,572.36 1419.53,570.84"/>
    <junction id="1560592828" type="priority" x="1331.94" y="696.43" incLanes="-24733698#1_0 -24733698#1_1 -71028777#0_0 -71028777#0_1 24733698#0_0 24733698#0_1 :1560592828_w1_0 :1560592828_w2_0 :1560592828_w0_0" intLanes=":1560592828_0_0 :1560592828_9_0 :1560592828_10_0 :1560592828_3_0 :1560592828_4_0 :1560592828_5_0 :1560592828_11_0 :1560592828_7_0 :1560592828_12_0 :1560592828_c0_0 :1560592828_c1_0 :1560592828_c2_0" shape="1340.70,694.36 1332.90,687.48 1332.01,688.16 1331.55,688.26 1331.08,688.20 1330.60,687.99 1330.12,687.61 1323.02,695.21 1323.77,696.22 1323.91,696.72 1323.87,697.22 1323.67,697.72 1323.31,698.21 1331.01,705.20">
        <request index="0"  response="000000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="1"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="1"/>
        <request index="3"  response="001010000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100010000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="010000000000" foes="110000100010" cont="1"/>
        <request index="7"  response="000000000000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="1"/>
        <request index="9"  response="000010000111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111000001" foes="000111010001" cont="0"/>
    </junction>
    <junction id="1560592888" type="dead_end" x="1636.43" y="753.44" incLanes="" intLanes="" shape="1635.69,752.77 1637.17,754.11"/>
    <junction id="1568241433" type="priority" x="1538.93" y="530.05" incLanes="-143308686_0 143308505#0_0 143308505#0_1" intLanes=":1568241433_0_0 :1568241433_1_0 :1568241433_2_0 :1568241433_3_0" shape="1542.34,537.09 1546.46,532.19 1543.43,529.95 1540.62,528.49 1538.04,527.83 1535.68,527.95 1533.55,528.87 1531.65,530.57 1539.56,537.32 1540.43,536.63 1540.89,536.52 1541.36,536.56 1541.84,536.75">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="1568241535" type="priority" x="1530.93" y="576.91" incLanes="142575656#11_0 142575656#11_1 143308686_0 -142575656#12_0 -142575656#12_1 :1568241535_w1_0" intLanes=":1568241535_0_0 :1568241535_9_0 :1568241535_10_0 :1568241535_3_0 :1568241535_4_0 :1568241535_5_0 :1568241535_6_0 :1568241535_7_0 :1568241535_11_0 :1568241535_c0_0" shape="1531.23,584.13 1538.13,576.35 1537.45,575.43 1537.35,574.94 1537.41,574.44 1537.62,573.91 1538.00,573.38 1533.06,569.30 1532.18,570.02 1531.72,570.14 1531.25,570.10 1530.76,569.91 1530.25,569.56 1523.58,577.54">
        <request index="0" response="0000000000" foes="1100010000" cont="0"/>
        <request index="1" response="0011000000" foes="1011110000" cont="1"/>
        <request index="2" response="0010001000" foes="1010001000" cont="1"/>
        <request index="3" response="1010000000" foes="1010000100" cont="0"/>
        <request index="4" response="0010000011" foes="0110000011" cont="0"/>
        <request index="5" response="0001000010" foes="0001000010" cont="0"/>
        <request index="6" response="0000000000" foes="0000100010" cont="0"/>
        <request index="7" response="0000000000" foes="1000011110" cont="0"/>
        <request index="8" response="0000010001" foes="0000010001" cont="1"/>
        <request index="9" response="0010000111" foes="0010001111" cont="0"/>
    </junction>
    <junction id="1568241572" type="priority" x="1609.42" y="594.82" incLanes="143308646_0" intLanes=":1568241572_0_0" shape="1609.42,594.82 1607.04,592.68 1609.42,594.82">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1568241573" type="priority" x="1583.97" y="623.03" incLanes="142575656#8_0 142575656#8_1 -143308646_0 -142575656#9_0 -142575656#9_1 :1568241573_w1_0" intLanes=":1568241573_0_0 :1568241573_9_0 :1568241573_10_0 :1568241573_3_0 :1568241573_4_0 :1568241573_5_0 :1568241573_6_0 :1568241573_7_0 :1568241573_11_0 :1568241573_c0_0" shape="1584.63,630.45 1591.40,622.55 1590.71,621.66 1590.60,621.21 1590.65,620.74 1590.86,620.26 1591.22,619.77 1586.47,615.48 1585.46,616.27 1584.95,616.42 1584.44,616.40 1583.93,616.23 1583.41,615.89 1576.87,623.97">
        <request index="0" response="0000000000" foes="1100010000" cont="0"/>
        <request index="1" response="0011000000" foes="1011110000" cont="1"/>
        <request index="2" response="0010001000" foes="1010001000" cont="1"/>
        <request index="3" response="1010000000" foes="1010000100" cont="0"/>
        <request index="4" response="0010000011" foes="0110000011" cont="0"/>
        <request index="5" response="0001000010" foes="0001000010" cont="0"/>
        <request index="6" response="0000000000" foes="0000100010" cont="0"/>
        <request index="7" response="0000000000" foes="1000011110" cont="0"/>
        <request index="8" response="0000010001" foes="0000010001" cont="1"/>
        <request index="9" response="0010000111" foes="0010001111" cont="0"/>
    </junction>
    <junction id="1568241634" type="right_before_left" x="1196.29" y="706.80" incLanes="24733697#1_0" intLanes=":1568241634_0_0" shape="1196.29,706.80 1194.15,709.18 1196.29,706.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1704693673" type="dead_end" x="1619.25" y="872.65" incLanes="81096606#3_0" intLanes="" shape="1620.08,873.23 1618.62,871.86 1618.42,872.08 1619.88,873.44"/>
    <junction id="1876073550" type="dead_end" x="1236.24" y="833.84" incLanes="" intLanes="" shape="1237.09,834.37 1235.39,833.31"/>
    <junction id="1876073554" type="dead_end" x="1233.43" y="821.79" incLanes="177149192_0" intLanes="" shape="1232.75,822.52 1234.11,821.06"/>
    <junction id="2271597417" type="dead_end" x="1460.36" y="560.05" incLanes="328398946_0" intLanes="" shape="1461.01,559.29 1459.71,560.81"/>
    <junction id="2531797968" type="priority" x="1405.64" y="595.73" incLanes="142575688#2_0 142575688#2_1 -142575688#3_0 -142575688#3_1 -246099078_0 :2531797968_w1_0" intLanes=":2531797968_0_0 :2531797968_1_0 :2531797968_9_0 :2531797968_3_0 :2531797968_10_0 :2531797968_11_0 :2531797968_6_0 :2531797968_7_0 :2531797968_8_0 :2531797968_c0_0" shape="1406.15,602.97 1412.87,595.03 1404.92,588.31 1398.21,596.26 1398.91,597.14 1399.02,597.60 1398.97,598.07 1398.77,598.55 1398.40,599.04 1403.18,603.30 1404.15,602.54 1404.65,602.41 1405.14,602.43 1405.64,602.62">
        <request index="0" response="0000000000" foes="1100010000" cont="0"/>
        <request index="1" response="0000000000" foes="1011110000" cont="0"/>
        <request index="2" response="0010001000" foes="1010001000" cont="1"/>
        <request index="3" response="0000000000" foes="1010000100" cont="0"/>
        <request index="4" response="0000000011" foes="0110000011" cont="1"/>
        <request index="5" response="0001000010" foes="0001000010" cont="1"/>
        <request index="6" response="0000000010" foes="0000100010" cont="0"/>
        <request index="7" response="1000011010" foes="1000011110" cont="0"/>
        <request index="8" response="0000010001" foes="0000010001" cont="0"/>
        <request index="9" response="0000001111" foes="0010001111" cont="0"/>
    </junction>
    <junction id="2531797971" type="priority" x="1381.96" y="622.31" incLanes="246099078_0" intLanes=":2531797971_0_0" shape="1381.96,622.31 1384.35,624.44 1381.96,622.31">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="269366968" type="right_before_left" x="1239.44" y="745.64" incLanes="24733697#0_0 -24733697#1_0 -24791992_0" intLanes=":269366968_0_0 :269366968_1_0 :269366968_2_0 :269366968_3_0 :269366968_4_0 :269366968_5_0 :269366968_6_0 :269366968_7_0 :269366968_8_0" shape="1242.68,752.86 1246.96,748.11 1236.26,738.47 1231.98,743.23 1233.33,745.05 1233.53,746.00 1233.42,746.97 1233.00,747.96 1232.26,748.97 1237.07,753.19 1238.86,751.82 1239.79,751.61 1240.73,751.71 1241.70,752.13">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="269366969" type="right_before_left" x="1195.15" y="796.06" incLanes="143308600#1_0 24791992_0" intLanes=":269366969_0_0 :269366969_1_0 :269366969_2_0 :269366969_3_0" shape="1195.49,800.59 1199.68,795.75 1194.87,791.53 1193.05,794.69 1192.90,796.21 1193.26,797.71 1194.12,799.17">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="2697454308" type="priority" x="1230.45" y="583.39" incLanes="143308546#11_0 143308546#11_1 143308546#11_2" intLanes=":2697454308_0_0 :2697454308_0_1" shape="1226.71,588.34 1232.76,581.15 1232.52,580.95 1232.43,580.88 1232.34,580.81 1232.09,580.63">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="2697454313" type="dead_end" x="1538.39" y="791.32" incLanes="37958340#1_0" intLanes="" shape="1539.37,791.55 1537.52,790.81 1537.40,791.10 1539.27,791.82"/>
    <junction id="283719736" type="priority" x="1604.72" y="640.82" incLanes="142575656#7_0 142575656#7_1 -142575656#8_0 -142575656#8_1 -26004868#0_0 :283719736_w1_0" intLanes=":283719736_0_0 :283719736_1_0 :283719736_9_0 :283719736_3_0 :283719736_10_0 :283719736_11_0 :283719736_6_0 :283719736_7_0 :283719736_8_0 :283719736_c0_0" shape="1605.34,648.06 1611.94,640.02 1605.24,634.42 1598.47,642.31 1599.15,643.18 1599.23,643.62 1599.15,644.05 1598.90,644.49 1598.48,644.93 1602.39,648.40 1603.34,647.65 1603.83,647.51 1604.32,647.53 1604.83,647.71">
        <request index="0" response="0000000000" foes="1100010000" cont="0"/>
        <request index="1" response="0000000000" foes="1011110000" cont="0"/>
        <request index="2" response="0010001000" foes="1010001000" cont="1"/>
        <request index="3" response="0000000000" foes="1010000100" cont="0"/>
        <request index="4" response="0000000011" foes="0110000011" cont="1"/>
        <request index="5" response="0001000010" foes="0001000010" cont="1"/>
        <request index="6" response="0000000010" foes="0000100010" cont="0"/>
        <request index="7" response="1000011010" foes="1000011110" cont="0"/>
        <request index="8" response="0000010001" foes="0000010001" cont="0"/>
        <request index="9" response="0000001111" foes="0010001111" cont="0"/>
    </junction>
    <junction id="283720461" type="priority" x="1575.38" y="616.08" incLanes="142575656#9_0 142575656#9_1 -142575656#10_0 -142575656#10_1 26004966#3_0 :283720461_w1_0" intLanes=":283720461_0_0 :283720461_4_0 :283720461_2_0 :283720461_5_0 :283720461_c0_0" shape="1573.87,621.54 1580.41,613.46 1576.89,610.49 1570.04,618.32 1570.56,618.99 1570.64,619.34 1570.60,619.70 1570.45,620.06 1570.17,620.43 1571.67,621.76 1572.37,621.22 1572.73,621.13 1573.10,621.15 1573.48,621.29">
        <request index="0" response="00000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="10100" cont="1"/>
        <request index="2" response="00000" foes="10010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="1"/>
        <request index="4" response="00111" foes="00111" cont="0"/>
    </junction>
    <junction id="283721344" type="dead_end" x="1572.44" y="654.53" incLanes="26004861#1_0 26004787#0_0" intLanes="" shape="1572.51,657.33 1574.36,656.57 1574.20,655.76 1574.29,655.43 1574.50,655.16 1574.81,654.94 1575.23,654.78 1574.69,652.85 1573.67,652.94 1573.25,652.81 1572.88,652.56 1572.56,652.20 1572.30,651.72 1570.47,652.52 1570.64,653.34 1570.56,653.66 1570.37,653.94 1570.06,654.16 1569.63,654.33 1570.21,656.25 1571.20,656.15 1571.61,656.27 1571.97,656.51 1572.27,656.86"/>
    <junction id="283721348" type="priority" x="1550.87" y="605.05" incLanes="26004861#3_0 142575674#0_0 142575674#0_1 -142575674#1_0 -142575674#1_1 :283721348_w1_0" intLanes=":283721348_0_0 :283721348_4_0 :283721348_2_0 :283721348_5_0 :283721348_c0_0" shape="1553.03,612.54 1554.86,611.74 1554.43,610.37 1554.38,609.77 1554.44,609.24 1554.60,608.77 1554.88,608.37 1547.09,601.47 1543.61,605.45 1551.44,612.29 1552.06,611.82 1552.33,611.79 1552.59,611.90 1552.82,612.15">
        <request index="0" response="00000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="10100" cont="1"/>
        <request index="2" response="00000" foes="10010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="1"/>
        <request index="4" response="00111" foes="00111" cont="0"/>
    </junction>
    <junction id="283721473" type="priority" x="1558.25" y="694.91" incLanes="26004966#0_0 26004868#1_0 -26004868#2_0" intLanes=":283721473_0_0 :283721473_4_0 :283721473_2_0 :283721473_5_0" shape="1561.09,698.78 1562.42,697.29 1561.90,696.59 1561.83,696.23 1561.87,695.86 1562.03,695.47 1562.32,695.07 1557.45,690.92 1556.78,691.45 1556.43,691.53 1556.07,691.50 1555.70,691.34 1555.32,691.07 1554.02,692.59 1554.54,693.26 1554.62,693.60 1554.58,693.95 1554.42,694.31 1554.15,694.68 1558.90,698.97 1559.62,698.42 1559.98,698.33 1560.35,698.36 1560.72,698.51">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="283722835" type="dead_end" x="1565.83" y="701.67" incLanes="" intLanes="" shape="1566.32,703.35 1567.58,701.80 1565.42,699.96 1564.09,701.46"/>
    <junction id="283722837" type="dead_end" x="1531.78" y="666.78" incLanes="26004787#1_0 26004966#1_0" intLanes="" shape="1536.74,666.33 1536.17,664.41 1535.70,663.70 1534.18,662.41 1532.39,664.54 1531.68,665.23 1530.87,665.77 1529.80,666.23 1528.31,666.68 1528.84,668.62 1529.59,668.56 1529.81,668.68 1529.92,668.90 1529.93,669.23 1529.84,669.65 1531.75,670.25 1532.67,668.63 1533.41,667.94 1534.34,667.32 1535.45,666.79"/>
    <junction id="287944368" type="dead_end" x="1562.12" y="631.00" incLanes="26004861#2_0 26004966#2_0" intLanes="" shape="1562.45,634.24 1564.28,633.44 1563.91,631.98 1563.94,631.29 1564.12,630.63 1564.44,629.99 1564.91,629.37 1563.41,628.04 1562.79,628.51 1562.51,628.54 1562.26,628.43 1562.03,628.18 1561.82,627.79 1559.98,628.58 1560.34,630.04 1560.31,630.74 1560.13,631.42 1559.81,632.08 1559.35,632.72 1560.88,634.01 1561.48,633.53 1561.76,633.50 1562.01,633.61 1562.24,633.85"/>
    <junction id="287944369" type="priority" x="1579.02" y="670.55" incLanes="26004861#0_0 26004868#0_0 -26004868#1_0" intLanes=":287944369_0_0 :287944369_4_0 :287944369_2_0 :287944369_5_0" shape="1582.05,674.32 1583.31,672.77 1582.90,671.98 1582.96,671.46 1583.20,670.87 1583.62,670.19 1584.21,669.44 1579.37,665.25 1578.76,665.73 1578.49,665.75 1578.25,665.64 1578.02,665.39 1577.82,665.00 1575.97,665.76 1576.29,667.30 1576.21,668.06 1575.97,668.82 1575.57,669.57 1575.01,670.33 1579.88,674.48 1580.55,673.95 1580.91,673.87 1581.27,673.90 1581.65,674.05">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="294829881" type="priority" x="1451.51" y="634.76" incLanes="142575688#0_0 142575688#0_1 -28888490#0_0 -142575688#1_0 -142575688#1_1 :294829881_w1_0" intLanes=":294829881_0_0 :294829881_9_0 :294829881_10_0 :294829881_3_0 :294829881_4_0 :294829881_5_0 :294829881_6_0 :294829881_7_0 :294829881_11_0 :294829881_c0_0" shape="1451.56,641.80 1458.51,634.06 1457.85,633.10 1457.77,632.56 1457.85,631.99 1458.10,631.38 1458.51,630.74 1453.39,626.90 1452.55,627.65 1452.11,627.78 1451.65,627.75 1451.16,627.56 1450.67,627.21 1443.92,635.13">
        <request index="0" response="0000000000" foes="1100010000" cont="0"/>
        <request index="1" response="0011000000" foes="1011110000" cont="1"/>
        <request index="2" response="0010001000" foes="1010001000" cont="1"/>
        <request index="3" response="1010000000" foes="1010000100" cont="0"/>
        <request index="4" response="0010000011" foes="0110000011" cont="0"/>
        <request index="5" response="0001000010" foes="0001000010" cont="0"/>
        <request index="6" response="0000000000" foes="0000100010" cont="0"/>
        <request index="7" response="0000000000" foes="1000011110" cont="0"/>
        <request index="8" response="0000010001" foes="0000010001" cont="1"/>
        <request index="9" response="0010000111" foes="0010001111" cont="0"/>
    </junction>
    <junction id="294830185" type="priority" x="1499.98" y="571.18" incLanes="231626696_0 28888490#3_0" intLanes=":294830185_0_0" shape="1501.62,570.61 1500.00,569.44 1496.60,570.28 1501.58,574.30">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3188106061" type="priority" x="1181.02" y="668.20" incLanes="142575692#0_0 142575692#0_1" intLanes=":3188106061_0_0" shape="1189.61,664.59 1188.64,662.84 1187.98,663.09 1187.82,663.05 1187.76,662.89 1187.82,662.61 1187.99,662.22 1183.32,659.92 1181.96,663.16 1181.57,665.41 1182.13,666.68 1183.66,666.97 1186.15,666.27">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3351100946" type="priority" x="1204.08" y="566.26" incLanes="143308546#14_0 143308546#14_1 143308546#14_2 328287315_0" intLanes=":3351100946_0_0 :3351100946_0_1 :3351100946_2_0" shape="1201.48,571.90 1205.42,563.36 1200.15,560.92 1196.20,569.45 1196.83,569.90 1196.93,570.16 1196.89,570.42 1196.70,570.71 1196.38,571.01 1197.61,572.58 1198.93,571.82 1199.57,571.63 1200.21,571.59 1200.85,571.67">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="3352174123" type="dead_end" x="1446.46" y="539.05" incLanes="" intLanes="" shape="1445.82,539.82 1447.10,538.28"/>
    <junction id="3352174125" type="priority" x="1459.63" y="549.99" incLanes="-26843019#3_0 328398944_0 26843019#2_0" intLanes=":3352174125_0_0 :3352174125_4_0 :3352174125_2_0 :3352174125_5_0" shape="1463.65,550.23 1458.80,546.05 1458.13,546.57 1457.77,546.66 1457.40,546.62 1457.03,546.47 1456.64,546.20 1455.36,547.74 1455.89,548.40 1455.98,548.74 1455.95,549.10 1455.80,549.46 1455.53,549.84 1460.37,554.02">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="3352174126" type="right_before_left" x="1454.92" y="555.43" incLanes="-26843019#2_0 26843019#1_0" intLanes=":3352174126_0_0 :3352174126_1_0 :3352174126_2_0 :3352174126_3_0" shape="1457.86,559.24 1459.16,557.72 1458.63,557.05 1458.55,556.70 1458.58,556.35 1458.73,555.98 1459.00,555.61 1454.16,551.42 1450.88,555.22 1455.73,559.40 1456.40,558.87 1456.75,558.79 1457.11,558.82 1457.48,558.97">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="3352174129" type="priority" x="1431.61" y="582.48" incLanes="-26843019#1_0 328398947_0 26843019#0_0" intLanes=":3352174129_0_0 :3352174129_4_0 :3352174129_2_0 :3352174129_5_0" shape="1435.66,582.68 1430.81,578.51 1430.14,579.03 1429.79,579.11 1429.43,579.08 1429.06,578.93 1428.68,578.66 1427.38,580.18 1427.91,580.85 1427.99,581.20 1427.96,581.55 1427.81,581.92 1427.54,582.29 1432.39,586.47">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="38919594" type="priority" x="1265.83" y="769.39" incLanes="142575689_0 142575689_1 -24733698#0_0 -24733698#0_1 -24733697#0_0 :38919594_w1_0" intLanes=":38919594_0_0 :38919594_1_0 :38919594_9_0 :38919594_10_0 :38919594_11_0 :38919594_12_0 :38919594_6_0 :38919594_7_0 :38919594_8_0 :38919594_c0_0" shape="1267.40,778.05 1273.18,771.97 1272.54,771.04 1272.46,770.56 1272.53,770.07 1272.76,769.57 1273.14,769.06 1265.44,762.08 1264.53,762.75 1264.07,762.85 1263.60,762.80 1263.12,762.59 1262.63,762.23 1258.36,766.99 1260.52,769.12 1261.92,770.88 1262.93,772.46 1263.93,774.06 1265.30,775.86">
        <request index="0" response="0000000000" foes="1100010000" cont="0"/>
        <request index="1" response="0000000000" foes="1011110000" cont="0"/>
        <request index="2" response="0010001000" foes="1010001000" cont="1"/>
        <request index="3" response="1000000000" foes="1010000100" cont="1"/>
        <request index="4" response="0000000011" foes="0110000011" cont="1"/>
        <request index="5" response="0001000010" foes="0001000010" cont="1"/>
        <request index="6" response="0000000010" foes="0000100010" cont="0"/>
        <request index="7" response="0000011010" foes="1000011110" cont="0"/>
        <request index="8" response="0000010001" foes="0000010001" cont="0"/>
        <request index="9" response="0010000111" foes="0010001111" cont="0"/>
    </junction>
    <junction id="38919703" type="priority" x="1216.06" y="573.35" incLanes="143308546#12_0 143308546#12_1 143308546#12_2 142575693#5_0 142575693#5_1 :38919703_w0_0" intLanes=":38919703_0_0 :38919703_0_1 :38919703_2_0 :38919703_c0_0" shape="1216.07,580.92 1221.45,573.21 1214.30,568.40 1209.20,576.30 1209.81,577.01 1209.92,577.47 1209.90,578.01 1209.74,578.63 1209.46,579.31 1214.21,581.42 1214.71,580.77 1215.00,580.62 1215.33,580.60 1215.68,580.70">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="0011" foes="1011" cont="0"/>
        <request index="3" response="0100" foes="0100" cont="0"/>
    </junction>
    <junction id="38920751" type="priority" x="1207.65" y="567.92" incLanes="143308546#13_0 143308546#13_1 143308546#13_2 :38920751_w1_0" intLanes=":38920751_0_0 :38920751_0_1 :38920751_c0_0" shape="1205.95,574.20 1211.05,566.30 1210.42,565.68 1210.27,565.31 1210.22,564.91 1210.28,564.46 1210.44,563.97 1208.60,563.18 1208.12,563.88 1207.82,564.06 1207.47,564.13 1207.08,564.08 1206.65,563.93 1202.70,572.46 1203.94,573.03 1204.37,573.25 1204.79,573.48 1205.29,573.78">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="443598344" type="priority" x="1233.58" y="586.03" incLanes="143308546#10_0 143308546#10_1 143308546#10_2" intLanes=":443598344_0_0 :443598344_0_1" shape="1230.02,591.10 1235.61,583.55 1229.56,590.74">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="4931609738" type="priority" x="1349.12" y="611.75" incLanes="-142575691#1_0 -142575691#1_1 81096575_0 142575691#0_0 142575691#0_1 :4931609738_w1_0" intLanes=":4931609738_0_0 :4931609738_4_0 :4931609738_2_0 :4931609738_5_0 :4931609738_c0_0" shape="1354.61,613.30 1346.66,606.60 1345.98,607.13 1345.62,607.21 1345.25,607.18 1344.86,607.03 1344.46,606.76 1343.21,608.32 1343.75,608.97 1343.84,609.31 1343.81,609.66 1343.66,610.02 1343.39,610.39 1351.20,617.26">
        <request index="0" response="00000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="10100" cont="1"/>
        <request index="2" response="00000" foes="10010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="1"/>
        <request index="4" response="00111" foes="00111" cont="0"/>
    </junction>
    <junction id="4934972809" type="priority" x="1519.56" y="593.09" incLanes="503159209_0" intLanes=":4934972809_0_0" shape="1519.56,593.09 1521.63,590.65 1519.56,593.09">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="4934972810" type="right_before_left" x="1497.41" y="574.37" incLanes="-503159209_0 -28888490#3_0 28888490#2_0" intLanes=":4934972810_0_0 :4934972810_1_0 :4934972810_2_0 :4934972810_3_0 :4934972810_4_0 :4934972810_5_0 :4934972810_6_0 :4934972810_7_0 :4934972810_8_0" shape="1500.77,581.40 1504.90,576.51 1504.34,570.87 1499.35,566.86 1490.34,577.63 1495.17,581.83 1496.94,580.46 1497.86,580.23 1498.81,580.32 1499.78,580.70">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="4934972811" type="priority" x="1509.79" y="604.22" incLanes="503159210_0" intLanes=":4934972811_0_0" shape="1509.79,604.22 1511.79,601.72 1509.79,604.22">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="4934972812" type="right_before_left" x="1487.17" y="586.16" incLanes="-503159210_0 -28888490#2_0 28888490#1_0" intLanes=":4934972812_0_0 :4934972812_1_0 :4934972812_2_0 :4934972812_3_0 :4934972812_4_0 :4934972812_5_0 :4934972812_6_0 :4934972812_7_0 :4934972812_8_0" shape="1490.91,593.24 1494.90,588.24 1493.45,586.51 1493.21,585.61 1493.29,584.68 1493.68,583.71 1494.40,582.72 1489.56,578.52 1480.13,589.52 1485.02,593.65 1486.82,592.25 1487.78,592.02 1488.78,592.11 1489.82,592.52">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="4934972813" type="priority" x="1499.70" y="615.74" incLanes="503159211_0" intLanes=":4934972813_0_0" shape="1499.70,615.74 1501.71,613.25 1499.70,615.74">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="4934972814" type="right_before_left" x="1477.39" y="597.71" incLanes="-503159211_0 -28888490#1_0 28888490#0_0" intLanes=":4934972814_0_0 :4934972814_1_0 :4934972814_2_0 :4934972814_3_0 :4934972814_4_0 :4934972814_5_0 :4934972814_6_0 :4934972814_7_0 :4934972814_8_0" shape="1481.05,604.78 1485.07,599.80 1483.62,598.06 1483.38,597.15 1483.44,596.20 1483.83,595.23 1484.53,594.23 1479.65,590.09 1477.54,592.43 1475.86,594.09 1474.46,595.46 1473.20,596.91 1471.92,598.83 1470.48,601.60 1475.68,605.55 1477.06,603.83 1477.90,603.52 1478.85,603.57 1479.90,603.99">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="5059158624" type="priority" x="1610.19" y="733.24" incLanes="518680733_0 -142575704#1_0 -142575704#1_1 142575704#0_0 142575704#0_1 :5059158624_w1_0" intLanes=":5059158624_0_0 :5059158624_4_0 :5059158624_2_0 :5059158624_5_0 :5059158624_c0_0" shape="1614.51,738.47 1615.85,736.99 1615.33,736.30 1615.25,735.94 1615.28,735.58 1615.44,735.22 1615.71,734.85 1607.91,727.97 1604.60,731.72 1612.40,738.60 1613.07,738.08 1613.42,738.00 1613.78,738.04 1614.14,738.20">
        <request index="0" response="00000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="10100" cont="1"/>
        <request index="2" response="00000" foes="10010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="1"/>
        <request index="4" response="00111" foes="00111" cont="0"/>
    </junction>
    <junction id="5383669304" type="priority" x="1226.67" y="700.75" incLanes="558307101_0" intLanes=":5383669304_0_0" shape="1226.67,700.75 1224.60,703.19 1226.67,700.75">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5383669308" type="priority" x="1292.11" y="719.58" incLanes="558307102#1_0" intLanes=":5383669308_0_0" shape="1292.11,719.58 1294.34,717.29 1292.11,719.58">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5383669309" type="right_before_left" x="1283.30" y="711.01" incLanes="-558307102#1_0 558307102#0_0 -558307101_0" intLanes=":5383669309_0_0 :5383669309_1_0 :5383669309_2_0 :5383669309_3_0 :5383669309_4_0 :5383669309_5_0 :5383669309_6_0 :5383669309_7_0 :5383669309_8_0" shape="1286.11,718.21 1290.57,713.62 1288.31,710.98 1287.52,709.67 1286.95,708.36 1286.61,707.06 1286.50,705.75 1280.10,705.75 1279.65,708.37 1279.08,709.68 1278.29,711.00 1277.28,712.32 1276.04,713.65 1280.52,718.22 1282.38,717.00 1283.31,716.85 1284.24,717.00 1285.18,717.45">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="5546254974" type="dead_end" x="1331.79" y="687.14" incLanes="" intLanes="" shape="1332.76,686.88 1330.82,687.40"/>
    <junction id="5546254978" type="dead_end" x="1325.76" y="663.32" incLanes="579026183_0" intLanes="" shape="1324.79,663.54 1326.73,663.10"/>
    <junction id="5579116832" type="dead_end" x="1500.67" y="620.55" incLanes="583563975_0" intLanes="" shape="1499.75,620.94 1501.59,620.16"/>
    <junction id="5579116833" type="dead_end" x="1618.49" y="608.96" incLanes="" intLanes="" shape="1618.19,609.91 1618.79,608.01"/>
    <junction id="5579116840" type="dead_end" x="1706.25" y="621.89" incLanes="583563976_0" intLanes="" shape="1706.42,620.90 1706.08,622.88"/>
    <junction id="5750123851" type="priority" x="1511.94" y="649.56" incLanes="142575674#1_0 142575674#1_1 -142575674#2_0 -142575674#2_1 :5750123851_w1_0" intLanes=":5750123851_0_0 :5750123851_4_0 :5750123851_2_0 :5750123851_5_0 :5750123851_c0_0" shape="1519.74,648.54 1511.91,641.69 1511.35,642.12 1511.10,642.13 1510.87,642.02 1510.65,641.77 1510.46,641.40 1508.54,641.99 1508.97,643.47 1509.00,644.13 1508.92,644.72 1508.71,645.25 1508.39,645.72 1516.21,652.57">
        <request index="0" response="00000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="10100" cont="1"/>
        <request index="2" response="00000" foes="10010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="1"/>
        <request index="4" response="00111" foes="00111" cont="0"/>
    </junction>
    <junction id="6049706186" type="dead_end" x="1556.09" y="867.85" incLanes="653450472#1_0" intLanes="" shape="1555.37,867.16 1556.81,868.54"/>
    <junction id="6124025681" type="dead_end" x="1554.10" y="869.91" incLanes="55939169_0 653450472#0_0" intLanes="" shape="1555.22,872.37 1556.60,870.92 1556.11,870.23 1556.05,869.87 1556.10,869.52 1556.27,869.16 1556.56,868.80 1555.12,867.41 1554.42,867.90 1554.06,867.97 1553.70,867.92 1553.34,867.76 1552.97,867.48 1551.58,868.91 1552.08,869.60 1552.15,869.95 1552.10,870.30 1551.93,870.66 1551.65,871.02 1553.09,872.40 1553.79,871.92 1554.14,871.85 1554.50,871.91 1554.85,872.08"/>
    <junction id="6124025683" type="dead_end" x="1544.91" y="891.51" incLanes="" intLanes="" shape="1545.64,892.19 1544.18,890.83"/>
    <junction id="6124026725" type="dead_end" x="1552.02" y="872.07" incLanes="" intLanes="" shape="1552.74,872.76 1551.30,871.38"/>
    <junction id="664166133" type="priority" x="1213.72" y="812.15" incLanes="-143308600#0_0" intLanes=":664166133_0_0" shape="1213.72,812.15 1215.82,809.73 1213.72,812.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="664166177" type="dead_end" x="1300.55" y="867.46" incLanes="" intLanes="" shape="1299.73,868.04 1301.37,866.88"/>
    <junction id="671564318" type="priority" x="1211.58" y="558.80" incLanes="143308542#3_0 143308542#3_1 143308542#3_2 128643753#0_0 :671564318_w1_0" intLanes=":671564318_0_0 :671564318_0_1 :671564318_c0_0" shape="1215.66,564.38 1219.81,555.95 1219.20,555.49 1219.11,555.24 1219.17,554.99 1219.37,554.72 1219.71,554.44 1218.57,552.80 1216.91,553.33 1215.83,553.31 1214.60,553.10 1213.20,552.70 1211.65,552.11 1208.01,560.77 1208.71,561.25 1208.89,561.56 1208.96,561.92 1208.93,562.33 1208.78,562.78 1210.61,563.57 1211.44,563.05 1212.17,563.08 1213.12,563.32 1214.28,563.75">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="671564342" type="dead_end" x="1230.15" y="540.33" incLanes="128643753#1_0" intLanes="" shape="1229.35,539.73 1230.95,540.93"/>
    <junction id="671564357" type="priority" x="1353.21" y="672.34" incLanes="143308546#5_0 143308546#5_1 143308546#5_2 24733698#1_0 24733698#1_1 :671564357_w0_0" intLanes=":671564357_5_0 :671564357_1_0 :671564357_1_1 :671564357_3_0 :671564357_4_0 :671564357_c0_0" shape="1354.84,680.57 1359.71,672.53 1348.49,665.47 1343.38,673.36 1343.97,673.94 1344.08,674.26 1344.06,674.59 1343.91,674.93 1343.65,675.30 1351.44,682.19 1352.76,680.95 1353.35,680.59 1353.89,680.41 1354.39,680.40">
        <request index="0" response="100000" foes="110000" cont="1"/>
        <request index="1" response="000000" foes="001000" cont="0"/>
        <request index="2" response="000000" foes="001000" cont="0"/>
        <request index="3" response="000110" foes="100110" cont="0"/>
        <request index="4" response="000001" foes="100001" cont="0"/>
        <request index="5" response="011000" foes="011001" cont="0"/>
    </junction>
    <junction id="671564363" type="priority" x="1532.95" y="802.97" incLanes="670062907#4_0 670062907#4_1 670062907#4_2 143308493#3_0 143308493#3_1 :671564363_w0_0" intLanes=":671564363_5_0 :671564363_1_0 :671564363_1_1 :671564363_3_0 :671564363_4_0 :671564363_c0_0" shape="1533.41,812.10 1539.99,805.38 1530.72,796.06 1523.96,802.59 1524.41,803.32 1524.45,803.70 1524.37,804.08 1524.17,804.47 1523.84,804.86 1531.29,812.12 1531.99,811.64 1532.34,811.58 1532.70,811.63 1533.05,811.81">
        <request index="0" response="100000" foes="110000" cont="1"/>
        <request index="1" response="000000" foes="001000" cont="0"/>
        <request index="2" response="000000" foes="001000" cont="0"/>
        <request index="3" response="000110" foes="100110" cont="0"/>
        <request index="4" response="000001" foes="100001" cont="0"/>
        <request index="5" response="011000" foes="011001" cont="0"/>
    </junction>
    <junction id="671564384" type="priority" x="1457.33" y="883.48" incLanes="-143308493#2_0 -143308493#2_1 -25728863#0_0" intLanes=":671564384_0_0 :671564384_1_0 :671564384_2_0 :671564384_3_0" shape="1464.66,883.20 1457.02,876.15 1456.11,876.81 1455.64,876.91 1455.17,876.85 1454.69,876.63 1454.21,876.26 1449.88,880.98 1452.82,883.36 1455.57,884.94 1458.13,885.72 1460.50,885.69 1462.68,884.85">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="702256915" type="dead_end" x="1559.78" y="875.40" incLanes="55939165#2_0 55939162#1_0 55939167#2_0" intLanes="" shape="1560.95,877.87 1562.32,876.41 1561.83,875.72 1561.76,875.38 1561.82,875.03 1562.00,874.68 1562.29,874.33 1560.89,872.91 1560.15,873.40 1559.78,873.47 1559.42,873.42 1559.06,873.25 1558.70,872.96 1557.31,874.40 1557.79,875.10 1557.85,875.46 1557.80,875.82 1557.63,876.19 1557.34,876.57 1558.81,877.92 1559.50,877.43 1559.85,877.36 1560.21,877.41 1560.58,877.58"/>
    <junction id="702256918" type="dead_end" x="1575.49" y="890.17" incLanes="55939165#3_0" intLanes="" shape="1576.93,890.05 1575.42,888.73 1574.05,890.19 1575.04,890.80 1575.52,890.86 1576.00,890.76 1576.47,890.48"/>
    <junction id="702256920" type="priority" x="1596.85" y="865.68" incLanes="670062907#1_0 670062907#1_1 670062907#1_2 55939165#0_0 :702256920_w1_0" intLanes=":702256920_0_0 :702256920_0_1 :702256920_c0_0" shape="1594.48,872.19 1601.29,865.71 1599.48,864.63 1598.66,864.54 1597.83,864.44 1596.95,864.14 1595.98,863.41 1590.96,868.63 1591.44,869.35 1591.50,869.72 1591.44,870.11 1591.26,870.51 1590.95,870.92 1592.46,872.24 1593.12,871.73 1593.46,871.66 1593.80,871.71 1594.14,871.89">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="702256921" type="priority" x="1583.35" y="852.25" incLanes="670062907#2_0 670062907#2_1 670062907#2_2 55939165#1_0 :702256921_w1_0" intLanes=":702256921_0_0 :702256921_0_1 :702256921_c0_0" shape="1580.67,858.39 1585.78,853.25 1584.80,851.48 1584.74,850.67 1584.67,849.87 1584.39,849.03 1583.68,848.11 1577.13,854.85 1577.61,855.55 1577.67,855.90 1577.61,856.25 1577.44,856.60 1577.14,856.95 1578.54,858.38 1579.26,857.90 1579.62,857.84 1579.97,857.91 1580.32,858.09">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="702256926" type="priority" x="1508.83" y="827.71" incLanes="-143308493#3_0 -143308493#3_1 143308493#2_0 143308493#2_1 :702256926_w1_0" intLanes=":702256926_0_0 :702256926_4_0 :702256926_2_0 :702256926_5_0 :702256926_c0_0" shape="1513.02,833.05 1514.40,831.60 1513.91,830.91 1513.84,830.56 1513.89,830.21 1514.06,829.85 1514.35,829.49 1506.91,822.23 1503.27,826.07 1510.91,833.12 1511.60,832.62 1511.95,832.55 1512.30,832.60 1512.66,832.77">
        <request index="0" response="00000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="10100" cont="1"/>
        <request index="2" response="00000" foes="10010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="1"/>
        <request index="4" response="00111" foes="00111" cont="0"/>
    </junction>
    <junction id="945141509" type="priority" x="1311.94" y="643.36" incLanes="143308546#6_0 143308546#6_1 143308546#6_2 328287366_0 :945141509_w1_0" intLanes=":945141509_0_0 :945141509_0_1 :945141509_2_0 :945141509_c0_0" shape="1310.40,649.93 1316.01,642.39 1315.45,641.77 1315.35,641.43 1315.37,641.09 1315.51,640.73 1315.77,640.35 1314.24,639.06 1313.50,639.64 1313.10,639.74 1312.68,639.71 1312.25,639.56 1311.79,639.28 1306.21,646.84 1306.78,647.47 1306.89,647.81 1306.89,648.17 1306.76,648.54 1306.52,648.93 1308.12,650.13 1308.78,649.57 1309.15,649.47 1309.54,649.50 1309.96,649.66">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="945141561" type="priority" x="1323.07" y="630.15" incLanes="143308542#6_0 143308542#6_1 143308542#6_2 81096580#2_0 :945141561_w1_0" intLanes=":945141561_0_0 :945141561_0_1 :945141561_c0_0" shape="1323.04,634.06 1328.49,626.39 1324.62,623.56 1319.00,631.10 1319.57,631.72 1319.68,632.05 1319.67,632.39 1319.53,632.74 1319.24,633.15 1320.77,634.44 1321.51,633.82 1321.88,633.71 1322.25,633.71 1322.64,633.83">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="945141619" type="dead_end" x="1378.63" y="741.67" incLanes="81096599_0" intLanes="" shape="1379.36,742.35 1377.90,740.99"/>
    <junction id="945141676" type="dead_end" x="1339.93" y="604.41" incLanes="81096584_0" intLanes="" shape="1339.42,605.28 1340.66,603.72 1340.43,603.53 1339.21,605.11"/>
    <junction id="945141768" type="traffic_light" x="1261.34" y="606.35" incLanes="143308546#7_0 143308546#7_1 143308546#7_2 312889498_0 :945141768_w1_0" intLanes=":945141768_0_0 :945141768_0_1 :945141768_2_0 :945141768_c0_0" shape="1259.87,612.92 1265.32,605.26 1264.75,604.65 1264.64,604.31 1264.64,603.96 1264.77,603.59 1265.02,603.20 1263.43,601.99 1262.66,602.50 1262.18,602.52 1261.63,602.39 1261.01,602.09 1260.32,601.65 1254.78,609.24 1255.33,609.85 1255.42,610.16 1255.38,610.49 1255.21,610.82 1254.91,611.17 1256.30,612.61 1257.29,612.07 1257.86,612.04 1258.48,612.18 1259.15,612.47">
        <request index="0" response="1000" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="945141826" type="dead_end" x="1335.82" y="601.25" incLanes="" intLanes="" shape="1335.21,602.04 1336.43,600.46"/>
    <junction id="945142160" type="dead_end" x="1616.10" y="875.92" incLanes="81096606#0_0" intLanes="" shape="1616.80,876.63 1615.47,875.14 1615.40,875.21 1615.36,875.25"/>
    <junction id="945142211" type="traffic_light" x="1271.84" y="592.63" incLanes="143308542#4_0 143308542#4_1 143308542#4_2 81096589#0_0 :945142211_w1_0" intLanes=":945142211_0_0 :945142211_0_1 :945142211_c0_0" shape="1272.58,597.08 1278.02,589.41 1277.45,588.80 1277.35,588.48 1277.37,588.14 1277.52,587.79 1277.79,587.42 1276.29,586.09 1275.40,586.65 1274.87,586.70 1274.27,586.60 1273.62,586.34 1272.90,585.94 1267.79,593.82 1268.39,594.41 1268.51,594.73 1268.50,595.08 1268.38,595.44 1268.13,595.83 1269.72,597.04 1270.48,596.47 1270.93,596.41 1271.43,596.49 1271.98,596.71">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="000" foes="011" cont="0"/>
    </junction>
    <junction id="945142252" type="priority" x="1410.26" y="706.84" incLanes="143308546#3_0 143308546#3_1 143308546#3_2" intLanes=":945142252_0_0 :945142252_0_1" shape="1408.22,712.85 1413.05,704.78 1408.77,702.21 1403.90,710.25 1404.50,710.80 1404.62,711.11 1404.60,711.44 1404.46,711.78 1404.19,712.14 1405.68,713.48 1406.52,712.78 1406.94,712.62 1407.36,712.57 1407.79,712.65">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410" type="priority" x="1433.78" y="508.35" incLanes="142575691#2_0 142575691#2_1 :cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_w0_0" intLanes=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_0_0 :cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_c0_0" shape="1435.88,510.16 1431.94,506.77 1435.88,510.16">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="cluster_1560223947_2399724246" type="priority" x="1510.65" y="559.91" incLanes="142575656#12_0 142575656#12_1 -143308505#0_0 -143308505#0_1 -142575656#14_0 -142575656#14_1 :cluster_1560223947_2399724246_w1_0 :cluster_1560223947_2399724246_w2_0 :cluster_1560223947_2399724246_w0_0" intLanes=":cluster_1560223947_2399724246_0_0 :cluster_1560223947_2399724246_9_0 :cluster_1560223947_2399724246_10_0 :cluster_1560223947_2399724246_3_0 :cluster_1560223947_2399724246_4_0 :cluster_1560223947_2399724246_5_0 :cluster_1560223947_2399724246_11_0 :cluster_1560223947_2399724246_7_0 :cluster_1560223947_2399724246_12_0 :cluster_1560223947_2399724246_c0_0 :cluster_1560223947_2399724246_c1_0 :cluster_1560223947_2399724246_c2_0" shape="1514.48,569.92 1521.16,561.95 1520.45,561.07 1520.33,560.60 1520.37,560.13 1520.57,559.64 1520.92,559.14 1513.01,552.39 1512.10,553.12 1511.63,553.24 1511.15,553.21 1510.66,553.01 1510.15,552.66 1503.41,560.58 1504.32,561.59 1504.54,562.09 1504.60,562.57 1504.50,563.04 1504.25,563.51 1505.88,564.67 1507.22,564.71 1508.47,565.37 1510.09,566.46 1512.10,567.98">
        <request index="0"  response="000000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="1"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="1"/>
        <request index="3"  response="001010000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100010000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="010000000000" foes="110000100010" cont="1"/>
        <request index="7"  response="000000000000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="1"/>
        <request index="9"  response="000010000111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111000001" foes="000111010001" cont="0"/>
    </junction>
    <junction id="cluster_1560224191_1560224195_2697454310_443598395" type="traffic_light" x="1168.14" y="683.15" incLanes="71028777#2_0 71028777#2_1 :cluster_1560224191_1560224195_2697454310_443598395_w0_0" intLanes=":cluster_1560224191_1560224195_2697454310_443598395_0_0 :cluster_1560224191_1560224195_2697454310_443598395_c0_0" shape="1168.14,683.20 1168.26,688.39 1168.14,683.20">
        <request index="0" response="10" foes="10" cont="0"/>
        <request index="1" response="00" foes="01" cont="0"/>
    </junction>
    <junction id="cluster_1560224635_270506136" type="priority" x="1303.46" y="878.77" incLanes="52081075#4_0 52081075#4_1 92914084_0" intLanes=":cluster_1560224635_270506136_0_0" shape="1311.13,880.54 1312.33,878.95 1311.82,878.28 1311.78,877.91 1311.87,877.51 1312.11,877.08 1312.49,876.62 1304.97,869.44 1304.30,869.91 1303.97,869.95 1303.66,869.86 1303.36,869.65 1303.07,869.30 1301.43,870.45 1303.16,872.89 1304.49,874.67 1305.70,876.06 1307.03,877.32 1308.75,878.72">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="cluster_1704693650_1866350919_38920778_671564358" type="traffic_light" x="1450.87" y="720.69" incLanes="670062907#6_0 670062907#6_1 670062907#6_2 142575674#3_0 142575674#3_1 143308542#8_0 143308542#8_1 143308542#8_2 -52081075#2_0 -52081075#2_1 :cluster_1704693650_1866350919_38920778_671564358_w4_0 :cluster_1704693650_1866350919_38920778_671564358_w1_0 :cluster_1704693650_1866350919_38920778_671564358_w2_0 :cluster_1704693650_1866350919_38920778_671564358_w5_0 :cluster_1704693650_1866350919_38920778_671564358_w3_0 :cluster_1704693650_1866350919_38920778_671564358_w0_0" intLanes=":cluster_1704693650_1866350919_38920778_671564358_18_0 :cluster_1704693650_1866350919_38920778_671564358_1_0 :cluster_1704693650_1866350919_38920778_671564358_1_1 :cluster_1704693650_1866350919_38920778_671564358_19_0 :cluster_1704693650_1866350919_38920778_671564358_20_0 :cluster_1704693650_1866350919_38920778_671564358_21_0 :cluster_1704693650_1866350919_38920778_671564358_6_0 :cluster_1704693650_1866350919_38920778_671564358_22_0 :cluster_1704693650_1866350919_38920778_671564358_23_0 :cluster_1704693650_1866350919_38920778_671564358_24_0 :cluster_1704693650_1866350919_38920778_671564358_10_0 :cluster_1704693650_1866350919_38920778_671564358_10_1 :cluster_1704693650_1866350919_38920778_671564358_25_0 :cluster_1704693650_1866350919_38920778_671564358_26_0 :cluster_1704693650_1866350919_38920778_671564358_27_0 :cluster_1704693650_1866350919_38920778_671564358_15_0 :cluster_1704693650_1866350919_38920778_671564358_28_0 :cluster_1704693650_1866350919_38920778_671564358_29_0 :cluster_1704693650_1866350919_38920778_671564358_c0_0 :cluster_1704693650_1866350919_38920778_671564358_c1_0 :cluster_1704693650_1866350919_38920778_671564358_c2_0 :cluster_1704693650_1866350919_38920778_671564358_c3_0 :cluster_1704693650_1866350919_38920778_671564358_c4_0 :cluster_1704693650_1866350919_38920778_671564358_c5_0" shape="1451.28,738.78 1466.37,713.02 1465.75,712.47 1465.64,712.17 1465.64,711.84 1465.78,711.49 1466.04,711.12 1458.10,704.41 1456.18,705.47 1454.90,705.50 1453.39,705.20 1451.67,704.57 1449.73,703.60 1434.69,728.71 1435.29,729.26 1435.40,729.57 1435.38,729.89 1435.24,730.23 1434.97,730.59 1442.65,737.60 1444.67,736.56 1446.00,736.58 1447.55,736.96 1449.31,737.69">
        <request index="0"  response="100001000000000000000000" foes="100001100001000001000000" cont="1"/>
        <request index="1"  response="010001010100000000000000" foes="010001011111000011000000" cont="0"/>
        <request index="2"  response="010001010000000010000000" foes="010001011111000011000000" cont="0"/>
        <request index="3"  response="000101010000111010000000" foes="000101011000111111000000" cont="1"/>
        <request index="4"  response="000011010000110000000000" foes="000011010000110000000000" cont="1"/>
        <request index="5"  response="000110000000110000000000" foes="000110000000110000000000" cont="1"/>
        <request index="6"  response="100100000001110000001111" foes="100100110001110000001111" cont="0"/>
        <request index="7"  response="010100001001110000001110" foes="010100001011110000001110" cont="1"/>
        <request index="8"  response="000100001000001000001000" foes="000100001000001000001000" cont="1"/>
        <request index="9"  response="001100000000000000000000" foes="001100001000000100001000" cont="1"/>
        <request index="10" response="001010000000000010100000" foes="001010011000000011111000" cont="0"/>
        <request index="11" response="001010010000000010000000" foes="001010011000000011111000" cont="0"/>
        <request index="12" response="101000010000000010000111" foes="101000111000000011000111" cont="1"/>
        <request index="13" response="011000000000000010000110" foes="011000000000000010000110" cont="1"/>
        <request index="14" response="110000000000000000000110" foes="110000000000000000000110" cont="1"/>
        <request index="15" response="100100000001111000001110" foes="100100000001111110001110" cont="0"/>
        <request index="16" response="100010000001110001001110" foes="100010000001110001011110" cont="1"/>
        <request index="17" response="100000000001000001000001" foes="100000000001000001000001" cont="1"/>
        <request index="18" response="000000000000000000000000" foes="000000000000000000011111" cont="0"/>
        <request index="19" response="000000000000000000000000" foes="000000010000110000110000" cont="0"/>
        <request index="20" response="000000000000000000000000" foes="000000001000001111101000" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000000000011111000000000" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000000110000010000110" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000000111101000001000001" cont="0"/>
    </junction>
    <junction id="cluster_2697454309_945141621" type="dead_end" x="1317.98" y="636.19" incLanes="81096580#0_0" intLanes="" shape="1319.81,635.57 1318.29,634.27 1316.16,636.80 1317.68,638.10"/>
    <junction id="cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201" type="traffic_light" x="1626.56" y="881.77" incLanes="143308542#16_0 143308542#16_1 143308542#16_2 81096606#4_0 81096606#2_0 :cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w1_0 :cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w0_0" intLanes=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_0_0 :cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_c0_0 :cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_c1_0" shape="1618.55,874.87 1617.09,873.51 1614.68,875.86 1613.73,876.57 1612.95,876.98 1612.35,877.08 1611.92,876.87 1605.11,883.36 1617.88,875.45 1616.41,874.10 1614.28,876.21 1615.61,877.70 1628.14,859.97 1621.52,866.64 1622.00,867.35 1622.07,867.71 1622.02,868.08 1621.86,868.44 1621.58,868.81 1623.06,870.15">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="cluster_3351106797_5383669310" type="priority" x="1281.06" y="680.53" incLanes="71028777#0_0 71028777#0_1 -71028777#2_0 -71028777#2_1 -558307102#0_0 :cluster_3351106797_5383669310_w1_0" intLanes=":cluster_3351106797_5383669310_0_0 :cluster_3351106797_5383669310_1_0 :cluster_3351106797_5383669310_12_0 :cluster_3351106797_5383669310_13_0 :cluster_3351106797_5383669310_4_0 :cluster_3351106797_5383669310_5_0 :cluster_3351106797_5383669310_14_0 :cluster_3351106797_5383669310_15_0 :cluster_3351106797_5383669310_8_0 :cluster_3351106797_5383669310_9_0 :cluster_3351106797_5383669310_10_0 :cluster_3351106797_5383669310_11_0 :cluster_3351106797_5383669310_c0_0" shape="1288.53,685.56 1288.28,675.16 1287.41,675.08 1287.22,674.95 1287.19,674.76 1287.33,674.52 1287.63,674.22 1286.32,672.71 1283.63,674.67 1282.50,675.11 1281.29,675.31 1279.81,675.37 1277.88,675.41 1278.13,685.81 1279.23,686.00 1279.62,686.27 1279.89,686.65 1280.06,687.15 1280.11,687.76 1286.50,687.82 1286.74,686.59 1287.02,686.15 1287.41,685.83 1287.92,685.63">
        <request index="0"  response="0000000000000" foes="1100001000000" cont="0"/>
        <request index="1"  response="0000000000000" foes="1011111000000" cont="0"/>
        <request index="2"  response="0000000110000" foes="1011000110000" cont="1"/>
        <request index="3"  response="0010000100000" foes="1010000100000" cont="1"/>
        <request index="4"  response="0000000000000" foes="0001000000100" cont="0"/>
        <request index="5"  response="0000000000000" foes="1011000001100" cont="0"/>
        <request index="6"  response="0000000000011" foes="0111000000011" cont="1"/>
        <request index="7"  response="0000100000010" foes="0000100000010" cont="1"/>
        <request index="8"  response="0000000000010" foes="0000010000010" cont="0"/>
        <request index="9"  response="0000001110110" foes="0000001110110" cont="0"/>
        <request index="10" response="1000001100110" foes="1000001101110" cont="0"/>
        <request index="11" response="0000001000001" foes="0000001000001" cont="0"/>
        <request index="12" response="0000000101111" foes="0010000101111" cont="0"/>
    </junction>
    <junction id="cluster_56231598_56242441_945141732_945141877" type="priority" x="1159.45" y="543.31" incLanes="143308546#15_0 143308546#15_1 143308546#15_2 :cluster_56231598_56242441_945141732_945141877_w0_0 :cluster_56231598_56242441_945141732_945141877_w1_0" intLanes=":cluster_56231598_56242441_945141732_945141877_0_0 :cluster_56231598_56242441_945141732_945141877_c0_0 :cluster_56231598_56242441_945141732_945141877_c1_0" shape="1160.12,541.60 1163.55,532.84 1155.62,553.32 1158.98,544.54">
        <request index="0" response="000" foes="110" cont="0"/>
        <request index="1" response="001" foes="001" cont="0"/>
        <request index="2" response="001" foes="001" cont="0"/>
    </junction>

    <junction id=":1421174996_4_0" type="internal" x="1204.18" y="804.93" incLanes=":1421174996_1_0 -143308600#1_0" intLanes=":1421174996_2_0"/>
    <junction id=":1421174996_5_0" type="internal" x="1203.26" y="802.02" incLanes=":1421174996_3_0 143308600#0_0" intLanes=":1421174996_0_0"/>
    <junction id=":1560223979_16_0" type="internal" x="1384.82" y="574.38" incLanes=":1560223979_4_0" intLanes=":1560223979_3_0 :1560223979_9_0 :1560223979_14_0 :1560223979_c0_0 :1560223979_c1_0"/>
    <junction id=":1560223979_17_0" type="internal" x="1383.37" y="572.64" incLanes=":1560223979_6_0 142575691#1_1" intLanes=":1560223979_1_0 :1560223979_2_0 :1560223979_9_0 :1560223979_10_0 :1560223979_11_0 :1560223979_12_0 :1560223979_13_0 :1560223979_c1_0 :1560223979_c2_0"/>
    <junction id=":1560223979_18_0" type="internal" x="1385.04" y="570.42" incLanes=":1560223979_7_0 -142575688#4_1 142575688#3_1 142575691#1_1" intLanes=":1560223979_2_0 :1560223979_8_0 :1560223979_13_0 :1560223979_c1_0 :1560223979_c1_0"/>
    <junction id=":1560223979_19_0" type="internal" x="1376.17" y="574.49" incLanes=":1560223979_12_0" intLanes=":1560223979_1_0 :1560223979_6_0 :1560223979_11_0 :1560223979_c2_0 :1560223979_c3_0"/>
    <junction id=":1560223979_20_0" type="internal" x="1377.72" y="576.31" incLanes=":1560223979_14_0 -142575691#2_1" intLanes=":1560223979_1_0 :1560223979_2_0 :1560223979_3_0 :1560223979_4_0 :1560223979_5_0 :1560223979_9_0 :1560223979_10_0 :1560223979_c0_0 :1560223979_c3_0"/>
    <junction id=":1560223979_21_0" type="internal" x="1376.00" y="578.57" incLanes=":1560223979_15_0 -142575688#4_1 -142575691#2_1 142575688#3_1" intLanes=":1560223979_0_0 :1560223979_5_0 :1560223979_10_0 :1560223979_c3_0 :1560223979_c3_0"/>
    <junction id=":1560224004_3_0" type="internal" x="1230.95" y="591.26" incLanes=":1560224004_0_0" intLanes=":1560224004_c0_0"/>
    <junction id=":1560224022_9_0" type="internal" x="1556.09" y="603.48" incLanes=":1560224022_0_0" intLanes=":1560224022_4_0 :1560224022_8_0 :1560224022_c0_0 :1560224022_c2_0"/>
    <junction id=":1560224022_10_0" type="internal" x="1560.02" y="603.72" incLanes=":1560224022_2_0 -142575656#11_1 -142575674#0_1" intLanes=":1560224022_3_0 :1560224022_7_0 :1560224022_c0_0 :1560224022_c0_0"/>
    <junction id=":1560224022_11_0" type="internal" x="1554.30" y="596.33" incLanes=":1560224022_4_0 142575656#10_1" intLanes=":1560224022_0_0 :1560224022_1_0 :1560224022_7_0 :1560224022_8_0 :1560224022_c1_0 :1560224022_c2_0"/>
    <junction id=":1560224022_12_0" type="internal" x="1552.10" y="594.61" incLanes=":1560224022_5_0 -142575674#0_1 142575656#10_1" intLanes=":1560224022_1_0 :1560224022_6_0 :1560224022_c1_0 :1560224022_c1_0"/>
    <junction id=":1560224026_9_0" type="internal" x="1415.06" y="604.99" incLanes=":1560224026_1_0 -142575688#2_1" intLanes=":1560224026_4_0 :1560224026_5_0 :1560224026_6_0 :1560224026_7_0 :1560224026_c0_0"/>
    <junction id=":1560224026_10_0" type="internal" x="1416.60" y="606.06" incLanes=":1560224026_2_0 -142575688#2_1 -26843019#0_0" intLanes=":1560224026_3_0 :1560224026_7_0 :1560224026_c0_0 :1560224026_c0_0"/>
    <junction id=":1560224026_11_0" type="internal" x="1411.55" y="599.68" incLanes=":1560224026_8_0 -26843019#0_0 142575688#1_1" intLanes=":1560224026_0_0 :1560224026_4_0"/>
    <junction id=":1560224076_5_0" type="internal" x="1330.23" y="629.88" incLanes=":1560224076_2_0" intLanes=":1560224076_1_0 :1560224076_c0_0"/>
    <junction id=":1560224186_16_0" type="internal" x="1495.49" y="669.86" incLanes=":1560224186_6_0 -142575674#5_1" intLanes=":1560224186_1_0 :1560224186_2_0 :1560224186_9_0 :1560224186_10_0 :1560224186_11_0 :1560224186_12_0 :1560224186_13_0 :1560224186_c0_0 :1560224186_c1_0"/>
    <junction id=":1560224186_17_0" type="internal" x="1497.17" y="667.65" incLanes=":1560224186_7_0 -142575674#5_1 -142575688#0_1 26004868#2_0" intLanes=":1560224186_2_0 :1560224186_8_0 :1560224186_13_0 :1560224186_c0_0 :1560224186_c0_0"/>
    <junction id=":1560224186_18_0" type="internal" x="1488.28" y="671.57" incLanes=":1560224186_12_0" intLanes=":1560224186_1_0 :1560224186_6_0 :1560224186_11_0 :1560224186_c1_0 :1560224186_c2_0"/>
    <junction id=":1560224186_19_0" type="internal" x="1489.64" y="673.84" incLanes=":1560224186_14_0 142575674#2_1" intLanes=":1560224186_1_0 :1560224186_2_0 :1560224186_3_0 :1560224186_4_0 :1560224186_5_0 :1560224186_9_0 :1560224186_10_0 :1560224186_c2_0"/>
    <junction id=":1560224186_20_0" type="internal" x="1488.19" y="675.64" incLanes=":1560224186_15_0 -142575688#0_1 142575674#2_1 26004868#2_0" intLanes=":1560224186_0_0 :1560224186_5_0 :1560224186_10_0 :1560224186_c2_0 :1560224186_c2_0"/>
    <junction id=":1560224207_4_0" type="internal" x="1652.43" y="678.97" incLanes=":1560224207_1_0 142575704#1_1" intLanes=":1560224207_2_0 :1560224207_c0_0 :1560224207_c0_0"/>
    <junction id=":1560224207_5_0" type="internal" x="1651.66" y="684.90" incLanes=":1560224207_3_0 -142575656#7_1" intLanes=":1560224207_0_0 :1560224207_c1_0 :1560224207_c1_0"/>
    <junction id=":1560224383_5_0" type="internal" x="1555.64" y="791.48" incLanes=":1560224383_2_0" intLanes=":1560224383_1_0 :1560224383_c0_0"/>
    <junction id=":1560224389_9_0" type="internal" x="1375.96" y="802.59" incLanes=":1560224389_5_0 -52081075#3_1 25728863#1_0" intLanes=":1560224389_1_0 :1560224389_6_0 :1560224389_c0_0 :1560224389_c0_0"/>
    <junction id=":1560224389_10_0" type="internal" x="1370.45" y="805.86" incLanes=":1560224389_7_0 52081075#0_1" intLanes=":1560224389_1_0 :1560224389_2_0 :1560224389_3_0 :1560224389_4_0"/>
    <junction id=":1560224389_11_0" type="internal" x="1369.24" y="807.39" incLanes=":1560224389_8_0 25728863#1_0 52081075#0_1" intLanes=":1560224389_0_0 :1560224389_4_0"/>
    <junction id=":1560224485_9_0" type="internal" x="1342.72" y="838.70" incLanes=":1560224485_1_0 -52081075#4_1" intLanes=":1560224485_4_0 :1560224485_5_0 :1560224485_6_0 :1560224485_7_0 :1560224485_c0_0 :1560224485_c1_0"/>
    <junction id=":1560224485_10_0" type="internal" x="1343.94" y="837.16" incLanes=":1560224485_2_0 -142575689_0 -52081075#4_1" intLanes=":1560224485_3_0 :1560224485_7_0 :1560224485_c0_0 :1560224485_c0_0"/>
    <junction id=":1560224485_11_0" type="internal" x="1336.21" y="839.37" incLanes=":1560224485_6_0" intLanes=":1560224485_1_0 :1560224485_5_0 :1560224485_c1_0 :1560224485_c2_0"/>
    <junction id=":1560224485_12_0" type="internal" x="1335.86" y="843.41" incLanes=":1560224485_8_0 -142575689_0 52081075#3_1" intLanes=":1560224485_0_0 :1560224485_4_0 :1560224485_c2_0 :1560224485_c2_0"/>
    <junction id=":1560224502_4_0" type="internal" x="1428.02" y="859.38" incLanes=":1560224502_1_0 -25728863#1_0" intLanes=":1560224502_2_0"/>
    <junction id=":1560224502_5_0" type="internal" x="1426.07" y="855.33" incLanes=":1560224502_3_0 25728863#0_0" intLanes=":1560224502_0_0"/>
    <junction id=":1560592828_9_0" type="internal" x="1334.80" y="694.60" incLanes=":1560592828_1_0 24733698#0_1" intLanes=":1560592828_4_0 :1560592828_5_0 :1560592828_6_0 :1560592828_7_0 :1560592828_c0_0 :1560592828_c1_0"/>
    <junction id=":1560592828_10_0" type="internal" x="1336.61" y="692.34" incLanes=":1560592828_2_0 -71028777#0_1 24733698#0_1" intLanes=":1560592828_3_0 :1560592828_7_0 :1560592828_c0_0 :1560592828_c0_0"/>
    <junction id=":1560592828_11_0" type="internal" x="1327.59" y="696.17" incLanes=":1560592828_6_0" intLanes=":1560592828_1_0 :1560592828_5_0 :1560592828_c1_0 :1560592828_c2_0"/>
    <junction id=":1560592828_12_0" type="internal" x="1327.37" y="700.28" incLanes=":1560592828_8_0 -24733698#1_1 -71028777#0_1" intLanes=":1560592828_0_0 :1560592828_4_0 :1560592828_c2_0 :1560592828_c2_0"/>
    <junction id=":1568241535_9_0" type="internal" x="1531.82" y="579.11" incLanes=":1568241535_1_0 -142575656#12_1" intLanes=":1568241535_4_0 :1568241535_5_0 :1568241535_6_0 :1568241535_7_0 :1568241535_c0_0"/>
    <junction id=":1568241535_10_0" type="internal" x="1533.26" y="580.04" incLanes=":1568241535_2_0 -142575656#12_1 143308686_0" intLanes=":1568241535_3_0 :1568241535_7_0 :1568241535_c0_0 :1568241535_c0_0"/>
    <junction id=":1568241535_11_0" type="internal" x="1528.35" y="573.70" incLanes=":1568241535_8_0 142575656#11_1 143308686_0" intLanes=":1568241535_0_0 :1568241535_4_0"/>
    <junction id=":1568241573_9_0" type="internal" x="1585.03" y="625.32" incLanes=":1568241573_1_0 -142575656#9_1" intLanes=":1568241573_4_0 :1568241573_5_0 :1568241573_6_0 :1568241573_7_0 :1568241573_c0_0"/>
    <junction id=":1568241573_10_0" type="internal" x="1586.59" y="626.33" incLanes=":1568241573_2_0 -142575656#9_1 -143308646_0" intLanes=":1568241573_3_0 :1568241573_7_0 :1568241573_c0_0 :1568241573_c0_0"/>
    <junction id=":1568241573_11_0" type="internal" x="1581.58" y="620.07" incLanes=":1568241573_8_0 -143308646_0 142575656#8_1" intLanes=":1568241573_0_0 :1568241573_4_0"/>
    <junction id=":2531797968_9_0" type="internal" x="1408.08" y="598.84" incLanes=":2531797968_2_0 -142575688#3_1 -246099078_0" intLanes=":2531797968_3_0 :2531797968_7_0 :2531797968_c0_0 :2531797968_c0_0"/>
    <junction id=":2531797968_10_0" type="internal" x="1404.56" y="593.45" incLanes=":2531797968_4_0 142575688#2_1" intLanes=":2531797968_0_0 :2531797968_1_0 :2531797968_7_0 :2531797968_8_0"/>
    <junction id=":2531797968_11_0" type="internal" x="1402.99" y="592.45" incLanes=":2531797968_5_0 -246099078_0 142575688#2_1" intLanes=":2531797968_1_0 :2531797968_6_0"/>
    <junction id=":283719736_9_0" type="internal" x="1607.20" y="643.89" incLanes=":283719736_2_0 -142575656#8_1 -26004868#0_0" intLanes=":283719736_3_0 :283719736_7_0 :283719736_c0_0 :283719736_c0_0"/>
    <junction id=":283719736_10_0" type="internal" x="1604.32" y="639.10" incLanes=":283719736_4_0 142575656#7_1" intLanes=":283719736_0_0 :283719736_1_0 :283719736_7_0 :283719736_8_0"/>
    <junction id=":283719736_11_0" type="internal" x="1603.29" y="638.54" incLanes=":283719736_5_0 -26004868#0_0 142575656#7_1" intLanes=":283719736_1_0 :283719736_6_0"/>
    <junction id=":283720461_4_0" type="internal" x="1575.70" y="617.37" incLanes=":283720461_1_0 -142575656#10_1" intLanes=":283720461_2_0 :283720461_c0_0 :283720461_c0_0"/>
    <junction id=":283720461_5_0" type="internal" x="1574.89" y="614.59" incLanes=":283720461_3_0 142575656#9_1" intLanes=":283720461_0_0"/>
    <junction id=":283721348_4_0" type="internal" x="1550.79" y="606.35" incLanes=":283721348_1_0 -142575674#1_1" intLanes=":283721348_2_0 :283721348_c0_0 :283721348_c0_0"/>
    <junction id=":283721348_5_0" type="internal" x="1547.72" y="607.44" incLanes=":283721348_3_0 142575674#0_1" intLanes=":283721348_0_0"/>
    <junction id=":283721473_4_0" type="internal" x="1559.71" y="694.43" incLanes=":283721473_1_0 -26004868#2_0" intLanes=":283721473_2_0"/>
    <junction id=":283721473_5_0" type="internal" x="1556.73" y="695.40" incLanes=":283721473_3_0 26004868#1_0" intLanes=":283721473_0_0"/>
    <junction id=":287944369_4_0" type="internal" x="1581.61" y="668.77" incLanes=":287944369_1_0 -26004868#1_0" intLanes=":287944369_2_0"/>
    <junction id=":287944369_5_0" type="internal" x="1577.61" y="670.97" incLanes=":287944369_3_0 26004868#0_0" intLanes=":287944369_0_0"/>
    <junction id=":294829881_9_0" type="internal" x="1452.28" y="636.86" incLanes=":294829881_1_0 -142575688#1_1" intLanes=":294829881_4_0 :294829881_5_0 :294829881_6_0 :294829881_7_0 :294829881_c0_0"/>
    <junction id=":294829881_10_0" type="internal" x="1453.61" y="637.72" incLanes=":294829881_2_0 -142575688#1_1 -28888490#0_0" intLanes=":294829881_3_0 :294829881_7_0 :294829881_c0_0 :294829881_c0_0"/>
    <junction id=":294829881_11_0" type="internal" x="1448.73" y="631.34" incLanes=":294829881_8_0 -28888490#0_0 142575688#0_1" intLanes=":294829881_0_0 :294829881_4_0"/>
    <junction id=":3352174125_4_0" type="internal" x="1461.05" y="549.57" incLanes=":3352174125_1_0 26843019#2_0" intLanes=":3352174125_2_0"/>
    <junction id=":3352174125_5_0" type="internal" x="1458.13" y="550.50" incLanes=":3352174125_3_0 -26843019#3_0" intLanes=":3352174125_0_0"/>
    <junction id=":3352174129_4_0" type="internal" x="1433.06" y="582.03" incLanes=":3352174129_1_0 26843019#0_0" intLanes=":3352174129_2_0"/>
    <junction id=":3352174129_5_0" type="internal" x="1430.15" y="582.95" incLanes=":3352174129_3_0 -26843019#1_0" intLanes=":3352174129_0_0"/>
    <junction id=":38919594_9_0" type="internal" x="1269.56" y="774.04" incLanes=":38919594_2_0 -24733697#0_0 -24733698#0_1" intLanes=":38919594_3_0 :38919594_7_0 :38919594_c0_0 :38919594_c0_0"/>
    <junction id=":38919594_10_0" type="internal" x="1269.75" y="769.77" incLanes=":38919594_3_0" intLanes=":38919594_2_0 :38919594_7_0 :38919594_c0_0"/>
    <junction id=":38919594_11_0" type="internal" x="1268.90" y="767.85" incLanes=":38919594_4_0 142575689_1" intLanes=":38919594_0_0 :38919594_1_0 :38919594_7_0 :38919594_8_0"/>
    <junction id=":38919594_12_0" type="internal" x="1269.24" y="766.96" incLanes=":38919594_5_0 -24733697#0_0 142575689_1" intLanes=":38919594_1_0 :38919594_6_0"/>
    <junction id=":4931609738_4_0" type="internal" x="1350.47" y="611.38" incLanes=":4931609738_1_0 142575691#0_1" intLanes=":4931609738_2_0 :4931609738_c0_0 :4931609738_c0_0"/>
    <junction id=":4931609738_5_0" type="internal" x="1347.49" y="612.39" incLanes=":4931609738_3_0 -142575691#1_1" intLanes=":4931609738_0_0"/>
    <junction id=":5059158624_4_0" type="internal" x="1611.61" y="732.84" incLanes=":5059158624_1_0 142575704#0_1" intLanes=":5059158624_2_0 :5059158624_c0_0 :5059158624_c0_0"/>
    <junction id=":5059158624_5_0" type="internal" x="1608.69" y="733.73" incLanes=":5059158624_3_0 -142575704#1_1" intLanes=":5059158624_0_0"/>
    <junction id=":5750123851_4_0" type="internal" x="1515.64" y="646.55" incLanes=":5750123851_1_0 -142575674#2_1" intLanes=":5750123851_2_0 :5750123851_c0_0 :5750123851_c0_0"/>
    <junction id=":5750123851_5_0" type="internal" x="1512.49" y="647.72" incLanes=":5750123851_3_0 142575674#1_1" intLanes=":5750123851_0_0"/>
    <junction id=":671564357_5_0" type="internal" x="1351.79" y="677.16" incLanes=":671564357_0_0" intLanes=":671564357_4_0 :671564357_c0_0"/>
    <junction id=":671564363_5_0" type="internal" x="1532.21" y="807.43" incLanes=":671564363_0_0" intLanes=":671564363_4_0 :671564363_c0_0"/>
    <junction id=":702256926_4_0" type="internal" x="1510.36" y="827.28" incLanes=":702256926_1_0 143308493#2_1" intLanes=":702256926_2_0 :702256926_c0_0 :702256926_c0_0"/>
    <junction id=":702256926_5_0" type="internal" x="1507.32" y="828.17" incLanes=":702256926_3_0 -143308493#3_1" intLanes=":702256926_0_0"/>
    <junction id=":cluster_1560223947_2399724246_9_0" type="internal" x="1514.11" y="564.06" incLanes=":cluster_1560223947_2399724246_1_0 -142575656#14_1" intLanes=":cluster_1560223947_2399724246_4_0 :cluster_1560223947_2399724246_5_0 :cluster_1560223947_2399724246_6_0 :cluster_1560223947_2399724246_7_0 :cluster_1560223947_2399724246_c0_0 :cluster_1560223947_2399724246_c1_0"/>
    <junction id=":cluster_1560223947_2399724246_10_0" type="internal" x="1516.39" y="565.78" incLanes=":cluster_1560223947_2399724246_2_0 -142575656#14_1 -143308505#0_1" intLanes=":cluster_1560223947_2399724246_3_0 :cluster_1560223947_2399724246_7_0 :cluster_1560223947_2399724246_c0_0 :cluster_1560223947_2399724246_c0_0"/>
    <junction id=":cluster_1560223947_2399724246_11_0" type="internal" x="1512.20" y="556.95" incLanes=":cluster_1560223947_2399724246_6_0" intLanes=":cluster_1560223947_2399724246_1_0 :cluster_1560223947_2399724246_5_0 :cluster_1560223947_2399724246_c1_0 :cluster_1560223947_2399724246_c2_0"/>
    <junction id=":cluster_1560223947_2399724246_12_0" type="internal" x="1508.22" y="556.79" incLanes=":cluster_1560223947_2399724246_8_0 -143308505#0_1 142575656#12_1" intLanes=":cluster_1560223947_2399724246_0_0 :cluster_1560223947_2399724246_4_0 :cluster_1560223947_2399724246_c2_0 :cluster_1560223947_2399724246_c2_0"/>
    <junction id=":cluster_1704693650_1866350919_38920778_671564358_18_0" type="internal" x="1443.43" y="732.90" incLanes=":cluster_1704693650_1866350919_38920778_671564358_0_0" intLanes=":cluster_1704693650_1866350919_38920778_671564358_6_0 :cluster_1704693650_1866350919_38920778_671564358_12_0 :cluster_1704693650_1866350919_38920778_671564358_17_0 :cluster_1704693650_1866350919_38920778_671564358_c0_0 :cluster_1704693650_1866350919_38920778_671564358_c5_0"/>
    <junction id=":cluster_1704693650_1866350919_38920778_671564358_19_0" type="internal" x="1455.17" y="717.48" incLanes=":cluster_1704693650_1866350919_38920778_671564358_3_0 143308542#8_1 143308542#8_2" intLanes=":cluster_1704693650_1866350919_38920778_671564358_6_0 :cluster_1704693650_1866350919_38920778_671564358_7_0 :cluster_1704693650_1866350919_38920778_671564358_8_0 :cluster_1704693650_1866350919_38920778_671564358_9_0 :cluster_1704693650_1866350919_38920778_671564358_10_0 :cluster_1704693650_1866350919_38920778_671564358_10_1 :cluster_1704693650_1866350919_38920778_671564358_15_0 :cluster_1704693650_1866350919_38920778_671564358_16_0 :cluster_1704693650_1866350919_38920778_671564358_c0_0 :cluster_1704693650_1866350919_38920778_671564358_c2_0"/>
    <junction id=":cluster_1704693650_1866350919_38920778_671564358_20_0" type="internal" x="1459.02" y="719.95" incLanes=":cluster_1704693650_1866350919_38920778_671564358_4_0 -52081075#2_1 142575674#3_1 143308542#8_1 143308542#8_2" intLanes=":cluster_1704693650_1866350919_38920778_671564358_5_0 :cluster_1704693650_1866350919_38920778_671564358_10_0 :cluster_1704693650_1866350919_38920778_671564358_10_1 :cluster_1704693650_1866350919_38920778_671564358_16_0 :cluster_1704693650_1866350919_38920778_671564358_c0_0 :cluster_1704693650_1866350919_38920778_671564358_c1_0"/>
    <junction id=":cluster_1704693650_1866350919_38920778_671564358_21_0" type="internal" x="1461.36" y="713.65" incLanes=":cluster_1704693650_1866350919_38920778_671564358_5_0" intLanes=":cluster_1704693650_1866350919_38920778_671564358_4_0 :cluster_1704693650_1866350919_38920778_671564358_10_0 :cluster_1704693650_1866350919_38920778_671564358_10_1 :cluster_1704693650_1866350919_38920778_671564358_16_0 :cluster_1704693650_1866350919_38920778_671564358_c1_0 :cluster_1704693650_1866350919_38920778_671564358_c2_0"/>
    <junction id=":cluster_1704693650_1866350919_38920778_671564358_22_0" type="internal" x="1454.88" y="715.90" incLanes=":cluster_1704693650_1866350919_38920778_671564358_7_0 -52081075#2_1" intLanes=":cluster_1704693650_1866350919_38920778_671564358_1_0 :cluster_1704693650_1866350919_38920778_671564358_1_1 :cluster_1704693650_1866350919_38920778_671564358_3_0 :cluster_1704693650_1866350919_38920778_671564358_10_0 :cluster_1704693650_1866350919_38920778_671564358_10_1 :cluster_1704693650_1866350919_38920778_671564358_12_0 :cluster_1704693650_1866350919_38920778_671564358_13_0 :cluster_1704693650_1866350919_38920778_671564358_14_0 :cluster_1704693650_1866350919_38920778_671564358_15_0 :cluster_1704693650_1866350919_38920778_671564358_c2_0 :cluster_1704693650_1866350919_38920778_671564358_c4_0"/>
    <junction id=":cluster_1704693650_1866350919_38920778_671564358_23_0" type="internal" x="1461.91" y="709.19" incLanes=":cluster_1704693650_1866350919_38920778_671564358_8_0 -52081075#2_1 143308542#8_1 670062907#6_2" intLanes=":cluster_1704693650_1866350919_38920778_671564358_3_0 :cluster_1704693650_1866350919_38920778_671564358_9_0 :cluster_1704693650_1866350919_38920778_671564358_15_0 :cluster_1704693650_1866350919_38920778_671564358_c2_0 :cluster_1704693650_1866350919_38920778_671564358_c2_0"/>
    <junction id=":cluster_1704693650_1866350919_38920778_671564358_24_0" type="internal" x="1457.46" y="709.10" incLanes=":cluster_1704693650_1866350919_38920778_671564358_9_0" intLanes=":cluster_1704693650_1866350919_38920778_671564358_3_0 :cluster_1704693650_1866350919_38920778_671564358_8_0 :cluster_1704693650_1866350919_38920778_671564358_15_0 :cluster_1704693650_1866350919_38920778_671564358_c2_0 :cluster_1704693650_1866350919_38920778_671564358_c3_0"/>
    <junction id=":cluster_1704693650_1866350919_38920778_671564358_25_0" type="internal" x="1445.92" y="724.53" incLanes=":cluster_1704693650_1866350919_38920778_671564358_12_0 670062907#6_1 670062907#6_2" intLanes=":cluster_1704693650_1866350919_38920778_671564358_0_0 :cluster_1704693650_1866350919_38920778_671564358_1_0 :cluster_1704693650_1866350919_38920778_671564358_1_1 :cluster_1704693650_1866350919_38920778_671564358_6_0 :cluster_1704693650_1866350919_38920778_671564358_7_0 :cluster_1704693650_1866350919_38920778_671564358_15_0 :cluster_1704693650_1866350919_38920778_671564358_16_0 :cluster_1704693650_1866350919_38920778_671564358_17_0 :cluster_1704693650_1866350919_38920778_671564358_c3_0 :cluster_1704693650_1866350919_38920778_671564358_c5_0"/>
    <junction id=":cluster_1704693650_1866350919_38920778_671564358_26_0" type="internal" x="1442.08" y="721.86" incLanes=":cluster_1704693650_1866350919_38920778_671564358_13_0 -52081075#2_1 142575674#3_1 670062907#6_1 670062907#6_2" intLanes=":cluster_1704693650_1866350919_38920778_671564358_1_0 :cluster_1704693650_1866350919_38920778_671564358_1_1 :cluster_1704693650_1866350919_38920778_671564358_7_0 :cluster_1704693650_1866350919_38920778_671564358_14_0 :cluster_1704693650_1866350919_38920778_671564358_c3_0 :cluster_1704693650_1866350919_38920778_671564358_c4_0"/>
    <junction id=":cluster_1704693650_1866350919_38920778_671564358_27_0" type="internal" x="1439.71" y="728.12" incLanes=":cluster_1704693650_1866350919_38920778_671564358_14_0" intLanes=":cluster_1704693650_1866350919_38920778_671564358_1_0 :cluster_1704693650_1866350919_38920778_671564358_1_1 :cluster_1704693650_1866350919_38920778_671564358_7_0 :cluster_1704693650_1866350919_38920778_671564358_13_0 :cluster_1704693650_1866350919_38920778_671564358_c4_0 :cluster_1704693650_1866350919_38920778_671564358_c5_0"/>
    <junction id=":cluster_1704693650_1866350919_38920778_671564358_28_0" type="internal" x="1445.33" y="726.64" incLanes=":cluster_1704693650_1866350919_38920778_671564358_16_0 142575674#3_1" intLanes=":cluster_1704693650_1866350919_38920778_671564358_1_0 :cluster_1704693650_1866350919_38920778_671564358_1_1 :cluster_1704693650_1866350919_38920778_671564358_3_0 :cluster_1704693650_1866350919_38920778_671564358_4_0 :cluster_1704693650_1866350919_38920778_671564358_5_0 :cluster_1704693650_1866350919_38920778_671564358_6_0 :cluster_1704693650_1866350919_38920778_671564358_10_0 :cluster_1704693650_1866350919_38920778_671564358_10_1 :cluster_1704693650_1866350919_38920778_671564358_12_0 :cluster_1704693650_1866350919_38920778_671564358_c1_0 :cluster_1704693650_1866350919_38920778_671564358_c5_0"/>
    <junction id=":cluster_1704693650_1866350919_38920778_671564358_29_0" type="internal" x="1439.03" y="732.67" incLanes=":cluster_1704693650_1866350919_38920778_671564358_17_0 142575674#3_1 143308542#8_2 670062907#6_1" intLanes=":cluster_1704693650_1866350919_38920778_671564358_0_0 :cluster_1704693650_1866350919_38920778_671564358_6_0 :cluster_1704693650_1866350919_38920778_671564358_12_0 :cluster_1704693650_1866350919_38920778_671564358_c5_0 :cluster_1704693650_1866350919_38920778_671564358_c5_0"/>
    <junction id=":cluster_3351106797_5383669310_12_0" type="internal" x="1286.51" y="680.40" incLanes=":cluster_3351106797_5383669310_2_0 -71028777#2_1" intLanes=":cluster_3351106797_5383669310_4_0 :cluster_3351106797_5383669310_5_0 :cluster_3351106797_5383669310_9_0 :cluster_3351106797_5383669310_10_0 :cluster_3351106797_5383669310_c0_0"/>
    <junction id=":cluster_3351106797_5383669310_13_0" type="internal" x="1287.22" y="681.19" incLanes=":cluster_3351106797_5383669310_3_0 -558307102#0_0 -71028777#2_1" intLanes=":cluster_3351106797_5383669310_5_0 :cluster_3351106797_5383669310_10_0 :cluster_3351106797_5383669310_c0_0 :cluster_3351106797_5383669310_c0_0"/>
    <junction id=":cluster_3351106797_5383669310_14_0" type="internal" x="1281.04" y="679.50" incLanes=":cluster_3351106797_5383669310_6_0 71028777#0_1 :cluster_3351106797_5383669310_2_0" intLanes=":cluster_3351106797_5383669310_12_0 :cluster_3351106797_5383669310_0_0 :cluster_3351106797_5383669310_1_0 :cluster_3351106797_5383669310_2_0 :cluster_3351106797_5383669310_9_0 :cluster_3351106797_5383669310_10_0 :cluster_3351106797_5383669310_11_0"/>
    <junction id=":cluster_3351106797_5383669310_15_0" type="internal" x="1279.18" y="679.78" incLanes=":cluster_3351106797_5383669310_7_0 -558307102#0_0 71028777#0_1" intLanes=":cluster_3351106797_5383669310_1_0 :cluster_3351106797_5383669310_8_0"/>

    <connection from="-142575656#10" to="-142575656#9" fromLane="1" toLane="1" via=":283720461_2_0" dir="s" state="M"/>
    <connection from="-142575656#10" to="142575656#10" fromLane="1" toLane="1" via=":283720461_3_0" dir="t" state="m"/>
    <connection from="-142575656#11" to="-142575656#10" fromLane="1" toLane="1" via=":1560224022_3_0" dir="s" state="M"/>
    <connection from="-142575656#11" to="142575674#0" fromLane="1" toLane="1" via=":1560224022_4_0" dir="l" state="m"/>
    <connection from="-142575656#11" to="142575656#11" fromLane="1" toLane="1" via=":1560224022_5_0" dir="t" state="m"/>
    <connection from="-142575656#12" to="-143308686" fromLane="1" toLane="0" via=":1568241535_6_0" dir="r" state="M"/>
    <connection from="-142575656#12" to="-142575656#11" fromLane="1" toLane="1" via=":1568241535_7_0" dir="s" state="M"/>
    <connection from="-142575656#12" to="142575656#12" fromLane="1" toLane="1" via=":1568241535_8_0" dir="t" state="m"/>
    <connection from="-142575656#14" to="143308505#0" fromLane="1" toLane="1" via=":cluster_1560223947_2399724246_6_0" dir="r" state="m"/>
    <connection from="-142575656#14" to="-142575656#12" fromLane="1" toLane="1" via=":cluster_1560223947_2399724246_7_0" dir="s" state="M"/>
    <connection from="-142575656#14" to="142575656#14" fromLane="1" toLane="1" via=":cluster_1560223947_2399724246_8_0" dir="t" state="m"/>
    <connection from="-142575656#7" to="-142575704#1" fromLane="1" toLane="1" via=":1560224207_0_0" dir="l" state="m"/>
    <connection from="-142575656#7" to="142575656#7" fromLane="1" toLane="1" via=":1560224207_1_0" dir="t" state="m"/>
    <connection from="-142575656#8" to="-142575656#7" fromLane="1" toLane="1" via=":283719736_3_0" dir="s" state="M"/>
    <connection from="-142575656#8" to="26004868#0" fromLane="1" toLane="0" via=":283719736_4_0" dir="l" state="m"/>
    <connection from="-142575656#8" to="142575656#8" fromLane="1" toLane="1" via=":283719736_5_0" dir="t" state="m"/>
    <connection from="-142575656#9" to="143308646" fromLane="1" toLane="0" via=":1568241573_6_0" dir="r" state="M"/>
    <connection from="-142575656#9" to="-142575656#8" fromLane="1" toLane="1" via=":1568241573_7_0" dir="s" state="M"/>
    <connection from="-142575656#9" to="142575656#9" fromLane="1" toLane="1" via=":1568241573_8_0" dir="t" state="m"/>
    <connection from="-142575674#0" to="142575656#11" fromLane="1" toLane="1" via=":1560224022_6_0" dir="r" state="m"/>
    <connection from="-142575674#0" to="-142575656#10" fromLane="1" toLane="1" via=":1560224022_7_0" dir="l" state="m"/>
    <connection from="-142575674#0" to="142575674#0" fromLane="1" toLane="1" via=":1560224022_8_0" dir="t" state="m"/>
    <connection from="-142575674#1" to="-142575674#0" fromLane="1" toLane="1" via=":283721348_2_0" dir="s" state="M"/>
    <connection from="-142575674#1" to="142575674#1" fromLane="1" toLane="1" via=":283721348_3_0" dir="t" state="m"/>
    <connection from="-142575674#2" to="-142575674#1" fromLane="1" toLane="1" via=":5750123851_2_0" dir="s" state="M"/>
    <connection from="-142575674#2" to="142575674#2" fromLane="1" toLane="1" via=":5750123851_3_0" dir="t" state="m"/>
    <connection from="-142575674#5" to="142575688#0" fromLane="1" toLane="1" via=":1560224186_12_0" dir="r" state="m"/>
    <connection from="-142575674#5" to="-142575674#2" fromLane="1" toLane="1" via=":1560224186_13_0" dir="s" state="M"/>
    <connection from="-142575674#5" to="-26004868#2" fromLane="1" toLane="0" via=":1560224186_14_0" dir="l" state="m"/>
    <connection from="-142575674#5" to="142575674#3" fromLane="1" toLane="1" via=":1560224186_15_0" dir="t" state="m"/>
    <connection from="-142575688#0" to="-142575674#2" fromLane="1" toLane="1" via=":1560224186_8_0" dir="r" state="m"/>
    <connection from="-142575688#0" to="-26004868#2" fromLane="1" toLane="0" via=":1560224186_9_0" dir="s" state="m"/>
    <connection from="-142575688#0" to="142575674#3" fromLane="1" toLane="1" via=":1560224186_10_0" dir="l" state="m"/>
    <connection from="-142575688#0" to="142575688#0" fromLane="1" toLane="1" via=":1560224186_11_0" dir="t" state="m"/>
    <connection from="-142575688#1" to="28888490#0" fromLane="1" toLane="0" via=":294829881_6_0" dir="r" state="M"/>
    <connection from="-142575688#1" to="-142575688#0" fromLane="1" toLane="1" via=":294829881_7_0" dir="s" state="M"/>
    <connection from="-142575688#1" to="142575688#1" fromLane="1" toLane="1" via=":294829881_8_0" dir="t" state="m"/>
    <connection from="-142575688#2" to="26843019#0" fromLane="1" toLane="0" via=":1560224026_6_0" dir="r" state="M"/>
    <connection from="-142575688#2" to="-142575688#1" fromLane="1" toLane="1" via=":1560224026_7_0" dir="s" state="M"/>
    <connection from="-142575688#2" to="142575688#2" fromLane="1" toLane="1" via=":1560224026_8_0" dir="t" state="m"/>
    <connection from="-142575688#3" to="-142575688#2" fromLane="1" toLane="1" via=":2531797968_3_0" dir="s" state="M"/>
    <connection from="-142575688#3" to="246099078" fromLane="1" toLane="0" via=":2531797968_4_0" dir="l" state="m"/>
    <connection from="-142575688#3" to="142575688#3" fromLane="1" toLane="1" via=":2531797968_5_0" dir="t" state="m"/>
    <connection from="-142575688#4" to="142575691#2" fromLane="1" toLane="1" via=":1560223979_8_0" dir="r" state="m"/>
    <connection from="-142575688#4" to="-142575688#3" fromLane="1" toLane="1" via=":1560223979_9_0" dir="s" state="m"/>
    <connection from="-142575688#4" to="-142575691#1" fromLane="1" toLane="1" via=":1560223979_10_0" dir="l" state="m"/>
    <connection from="-142575688#4" to="142575688#4" fromLane="1" toLane="1" via=":1560223979_11_0" dir="t" state="m"/>
    <connection from="-142575689" to="-52081075#3" fromLane="0" toLane="1" via=":1560224485_3_0" dir="r" state="m"/>
    <connection from="-142575689" to="52081075#4" fromLane="0" toLane="1" via=":1560224485_4_0" dir="l" state="m"/>
    <connection from="-142575689" to="142575689" fromLane="0" toLane="1" via=":1560224485_5_0" dir="t" state="m"/>
    <connection from="-142575691#0" to="143308542#8" fromLane="1" toLane="1" via=":1560224076_0_0" dir="r" state="m"/>
    <connection from="-142575691#0" to="142575691#0" fromLane="1" toLane="1" via=":1560224076_1_0" dir="t" state="m"/>
    <connection from="-142575691#1" to="-142575691#0" fromLane="1" toLane="1" via=":4931609738_0_0" dir="s" state="M"/>
    <connection from="-142575691#1" to="142575691#1" fromLane="1" toLane="1" via=":4931609738_1_0" dir="t" state="m"/>
    <connection from="-142575691#2" to="-142575688#3" fromLane="1" toLane="1" via=":1560223979_4_0" dir="r" state="m"/>
    <connection from="-142575691#2" to="-142575691#1" fromLane="1" toLane="1" via=":1560223979_5_0" dir="s" state="M"/>
    <connection from="-142575691#2" to="142575688#4" fromLane="1" toLane="1" via=":1560223979_6_0" dir="l" state="m"/>
    <connection from="-142575691#2" to="142575691#2" fromLane="1" toLane="1" via=":1560223979_7_0" dir="t" state="m"/>
    <connection from="-142575704#0" to="143308542#14" fromLane="1" toLane="1" via=":1560224383_0_0" dir="r" state="m"/>
    <connection from="-142575704#0" to="142575704#0" fromLane="1" toLane="1" via=":1560224383_1_0" dir="t" state="m"/>
    <connection from="-142575704#1" to="-142575704#0" fromLane="1" toLane="1" via=":5059158624_0_0" dir="s" state="M"/>
    <connection from="-142575704#1" to="142575704#1" fromLane="1" toLane="1" via=":5059158624_1_0" dir="t" state="m"/>
    <connection from="-143308493#2" to="25728863#0" fromLane="1" toLane="0" via=":671564384_0_0" dir="l" state="M"/>
    <connection from="-143308493#2" to="143308493#2" fromLane="1" toLane="1" via=":671564384_1_0" dir="t" state="m"/>
    <connection from="-143308493#3" to="-143308493#2" fromLane="1" toLane="1" via=":702256926_0_0" dir="s" state="M"/>
    <connection from="-143308493#3" to="143308493#3" fromLane="1" toLane="1" via=":702256926_1_0" dir="t" state="m"/>
    <connection from="-143308505#0" to="-142575656#12" fromLane="1" toLane="1" via=":cluster_1560223947_2399724246_3_0" dir="r" state="m"/>
    <connection from="-143308505#0" to="142575656#14" fromLane="1" toLane="1" via=":cluster_1560223947_2399724246_4_0" dir="l" state="m"/>
    <connection from="-143308505#0" to="143308505#0" fromLane="1" toLane="1" via=":cluster_1560223947_2399724246_5_0" dir="t" state="m"/>
    <connection from="-143308600#0" to="143308600#0" fromLane="0" toLane="0" via=":664166133_0_0" dir="t" state="M"/>
    <connection from="-143308600#1" to="-143308600#0" fromLane="0" toLane="0" via=":1421174996_2_0" dir="s" state="M"/>
    <connection from="-143308600#1" to="143308600#1" fromLane="0" toLane="0" via=":1421174996_3_0" dir="t" state="m"/>
    <connection from="-143308646" to="-142575656#8" fromLane="0" toLane="1" via=":1568241573_3_0" dir="r" state="m"/>
    <connection from="-143308646" to="142575656#9" fromLane="0" toLane="1" via=":1568241573_4_0" dir="l" state="m"/>
    <connection from="-143308646" to="143308646" fromLane="0" toLane="0" via=":1568241573_5_0" dir="t" state="m"/>
    <connection from="-143308686" to="-143308505#0" fromLane="0" toLane="1" via=":1568241433_0_0" dir="r" state="M"/>
    <connection from="-143308686" to="143308686" fromLane="0" toLane="0" via=":1568241433_1_0" dir="t" state="m"/>
    <connection from="-246099078" to="142575688#3" fromLane="0" toLane="1" via=":2531797968_6_0" dir="r" state="m"/>
    <connection from="-246099078" to="-142575688#2" fromLane="0" toLane="1" via=":2531797968_7_0" dir="l" state="m"/>
    <connection from="-246099078" to="246099078" fromLane="0" toLane="0" via=":2531797968_8_0" dir="t" state="m"/>
    <connection from="-24733697#0" to="24733698#0" fromLane="0" toLane="1" via=":38919594_6_0" dir="r" state="m"/>
    <connection from="-24733697#0" to="-142575689" fromLane="0" toLane="0" via=":38919594_7_0" dir="s" state="m"/>
    <connection from="-24733697#0" to="24733697#0" fromLane="0" toLane="0" via=":38919594_8_0" dir="t" state="m"/>
    <connection from="-24733697#1" to="-24733697#0" fromLane="0" toLane="0" via=":269366968_3_0" dir="s" state="M"/>
    <connection from="-24733697#1" to="24791992" fromLane="0" toLane="0" via=":269366968_4_0" dir="l" state="="/>
    <connection from="-24733697#1" to="24733697#1" fromLane="0" toLane="0" via=":269366968_5_0" dir="t" state="="/>
    <connection from="-24733698#0" to="-142575689" fromLane="1" toLane="0" via=":38919594_3_0" dir="r" state="m"/>
    <connection from="-24733698#0" to="24733697#0" fromLane="1" toLane="0" via=":38919594_4_0" dir="l" state="m"/>
    <connection from="-24733698#0" to="24733698#0" fromLane="1" toLane="1" via=":38919594_5_0" dir="t" state="m"/>
    <connection from="-24733698#1" to="-24733698#0" fromLane="1" toLane="1" via=":1560592828_0_0" dir="s" state="M"/>
    <connection from="-24733698#1" to="71028777#0" fromLane="1" toLane="1" via=":1560592828_1_0" dir="l" state="m"/>
    <connection from="-24733698#1" to="24733698#1" fromLane="1" toLane="1" via=":1560592828_2_0" dir="t" state="m"/>
    <connection from="-24791992" to="24733697#1" fromLane="0" toLane="0" via=":269366968_6_0" dir="r" state="M"/>
    <connection from="-24791992" to="-24733697#0" fromLane="0" toLane="0" via=":269366968_7_0" dir="l" state="="/>
    <connection from="-24791992" to="24791992" fromLane="0" toLane="0" via=":269366968_8_0" dir="t" state="="/>
    <connection from="-25728863#0" to="143308493#2" fromLane="0" toLane="1" via=":671564384_2_0" dir="r" state="M"/>
    <connection from="-25728863#0" to="25728863#0" fromLane="0" toLane="0" via=":671564384_3_0" dir="t" state="m"/>
    <connection from="-25728863#1" to="-25728863#0" fromLane="0" toLane="0" via=":1560224502_2_0" dir="s" state="M"/>
    <connection from="-25728863#1" to="25728863#1" fromLane="0" toLane="0" via=":1560224502_3_0" dir="t" state="m"/>
    <connection from="-26004868#0" to="142575656#8" fromLane="0" toLane="1" via=":283719736_6_0" dir="r" state="m"/>
    <connection from="-26004868#0" to="-142575656#7" fromLane="0" toLane="1" via=":283719736_7_0" dir="l" state="m"/>
    <connection from="-26004868#0" to="26004868#0" fromLane="0" toLane="0" via=":283719736_8_0" dir="t" state="m"/>
    <connection from="-26004868#1" to="-26004868#0" fromLane="0" toLane="0" via=":287944369_2_0" dir="s" state="M"/>
    <connection from="-26004868#1" to="26004868#1" fromLane="0" toLane="0" via=":287944369_3_0" dir="t" state="m"/>
    <connection from="-26004868#2" to="-26004868#1" fromLane="0" toLane="0" via=":283721473_2_0" dir="s" state="M"/>
    <connection from="-26004868#2" to="26004868#2" fromLane="0" toLane="0" via=":283721473_3_0" dir="t" state="m"/>
    <connection from="-26843019#0" to="-142575688#1" fromLane="0" toLane="1" via=":1560224026_3_0" dir="r" state="m"/>
    <connection from="-26843019#0" to="142575688#2" fromLane="0" toLane="1" via=":1560224026_4_0" dir="l" state="m"/>
    <connection from="-26843019#0" to="26843019#0" fromLane="0" toLane="0" via=":1560224026_5_0" dir="t" state="m"/>
    <connection from="-26843019#1" to="-26843019#0" fromLane="0" toLane="0" via=":3352174129_0_0" dir="s" state="M"/>
    <connection from="-26843019#1" to="26843019#1" fromLane="0" toLane="0" via=":3352174129_1_0" dir="t" state="m"/>
    <connection from="-26843019#2" to="-26843019#1" fromLane="0" toLane="0" via=":3352174126_0_0" dir="s" state="M"/>
    <connection from="-26843019#2" to="26843019#2" fromLane="0" toLane="0" via=":3352174126_1_0" dir="t" state="="/>
    <connection from="-26843019#3" to="-26843019#2" fromLane="0" toLane="0" via=":3352174125_0_0" dir="s" state="M"/>
    <connection from="-26843019#3" to="26843019#3" fromLane="0" toLane="0" via=":3352174125_1_0" dir="t" state="m"/>
    <connection from="-28888490#0" to="-142575688#0" fromLane="0" toLane="1" via=":294829881_3_0" dir="r" state="m"/>
    <connection from="-28888490#0" to="142575688#1" fromLane="0" toLane="1" via=":294829881_4_0" dir="l" state="m"/>
    <connection from="-28888490#0" to="28888490#0" fromLane="0" toLane="0" via=":294829881_5_0" dir="t" state="m"/>
    <connection from="-28888490#1" to="503159211" fromLane="0" toLane="0" via=":4934972814_3_0" dir="r" state="M"/>
    <connection from="-28888490#1" to="-28888490#0" fromLane="0" toLane="0" via=":4934972814_4_0" dir="s" state="="/>
    <connection from="-28888490#1" to="28888490#1" fromLane="0" toLane="0" via=":4934972814_5_0" dir="t" state="="/>
    <connection from="-28888490#2" to="503159210" fromLane="0" toLane="0" via=":4934972812_3_0" dir="r" state="M"/>
    <connection from="-28888490#2" to="-28888490#1" fromLane="0" toLane="0" via=":4934972812_4_0" dir="s" state="="/>
    <connection from="-28888490#2" to="28888490#2" fromLane="0" toLane="0" via=":4934972812_5_0" dir="t" state="="/>
    <connection from="-28888490#3" to="503159209" fromLane="0" toLane="0" via=":4934972810_3_0" dir="r" state="M"/>
    <connection from="-28888490#3" to="-28888490#2" fromLane="0" toLane="0" via=":4934972810_4_0" dir="s" state="="/>
    <connection from="-28888490#3" to="28888490#3" fromLane="0" toLane="0" via=":4934972810_5_0" dir="t" state="="/>
    <connection from="-503159209" to="-28888490#2" fromLane="0" toLane="0" via=":4934972810_0_0" dir="r" state="M"/>
    <connection from="-503159209" to="28888490#3" fromLane="0" toLane="0" via=":4934972810_1_0" dir="l" state="="/>
    <connection from="-503159209" to="503159209" fromLane="0" toLane="0" via=":4934972810_2_0" dir="t" state="="/>
    <connection from="-503159210" to="-28888490#1" fromLane="0" toLane="0" via=":4934972812_0_0" dir="r" state="M"/>
    <connection from="-503159210" to="28888490#2" fromLane="0" toLane="0" via=":4934972812_1_0" dir="l" state="="/>
    <connection from="-503159210" to="503159210" fromLane="0" toLane="0" via=":4934972812_2_0" dir="t" state="="/>
    <connection from="-503159211" to="-28888490#0" fromLane="0" toLane="0" via=":4934972814_0_0" dir="r" state="M"/>
    <connection from="-503159211" to="28888490#1" fromLane="0" toLane="0" via=":4934972814_1_0" dir="l" state="="/>
    <connection from="-503159211" to="503159211" fromLane="0" toLane="0" via=":4934972814_2_0" dir="t" state="="/>
    <connection from="-52081075#2" to="143308546#3" fromLane="1" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_14_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="14" dir="r" state="o"/>
    <connection from="-52081075#2" to="-142575674#5" fromLane="1" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_15_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="15" dir="s" state="o"/>
    <connection from="-52081075#2" to="143308542#11" fromLane="1" toLane="2" via=":cluster_1704693650_1866350919_38920778_671564358_16_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="16" dir="l" state="o"/>
    <connection from="-52081075#2" to="52081075#0" fromLane="1" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_17_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="17" dir="t" state="o"/>
    <connection from="-52081075#3" to="-52081075#2" fromLane="1" toLane="1" via=":1560224389_6_0" dir="s" state="M"/>
    <connection from="-52081075#3" to="-25728863#1" fromLane="1" toLane="0" via=":1560224389_7_0" dir="l" state="m"/>
    <connection from="-52081075#3" to="52081075#3" fromLane="1" toLane="1" via=":1560224389_8_0" dir="t" state="m"/>
    <connection from="-52081075#4" to="142575689" fromLane="1" toLane="1" via=":1560224485_6_0" dir="r" state="m"/>
    <connection from="-52081075#4" to="-52081075#3" fromLane="1" toLane="1" via=":1560224485_7_0" dir="s" state="M"/>
    <connection from="-52081075#4" to="52081075#4" fromLane="1" toLane="1" via=":1560224485_8_0" dir="t" state="m"/>
    <connection from="-558307101" to="-558307102#0" fromLane="0" toLane="0" via=":5383669309_6_0" dir="r" state="M"/>
    <connection from="-558307101" to="558307102#1" fromLane="0" toLane="0" via=":5383669309_7_0" dir="l" state="="/>
    <connection from="-558307101" to="558307101" fromLane="0" toLane="0" via=":5383669309_8_0" dir="t" state="="/>
    <connection from="-558307102#0" to="71028777#2" fromLane="0" toLane="1" via=":cluster_3351106797_5383669310_8_0" dir="r" state="m"/>
    <connection from="-558307102#0" to="328287366" fromLane="0" toLane="0" via=":cluster_3351106797_5383669310_9_0" dir="L" state="m"/>
    <connection from="-558307102#0" to="-71028777#0" fromLane="0" toLane="1" via=":cluster_3351106797_5383669310_10_0" dir="l" state="m"/>
    <connection from="-558307102#0" to="558307102#0" fromLane="0" toLane="0" via=":cluster_3351106797_5383669310_11_0" dir="t" state="m"/>
    <connection from="-558307102#1" to="558307101" fromLane="0" toLane="0" via=":5383669309_0_0" dir="r" state="M"/>
    <connection from="-558307102#1" to="-558307102#0" fromLane="0" toLane="0" via=":5383669309_1_0" dir="l" state="="/>
    <connection from="-558307102#1" to="558307102#1" fromLane="0" toLane="0" via=":5383669309_2_0" dir="t" state="="/>
    <connection from="-71028777#0" to="24733698#1" fromLane="1" toLane="1" via=":1560592828_3_0" dir="r" state="m"/>
    <connection from="-71028777#0" to="-24733698#0" fromLane="1" toLane="1" via=":1560592828_4_0" dir="l" state="m"/>
    <connection from="-71028777#0" to="71028777#0" fromLane="1" toLane="1" via=":1560592828_5_0" dir="t" state="m"/>
    <connection from="-71028777#2" to="328287366" fromLane="1" toLane="0" via=":cluster_3351106797_5383669310_4_0" dir="R" state="M"/>
    <connection from="-71028777#2" to="-71028777#0" fromLane="1" toLane="1" via=":cluster_3351106797_5383669310_5_0" dir="s" state="M"/>
    <connection from="-71028777#2" to="558307102#0" fromLane="1" toLane="0" via=":cluster_3351106797_5383669310_6_0" dir="l" state="m"/>
    <connection from="-71028777#2" to="71028777#2" fromLane="1" toLane="1" via=":cluster_3351106797_5383669310_7_0" dir="t" state="m"/>
    <connection from="142575656#10" to="142575674#0" fromLane="1" toLane="1" via=":1560224022_0_0" dir="r" state="m"/>
    <connection from="142575656#10" to="142575656#11" fromLane="1" toLane="1" via=":1560224022_1_0" dir="s" state="M"/>
    <connection from="142575656#10" to="-142575656#10" fromLane="1" toLane="1" via=":1560224022_2_0" dir="t" state="m"/>
    <connection from="142575656#11" to="142575656#12" fromLane="1" toLane="1" via=":1568241535_0_0" dir="s" state="M"/>
    <connection from="142575656#11" to="-143308686" fromLane="1" toLane="0" via=":1568241535_1_0" dir="l" state="m"/>
    <connection from="142575656#11" to="-142575656#11" fromLane="1" toLane="1" via=":1568241535_2_0" dir="t" state="m"/>
    <connection from="142575656#12" to="142575656#14" fromLane="1" toLane="1" via=":cluster_1560223947_2399724246_0_0" dir="s" state="M"/>
    <connection from="142575656#12" to="143308505#0" fromLane="1" toLane="1" via=":cluster_1560223947_2399724246_1_0" dir="l" state="m"/>
    <connection from="142575656#12" to="-142575656#12" fromLane="1" toLane="1" via=":cluster_1560223947_2399724246_2_0" dir="t" state="m"/>
    <connection from="142575656#14" to="-26843019#3" fromLane="1" toLane="0" via=":1560223884_0_0" dir="r" state="M"/>
    <connection from="142575656#14" to="-142575656#14" fromLane="1" toLane="1" via=":1560223884_1_0" dir="t" state="m"/>
    <connection from="142575656#7" to="26004868#0" fromLane="1" toLane="0" via=":283719736_0_0" dir="r" state="M"/>
    <connection from="142575656#7" to="142575656#8" fromLane="1" toLane="1" via=":283719736_1_0" dir="s" state="M"/>
    <connection from="142575656#7" to="-142575656#7" fromLane="1" toLane="1" via=":283719736_2_0" dir="t" state="m"/>
    <connection from="142575656#8" to="142575656#9" fromLane="1" toLane="1" via=":1568241573_0_0" dir="s" state="M"/>
    <connection from="142575656#8" to="143308646" fromLane="1" toLane="0" via=":1568241573_1_0" dir="l" state="m"/>
    <connection from="142575656#8" to="-142575656#8" fromLane="1" toLane="1" via=":1568241573_2_0" dir="t" state="m"/>
    <connection from="142575656#9" to="142575656#10" fromLane="1" toLane="1" via=":283720461_0_0" dir="s" state="M"/>
    <connection from="142575656#9" to="-142575656#9" fromLane="1" toLane="1" via=":283720461_1_0" dir="t" state="m"/>
    <connection from="142575674#0" to="142575674#1" fromLane="1" toLane="1" via=":283721348_0_0" dir="s" state="M"/>
    <connection from="142575674#0" to="-142575674#0" fromLane="1" toLane="1" via=":283721348_1_0" dir="t" state="m"/>
    <connection from="142575674#1" to="142575674#2" fromLane="1" toLane="1" via=":5750123851_0_0" dir="s" state="M"/>
    <connection from="142575674#1" to="-142575674#1" fromLane="1" toLane="1" via=":5750123851_1_0" dir="t" state="m"/>
    <connection from="142575674#2" to="-26004868#2" fromLane="1" toLane="0" via=":1560224186_4_0" dir="r" state="M"/>
    <connection from="142575674#2" to="142575674#3" fromLane="1" toLane="1" via=":1560224186_5_0" dir="s" state="M"/>
    <connection from="142575674#2" to="142575688#0" fromLane="1" toLane="1" via=":1560224186_6_0" dir="l" state="m"/>
    <connection from="142575674#2" to="-142575674#2" fromLane="1" toLane="1" via=":1560224186_7_0" dir="t" state="m"/>
    <connection from="142575674#3" to="143308542#11" fromLane="1" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_5_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="5" dir="r" state="o"/>
    <connection from="142575674#3" to="52081075#0" fromLane="1" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_6_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="6" dir="s" state="o"/>
    <connection from="142575674#3" to="143308546#3" fromLane="1" toLane="2" via=":cluster_1704693650_1866350919_38920778_671564358_7_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="7" dir="l" state="o"/>
    <connection from="142575674#3" to="-142575674#5" fromLane="1" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_8_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="8" dir="t" state="o"/>
    <connection from="142575688#0" to="142575688#1" fromLane="1" toLane="1" via=":294829881_0_0" dir="s" state="M"/>
    <connection from="142575688#0" to="28888490#0" fromLane="1" toLane="0" via=":294829881_1_0" dir="l" state="m"/>
    <connection from="142575688#0" to="-142575688#0" fromLane="1" toLane="1" via=":294829881_2_0" dir="t" state="m"/>
    <connection from="142575688#1" to="142575688#2" fromLane="1" toLane="1" via=":1560224026_0_0" dir="s" state="M"/>
    <connection from="142575688#1" to="26843019#0" fromLane="1" toLane="0" via=":1560224026_1_0" dir="l" state="m"/>
    <connection from="142575688#1" to="-142575688#1" fromLane="1" toLane="1" via=":1560224026_2_0" dir="t" state="m"/>
    <connection from="142575688#2" to="246099078" fromLane="1" toLane="0" via=":2531797968_0_0" dir="r" state="M"/>
    <connection from="142575688#2" to="142575688#3" fromLane="1" toLane="1" via=":2531797968_1_0" dir="s" state="M"/>
    <connection from="142575688#2" to="-142575688#2" fromLane="1" toLane="1" via=":2531797968_2_0" dir="t" state="m"/>
    <connection from="142575688#3" to="-142575691#1" fromLane="1" toLane="1" via=":1560223979_0_0" dir="r" state="m"/>
    <connection from="142575688#3" to="142575688#4" fromLane="1" toLane="1" via=":1560223979_1_0" dir="s" state="m"/>
    <connection from="142575688#3" to="142575691#2" fromLane="1" toLane="1" via=":1560223979_2_0" dir="l" state="m"/>
    <connection from="142575688#3" to="-142575688#3" fromLane="1" toLane="1" via=":1560223979_3_0" dir="t" state="m"/>
    <connection from="142575688#4" to="-142575688#4" fromLane="1" toLane="1" via=":1293775053_0_0" dir="t" state="M"/>
    <connection from="142575689" to="24733697#0" fromLane="1" toLane="0" via=":38919594_0_0" dir="s" state="M"/>
    <connection from="142575689" to="24733698#0" fromLane="1" toLane="1" via=":38919594_1_0" dir="l" state="M"/>
    <connection from="142575689" to="-142575689" fromLane="1" toLane="0" via=":38919594_2_0" dir="t" state="m"/>
    <connection from="142575691#0" to="142575691#1" fromLane="1" toLane="1" via=":4931609738_2_0" dir="s" state="M"/>
    <connection from="142575691#0" to="-142575691#0" fromLane="1" toLane="1" via=":4931609738_3_0" dir="t" state="m"/>
    <connection from="142575691#1" to="142575688#4" fromLane="1" toLane="1" via=":1560223979_12_0" dir="r" state="m"/>
    <connection from="142575691#1" to="142575691#2" fromLane="1" toLane="1" via=":1560223979_13_0" dir="s" state="M"/>
    <connection from="142575691#1" to="-142575688#3" fromLane="1" toLane="1" via=":1560223979_14_0" dir="l" state="m"/>
    <connection from="142575691#1" to="-142575691#1" fromLane="1" toLane="1" via=":1560223979_15_0" dir="t" state="m"/>
    <connection from="142575691#2" to="-142575691#2" fromLane="1" toLane="1" via=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_0_0" dir="t" state="M"/>
    <connection from="142575692#0" to="312889498" fromLane="1" toLane="0" via=":3188106061_0_0" dir="r" state="M"/>
    <connection from="142575693#5" to="143308546#13" fromLane="1" toLane="1" via=":38919703_2_0" dir="r" state="m"/>
    <connection from="142575704#0" to="142575704#1" fromLane="1" toLane="1" via=":5059158624_2_0" dir="s" state="M"/>
    <connection from="142575704#0" to="-142575704#0" fromLane="1" toLane="1" via=":5059158624_3_0" dir="t" state="m"/>
    <connection from="142575704#1" to="142575656#7" fromLane="1" toLane="1" via=":1560224207_2_0" dir="r" state="m"/>
    <connection from="142575704#1" to="-142575704#1" fromLane="1" toLane="1" via=":1560224207_3_0" dir="t" state="m"/>
    <connection from="143308493#2" to="143308493#3" fromLane="1" toLane="1" via=":702256926_2_0" dir="s" state="M"/>
    <connection from="143308493#2" to="-143308493#2" fromLane="1" toLane="1" via=":702256926_3_0" dir="t" state="m"/>
    <connection from="143308493#3" to="670062907#5" fromLane="1" toLane="1" via=":671564363_3_0" dir="r" state="m"/>
    <connection from="143308493#3" to="-143308493#3" fromLane="1" toLane="1" via=":671564363_4_0" dir="t" state="m"/>
    <connection from="143308505#0" to="143308686" fromLane="1" toLane="0" via=":1568241433_2_0" dir="l" state="M"/>
    <connection from="143308505#0" to="-143308505#0" fromLane="1" toLane="1" via=":1568241433_3_0" dir="t" state="m"/>
    <connection from="143308542#11" to="143308542#13" fromLane="1" toLane="1" via=":1523542379_0_0" dir="s" state="M"/>
    <connection from="143308542#11" to="143308542#13" fromLane="2" toLane="2" via=":1523542379_0_1" dir="s" state="M"/>
    <connection from="143308542#13" to="142575704#0" fromLane="1" toLane="1" via=":1560224383_2_0" dir="r" state="m"/>
    <connection from="143308542#13" to="143308542#14" fromLane="1" toLane="1" via=":1560224383_3_0" dir="s" state="M"/>
    <connection from="143308542#13" to="143308542#14" fromLane="2" toLane="2" via=":1560224383_3_1" dir="s" state="M"/>
    <connection from="143308542#14" to="143308542#15" fromLane="1" toLane="1" via=":1560224468_0_0" dir="s" state="M"/>
    <connection from="143308542#14" to="143308542#15" fromLane="2" toLane="2" via=":1560224468_0_1" dir="s" state="M"/>
    <connection from="143308542#15" to="143308542#16" fromLane="1" toLane="1" via=":1560224501_0_0" dir="s" state="M"/>
    <connection from="143308542#15" to="143308542#16" fromLane="2" toLane="2" via=":1560224501_0_1" dir="s" state="M"/>
    <connection from="143308542#16" to="670062907#1" fromLane="2" toLane="2" via=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_0_0" tl="joinedS_1" linkIndex="5" dir="t" state="o"/>
    <connection from="143308542#3" to="143308542#4" fromLane="1" toLane="1" via=":671564318_0_0" dir="s" state="M"/>
    <connection from="143308542#3" to="143308542#4" fromLane="2" toLane="2" via=":671564318_0_1" dir="s" state="M"/>
    <connection from="143308542#4" to="143308542#6" fromLane="1" toLane="1" via=":945142211_0_0" tl="945142211" linkIndex="0" dir="s" state="o"/>
    <connection from="143308542#4" to="143308542#6" fromLane="2" toLane="2" via=":945142211_0_1" tl="945142211" linkIndex="1" dir="s" state="o"/>
    <connection from="143308542#6" to="143308542#7" fromLane="1" toLane="1" via=":945141561_0_0" dir="s" state="M"/>
    <connection from="143308542#6" to="143308542#7" fromLane="2" toLane="2" via=":945141561_0_1" dir="s" state="M"/>
    <connection from="143308542#7" to="142575691#0" fromLane="1" toLane="1" via=":1560224076_2_0" dir="r" state="m"/>
    <connection from="143308542#7" to="143308542#8" fromLane="1" toLane="1" via=":1560224076_3_0" dir="s" state="M"/>
    <connection from="143308542#7" to="143308542#8" fromLane="2" toLane="2" via=":1560224076_3_1" dir="s" state="M"/>
    <connection from="143308542#8" to="-142575674#5" fromLane="1" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_9_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="9" dir="r" state="o"/>
    <connection from="143308542#8" to="143308542#11" fromLane="1" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_10_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="10" dir="s" state="o"/>
    <connection from="143308542#8" to="143308542#11" fromLane="2" toLane="2" via=":cluster_1704693650_1866350919_38920778_671564358_10_1" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="11" dir="s" state="o"/>
    <connection from="143308542#8" to="52081075#0" fromLane="2" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_12_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="12" dir="l" state="o"/>
    <connection from="143308542#8" to="143308546#3" fromLane="2" toLane="2" via=":cluster_1704693650_1866350919_38920778_671564358_13_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="13" dir="t" state="o"/>
    <connection from="143308546#10" to="143308546#11" fromLane="1" toLane="1" via=":443598344_0_0" dir="s" state="M"/>
    <connection from="143308546#10" to="143308546#11" fromLane="2" toLane="2" via=":443598344_0_1" dir="s" state="M"/>
    <connection from="143308546#11" to="143308546#12" fromLane="1" toLane="1" via=":2697454308_0_0" dir="s" state="M"/>
    <connection from="143308546#11" to="143308546#12" fromLane="2" toLane="2" via=":2697454308_0_1" dir="s" state="M"/>
    <connection from="143308546#12" to="143308546#13" fromLane="1" toLane="1" via=":38919703_0_0" dir="s" state="M"/>
    <connection from="143308546#12" to="143308546#13" fromLane="2" toLane="2" via=":38919703_0_1" dir="s" state="M"/>
    <connection from="143308546#13" to="143308546#14" fromLane="1" toLane="1" via=":38920751_0_0" dir="s" state="M"/>
    <connection from="143308546#13" to="143308546#14" fromLane="2" toLane="2" via=":38920751_0_1" dir="s" state="M"/>
    <connection from="143308546#14" to="143308546#15" fromLane="1" toLane="1" via=":3351100946_0_0" dir="s" state="M"/>
    <connection from="143308546#14" to="143308546#15" fromLane="2" toLane="2" via=":3351100946_0_1" dir="s" state="M"/>
    <connection from="143308546#15" to="143308542#3" fromLane="2" toLane="2" via=":cluster_56231598_56242441_945141732_945141877_0_0" dir="t" state="M"/>
    <connection from="143308546#3" to="143308546#5" fromLane="1" toLane="1" via=":945142252_0_0" dir="s" state="M"/>
    <connection from="143308546#3" to="143308546#5" fromLane="2" toLane="2" via=":945142252_0_1" dir="s" state="M"/>
    <connection from="143308546#5" to="-24733698#1" fromLane="1" toLane="1" via=":671564357_0_0" dir="r" state="m"/>
    <connection from="143308546#5" to="143308546#6" fromLane="1" toLane="1" via=":671564357_1_0" dir="s" state="M"/>
    <connection from="143308546#5" to="143308546#6" fromLane="2" toLane="2" via=":671564357_1_1" dir="s" state="M"/>
    <connection from="143308546#6" to="143308546#7" fromLane="1" toLane="1" via=":945141509_0_0" dir="s" state="M"/>
    <connection from="143308546#6" to="143308546#7" fromLane="2" toLane="2" via=":945141509_0_1" dir="s" state="M"/>
    <connection from="143308546#7" to="143308546#9" fromLane="1" toLane="1" via=":945141768_0_0" tl="945141768" linkIndex="0" dir="s" state="o"/>
    <connection from="143308546#7" to="143308546#9" fromLane="2" toLane="2" via=":945141768_0_1" tl="945141768" linkIndex="1" dir="s" state="o"/>
    <connection from="143308546#9" to="142575692#0" fromLane="1" toLane="1" via=":1560224004_0_0" dir="R" state="M"/>
    <connection from="143308546#9" to="143308546#10" fromLane="1" toLane="1" via=":1560224004_1_0" dir="s" state="M"/>
    <connection from="143308546#9" to="143308546#10" fromLane="2" toLane="2" via=":1560224004_1_1" dir="s" state="M"/>
    <connection from="143308600#0" to="143308600#1" fromLane="0" toLane="0" via=":1421174996_0_0" dir="s" state="M"/>
    <connection from="143308600#0" to="-143308600#0" fromLane="0" toLane="0" via=":1421174996_1_0" dir="t" state="m"/>
    <connection from="143308600#1" to="-24791992" fromLane="0" toLane="0" via=":269366969_0_0" dir="l" state="M"/>
    <connection from="143308600#1" to="-143308600#1" fromLane="0" toLane="0" via=":269366969_1_0" dir="t" state="="/>
    <connection from="143308646" to="-143308646" fromLane="0" toLane="0" via=":1568241572_0_0" dir="t" state="M"/>
    <connection from="143308686" to="-142575656#11" fromLane="0" toLane="1" via=":1568241535_3_0" dir="r" state="m"/>
    <connection from="143308686" to="142575656#12" fromLane="0" toLane="1" via=":1568241535_4_0" dir="l" state="m"/>
    <connection from="143308686" to="-143308686" fromLane="0" toLane="0" via=":1568241535_5_0" dir="t" state="m"/>
    <connection from="246099078" to="-246099078" fromLane="0" toLane="0" via=":2531797971_0_0" dir="t" state="M"/>
    <connection from="24733697#0" to="24791992" fromLane="0" toLane="0" via=":269366968_0_0" dir="r" state="M"/>
    <connection from="24733697#0" to="24733697#1" fromLane="0" toLane="0" via=":269366968_1_0" dir="s" state="="/>
    <connection from="24733697#0" to="-24733697#0" fromLane="0" toLane="0" via=":269366968_2_0" dir="t" state="="/>
    <connection from="24733697#1" to="-24733697#1" fromLane="0" toLane="0" via=":1568241634_0_0" dir="t" state="M"/>
    <connection from="24733698#0" to="71028777#0" fromLane="1" toLane="1" via=":1560592828_6_0" dir="r" state="m"/>
    <connection from="24733698#0" to="24733698#1" fromLane="1" toLane="1" via=":1560592828_7_0" dir="s" state="M"/>
    <connection from="24733698#0" to="-24733698#0" fromLane="1" toLane="1" via=":1560592828_8_0" dir="t" state="m"/>
    <connection from="24733698#1" to="143308546#6" fromLane="1" toLane="1" via=":671564357_3_0" dir="r" state="m"/>
    <connection from="24733698#1" to="-24733698#1" fromLane="1" toLane="1" via=":671564357_4_0" dir="t" state="m"/>
    <connection from="24791992" to="-143308600#1" fromLane="0" toLane="0" via=":269366969_2_0" dir="r" state="M"/>
    <connection from="24791992" to="-24791992" fromLane="0" toLane="0" via=":269366969_3_0" dir="t" state="="/>
    <connection from="25728863#0" to="25728863#1" fromLane="0" toLane="0" via=":1560224502_0_0" dir="s" state="M"/>
    <connection from="25728863#0" to="-25728863#0" fromLane="0" toLane="0" via=":1560224502_1_0" dir="t" state="m"/>
    <connection from="25728863#1" to="52081075#3" fromLane="0" toLane="1" via=":1560224389_0_0" dir="r" state="m"/>
    <connection from="25728863#1" to="-52081075#2" fromLane="0" toLane="1" via=":1560224389_1_0" dir="l" state="m"/>
    <connection from="25728863#1" to="-25728863#1" fromLane="0" toLane="0" via=":1560224389_2_0" dir="t" state="m"/>
    <connection from="26004868#0" to="26004868#1" fromLane="0" toLane="0" via=":287944369_0_0" dir="s" state="M"/>
    <connection from="26004868#0" to="-26004868#0" fromLane="0" toLane="0" via=":287944369_1_0" dir="t" state="m"/>
    <connection from="26004868#1" to="26004868#2" fromLane="0" toLane="0" via=":283721473_0_0" dir="s" state="M"/>
    <connection from="26004868#1" to="-26004868#1" fromLane="0" toLane="0" via=":283721473_1_0" dir="t" state="m"/>
    <connection from="26004868#2" to="142575674#3" fromLane="0" toLane="1" via=":1560224186_0_0" dir="r" state="m"/>
    <connection from="26004868#2" to="142575688#0" fromLane="0" toLane="1" via=":1560224186_1_0" dir="s" state="m"/>
    <connection from="26004868#2" to="-142575674#2" fromLane="0" toLane="1" via=":1560224186_2_0" dir="l" state="m"/>
    <connection from="26004868#2" to="-26004868#2" fromLane="0" toLane="0" via=":1560224186_3_0" dir="t" state="m"/>
    <connection from="26843019#0" to="26843019#1" fromLane="0" toLane="0" via=":3352174129_2_0" dir="s" state="M"/>
    <connection from="26843019#0" to="-26843019#0" fromLane="0" toLane="0" via=":3352174129_3_0" dir="t" state="m"/>
    <connection from="26843019#1" to="26843019#2" fromLane="0" toLane="0" via=":3352174126_2_0" dir="s" state="M"/>
    <connection from="26843019#1" to="-26843019#1" fromLane="0" toLane="0" via=":3352174126_3_0" dir="t" state="="/>
    <connection from="26843019#2" to="26843019#3" fromLane="0" toLane="0" via=":3352174125_2_0" dir="s" state="M"/>
    <connection from="26843019#2" to="-26843019#2" fromLane="0" toLane="0" via=":3352174125_3_0" dir="t" state="m"/>
    <connection from="26843019#3" to="-142575656#14" fromLane="0" toLane="1" via=":1560223884_2_0" dir="l" state="M"/>
    <connection from="26843019#3" to="-26843019#3" fromLane="0" toLane="0" via=":1560223884_3_0" dir="t" state="m"/>
    <connection from="28888490#0" to="28888490#1" fromLane="0" toLane="0" via=":4934972814_6_0" dir="s" state="M"/>
    <connection from="28888490#0" to="503159211" fromLane="0" toLane="0" via=":4934972814_7_0" dir="l" state="="/>
    <connection from="28888490#0" to="-28888490#0" fromLane="0" toLane="0" via=":4934972814_8_0" dir="t" state="="/>
    <connection from="28888490#1" to="28888490#2" fromLane="0" toLane="0" via=":4934972812_6_0" dir="s" state="M"/>
    <connection from="28888490#1" to="503159210" fromLane="0" toLane="0" via=":4934972812_7_0" dir="l" state="="/>
    <connection from="28888490#1" to="-28888490#1" fromLane="0" toLane="0" via=":4934972812_8_0" dir="t" state="="/>
    <connection from="28888490#2" to="28888490#3" fromLane="0" toLane="0" via=":4934972810_6_0" dir="s" state="M"/>
    <connection from="28888490#2" to="503159209" fromLane="0" toLane="0" via=":4934972810_7_0" dir="l" state="="/>
    <connection from="28888490#2" to="-28888490#2" fromLane="0" toLane="0" via=":4934972810_8_0" dir="t" state="="/>
    <connection from="28888490#3" to="-28888490#3" fromLane="0" toLane="0" via=":294830185_0_0" dir="t" state="M"/>
    <connection from="312889498" to="143308546#9" fromLane="0" toLane="1" via=":945141768_2_0" tl="945141768" linkIndex="2" dir="r" state="o"/>
    <connection from="328287315" to="143308546#15" fromLane="0" toLane="1" via=":3351100946_2_0" dir="r" state="m"/>
    <connection from="328287366" to="143308546#7" fromLane="0" toLane="1" via=":945141509_2_0" dir="r" state="m"/>
    <connection from="503159209" to="-503159209" fromLane="0" toLane="0" via=":4934972809_0_0" dir="t" state="M"/>
    <connection from="503159210" to="-503159210" fromLane="0" toLane="0" via=":4934972811_0_0" dir="t" state="M"/>
    <connection from="503159211" to="-503159211" fromLane="0" toLane="0" via=":4934972813_0_0" dir="t" state="M"/>
    <connection from="52081075#0" to="-25728863#1" fromLane="1" toLane="0" via=":1560224389_3_0" dir="r" state="M"/>
    <connection from="52081075#0" to="52081075#3" fromLane="1" toLane="1" via=":1560224389_4_0" dir="s" state="M"/>
    <connection from="52081075#0" to="-52081075#2" fromLane="1" toLane="1" via=":1560224389_5_0" dir="t" state="m"/>
    <connection from="52081075#3" to="52081075#4" fromLane="1" toLane="1" via=":1560224485_0_0" dir="s" state="M"/>
    <connection from="52081075#3" to="142575689" fromLane="1" toLane="1" via=":1560224485_1_0" dir="l" state="m"/>
    <connection from="52081075#3" to="-52081075#3" fromLane="1" toLane="1" via=":1560224485_2_0" dir="t" state="m"/>
    <connection from="52081075#4" to="-52081075#4" fromLane="1" toLane="1" via=":cluster_1560224635_270506136_0_0" dir="t" state="M"/>
    <connection from="558307101" to="-558307101" fromLane="0" toLane="0" via=":5383669304_0_0" dir="t" state="M"/>
    <connection from="558307102#0" to="558307102#1" fromLane="0" toLane="0" via=":5383669309_3_0" dir="r" state="M"/>
    <connection from="558307102#0" to="558307101" fromLane="0" toLane="0" via=":5383669309_4_0" dir="l" state="="/>
    <connection from="558307102#0" to="-558307102#0" fromLane="0" toLane="0" via=":5383669309_5_0" dir="t" state="="/>
    <connection from="558307102#1" to="-558307102#1" fromLane="0" toLane="0" via=":5383669308_0_0" dir="t" state="M"/>
    <connection from="670062907#1" to="670062907#2" fromLane="1" toLane="1" via=":702256920_0_0" dir="s" state="M"/>
    <connection from="670062907#1" to="670062907#2" fromLane="2" toLane="2" via=":702256920_0_1" dir="s" state="M"/>
    <connection from="670062907#2" to="670062907#3" fromLane="1" toLane="1" via=":702256921_0_0" dir="s" state="M"/>
    <connection from="670062907#2" to="670062907#3" fromLane="2" toLane="2" via=":702256921_0_1" dir="s" state="M"/>
    <connection from="670062907#3" to="670062907#4" fromLane="1" toLane="1" via=":1560224497_0_0" dir="s" state="M"/>
    <connection from="670062907#3" to="670062907#4" fromLane="2" toLane="2" via=":1560224497_0_1" dir="s" state="M"/>
    <connection from="670062907#4" to="-143308493#3" fromLane="1" toLane="1" via=":671564363_0_0" dir="r" state="m"/>
    <connection from="670062907#4" to="670062907#5" fromLane="1" toLane="1" via=":671564363_1_0" dir="s" state="M"/>
    <connection from="670062907#4" to="670062907#5" fromLane="2" toLane="2" via=":671564363_1_1" dir="s" state="M"/>
    <connection from="670062907#5" to="670062907#6" fromLane="1" toLane="1" via=":1560224385_0_0" dir="s" state="M"/>
    <connection from="670062907#5" to="670062907#6" fromLane="2" toLane="2" via=":1560224385_0_1" dir="s" state="M"/>
    <connection from="670062907#6" to="52081075#0" fromLane="1" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_0_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="0" dir="r" state="o"/>
    <connection from="670062907#6" to="143308546#3" fromLane="1" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_1_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="1" dir="s" state="o"/>
    <connection from="670062907#6" to="143308546#3" fromLane="2" toLane="2" via=":cluster_1704693650_1866350919_38920778_671564358_1_1" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="2" dir="s" state="o"/>
    <connection from="670062907#6" to="-142575674#5" fromLane="2" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_3_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="3" dir="l" state="o"/>
    <connection from="670062907#6" to="143308542#11" fromLane="2" toLane="2" via=":cluster_1704693650_1866350919_38920778_671564358_4_0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="4" dir="t" state="o"/>
    <connection from="71028777#0" to="558307102#0" fromLane="1" toLane="0" via=":cluster_3351106797_5383669310_0_0" dir="r" state="M"/>
    <connection from="71028777#0" to="71028777#2" fromLane="1" toLane="1" via=":cluster_3351106797_5383669310_1_0" dir="s" state="M"/>
    <connection from="71028777#0" to="328287366" fromLane="1" toLane="0" via=":cluster_3351106797_5383669310_2_0" dir="l" state="m"/>
    <connection from="71028777#0" to="-71028777#0" fromLane="1" toLane="1" via=":cluster_3351106797_5383669310_3_0" dir="t" state="m"/>
    <connection from="71028777#2" to="-71028777#2" fromLane="1" toLane="1" via=":cluster_1560224191_1560224195_2697454310_443598395_0_0" tl="cluster_1560224191_1560224195_2697454310_443598395" linkIndex="3" dir="t" state="o"/>

    <connection from=":1293775053_0" to="-142575688#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1421174996_0" to="143308600#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1421174996_1" to="-143308600#0" fromLane="0" toLane="0" via=":1421174996_4_0" dir="t" state="m"/>
    <connection from=":1421174996_4" to="-143308600#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1421174996_2" to="-143308600#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1421174996_3" to="143308600#1" fromLane="0" toLane="0" via=":1421174996_5_0" dir="t" state="m"/>
    <connection from=":1421174996_5" to="143308600#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1523542379_0" to="143308542#13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1523542379_0" to="143308542#13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1560223884_0" to="-26843019#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1560223884_1" to="-142575656#14" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1560223884_2" to="-142575656#14" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1560223884_3" to="-26843019#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1560223979_0" to="-142575691#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1560223979_1" to="142575688#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560223979_2" to="142575691#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1560223979_3" to="-142575688#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1560223979_4" to="-142575688#3" fromLane="0" toLane="1" via=":1560223979_16_0" dir="r" state="m"/>
    <connection from=":1560223979_16" to="-142575688#3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1560223979_5" to="-142575691#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560223979_6" to="142575688#4" fromLane="0" toLane="1" via=":1560223979_17_0" dir="l" state="m"/>
    <connection from=":1560223979_17" to="142575688#4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1560223979_7" to="142575691#2" fromLane="0" toLane="1" via=":1560223979_18_0" dir="t" state="m"/>
    <connection from=":1560223979_18" to="142575691#2" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560223979_8" to="142575691#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1560223979_9" to="-142575688#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560223979_10" to="-142575691#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1560223979_11" to="142575688#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1560223979_12" to="142575688#4" fromLane="0" toLane="1" via=":1560223979_19_0" dir="r" state="m"/>
    <connection from=":1560223979_19" to="142575688#4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1560223979_13" to="142575691#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560223979_14" to="-142575688#3" fromLane="0" toLane="1" via=":1560223979_20_0" dir="l" state="m"/>
    <connection from=":1560223979_20" to="-142575688#3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1560223979_15" to="-142575691#1" fromLane="0" toLane="1" via=":1560223979_21_0" dir="t" state="m"/>
    <connection from=":1560223979_21" to="-142575691#1" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560224004_0" to="142575692#0" fromLane="0" toLane="1" via=":1560224004_3_0" dir="R" state="m"/>
    <connection from=":1560224004_3" to="142575692#0" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":1560224004_1" to="143308546#10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224004_1" to="143308546#10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1560224022_0" to="142575674#0" fromLane="0" toLane="1" via=":1560224022_9_0" dir="r" state="m"/>
    <connection from=":1560224022_9" to="142575674#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1560224022_1" to="142575656#11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224022_2" to="-142575656#10" fromLane="0" toLane="1" via=":1560224022_10_0" dir="t" state="m"/>
    <connection from=":1560224022_10" to="-142575656#10" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560224022_3" to="-142575656#10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224022_4" to="142575674#0" fromLane="0" toLane="1" via=":1560224022_11_0" dir="l" state="m"/>
    <connection from=":1560224022_11" to="142575674#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1560224022_5" to="142575656#11" fromLane="0" toLane="1" via=":1560224022_12_0" dir="t" state="m"/>
    <connection from=":1560224022_12" to="142575656#11" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560224022_6" to="142575656#11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1560224022_7" to="-142575656#10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1560224022_8" to="142575674#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1560224026_0" to="142575688#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224026_1" to="26843019#0" fromLane="0" toLane="0" via=":1560224026_9_0" dir="l" state="m"/>
    <connection from=":1560224026_9" to="26843019#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1560224026_2" to="-142575688#1" fromLane="0" toLane="1" via=":1560224026_10_0" dir="t" state="m"/>
    <connection from=":1560224026_10" to="-142575688#1" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560224026_3" to="-142575688#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1560224026_4" to="142575688#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1560224026_5" to="26843019#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1560224026_6" to="26843019#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1560224026_7" to="-142575688#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224026_8" to="142575688#2" fromLane="0" toLane="1" via=":1560224026_11_0" dir="t" state="m"/>
    <connection from=":1560224026_11" to="142575688#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1560224076_0" to="143308542#8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1560224076_1" to="142575691#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1560224076_2" to="142575691#0" fromLane="0" toLane="1" via=":1560224076_5_0" dir="r" state="m"/>
    <connection from=":1560224076_5" to="142575691#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1560224076_3" to="143308542#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224076_3" to="143308542#8" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1560224186_0" to="142575674#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1560224186_1" to="142575688#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224186_2" to="-142575674#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1560224186_3" to="-26004868#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1560224186_4" to="-26004868#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1560224186_5" to="142575674#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224186_6" to="142575688#0" fromLane="0" toLane="1" via=":1560224186_16_0" dir="l" state="m"/>
    <connection from=":1560224186_16" to="142575688#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1560224186_7" to="-142575674#2" fromLane="0" toLane="1" via=":1560224186_17_0" dir="t" state="m"/>
    <connection from=":1560224186_17" to="-142575674#2" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560224186_8" to="-142575674#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1560224186_9" to="-26004868#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224186_10" to="142575674#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1560224186_11" to="142575688#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1560224186_12" to="142575688#0" fromLane="0" toLane="1" via=":1560224186_18_0" dir="r" state="m"/>
    <connection from=":1560224186_18" to="142575688#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1560224186_13" to="-142575674#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224186_14" to="-26004868#2" fromLane="0" toLane="0" via=":1560224186_19_0" dir="l" state="m"/>
    <connection from=":1560224186_19" to="-26004868#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1560224186_15" to="142575674#3" fromLane="0" toLane="1" via=":1560224186_20_0" dir="t" state="m"/>
    <connection from=":1560224186_20" to="142575674#3" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560224207_0" to="-142575704#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1560224207_1" to="142575656#7" fromLane="0" toLane="1" via=":1560224207_4_0" dir="t" state="m"/>
    <connection from=":1560224207_4" to="142575656#7" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560224207_2" to="142575656#7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1560224207_3" to="-142575704#1" fromLane="0" toLane="1" via=":1560224207_5_0" dir="t" state="m"/>
    <connection from=":1560224207_5" to="-142575704#1" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560224383_0" to="143308542#14" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1560224383_1" to="142575704#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1560224383_2" to="142575704#0" fromLane="0" toLane="1" via=":1560224383_5_0" dir="r" state="m"/>
    <connection from=":1560224383_5" to="142575704#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1560224383_3" to="143308542#14" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224383_3" to="143308542#14" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1560224385_0" to="670062907#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224385_0" to="670062907#6" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1560224389_0" to="52081075#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1560224389_1" to="-52081075#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1560224389_2" to="-25728863#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1560224389_3" to="-25728863#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1560224389_4" to="52081075#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224389_5" to="-52081075#2" fromLane="0" toLane="1" via=":1560224389_9_0" dir="t" state="m"/>
    <connection from=":1560224389_9" to="-52081075#2" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560224389_6" to="-52081075#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224389_7" to="-25728863#1" fromLane="0" toLane="0" via=":1560224389_10_0" dir="l" state="m"/>
    <connection from=":1560224389_10" to="-25728863#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1560224389_8" to="52081075#3" fromLane="0" toLane="1" via=":1560224389_11_0" dir="t" state="m"/>
    <connection from=":1560224389_11" to="52081075#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1560224468_0" to="143308542#15" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224468_0" to="143308542#15" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1560224485_0" to="52081075#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224485_1" to="142575689" fromLane="0" toLane="1" via=":1560224485_9_0" dir="l" state="m"/>
    <connection from=":1560224485_9" to="142575689" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1560224485_2" to="-52081075#3" fromLane="0" toLane="1" via=":1560224485_10_0" dir="t" state="m"/>
    <connection from=":1560224485_10" to="-52081075#3" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560224485_3" to="-52081075#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1560224485_4" to="52081075#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1560224485_5" to="142575689" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1560224485_6" to="142575689" fromLane="0" toLane="1" via=":1560224485_11_0" dir="r" state="m"/>
    <connection from=":1560224485_11" to="142575689" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1560224485_7" to="-52081075#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224485_8" to="52081075#4" fromLane="0" toLane="1" via=":1560224485_12_0" dir="t" state="m"/>
    <connection from=":1560224485_12" to="52081075#4" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560224497_0" to="670062907#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224497_0" to="670062907#4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1560224501_0" to="143308542#16" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560224501_0" to="143308542#16" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1560224502_0" to="25728863#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224502_1" to="-25728863#0" fromLane="0" toLane="0" via=":1560224502_4_0" dir="t" state="m"/>
    <connection from=":1560224502_4" to="-25728863#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1560224502_2" to="-25728863#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224502_3" to="25728863#1" fromLane="0" toLane="0" via=":1560224502_5_0" dir="t" state="m"/>
    <connection from=":1560224502_5" to="25728863#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1560592828_0" to="-24733698#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560592828_1" to="71028777#0" fromLane="0" toLane="1" via=":1560592828_9_0" dir="l" state="m"/>
    <connection from=":1560592828_9" to="71028777#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1560592828_2" to="24733698#1" fromLane="0" toLane="1" via=":1560592828_10_0" dir="t" state="m"/>
    <connection from=":1560592828_10" to="24733698#1" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1560592828_3" to="24733698#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1560592828_4" to="-24733698#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1560592828_5" to="71028777#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1560592828_6" to="71028777#0" fromLane="0" toLane="1" via=":1560592828_11_0" dir="r" state="m"/>
    <connection from=":1560592828_11" to="71028777#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1560592828_7" to="24733698#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1560592828_8" to="-24733698#0" fromLane="0" toLane="1" via=":1560592828_12_0" dir="t" state="m"/>
    <connection from=":1560592828_12" to="-24733698#0" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1568241433_0" to="-143308505#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1568241433_1" to="143308686" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1568241433_2" to="143308686" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1568241433_3" to="-143308505#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1568241535_0" to="142575656#12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1568241535_1" to="-143308686" fromLane="0" toLane="0" via=":1568241535_9_0" dir="l" state="m"/>
    <connection from=":1568241535_9" to="-143308686" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1568241535_2" to="-142575656#11" fromLane="0" toLane="1" via=":1568241535_10_0" dir="t" state="m"/>
    <connection from=":1568241535_10" to="-142575656#11" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1568241535_3" to="-142575656#11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1568241535_4" to="142575656#12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1568241535_5" to="-143308686" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1568241535_6" to="-143308686" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1568241535_7" to="-142575656#11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1568241535_8" to="142575656#12" fromLane="0" toLane="1" via=":1568241535_11_0" dir="t" state="m"/>
    <connection from=":1568241535_11" to="142575656#12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1568241572_0" to="-143308646" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1568241573_0" to="142575656#9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1568241573_1" to="143308646" fromLane="0" toLane="0" via=":1568241573_9_0" dir="l" state="m"/>
    <connection from=":1568241573_9" to="143308646" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1568241573_2" to="-142575656#8" fromLane="0" toLane="1" via=":1568241573_10_0" dir="t" state="m"/>
    <connection from=":1568241573_10" to="-142575656#8" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1568241573_3" to="-142575656#8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1568241573_4" to="142575656#9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1568241573_5" to="143308646" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1568241573_6" to="143308646" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1568241573_7" to="-142575656#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1568241573_8" to="142575656#9" fromLane="0" toLane="1" via=":1568241573_11_0" dir="t" state="m"/>
    <connection from=":1568241573_11" to="142575656#9" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1568241634_0" to="-24733697#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2531797968_0" to="246099078" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2531797968_1" to="142575688#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2531797968_2" to="-142575688#2" fromLane="0" toLane="1" via=":2531797968_9_0" dir="t" state="m"/>
    <connection from=":2531797968_9" to="-142575688#2" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":2531797968_3" to="-142575688#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2531797968_4" to="246099078" fromLane="0" toLane="0" via=":2531797968_10_0" dir="l" state="m"/>
    <connection from=":2531797968_10" to="246099078" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2531797968_5" to="142575688#3" fromLane="0" toLane="1" via=":2531797968_11_0" dir="t" state="m"/>
    <connection from=":2531797968_11" to="142575688#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":2531797968_6" to="142575688#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2531797968_7" to="-142575688#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2531797968_8" to="246099078" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2531797971_0" to="-246099078" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":269366968_0" to="24791992" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":269366968_1" to="24733697#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269366968_2" to="-24733697#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":269366968_3" to="-24733697#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269366968_4" to="24791992" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":269366968_5" to="24733697#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":269366968_6" to="24733697#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":269366968_7" to="-24733697#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":269366968_8" to="24791992" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":269366969_0" to="-24791992" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":269366969_1" to="-143308600#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":269366969_2" to="-143308600#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":269366969_3" to="-24791992" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2697454308_0" to="143308546#12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2697454308_0" to="143308546#12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":283719736_0" to="26004868#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":283719736_1" to="142575656#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":283719736_2" to="-142575656#7" fromLane="0" toLane="1" via=":283719736_9_0" dir="t" state="m"/>
    <connection from=":283719736_9" to="-142575656#7" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":283719736_3" to="-142575656#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":283719736_4" to="26004868#0" fromLane="0" toLane="0" via=":283719736_10_0" dir="l" state="m"/>
    <connection from=":283719736_10" to="26004868#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":283719736_5" to="142575656#8" fromLane="0" toLane="1" via=":283719736_11_0" dir="t" state="m"/>
    <connection from=":283719736_11" to="142575656#8" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":283719736_6" to="142575656#8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":283719736_7" to="-142575656#7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":283719736_8" to="26004868#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":283720461_0" to="142575656#10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":283720461_1" to="-142575656#9" fromLane="0" toLane="1" via=":283720461_4_0" dir="t" state="m"/>
    <connection from=":283720461_4" to="-142575656#9" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":283720461_2" to="-142575656#9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":283720461_3" to="142575656#10" fromLane="0" toLane="1" via=":283720461_5_0" dir="t" state="m"/>
    <connection from=":283720461_5" to="142575656#10" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":283721348_0" to="142575674#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":283721348_1" to="-142575674#0" fromLane="0" toLane="1" via=":283721348_4_0" dir="t" state="m"/>
    <connection from=":283721348_4" to="-142575674#0" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":283721348_2" to="-142575674#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":283721348_3" to="142575674#1" fromLane="0" toLane="1" via=":283721348_5_0" dir="t" state="m"/>
    <connection from=":283721348_5" to="142575674#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":283721473_0" to="26004868#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283721473_1" to="-26004868#1" fromLane="0" toLane="0" via=":283721473_4_0" dir="t" state="m"/>
    <connection from=":283721473_4" to="-26004868#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":283721473_2" to="-26004868#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283721473_3" to="26004868#2" fromLane="0" toLane="0" via=":283721473_5_0" dir="t" state="m"/>
    <connection from=":283721473_5" to="26004868#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":287944369_0" to="26004868#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287944369_1" to="-26004868#0" fromLane="0" toLane="0" via=":287944369_4_0" dir="t" state="m"/>
    <connection from=":287944369_4" to="-26004868#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":287944369_2" to="-26004868#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287944369_3" to="26004868#1" fromLane="0" toLane="0" via=":287944369_5_0" dir="t" state="m"/>
    <connection from=":287944369_5" to="26004868#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":294829881_0" to="142575688#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":294829881_1" to="28888490#0" fromLane="0" toLane="0" via=":294829881_9_0" dir="l" state="m"/>
    <connection from=":294829881_9" to="28888490#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":294829881_2" to="-142575688#0" fromLane="0" toLane="1" via=":294829881_10_0" dir="t" state="m"/>
    <connection from=":294829881_10" to="-142575688#0" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":294829881_3" to="-142575688#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":294829881_4" to="142575688#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":294829881_5" to="28888490#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":294829881_6" to="28888490#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":294829881_7" to="-142575688#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":294829881_8" to="142575688#1" fromLane="0" toLane="1" via=":294829881_11_0" dir="t" state="m"/>
    <connection from=":294829881_11" to="142575688#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":294830185_0" to="-28888490#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3188106061_0" to="312889498" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3351100946_0" to="143308546#15" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3351100946_0" to="143308546#15" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":3351100946_2" to="143308546#15" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":3352174125_0" to="-26843019#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174125_1" to="26843019#3" fromLane="0" toLane="0" via=":3352174125_4_0" dir="t" state="m"/>
    <connection from=":3352174125_4" to="26843019#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3352174125_2" to="26843019#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174125_3" to="-26843019#2" fromLane="0" toLane="0" via=":3352174125_5_0" dir="t" state="m"/>
    <connection from=":3352174125_5" to="-26843019#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3352174126_0" to="-26843019#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174126_1" to="26843019#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3352174126_2" to="26843019#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174126_3" to="-26843019#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3352174129_0" to="-26843019#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174129_1" to="26843019#1" fromLane="0" toLane="0" via=":3352174129_4_0" dir="t" state="m"/>
    <connection from=":3352174129_4" to="26843019#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":3352174129_2" to="26843019#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174129_3" to="-26843019#0" fromLane="0" toLane="0" via=":3352174129_5_0" dir="t" state="m"/>
    <connection from=":3352174129_5" to="-26843019#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":38919594_0" to="24733697#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38919594_1" to="24733698#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":38919594_2" to="-142575689" fromLane="0" toLane="0" via=":38919594_9_0" dir="t" state="m"/>
    <connection from=":38919594_9" to="-142575689" fromLane="0" toLane="0" dir="t" state="m"/>
    <connection from=":38919594_3" to="-142575689" fromLane="0" toLane="0" via=":38919594_10_0" dir="r" state="m"/>
    <connection from=":38919594_10" to="-142575689" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":38919594_4" to="24733697#0" fromLane="0" toLane="0" via=":38919594_11_0" dir="l" state="m"/>
    <connection from=":38919594_11" to="24733697#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":38919594_5" to="24733698#0" fromLane="0" toLane="1" via=":38919594_12_0" dir="t" state="m"/>
    <connection from=":38919594_12" to="24733698#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":38919594_6" to="24733698#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":38919594_7" to="-142575689" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38919594_8" to="24733697#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":38919703_0" to="143308546#13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":38919703_0" to="143308546#13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":38919703_2" to="143308546#13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":38920751_0" to="143308546#14" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":38920751_0" to="143308546#14" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":443598344_0" to="143308546#11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":443598344_0" to="143308546#11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":4931609738_0" to="-142575691#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4931609738_1" to="142575691#1" fromLane="0" toLane="1" via=":4931609738_4_0" dir="t" state="m"/>
    <connection from=":4931609738_4" to="142575691#1" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":4931609738_2" to="142575691#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4931609738_3" to="-142575691#0" fromLane="0" toLane="1" via=":4931609738_5_0" dir="t" state="m"/>
    <connection from=":4931609738_5" to="-142575691#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4934972809_0" to="-503159209" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4934972810_0" to="-28888490#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4934972810_1" to="28888490#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4934972810_2" to="503159209" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4934972810_3" to="503159209" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4934972810_4" to="-28888490#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972810_5" to="28888490#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4934972810_6" to="28888490#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972810_7" to="503159209" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4934972810_8" to="-28888490#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4934972811_0" to="-503159210" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4934972812_0" to="-28888490#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4934972812_1" to="28888490#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4934972812_2" to="503159210" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4934972812_3" to="503159210" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4934972812_4" to="-28888490#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972812_5" to="28888490#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4934972812_6" to="28888490#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972812_7" to="503159210" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4934972812_8" to="-28888490#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4934972813_0" to="-503159211" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4934972814_0" to="-28888490#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4934972814_1" to="28888490#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4934972814_2" to="503159211" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4934972814_3" to="503159211" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":4934972814_4" to="-28888490#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972814_5" to="28888490#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":4934972814_6" to="28888490#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972814_7" to="503159211" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":4934972814_8" to="-28888490#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5059158624_0" to="-142575704#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":5059158624_1" to="142575704#1" fromLane="0" toLane="1" via=":5059158624_4_0" dir="t" state="m"/>
    <connection from=":5059158624_4" to="142575704#1" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":5059158624_2" to="142575704#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":5059158624_3" to="-142575704#0" fromLane="0" toLane="1" via=":5059158624_5_0" dir="t" state="m"/>
    <connection from=":5059158624_5" to="-142575704#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":5383669304_0" to="-558307101" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5383669308_0" to="-558307102#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5383669309_0" to="558307101" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5383669309_1" to="-558307102#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5383669309_2" to="558307102#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5383669309_3" to="558307102#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5383669309_4" to="558307101" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5383669309_5" to="-558307102#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5383669309_6" to="-558307102#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":5383669309_7" to="558307102#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5383669309_8" to="558307101" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":5750123851_0" to="142575674#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":5750123851_1" to="-142575674#1" fromLane="0" toLane="1" via=":5750123851_4_0" dir="t" state="m"/>
    <connection from=":5750123851_4" to="-142575674#1" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":5750123851_2" to="-142575674#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":5750123851_3" to="142575674#2" fromLane="0" toLane="1" via=":5750123851_5_0" dir="t" state="m"/>
    <connection from=":5750123851_5" to="142575674#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":664166133_0" to="143308600#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":671564318_0" to="143308542#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":671564318_0" to="143308542#4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":671564357_0" to="-24733698#1" fromLane="0" toLane="1" via=":671564357_5_0" dir="r" state="m"/>
    <connection from=":671564357_5" to="-24733698#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":671564357_1" to="143308546#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":671564357_1" to="143308546#6" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":671564357_3" to="143308546#6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":671564357_4" to="-24733698#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":671564363_0" to="-143308493#3" fromLane="0" toLane="1" via=":671564363_5_0" dir="r" state="m"/>
    <connection from=":671564363_5" to="-143308493#3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":671564363_1" to="670062907#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":671564363_1" to="670062907#5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":671564363_3" to="670062907#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":671564363_4" to="-143308493#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":671564384_0" to="25728863#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":671564384_1" to="143308493#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":671564384_2" to="143308493#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":671564384_3" to="25728863#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":702256920_0" to="670062907#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":702256920_0" to="670062907#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":702256921_0" to="670062907#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":702256921_0" to="670062907#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":702256926_0" to="-143308493#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":702256926_1" to="143308493#3" fromLane="0" toLane="1" via=":702256926_4_0" dir="t" state="m"/>
    <connection from=":702256926_4" to="143308493#3" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":702256926_2" to="143308493#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":702256926_3" to="-143308493#2" fromLane="0" toLane="1" via=":702256926_5_0" dir="t" state="m"/>
    <connection from=":702256926_5" to="-143308493#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":945141509_0" to="143308546#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":945141509_0" to="143308546#7" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":945141509_2" to="143308546#7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":945141561_0" to="143308542#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":945141561_0" to="143308542#7" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":945141768_0" to="143308546#9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":945141768_0" to="143308546#9" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":945141768_2" to="143308546#9" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":945142211_0" to="143308542#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":945142211_0" to="143308542#6" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":945142252_0" to="143308546#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":945142252_0" to="143308546#5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_0" to="-142575691#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_1560223947_2399724246_0" to="142575656#14" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1560223947_2399724246_1" to="143308505#0" fromLane="0" toLane="1" via=":cluster_1560223947_2399724246_9_0" dir="l" state="m"/>
    <connection from=":cluster_1560223947_2399724246_9" to="143308505#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1560223947_2399724246_2" to="-142575656#12" fromLane="0" toLane="1" via=":cluster_1560223947_2399724246_10_0" dir="t" state="m"/>
    <connection from=":cluster_1560223947_2399724246_10" to="-142575656#12" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":cluster_1560223947_2399724246_3" to="-142575656#12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_1560223947_2399724246_4" to="142575656#14" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_1560223947_2399724246_5" to="143308505#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_1560223947_2399724246_6" to="143308505#0" fromLane="0" toLane="1" via=":cluster_1560223947_2399724246_11_0" dir="r" state="m"/>
    <connection from=":cluster_1560223947_2399724246_11" to="143308505#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1560223947_2399724246_7" to="-142575656#12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1560223947_2399724246_8" to="142575656#14" fromLane="0" toLane="1" via=":cluster_1560223947_2399724246_12_0" dir="t" state="m"/>
    <connection from=":cluster_1560223947_2399724246_12" to="142575656#14" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":cluster_1560224191_1560224195_2697454310_443598395_0" to="-71028777#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_1560224635_270506136_0" to="-52081075#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_0" to="52081075#0" fromLane="0" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_18_0" dir="r" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_18" to="52081075#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_1" to="143308546#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_1" to="143308546#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_3" to="-142575674#5" fromLane="0" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_19_0" dir="l" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_19" to="-142575674#5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_4" to="143308542#11" fromLane="0" toLane="2" via=":cluster_1704693650_1866350919_38920778_671564358_20_0" dir="t" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_20" to="143308542#11" fromLane="0" toLane="2" dir="t" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_5" to="143308542#11" fromLane="0" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_21_0" dir="r" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_21" to="143308542#11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_6" to="52081075#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_7" to="143308546#3" fromLane="0" toLane="2" via=":cluster_1704693650_1866350919_38920778_671564358_22_0" dir="l" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_22" to="143308546#3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_8" to="-142575674#5" fromLane="0" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_23_0" dir="t" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_23" to="-142575674#5" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_9" to="-142575674#5" fromLane="0" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_24_0" dir="r" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_24" to="-142575674#5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_10" to="143308542#11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_10" to="143308542#11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_12" to="52081075#0" fromLane="0" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_25_0" dir="l" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_25" to="52081075#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_13" to="143308546#3" fromLane="0" toLane="2" via=":cluster_1704693650_1866350919_38920778_671564358_26_0" dir="t" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_26" to="143308546#3" fromLane="0" toLane="2" dir="t" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_14" to="143308546#3" fromLane="0" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_27_0" dir="r" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_27" to="143308546#3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_15" to="-142575674#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_16" to="143308542#11" fromLane="0" toLane="2" via=":cluster_1704693650_1866350919_38920778_671564358_28_0" dir="l" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_28" to="143308542#11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_17" to="52081075#0" fromLane="0" toLane="1" via=":cluster_1704693650_1866350919_38920778_671564358_29_0" dir="t" state="m"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_29" to="52081075#0" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_0" to="670062907#1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":cluster_3351106797_5383669310_0" to="558307102#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_3351106797_5383669310_1" to="71028777#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_3351106797_5383669310_2" to="328287366" fromLane="0" toLane="0" via=":cluster_3351106797_5383669310_12_0" dir="l" state="m"/>
    <connection from=":cluster_3351106797_5383669310_12" to="328287366" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_3351106797_5383669310_3" to="-71028777#0" fromLane="0" toLane="1" via=":cluster_3351106797_5383669310_13_0" dir="t" state="m"/>
    <connection from=":cluster_3351106797_5383669310_13" to="-71028777#0" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":cluster_3351106797_5383669310_4" to="328287366" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":cluster_3351106797_5383669310_5" to="-71028777#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_3351106797_5383669310_6" to="558307102#0" fromLane="0" toLane="0" via=":cluster_3351106797_5383669310_14_0" dir="l" state="m"/>
    <connection from=":cluster_3351106797_5383669310_14" to="558307102#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_3351106797_5383669310_7" to="71028777#2" fromLane="0" toLane="1" via=":cluster_3351106797_5383669310_15_0" dir="t" state="m"/>
    <connection from=":cluster_3351106797_5383669310_15" to="71028777#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_3351106797_5383669310_8" to="71028777#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_3351106797_5383669310_9" to="328287366" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":cluster_3351106797_5383669310_10" to="-71028777#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_3351106797_5383669310_11" to="558307102#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_56231598_56242441_945141732_945141877_0" to="143308542#3" fromLane="0" toLane="2" dir="t" state="M"/>

    <connection from=":101343850_w0" to="37958340#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37958340#0" to=":101343850_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1293775050_w0" to="114188641" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="114188639" to=":1293775050_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1293775053_w0" to="-142575688#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575718" to=":1293775053_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575688#4" to=":1293775053_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1421174996_w0" to="-143308600#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1421174996_w0" to="143308600#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308600#0" to=":1421174996_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-143308600#1" to=":1421174996_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="174657433#1" to=":1421174996_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1421174997_w0" to="128643752" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1421174997_w0" to="174657433#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1421187916_w0" to="26004861#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1421187916_w0" to="128648607" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1523542379_c0" to=":1523542379_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1523542379_w0" to="143308542#13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308542#11" to=":1523542379_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1523542379_w1" to=":1523542379_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="37958340#2" to=":1523542379_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560223884_w0" to="-142575656#14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560223884_w0" to="-26843019#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26843019#3" to=":1560223884_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575656#14" to=":1560223884_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560223912_w0" to="142575713" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="114188637" to=":1560223912_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560223964_w0" to="142575718" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="114188641" to=":1560223964_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560223979_c0" to=":1560223979_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560223979_c1" to=":1560223979_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560223979_c2" to=":1560223979_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560223979_c3" to=":1560223979_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560223979_w0" to=":1560223979_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560223979_w0" to="-142575691#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575688#3" to=":1560223979_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560223979_w1" to=":1560223979_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560223979_w1" to="-142575688#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575691#2" to=":1560223979_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560223979_w2" to=":1560223979_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560223979_w2" to="142575691#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575688#4" to=":1560223979_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560223979_w3" to=":1560223979_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560223979_w3" to="142575688#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575691#1" to=":1560223979_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224004_c0" to=":1560224004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224004_w0" to=":1560224004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224004_w0" to="142575692#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308546#9" to=":1560224004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224004_w1" to="143308546#10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224022_c0" to=":1560224022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224022_c1" to=":1560224022_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224022_c2" to=":1560224022_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224022_w0" to=":1560224022_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224022_w0" to="142575674#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575656#10" to=":1560224022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224022_w1" to=":1560224022_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224022_w1" to="-142575656#10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575656#11" to=":1560224022_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224022_w2" to=":1560224022_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224022_w2" to="142575656#11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575674#0" to=":1560224022_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224026_c0" to=":1560224026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224026_w0" to="142575688#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575688#1" to=":1560224026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224026_w1" to=":1560224026_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224026_w1" to="-142575688#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224026_w1" to="26843019#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-26843019#0" to=":1560224026_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575688#2" to=":1560224026_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224076_c0" to=":1560224076_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224076_w0" to="143308542#8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575691#0" to=":1560224076_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224076_w1" to=":1560224076_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224076_w1" to="142575691#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308542#7" to=":1560224076_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224186_c0" to=":1560224186_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224186_c1" to=":1560224186_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224186_c2" to=":1560224186_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224186_w0" to=":1560224186_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224186_w0" to="142575674#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224186_w0" to="-26004868#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004868#2" to=":1560224186_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004787#2" to=":1560224186_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575674#2" to=":1560224186_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224186_w1" to=":1560224186_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224186_w1" to="-142575674#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575688#0" to=":1560224186_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224186_w2" to=":1560224186_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224186_w2" to="142575688#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575674#5" to=":1560224186_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224207_c0" to=":1560224207_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224207_c1" to=":1560224207_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224207_w0" to=":1560224207_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224207_w0" to="-142575704#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575656#7" to=":1560224207_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224207_w1" to=":1560224207_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224207_w1" to="142575656#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575704#1" to=":1560224207_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224383_c0" to=":1560224383_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224383_w0" to="143308542#14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575704#0" to=":1560224383_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224383_w1" to=":1560224383_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224383_w1" to="142575704#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308542#13" to=":1560224383_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224385_c0" to=":1560224385_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224385_w0" to="670062907#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="670062907#5" to=":1560224385_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224385_w1" to=":1560224385_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224385_w1" to="37958340#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224389_c0" to=":1560224389_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224389_w0" to="52081075#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224389_w0" to="-25728863#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25728863#1" to=":1560224389_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52081075#0" to=":1560224389_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224389_w1" to=":1560224389_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224389_w1" to="-52081075#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52081075#3" to=":1560224389_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224468_c0" to=":1560224468_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224468_w0" to="143308542#15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308542#14" to=":1560224468_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224468_w1" to=":1560224468_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224468_w1" to="142575735#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224485_c0" to=":1560224485_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224485_c1" to=":1560224485_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224485_c2" to=":1560224485_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224485_w0" to=":1560224485_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224485_w0" to="52081075#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52081075#3" to=":1560224485_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224485_w1" to=":1560224485_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224485_w1" to="-52081075#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224485_w2" to=":1560224485_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560224485_w2" to="142575689" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52081075#4" to=":1560224485_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224497_c0" to=":1560224497_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224497_w0" to="670062907#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="670062907#3" to=":1560224497_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224497_w1" to=":1560224497_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="142575735#0" to=":1560224497_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224501_w0" to="143308542#16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224501_w0" to="142575707" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308542#15" to=":1560224501_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224502_w0" to="-25728863#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560224502_w0" to="25728863#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25728863#0" to=":1560224502_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25728863#1" to=":1560224502_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="126520113" to=":1560224502_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560592828_c0" to=":1560592828_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560592828_c1" to=":1560592828_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560592828_c2" to=":1560592828_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560592828_w0" to=":1560592828_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560592828_w0" to="-24733698#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-24733698#1" to=":1560592828_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560592828_w1" to=":1560592828_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560592828_w1" to="24733698#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-71028777#0" to=":1560592828_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1560592828_w2" to=":1560592828_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1560592828_w2" to="71028777#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24733698#0" to=":1560592828_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1568241433_w0" to="-143308505#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1568241433_w0" to="143308686" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-143308686" to=":1568241433_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308505#0" to=":1568241433_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1568241535_c0" to=":1568241535_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1568241535_w0" to="142575656#12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575656#11" to=":1568241535_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1568241535_w1" to=":1568241535_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1568241535_w1" to="-142575656#11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1568241535_w1" to="-143308686" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308686" to=":1568241535_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575656#12" to=":1568241535_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1568241573_c0" to=":1568241573_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1568241573_w0" to="142575656#9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575656#8" to=":1568241573_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1568241573_w1" to=":1568241573_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1568241573_w1" to="-142575656#8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1568241573_w1" to="143308646" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-143308646" to=":1568241573_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575656#9" to=":1568241573_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1704693673_w0" to="81096606#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="81096606#3" to=":1704693673_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2531797968_c0" to=":2531797968_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2531797968_w0" to="142575688#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2531797968_w0" to="246099078" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-246099078" to=":2531797968_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575688#2" to=":2531797968_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2531797968_w1" to=":2531797968_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2531797968_w1" to="-142575688#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575688#3" to=":2531797968_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269366968_w0" to="-24733697#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269366968_w0" to="24733697#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269366968_w0" to="24791992" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24733697#0" to=":269366968_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-24733697#1" to=":269366968_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-24791992" to=":269366968_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269366969_w0" to="-143308600#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269366969_w0" to="-24791992" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308600#1" to=":269366969_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24791992" to=":269366969_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2697454308_w0" to="143308546#12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308546#11" to=":2697454308_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2697454313_w0" to="37958340#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37958340#1" to=":2697454313_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283719736_c0" to=":283719736_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283719736_w0" to="142575656#8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283719736_w0" to="26004787#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283719736_w0" to="26004868#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-26004868#0" to=":283719736_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575656#7" to=":283719736_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283719736_w1" to=":283719736_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":283719736_w1" to="-142575656#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575656#8" to=":283719736_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283720461_c0" to=":283720461_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283720461_w0" to="142575656#10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004966#3" to=":283720461_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575656#9" to=":283720461_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283720461_w1" to=":283720461_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":283720461_w1" to="-142575656#9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575656#10" to=":283720461_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283721344_w0" to="26004861#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283721344_w0" to="26004787#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004861#1" to=":283721344_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004787#0" to=":283721344_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283721348_c0" to=":283721348_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283721348_w0" to="142575674#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004861#3" to=":283721348_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575674#0" to=":283721348_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283721348_w1" to=":283721348_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":283721348_w1" to="-142575674#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575674#1" to=":283721348_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283721473_w0" to="-26004868#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283721473_w0" to="26004966#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283721473_w0" to="26004868#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004966#0" to=":283721473_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004868#1" to=":283721473_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-26004868#2" to=":283721473_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283722835_w0" to="128648606" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283722835_w0" to="26004966#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283722837_w0" to="26004966#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":283722837_w0" to="26004787#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004787#1" to=":283722837_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004966#1" to=":283722837_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287944368_w0" to="26004966#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287944368_w0" to="26004861#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004861#2" to=":287944368_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004966#2" to=":287944368_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287944369_w0" to="-26004868#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287944369_w0" to="26004861#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":287944369_w0" to="26004868#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004861#0" to=":287944369_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26004868#0" to=":287944369_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-26004868#1" to=":287944369_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294829881_c0" to=":294829881_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294829881_w0" to="142575688#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575688#0" to=":294829881_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294829881_w1" to=":294829881_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":294829881_w1" to="-142575688#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294829881_w1" to="28888490#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-28888490#0" to=":294829881_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575688#1" to=":294829881_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":294830185_w0" to="-28888490#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="231626696" to=":294830185_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="28888490#3" to=":294830185_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3188106061_w0" to="312889498" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575692#0" to=":3188106061_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3351100946_w0" to="143308546#15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="328287315" to=":3351100946_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308546#14" to=":3351100946_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174125_w0" to="26843019#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174125_w0" to="-26843019#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-26843019#3" to=":3352174125_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="328398944" to=":3352174125_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26843019#2" to=":3352174125_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174126_w0" to="328398946" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174126_w0" to="26843019#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174126_w0" to="-26843019#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-26843019#2" to=":3352174126_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26843019#1" to=":3352174126_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174129_w0" to="26843019#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3352174129_w0" to="-26843019#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-26843019#1" to=":3352174129_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="328398947" to=":3352174129_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26843019#0" to=":3352174129_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38919594_c0" to=":38919594_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38919594_w0" to="24733698#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38919594_w0" to="24733697#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-24733697#0" to=":38919594_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575689" to=":38919594_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38919594_w1" to=":38919594_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-24733698#0" to=":38919594_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38919703_c0" to=":38919703_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38919703_w0" to=":38919703_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="143308546#12" to=":38919703_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38919703_w1" to="143308546#13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575693#5" to=":38919703_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38920751_c0" to=":38920751_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38920751_w0" to="143308546#14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308546#13" to=":38920751_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":38920751_w1" to=":38920751_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":38920751_w1" to="128643753#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":443598344_w0" to="143308546#11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308546#10" to=":443598344_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4931609738_c0" to=":4931609738_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4931609738_w0" to="-142575691#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575691#1" to=":4931609738_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4931609738_w1" to=":4931609738_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":4931609738_w1" to="142575691#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="81096575" to=":4931609738_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575691#0" to=":4931609738_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972810_w0" to="503159209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972810_w0" to="28888490#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972810_w0" to="-28888490#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-503159209" to=":4934972810_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-28888490#3" to=":4934972810_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="28888490#2" to=":4934972810_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972812_w0" to="503159210" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972812_w0" to="28888490#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972812_w0" to="-28888490#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-503159210" to=":4934972812_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-28888490#2" to=":4934972812_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="28888490#1" to=":4934972812_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972814_w0" to="503159211" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972814_w0" to="28888490#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4934972814_w0" to="-28888490#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-503159211" to=":4934972814_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-28888490#1" to=":4934972814_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="28888490#0" to=":4934972814_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5059158624_c0" to=":5059158624_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5059158624_w0" to="-142575704#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="518680733" to=":5059158624_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575704#1" to=":5059158624_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5059158624_w1" to=":5059158624_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":5059158624_w1" to="142575704#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575704#0" to=":5059158624_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5383669309_w0" to="558307102#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5383669309_w0" to="-558307102#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5383669309_w0" to="558307101" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-558307102#1" to=":5383669309_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="558307102#0" to=":5383669309_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-558307101" to=":5383669309_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5750123851_c0" to=":5750123851_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5750123851_w0" to="142575674#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575674#1" to=":5750123851_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5750123851_w1" to=":5750123851_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":5750123851_w1" to="-142575674#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5750123851_w1" to="583563975" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575674#2" to=":5750123851_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6124025681_w0" to="55939162#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6124025681_w0" to="653450472#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="55939169" to=":6124025681_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="653450472#0" to=":6124025681_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":671564318_c0" to=":671564318_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":671564318_w0" to="143308542#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":671564318_w0" to="128643753#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308542#3" to=":671564318_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":671564318_w1" to=":671564318_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="128643753#0" to=":671564318_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":671564357_c0" to=":671564357_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":671564357_w0" to=":671564357_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":671564357_w0" to="-24733698#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308546#5" to=":671564357_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":671564357_w1" to="143308546#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24733698#1" to=":671564357_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":671564363_c0" to=":671564363_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":671564363_w0" to=":671564363_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":671564363_w0" to="-143308493#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="670062907#4" to=":671564363_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":671564363_w1" to="670062907#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308493#3" to=":671564363_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":671564384_w0" to="143308493#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":671564384_w0" to="25728863#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25728863#0" to=":671564384_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-143308493#2" to=":671564384_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256915_w0" to="55939165#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="55939165#2" to=":702256915_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="55939162#1" to=":702256915_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="55939167#2" to=":702256915_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256918_w0" to="55939165#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="55939165#3" to=":702256918_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256920_c0" to=":702256920_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256920_w0" to="670062907#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="55939165#0" to=":702256920_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="670062907#1" to=":702256920_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256920_w1" to=":702256920_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":702256920_w1" to="55939165#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256921_c0" to=":702256921_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256921_w0" to="670062907#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256921_w0" to="55939165#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="670062907#2" to=":702256921_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256921_w1" to=":702256921_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="55939165#1" to=":702256921_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256926_c0" to=":702256926_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256926_w0" to="-143308493#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256926_w0" to="55939169" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-143308493#3" to=":702256926_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":702256926_w1" to=":702256926_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":702256926_w1" to="143308493#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308493#2" to=":702256926_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945141509_c0" to=":945141509_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945141509_w0" to="143308546#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="328287366" to=":945141509_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308546#6" to=":945141509_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945141509_w1" to=":945141509_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":945141509_w1" to="81096580#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945141561_c0" to=":945141561_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945141561_w0" to="143308542#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308542#6" to=":945141561_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945141561_w1" to=":945141561_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="81096580#2" to=":945141561_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945141676_w0" to="81096575" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="81096584" to=":945141676_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945141768_c0" to=":945141768_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945141768_w0" to="143308546#9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="312889498" to=":945141768_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308546#7" to=":945141768_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945141768_w1" to=":945141768_c0" fromLane="0" toLane="0" tl="945141768" linkIndex="3" dir="s" state="M"/>
    <connection from=":945141768_w1" to="81096589#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945142160_w0" to="81096606#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="81096606#0" to=":945142160_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945142211_c0" to=":945142211_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945142211_w0" to="143308542#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945142211_w0" to="81096589#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308542#4" to=":945142211_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945142211_w1" to=":945142211_c0" fromLane="0" toLane="0" tl="945142211" linkIndex="2" dir="s" state="M"/>
    <connection from="81096589#0" to=":945142211_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945142252_w0" to="143308546#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":945142252_w0" to="81096599" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308546#3" to=":945142252_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_c0" to=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_w0" to=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_w0" to="-142575691#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575691#2" to=":cluster_1292264930_1311765040_1610131638_350553969_5546255285_5546255410_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1560223947_2399724246_c0" to=":cluster_1560223947_2399724246_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1560223947_2399724246_c1" to=":cluster_1560223947_2399724246_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1560223947_2399724246_c2" to=":cluster_1560223947_2399724246_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1560223947_2399724246_w0" to=":cluster_1560223947_2399724246_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_1560223947_2399724246_w0" to="142575656#14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1560223947_2399724246_w0" to="231626696" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575656#12" to=":cluster_1560223947_2399724246_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1560223947_2399724246_w1" to=":cluster_1560223947_2399724246_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_1560223947_2399724246_w1" to="-142575656#12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-143308505#0" to=":cluster_1560223947_2399724246_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1560223947_2399724246_w2" to=":cluster_1560223947_2399724246_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_1560223947_2399724246_w2" to="143308505#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-142575656#14" to=":cluster_1560223947_2399724246_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1560224191_1560224195_2697454310_443598395_c0" to=":cluster_1560224191_1560224195_2697454310_443598395_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1560224191_1560224195_2697454310_443598395_w0" to=":cluster_1560224191_1560224195_2697454310_443598395_c0" fromLane="0" toLane="0" tl="cluster_1560224191_1560224195_2697454310_443598395" linkIndex="18" dir="s" state="M"/>
    <connection from=":cluster_1560224191_1560224195_2697454310_443598395_w0" to="-71028777#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="71028777#2" to=":cluster_1560224191_1560224195_2697454310_443598395_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1560224635_270506136_w0" to="-52081075#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1560224635_270506136_w0" to="126520113" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="92914084" to=":cluster_1560224635_270506136_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52081075#4" to=":cluster_1560224635_270506136_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_c0" to=":cluster_1704693650_1866350919_38920778_671564358_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_c1" to=":cluster_1704693650_1866350919_38920778_671564358_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_c2" to=":cluster_1704693650_1866350919_38920778_671564358_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_c3" to=":cluster_1704693650_1866350919_38920778_671564358_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_c4" to=":cluster_1704693650_1866350919_38920778_671564358_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_c5" to=":cluster_1704693650_1866350919_38920778_671564358_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_w0" to=":cluster_1704693650_1866350919_38920778_671564358_c5" fromLane="0" toLane="0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="23" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_w0" to="52081075#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="670062907#6" to=":cluster_1704693650_1866350919_38920778_671564358_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_w1" to=":cluster_1704693650_1866350919_38920778_671564358_c1" fromLane="0" toLane="0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="19" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_w1" to="143308542#11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="142575674#3" to=":cluster_1704693650_1866350919_38920778_671564358_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_w2" to=":cluster_1704693650_1866350919_38920778_671564358_c2" fromLane="0" toLane="0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="20" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_w2" to="-142575674#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308542#8" to=":cluster_1704693650_1866350919_38920778_671564358_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_w3" to=":cluster_1704693650_1866350919_38920778_671564358_c4" fromLane="0" toLane="0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="22" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_w3" to="143308546#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52081075#2" to=":cluster_1704693650_1866350919_38920778_671564358_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_w4" to=":cluster_1704693650_1866350919_38920778_671564358_c0" fromLane="0" toLane="0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="24" dir="s" state="M"/>
    <connection from=":cluster_1704693650_1866350919_38920778_671564358_w5" to=":cluster_1704693650_1866350919_38920778_671564358_c3" fromLane="0" toLane="0" tl="GS_cluster_1704693650_1866350919_38920778_671564358" linkIndex="21" dir="s" state="M"/>
    <connection from=":cluster_2697454309_945141621_w0" to="81096580#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="81096580#0" to=":cluster_2697454309_945141621_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_c0" to=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_c1" to=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w0" to=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_c1" fromLane="0" toLane="0" tl="joinedS_1" linkIndex="19" dir="s" state="M"/>
    <connection from=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w0" to="81096606#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="81096606#4" to=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w1" to=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_c0" fromLane="0" toLane="0" tl="joinedS_1" linkIndex="22" dir="s" state="M"/>
    <connection from=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w1" to="670062907#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="81096606#2" to=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w2" to="81096606#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308542#16" to=":cluster_2697454314_2697454315_3246050920_3246050921_38918157_493585795_567607201_57343487_945141958_945142201_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_3351106797_5383669310_c0" to=":cluster_3351106797_5383669310_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_3351106797_5383669310_w0" to="71028777#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_3351106797_5383669310_w0" to="558307102#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-558307102#0" to=":cluster_3351106797_5383669310_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="71028777#0" to=":cluster_3351106797_5383669310_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_3351106797_5383669310_w1" to=":cluster_3351106797_5383669310_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_3351106797_5383669310_w1" to="-71028777#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_3351106797_5383669310_w1" to="328287366" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-71028777#2" to=":cluster_3351106797_5383669310_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_56231598_56242441_945141732_945141877_c0" to=":cluster_56231598_56242441_945141732_945141877_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_56231598_56242441_945141732_945141877_c1" to=":cluster_56231598_56242441_945141732_945141877_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_56231598_56242441_945141732_945141877_w0" to=":cluster_56231598_56242441_945141732_945141877_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_56231598_56242441_945141732_945141877_w0" to="143308542#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="143308546#15" to=":cluster_56231598_56242441_945141732_945141877_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_56231598_56242441_945141732_945141877_w1" to=":cluster_56231598_56242441_945141732_945141877_c1" fromLane="0" toLane="0" dir="s" state="m"/>
</net>
